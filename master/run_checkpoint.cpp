#include "master/run_checkpoint.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "common/base/config_reader.hpp"
#include "common/base/errors.hpp"
#include "common/base/parse_number.hpp"
#include "common/base/text_file.hpp"
#include "common/genome/genome_key.hpp"
#include "common/genome/genome_rules.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/run/effective_config.hpp"
#include "common/run/stats_csv.hpp"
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

namespace {

std::string count(std::size_t n) {
  return std::to_string(n);
}

bool fitness_ok(double f) {
  return std::isfinite(f) && f >= 0;
}

// (stage number, generation): the order of a run's generations.
std::pair<std::uint32_t, std::uint32_t> place(Stage s, std::uint32_t g) {
  return {stage_number(s), g};
}

// check_checkpoint()'s steps, each one part of the checkpoint against the run's config, in the
// order the messages come in.
class CheckpointCheck {
 public:
  CheckpointCheck(const CheckpointState& cp, const RunConfig& c, const std::string& source)
      : cp_(cp), c_(c), source_(source), at_("stage " + std::to_string(stage_number(cp.stage))) {}

  void stage_and_generation() const;
  void population() const;
  void pool() const;
  void best() const;
  void terrain() const;
  void counters() const;
  // The rows, checked: one per generation so far, in order, the last one this checkpoint's.
  std::vector<StatsRow> stats_rows() const;
  void hall_of_fame(const HallOfFame& hall, const std::vector<StatsRow>& rows) const;

 private:
  [[noreturn]] void fail(const std::string& what) const;
  // A finished run of stage 1 alone (run.stages = "stage1"): it keeps the pool it handed on.
  bool handed_pool() const {
    return cp_.stage == Stage::Locomotion && c_.stages == RunStages::Stage1 &&
           cp_.status == RunStatus::Finished;
  }
  void hall_entry(const HallOfFame& hall, std::size_t i,
                  const std::map<std::pair<std::uint32_t, std::uint32_t>, Terrain>& scored_on,
                  std::map<Stage, std::set<GenomeKey>>& keys) const;

  const CheckpointState& cp_;
  const RunConfig& c_;
  const std::string& source_;
  const std::string at_;  // "stage N", the checkpoint's stage
};

void CheckpointCheck::fail(const std::string& what) const {
  throw InputError(source_ + ": " + what +
                   " (a checkpoint edited by hand, or not this run's: resume from "
                   "checkpoint.prev.xml with --fallback-previous, or start the run again)");
}

void CheckpointCheck::stage_and_generation() const {
  if (cp_.stage == Stage::Locomotion && first_stage(c_) == Stage::Sensing)
    fail("<state> stage 1 in a run that has only stage 2 (" +
         std::string(c_.approach == Approach::Canonical ? "canonical GP"
                                                        : "seeded from run.seed_pool") +
         ")");
  const std::uint32_t cap = stage_cap(c_, cp_.stage);
  if (cp_.generation >= cap)
    fail("<state> generation " + std::to_string(cp_.generation) + " is past the " + at_ +
         " cap: its generations are 0.." + std::to_string(cap - 1));
}

void CheckpointCheck::population() const {
  const Sensing sensing = stage_sensing(cp_.stage);
  const GenomeRules rules{sensing, limits_for(c_.gp, sensing)};
  if (cp_.population.size() != c_.gp.population_size)
    fail("<population> holds " + count(cp_.population.size()) +
         " genomes, and gp.population_size is " + count(c_.gp.population_size));
  for (std::size_t i = 0; i < cp_.population.size(); ++i) {
    if (const auto why = check_genome(cp_.population[i], rules))
      fail("<population> genome " + count(i) + " breaks the " + at_ + " rules: " + *why);
    if (!fitness_ok(cp_.fitness[i]))
      fail("<population> genome " + count(i) + " has fitness " +
           excerpt(format_double(cp_.fitness[i])) + ", not a finite number >= 0");
  }
}

void CheckpointCheck::pool() const {
  const bool pooled =
      handed_pool() || (cp_.stage == Stage::Sensing && c_.approach != Approach::Canonical);
  if (!pooled && !cp_.pool.empty())
    fail("<pool> holds " + count(cp_.pool.size()) + " genomes in " + at_ +
         (c_.approach == Approach::Canonical ? " of canonical GP" : "") + ", where there is none");
  if (pooled && (cp_.pool.empty() || cp_.pool.size() > c_.gp.pool_size))
    fail("<pool> holds " + count(cp_.pool.size()) +
         " genomes; stage 2 of seeding and GT has 1 to gp.pool_size = " + count(c_.gp.pool_size));
  // A pool file's genomes may sense: the pool is read with the stage-2 rules.
  const GenomeRules pool_rules{Sensing::On, c_.gp.limits};
  for (std::size_t i = 0; i < cp_.pool.size(); ++i) {
    if (const auto why = check_genome(cp_.pool[i], pool_rules))
      fail("<pool> genome " + count(i) + ": " + *why);
    if (!fitness_ok(cp_.pool_fitness[i]))
      fail("<pool> genome " + count(i) + " has fitness " +
           excerpt(format_double(cp_.pool_fitness[i])) + ", not a finite number >= 0");
  }
}

void CheckpointCheck::best() const {
  const Sensing sensing = stage_sensing(cp_.stage);
  const GenomeRules rules{sensing, limits_for(c_.gp, sensing)};
  // Every generation records a best genome before its checkpoint.
  if (!cp_.best) fail("<best> holds no genome");
  if (const auto why = check_genome(*cp_.best, rules))
    fail("<best> genome breaks the " + at_ + " rules: " + *why);
  if (!fitness_ok(cp_.best_fitness))
    fail("<state> best_fitness " + excerpt(format_double(cp_.best_fitness)) +
         " is not a finite number >= 0");
  if (cp_.best_generation > cp_.generation)
    fail("<state> best_generation " + std::to_string(cp_.best_generation) +
         " is after generation " + std::to_string(cp_.generation));
}

// Rough terrain only in stage 2, as the curriculum allows, and never back to smooth.
void CheckpointCheck::terrain() const {
  const Terrain start = stage_start_terrain(c_, cp_.stage);
  const bool may_switch =
      cp_.stage == Stage::Sensing && c_.curriculum == Curriculum::RoughAfterThreshold;
  for (const auto& [key, terrain] :
       {std::pair{"terrain", cp_.terrain}, std::pair{"best_terrain", cp_.best_terrain}})
    if (terrain != start && !may_switch)
      fail(std::string("<state> ") + key + " " + std::string(name(terrain)) + " in " + at_ +
           " with fitness.curriculum = \"" + std::string(curriculum_name(c_.curriculum)) + "\"");
  if (cp_.terrain == Terrain::Smooth && cp_.best_terrain == Terrain::Rough)
    fail("<state> terrain smooth after best_terrain rough (rough terrain stays once on)");
}

void CheckpointCheck::counters() const {
  if (cp_.simulations > cp_.evaluations)
    fail("<state> simulations " + std::to_string(cp_.simulations) + " exceed evaluations " +
         std::to_string(cp_.evaluations));
  if (!std::isfinite(cp_.wall_seconds) || cp_.wall_seconds < 0)
    fail("<state> wall_seconds is not a finite number >= 0");
  for (const CacheEntry& e : cp_.cache)
    if (!std::isfinite(e.fitness)) fail("<cache> holds a fitness that is not finite");
}

std::vector<StatsRow> CheckpointCheck::stats_rows() const {
  const std::vector<StatsRow> rows = parse_stats_rows(cp_.stats_rows, source_ + " <stats>");
  Stage stage = first_stage(c_);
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
  if (rows.empty() || rows.back().stage != cp_.stage || rows.back().generation != cp_.generation)
    fail("<stats> does not end with the row of " + at_ + " generation " +
         std::to_string(cp_.generation));
  // The pool's re-run comes after the last row: a finished run of stage 1 alone counts it in
  // <state> only (a run of both stages counts it in stage 2's first row).
  const std::uint64_t rerun_most =
      handed_pool() ? std::uint64_t{c_.hall_of_fame} * c_.pool_trials : 0;
  const auto counted = [&](std::uint64_t row, std::uint64_t state) {
    return state >= row && state - row <= rerun_most;
  };
  if (!counted(rows.back().evaluations, cp_.evaluations) ||
      !counted(rows.back().simulations, cp_.simulations))
    fail("<stats> last row counts " + std::to_string(rows.back().evaluations) +
         " evaluations and " + std::to_string(rows.back().simulations) + " simulations, <state> " +
         std::to_string(cp_.evaluations) + " and " + std::to_string(cp_.simulations));
  return rows;
}

// The hall of fame: entries of generations the rows record, scored on the trials those
// generations had, as record_hall_of_fame() keeps it.
void CheckpointCheck::hall_of_fame(const HallOfFame& hall,
                                   const std::vector<StatsRow>& rows) const {
  if (hall.size != c_.hall_of_fame)
    fail("<hall_of_fame> size " + std::to_string(hall.size) + ", and run.hall_of_fame is " +
         std::to_string(c_.hall_of_fame));
  if (hall.aggregate != c_.aggregate)
    fail("<hall_of_fame> aggregate \"" + std::string(aggregate_name(hall.aggregate)) +
         "\", and fitness.aggregate is \"" + std::string(aggregate_name(c_.aggregate)) + "\"");
  std::map<std::pair<std::uint32_t, std::uint32_t>, Terrain> scored_on;  // (stage, generation)
  for (const StatsRow& r : rows)
    scored_on[place(r.stage, r.generation)] = r.terrain;
  if (hall.begins && !scored_on.contains(place(hall.begins->stage, hall.begins->generation)))
    fail("<hall_of_fame> begins at stage " + std::to_string(stage_number(hall.begins->stage)) +
         " generation " + std::to_string(hall.begins->generation) +
         ", which <stats> does not hold");
  std::map<Stage, std::set<GenomeKey>> keys;
  for (std::size_t i = 0; i < hall.entries.size(); ++i)
    hall_entry(hall, i, scored_on, keys);
  // Each stage's best is the hall's entry 0 of the stage, unless the hall began in this stage.
  if (!hall.begins || hall.begins->stage != cp_.stage) {
    const std::vector<HallOfFameEntry> now = hall.of_stage(cp_.stage);
    if (now.empty() || now.front().genome != *cp_.best || now.front().fitness != cp_.best_fitness ||
        now.front().generation != cp_.best_generation ||
        now.front().scene.terrain != cp_.best_terrain)
      fail("<hall_of_fame>'s best of " + at_ + " is not the <best> genome of <state>");
  }
  if (first_stage(c_) == Stage::Locomotion && cp_.stage == Stage::Sensing && !hall.begins &&
      hall.of_stage(Stage::Locomotion).empty())
    fail("<hall_of_fame> holds no genome of stage 1, which the run has done");
}

// Entry `i` of the hall: of a generation the rows hold and not older than the hall, its genome
// under its stage's rules, its trials those of its generation, distinct within its stage (`keys`
// collects the entries seen).
void CheckpointCheck::hall_entry(
    const HallOfFame& hall, std::size_t i,
    const std::map<std::pair<std::uint32_t, std::uint32_t>, Terrain>& scored_on,
    std::map<Stage, std::set<GenomeKey>>& keys) const {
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
  if (e.index >= c_.gp.population_size)
    fail(what + " has index " + std::to_string(e.index) + ", past gp.population_size " +
         count(c_.gp.population_size));
  const Sensing entry_sensing = stage_sensing(e.stage);
  if (const auto why =
          check_genome(e.genome, GenomeRules{entry_sensing, limits_for(c_.gp, entry_sensing)}))
    fail(what + " breaks the rules of its stage: " + *why);
  const GenerationTrials t =
      generation_trials(c_.seed, c_.trial_policy(), e.stage, e.generation, row->second);
  if (t.scene != e.scene || t.trial_seeds != e.trial_seeds)
    fail(what + " records other trials than the ones that generation was scored on");
  if (!keys[e.stage].insert(genome_key(genome_to_xml(e.genome))).second)
    fail(what + " holds a genome an earlier entry of its stage holds (entries are distinct)");
}

}  // namespace

void check_checkpoint(const CheckpointState& cp, const RunConfig& c, const std::string& source) {
  const CheckpointCheck check(cp, c, source);
  check.stage_and_generation();
  check.population();
  check.pool();
  check.best();
  check.terrain();
  check.counters();
  const std::vector<StatsRow> rows = check.stats_rows();
  // None in a checkpoint of a snakebot before the hall of fame.
  if (cp.hall_of_fame) check.hall_of_fame(*cp.hall_of_fame, rows);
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
