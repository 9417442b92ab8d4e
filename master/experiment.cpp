#include "master/experiment.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "common/config_reader.hpp"
#include "common/errors.hpp"
#include "common/random.hpp"

namespace snakebot {

namespace fs = std::filesystem;

std::string run_folder_name(int run) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "run-%02d", run);
  return buf;
}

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

Experiment read_experiment(const std::string& path, const std::string& out,
                           const std::vector<std::string>& overrides) {
  toml::table t = parse_toml_file(path);
  for (const std::string& o : overrides)
    apply_override(t, o);
  TableReader root(t, path);
  Experiment e;
  TableReader ex = root.sub("experiment");
  e.seed = static_cast<std::uint64_t>(ex.integer("seed", 1, 0, INT64_MAX));
  e.runs = static_cast<int>(ex.integer("runs", 1, 1, 10000));
  // [experiment] keys are checked below, together with approaches (a list TableReader lacks).
  const toml::array* names = t["experiment"]["approaches"].as_array();
  TableReader configs = root.sub("configs");
  // experiment.approaches is required: it fixes the task order (the Slurm array index).
  if (names != nullptr) {
    for (const auto& n : *names) {
      const auto s = n.value<std::string>();
      if (!s)
        throw InputError(located(path, static_cast<long>(n.source().begin.line),
                                 "experiment.approaches must be a list of names"));
      e.approaches.push_back(*s);
    }
  }
  if (e.approaches.empty()) throw InputError(path + ": experiment.approaches is missing or empty");
  // [set]: overrides for every run, as dotted keys.
  std::vector<std::string> sets;
  if (const toml::table* set = t["set"].as_table()) {
    for (const auto& [k, v] : *set) {
      std::ostringstream os;
      v.visit([&](const auto& node) { os << toml::toml_formatter(node); });
      sets.push_back(std::string(k.str()) + "=" + os.str());
    }
  }
  root.sub("set");  // read above; keeps finish() from calling it unknown
  const fs::path base = fs::path(path).parent_path();
  std::vector<fs::path> config_paths;
  for (const std::string& a : e.approaches) {
    if (!approach_from_name(a))
      throw InputError(path + ": experiment.approaches: unknown approach \"" + a +
                       "\" (canonical, seeding, gt)");
    const std::string rel = configs.string(a, "");
    if (rel.empty()) configs.fail(a, "is missing: every approach needs its run config");
    config_paths.push_back(base / rel);
  }
  // Every key of [experiment] and [configs] must be known.
  if (const toml::table* ext = t["experiment"].as_table())
    for (const auto& [k, v] : *ext)
      if (k.str() != "seed" && k.str() != "runs" && k.str() != "approaches")
        throw InputError(located(path, static_cast<long>(v.source().begin.line),
                                 "unknown key \"experiment." + std::string(k.str()) + "\""));
  configs.finish();
  for (const auto& [k, v] : t)
    if (k.str() != "experiment" && k.str() != "configs" && k.str() != "set")
      throw InputError(located(path, static_cast<long>(v.source().begin.line),
                               "unknown table \"" + std::string(k.str()) + "\""));

  std::string first_worker_side;
  for (std::size_t a = 0; a < e.approaches.size(); ++a) {
    for (int r = 0; r < e.runs; ++r) {
      ExperimentTask task;
      task.index = a * static_cast<std::size_t>(e.runs) + static_cast<std::size_t>(r);
      task.approach = e.approaches[a];
      task.run = r;
      task.dir = (fs::path(out) / task.approach / run_folder_name(r)).string();
      const std::uint64_t seed =
          derive_seed(e.seed, static_cast<std::uint32_t>(a), 0, static_cast<std::uint64_t>(r),
                      StreamPurpose::Experiment) >>
          1;
      // The approach's name in the experiment decides run.approach, so one run config can
      // serve several approaches.
      std::vector<std::string> task_sets = sets;
      task_sets.push_back("run.approach=" + task.approach);
      task.config = load_run_config(config_paths[a].string(), task_sets, std::to_string(seed));
      const std::string side = worker_side(task.config);
      if (first_worker_side.empty())
        first_worker_side = side;
      else if (side != first_worker_side)
        throw InputError(config_paths[a].string() +
                         ": [physics], [scene], [controller] and the gp limits must be the same "
                         "for every approach of an experiment");
      e.tasks.push_back(std::move(task));
    }
  }
  std::ostringstream os;
  os << "# Effective experiment (written by snakebot experiment)\n"
     << toml::toml_formatter(t) << "\n";
  e.effective_text = os.str();
  return e;
}

}  // namespace snakebot
