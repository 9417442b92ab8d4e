// Robustness (the paper's qualitative "re-run on maps with differently arranged obstacles", made
// quantitative): every best-of-run genome re-evaluated on N unseen corridor maps with unseen trial
// seeds, some of them with the tall boxes rearranged, summarised per approach. The trials run
// through the caller's BatchEvaluator, each with its genome's own SimDef (moved boxes for a
// rearranged trial), so this part does not depend on the worker.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/genome/genome.hpp"
#include "common/trial/batch_evaluator.hpp"
#include "common/trial/sim_def.hpp"
#include "common/trial/trial_spec.hpp"
#include "report/progress.hpp"

namespace snakebot::report {

// The best genome of one finished run.
struct BestOfRun {
  std::string approach;
  int run = 0;
  Genome genome;
};

// Where the two groups of tall boxes stand in an unseen trial. Only the groups' places along the
// corridor and their walls change; box count, widths, protrusion and height stay the run's.
enum class BoxArrangement : std::uint8_t {
  AsEvolved,     // where the run's SimDef puts them: group 1 on the left wall, group 2 on the right
  SidesSwapped,  // the same spans, walls exchanged: the first group (0.40..0.55 of the way in the
                 // paper's corridor) on the right wall, the second (0.70..0.833) on the left
  Shifted,       // each group on its own wall, both moved toward the start by the first group's
                 // length (0.15 of the way: 0.25..0.40 and 0.55..0.683), never before the way's
                 // start; backward, so that both are still passed below fitness 100
};
// "as evolved", "sides swapped", "shifted".
std::string_view name(BoxArrangement a);

// One unseen trial: a corridor map seed and a trial seed never used by evolution, and the tall
// boxes' arrangement.
struct UnseenTrial {
  int index = 0;  // 0 .. N−1
  std::uint64_t map_seed = 0;
  std::uint64_t trial_seed = 0;
  BoxArrangement arrangement = BoxArrangement::AsEvolved;
  bool operator==(const UnseenTrial&) const = default;
};

// The arrangement rule for trial `index` of `trials` of which `rearranged` are rearranged: the
// first trials − rearranged are as evolved (map 0, Figure 6's unseen map, stays so unless all
// are rearranged); the last `rearranged` alternate, sides swapped first: trial
// trials − rearranged + j is SidesSwapped for even j, Shifted for odd j. With 10 and 5: 0..4 as
// evolved, 5, 7, 9 sides swapped, 6, 8 shifted.
BoxArrangement arrangement_of(int index, int trials, int rearranged);

// How many of `trials` unseen trials the report rearranges unless told: half, rounded down.
int default_rearranged(int trials);

// The N unseen trials derived from `report_seed`: map and trial seeds come from derive_seed
// (report_seed, stage 3, generation 0, index i, MapSeed / TrialSeeds), whatever the arrangement.
// Stage 3 is used by no evolution, so these maps and seeds are unseen by construction. The last
// `rearranged` get their boxes rearranged (arrangement_of()); InputError unless 0 ≤ rearranged ≤ n.
std::vector<UnseenTrial> unseen_trials(std::uint64_t report_seed, int n, int rearranged = 0);

// `def` with its tall boxes arranged as `a` says (AsEvolved: `def` itself). Only
// SceneDef::group{1,2}_{start,end}_way change.
SimDef arranged_sim_def(const SimDef& def, BoxArrangement a);

// One re-evaluation: genome `genome` (an index into the genomes given) in an unseen trial.
struct RobustnessJob {
  std::size_t genome = 0;
  UnseenTrial trial;
};

// Every (genome, trial) pair of `genomes` genomes on `trials`, genome by genome: one batch, so
// that the caller's evaluator can spread it over workers.
std::vector<RobustnessJob> robustness_jobs(std::size_t genomes,
                                           const std::vector<UnseenTrial>& trials);

// The fitness of every genome in every trial, result[g][t], from the fitness of
// robustness_jobs(genomes, trials)'s jobs in their order. RuntimeFailure if `fitness` has
// another number of values.
std::vector<std::vector<double>> fitness_by_genome(std::size_t genomes,
                                                   const std::vector<UnseenTrial>& trials,
                                                   const std::vector<double>& fitness);

// An unseen trial as a trial of the rough corridor.
TrialSpec unseen_corridor_trial(const UnseenTrial& t);

// The fitness of every genome in every trial (fitness_by_genome()'s form): robustness_jobs()
// through `evaluator` in one batch, genome g with the simulation settings `defs[g]` (its boxes
// moved as the trial's arrangement says), counted on a progress line "report: robustness".
// RuntimeFailure if the trials were stopped.
std::vector<std::vector<double>> rerun_on_unseen_trials(const std::vector<BestOfRun>& genomes,
                                                        const std::vector<const SimDef*>& defs,
                                                        const std::vector<UnseenTrial>& trials,
                                                        BatchEvaluator& evaluator,
                                                        const Feedback& feedback);

struct RobustnessRow {
  std::string approach;
  int genomes = 0;
  int trials = 0;              // genomes × trials per genome
  double mean = 0.0;           // over all trials of all genomes
  double min = 0.0;            // the worst single trial
  double mean_of_worst = 0.0;  // mean over genomes of each genome's worst trial
  double share_above = 0.0;    // share of trials with fitness > threshold, 0..1
  // The mean over the trials of each arrangement, and how many there are (0: none, mean 0).
  int trials_as_evolved = 0;
  double mean_as_evolved = 0.0;
  int trials_rearranged = 0;  // sides swapped and shifted
  double mean_rearranged = 0.0;
  int trials_sides_swapped = 0;
  double mean_sides_swapped = 0.0;
  int trials_shifted = 0;
  double mean_shifted = 0.0;
};

// Per approach (in order of first appearance), from fitness_by_genome()'s result on `trials`.
std::vector<RobustnessRow> robustness_table(const std::vector<BestOfRun>& genomes,
                                            const std::vector<UnseenTrial>& trials,
                                            const std::vector<std::vector<double>>& fitness,
                                            double threshold);

// One run's robust value: the mean fitness of its best genome over the unseen trials, the
// number Table 2 gives beside the run's best-of-run fitness.
struct RunRobustValue {
  std::string approach;
  int run = 0;
  int trials = 0;     // unseen trials the mean is over (K)
  double mean = 0.0;  // fitness, mean over those trials
};

// The robust value of every genome re-evaluated (fitness_by_genome()'s result), in the genomes'
// order; genomes without a trial are left out.
std::vector<RunRobustValue> robust_values(const std::vector<BestOfRun>& genomes,
                                          const std::vector<std::vector<double>>& fitness);

std::string robustness_markdown(const std::vector<RobustnessRow>& rows, double threshold);
std::string robustness_csv(const std::vector<RobustnessRow>& rows);

// Which trials have which arrangement, for the report: "maps 0–4 as evolved; 5, 7, 9 sides
// swapped; 6, 8 shifted".
std::string arrangements_text(const std::vector<UnseenTrial>& trials);

}  // namespace snakebot::report
