#include "report/best_rerun.hpp"

#include <cstdio>
#include <optional>

#include "common/base/errors.hpp"
#include "common/base/parse_number.hpp"
#include "common/genome/stage.hpp"
#include "common/run/best_files.hpp"
#include "common/run/run_folder.hpp"
#include "common/trial/fitness_aggregate.hpp"
#include "report/served_evaluator.hpp"
#include "worker/in_process_evaluator.hpp"

namespace snakebot::report {

namespace fs = std::filesystem;

BestRerun rerun_best_genome(const fs::path& dir) {
  InProcessEvaluator here(default_sim_def(), best_genome_rules());
  return rerun_best_genome(dir, here);
}

BestRerun rerun_best_genome(const fs::path& dir, BatchEvaluator& evaluator) {
  const std::string where = dir.string();
  if (!fs::is_directory(dir)) throw InputError(where + ": not a folder (expected a run folder)");
  const RunFolder run = read_run_folder(dir, "", 0);
  if (!run.summary && run.problem.empty()) {
    if (is_run_folder(dir))
      throw InputError(where +
                       ": no best genome yet (no summary.json: the run has not finished its "
                       "first generation)");
    throw InputError(where +
                     ": not a run folder (no summary.json, config.toml or checkpoint.xml); give a "
                     "folder written by snakebot evolve, e.g. EXPERIMENT/gt/run-00");
  }
  if (!run.problem.empty()) throw InputError(run.problem);
  const fs::path best = dir / "best.xml";
  if (!fs::exists(best)) throw InputError(where + ": no best genome yet (no best.xml)");
  if (run.summary->stage == Stage::Locomotion)
    throw InputError(where + ": no corridor-stage best genome yet: the run is in stage " +
                     std::to_string(stage_number(run.summary->stage)) +
                     " (best.xml holds the sensorless stage's best, scored on the plain)");
  BestRerun out;
  out.genome = read_best_genome(dir, best_genome_rules());
  out.recorded = run.summary->best_fitness;
  const std::optional<EvolutionTrial> evolved = evolution_trial(run);
  if (!evolved) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.17g", out.recorded);
    throw InputError((dir / "stats.csv").string() + ": no stage-2 row has the run's best fitness " +
                     buf + " (summary.json best_fitness): the folder's files disagree");
  }
  out.evolved = *evolved;
  out.def = run_sim_def(run);
  std::vector<TrialJob> jobs;
  for (const TrialSpec& t : out.evolved.trials)
    jobs.push_back(TrialJob{&out.genome, t, &out.def});
  out.results = evaluate_all(evaluator, jobs);
  if (out.results.size() != jobs.size())
    throw RuntimeFailure("re-run of " + where + ": " + std::to_string(out.results.size()) +
                         " results for " + std::to_string(jobs.size()) + " trials");
  out.rerun = genome_fitness(out.results, out.evolved.aggregate);
  return out;
}

RunReplay replay_best_genome(const fs::path& dir, std::size_t trial) {
  InProcessEvaluator here(default_sim_def(), best_genome_rules());
  return replay_best_genome(dir, trial, here);
}

RunReplay replay_best_genome(const fs::path& dir, std::size_t trial, BatchEvaluator& evaluator) {
  RunReplay out;
  out.rerun = rerun_best_genome(dir, evaluator);
  const BestRerun& r = out.rerun;
  const std::size_t n = r.evolved.trials.size();
  if (trial >= n)
    throw InputError("--trial " + std::to_string(trial) + ": the run scored its best genome in " +
                     std::to_string(n) + " trial" + (n == 1 ? "" : "s") + "; give 0.." +
                     std::to_string(n - 1));
  out.trial = trial;
  out.page = record_replay_trial(r.genome, r.def, r.evolved.trials[trial]);
  // The recorded trial is the re-run one, to the last bit of its final pose.
  out.same_trial = out.page.result.pose_hash == r.results[trial].pose_hash &&
                   out.page.result.fitness == r.results[trial].fitness;
  out.identical = r.rerun == r.recorded && out.same_trial;
  out.which = n == 1 ? "the trial"
                     : "trial " + std::to_string(trial) + " (0.." + std::to_string(n - 1) +
                           ") of the " + std::to_string(n) + " trials";
  out.page.title = (dir / "best.xml").string();
  out.page.subtitle = "best of run " + dir.string() + ": " + out.which + " of stage-2 generation " +
                      std::to_string(r.evolved.generation) + " that scored it, " +
                      scene_text(out.page.spec.scene) + ", trial seed " +
                      std::to_string(out.page.spec.trial_seed) + "; recorded fitness " +
                      format_double(r.recorded);
  return out;
}

}  // namespace snakebot::report
