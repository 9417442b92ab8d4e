#include "master/experiment.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>

#include "common/base/config_reader.hpp"
#include "common/base/errors.hpp"
#include "common/base/random.hpp"
#include "common/base/suggest.hpp"
#include "common/run/experiment_folder.hpp"
#include "common/run/run_folder.hpp"
#include "master/stage_policy.hpp"

namespace snakebot {

namespace fs = std::filesystem;

namespace {
// The part of a run config that workers depend on: it must be the same for every run.
std::string worker_side(const RunConfig& c) {
  std::ostringstream os;
  for (const char* table : {"physics", "scene", "controller"})
    if (const toml::table* t = c.effective[table].as_table())
      os << table << toml::toml_formatter(*t);
  os << c.gp.limits.max_depth << ' ' << c.gp.limits.max_size;
  return os.str();
}
}  // namespace

namespace {

// The strings of a TOML list key such as experiment.arms; InputError naming the line otherwise.
std::vector<std::string> string_list(const toml::array& list, const std::string& path,
                                     const std::string& key) {
  std::vector<std::string> out;
  for (const auto& n : list) {
    const auto s = n.value<std::string>();
    if (!s)
      throw InputError(located(path, static_cast<long>(n.source().begin.line),
                               key + " must be a list of names"));
    out.push_back(*s);
  }
  return out;
}

// "dotted.key=value" for each key of an override table ([set], [arms.NAME.set]).
std::vector<std::string> overrides_of(const toml::table* set) {
  std::vector<std::string> out;
  if (set == nullptr) return out;
  for (const auto& [k, v] : *set) {
    std::ostringstream os;
    v.visit([&](const auto& node) { os << toml::toml_formatter(node); });
    out.push_back(std::string(k.str()) + "=" + os.str());
  }
  return out;
}

// `rel` (a path written in a design file) against the file's folder `base`, absolute.
std::string resolved(const fs::path& base, const std::string& rel) {
  return fs::absolute(base / rel).lexically_normal().string();
}

// run.seed_pool in [set] and in every [arms.NAME] set, recorded as a run config records it, so
// that a design written into an experiment folder works from any folder and compares equal to
// the file it came from.
void absolute_seed_pools(toml::table& t) {
  const auto absolute_in = [](toml::table* set) {
    if (set == nullptr) return;
    if (const auto pool = (*set)["run.seed_pool"].value<std::string>())
      set->insert_or_assign("run.seed_pool", recorded_seed_pool(*pool));
  };
  absolute_in(t["set"].as_table());
  if (toml::table* arms = t["arms"].as_table())
    for (auto& [name, arm] : *arms)
      if (toml::table* a = arm.as_table()) absolute_in((*a)["set"].as_table());
}

// The tables of a run config ([run], [gp], [physics], ...): those of the defaults' effective
// config.
const std::vector<std::string>& run_config_tables() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    const RunConfig defaults = read_run_config(toml::table{}, "the default run config");
    for (const auto& [k, v] : defaults.effective)
      out.emplace_back(k.str());
    return out;
  }();
  return names;
}

// The first value below `t`, for an example: its dotted key and its TOML text.
std::pair<std::string, std::string> first_value(const toml::table& t) {
  const std::map<std::string, std::string> flat = flatten_toml(t);
  if (flat.empty()) return {"", "..."};
  return *flat.begin();
}

// A TOML value's text as --set takes it in a shell's single quotes: a plain string bare.
std::string set_value(const std::string& toml_text) {
  if (toml_text.size() < 2 || toml_text.front() != '\'' || toml_text.back() != '\'')
    return toml_text;
  const std::string word = toml_text.substr(1, toml_text.size() - 2);
  for (const char c : word)
    if (!std::isalnum(static_cast<unsigned char>(c)) &&
        std::string_view("_-./").find(c) == std::string_view::npos)
      return "\"" + word + "\"";
  return word;
}

// An override table ([set], an arm's set) takes run config keys whole ("gp.population_size"); a
// table in it is the dotted key unquoted (--set set.gp.population_size=20, [set.gp]).
void check_whole_keys(const toml::table* set, const std::string& path,
                      const std::string& set_path) {
  if (set == nullptr) return;
  for (const auto& [k, v] : *set) {
    const toml::table* inner = v.as_table();
    if (inner == nullptr) continue;
    const auto [leaf, value] = first_value(*inner);
    const std::string key = std::string(k.str()) + "." + leaf;
    const std::string form =
        set_by_override(v) ? "--set '" + set_path + ".\"" + key + "\"=" + set_value(value) + "'"
                           : "\"" + key + "\" = " + value + " in [" + set_path + "]";
    throw InputError(located_node_message(
        &v, path,
        "[" + set_path + "] takes a run config's keys whole, in quotes: " + form + " overrides " +
            key + " of " +
            (set_path == "set" ? std::string("every arm's run config") : "the arm's run config")));
  }
}

// A table of the design that is none of its own: a run config's table given to the design
// (--set gp.population_size=20 meant for the arms), or a misspelt name.
[[noreturn]] void unknown_design_table(const std::string& name, const toml::node& v,
                                       const std::string& path, const ExperimentDesign& e,
                                       bool named_arms) {
  const std::vector<std::string>& run_tables = run_config_tables();
  if (std::find(run_tables.begin(), run_tables.end(), name) == run_tables.end()) {
    const std::vector<std::string> design_tables = {"experiment", "arms", "configs", "set"};
    const auto near = closest_name(name, design_tables);
    throw InputError(located_node_message(
        &v, path,
        "unknown table \"" + excerpt(name) + "\"" +
            (near ? "; did you mean [" + *near + "]?"
                  : " (a design has [experiment], [arms.NAME] or [configs], and [set])")));
  }
  std::pair<std::string, std::string> example{"...", "..."};
  if (const toml::table* t = v.as_table()) example = first_value(*t);
  const std::string key = name + "." + example.first;
  std::string forms;
  if (set_by_override(v)) {
    forms = "for every arm, --set 'set.\"" + key + "\"=" + set_value(example.second) + "'";
    if (named_arms && !e.arms.empty())
      forms += "; for one arm, --set 'arms." + e.arms.front().name + ".set.\"" + key +
               "\"=" + set_value(example.second) + "'";
  } else {
    forms = "for every arm, \"" + key + "\" = " + example.second + " in [set]";
    if (named_arms)
      forms +=
          "; for one arm, set = { \"" + key + "\" = " + example.second + " } in its [arms.NAME]";
  }
  throw InputError(located_node_message(
      &v, path,
      "[" + excerpt(name) + "] is a table of a run config, not of an experiment design; to set " +
          key + " in the arms' run configs: " + forms));
}

bool valid_arm_name(std::string_view name) {
  if (name.empty() || name.size() > 64) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') return false;
  return true;
}

// experiment.shared_stage1, if given: two or more distinct seeding or GT arms of the design.
void read_shared_stage1(const toml::table& t, const std::string& path, ExperimentDesign& e) {
  const toml::node* node = t["experiment"]["shared_stage1"].node();
  if (node == nullptr) return;
  const auto line = static_cast<long>(node->source().begin.line);
  const toml::array* list = node->as_array();
  if (list == nullptr)
    throw InputError(located(path, line,
                             "experiment.shared_stage1 must be a list of arm names, e.g. "
                             "shared_stage1 = [\"seeding\", \"gt\"]"));
  for (const std::string& name : string_list(*list, path, "experiment.shared_stage1")) {
    const auto arm = std::find_if(e.arms.begin(), e.arms.end(),
                                  [&](const ExperimentArm& a) { return a.name == name; });
    if (arm == e.arms.end())
      throw InputError(located(path, line,
                               "experiment.shared_stage1: \"" + excerpt(name) +
                                   "\" is not an arm of the design (experiment.arms)"));
    if (arm->approach != "seeding" && arm->approach != "gt")
      throw InputError(located(path, line,
                               "experiment.shared_stage1: arm \"" + name + "\" has approach " +
                                   arm->approach +
                                   ", which has no stage 1: only seeding and gt arms share one"));
    if (std::find(e.shared_stage1.begin(), e.shared_stage1.end(), name) != e.shared_stage1.end())
      throw InputError(
          located(path, line, "experiment.shared_stage1 names \"" + name + "\" twice"));
    e.shared_stage1.push_back(name);
  }
  if (e.shared_stage1.size() < 2)
    throw InputError(located(path, line,
                             "experiment.shared_stage1 needs two or more arms to share a stage 1 "
                             "(one arm's stage 1 is its own: remove the key)"));
}

}  // namespace

namespace {

// The design's seed, runs and arms from the parsed file `t` (every key checked), without loading
// a run config; `t`'s run config paths become absolute (the effective text names them so).
// `sets` receives the [set] overrides.
ExperimentDesign read_plan(toml::table& t, const std::string& path,
                           std::vector<std::string>& sets) {
  // The commonest mix-up: a run config given where a design is expected.
  if (!t.contains("experiment") && !t.contains("arms") && !t.contains("configs")) {
    std::string tables;
    for (const std::string& name : run_config_tables())
      if (t.contains(name)) tables += (tables.empty() ? "[" : ", [") + name + "]";
    if (!tables.empty())
      throw InputError(path + " is a run config (" + tables +
                       "), not an experiment design: run it with `snakebot evolve --config " +
                       path +
                       " --out DIR`; a design has [experiment] and a table [arms.NAME] per arm, "
                       "e.g. configs/mid.toml");
  }
  TableReader root(t, path);
  ExperimentDesign e;
  TableReader ex = root.sub("experiment");
  e.seed = static_cast<std::uint64_t>(ex.integer("seed", 1, 0, INT64_MAX));
  e.runs = static_cast<int>(ex.integer("runs", 1, 1, 10000));
  // [experiment] keys are checked below, together with arms/approaches (lists TableReader lacks).
  const toml::array* approach_list = t["experiment"]["approaches"].as_array();
  const toml::array* arm_list = t["experiment"]["arms"].as_array();
  if (approach_list != nullptr && arm_list != nullptr)
    throw InputError(path +
                     ": give experiment.arms (with [arms.NAME] tables) or "
                     "experiment.approaches (with [configs]), not both");
  absolute_seed_pools(t);
  // [set]: overrides for every run, as dotted keys.
  check_whole_keys(t["set"].as_table(), path, "set");
  sets = overrides_of(t["set"].as_table());
  root.sub("set");  // read above; keeps finish() from calling it unknown
  const fs::path base = fs::path(path).parent_path();
  // The arm order fixes the task order (the Slurm array index).
  if (arm_list != nullptr) {
    TableReader arms = root.sub("arms");
    for (const std::string& name : string_list(*arm_list, path, "experiment.arms")) {
      if (!valid_arm_name(name))
        throw InputError(path + ": experiment.arms: \"" + excerpt(name) +
                         "\" is not an arm name (1-64 letters, digits, '-' or '_': it names the "
                         "arm's folder)");
      if (name == kSharedStage1Folder)
        throw InputError(path + ": experiment.arms: \"" + name +
                         "\" names the folder of the shared stage-1 runs "
                         "(experiment.shared_stage1): give the arm another name");
      for (const ExperimentArm& other : e.arms)
        if (other.name == name)
          throw InputError(path + ": experiment.arms names \"" + excerpt(name) + "\" twice");
      if (t["arms"][name].as_table() == nullptr)
        arms.fail(name, "is missing: every arm of experiment.arms needs a table [arms." + name +
                            "] with approach and config");
      TableReader arm = arms.sub(name);
      ExperimentArm a;
      a.name = name;
      a.approach = arm.string("approach", "");
      if (!approach_from_name(a.approach))
        arm.fail("approach",
                 "must be canonical, seeding or gt, not \"" + excerpt(a.approach) + "\"");
      const std::string rel = arm.string("config", "");
      if (rel.empty()) arm.fail("config", "is missing: the arm's run config (TOML)");
      a.config_path = resolved(base, rel);
      // The design written into the experiment folder must work from anywhere.
      t["arms"][name].as_table()->insert_or_assign("config", a.config_path);
      const toml::node* set = t["arms"][name]["set"].node();
      if (set != nullptr && !set->is_table())
        arm.fail("set",
                 "must be a table of overrides, e.g. set = { \"gp.gt_construction\" = "
                 "\"literal\" }");
      check_whole_keys(t["arms"][name]["set"].as_table(), path, "arms." + name + ".set");
      a.overrides = overrides_of(t["arms"][name]["set"].as_table());
      arm.sub("set");
      arm.finish();
      e.arms.push_back(std::move(a));
    }
    // A table under [arms] that experiment.arms does not list is a mistake, not a spare.
    arms.finish();
  } else {
    TableReader configs = root.sub("configs");
    std::vector<std::string> names;
    if (approach_list != nullptr)
      names = string_list(*approach_list, path, "experiment.approaches");
    for (const std::string& name : names) {
      if (!approach_from_name(name))
        throw InputError(path + ": experiment.approaches: unknown approach \"" + excerpt(name) +
                         "\" (canonical, seeding, gt)");
      const std::string rel = configs.string(name, "");
      if (rel.empty()) configs.fail(name, "is missing: every approach needs its run config");
      e.arms.push_back(ExperimentArm{name, name, resolved(base, rel), {}});
      t["configs"].as_table()->insert_or_assign(name, e.arms.back().config_path);
    }
    configs.finish();
  }
  if (e.arms.empty())
    throw InputError(path +
                     ": the design has no arms: give experiment.arms = [...] with a table "
                     "[arms.NAME] per arm, or experiment.approaches = [...] with [configs]");
  read_shared_stage1(t, path, e);
  // Every key of [experiment] must be known.
  if (const toml::table* ext = t["experiment"].as_table())
    for (const auto& [k, v] : *ext)
      if (k.str() != "seed" && k.str() != "runs" && k.str() != "approaches" && k.str() != "arms" &&
          k.str() != "shared_stage1")
        throw InputError(located(path, static_cast<long>(v.source().begin.line),
                                 "unknown key \"experiment." + excerpt(k.str()) + "\""));
  for (const auto& [k, v] : t)
    if (k.str() != "experiment" && k.str() != "configs" && k.str() != "set" && k.str() != "arms")
      unknown_design_table(std::string(k.str()), v, path, e, arm_list != nullptr);
  if (arm_list != nullptr && t.contains("configs"))
    throw InputError(path +
                     ": [configs] belongs to experiment.approaches; with experiment.arms "
                     "each [arms.NAME] table gives its config");
  if (arm_list == nullptr && t.contains("arms"))
    throw InputError(path + ": [arms] tables need experiment.arms = [...] listing them in order");
  return e;
}

}  // namespace

ExperimentDesign read_experiment_plan(const std::string& path) {
  toml::table t = parse_toml_file(path);
  std::vector<std::string> sets;
  return read_plan(t, path, sets);
}

namespace {

// A string as a TOML value, for an override.
std::string toml_string(const std::string& text) {
  std::ostringstream os;
  os << toml::value<std::string>(text);
  return os.str();
}

// The keys only stage 2 reads: arms that share a stage 1 may differ in these alone.
bool stage2_only_key(std::string_view key) {
  static const std::vector<std::string_view> keys = {
      "run.approach",       "run.stage2_generations", "run.seed_pool",        "run.stages",
      "gp.gt_construction", "gp.gt_control_depth",    "gp.gt_seed_assignment"};
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

// The shared stage-1 runs of `e` (one per run index, from the first arm of shared_stage1), after
// checking that every arm sharing them would have run the same stage 1 itself.
void add_shared_stage1_runs(
    ExperimentDesign& e, const std::string& out,
    const std::function<RunConfig(const ExperimentArm&, std::vector<std::string>, std::uint64_t)>&
        configure) {
  const auto arm_named = [&](const std::string& name) -> const ExperimentArm& {
    return *std::find_if(e.arms.begin(), e.arms.end(),
                         [&](const ExperimentArm& a) { return a.name == name; });
  };
  const std::vector<std::string> stage1_only = {"run.stages=\"stage1\""};
  const ExperimentArm& first = arm_named(e.shared_stage1.front());
  for (const std::string& name : e.shared_stage1) {
    const RunConfig own = configure(arm_named(name), {}, 1);
    if (!own.seed_pool.empty() || own.stages != RunStages::Both)
      throw InputError(arm_named(name).config_path + " (arm " + name +
                       "): an arm of experiment.shared_stage1 runs both stages from the shared "
                       "stage 1: it must not set run.seed_pool or run.stages itself");
  }
  const RunConfig reference = configure(first, stage1_only, 1);
  for (const std::string& name : e.shared_stage1) {
    if (name == first.name) continue;
    std::string differences;
    for (const std::string& d : evolution_differences(
             reference.effective, configure(arm_named(name), stage1_only, 1).effective))
      if (!stage2_only_key(d.substr(0, d.find(':')))) differences += "\n  " + d;
    if (!differences.empty())
      throw InputError(
          "experiment.shared_stage1: arms " + first.name + " and " + name +
          " would not run the same stage 1 (arm " + first.name + " -> arm " + name +
          "):" + differences +
          "\nonly the keys of stage 2 alone (run.approach, run.stage2_generations, gp.gt_*) may "
          "differ between arms that share a stage 1: make these the same, or drop "
          "experiment.shared_stage1");
  }
  for (int r = 0; r < e.runs; ++r) {
    ExperimentTask run;
    run.index = static_cast<std::size_t>(r);
    run.arm = kSharedStage1Folder;
    run.approach = first.approach;
    run.run = r;
    run.dir = run_folder_path(out, kSharedStage1Folder, r).string();
    const std::uint64_t seed =
        derive_seed(e.seed, kSharedStage1Stream, 0, static_cast<std::uint64_t>(r),
                    StreamPurpose::Experiment) >>
        1;
    run.config = configure(first, stage1_only, seed);
    e.stage1_runs.push_back(std::move(run));
  }
}

}  // namespace

ExperimentDesign read_experiment_design(const std::string& path, const std::string& out,
                                        const std::vector<std::string>& overrides) {
  toml::table t = parse_toml_file(path);
  for (const std::string& o : overrides)
    apply_override(t, o);
  std::vector<std::string> sets;
  ExperimentDesign e = read_plan(t, path, sets);

  // The arm decides run.approach, so one run config can serve several arms; the arm's own
  // overrides come after the design's [set], and `extra` (this design's own keys) last.
  const auto configure = [&](const ExperimentArm& arm, std::vector<std::string> extra,
                             std::uint64_t seed) {
    std::vector<std::string> task_sets = sets;
    task_sets.insert(task_sets.end(), arm.overrides.begin(), arm.overrides.end());
    task_sets.push_back("run.approach=" + arm.approach);
    task_sets.insert(task_sets.end(), extra.begin(), extra.end());
    return load_run_config(arm.config_path, task_sets, std::to_string(seed));
  };
  if (!e.shared_stage1.empty()) add_shared_stage1_runs(e, out, configure);

  std::string first_worker_side;
  for (std::size_t a = 0; a < e.arms.size(); ++a) {
    const ExperimentArm& arm = e.arms[a];
    const bool shares_stage1 = std::find(e.shared_stage1.begin(), e.shared_stage1.end(),
                                         arm.name) != e.shared_stage1.end();
    for (int r = 0; r < e.runs; ++r) {
      ExperimentTask task;
      task.index = a * static_cast<std::size_t>(e.runs) + static_cast<std::size_t>(r);
      task.arm = arm.name;
      task.approach = arm.approach;
      task.run = r;
      task.dir = run_folder_path(out, task.arm, r).string();
      const std::uint64_t seed =
          derive_seed(e.seed, static_cast<std::uint32_t>(a), 0, static_cast<std::uint64_t>(r),
                      StreamPurpose::Experiment) >>
          1;
      std::vector<std::string> extra;
      if (shares_stage1) {
        task.stage1 = static_cast<std::size_t>(r);
        const fs::path pool = fs::path(e.stage1_runs[static_cast<std::size_t>(r)].dir) / kPoolFile;
        extra.push_back("run.seed_pool=" + toml_string(pool.string()));
      }
      task.config = configure(arm, extra, seed);
      const std::string side = worker_side(task.config);
      if (first_worker_side.empty())
        first_worker_side = side;
      else if (side != first_worker_side)
        throw InputError(arm.config_path + " (arm " + arm.name +
                         "): [physics], [scene], [controller] and the gp limits must be the same "
                         "for every arm of an experiment");
      e.tasks.push_back(std::move(task));
    }
  }
  std::ostringstream os;
  os << "# Effective experiment (written by snakebot experiment)\n"
     << toml::toml_formatter(t) << "\n";
  e.effective_text = os.str();
  return e;
}

namespace {

// A design's keys as "dotted.key" -> TOML value text, run config paths resolved against `base`.
std::map<std::string, std::string> design_keys(const std::string& text, const std::string& source,
                                               const fs::path& base) {
  toml::table t = parse_toml_text(text, source);
  absolute_seed_pools(t);
  const auto absolute_paths = [&](toml::table* configs) {
    if (configs == nullptr) return;
    std::vector<std::pair<std::string, std::string>> paths;
    for (const auto& [k, v] : *configs)
      if (const auto p = v.value<std::string>()) paths.emplace_back(k.str(), resolved(base, *p));
    for (const auto& [k, p] : paths)
      configs->insert_or_assign(k, p);
  };
  absolute_paths(t["configs"].as_table());
  if (toml::table* arms = t["arms"].as_table())
    for (auto& [name, arm] : *arms)
      if (toml::table* a = arm.as_table())
        if (const auto p = (*a)["config"].value<std::string>())
          a->insert_or_assign("config", resolved(base, *p));
  return flatten_toml(t);
}

}  // namespace

DesignMatch compare_designs(const std::string& recorded, const std::string& recorded_path,
                            const std::string& given, const std::string& given_path) {
  const fs::path base = fs::path(given_path).parent_path();
  const auto before = design_keys(recorded, recorded_path, base);
  const auto now = design_keys(given, given_path + " (effective)", base);
  std::vector<std::string> changes;
  bool grown = false;
  for (const auto& [k, v] : before) {
    const auto it = now.find(k);
    if (it == now.end()) {
      changes.push_back(k + ": " + v + " -> (absent)");
    } else if (it->second != v) {
      // More runs per arm keep every finished run and its seed: the folder grows.
      if (k == "experiment.runs" && std::stol(it->second) > std::stol(v))
        grown = true;
      else
        changes.push_back(k + ": " + v + " -> " + it->second);
    }
  }
  for (const auto& [k, v] : now)
    if (!before.contains(k)) changes.push_back(k + ": (absent) -> " + v);
  if (!changes.empty()) {
    std::string list;
    for (const std::string& c : changes)
      list += "\n  " + c;
    throw InputError(
        recorded_path +
        ": this folder holds an experiment with another design (recorded -> given):" + list +
        "\nuse another --out, or the same config and --set options as before (a "
        "design may only grow: more experiment.runs)");
  }
  return grown ? DesignMatch::Grown : DesignMatch::Same;
}

std::vector<ArmCost> design_costs(const ExperimentDesign& e) {
  std::vector<ArmCost> out;
  for (const ExperimentArm& arm : e.arms) {
    ArmCost c{arm.name, 0, 0};
    for (const ExperimentTask& t : e.tasks) {
      if (t.arm != arm.name) continue;
      c.evaluations += static_cast<double>(t.config.gp.population_size) *
                       static_cast<double>(run_generation_cap(t.config));
      ++c.runs;
    }
    out.push_back(c);
  }
  if (!e.stage1_runs.empty()) {
    ArmCost c{kSharedStage1Folder, 0, 0};
    for (const ExperimentTask& t : e.stage1_runs) {
      c.evaluations += static_cast<double>(t.config.gp.population_size) *
                       static_cast<double>(run_generation_cap(t.config));
      ++c.runs;
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace snakebot
