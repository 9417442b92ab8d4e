#include "master/run_records.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_sinks.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "common/genome/genome_key.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/run/best_files.hpp"
#include "common/run/run_summary.hpp"
#include "common/run/stats_csv.hpp"
#include "common/trial/evolution_trials.hpp"
#include "master/selection.hpp"
#include "master/shape_statistics.hpp"

namespace snakebot {

std::shared_ptr<spdlog::logger> open_run_log(const std::string& dir) {
  auto console = std::make_shared<spdlog::sinks::stdout_sink_mt>();
  auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(
      (std::filesystem::path(dir) / "log.txt").string());
  auto log = std::make_shared<spdlog::logger>("snakebot", spdlog::sinks_init_list{console, file});
  log->set_pattern("[%Y-%m-%d %H:%M:%S] %v");
  log->flush_on(spdlog::level::info);
  return log;
}

GenerationFigures generation_figures(const std::vector<Genome>& population, const SampleSummary& g,
                                     std::uint64_t evaluations, std::uint64_t simulations) {
  // Identity as evaluation reuses results by it: the key of the canonical XML.
  std::set<GenomeKey> distinct;
  for (const Genome& genome : population)
    distinct.insert(genome_key(genome_to_xml(genome)));
  return GenerationFigures{evaluations, simulations, g.min, distinct.size(),
                           population_shape(population).mean_tree_depth};
}

StatsRow stats_row(const CheckpointState& s, const SampleSummary& g, double mean_tree_size,
                   const Incidents& incidents, const GenerationFigures& figures) {
  return StatsRow{s.stage,
                  s.generation,
                  s.evaluations,
                  s.simulations,
                  g.max,
                  g.mean,
                  g.median,
                  g.std_dev,
                  mean_tree_size,
                  s.terrain,
                  round_to_milliseconds(s.wall_seconds),
                  incidents,
                  figures};
}

bool record_best(const std::string& dir, CheckpointState& s) {
  const std::size_t best_i = elite_indices(s.fitness, 1).front();
  if (s.best && s.fitness[best_i] <= s.best_fitness) return false;
  s.best = s.population[best_i];
  s.best_fitness = s.fitness[best_i];
  s.best_generation = s.generation;
  s.best_terrain = s.terrain;  // the terrain that scored it, before the curriculum may switch
  write_best(dir, *s.best, s.best_fitness);
  return true;
}

HallOfFame new_hall_of_fame(const RunConfig& config) {
  HallOfFame hall;
  hall.size = config.hall_of_fame;
  hall.aggregate = config.aggregate;
  return hall;
}

bool record_hall_of_fame(const std::string& dir, const RunConfig& config, CheckpointState& s) {
  // The terrain that scored the generation, before the curriculum may switch.
  const GenerationTrials trials =
      generation_trials(config.seed, config.trial_policy(), s.stage, s.generation, s.terrain);
  if (!s.hall_of_fame->add_generation(s.stage, s.generation, s.population, s.fitness, trials))
    return false;
  write_hall_of_fame(dir, *s.hall_of_fame);
  return true;
}

std::vector<RankUsage> usage_since(const std::vector<RankUsage>& now,
                                   const std::vector<RankUsage>& start) {
  std::vector<RankUsage> out = now;
  for (RankUsage& w : out) {
    const auto before = std::find_if(start.begin(), start.end(),
                                     [&](const RankUsage& s) { return s.rank == w.rank; });
    if (before != start.end())
      w.usage.cpu_seconds = std::max(0.0, w.usage.cpu_seconds - before->usage.cpu_seconds);
  }
  return out;
}

void set_session_usage(RunSummary& r, const SessionUsage& u) {
  r.ranks = u.ranks;
  r.master_cpu_seconds = round_to_milliseconds(u.master_cpu_seconds);
  r.master_peak_rss_mib = u.master_peak_rss_mib;
  const std::size_t workers = static_cast<std::size_t>(std::max(u.ranks - 1, 0));
  r.worker_peak_rss_mib.assign(workers, std::nullopt);
  r.worker_cpu_seconds.assign(workers, std::nullopt);
  for (const RankUsage& w : u.workers) {
    if (w.rank < 1 || static_cast<std::size_t>(w.rank) > workers) continue;
    const auto at = static_cast<std::size_t>(w.rank - 1);
    r.worker_peak_rss_mib[at] = w.usage.peak_rss_mib;
    r.worker_cpu_seconds[at] = round_to_milliseconds(w.usage.cpu_seconds);
  }
}

RunSummary run_summary(const RunConfig& config, const CheckpointState& s, RunStatus status,
                       const SessionUsage& usage, const std::optional<Incidents>& incidents) {
  RunSummary r;
  r.status = status;
  r.approach = std::string(approach_name(config.approach));
  r.seed = config.seed;
  r.best_fitness = s.stage == Stage::Sensing ? s.best_fitness : 0.0;
  r.stage = s.stage;
  r.generation = s.generation;
  r.evaluations = s.evaluations;
  r.simulations = s.simulations;
  r.wall_seconds = round_to_milliseconds(s.wall_seconds);
  r.reached_target = s.stage == Stage::Sensing && s.best_fitness >= config.target_fitness;
  set_session_usage(r, usage);
  // The stats rows (kept in the checkpoint) hold every generation's: the totals survive resume.
  set_incidents(r, incidents);
  r.pool_size = config.approach == Approach::Canonical ? 0 : config.gp.pool_size;
  r.pool_genomes = s.pool.size();
  if (s.best) {
    const GenerationTrials t = generation_trials(config.seed, config.trial_policy(), s.stage,
                                                 s.best_generation, s.best_terrain);
    r.best_trials = BestTrials{s.stage, s.best_generation, t.scene, t.trial_seeds};
  }
  return r;
}

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  char buf[32];
  const long t = std::lround(seconds);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  return buf;
}

}  // namespace snakebot
