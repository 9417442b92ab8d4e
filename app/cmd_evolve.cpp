// snakebot evolve: one evolution run, started or resumed. Every rank runs this command: rank 0
// is the master; ranks 1.. are workers that serve trials until the master says stop. With one
// rank the master evaluates in-process.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cluster.hpp"
#include "app/commands.hpp"
#include "app/install_paths.hpp"
#include "common/base/errors.hpp"
#include "common/base/stop_signal.hpp"
#include "common/cluster/mpi_env.hpp"
#include "common/run/checkpoint.hpp"
#include "common/run/effective_config.hpp"
#include "master/evolution.hpp"
#include "master/run_checkpoint.hpp"
#include "master/run_config.hpp"

namespace snakebot::app {

namespace {

namespace fs = std::filesystem;

struct EvolveArgs {
  std::string config;
  std::string out;
  std::string resume;
  std::string seed;
  std::string seed_pool;
  std::vector<std::string> sets;
  bool fallback_previous = false;
};

// The effective config of this invocation: FILE (or, when resuming without --config, the run
// folder's config.toml, or the checkpoint's copy if that is missing) with the overrides applied.
RunConfig effective_config(const EvolveArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (!a.seed_pool.empty()) sets.push_back("run.seed_pool=\"" + a.seed_pool + "\"");
  if (a.resume.empty() || !a.config.empty()) {
    // Said before any file of the folder is read (the folder may not exist).
    if (!a.resume.empty()) check_run_to_resume(a.resume);
    return load_run_config(a.config, sets, a.seed);
  }
  check_run_to_resume(a.resume);
  const fs::path stored = fs::path(a.resume) / kConfigFile;
  if (fs::exists(stored)) return load_run_config(stored.string(), sets, a.seed);
  // config.toml was deleted: the checkpoint holds the run's config (the master writes
  // config.toml again and says so in the log).
  const CheckpointFallback fallback =
      a.fallback_previous ? CheckpointFallback::Previous : CheckpointFallback::Never;
  return load_run_config_text(checkpoint_config_text(a.resume, fallback),
                              (fs::path(a.resume) / kCheckpointFile).string() + " (its config)",
                              sets, a.seed);
}

int run_master(const EvolveArgs& a, const RunConfig& config, BatchEvaluator& evaluator) {
  if (!a.resume.empty())
    continue_run(config, a.resume, evaluator,
                 a.fallback_previous ? CheckpointFallback::Previous : CheckpointFallback::Never);
  else
    start_run(config, a.out, evaluator);
  return 0;
}

int run_evolve(const EvolveArgs& a, const MpiEnvironment& mpi) {
  // Every rank handles the stop signals: workers keep serving until the master's Stop.
  install_stop_handlers();
  const bool master = mpi.rank() == 0;
  RunConfig config;
  try {
    config = effective_config(a);
  } catch (const InputError&) {
    // Every rank reads the same config and fails alike; only the master says so.
    if (master) throw;
    return static_cast<int>(ExitCode::BadInput);
  }
  return run_cluster(mpi, cluster_setup(config),
                     [&](BatchEvaluator& evaluator) { return run_master(a, config, evaluator); });
}

}  // namespace

void add_evolve_command(CLI::App& app, CommandRun& run, MpiSession& mpi) {
  auto args = std::make_shared<EvolveArgs>();
  CLI::App* cmd = app.add_subcommand(
      "evolve",
      "Run one evolution: start it with --config FILE --out DIR (both required), or continue it "
      "with --resume DIR");
  cmd->add_option("--config", args->config,
                  "Run configuration (TOML), e.g. configs/gt.toml; required to start a run; with "
                  "--resume, read instead of DIR/config.toml")
      ->type_name("FILE")
      ->transform([](const std::string& path) { return find_config(path); });
  cmd->add_option("--out", args->out,
                  "Run folder to create (new or empty); required to start a run")
      ->type_name("DIR");
  cmd->add_option("--resume", args->resume,
                  "Run folder to continue from its checkpoint (instead of --out)")
      ->type_name("DIR");
  // A string, so that a bad seed is named as --seed by load_run_config.
  cmd->add_option("--seed", args->seed,
                  "Run seed, 0..9223372036854775807 (default: run.seed of the config)")
      ->type_name("UINT");
  cmd->add_option("--seed-pool", args->seed_pool,
                  "Pool file (<genomes> XML) to seed stage 2 from, skipping stage 1 (default: "
                  "run.seed_pool of the config, usually none)")
      ->type_name("FILE");
  cmd->add_option("--set", args->sets,
                  "Override a config key, the value in TOML (a bare word is a string), e.g. --set "
                  "gp.population_size=50 (default: none)")
      ->type_name("KEY=VALUE")
      ->default_str("")
      ->take_all();
  cmd->add_flag("--fallback-previous", args->fallback_previous,
                "With --resume: use checkpoint.prev.xml if checkpoint.xml is corrupt");
  cmd->footer(
      "Start:    snakebot evolve --config FILE --out DIR [--seed N] [--seed-pool FILE] [--set "
      "KEY=VALUE ...]\n"
      "Continue: snakebot evolve --resume DIR [--config FILE] [--set KEY=VALUE ...] "
      "[--fallback-previous]");
  cmd->callback([args, cmd, &run, &mpi] {
    if (args->resume.empty() && (args->config.empty() || args->out.empty()))
      throw CLI::ValidationError("evolve", "needs --config FILE --out DIR, or --resume DIR");
    if (!args->resume.empty() && !args->out.empty())
      throw CLI::ValidationError("evolve",
                                 "--resume continues a run in its own folder; drop --out");
    (void)cmd;
    run = [args, &mpi] { return run_evolve(*args, mpi.get()); };
  });
}

}  // namespace snakebot::app
