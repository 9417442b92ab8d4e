// `snakebot report DIR`: the experiment report (Table 2, Figures 5 and 6, replay pages, ...) into
// DIR/report/; `snakebot report --run DIR`: the picture of one run. Under mpirun the trials run on
// the worker ranks.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "app/cli_checks.hpp"
#include "app/cluster.hpp"
#include "app/commands.hpp"
#include "common/base/errors.hpp"
#include "common/cluster/mpi_env.hpp"
#include "common/run/experiment_folder.hpp"
#include "common/run/run_folder.hpp"
#include "master/experiment.hpp"
#include "report/paper_question.hpp"
#include "report/report.hpp"
#include "report/run_report.hpp"
#include "report/run_trials.hpp"
#include "report/served_evaluator.hpp"
#include "report/simulate_extras.hpp"

namespace snakebot::app {

namespace {

namespace fs = std::filesystem;

struct ReportArgs {
  std::string dir;
  std::string run_dir;  // --run: one run folder instead of an experiment folder
  std::string out;
  int population = 0;
  double threshold = 100.0;
  double z = 0.99;
  bool no_render = false;
  int robustness = 10;
  int rearranged = -1;  // --rearranged; -1: not given, half of --robustness
  std::uint64_t report_seed = 1;
  bool no_figure6 = false;
  bool no_replay = false;
  bool quiet = false;
  bool progress = false;  // the progress line even when stderr is not a terminal
  std::string figure6_map = "evolution";
  std::string figure5_x = "generations";
  // --ordering: arm names, highest first
  std::string ordering = report::ordering_text(report::kPaperOrdering, ",");
};

// The simulation settings the workers serve: those of the first finished run whose config.toml
// reads (an experiment's runs share them; a run with other settings is simulated by the master).
SimDef served_sim_def(const ExperimentFolder& ex) {
  for (const ArmRuns& a : ex.arms)
    for (const RunFolder& r : a.runs) {
      if (!r.finished()) continue;
      try {
        return report::run_sim_def(r);
      } catch (const InputError&) {
        // The report lists the problem; another run may do.
      }
    }
  return default_sim_def();
}

// What goes to stderr: the progress line on a terminal (a log file gets no carriage returns)
// or with --progress (mpirun passes stderr through a pipe), nothing but errors with --quiet.
report::Feedback feedback_of(const ReportArgs& args) {
  report::Feedback f;
  f.messages = args.quiet ? report::Messages::Quiet : report::Messages::Normal;
  const bool terminal = ::isatty(::fileno(stderr)) == 1;
  f.progress = !args.quiet && (terminal || args.progress) ? report::ProgressDisplay::Shown
                                                          : report::ProgressDisplay::Hidden;
  return f;
}

// DIR/experiment.toml, the design `snakebot experiment` wrote, if there is one: the report counts
// the runs against it.
std::optional<report::DesignedRuns> read_design(const std::string& dir) {
  const fs::path file = fs::path(dir) / kExperimentDesignFile;
  if (!fs::exists(file)) return std::nullopt;
  ExperimentDesign design;
  try {
    design = read_experiment_plan(file.string());
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) +
                     " (the design the report counts the runs against; repair it, or move it out "
                     "of the folder to report the run folders alone)");
  }
  report::DesignedRuns d;
  d.source = file.string();
  d.runs_per_arm = design.runs;
  for (const ExperimentArm& a : design.arms)
    d.arms.push_back(a.name);
  d.shared_stage1 = design.shared_stage1;
  return d;
}

int run_report(const ReportArgs& args, const MpiEnvironment& mpi) {
  ExperimentFolder ex;
  std::optional<report::DesignedRuns> design;
  std::vector<std::string> ordering;
  try {
    ordering = report::parse_ordering(args.ordering);
    if (is_run_folder(args.dir) && !is_experiment_folder(args.dir))
      throw InputError(args.dir +
                       " is a run folder, not an experiment folder: for the picture of one run "
                       "use `snakebot report --run " +
                       args.dir + "`");
    ex = read_experiment_folder(args.dir);
    design = read_design(args.dir);
    // A paired arm's run is stage 2 alone: with its shared stage-1 run it reads as the two-stage
    // run it stands for (its stage-1 generations and evaluations counted, as the paper's).
    if (design) attach_shared_stage1(ex, design->shared_stage1);
  } catch (const InputError&) {
    // Every rank reads the same folder and fails alike; only the master says so.
    if (mpi.rank() == 0) throw;
    return static_cast<int>(ExitCode::BadInput);
  }
  // The workers serve one simulation, that of the experiment's runs, and read genomes as best.xml
  // files are read.
  const SimDef served = served_sim_def(ex);
  return run_cluster(
      mpi, ClusterSetup{served, report::best_genome_rules(), DispatchOptions{}},
      [&](BatchEvaluator& cluster) {
        report::ReportOptions options;
        options.success_threshold = args.threshold;
        options.effort_z = args.z;
        if (args.population > 0) options.population = args.population;
        options.rendering =
            args.no_render ? report::Rendering::ScriptsOnly : report::Rendering::Render;
        options.design = design;
        options.figure5_x = args.figure5_x == "evaluations" ? report::Figure5X::Evaluations
                                                            : report::Figure5X::Generations;
        options.ordering = ordering;
        const fs::path out = args.out.empty() ? fs::path(args.dir) / "report" : fs::path(args.out);
        report::SimulationOptions sim;
        sim.robustness_trials = args.robustness;
        if (args.rearranged >= 0) sim.rearranged_trials = args.rearranged;
        sim.report_seed = args.report_seed;
        sim.figure6 = !args.no_figure6;
        sim.figure6_map = args.figure6_map == "unseen" ? report::Figure6Map::Unseen
                                                       : report::Figure6Map::Evolution;
        sim.replays = args.no_replay ? report::ReplayPages::Skip : report::ReplayPages::Write;
        sim.success_threshold = args.threshold;
        sim.feedback = feedback_of(args);
        fs::create_directories(out);
        report::ServedEvaluator evaluator(cluster, served);
        const report::ReportExtras extras =
            report::simulate_report_extras(ex, out, sim, options.rendering, evaluator);
        const report::ReportResult r = report::write_report(ex, out, options, extras);
        std::printf("report: %s (%d finished, %d unfinished runs", r.markdown.string().c_str(),
                    r.finished_runs, r.unfinished_runs);
        if (r.missing_runs > 0)
          std::printf("; %d of the design's %d have no run folder", r.missing_runs,
                      r.design_runs.value_or(0));
        std::printf(")\n");
        if (!r.figure5.rendered && options.rendering == report::Rendering::Render)
          std::fprintf(stderr, "report: figure 5 not rendered: %s\n", r.figure5.message.c_str());
        return 0;
      });
}

int run_run_report(const ReportArgs& args, const MpiEnvironment& mpi) {
  SimDef served = default_sim_def();
  try {
    if (is_run_folder(args.run_dir)) {
      const RunFolder run = read_run_folder(args.run_dir);
      if (run.problem.empty()) served = report::run_sim_def(run);
    }
  } catch (const InputError&) {
    // write_run_report names the problem on the master.
  }
  return run_cluster(
      mpi, ClusterSetup{served, report::best_genome_rules(), DispatchOptions{}},
      [&](BatchEvaluator& cluster) {
        report::RunReportOptions options;
        options.success_threshold = args.threshold;
        options.rendering =
            args.no_render ? report::Rendering::ScriptsOnly : report::Rendering::Render;
        options.replay = args.no_replay ? report::ReplayPages::Skip : report::ReplayPages::Write;
        options.feedback = feedback_of(args);
        const fs::path out =
            args.out.empty() ? fs::path(args.run_dir) / "report" : fs::path(args.out);
        report::ServedEvaluator evaluator(cluster, served);
        const report::RunReportResult r =
            report::write_run_report(args.run_dir, out, options, evaluator);
        std::printf("report: %s (convergence%s%s)\n", r.markdown.string().c_str(),
                    r.trajectory ? ", trajectory" : "", r.replay ? ", replay page" : "");
        if (!r.why.empty()) std::fprintf(stderr, "report: no trajectory: %s\n", r.why.c_str());
        if (!r.convergence.rendered && options.rendering == report::Rendering::Render)
          std::fprintf(stderr, "report: convergence not rendered: %s\n",
                       r.convergence.message.c_str());
        return 0;
      });
}

}  // namespace

void add_report_command(CLI::App& app, CommandRun& run, MpiSession& mpi) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Write the report of an experiment folder (DIR/<approach>/run-NN/) into DIR/report/, or "
      "with --run the picture of one run into RUN/report/");
  CLI::Option* dir =
      cmd->add_option("DIR", args->dir, "Experiment folder")->check(CLI::ExistingDirectory);
  CLI::Option* run_dir =
      cmd->add_option("--run", args->run_dir,
                      "One run folder instead: its convergence, its best bot's trajectory and "
                      "replay page")
          ->check(CLI::ExistingDirectory);
  dir->excludes(run_dir);
  cmd->add_option("--out", args->out, "Report folder (default DIR/report)");
  cmd->add_option("--population", args->population,
                  "Population size M for the computational effort (default: the runs' config.toml)")
      ->check(CLI::Range(1, 100000000))
      ->default_str("");  // 0 stands for "not given"; the help names the real default
  cmd->add_option("--threshold", args->threshold, "Fitness a successful run exceeds")
      ->capture_default_str();
  cmd->add_option("--z", args->z, "Wanted probability of success for the computational effort")
      ->check(CLI::Range(0.01, 0.9999))
      ->capture_default_str();
  cmd->add_flag("--no-render", args->no_render, "Write data and gnuplot scripts but no figures");
  cmd->add_option("--robustness", args->robustness,
                  "Unseen corridor maps on which every best-of-run genome is re-run (0: none)")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  cmd->add_option("--rearranged", args->rearranged,
                  "How many of the --robustness maps have their tall boxes rearranged (sides "
                  "swapped or shifted along the corridor), 0 to --robustness (default: half, "
                  "rounded down)")
      ->check(CLI::Range(0, 10000))
      ->default_str("");  // -1 stands for "not given"; the help names the real default
  cmd->add_option("--report-seed", args->report_seed,
                  "Seed of the unseen maps and trial seeds (robustness, Figure 6)")
      ->check(seed_check())
      ->capture_default_str();
  cmd->add_flag("--no-figure6", args->no_figure6, "Do not simulate the trajectories of Figure 6");
  cmd->add_flag("--no-replay", args->no_replay,
                "Do not write the replay pages (replay_<approach>.html, 1.1 MB each)");
  CLI::Option* quiet = cmd->add_flag(
      "--quiet", args->quiet, "Print nothing on stderr but errors (no progress line either)");
  cmd->add_flag("--progress", args->progress,
                "Show the progress line of the robustness re-runs even when stderr is not a "
                "terminal (it is shown on one; under mpirun stderr is a pipe)")
      ->excludes(quiet);
  // IsMember: the help reads TEXT:{evolution,unseen}, and another value is refused by name.
  cmd->add_option("--figure6-map", args->figure6_map,
                  "Figure 6 on the run's own map, as evolved (evolution), or on unseen map 0")
      ->transform(CLI::IsMember({"evolution", "unseen"}, CLI::ignore_case))
      ->capture_default_str();
  cmd->add_option("--figure5-x", args->figure5_x,
                  "Figure 5's x axis: the generation within each stage, or the cumulative "
                  "evaluations (both stages, so the two-stage arms pay for their stage 1)")
      ->transform(CLI::IsMember({"generations", "evaluations"}, CLI::ignore_case))
      ->capture_default_str();
  cmd->add_option("--ordering", args->ordering,
                  "The ordering the section \"The paper's question\" reads off the pairwise tests: "
                  "arm names, highest first, comma-separated")
      ->capture_default_str();
  cmd->callback([&run, &mpi, args, cmd] {
    if (args->dir.empty() && args->run_dir.empty())
      throw CLI::ValidationError("report", "needs an experiment folder DIR or --run RUN_DIR");
    // The options of an experiment's report only.
    if (!args->run_dir.empty())
      for (const char* name :
           {"--population", "--z", "--robustness", "--rearranged", "--report-seed", "--no-figure6",
            "--figure6-map", "--figure5-x", "--ordering"})
        if (cmd->count(name) > 0)
          throw CLI::ValidationError(name, std::string("applies to an experiment's report (DIR), "
                                                       "not to --run"));
    if (args->rearranged > args->robustness)
      throw CLI::ValidationError("--rearranged",
                                 std::to_string(args->rearranged) + " is more than the " +
                                     std::to_string(args->robustness) +
                                     " unseen maps of --robustness (0 to --robustness)");
    run = [args, &mpi] {
      return args->run_dir.empty() ? run_report(*args, mpi.get())
                                   : run_run_report(*args, mpi.get());
    };
  });
}

}  // namespace snakebot::app
