// What a run records about itself as it goes: the log (console and DIR/log.txt), a stats.csv row
// per generation, best.xml when the best improves, hall_of_fame.xml when it changes, and
// summary.json's content. The files' forms
// are common/run/run_folder.hpp's; this decides what goes into them.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "common/base/sample_summary.hpp"
#include "common/run/checkpoint.hpp"
#include "common/run/run_summary.hpp"
#include "common/run/stats_csv.hpp"
#include "common/trial/batch_evaluator.hpp"
#include "master/run_config.hpp"

namespace snakebot {

// The run's log: every line to stdout and to DIR/log.txt (appended), flushed at once.
std::shared_ptr<spdlog::logger> open_run_log(const std::string& dir);

// The figures of the generation `population` holds, just evaluated: `g` is its fitness summary,
// `evaluations` and `simulations` what evaluating it took.
GenerationFigures generation_figures(const std::vector<Genome>& population, const SampleSummary& g,
                                     std::uint64_t evaluations, std::uint64_t simulations);

// The stats.csv row of the generation `s` holds, just evaluated: its fitness summary `g`, the
// population's mean tree size, the generation's incidents (breeding's give-ups, its trials'
// unstable and escaped counts) and its own figures.
StatsRow stats_row(const CheckpointState& s, const SampleSummary& g, double mean_tree_size,
                   const Incidents& incidents, const GenerationFigures& figures);

// If the best genome of the generation `s` holds beats the stage's best so far (or there is
// none yet), makes it the best (genome, fitness, generation, terrain) and writes best.xml and
// best.txt into `dir`. True if it did.
bool record_best(const std::string& dir, CheckpointState& s);

// The empty hall of fame of a run of `config` (run.hall_of_fame entries per stage).
HallOfFame new_hall_of_fame(const RunConfig& config);

// Adds the generation `s` holds, just evaluated on the trials of its stage, generation and
// terrain, to its hall of fame (which it must have), and writes hall_of_fame.xml into `dir` if
// the hall changed. True if it did.
bool record_hall_of_fame(const std::string& dir, const RunConfig& config, CheckpointState& s);

// This session's processes: the master's CPU time since the session began (s) and its peak
// memory (MiB), and the worker ranks' use as they last reported it (their CPU since the session
// began: usage_since()).
struct SessionUsage {
  int ranks = 1;  // the master included
  double master_cpu_seconds = 0;
  double master_peak_rss_mib = 0;
  std::vector<RankUsage> workers;
};

// The worker ranks' use in `now` counted from `start` (their last reports when the session began):
// CPU seconds minus the same rank's in `start` (none there: all of it), peak memory as it is.
// Worker processes outlive a run (an experiment's runs one after another), so this is the run's.
std::vector<RankUsage> usage_since(const std::vector<RankUsage>& now,
                                   const std::vector<RankUsage>& start);

// Puts `u` into summary.json's content: ranks, the master's figures, one entry per worker rank
// (nothing for a rank that has not replied).
void set_session_usage(RunSummary& r, const SessionUsage& u);

// summary.json's content for the run of `config` in state `s`: `status`, this session's `usage`,
// and `incidents` summed over the run's stats rows (none when a row lacks them: a run of an older
// snakebot).
RunSummary run_summary(const RunConfig& config, const CheckpointState& s, RunStatus status,
                       const SessionUsage& usage, const std::optional<Incidents>& incidents);

// "1h02m" or "3m07s"; "?" for a negative or non-finite time in s.
std::string duration_text(double seconds);

}  // namespace snakebot
