// snakebot experiment: every (arm, run) pair of an experiment file, one after the other, on
// the ranks the command was started with. Run again with the same command, it skips finished
// runs and resumes unfinished ones.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "app/cli_checks.hpp"
#include "app/cluster.hpp"
#include "app/commands.hpp"
#include "app/install_paths.hpp"
#include "build_commit.hpp"
#include "common/base/errors.hpp"
#include "common/base/stop_signal.hpp"
#include "common/base/text_file.hpp"
#include "common/run/checkpoint.hpp"
#include "common/run/experiment_folder.hpp"
#include "common/run/run_folder.hpp"
#include "common/run/run_lock.hpp"
#include "common/run/run_summary.hpp"
#include "master/evolution.hpp"
#include "master/experiment.hpp"
#include "master/run_records.hpp"
#include "master/stage_policy.hpp"

namespace snakebot::app {

namespace {

namespace fs = std::filesystem;

// CPU seconds of trial simulation per fitness evaluation on the paper preset's corridor (its 400
// rough boxes), measured on the 2-core development VM with both cores busy: canonical run 0 of
// results/paper took 1696.6 s of worker CPU for 16 000 evaluations (15 037 simulations, 0.113 s
// each; docs/results.md "The paper's full scale"). The easy-v1 corridor's trials cost 0.080-0.090
// s.
constexpr double kMeasuredSecondsPerEvaluation = 0.106;

// What the folder already holds of one arm: its finished runs, their evaluations, and the caps
// of the runs still to finish.
struct ArmProgress {
  int finished = 0;
  int unfinished = 0;           // not started, running or stopped
  double used_evaluations = 0;  // of the finished runs
  double left_evaluations = 0;  // the other runs at their caps
  // The other runs at the finished runs' mean (a run that reaches the target stops early; its
  // own evaluations so far not subtracted); at their caps while none is finished.
  double likely_left_evaluations() const {
    return finished > 0 ? unfinished * used_evaluations / finished : left_evaluations;
  }
};

// An unreadable summary.json is an error naming the file and key, as when the runs are run.
ArmProgress arm_progress(const std::vector<ExperimentTask>& tasks, const std::string& arm) {
  ArmProgress p;
  for (const ExperimentTask& t : tasks) {
    if (t.arm != arm) continue;
    const std::optional<RunSummary> s = read_summary(t.dir);
    if (s && s->status == RunStatus::Finished) {
      ++p.finished;
      p.used_evaluations += static_cast<double>(s->evaluations);
    } else {
      ++p.unfinished;
      p.left_evaluations += static_cast<double>(t.config.gp.population_size) *
                            static_cast<double>(run_generation_cap(t.config));
    }
  }
  return p;
}

// Upper bounds of a design's cost: every run goes to its generation caps (a run that reaches
// the target stops early), at `seconds` of worker CPU per evaluation; beside them what the
// experiment folder already holds (finished runs and their evaluations), the most that is left
// and what is likely left at the finished runs' pace.
void print_estimate(const ExperimentDesign& e, double seconds) {
  std::printf("%-16s %5s %12s %14s %9s %12s %14s %14s\n", "arm", "runs", "evaluations",
              "core-hours", "finished", "used evals", "left c-hours", "likely c-hours");
  const auto core_hours = [&](double evaluations) { return evaluations * seconds / 3600.0; };
  double total_evaluations = 0, used = 0, left = 0, likely = 0;
  int total_runs = 0, finished = 0;
  for (const ArmCost& c : design_costs(e)) {
    const ArmProgress p =
        arm_progress(c.arm == kSharedStage1Folder ? e.stage1_runs : e.tasks, c.arm);
    total_evaluations += c.evaluations;
    total_runs += c.runs;
    finished += p.finished;
    used += p.used_evaluations;
    left += p.left_evaluations;
    likely += p.likely_left_evaluations();
    std::printf("%-16s %5d %12.0f %14.2f %9d %12.0f %14.2f %14.2f\n", c.arm.c_str(), c.runs,
                c.evaluations, core_hours(c.evaluations), p.finished, p.used_evaluations,
                core_hours(p.left_evaluations), core_hours(p.likely_left_evaluations()));
  }
  std::printf("%-16s %5d %12.0f %14.2f %9d %12.0f %14.2f %14.2f\n", "total", total_runs,
              total_evaluations, core_hours(total_evaluations), finished, used, core_hours(left),
              core_hours(likely));
  std::printf(
      "at most: every run to its generation caps, %.3f s of worker CPU per evaluation; "
      "allocated core-hours add the master's rank and idle cores\n",
      seconds);
  if (finished > 0)
    std::printf(
        "done: %d of %d runs finished, %.0f evaluations (%.2f core-hours at that rate); left: "
        "at most %.2f core-hours (the unfinished runs at their caps), likely %.2f (each arm's "
        "unfinished runs at its finished runs' mean evaluations)\n",
        finished, total_runs, used, core_hours(used), core_hours(left), core_hours(likely));
}

// Whether an experiment folder may be run on by a build its build.txt does not list.
enum class BuildCheck : std::uint8_t { Same, Any };

// The experiment folder's list of the builds that ran it.
constexpr const char* kBuildFile = "build.txt";

struct ExperimentArgs {
  std::string config;
  std::string out;
  std::vector<std::string> sets;
  std::optional<std::size_t> task;  // --task: only this one
  bool list_tasks = false;
  bool estimate = false;
  BuildCheck build_check = BuildCheck::Same;
  double seconds_per_evaluation = kMeasuredSecondsPerEvaluation;
};

// A summary.json that cannot be read is an error (naming the file and key), not "unfinished".
bool run_finished(const std::string& dir) {
  const std::optional<RunSummary> s = read_summary(dir);
  return s && s->status == RunStatus::Finished;
}

// The experiment folder remembers its design: running it again with another design is refused,
// naming the changed keys, except for more runs per arm, which grows the folder (the new runs get
// the seeds they would have had from the start). Array tasks of one experiment start at the same
// moment: exactly one of them writes the file, the others compare against it.
void check_or_write_design(const ExperimentDesign& e, const std::string& design_path,
                           const std::string& out) {
  fs::create_directories(out);
  const std::string file = (fs::path(out) / kExperimentDesignFile).string();
  if (write_file_if_absent(file, e.effective_text) == PublishOutcome::Written) return;
  const std::string recorded = read_text_file(file);
  if (recorded == e.effective_text) return;
  if (compare_designs(recorded, file, e.effective_text, design_path) == DesignMatch::Grown) {
    std::printf("experiment: %s grows to %d runs per arm; finished runs are kept\n", file.c_str(),
                e.runs);
    write_file_atomically(file, e.effective_text);
  }
}

// Runs one run of the design: resumes it from its checkpoint, or starts it.
EvolveOutcome run_or_resume(const ExperimentTask& t, BatchEvaluator& runner) {
  return fs::exists(fs::path(t.dir) / kCheckpointFile)
             ? continue_run(t.config, t.dir, runner, CheckpointFallback::Never)
             : start_run(t.config, t.dir, runner);
}

// How often a task waiting for another process's shared stage-1 run looks again.
constexpr auto kStage1Poll = std::chrono::seconds(10);

// The shared stage-1 run `s` finished before its paired task goes on: this process runs (or
// resumes) it, or, while another process holds its folder (an array task of the same
// experiment), waits for that one to finish it, saying so once. Stopped if a stop was asked.
EvolveOutcome finish_shared_stage1(const ExperimentTask& s, BatchEvaluator& runner) {
  bool said = false;
  while (!run_finished(s.dir)) {
    if (stop_requested()) return EvolveOutcome::Stopped;
    try {
      std::printf("experiment: shared stage 1 run %d (seed %llu) in %s\n", s.run,
                  static_cast<unsigned long long>(s.config.seed), s.dir.c_str());
      std::fflush(stdout);
      return run_or_resume(s, runner);
    } catch (const FolderInUse& e) {
      if (!said)
        std::printf(
            "experiment: %s; waiting for that process to finish it (looking every %lld s)\n",
            e.what(), static_cast<long long>(kStage1Poll.count()));
      std::fflush(stdout);
      said = true;
    }
    for (auto waited = std::chrono::seconds(0); waited < kStage1Poll && !stop_requested();
         waited += std::chrono::seconds(1))
      std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  if (said) std::printf("experiment: %s finished; going on\n", s.dir.c_str());
  return EvolveOutcome::Finished;
}

// The experiment folder's record of the builds that ran it, one line "commit SHA" each: runs made
// by builds of different commits may differ (any change of a trial's result does), so a build
// not listed is refused unless --other-build says to go on (and adds it to the list).
void check_or_record_build(const std::string& out, BuildCheck check) {
  const std::string file = (fs::path(out) / kBuildFile).string();
  const std::string line = std::string("commit ") + SNAKEBOT_BUILD_COMMIT + "\n";
  if (write_file_if_absent(file, line) == PublishOutcome::Written) return;
  const std::string recorded = read_text_file(file);
  std::istringstream lines(recorded);
  for (std::string l; std::getline(lines, l);)
    if (l + "\n" == line) return;
  if (check == BuildCheck::Same)
    throw InputError(file + ": this experiment was run by a build of another commit (" +
                     excerpt(recorded.substr(0, recorded.find('\n'))) + "; this is commit " +
                     SNAKEBOT_BUILD_COMMIT +
                     "): a change of any trial's result would mix two experiments in one. Run it "
                     "on with the build it lists (`snakebot version` prints a build's commit), or "
                     "pass --other-build to go on with this one and add it to the list");
  write_file_atomically(file, recorded + line);
  std::printf("experiment: %s: this build (commit %s) is added to the builds that ran it\n",
              file.c_str(), SNAKEBOT_BUILD_COMMIT);
}

int run_tasks(const ExperimentArgs& a, const ExperimentDesign& e, BatchEvaluator& runner) {
  check_or_write_design(e, a.config, a.out);
  check_or_record_build(a.out, a.build_check);
  std::size_t finished = 0;
  // Run r of every arm before run r + 1 of any: an experiment stopped part-way (or still running
  // across sessions) has about as many finished runs in each arm. Task indices keep their order.
  std::vector<const ExperimentTask*> order;
  for (int r = 0; r < e.runs; ++r)
    for (const ExperimentTask& t : e.tasks)
      if (t.run == r) order.push_back(&t);
  // The design's ETA: the mean wall time of the runs this session ran, times the runs left.
  std::size_t left = 0;
  for (const ExperimentTask* task : order)
    if (!(a.task && task->index != *a.task) && !run_finished(task->dir)) ++left;
  const auto session_start = std::chrono::steady_clock::now();
  std::size_t ran = 0;
  for (const ExperimentTask* task : order) {
    const ExperimentTask& t = *task;
    if (a.task && t.index != *a.task) continue;
    if (stop_requested()) break;
    if (run_finished(t.dir)) {
      std::printf("experiment: %s/%s finished already, skipped\n", t.arm.c_str(),
                  run_folder_name(t.run).c_str());
      ++finished;
      continue;
    }
    // Tasks, runs and generations are numbered from 0 everywhere (--task, run-NN, stats.csv),
    // printed with their range.
    std::printf("experiment: task %zu (0..%zu): %s run %d (seed %llu) in %s\n", t.index,
                e.tasks.size() - 1, t.arm.c_str(), t.run,
                static_cast<unsigned long long>(t.config.seed), t.dir.c_str());
    std::fflush(stdout);
    if (t.stage1 &&
        finish_shared_stage1(e.stage1_runs[*t.stage1], runner) == EvolveOutcome::Stopped)
      break;
    if (t.stage1)
      std::printf("experiment: %s run %d seeds stage 2 from %s\n", t.arm.c_str(), t.run,
                  t.config.seed_pool.c_str());
    if (run_or_resume(t, runner) == EvolveOutcome::Stopped) break;
    ++finished;
    ++ran;
    --left;
    if (left > 0) {
      const double per_run =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - session_start).count() /
          static_cast<double>(ran);
      std::printf("experiment: %zu run%s left; ETA %s (%s per run this session)\n", left,
                  left == 1 ? "" : "s", duration_text(per_run * static_cast<double>(left)).c_str(),
                  duration_text(per_run).c_str());
      std::fflush(stdout);
    }
  }
  const std::size_t wanted = a.task ? 1 : e.tasks.size();
  if (finished < wanted) {
    std::printf(
        "experiment: stopped with %zu of %zu runs finished; run the same command again to "
        "continue\n",
        finished, wanted);
  } else {
    std::printf("experiment: %zu runs finished in %s; report with: snakebot report %s\n", finished,
                a.out.c_str(), a.out.c_str());
  }
  return 0;
}

int run_experiment(const ExperimentArgs& a, const MpiEnvironment& mpi) {
  install_stop_handlers();
  ExperimentDesign e;
  try {
    e = read_experiment_design(a.config, a.out, a.sets);
    if (a.task && *a.task >= e.tasks.size())
      throw InputError("--task " + std::to_string(*a.task) +
                       " is out of range: the experiment has " + std::to_string(e.tasks.size()) +
                       " tasks (0.." + std::to_string(e.tasks.size() - 1) + ")");
  } catch (const InputError&) {
    // Every rank reads the same files and fails alike; only the master says so.
    if (mpi.rank() == 0) throw;
    return static_cast<int>(ExitCode::BadInput);
  }
  if (a.estimate) {
    if (mpi.rank() == 0) print_estimate(e, a.seconds_per_evaluation);
    return 0;
  }
  if (a.list_tasks) {
    if (mpi.rank() == 0)
      for (const ExperimentTask& t : e.tasks)
        std::printf("%zu %s %d %llu %s\n", t.index, t.arm.c_str(), t.run,
                    static_cast<unsigned long long>(t.config.seed), t.dir.c_str());
    return 0;
  }
  return run_cluster(mpi, cluster_setup(e.tasks.front().config),
                     [&](BatchEvaluator& runner) { return run_tasks(a, e, runner); });
}

}  // namespace

void add_experiment_command(CLI::App& app, CommandRun& run, MpiSession& mpi) {
  auto args = std::make_shared<ExperimentArgs>();
  CLI::App* cmd =
      app.add_subcommand("experiment",
                         "Run every (arm, run) pair of an experiment (skips finished runs, "
                         "resumes unfinished ones)");
  cmd->add_option("--config", args->config, "Experiment file, e.g. configs/paper.toml")
      ->required()
      ->transform([](const std::string& path) { return find_config(path); });
  cmd->add_option("--out", args->out, "Experiment folder")->required();
  cmd->add_option("--set", args->sets,
                  "Override a key of the experiment file, e.g. --set experiment.runs=5; a run "
                  "config key of every arm: --set 'set.\"gp.population_size\"=50' (default: none)")
      ->type_name("KEY=VALUE")
      ->default_str("")
      ->take_all();
  cmd->add_option("--task", args->task,
                  "Run only task N (0-based, arms x runs in order; the Slurm array index)")
      ->check(CLI::Validator(
          [](const std::string& value) {
            return is_whole_number(value)
                       ? std::string()
                       : "must be a task index, 0 or more, not " + value +
                             " (snakebot experiment --config FILE --list-tasks prints them)";
          },
          "INDEX"))
      ->default_str("");
  cmd->add_flag("--list-tasks", args->list_tasks,
                "Print every task: index, arm, run, seed, folder; run nothing");
  cmd->add_flag_function(
      "--other-build", [args](std::int64_t) { args->build_check = BuildCheck::Any; },
      "Run on an experiment folder whose build.txt lists other builds (commits) only, adding "
      "this one");
  cmd->add_flag("--estimate", args->estimate,
                "Print each arm's runs, evaluations and core-hours at the generation caps; run "
                "nothing");
  cmd->add_option("--seconds-per-evaluation", args->seconds_per_evaluation,
                  "With --estimate: worker CPU seconds per evaluation")
      ->check(CLI::Range(1e-6, 1e6))
      ->capture_default_str();
  cmd->callback(
      [args, &run, &mpi] { run = [args, &mpi] { return run_experiment(*args, mpi.get()); }; });
}

}  // namespace snakebot::app
