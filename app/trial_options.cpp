#include "app/trial_options.hpp"

#include <filesystem>

#include "app/cli_checks.hpp"
#include "common/base/config_reader.hpp"
#include "common/base/errors.hpp"
#include "common/base/parse_number.hpp"
#include "common/run/effective_config.hpp"
#include "common/run/run_folder.hpp"
#include "common/trial/fitness_aggregate.hpp"
#include "report/run_trials.hpp"

namespace snakebot::app {

TrialOptionHandles add_trial_options(CLI::App& cmd, TrialOptions& o, CLI::Option* run_dir,
                                     const std::string& trial_seed_help) {
  TrialOptionHandles h;
  h.scene = cmd.add_option("--scene", o.scene, "plain or corridor")
                ->check(CLI::IsMember({"plain", "corridor"}))
                ->capture_default_str()
                ->excludes(run_dir);
  h.rough = cmd.add_flag("--rough", o.rough,
                         "rough terrain in the corridor (small boxes from the map seed)")
                ->excludes(run_dir);
  h.map_seed = cmd.add_option("--map-seed", o.map_seed, "seed of the rough terrain")
                   ->check(seed_check())
                   ->capture_default_str()
                   ->excludes(run_dir);
  h.trial_seed = cmd.add_option("--trial-seed", o.trial_seed, trial_seed_help)
                     ->check(seed_check())
                     ->capture_default_str()
                     ->excludes(run_dir);
  return h;
}

bool TrialOptionHandles::any_given() const {
  for (const CLI::Option* option : {scene, rough, map_seed, trial_seed})
    if (option != nullptr && option->count() > 0) return true;
  return false;
}

void add_sim_config_option(CLI::App& cmd, TrialOptions& o, CLI::Option* run_dir) {
  cmd.add_option("--config", o.config_path,
                 "TOML config whose [physics], [scene], [controller] override the defaults")
      ->excludes(run_dir);
}

void check_trial_options(const TrialOptions& o, const TrialOptionHandles& h) {
  for (const CLI::Option* corridor_only : {h.rough, h.map_seed})
    if (o.scene == "plain" && corridor_only->count() > 0)
      throw CLI::ValidationError(corridor_only->get_name(),
                                 "shapes only the corridor: add --scene corridor");
}

SceneSpec trial_scene(const TrialOptions& o) {
  SceneSpec scene;
  scene.kind = *scene_kind_from_name(o.scene);
  scene.terrain = o.rough ? Terrain::Rough : Terrain::Smooth;
  scene.map_seed = o.map_seed;
  return scene;
}

SimDef trial_sim_def(const TrialOptions& o) {
  if (o.config_path.empty()) return default_sim_def();
  const toml::table table = parse_toml_file(o.config_path);
  TableReader root(table, o.config_path);
  return read_sim_def(root);
}

SimDef hall_sim_def(const TrialOptions& o, const std::string& hall_path) {
  if (!o.config_path.empty()) return trial_sim_def(o);
  const std::filesystem::path dir = std::filesystem::path(hall_path).parent_path();
  if (!std::filesystem::exists(dir / kConfigFile))
    throw InputError(hall_path + ": a hall of fame's genomes are re-run with their run's " +
                     "simulation settings, and there is no " + kConfigFile +
                     " beside it: give the run's config with --config RUN/" + kConfigFile +
                     " (or other trials with --scene, --trial-seed, ...)");
  RunFolder run;
  run.dir = dir;
  return report::run_sim_def(run);
}

std::string rerun_verdict(double recorded, const std::string& source, double rerun,
                          FitnessAggregate aggregate, std::size_t trials, const char* verb,
                          bool same) {
  return "recorded fitness " + format_double(recorded) + " (" + source + "), " + verb + " " +
         format_double(rerun) + " (" + std::string(aggregate_name(aggregate)) + " of " +
         std::to_string(trials) + " trial" + (trials == 1 ? "" : "s") +
         "): " + (same ? "identical" : "different");
}

std::string rerun_verdict(const report::BestRerun& r, const char* verb, bool same) {
  return rerun_verdict(r.recorded, "summary.json", r.rerun, r.evolved.aggregate,
                       r.evolved.trials.size(), verb, same);
}

}  // namespace snakebot::app
