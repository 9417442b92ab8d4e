// summary.json of a run folder (docs/formats.md "The run folder"): the run so far, or at its end.
// evolve writes it; the report, `snakebot status`, `eval --run` and the experiment read it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/genome/stage.hpp"
#include "common/run/run_status.hpp"
#include "common/run/stats_csv.hpp"
#include "common/trial/trial_spec.hpp"

namespace snakebot {

inline constexpr const char* kSummaryFile = "summary.json";

// The trials that scored the best genome: what a re-run needs to give its fitness back exactly.
struct BestTrials {
  Stage stage = Stage::Sensing;
  std::uint32_t generation = 0;  // of that stage
  SceneSpec scene;               // kind, terrain, map seed
  std::vector<std::uint64_t> trial_seeds;
  bool operator==(const BestTrials&) const = default;
};

// Keys in optionals are absent from the summary.json files of older snakebots.
struct RunSummary {
  RunStatus status = RunStatus::Running;
  std::string approach;  // canonical | seeding | gt
  std::uint64_t seed = 0;
  double best_fitness = 0;  // the corridor stage's best so far; 0 while in stage 1
  Stage stage = Stage::Sensing;
  std::uint32_t generation = 0;
  std::uint64_t evaluations = 0;
  std::uint64_t simulations = 0;
  double wall_seconds = 0;  // of all sessions, s
  bool reached_target = false;
  double master_cpu_seconds = 0;                 // this session's CPU time of the master process, s
  int ranks = 1;                                 // MPI ranks of this session
  std::optional<std::uint64_t> unstable_trials;  // Incidents summed over the run
  std::optional<std::uint64_t> escaped_trials;
  std::optional<std::uint64_t> crossover_give_ups;
  std::optional<std::uint64_t> mutation_give_ups;
  std::optional<std::uint64_t> pool_size;     // gp.pool_size of a two-stage approach (0: canonical)
  std::optional<std::uint64_t> pool_genomes;  // distinct genomes in the pool
  std::optional<BestTrials> best_trials;      // of the genome in best.xml, once there is one
  // This session's processes, to size jobs: the master's peak memory, and each worker rank's
  // (index 0 = rank 1) peak memory and CPU time as of its last reply, nothing for a rank not
  // heard from (both lists empty when the trials ran in the master's process).
  std::optional<double> master_peak_rss_mib;
  std::vector<std::optional<double>> worker_peak_rss_mib;
  std::vector<std::optional<double>> worker_cpu_seconds;
  bool operator==(const RunSummary&) const = default;
};

// Sets the four incident totals (or clears them).
void set_incidents(RunSummary& s, const std::optional<Incidents>& totals);

// summary.json text: one key per line, arrays on one line, doubles in shortest round-trip form.
std::string format_summary(const RunSummary& s);
// Reads summary.json text. InputError naming `source`, the line of a syntax error, or the key
// and what it must be (a missing, unknown, mistyped or out-of-range key).
RunSummary parse_summary(const std::string& text, const std::string& source);
// Writes DIR/summary.json atomically.
void write_summary(const std::filesystem::path& dir, const RunSummary& s);
// DIR/summary.json, or nothing if there is none yet; InputError if it cannot be read.
std::optional<RunSummary> read_summary(const std::filesystem::path& dir);

}  // namespace snakebot
