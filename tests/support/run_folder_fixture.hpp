// Run folders for tests, written by the real writers (common/run/run_folder.hpp) with the real
// config format (the effective config evolve writes). Needs snakebot_master (the run config).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/base/config_reader.hpp"
#include "common/run/effective_config.hpp"
#include "common/run/run_summary.hpp"
#include "common/run/stats_csv.hpp"
#include "master/run_config.hpp"

namespace snakebot::testing {

// config.toml as evolve writes it: the defaults with `overrides` ("dotted.key=value", as --set).
inline std::string run_config_text(const std::vector<std::string>& overrides) {
  toml::table t;
  for (const std::string& o : overrides)
    apply_override(t, o);
  return config_text(read_run_config(t, "test overrides"));
}

// A summary of a corridor-stage run (no best_trials: the stats rows tell the best's trials).
inline RunSummary corridor_summary(double best_fitness, std::uint32_t generation,
                                   RunStatus status = RunStatus::Finished) {
  RunSummary s;
  s.status = status;
  s.approach = "gt";
  s.best_fitness = best_fitness;
  s.stage = Stage::Sensing;
  s.generation = generation;
  return s;
}

// A stats row with the given best; the other statistics are what the test does not look at.
inline StatsRow stats_row(Stage stage, std::uint32_t generation, double best,
                          Terrain terrain = Terrain::Smooth) {
  StatsRow r;
  r.stage = stage;
  r.generation = generation;
  r.best = best;
  r.terrain = terrain;
  r.incidents = Incidents{};
  return r;
}

// DIR/summary.json, stats.csv and config.toml.
inline void write_run_folder(const std::filesystem::path& dir, const RunSummary& summary,
                             const std::vector<StatsRow>& rows,
                             const std::vector<std::string>& config_overrides = {}) {
  std::filesystem::create_directories(dir);
  write_summary(dir, summary);
  write_stats(dir, rows);
  write_config_toml(dir, run_config_text(config_overrides));
}

// DIR/stats.csv with every wall_seconds 0: what two runs of the same config must agree on.
inline std::string stats_without_wall(const std::filesystem::path& dir) {
  std::vector<StatsRow> rows = read_stats(dir);
  for (StatsRow& r : rows)
    r.wall_seconds = 0;
  return format_stats_csv(rows);
}

// DIR/summary.json without what belongs to the session's processes (wall and CPU times, ranks,
// memory): what two runs of the same config must agree on.
inline RunSummary summary_without_processes(const std::filesystem::path& dir) {
  RunSummary s = *read_summary(dir.string());
  s.wall_seconds = 0;
  s.master_cpu_seconds = 0;
  s.ranks = 1;
  s.master_peak_rss_mib.reset();
  s.worker_peak_rss_mib.clear();
  s.worker_cpu_seconds.clear();
  return s;
}

}  // namespace snakebot::testing
