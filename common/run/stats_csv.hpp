// stats.csv of a run folder (docs/formats.md "The run folder"): a header, then one row per
// evaluated generation. evolve writes it; the report, `snakebot status` and a resumed run read it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/genome/stage.hpp"
#include "common/trial/trial_spec.hpp"

namespace snakebot {

inline constexpr const char* kStatsFile = "stats.csv";

// Times in run-folder files (stats.csv, summary.json) are published to the millisecond (finer is
// clock noise): the nearest multiple of 0.001 s. The writers write any double exactly; the run
// rounds.
double round_to_milliseconds(double seconds);

// Trials that scored fitness 0 for a reason worth seeing, and offspring whose operator gave up
// (master/breeding.hpp's BreedingStats): of one generation in stats.csv, summed over the run in
// summary.json.
struct Incidents {
  std::uint64_t unstable_trials = 0;     // simulated trials that ended Unstable
  std::uint64_t escaped_trials = 0;      // ... that ended Escaped (a segment out of the corridor)
  std::uint64_t crossover_give_ups = 0;  // crossovers that returned the first parent unchanged
  std::uint64_t mutation_give_ups = 0;   // mutations that left the offspring unchanged
  Incidents& operator+=(const Incidents& o);
  bool operator==(const Incidents&) const = default;
};

// The header this snakebot writes, and those of older ones (still read): before the
// generation's own figures, and before the incident columns too.
inline constexpr const char* kStatsHeader =
    "stage,generation,evaluations,simulations,best,mean,median,std,mean_tree_size,rough,"
    "wall_seconds,unstable_trials,escaped_trials,crossover_give_ups,mutation_give_ups,"
    "generation_evaluations,generation_simulations,worst,distinct_genomes,mean_tree_depth";
inline constexpr const char* kStatsHeaderWithoutFigures =
    "stage,generation,evaluations,simulations,best,mean,median,std,mean_tree_size,rough,"
    "wall_seconds,unstable_trials,escaped_trials,crossover_give_ups,mutation_give_ups";
inline constexpr const char* kStatsHeaderWithoutIncidents =
    "stage,generation,evaluations,simulations,best,mean,median,std,mean_tree_size,rough,"
    "wall_seconds";

// A generation's own figures in stats.csv: what it cost (not cumulative) and the population's
// spread, diversity and shape.
struct GenerationFigures {
  std::uint64_t evaluations = 0;  // (genome, trial) fitness values this generation used
  std::uint64_t simulations = 0;  // trials simulated for it (the others were known)
  double worst = 0;               // the population's lowest fitness
  std::uint64_t distinct_genomes =
      0;                       // genomes of different identity (common/genome/genome_key.hpp)
  double mean_tree_depth = 0;  // levels per tree, over both trees of every genome
  bool operator==(const GenerationFigures&) const = default;
};

struct StatsRow {
  Stage stage = Stage::Sensing;
  std::uint32_t generation = 0;   // from 0 within each stage
  std::uint64_t evaluations = 0;  // (genome, trial) fitness values used so far, cumulative
  std::uint64_t simulations = 0;  // trials simulated so far (the others were known), cumulative
  double best = 0, mean = 0, median = 0, std_dev = 0;  // of the population's fitness
  double mean_tree_size = 0;                           // nodes per tree
  Terrain terrain = Terrain::Smooth;                   // column "rough": 1 for Rough
  double wall_seconds = 0;  // since the run started, summed over sessions, s
  // This generation's; none in rows of an older snakebot (empty cells under the new header).
  std::optional<Incidents> incidents;
  // This generation's; none in rows of an older snakebot (empty cells under the new header).
  std::optional<GenerationFigures> figures = std::nullopt;
  bool operator==(const StatsRow&) const = default;
};

// One row as a CSV line (with its '\n'); doubles in shortest round-trip form.
std::string format_stats_row(const StatsRow& row);
// The header line and every row.
std::string format_stats_csv(const std::vector<StatsRow>& rows);
// Reads stats.csv text: the header must be kStatsHeader, kStatsHeaderWithoutFigures or
// kStatsHeaderWithoutIncidents. InputError "source:line: ..." naming the column and what it
// must be.
std::vector<StatsRow> parse_stats_csv(const std::string& text, const std::string& source);
// Reads rows without a header (a checkpoint's copy), each of any of the three column counts.
std::vector<StatsRow> parse_stats_rows(const std::string& text, const std::string& source);
// Sums the rows' incidents; none if a row has none (a run begun by an older snakebot).
std::optional<Incidents> total_incidents(const std::vector<StatsRow>& rows);

// Rewrites DIR/stats.csv atomically. RuntimeFailure if it cannot be written.
void write_stats(const std::filesystem::path& dir, const std::vector<StatsRow>& rows);
// DIR/stats.csv's rows. InputError naming the file when missing or malformed.
std::vector<StatsRow> read_stats(const std::filesystem::path& dir);

}  // namespace snakebot
