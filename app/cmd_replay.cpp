// `snakebot replay`: simulates one trial of a genome (or a run's best genome in the trial that
// scored it) with worker's TrialRunner, as evolution does, and writes a self-contained HTML page
// that shows it in 3D (report/replay_page; docs/manual.md, "`snakebot replay`").
#include <unistd.h>

#include <cctype>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/genome_input.hpp"
#include "app/trial_options.hpp"
#include "common/base/config_reader.hpp"
#include "common/base/errors.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/trial/fitness_aggregate.hpp"
#include "common/trial/sim_def.hpp"
#include "common/trial/trial_result.hpp"
#include "common/trial/trial_spec.hpp"
#include "report/best_rerun.hpp"
#include "report/progress.hpp"
#include "report/replay_page.hpp"
#include "report/video.hpp"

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
  // --video FILE.gif|FILE.mp4 and --filmstrip FILE.png, and how they are drawn.
  std::string video_path;
  std::string filmstrip_path;
  std::string video_size = "640x360";
  double fps = 15.0;
  double speed = 1.0;
  int frames = 6;
  CLI::Option* size_option = nullptr;
  CLI::Option* fps_option = nullptr;
  CLI::Option* speed_option = nullptr;
  CLI::Option* frames_option = nullptr;
};

// What the command writes besides (or instead of) the page, checked before the trial runs.
struct Outputs {
  std::string page;  // "" when no page is asked for
  std::optional<report::VideoRequest> video;
  std::optional<report::FilmstripRequest> filmstrip;
  report::VideoTools tools;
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

// Each output goes to a file in an existing folder, and never onto a folder; checked before the
// trial runs, so that bad input costs nothing.
fs::path checked_out_path(const std::string& out, const std::string& option = "--out",
                          const std::string& example = "replay.html") {
  const fs::path path(out);
  if (fs::is_directory(path))
    throw InputError(option + " " + out + " is a folder; give the file's name, e.g. " +
                     (path / example).string());
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(parent))
    throw InputError(option + " " + out + ": the folder " + parent.string() +
                     " does not exist; create it first");
  return path;
}

// Every output checked, and the programs a video or filmstrip needs found, before the trial.
// `default_page` is the page written when no output is asked for ("" = none).
Outputs checked_outputs(const ReplayOptions& o, const std::string& default_page) {
  Outputs out;
  const bool media = !o.video_path.empty() || !o.filmstrip_path.empty();
  if (!o.out_path.empty())
    out.page = checked_out_path(o.out_path).string();
  else if (!media)
    out.page = checked_out_path(default_page).string();
  if (!media) return out;
  const report::FrameSize size = report::parse_frame_size(o.video_size, "--video-size");
  if (!o.video_path.empty()) {
    report::VideoRequest v;
    v.out = checked_out_path(o.video_path, "--video", "gait.gif");
    v.format = report::video_format(v.out, "--video");
    report::check_frame_size(size, v.format, "--video-size");
    v.size = size;
    v.fps = o.fps;
    v.speed = o.speed;
    out.video = v;
  }
  if (!o.filmstrip_path.empty()) {
    report::FilmstripRequest f;
    f.out = checked_out_path(o.filmstrip_path, "--filmstrip", "filmstrip.png");
    std::string ext = f.out.extension().string();
    for (char& c : ext)
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".png")
      throw InputError("--filmstrip " + o.filmstrip_path + ": a filmstrip is a PNG (FILE.png)");
    f.size = size;
    f.frames = o.frames;
    out.filmstrip = f;
  }
  // One file written twice would keep only the last.
  const auto same = [](const fs::path& a, const fs::path& b) {
    return fs::absolute(a).lexically_normal() == fs::absolute(b).lexically_normal();
  };
  if (!out.page.empty()) {
    if (out.video && same(out.video->out, out.page))
      throw InputError("--video " + o.video_path +
                       " is also the page's file (--out); give two names");
    if (out.filmstrip && same(out.filmstrip->out, out.page))
      throw InputError("--filmstrip " + o.filmstrip_path +
                       " is also the page's file (--out); give two names");
  }
  out.tools = report::find_video_tools();
  return out;
}

// A trial that could not run at all (status error) draws nothing worth a page.
void require_runnable(const report::ReplayTrial& t) {
  if (t.result.status == TrialStatus::Error)
    throw RuntimeFailure("the trial could not run (" + t.result.message + "); no page written");
}

double file_mb(const fs::path& path) {
  std::error_code ec;
  const auto bytes = fs::file_size(path, ec);
  return ec ? 0.0 : static_cast<double>(bytes) / 1e6;
}

// The page, the video and the filmstrip that were asked for, in that order.
void write_outputs(const report::ReplayTrial& t, const Outputs& out) {
  const std::string html = report::replay_page_html(t);
  const double step_s = t.def.physics.control_step_s;
  const double duration_s = static_cast<double>(t.rows.size() - 1) * step_s;
  if (!out.page.empty()) {
    report::write_replay_page(out.page, html);
    std::printf("wrote %s (%.2f MB, %zu control steps of %.0f ms)\n", out.page.c_str(),
                static_cast<double>(html.size()) / 1e6, t.rows.size() - 1, step_s * 1000.0);
  }
  const report::ProgressDisplay display = ::isatty(::fileno(stderr)) == 1
                                              ? report::ProgressDisplay::Shown
                                              : report::ProgressDisplay::Hidden;
  std::fflush(stdout);
  if (out.video) {
    const report::VideoRequest& v = *out.video;
    report::render_video(html, duration_s, v, out.tools, display);
    const std::size_t n = report::video_frame_times(duration_s, v.fps, v.speed).size();
    std::printf(
        "wrote %s (%.2f MB, %zu frames of %dx%d at %g fps: %.2f s of the trial in %.2f s)\n",
        v.out.string().c_str(), file_mb(v.out), n, v.size.width_px, v.size.height_px, v.fps,
        duration_s, static_cast<double>(n) / v.fps);
  }
  if (out.filmstrip) {
    const report::FilmstripRequest& f = *out.filmstrip;
    report::render_filmstrip(html, duration_s, f, out.tools);
    std::printf("wrote %s (%.2f MB, %d frames of %dx%d, 0 to %.2f s)\n", f.out.string().c_str(),
                file_mb(f.out), f.frames, f.size.width_px, f.size.height_px, duration_s);
  }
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
  const Outputs out = checked_outputs(o, "");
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
  write_outputs(t, out);
  return 0;
}

// --run DIR: `eval --run`'s re-run, then the chosen trial once more, recorded, with the run's
// SimDef (report::replay_best_genome, which the report's replay pages come from too).
int run_replay_run(const ReplayOptions& o) {
  const Outputs out = checked_outputs(o, (fs::path(o.run_dir) / "replay.html").string());
  const report::RunReplay replay = report::replay_best_genome(o.run_dir, o.trial);
  const report::ReplayTrial& t = replay.page;
  require_runnable(t);
  const report::BestRerun& r = replay.rerun;
  std::printf("%s %s, %s of stage-2 generation %d that scored it\n%s\n", t.title.c_str(),
              scene_text(t.spec.scene).c_str(), replay.which.c_str(), r.evolved.generation,
              trial_text(t.result, t.spec.trial_seed).c_str());
  std::printf("%s\n", rerun_verdict(r, "replayed", replay.identical).c_str());
  write_outputs(t, out);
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
                  "the page to write (HTML); with --run, default DIR/replay.html unless --video or "
                  "--filmstrip is given");
  cmd->add_option("--video", o->video_path,
                  "also (or instead of the page) a video of the trial as the page plays it: "
                  "FILE.gif or FILE.mp4 (the format from the extension); needs chromium and "
                  "ffmpeg");
  cmd->add_option("--filmstrip", o->filmstrip_path,
                  "also (or instead of the page) a filmstrip for print: FILE.png, --frames "
                  "moments side by side, each time under it; needs chromium and ffmpeg");
  o->size_option = cmd->add_option("--video-size", o->video_size,
                                   "WIDTHxHEIGHT of a video frame or a filmstrip tile, pixels "
                                   "(16..3840 each; even for MP4)")
                       ->capture_default_str();
  o->fps_option = cmd->add_option("--fps", o->fps, "frames per second of the video")
                      ->check(CLI::Range(1.0, 60.0))
                      ->capture_default_str();
  o->speed_option =
      cmd->add_option("--speed", o->speed,
                      "trial seconds per video second (2 = twice as fast: a 16 s trial in 8 s)")
          ->check(CLI::Range(0.1, 16.0))
          ->capture_default_str();
  o->frames_option = cmd->add_option("--frames", o->frames,
                                     "moments in the filmstrip, evenly spaced from 0 "
                                     "to the end of the trial")
                         ->check(CLI::Range(1, 24))
                         ->capture_default_str();
  cmd->callback([&run, o, trial_options] {
    if (o->genome_path.empty() && o->run_dir.empty())
      throw CLI::ValidationError("replay", "needs a GENOME file or --run DIR");
    check_trial_options(o->spec, trial_options);
    o->trial_chosen = trial_options.any_given();
    const bool video = !o->video_path.empty();
    const bool filmstrip = !o->filmstrip_path.empty();
    if (o->run_dir.empty() && o->out_path.empty() && !video && !filmstrip)
      throw CLI::ValidationError(
          "replay", "needs --out FILE.html (the page to write), --video or --filmstrip");
    if (!video && (o->fps_option->count() > 0 || o->speed_option->count() > 0))
      throw CLI::ValidationError("replay", "--fps and --speed need --video FILE");
    if (!filmstrip && o->frames_option->count() > 0)
      throw CLI::ValidationError("replay", "--frames needs --filmstrip FILE.png");
    if (!video && !filmstrip && o->size_option->count() > 0)
      throw CLI::ValidationError("replay", "--video-size needs --video or --filmstrip");
    run = [o] { return o->run_dir.empty() ? run_replay(*o) : run_replay_run(*o); };
  });
}

}  // namespace snakebot::app
