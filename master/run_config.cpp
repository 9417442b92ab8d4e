#include "master/run_config.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <sstream>

#include "common/base/config_reader.hpp"
#include "common/base/errors.hpp"
#include "common/base/name_table.hpp"
#include "common/base/parse_number.hpp"
#include "common/base/text_file.hpp"
#include "common/run/effective_config.hpp"
#include "common/run/hall_of_fame.hpp"

namespace snakebot {

namespace {
constexpr NameTable<Stage1Stop, 3> kStage1StopNames = {{{"first", Stage1Stop::First},
                                                        {"pool", Stage1Stop::Pool},
                                                        {"generations", Stage1Stop::Generations}}};
constexpr NameTable<PoolSource, 2> kPoolSourceNames = {
    {{"hall_of_fame", PoolSource::HallOfFame}, {"last_generation", PoolSource::LastGeneration}}};
constexpr NameTable<RunStages, 2> kRunStagesNames = {
    {{"both", RunStages::Both}, {"stage1", RunStages::Stage1}}};
}  // namespace

std::string_view stage1_stop_name(Stage1Stop s) {
  return name_of(kStage1StopNames, s);
}

std::string_view pool_source_name(PoolSource s) {
  return name_of(kPoolSourceNames, s);
}

std::string_view run_stages_name(RunStages s) {
  return name_of(kRunStagesNames, s);
}

std::string recorded_seed_pool(const std::string& path) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return std::filesystem::absolute(path).lexically_normal().string();
}

RunConfig read_run_config(const toml::table& table, const std::string& source) {
  RunConfig c;
  TableReader root(table, source);

  TableReader run = root.sub("run");
  c.approach = run.choice("approach", Approach::Gt, kApproachNames);
  c.seed = static_cast<std::uint64_t>(run.integer("seed", 1, 0, INT64_MAX));
  c.canonical_generations =
      static_cast<std::uint32_t>(run.integer("canonical_generations", 80, 1, 100000));
  c.stage1_generations =
      static_cast<std::uint32_t>(run.integer("stage1_generations", 40, 1, 100000));
  c.stage2_generations =
      static_cast<std::uint32_t>(run.integer("stage2_generations", 40, 1, 100000));
  c.target_fitness = run.real("target_fitness", 120, 0, 1e9);
  c.stage1_stop = run.choice("stage1_stop", Stage1Stop::Pool, kStage1StopNames);
  c.seed_pool = run.string("seed_pool", "");
  if (!c.seed_pool.empty() && c.approach == Approach::Canonical)
    run.fail("seed_pool", "needs approach \"seeding\" or \"gt\" (canonical GP has no pool)");
  c.seed_pool = recorded_seed_pool(c.seed_pool);
  c.stages = run.choice("stages", RunStages::Both, kRunStagesNames);
  if (c.stages == RunStages::Stage1 && c.approach == Approach::Canonical)
    run.fail("stages",
             "= \"stage1\" needs approach \"seeding\" or \"gt\" (canonical GP has one "
             "stage)");
  if (c.stages == RunStages::Stage1 && !c.seed_pool.empty())
    run.fail("stages", "= \"stage1\" runs stage 1, and run.seed_pool skips it: give one of them");
  c.hall_of_fame = static_cast<std::uint32_t>(
      run.integer("hall_of_fame", 10, kHallOfFameMinSize, kHallOfFameMaxSize));
  c.pool_from = run.choice("pool_from", PoolSource::HallOfFame, kPoolSourceNames);
  c.pool_trials = static_cast<std::uint32_t>(run.integer("pool_trials", 1, 1, 1000));
  run.finish();

  TableReader fit = root.sub("fitness");
  static_cast<FitnessConfig&>(c) = read_fitness_config(fit);
  fit.finish();

  TableReader gp = root.sub("gp");
  c.gp = read_gp_def(gp);
  // The pool's candidates are the hall's genomes: it must hold a pool's worth.
  if (c.pool_from == PoolSource::HallOfFame && c.hall_of_fame < c.gp.pool_size)
    run.fail("hall_of_fame", "= " + std::to_string(c.hall_of_fame) +
                                 " is below gp.pool_size = " + std::to_string(c.gp.pool_size) +
                                 ", and run.pool_from = \"hall_of_fame\" draws the pool from it: "
                                 "raise run.hall_of_fame or set run.pool_from = "
                                 "\"last_generation\"");
  c.sim = read_sim_def(root);

  TableReader dispatch = root.sub("dispatch");
  c.dispatch.poll_interval_us =
      static_cast<int>(dispatch.integer("poll_interval_us", 1000, 10, 1000000));
  c.dispatch.reply_timeout_s = dispatch.real("reply_timeout_s", 600, 1, 1e7);
  dispatch.finish();

  // The commonest mix-up: an experiment design given where a run config is expected.
  if (table.contains("experiment") || table.contains("arms"))
    root.fail(table.contains("experiment") ? "experiment" : "arms",
              "belongs to an experiment design, not a run config: run the design with "
              "`snakebot experiment --config " +
                  source + "`, or pass this command a run config such as configs/gt.toml");
  root.finish();
  c.effective = root.effective();
  if (toml::table* effective_run = c.effective["run"].as_table())
    effective_run->insert_or_assign("seed_pool", c.seed_pool);
  return c;
}

namespace {
// The overrides and --seed applied to a parsed config, then read.
RunConfig configure(toml::table t, const std::string& source,
                    const std::vector<std::string>& overrides, const std::string& seed_override) {
  for (const std::string& o : overrides)
    apply_override(t, o);
  if (!seed_override.empty()) {
    // Checked here so that the message names --seed, the option the user gave.
    const auto seed = parse_number<std::uint64_t>(seed_override);
    if (!seed || *seed > static_cast<std::uint64_t>(INT64_MAX))
      throw InputError("--seed " + excerpt(seed_override) + ": must be an integer in [0, " +
                       std::to_string(INT64_MAX) + "]");
    apply_override(t, "run.seed=" + seed_override);
  }
  return read_run_config(t, source);
}
}  // namespace

RunConfig load_run_config(const std::string& path, const std::vector<std::string>& overrides,
                          const std::string& seed_override) {
  toml::table t = parse_toml_file(path);
  complete_legacy_config(t, read_text_file(path));
  // Every key has a default, so an empty file would start a paper-size run: a mistake (a file
  // truncated, the wrong file), never a request.
  if (t.empty())
    throw InputError(path +
                     ": the config holds no keys (empty, or only comments); every key would take "
                     "its default, a paper-size run. Give a run config such as configs/gt.toml, "
                     "or write the keys you mean, e.g. [run] approach = \"gt\"");
  return configure(std::move(t), path, overrides, seed_override);
}

RunConfig load_run_config_text(const std::string& text, const std::string& source,
                               const std::vector<std::string>& overrides,
                               const std::string& seed_override) {
  toml::table t = parse_toml_text(text, source);
  complete_legacy_config(t, text);
  return configure(std::move(t), source, overrides, seed_override);
}

std::string config_text(const RunConfig& c) {
  std::ostringstream os;
  os << kConfigHeader << "\n" << format_toml(c.effective);
  return os.str();
}

std::vector<std::string> evolution_differences(const toml::table& before,
                                               const toml::table& after) {
  const std::map<std::string, std::string> a = flatten_toml(before);
  const std::map<std::string, std::string> b = flatten_toml(after);
  std::vector<std::string> diffs;
  const auto ignored = [](const std::string& key) { return key.rfind("dispatch.", 0) == 0; };
  for (const auto& [k, v] : a) {
    if (ignored(k)) continue;
    const auto it = b.find(k);
    if (it == b.end())
      diffs.push_back(k + ": " + v + " -> (absent)");
    else if (it->second != v)
      diffs.push_back(k + ": " + v + " -> " + it->second);
  }
  for (const auto& [k, v] : b)
    if (!ignored(k) && !a.contains(k)) diffs.push_back(k + ": (absent) -> " + v);
  return diffs;
}

}  // namespace snakebot
