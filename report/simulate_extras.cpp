#include "report/simulate_extras.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/base/errors.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/run/experiment_folder.hpp"
#include "common/run/run_folder.hpp"
#include "report/robustness.hpp"
#include "report/run_trials.hpp"
#include "worker/in_process_evaluator.hpp"

namespace snakebot::report {

namespace fs = std::filesystem;

namespace {

// "gt run-02"
std::string run_title(const std::string& approach, int run) {
  return approach + " " + run_folder_name(run);
}

// The best genomes whose run's SimDef could be read, each with it.
struct UsableGenomes {
  std::vector<BestOfRun> genomes;
  std::map<std::pair<std::string, int>, SimDef> defs;  // by (approach, run)
  const SimDef& def_of(const BestOfRun& g) const { return defs.at({g.approach, g.run}); }
};

// Every finished run's best genome into `extras` (and the problems of those that cannot be read),
// and those that can run: each runs with the SimDef of the run that evolved it.
UsableGenomes read_usable_genomes(const ExperimentFolder& ex, ReportExtras& extras) {
  BestGenomes best = read_best_genomes(ex);
  extras.best_genomes = best.genomes;
  extras.simulation_problems = best.problems;
  UsableGenomes usable;
  for (const BestOfRun& g : best.genomes) {
    const RunFolder* run = find_run(ex, g.approach, g.run);
    try {
      usable.defs.emplace(std::pair(g.approach, g.run), run_sim_def(*run));
      usable.genomes.push_back(g);
    } catch (const InputError& e) {
      extras.simulation_problems.push_back(e.what());
    }
  }
  return usable;
}

// The seed of every finished shared stage-1 run, the first genome of its pool.xml (the pool's best
// in the fresh plain trial that ranked it, copied as it is into generation 0 of both paired arms'
// run of the same number), as approach kSharedStage1Folder, into `usable` for the robustness
// re-runs only. (Its best.xml, the best-of-run, is not always in the pool.)
void add_shared_seeds(const ExperimentFolder& ex, UsableGenomes& usable, ReportExtras& extras) {
  for (const RunFolder& r : ex.stage1) {
    if (!r.finished()) continue;
    try {
      const std::vector<Genome> pool =
          read_genomes_file((r.dir / kPoolFile).string(), best_genome_rules());
      if (pool.empty()) throw InputError((r.dir / kPoolFile).string() + ": no genome in the pool");
      BestOfRun seed{kSharedStage1Folder, r.index, pool.front()};
      usable.defs.emplace(std::pair(seed.approach, seed.run), run_sim_def(r));
      usable.genomes.push_back(std::move(seed));
    } catch (const InputError& e) {
      extras.simulation_problems.push_back(e.what());
    }
  }
}

std::string figure6_note(Figure6Map map) {
  return map == Figure6Map::Evolution
             ? "The best finished run of each approach, re-run exactly as the evolution evaluated "
               "its best genome: its corridor map, the terrain of the generation that found it, "
               "its first trial seed (with one trial per genome the fitness is the run's best)."
             : "The best finished run of each approach, re-run on unseen map 0 of the robustness "
               "maps (rough corridor, its tall boxes as evolved).";
}

// The usable genome of approach `arm` whose run recorded the highest best fitness, if any.
const BestOfRun* best_run_of(const ExperimentFolder& ex, const UsableGenomes& usable,
                             const std::string& arm) {
  const BestOfRun* pick = nullptr;
  double best_fitness = -1.0;
  for (const BestOfRun& g : usable.genomes) {
    if (g.approach != arm) continue;
    const RunFolder* run = find_run(ex, g.approach, g.run);
    if (run->summary->best_fitness > best_fitness) {
      best_fitness = run->summary->best_fitness;
      pick = &g;
    }
  }
  return pick;
}

// replay_<arm>.html of the recorded trial, and its link; a problem if the trial could not run.
void add_replay_page(const std::string& arm, int run, const std::string& title,
                     const RunReplay& replay, const fs::path& out_dir, ReportExtras& extras) {
  if (replay.page.result.status == TrialStatus::Error) {
    extras.simulation_problems.push_back(title + ": no replay page, the trial could not run (" +
                                         replay.page.result.message + ")");
    return;
  }
  const std::string file = "replay_" + arm + ".html";
  write_replay_page(out_dir / file, replay_page_html(replay.page));
  const BestRerun& r = replay.rerun;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s, its best genome in the trial that scored it: stage-2 generation %d, %s, "
                "trial seed %" PRIu64 "; fitness %.1f (%s), the re-run %s the recorded %.1f",
                title.c_str(), r.evolved.generation, scene_text(replay.page.spec.scene).c_str(),
                replay.page.spec.trial_seed, replay.page.result.fitness,
                std::string(snakebot::name(replay.page.result.status)).c_str(),
                replay.identical ? "gives" : "differs from", r.recorded);
  extras.replays.push_back({arm, run, file, buf});
}

// The trial Figure 6 shows for `pick` and where it ran: the recorded one of the evolution map, or
// unseen map 0 (also when the evolution's trial could not be re-run).
std::pair<ReplayTrial, std::string> figure6_trial(const BestOfRun& pick, const RunFolder& run,
                                                  const std::optional<RunReplay>& replay,
                                                  const SimDef& def, const UnseenTrial& map0,
                                                  Figure6Map map) {
  if (map == Figure6Map::Evolution && replay) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "its evolution map, %s terrain as at stage-2 generation %d; in evolution "
                  "%.1f over %d trial(s)",
                  std::string(snakebot::name(replay->page.spec.scene.terrain)).c_str(),
                  replay->rerun.evolved.generation, run.summary->best_fitness,
                  replay->rerun.evolved.trials_per_genome);
    return {replay->page, buf};
  }
  return {record_replay_trial(pick.genome, def, unseen_corridor_trial(map0)),
          map == Figure6Map::Unseen
              ? "unseen map 0"
              : "unseen map 0: the trial of the evolution could not be re-run, see below"};
}

// The panel of `shown` and its caption, named by approach `arm`.
std::pair<TrajectoryPanel, Figure6Panel> figure6_panel(const std::string& arm,
                                                       const std::string& title,
                                                       const ReplayTrial& shown,
                                                       const std::string& where) {
  const TrialResult& result = shown.result;
  const std::string status = std::string(snakebot::name(result.status));
  char buf[256];
  // The picture's title is short; the seeds are in the caption beside it.
  std::snprintf(buf, sizeof buf, "%s: fitness %.1f%s", title.c_str(), result.fitness,
                result.status == TrialStatus::Ok ? "" : (" (" + status + ")").c_str());
  TrajectoryPanel panel = trajectory_panel("fig6_" + arm, buf, shown);
  std::snprintf(buf, sizeof buf, "%s: fitness %.1f (%s), map seed %" PRIu64 ", trial seed %" PRIu64,
                title.c_str(), result.fitness, status.c_str(), shown.spec.scene.map_seed,
                shown.spec.trial_seed);
  return {std::move(panel), Figure6Panel{arm, {}, "**" + arm + "**: " + buf + " (" + where + ")."}};
}

// Each approach's best finished run: its replay page and its Figure 6 panel (all of them drawn
// side by side and stacked), as `options` asks.
void add_best_runs(const ExperimentFolder& ex, const UsableGenomes& usable, const UnseenTrial& map0,
                   const fs::path& out_dir, const SimulationOptions& options, Rendering rendering,
                   BatchEvaluator& evaluator, ReportExtras& extras) {
  const bool pages = options.replays == ReplayPages::Write;
  if (!options.figure6 && !pages) return;
  fs::create_directories(out_dir);
  if (options.figure6) extras.figure6_note = figure6_note(options.figure6_map);
  std::vector<TrajectoryPanel> panels;
  std::vector<Figure6Panel> captions;
  for (const ArmRuns& a : ex.arms) {
    const BestOfRun* pick = best_run_of(ex, usable, a.name);
    if (!pick) continue;
    const RunFolder& run = *find_run(ex, pick->approach, pick->run);
    const std::string title = run_title(a.name, pick->run);
    say(options.feedback, "report: %s%s%s for %s\n", options.figure6 ? "figure 6" : "",
        options.figure6 && pages ? " and " : "", pages ? "replay page" : "", title.c_str());
    // The trial that scored the best genome, recorded: the replay page's, and Figure 6's on the
    // evolution map.
    std::optional<RunReplay> replay;
    try {
      replay = replay_best_genome(run.dir, 0, evaluator);
    } catch (const InputError& e) {
      extras.simulation_problems.push_back(e.what());
    }
    if (pages && replay) add_replay_page(a.name, pick->run, title, *replay, out_dir, extras);
    if (!options.figure6) continue;
    const auto [shown, where] =
        figure6_trial(*pick, run, replay, usable.def_of(*pick), map0, options.figure6_map);
    if (shown.rows.empty()) {
      extras.simulation_problems.push_back(title + ": no Figure 6, the trial recorded nothing (" +
                                           shown.result.message + ")");
      continue;
    }
    auto [panel, caption] = figure6_panel(a.name, title, shown, where);
    panels.push_back(std::move(panel));
    captions.push_back(std::move(caption));
  }
  if (panels.empty()) return;
  const std::vector<FigureResult> figures = write_trajectory_figures(out_dir, panels, rendering);
  for (std::size_t i = 0; i < figures.size(); ++i) {
    captions[i].figure = figures[i];
    extras.figure6.push_back(std::move(captions[i]));
  }
  extras.figure6_stacked = write_stacked_trajectory_figure(out_dir, "fig6", panels, rendering);
}

// How many of the unseen maps have their tall boxes rearranged, how, and which.
std::string rearranged_note(const std::vector<UnseenTrial>& trials) {
  const auto rearranged = std::count_if(trials.begin(), trials.end(), [](const UnseenTrial& t) {
    return t.arrangement != BoxArrangement::AsEvolved;
  });
  std::string s = std::to_string(rearranged) + " of the " + std::to_string(trials.size()) +
                  " maps have their tall boxes rearranged (`--rearranged`)";
  if (rearranged == 0) return s + ": all stand where evolution saw them.";
  return s +
         ", as the paper's \"differently arranged obstacles\": sides swapped (the first group on "
         "the right wall, the second on the left, each over its own stretch of the corridor) or "
         "shifted (both groups on their own walls, moved toward the start by the first group's "
         "length, 0.15 of the way in the paper's corridor); widths, protrusion and height as "
         "evolved. By map: " +
         arrangements_text(trials) + ".";
}

// The robustness table: every usable genome on the unseen `trials`.
void add_robustness(const UsableGenomes& usable, const std::vector<UnseenTrial>& trials,
                    const SimulationOptions& options, BatchEvaluator& evaluator,
                    ReportExtras& extras) {
  say(options.feedback, "report: robustness: %zu genomes x %zu unseen trials\n",
      usable.genomes.size(), trials.size());
  std::vector<const SimDef*> defs;
  for (const BestOfRun& g : usable.genomes)
    defs.push_back(&usable.def_of(g));
  const auto fitness =
      rerun_on_unseen_trials(usable.genomes, defs, trials, evaluator, options.feedback);
  extras.robustness = robustness_table(usable.genomes, trials, fitness, options.success_threshold);
  const auto seeds =
      std::count_if(usable.genomes.begin(), usable.genomes.end(),
                    [](const BestOfRun& g) { return g.approach == kSharedStage1Folder; });
  const std::string seeds_text =
      seeds == 0 ? std::string()
                 : ", and the seed of every finished shared stage-1 run (" + std::to_string(seeds) +
                       ", row stage1: the first genome of its pool.xml, sensorless, evolved on "
                       "the plain, which both paired arms' run of the same number copy into "
                       "their generation 0)";
  char note[768];
  std::snprintf(note, sizeof note,
                "Every finished run's best genome (%zu)%s re-evaluated on %d unseen corridor maps "
                "(rough terrain; map and trial seeds derived from report seed %" PRIu64
                ", stage 3, which no evolution uses), one trial each, with its run's simulation "
                "settings.",
                usable.genomes.size() - static_cast<std::size_t>(seeds), seeds_text.c_str(),
                options.robustness_trials, options.report_seed);
  extras.robustness_note = std::string(note) + " " + rearranged_note(trials);
  extras.robustness_fitness = fitness;
  extras.robustness_genomes = usable.genomes;
  extras.robustness_trials = trials;
}

}  // namespace

ReportExtras simulate_report_extras(const ExperimentFolder& ex, const fs::path& out_dir,
                                    const SimulationOptions& options, Rendering rendering) {
  InProcessEvaluator here(default_sim_def(), best_genome_rules());
  return simulate_report_extras(ex, out_dir, options, rendering, here);
}

ReportExtras simulate_report_extras(const ExperimentFolder& ex, const fs::path& out_dir,
                                    const SimulationOptions& options, Rendering rendering,
                                    BatchEvaluator& evaluator) {
  ReportExtras extras;
  const int rearranged =
      options.rearranged_trials.value_or(default_rearranged(options.robustness_trials));
  if (rearranged < 0 || rearranged > options.robustness_trials)
    throw InputError("report: " + std::to_string(rearranged) + " rearranged maps asked for, of " +
                     std::to_string(options.robustness_trials) +
                     " unseen maps (--rearranged must be 0 to --robustness)");
  const UsableGenomes usable = read_usable_genomes(ex, extras);
  // Map 0 also serves Figure 6 without robustness trials.
  const std::vector<UnseenTrial> trials =
      unseen_trials(options.report_seed, std::max(1, options.robustness_trials), rearranged);
  add_best_runs(ex, usable, trials[0], out_dir, options, rendering, evaluator, extras);
  if (options.robustness_trials > 0 && !usable.genomes.empty()) {
    // The seeds are re-run beside the arms' bests, on the same trials, for the comparison.
    UsableGenomes rerun = usable;
    add_shared_seeds(ex, rerun, extras);
    add_robustness(rerun, trials, options, evaluator, extras);
  }
  return extras;
}

}  // namespace snakebot::report
