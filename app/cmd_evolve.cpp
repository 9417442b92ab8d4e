// snakebot evolve: one evolution run, started or resumed. Every rank runs this command: rank 0
// is the master; ranks 1.. are workers that serve trials until the master says stop. With one
// rank the master evaluates in-process.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/commands.hpp"
#include "common/checkpoint.hpp"
#include "common/config_reader.hpp"
#include "common/errors.hpp"
#include "common/mpi_env.hpp"
#include "common/stop_signal.hpp"
#include "master/evolution.hpp"
#include "master/run_config.hpp"
#include "worker/serve.hpp"
#include "worker/trial_service.hpp"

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
// folder's config.toml) with the overrides applied.
RunConfig effective_config(const EvolveArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (!a.seed_pool.empty()) sets.push_back("run.seed_pool=\"" + a.seed_pool + "\"");
  const std::string path =
      !a.config.empty() ? a.config : (fs::path(a.resume) / "config.toml").string();
  return load_run_config(path, sets, a.seed);
}

// The checkpoint to resume from; the previous one only when asked, and saying so.
CheckpointState load_checkpoint(const EvolveArgs& a) {
  const std::string current = (fs::path(a.resume) / kCheckpointFile).string();
  const std::string previous = (fs::path(a.resume) / kPreviousCheckpointFile).string();
  if (!fs::exists(current) && !fs::exists(previous))
    throw InputError(a.resume + ": no checkpoint to resume from (is it a run folder?)");
  try {
    return read_checkpoint(current);
  } catch (const InputError& e) {
    if (!a.fallback_previous)
      throw InputError(std::string(e.what()) +
                       " (add --fallback-previous to resume from checkpoint.prev.xml)");
    std::fprintf(stderr, "snakebot: %s\nsnakebot: falling back to %s, as asked\n", e.what(),
                 previous.c_str());
    return read_checkpoint(previous);
  }
}

int run_master(const EvolveArgs& a, const RunConfig& config, JobRunner& runner) {
  EvolveOutcome outcome;
  if (!a.resume.empty()) {
    CheckpointState cp = load_checkpoint(a);
    const RunConfig stored =
        read_run_config(parse_toml_text(cp.config_text, a.resume + " checkpoint config"),
                        a.resume + " checkpoint config");
    const auto diffs = evolution_differences(stored.effective, config.effective);
    if (!diffs.empty()) {
      std::string list;
      for (const auto& d : diffs)
        list += "\n  " + d;
      throw InputError(a.resume +
                       ": refusing to resume with a config that changes the evolution:" + list);
    }
    outcome = resume_run(config, std::move(cp), a.resume, runner);
  } else {
    outcome = start_run(config, a.out, runner);
  }
  (void)outcome;
  return 0;
}

int run_evolve(const EvolveArgs& a) {
  MpiEnvironment mpi(nullptr, nullptr);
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
  const GenomeRules rules{Sensing::On, config.gp.limits};
  if (!master) {
    TrialRunner trials(config.sim);
    serve_jobs([&](std::string_view r) { return handle_trial_request(r, trials, rules); },
               config.dispatch.poll_interval_us);
    return 0;
  }
  if (mpi.size() == 1) {
    TrialRunner trials(config.sim);
    InProcessRunner runner(
        [&](std::string_view r) { return handle_trial_request(r, trials, rules); });
    return run_master(a, config, runner);
  }
  // The dispatcher's destructor sends Stop to every worker, also when the master fails on bad
  // input. A worker that died or hangs cannot be stopped that way: then every rank is aborted.
  try {
    MpiDispatcher dispatcher(mpi.size(), config.dispatch);
    return run_master(a, config, dispatcher);
  } catch (const RuntimeFailure& e) {
    std::fprintf(
        stderr,
        "snakebot: failure: %s\nsnakebot: aborting all ranks; the last checkpoint stays valid\n",
        e.what());
    abort_all_ranks(static_cast<int>(ExitCode::Failure));
  }
}

}  // namespace

void add_evolve_command(CLI::App& app, CommandRun& run) {
  auto args = std::make_shared<EvolveArgs>();
  CLI::App* cmd = app.add_subcommand(
      "evolve", "Run one evolution (start with --config/--out, or continue with --resume)");
  cmd->add_option("--config", args->config, "Run configuration (TOML), e.g. configs/gt.toml");
  cmd->add_option("--out", args->out, "Run folder to create");
  cmd->add_option("--resume", args->resume, "Run folder to continue from its checkpoint");
  cmd->add_option("--seed", args->seed, "Run seed (overrides run.seed)");
  cmd->add_option("--seed-pool", args->seed_pool,
                  "Pool file (<genomes> XML) to seed stage 2 from, skipping stage 1");
  cmd->add_option("--set", args->sets, "Override a config key, e.g. --set gp.population_size=50")
      ->take_all();
  cmd->add_flag("--fallback-previous", args->fallback_previous,
                "With --resume: use checkpoint.prev.xml if checkpoint.xml is corrupt");
  cmd->callback([args, cmd, &run] {
    if (args->resume.empty() && (args->config.empty() || args->out.empty()))
      throw CLI::ValidationError("evolve", "needs --config FILE --out DIR, or --resume DIR");
    if (!args->resume.empty() && !args->out.empty())
      throw CLI::ValidationError("evolve",
                                 "--resume continues a run in its own folder; drop --out");
    (void)cmd;
    run = [args] { return run_evolve(*args); };
  });
}

}  // namespace snakebot::app
