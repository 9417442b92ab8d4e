// `snakebot replay`: simulates one trial of a genome (or a run's best genome in the trial that
// scored it) with worker's TrialRunner, as evolution does, and writes a self-contained HTML page
// that shows it in 3D (report/replay_page; docs/manual.md, "`snakebot replay`").
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/genome_input.hpp"
#include "app/trial_options.hpp"
#include "common/config_reader.hpp"
#include "common/errors.hpp"
#include "common/fitness_aggregate.hpp"
#include "common/genome_xml.hpp"
#include "common/sim_def.hpp"
#include "common/trial_types.hpp"
#include "report/replay_page.hpp"
#include "report/simulation.hpp"

namespace snakebot::app {

namespace {

namespace fs = std::filesystem;

struct ReplayOptions {
  std::string genome_path;  // a genome, pool or hall-of-fame file; empty with --run
  std::string run_dir;      // --run: a run folder whose best genome is replayed
  TrialOptions spec;        // --scene, --rough, --map-seed, --trial-seed, --config
  GenomeChoice choice;      // --genome K: which genome of a pool or hall of fame
  // Whether the command line chose the trial (--scene .. --trial-seed); a hall of fame's genome
  // is replayed in its recorded trial otherwise.
  bool trial_chosen = false;
  std::size_t trial = 0;  // --run or a hall's genome: which recorded trial (0-based) the page shows
  CLI::Option* trial_option = nullptr;
  std::string out_path;  // the page; with --run, DIR/replay.html when not given
};

std::string trial_text(const TrialResult& r, std::uint64_t seed) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "trial seed %" PRIu64
                ": fitness %.2f  progress %.3f m  sensor activations %d  "
                "status %s",
                seed, r.fitness, r.progress_m, r.sensor_activations,
                std::string(name(r.status)).c_str());
  return buf + (r.message.empty() ? "" : ": " + r.message);
}

// The page goes to a file in an existing folder, and never onto a folder; checked before the
// trial runs, so that bad input costs nothing.
fs::path checked_out_path(const std::string& out) {
  const fs::path path(out);
  if (fs::is_directory(path))
    throw InputError("--out " + out + " is a folder; give the page's file name, e.g. " +
                     (path / "replay.html").string());
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(parent))
    throw InputError("--out " + out + ": the folder " + parent.string() +
                     " does not exist; create it first");
  return path;
}

// A trial that could not run at all (status error) draws nothing worth a page.
void require_runnable(const report::ReplayTrial& t) {
  if (t.result.status == TrialStatus::Error)
    throw RuntimeFailure("the trial could not run (" + t.result.message + "); no page written");
}

void write_page(const report::ReplayTrial& t, const fs::path& out) {
  const std::string html = report::replay_page_html(t);
  report::write_replay_page(out, html);
  std::printf("wrote %s (%.2f MB, %zu control steps of %.0f ms)\n", out.string().c_str(),
              static_cast<double>(html.size()) / 1e6, t.rows.size() - 1,
              t.def.physics.control_step_s * 1000.0);
}

// The one genome of `file` the page shows: --genome K, or the file's only genome.
std::size_t replayed_genome(const GenomeFile& file, const GenomeChoice& choice) {
  const std::vector<std::size_t> chosen = chosen_genomes(file, choice);
  const std::size_t n = file.records.size();
  if (chosen.empty()) throw InputError(file.path + " holds no genome, nothing to replay");
  if (chosen.size() > 1)
    throw InputError(file.path + " holds " + std::to_string(n) + " genomes, 0.." +
                     std::to_string(n - 1) +
                     ", and a page shows one: choose it with --genome K (`snakebot show " +
                     file.path + "` lists them)");
  return chosen.front();
}

int run_replay(const ReplayOptions& o) {
  const fs::path out = checked_out_path(o.out_path);
  // Any valid genome, sensing or not, as `eval` reads it.
  const GenomeFile file = read_genome_input(o.genome_path, GenomeRules{Sensing::On, TreeLimits{}},
                                            "replays its best genome in the trial that scored it");
  const std::size_t g = replayed_genome(file, o.choice);
  const std::size_t n = file.records.size();
  std::string title = o.genome_path;
  if (file.kind != GenomeFileKind::Genome)
    title += " genome " + std::to_string(g) + " (0.." + std::to_string(n - 1) + ")";

  // A hall of fame's genome in the trial that scored it, with its run's settings; any other in
  // the trial the options give.
  const bool recorded = file.hall && !o.trial_chosen;
  const HallOfFameEntry* entry = recorded ? &file.hall->entries[g] : nullptr;
  if (o.trial_option->count() > 0 && entry == nullptr)
    throw InputError("--trial " + std::to_string(o.trial) +
                     ": --trial picks one of the recorded trials of --run DIR or of a hall of "
                     "fame's genome; for " +
                     o.genome_path + " give the trial with --trial-seed");
  if (entry != nullptr && o.trial >= entry->trial_seeds.size())
    throw InputError("--trial " + std::to_string(o.trial) + ": " + title + " was scored in " +
                     (entry->trial_seeds.size() == 1
                          ? std::string("one trial, 0")
                          : std::to_string(entry->trial_seeds.size()) + " trials, 0.." +
                                std::to_string(entry->trial_seeds.size() - 1)));
  const SimDef def = entry != nullptr ? hall_sim_def(o.spec, o.genome_path) : trial_sim_def(o.spec);
  const TrialSpec trial = entry != nullptr ? TrialSpec{entry->scene, entry->trial_seeds[o.trial]}
                                           : TrialSpec{trial_scene(o.spec), o.spec.trial_seed};

  report::ReplayTrial t = report::record_replay_trial(file.records[g].genome, def, trial);
  require_runnable(t);
  t.title = title;
  t.subtitle = scene_text(trial.scene) + ", trial seed " + std::to_string(trial.trial_seed);
  if (entry != nullptr)
    std::printf("%s: %s\n", title.c_str(), hall_entry_text(*file.hall, g).c_str());
  else
    std::printf("%s %s\n", title.c_str(), scene_text(trial.scene).c_str());
  std::printf("%s\n", trial_text(t.result, trial.trial_seed).c_str());
  // One recorded trial is the whole fitness: the replay checks it.
  if (entry != nullptr && entry->trial_seeds.size() == 1)
    std::printf("%s\n", rerun_verdict(entry->fitness, fs::path(o.genome_path).filename().string(),
                                      t.result.fitness, file.hall->aggregate, 1, "replayed",
                                      t.result.fitness == entry->fitness)
                            .c_str());
  write_page(t, out);
  return 0;
}

// --run DIR: `eval --run`'s re-run, then the chosen trial once more, recorded, with the run's
// SimDef (report::replay_best_genome, which the report's replay pages come from too).
int run_replay_run(const ReplayOptions& o) {
  const fs::path out = checked_out_path(
      o.out_path.empty() ? (fs::path(o.run_dir) / "replay.html").string() : o.out_path);
  const report::RunReplay replay = report::replay_best_genome(o.run_dir, o.trial);
  const report::ReplayTrial& t = replay.page;
  require_runnable(t);
  const report::BestRerun& r = replay.rerun;
  std::printf("%s %s, %s of stage-2 generation %d that scored it\n%s\n", t.title.c_str(),
              scene_text(t.spec.scene).c_str(), replay.which.c_str(), r.evolved.generation,
              trial_text(t.result, t.spec.trial_seed).c_str());
  std::printf("%s\n", rerun_verdict(r, "replayed", replay.identical).c_str());
  write_page(t, out);
  return 0;
}

}  // namespace

void add_replay_command(CLI::App& app, CommandRun& run) {
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Simulate one trial of a genome (or, with --run DIR, a run's best genome in the trial that "
      "scored it) and write a self-contained HTML page that shows it in 3D");
  auto o = std::make_shared<ReplayOptions>();
  CLI::Option* genome = cmd->add_option(
      "GENOME", o->genome_path,
      "genome XML file (<genome>), a <genomes> pool or a run's hall_of_fame.xml (with --genome K; "
      "a hall's genome in the trial that scored it, unless trial options are given)");
  CLI::Option* run_dir = cmd->add_option(
      "--run", o->run_dir,
      "run folder: replay its best.xml in the trial that scored it, with the run's settings (the "
      "options --scene .. --config do not apply)");
  genome->excludes(run_dir);
  const TrialOptionHandles trial_options = add_trial_options(
      *cmd, o->spec, run_dir, "seed of the trial (ODE's generator, start perturbation)");
  add_sim_config_option(*cmd, o->spec, run_dir);
  add_genome_option(*cmd, o->choice,
                    "the genome K of a pool or hall of fame (from 0, in file order, as `show` "
                    "numbers them; default: the file's only genome)");
  o->choice.option->excludes(run_dir);
  o->trial_option =
      cmd->add_option("--trial", o->trial,
                      "with --run or a hall of fame's genome, scored in fitness.trials > 1: which "
                      "of its trials to show (0-based; 0 = the first, the one Figure 6 draws)")
          ->check(CLI::Range(0, 1000000))
          ->capture_default_str();
  cmd->add_option("--out", o->out_path,
                  "the page to write (HTML); with --run, default DIR/replay.html");
  cmd->callback([&run, o, trial_options] {
    if (o->genome_path.empty() && o->run_dir.empty())
      throw CLI::ValidationError("replay", "needs a GENOME file or --run DIR");
    check_trial_options(o->spec, trial_options);
    o->trial_chosen = trial_options.any_given();
    if (o->run_dir.empty() && o->out_path.empty())
      throw CLI::ValidationError("replay", "needs --out FILE.html (the page to write)");
    run = [o] { return o->run_dir.empty() ? run_replay(*o) : run_replay_run(*o); };
  });
}

}  // namespace snakebot::app
