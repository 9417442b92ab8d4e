#include "report/run_report.hpp"

#include <cinttypes>
#include <cstdio>

#include "common/base/errors.hpp"
#include "common/base/parse_number.hpp"
#include "common/run/best_files.hpp"
#include "common/run/run_folder.hpp"
#include "common/run/run_summary.hpp"
#include "common/trial/batch_evaluator.hpp"
#include "report/figure6.hpp"
#include "report/figure6_panels.hpp"
#include "report/gnuplot.hpp"
#include "report/replay_page.hpp"
#include "report/report_markdown.hpp"
#include "report/run_convergence.hpp"

namespace snakebot::report {

namespace fs = std::filesystem;

namespace {

// The run folder at `run_dir`, read; InputError when it is not one, cannot be read or has no
// generation yet.
RunFolder read_reported_run(const fs::path& run_dir) {
  const std::string where = run_dir.string();
  if (!fs::is_directory(run_dir))
    throw InputError(where + ": not a folder (expected a run folder)");
  if (!is_run_folder(run_dir))
    throw InputError(where +
                     ": not a run folder (no summary.json, config.toml or checkpoint.xml); give a "
                     "folder written by snakebot evolve, or `snakebot report DIR` for an "
                     "experiment folder");
  RunFolder run = read_run_folder(run_dir);
  if (!run.problem.empty()) throw InputError(run.problem);
  if (!run.summary)
    throw InputError(where +
                     ": no generation yet (no summary.json): the run has not finished its first "
                     "generation");
  return run;
}

// The best genome in the trial that scored it: the trajectory's and the replay page's trial;
// none (and in `why` why not) when there is no such genome or its trial could not run.
std::optional<RunReplay> best_trial(const fs::path& run_dir, BatchEvaluator& evaluator,
                                    std::string& why) {
  std::optional<RunReplay> replay;
  try {
    replay = replay_best_genome(run_dir, 0, evaluator);
  } catch (const InputError& e) {
    why = e.what();
  }
  if (replay && replay->page.result.status == TrialStatus::Error) {
    why = "the best genome's trial could not run (" + replay->page.result.message + ")";
    replay.reset();
  }
  return replay;
}

// trajectory.{gp,png,pdf} of the best trial and, unless asked not to, replay.html.
void write_best_trial_figures(const fs::path& run_dir, const fs::path& out_dir,
                              const RunReplay& replay, const RunReportOptions& options,
                              RunReportResult& result) {
  const TrialResult& t = replay.page.result;
  std::string title = run_dir.filename().string() + ": fitness " + fmt("%.1f", t.fitness);
  if (t.status != TrialStatus::Ok) title += " (" + std::string(snakebot::name(t.status)) + ")";
  result.trajectory =
      write_trajectory_figures(out_dir, {trajectory_panel("trajectory", title, replay.page)},
                               options.rendering)
          .front();
  if (options.replay == ReplayPages::Write) {
    result.replay = out_dir / "replay.html";
    write_replay_page(*result.replay, replay_page_html(replay.page));
  }
}

// The title and what the run is: approach, seed, status, where it is, its best fitness.
std::string run_heading(const fs::path& run_dir, const RunSummary& s,
                        const RunReportOptions& options) {
  const std::string threshold = fmt("%g", options.success_threshold);
  std::string md = "# Run report\n\n";
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "Run folder: `%s` (approach %s, seed %" PRIu64
                "). Status %s at stage %u, generation %u: %" PRIu64 " evaluations, %" PRIu64
                " trials simulated, %.0f s. Written by `snakebot report --run`.\n\n",
                run_dir.string().c_str(), s.approach.c_str(), s.seed,
                std::string(snakebot::name(s.status)).c_str(), stage_number(s.stage), s.generation,
                s.evaluations, s.simulations, s.wall_seconds);
  md += buf;
  md += s.stage == Stage::Locomotion
            ? "Still in stage 1 (sensorless, on the plain): no corridor fitness yet.\n\n"
            : "Best fitness " + fmt("%.1f", s.best_fitness) +
                  (s.reached_target ? " (reached the target)" : "") +
                  (s.best_fitness > options.success_threshold
                       ? ", above " + threshold + " (past the last tall boxes)"
                       : "") +
                  ".\n\n";
  return md;
}

std::string convergence_section(const FigureResult& convergence, double success_threshold) {
  std::string md = "## Convergence\n\n" + figure_markdown(convergence, "Convergence");
  md +=
      "A panel per stage: the best fitness of each generation (thick), the population's mean ± "
      "standard deviation (band) and median (dashed); a triangle where the corridor got its "
      "rough terrain; the dashed line at fitness " +
      fmt("%g", success_threshold) +
      ". Generations count from 0 within each stage. Data: `convergence_stage<S>.dat` "
      "(generation, best, mean, median, std, rough).\n\n";
  return md;
}

std::string best_genome_section(const fs::path& run_dir) {
  std::string md = "## Best genome\n\n";
  const std::optional<std::string> best = read_best_text(run_dir);
  md += best ? "```\n" + *best + (best->empty() || best->back() != '\n' ? "\n" : "") + "```\n\n"
             : "No best.txt yet.\n\n";
  return md;
}

std::string trajectory_section(const std::optional<RunReplay>& replay,
                               const RunReportResult& result) {
  std::string md = "## Trajectory of the best bot\n\n";
  if (!replay) return md + "None: " + result.why + "\n\n";
  const BestRerun& r = replay->rerun;
  const ReplayTrial& t = replay->page;
  md += figure_markdown(*result.trajectory, "Trajectory");
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "The best genome re-run in the trial that scored it (stage-2 generation %d, %s, "
                "trial seed %" PRIu64
                "%s): fitness %.1f (%s). Its re-run gives %s (recorded %s): "
                "%s. ",
                r.evolved.generation, scene_text(t.spec.scene).c_str(), t.spec.trial_seed,
                r.evolved.trials.size() > 1 ? ", the first of its trials" : "", t.result.fitness,
                std::string(snakebot::name(t.result.status)).c_str(),
                format_double(r.rerun).c_str(), format_double(r.recorded).c_str(),
                replay->identical ? "identical" : "different");
  md += buf;
  md +=
      "Seen from above: the centre of mass (thick) and the central segment (thin) over the "
      "walls, tall boxes and small boxes (the replay page's colours), fitness 100 dashed "
      "green and the exit red; a circle at the start, a square at the end (a triangle where "
      "the bot leaves the corridor, if it does), a dot every " +
      fmt("%g", time_mark_interval(t.rows.empty() ? 0.0 : t.rows.back().time_s)) +
      " s labelled with its time in seconds. Data: `trajectory.dat` (time, centre of mass x y, "
      "segment 7 x y; metres), `trajectory_map.dat`.\n\n";
  return md;
}

std::string replay_section(const RunReportResult& result, const RunReportOptions& options) {
  std::string md = "## Replay\n\n";
  if (result.replay)
    md +=
        "[replay.html](replay.html): that trial in 3D, as `snakebot replay --run` writes it (a "
        "self-contained page, to open offline in any browser with WebGL; `h` lists the keys).\n\n";
  else if (options.replay == ReplayPages::Skip)
    md += "Not written (`--no-replay`).\n\n";
  else
    md += "None: " + result.why + "\n\n";
  return md;
}

}  // namespace

RunReportResult write_run_report(const fs::path& run_dir, const fs::path& out_dir,
                                 const RunReportOptions& options, BatchEvaluator& evaluator) {
  const RunFolder run = read_reported_run(run_dir);
  fs::create_directories(out_dir);
  RunReportResult result;
  result.markdown = out_dir / "report.md";
  result.convergence = write_run_convergence(run, out_dir, "convergence", options.rendering,
                                             options.success_threshold);
  const std::optional<RunReplay> replay = best_trial(run_dir, evaluator, result.why);
  if (replay) write_best_trial_figures(run_dir, out_dir, *replay, options, result);

  std::string md = run_heading(run_dir, *run.summary, options);
  md += convergence_section(result.convergence, options.success_threshold);
  md += best_genome_section(run_dir);
  md += trajectory_section(replay, result);
  md += replay_section(result, options);
  write_text_file(result.markdown, md);
  return result;
}

}  // namespace snakebot::report
