// The parts of the report that run the simulation (worker's TrialRunner): the best genomes read
// from best.xml, Figure 6 (a best-of-run bot's trajectory over the corridor map) and the
// robustness re-evaluation on unseen maps, through a ReportEvaluator.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/batch_evaluator.hpp"
#include "common/experiment_folder.hpp"
#include "common/fitness_aggregate.hpp"
#include "common/genome_rules.hpp"
#include "common/run_folder.hpp"
#include "common/sim_def.hpp"
#include "common/trial_types.hpp"
#include "report/figure6.hpp"
#include "report/progress.hpp"
#include "report/replay_page.hpp"
#include "report/report.hpp"
#include "report/robustness.hpp"

namespace snakebot::report {

// Where Figure 6 re-runs a best genome: on its run's own corridor map, exactly as the evolution
// evaluated it (the paper's figure), or on unseen robustness map 0.
enum class Figure6Map : std::uint8_t { Evolution, Unseen };

// Whether the report writes a replay page (replay_<approach>.html) of each approach's best run.
enum class ReplayPages : std::uint8_t { Write, Skip };

struct SimulationOptions {
  int robustness_trials = 10;     // N unseen maps (one trial each) per genome; 0 skips robustness
  std::uint64_t report_seed = 1;  // the unseen maps and trial seeds derive from it
  bool figure6 = true;            // draw the best run of each approach
  Figure6Map figure6_map = Figure6Map::Evolution;
  ReplayPages replays = ReplayPages::Write;
  double success_threshold = 100.0;  // "still above" in the robustness table
  Feedback feedback;                 // what goes to stderr while the trials run
};

// The trials in which the evolution scored a run's best genome, from generation_trials() (the
// function the evolution used) with the run's config.toml ([fitness] trials, trial_seeds, map,
// map_seed), its seed and the best genome's stage, generation and terrain that summary.json
// records. For run folders of older snakebots (no best_generation in summary.json): the terrain
// of the first stats.csv row reaching the best fitness, with their only policies, "stage" and
// "fixed".
struct EvolutionTrial {
  TrialSpec trial;                // the first of `trials` (Figure 6 draws it)
  std::vector<TrialSpec> trials;  // every trial whose aggregate was the genome's fitness
  FitnessAggregate aggregate = FitnessAggregate::Mean;
  int stage = 2;
  int generation = 0;         // of that stage
  int trials_per_genome = 1;  // [fitness] trials: with more, fitness aggregated several trials
};

// Empty when the run folder cannot tell (no best recorded, no stats.csv row with the best
// fitness). InputError naming file, line and key for a bad config.toml, or when summary.json's
// recorded trials disagree with what its config gives.
std::optional<EvolutionTrial> evolution_trial(const RunFolder& run);

// One trial for the report to run: a genome (alive for the call), the simulation settings of the
// run that evolved it, and the trial.
struct ReportJob {
  const Genome* genome = nullptr;
  const SimDef* def = nullptr;
  TrialSpec trial;
};

// The report's trials, each with the SimDef of the run that evolved its genome: the jobs with the
// served SimDef go through the cluster's BatchEvaluator (all at once, so that `snakebot report`
// under mpirun spreads them), the others run here, one InProcessEvaluator per SimDef. Genomes are
// checked with best_genome_rules().
class ReportEvaluator {
 public:
  // Every trial in this process.
  ReportEvaluator() = default;
  // Trials with SimDef `served` through `served_evaluator`, which must outlive this object.
  ReportEvaluator(BatchEvaluator& served_evaluator, const SimDef& served)
      : served_evaluator_(&served_evaluator), served_(served) {}
  // The results in the order of `jobs`. RuntimeFailure if the trials were stopped. With
  // `progress` shown, the jobs go in batches of a few per job slot, each counted on it.
  std::vector<TrialResult> evaluate(const std::vector<ReportJob>& jobs,
                                    const Feedback& feedback = {}, Progress* progress = nullptr);

 private:
  BatchEvaluator& local_evaluator(const SimDef& def);

  BatchEvaluator* served_evaluator_ = nullptr;
  SimDef served_;
  std::vector<std::pair<SimDef, std::unique_ptr<BatchEvaluator>>> local_;
};

// The rules best.xml files are read with: any valid genome, sensing allowed, generous limits
// (GT's genomes may be larger than the default limits allow).
GenomeRules best_genome_rules();

struct BestGenomes {
  std::vector<BestOfRun> genomes;     // of finished runs, in experiment order
  std::vector<std::string> problems;  // best.xml files that could not be read, with the reason
};

// Reads best.xml of every finished run (any valid genome: sensing allowed, generous limits).
BestGenomes read_best_genomes(const ExperimentFolder& ex);

// The SimDef a run was evolved with: [physics], [scene] and [controller] of its config.toml
// (defaults where absent). Throws InputError naming file, line and key.
SimDef run_sim_def(const RunFolder& run);

// The unseen trial `t` as a trial of the rough corridor.
TrialSpec unseen_corridor_trial(const UnseenTrial& t);

// A recorded trial as a Figure 6 panel named `name` with `title`: the centre of mass and segment 7
// seen from above, over the trial's map (walls, tall boxes, the rough terrain's boxes), with the
// exit and the line of fitness 100. The area shown: in the corridor the corridor itself, from its
// closed end to 0.3 m beyond its exit (a bot that leaves it is cut at the edge); on the plain the
// path's own extent.
TrajectoryPanel trajectory_panel(const std::string& name, const std::string& title,
                                 const ReplayTrial& trial);

// A run's best genome re-run in the trial(s) that scored it (`snakebot eval --run`).
struct BestRerun {
  Genome genome;                     // the run's best.xml
  double recorded = 0.0;             // the fitness the run recorded (summary.json best_fitness)
  EvolutionTrial evolved;            // the trial(s), by evolution_trial()
  SimDef def;                        // the run's simulation settings (run_sim_def)
  std::vector<TrialResult> results;  // one per evolved.trials, in order
  double rerun = 0.0;                // results' fitness combined by evolved.aggregate
};

// Reads the run folder `dir` and re-runs its best genome in evolution_trial()'s trials through
// `evaluator` (in this process without one), with the run's simulation settings. InputError naming
// the folder when it is not a run folder, its files are unreadable, it has no corridor-stage best
// genome yet (no summary.json or best.xml, or still in stage 1), or stats.csv has no row with the
// recorded best fitness.
BestRerun rerun_best_genome(const std::filesystem::path& dir, ReportEvaluator& evaluator);
BestRerun rerun_best_genome(const std::filesystem::path& dir);

// `snakebot replay --run DIR --trial K`'s page: rerun_best_genome(), then its trial `trial`
// (0-based) run once more, recorded, with the page's title (DIR/best.xml) and subtitle (the run,
// generation, scene, seed and recorded fitness).
struct RunReplay {
  BestRerun rerun;
  ReplayTrial page;
  std::size_t trial = 0;
  std::string which;        // "the trial", or "trial 1 (0..2) of the 3 trials"
  bool same_trial = false;  // the recorded trial gave the re-run's fitness and final pose
  bool identical = false;   // and the re-run gave the fitness the run recorded
};
// InputError as rerun_best_genome(), or when `trial` is not 0..the run's trials per genome − 1.
RunReplay replay_best_genome(const std::filesystem::path& dir, std::size_t trial,
                             ReportEvaluator& evaluator);
RunReplay replay_best_genome(const std::filesystem::path& dir, std::size_t trial);

// Everything the simulation adds to a report: best genomes (for the Eq. 1 check); for the best
// finished run of each approach its replay page (replay_best_genome(), trial 0) and Figure 6 (that
// trial, or the unseen map `options.figure6_map` says; each approach's panel and all of them
// stacked, fig6.png, on one x range); and the robustness table (its N trials per finished run
// through `evaluator`, in this process without one). Progress goes to stderr.
ReportExtras simulate_report_extras(const ExperimentFolder& ex,
                                    const std::filesystem::path& out_dir,
                                    const SimulationOptions& options, Rendering rendering,
                                    ReportEvaluator& evaluator);
ReportExtras simulate_report_extras(const ExperimentFolder& ex,
                                    const std::filesystem::path& out_dir,
                                    const SimulationOptions& options, Rendering rendering);

}  // namespace snakebot::report
