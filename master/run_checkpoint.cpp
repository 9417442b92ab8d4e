#include "master/run_checkpoint.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "common/config_reader.hpp"
#include "common/effective_config.hpp"
#include "common/errors.hpp"
#include "common/genome_key.hpp"
#include "common/genome_rules.hpp"
#include "common/genome_xml.hpp"
#include "common/parse_number.hpp"
#include "common/stats_csv.hpp"
#include "common/text_file.hpp"
#include "master/stage_policy.hpp"

namespace snakebot {

namespace fs = std::filesystem;

void check_run_to_resume(const std::string& dir) {
  const std::string how =
      "--resume takes the folder of a run, the --out of `snakebot evolve --config FILE --out DIR`";
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) throw InputError(dir + ": no such folder; " + how);
  if (!fs::is_directory(status)) throw InputError(dir + ": not a folder; " + how);
  if (fs::exists(fs::path(dir) / kCheckpointFile) ||
      fs::exists(fs::path(dir) / kPreviousCheckpointFile))
    return;
  const fs::path config = fs::path(dir) / kConfigFile;
  if (fs::is_regular_file(config) &&
      read_text_file(config.string()).rfind(std::string(kConfigHeader) + "\n", 0) == 0)
    throw InputError(dir +
                     ": the run has no checkpoint: it stopped before its first generation was "
                     "complete, so there is nothing to resume; start it again with: snakebot "
                     "evolve --config " +
                     config.string() + " --out " + dir);
  throw InputError(dir + ": not a run folder (no " + kCheckpointFile + "); " + how);
}

namespace {

// checkpoint.xml, or checkpoint.prev.xml when it is damaged and `fallback` allows it (saying so
// on stderr when `say` is Say).
enum class SayFallback { Quiet, Say };
CheckpointState read_checkpoint_to_resume(const std::string& dir, CheckpointFallback fallback,
                                          SayFallback say, std::string* read_from = nullptr) {
  const std::string current = (fs::path(dir) / kCheckpointFile).string();
  const std::string previous = (fs::path(dir) / kPreviousCheckpointFile).string();
  if (!fs::exists(current) && !fs::exists(previous))
    throw InputError(dir + ": no checkpoint to resume from (is it a run folder?)");
  try {
    CheckpointState cp = read_checkpoint(current);
    if (read_from != nullptr) *read_from = current;
    return cp;
  } catch (const InputError& e) {
    if (fallback == CheckpointFallback::Never)
      throw InputError(std::string(e.what()) +
                       " (add --fallback-previous to resume from checkpoint.prev.xml)");
    if (say == SayFallback::Say)
      std::fprintf(stderr, "snakebot: %s\nsnakebot: falling back to %s, as asked\n", e.what(),
                   previous.c_str());
  }
  CheckpointState cp = read_checkpoint(previous);
  if (read_from != nullptr) *read_from = previous;
  return cp;
}

}  // namespace

void check_checkpoint(const CheckpointState& cp, const RunConfig& c, const std::string& source) {
  const auto fail = [&](const std::string& what) {
    throw InputError(source + ": " + what +
                     " (a checkpoint edited by hand, or not this run's: resume from "
                     "checkpoint.prev.xml with --fallback-previous, or start the run again)");
  };
  const auto count = [](std::size_t n) { return std::to_string(n); };
  const auto fitness_ok = [](double f) { return std::isfinite(f) && f >= 0; };
  const std::string at = "stage " + std::to_string(stage_number(cp.stage));

  if (cp.stage == Stage::Locomotion && first_stage(c) == Stage::Sensing)
    fail("<state> stage 1 in a run that has only stage 2 (" +
         std::string(c.approach == Approach::Canonical ? "canonical GP"
                                                       : "seeded from run.seed_pool") +
         ")");
  const std::uint32_t cap = stage_cap(c, cp.stage);
  if (cp.generation >= cap)
    fail("<state> generation " + std::to_string(cp.generation) + " is past the " + at +
         " cap: its generations are 0.." + std::to_string(cap - 1));

  const Sensing sensing = stage_sensing(cp.stage);
  const GenomeRules rules{sensing, limits_for(c.gp, sensing)};
  if (cp.population.size() != c.gp.population_size)
    fail("<population> holds " + count(cp.population.size()) +
         " genomes, and gp.population_size is " + count(c.gp.population_size));
  for (std::size_t i = 0; i < cp.population.size(); ++i) {
    if (const auto why = check_genome(cp.population[i], rules))
      fail("<population> genome " + count(i) + " breaks the " + at + " rules: " + *why);
    if (!fitness_ok(cp.fitness[i]))
      fail("<population> genome " + count(i) + " has fitness " +
           excerpt(format_double(cp.fitness[i])) + ", not a finite number >= 0");
  }

  const bool pooled = cp.stage == Stage::Sensing && c.approach != Approach::Canonical;
  if (!pooled && !cp.pool.empty())
    fail("<pool> holds " + count(cp.pool.size()) + " genomes in " + at +
         (c.approach == Approach::Canonical ? " of canonical GP" : "") + ", where there is none");
  if (pooled && (cp.pool.empty() || cp.pool.size() > c.gp.pool_size))
    fail("<pool> holds " + count(cp.pool.size()) +
         " genomes; stage 2 of seeding and GT has 1 to gp.pool_size = " + count(c.gp.pool_size));
  // A pool file's genomes may sense: the pool is read with the stage-2 rules.
  const GenomeRules pool_rules{Sensing::On, c.gp.limits};
  for (std::size_t i = 0; i < cp.pool.size(); ++i) {
    if (const auto why = check_genome(cp.pool[i], pool_rules))
      fail("<pool> genome " + count(i) + ": " + *why);
    if (!fitness_ok(cp.pool_fitness[i]))
      fail("<pool> genome " + count(i) + " has fitness " +
           excerpt(format_double(cp.pool_fitness[i])) + ", not a finite number >= 0");
  }

  // Every generation records a best genome before its checkpoint.
  if (!cp.best) fail("<best> holds no genome");
  if (const auto why = check_genome(*cp.best, rules))
    fail("<best> genome breaks the " + at + " rules: " + *why);
  if (!fitness_ok(cp.best_fitness))
    fail("<state> best_fitness " + excerpt(format_double(cp.best_fitness)) +
         " is not a finite number >= 0");
  if (cp.best_generation > cp.generation)
    fail("<state> best_generation " + std::to_string(cp.best_generation) + " is after generation " +
         std::to_string(cp.generation));

  // Rough terrain only in stage 2, as the curriculum allows, and never back to smooth.
  const Terrain start = stage_start_terrain(c, cp.stage);
  const bool may_switch =
      cp.stage == Stage::Sensing && c.curriculum == Curriculum::RoughAfterThreshold;
  for (const auto& [key, terrain] :
       {std::pair{"terrain", cp.terrain}, std::pair{"best_terrain", cp.best_terrain}})
    if (terrain != start && !may_switch)
      fail(std::string("<state> ") + key + " " + std::string(name(terrain)) + " in " + at +
           " with fitness.curriculum = \"" + std::string(curriculum_name(c.curriculum)) + "\"");
  if (cp.terrain == Terrain::Smooth && cp.best_terrain == Terrain::Rough)
    fail("<state> terrain smooth after best_terrain rough (rough terrain stays once on)");

  if (cp.simulations > cp.evaluations)
    fail("<state> simulations " + std::to_string(cp.simulations) + " exceed evaluations " +
         std::to_string(cp.evaluations));
  if (!std::isfinite(cp.wall_seconds) || cp.wall_seconds < 0)
    fail("<state> wall_seconds is not a finite number >= 0");
  for (const CacheEntry& e : cp.cache)
    if (!std::isfinite(e.fitness)) fail("<cache> holds a fitness that is not finite");

  // The rows: one per generation so far, in order, the last one this checkpoint's generation.
  const std::vector<StatsRow> rows = parse_stats_rows(cp.stats_rows, source + " <stats>");
  Stage stage = first_stage(c);
  std::uint32_t generation = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const StatsRow& r = rows[i];
    const bool next_stage =
        i > 0 && stage == Stage::Locomotion && r.stage == Stage::Sensing && r.generation == 0;
    if (next_stage) {
      stage = Stage::Sensing;
      generation = 0;
    }
    if (r.stage != stage || r.generation != generation)
      fail("<stats> row " + count(i + 1) + " is stage " + std::to_string(stage_number(r.stage)) +
           " generation " + std::to_string(r.generation) + ", expected stage " +
           std::to_string(stage_number(stage)) + " generation " + std::to_string(generation));
    ++generation;
  }
  if (rows.empty() || rows.back().stage != cp.stage || rows.back().generation != cp.generation)
    fail("<stats> does not end with the row of " + at + " generation " +
         std::to_string(cp.generation));
  if (rows.back().evaluations != cp.evaluations || rows.back().simulations != cp.simulations)
    fail("<stats> last row counts " + std::to_string(rows.back().evaluations) +
         " evaluations and " + std::to_string(rows.back().simulations) + " simulations, <state> " +
         std::to_string(cp.evaluations) + " and " + std::to_string(cp.simulations));

  // The hall of fame (none in a checkpoint of a snakebot before it): entries of generations the
  // rows record, scored on the trials those generations had, as record_hall_of_fame() keeps it.
  if (!cp.hall_of_fame) return;
  const HallOfFame& hall = *cp.hall_of_fame;
  if (hall.size != c.hall_of_fame)
    fail("<hall_of_fame> size " + std::to_string(hall.size) + ", and run.hall_of_fame is " +
         std::to_string(c.hall_of_fame));
  if (hall.aggregate != c.aggregate)
    fail("<hall_of_fame> aggregate \"" + std::string(aggregate_name(hall.aggregate)) +
         "\", and fitness.aggregate is \"" + std::string(aggregate_name(c.aggregate)) + "\"");
  std::map<std::pair<std::uint32_t, std::uint32_t>, Terrain> scored_on;  // (stage, generation)
  for (const StatsRow& r : rows)
    scored_on[{stage_number(r.stage), r.generation}] = r.terrain;
  const auto place = [](Stage s, std::uint32_t g) { return std::pair{stage_number(s), g}; };
  if (hall.begins && !scored_on.contains(place(hall.begins->stage, hall.begins->generation)))
    fail("<hall_of_fame> begins at stage " + std::to_string(stage_number(hall.begins->stage)) +
         " generation " + std::to_string(hall.begins->generation) +
         ", which <stats> does not hold");
  std::map<Stage, std::set<GenomeKey>> keys;
  for (std::size_t i = 0; i < hall.entries.size(); ++i) {
    const HallOfFameEntry& e = hall.entries[i];
    const std::string what = "<hall_of_fame> entry " + count(i) + " (stage " +
                             std::to_string(stage_number(e.stage)) + " generation " +
                             std::to_string(e.generation) + ")";
    const auto row = scored_on.find(place(e.stage, e.generation));
    if (row == scored_on.end()) fail(what + " is of a generation <stats> does not hold");
    if (hall.begins &&
        place(e.stage, e.generation) < place(hall.begins->stage, hall.begins->generation))
      fail(what + " is older than the hall, which begins at stage " +
           std::to_string(stage_number(hall.begins->stage)) + " generation " +
           std::to_string(hall.begins->generation));
    if (e.index >= c.gp.population_size)
      fail(what + " has index " + std::to_string(e.index) + ", past gp.population_size " +
           count(c.gp.population_size));
    const Sensing entry_sensing = stage_sensing(e.stage);
    if (const auto why =
            check_genome(e.genome, GenomeRules{entry_sensing, limits_for(c.gp, entry_sensing)}))
      fail(what + " breaks the rules of its stage: " + *why);
    const GenerationTrials t =
        generation_trials(c.seed, c.trial_policy(), e.stage, e.generation, row->second);
    if (t.scene != e.scene || t.trial_seeds != e.trial_seeds)
      fail(what + " records other trials than the ones that generation was scored on");
    if (!keys[e.stage].insert(genome_key(genome_to_xml(e.genome))).second)
      fail(what + " holds a genome an earlier entry of its stage holds (entries are distinct)");
  }
  // Each stage's best is the hall's entry 0 of the stage, unless the hall began in this stage.
  if (!hall.begins || hall.begins->stage != cp.stage) {
    const std::vector<HallOfFameEntry> now = hall.of_stage(cp.stage);
    if (now.empty() || now.front().genome != *cp.best || now.front().fitness != cp.best_fitness ||
        now.front().generation != cp.best_generation ||
        now.front().scene.terrain != cp.best_terrain)
      fail("<hall_of_fame>'s best of " + at + " is not the <best> genome of <state>");
  }
  if (first_stage(c) == Stage::Locomotion && cp.stage == Stage::Sensing && !hall.begins &&
      hall.of_stage(Stage::Locomotion).empty())
    fail("<hall_of_fame> holds no genome of stage 1, which the run has done");
}

std::string checkpoint_config_text(const std::string& dir, CheckpointFallback fallback) {
  return read_checkpoint_to_resume(dir, fallback, SayFallback::Quiet).config_text;
}

CheckpointState checkpoint_to_resume(const RunConfig& config, const std::string& dir,
                                     CheckpointFallback fallback) {
  std::string cp_source;
  CheckpointState cp = read_checkpoint_to_resume(dir, fallback, SayFallback::Say, &cp_source);
  const std::string source = (fs::path(dir) / kCheckpointFile).string() + " (its config)";
  toml::table stored_table = parse_toml_text(cp.config_text, source);
  complete_legacy_config(stored_table, cp.config_text);
  const RunConfig stored = read_run_config(std::move(stored_table), source);
  const auto diffs = evolution_differences(stored.effective, config.effective);
  if (!diffs.empty()) {
    std::string list;
    for (const auto& d : diffs)
      list += "\n  " + d;
    throw InputError(dir + ": refusing to resume with a config that changes the evolution:" + list);
  }
  check_checkpoint(cp, config, cp_source);
  return cp;
}

CheckpointRotation RunCheckpoints::save(const CheckpointState& s) {
  const CheckpointRotation rotation = write_checkpoint(dir_, s);
  resumed_from(s);
  return rotation;
}

void RunCheckpoints::resumed_from(const CheckpointState& s) {
  last_ = Place{s.stage, s.generation};
}

}  // namespace snakebot
