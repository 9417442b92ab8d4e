#include "report/simulation.hpp"

#include <algorithm>
#include <cinttypes>
#include <climits>
#include <cmath>
#include <cstdio>
#include <map>

#include "common/best_files.hpp"
#include "common/config_reader.hpp"
#include "common/effective_config.hpp"
#include "common/errors.hpp"
#include "common/evolution_trials.hpp"
#include "common/experiment_folder.hpp"
#include "common/fitness_config.hpp"
#include "common/genome_xml.hpp"
#include "common/parse_number.hpp"
#include "common/run_folder.hpp"
#include "common/stats_csv.hpp"
#include "worker/scene.hpp"
#include "worker/trial.hpp"
#include "worker/trial_service.hpp"

namespace snakebot::report {

namespace fs = std::filesystem;

namespace {

const RunFolder* find_run(const ExperimentFolder& ex, const std::string& approach, int index) {
  for (const ArmRuns& a : ex.arms)
    if (a.name == approach)
      for (const RunFolder& r : a.runs)
        if (r.index == index) return &r;
  return nullptr;
}

// As the replay page sees the box (one classification for both pictures).
ObstacleKind classify(const BoxSpec& b, const SceneLayout& layout) {
  const std::string_view kind = box_kind(b, layout);
  if (kind == "rough") return ObstacleKind::SmallBox;
  return kind == "tall_box" ? ObstacleKind::TallBox : ObstacleKind::Wall;
}

// "gt run-02"
std::string run_title(const std::string& approach, int run) {
  return approach + " " + run_folder_name(run);
}

}  // namespace

GenomeRules best_genome_rules() {
  GenomeRules rules{Sensing::On, TreeLimits{}};
  rules.limits.max_depth = 1000;
  rules.limits.max_size = 1000000;
  return rules;
}

BatchEvaluator& ReportEvaluator::local_evaluator(const SimDef& def) {
  for (auto& [d, e] : local_)
    if (d == def) return *e;
  local_.emplace_back(def, std::make_unique<InProcessEvaluator>(def, best_genome_rules()));
  return *local_.back().second;
}

std::vector<TrialResult> ReportEvaluator::evaluate(const std::vector<ReportJob>& jobs,
                                                   const Feedback& feedback, Progress* progress) {
  // Jobs grouped by evaluator (in order of first appearance), each group one batch.
  std::vector<std::pair<BatchEvaluator*, std::vector<std::size_t>>> groups;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    BatchEvaluator* e = served_evaluator_ != nullptr && *jobs[i].def == served_
                            ? served_evaluator_
                            : &local_evaluator(*jobs[i].def);
    auto g =
        std::find_if(groups.begin(), groups.end(), [&](const auto& x) { return x.first == e; });
    if (g == groups.end()) g = groups.insert(groups.end(), {e, {}});
    g->second.push_back(i);
  }
  // Said for the long batches (those with a progress count), not for the re-run of one genome;
  // before the progress line, which then redraws itself alone on its line.
  if (progress != nullptr) {
    for (const auto& [evaluator, indices] : groups)
      if (evaluator == served_evaluator_)
        say(feedback, "report: %zu trials on %d job slot(s)\n", indices.size(),
            evaluator->parallelism());
    progress->advance(0);
  }
  std::vector<TrialResult> results(jobs.size());
  for (const auto& [evaluator, indices] : groups) {
    std::vector<TrialJob> batch;
    for (std::size_t i : indices)
      batch.push_back(TrialJob{jobs[i].genome, jobs[i].trial});
    // Counted in batches of a few trials per job slot (the slots idle only at a batch's end);
    // without a progress line, all at once.
    const std::size_t step =
        progress != nullptr && progress->shown()
            ? 16 * static_cast<std::size_t>(std::max(1, evaluator->parallelism()))
            : batch.size();
    for (std::size_t from = 0; from < batch.size(); from += step) {
      const std::size_t to = std::min(batch.size(), from + step);
      TrialBatch done = evaluator->evaluate(
          std::vector<TrialJob>(batch.begin() + static_cast<std::ptrdiff_t>(from),
                                batch.begin() + static_cast<std::ptrdiff_t>(to)));
      if (done.outcome != BatchOutcome::Complete)
        throw RuntimeFailure("report: the trials were stopped");
      for (std::size_t j = from; j < to; ++j)
        results[indices[j]] = std::move(done.results[j - from]);
      if (progress != nullptr) progress->advance(to - from);
    }
  }
  return results;
}

BestGenomes read_best_genomes(const ExperimentFolder& ex) {
  BestGenomes out;
  for (const ArmRuns& a : ex.arms)
    for (const RunFolder& r : a.runs) {
      if (!r.finished()) continue;
      try {
        out.genomes.push_back({a.name, r.index, read_best_genome(r.dir, best_genome_rules())});
      } catch (const InputError& e) {
        out.problems.push_back(e.what());
      }
    }
  return out;
}

SimDef run_sim_def(const RunFolder& run) {
  const fs::path config = run.dir / kConfigFile;
  if (!fs::exists(config)) return default_sim_def();
  const toml::table table = read_config_toml(run.dir);
  TableReader root(table, config.string());
  return read_sim_def(root);
}

TrialSpec unseen_corridor_trial(const UnseenTrial& t) {
  return TrialSpec{SceneSpec{SceneKind::Corridor, Terrain::Rough, t.map_seed}, t.trial_seed};
}

std::optional<EvolutionTrial> evolution_trial(const RunFolder& run) {
  if (!run.summary) return std::nullopt;
  const fs::path config = run.dir / kConfigFile;
  // config.toml is the effective config, every key written out by evolve. The fallbacks are the
  // behaviour of the code that wrote a folder without the key: the run config's defaults for
  // folders made by hand, and "stage" / "fixed" for runs of a snakebot before these policies.
  FitnessConfig fitness_config = legacy_fitness_defaults();
  if (fs::exists(config)) {
    const toml::table table = read_config_toml(run.dir);
    TableReader root(table, config.string());
    TableReader fitness = root.sub("fitness");
    fitness_config = read_fitness_config(fitness, legacy_fitness_defaults());
  }
  const TrialPolicy policy = fitness_config.trial_policy();
  const FitnessAggregate aggregate = fitness_config.aggregate;
  const auto make = [&](Stage stage, int generation, Terrain terrain) {
    const GenerationTrials g = generation_trials(run.summary->seed, policy, stage,
                                                 static_cast<std::uint32_t>(generation), terrain);
    EvolutionTrial t;
    for (std::uint64_t seed : g.trial_seeds)
      t.trials.push_back(TrialSpec{g.scene, seed});
    t.trial = t.trials.front();
    t.aggregate = aggregate;
    t.stage = static_cast<int>(stage_number(stage));
    t.generation = generation;
    t.trials_per_genome = policy.trials;
    return t;
  };
  if (const auto& recorded = run.summary->best_trials) {
    const EvolutionTrial t =
        make(recorded->stage, static_cast<int>(recorded->generation), recorded->scene.terrain);
    std::vector<TrialSpec> expected;
    for (std::uint64_t seed : recorded->trial_seeds)
      expected.push_back(TrialSpec{recorded->scene, seed});
    if (t.trials != expected)
      throw InputError((run.dir / "summary.json").string() +
                       ": best_map_seed / best_trial_seeds are not the trials that " +
                       config.string() + " gives for stage " +
                       std::to_string(stage_number(recorded->stage)) + " generation " +
                       std::to_string(recorded->generation) +
                       ": the summary and the config are not of the same run");
    return t;
  }
  // The best genome was first found in the first stage-2 row whose best is the run's best.
  for (const StatsRow& row : run.rows) {
    if (row.stage != Stage::Sensing || row.best != run.summary->best_fitness) continue;
    return make(Stage::Sensing, static_cast<int>(row.generation), row.terrain);
  }
  return std::nullopt;
}

BestRerun rerun_best_genome(const fs::path& dir) {
  ReportEvaluator here;
  return rerun_best_genome(dir, here);
}

BestRerun rerun_best_genome(const fs::path& dir, ReportEvaluator& evaluator) {
  const std::string where = dir.string();
  if (!fs::is_directory(dir)) throw InputError(where + ": not a folder (expected a run folder)");
  const RunFolder run = read_run_folder(dir, "", 0);
  if (!run.summary && run.problem.empty()) {
    if (is_run_folder(dir))
      throw InputError(where +
                       ": no best genome yet (no summary.json: the run has not finished its "
                       "first generation)");
    throw InputError(where +
                     ": not a run folder (no summary.json, config.toml or checkpoint.xml); give a "
                     "folder written by snakebot evolve, e.g. EXPERIMENT/gt/run-00");
  }
  if (!run.problem.empty()) throw InputError(run.problem);
  const fs::path best = dir / "best.xml";
  if (!fs::exists(best)) throw InputError(where + ": no best genome yet (no best.xml)");
  if (run.summary->stage == Stage::Locomotion)
    throw InputError(where + ": no corridor-stage best genome yet: the run is in stage " +
                     std::to_string(stage_number(run.summary->stage)) +
                     " (best.xml holds the sensorless stage's best, scored on the plain)");
  BestRerun out;
  out.genome = read_best_genome(dir, best_genome_rules());
  out.recorded = run.summary->best_fitness;
  const std::optional<EvolutionTrial> evolved = evolution_trial(run);
  if (!evolved) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.17g", out.recorded);
    throw InputError((dir / "stats.csv").string() + ": no stage-2 row has the run's best fitness " +
                     buf + " (summary.json best_fitness): the folder's files disagree");
  }
  out.evolved = *evolved;
  out.def = run_sim_def(run);
  std::vector<ReportJob> jobs;
  for (const TrialSpec& t : out.evolved.trials)
    jobs.push_back({&out.genome, &out.def, t});
  out.results = evaluator.evaluate(jobs);
  if (out.results.size() != jobs.size())
    throw RuntimeFailure("re-run of " + where + ": " + std::to_string(out.results.size()) +
                         " results for " + std::to_string(jobs.size()) + " trials");
  out.rerun = genome_fitness(out.results, out.evolved.aggregate);
  return out;
}

// How far beyond the exit Figure 6 shows the corridor, m.
constexpr double kBeyondExitM = 0.3;

TrajectoryPanel trajectory_panel(const std::string& name, const std::string& title,
                                 const ReplayTrial& trial) {
  TrajectoryPanel panel;
  panel.name = name;
  panel.title = title;
  for (const TrajectoryRow& row : trial.rows)
    panel.trajectory.push_back({row.time_s, row.centre_of_mass.x(), row.centre_of_mass.y(),
                                row.segments[7].x(), row.segments[7].y()});
  const SceneLayout layout = make_scene_layout(trial.def, trial.spec.scene);
  MapDrawing& map = panel.map;
  const double half = 0.5 * layout.width_m;
  map.x_min = -trial.def.scene.wall_thickness_m;
  // A little beyond the exit, so that its line and a bot ending on it show whole.
  map.x_max = layout.exit_x_m + kBeyondExitM;
  map.y_min = -half - trial.def.scene.wall_thickness_m;
  map.y_max = half + trial.def.scene.wall_thickness_m;
  map.exit_x = layout.exit_x_m;
  map.fitness100_x = layout.start_x_m + layout.way_m() * 100.0 / 120.0;
  for (const BoxSpec& b : layout.boxes)
    map.obstacles.push_back(
        {classify(b, layout), b.centre_x_m, b.centre_y_m, b.size_x_m, b.size_y_m, b.yaw_rad});
  // The corridor is the picture: a bot that leaves it by an open exit is cut at the edge (and the
  // figure says where it went), so that it does not shrink the other panels. The plain has no
  // edge: the path is the picture.
  if (layout.kind == SceneKind::Corridor) return panel;
  for (const TrajectorySample& p : panel.trajectory) {
    map.x_max = std::max({map.x_max, p.com_x + 0.05, p.central_x + 0.05});
    map.x_min = std::min({map.x_min, p.com_x - 0.05, p.central_x - 0.05});
    map.y_max = std::max({map.y_max, p.com_y + 0.05, p.central_y + 0.05});
    map.y_min = std::min({map.y_min, p.com_y - 0.05, p.central_y - 0.05});
  }
  return panel;
}

RunReplay replay_best_genome(const fs::path& dir, std::size_t trial) {
  ReportEvaluator here;
  return replay_best_genome(dir, trial, here);
}

RunReplay replay_best_genome(const fs::path& dir, std::size_t trial, ReportEvaluator& evaluator) {
  RunReplay out;
  out.rerun = rerun_best_genome(dir, evaluator);
  const BestRerun& r = out.rerun;
  const std::size_t n = r.evolved.trials.size();
  if (trial >= n)
    throw InputError("--trial " + std::to_string(trial) + ": the run scored its best genome in " +
                     std::to_string(n) + " trial" + (n == 1 ? "" : "s") + "; give 0.." +
                     std::to_string(n - 1));
  out.trial = trial;
  out.page = record_replay_trial(r.genome, r.def, r.evolved.trials[trial]);
  // The recorded trial is the re-run one, to the last bit of its final pose.
  out.same_trial = out.page.result.pose_hash == r.results[trial].pose_hash &&
                   out.page.result.fitness == r.results[trial].fitness;
  out.identical = r.rerun == r.recorded && out.same_trial;
  out.which = n == 1 ? "the trial"
                     : "trial " + std::to_string(trial) + " (0.." + std::to_string(n - 1) +
                           ") of the " + std::to_string(n) + " trials";
  out.page.title = (dir / "best.xml").string();
  out.page.subtitle = "best of run " + dir.string() + ": " + out.which + " of stage-2 generation " +
                      std::to_string(r.evolved.generation) + " that scored it, " +
                      scene_text(out.page.spec.scene) + ", trial seed " +
                      std::to_string(out.page.spec.trial_seed) + "; recorded fitness " +
                      format_double(r.recorded);
  return out;
}

ReportExtras simulate_report_extras(const ExperimentFolder& ex, const fs::path& out_dir,
                                    const SimulationOptions& options, Rendering rendering) {
  ReportEvaluator here;
  return simulate_report_extras(ex, out_dir, options, rendering, here);
}

ReportExtras simulate_report_extras(const ExperimentFolder& ex, const fs::path& out_dir,
                                    const SimulationOptions& options, Rendering rendering,
                                    ReportEvaluator& evaluator) {
  ReportExtras extras;
  BestGenomes best = read_best_genomes(ex);
  extras.best_genomes = best.genomes;
  extras.simulation_problems = best.problems;

  // Each genome runs with the SimDef of the run that evolved it.
  std::map<std::pair<std::string, int>, SimDef> defs;
  std::vector<BestOfRun> usable;
  for (const BestOfRun& g : best.genomes) {
    const RunFolder* run = find_run(ex, g.approach, g.run);
    try {
      defs.emplace(std::pair(g.approach, g.run), run_sim_def(*run));
      usable.push_back(g);
    } catch (const InputError& e) {
      extras.simulation_problems.push_back(e.what());
    }
  }
  const std::vector<UnseenTrial> trials =
      unseen_trials(options.report_seed, std::max(1, options.robustness_trials));
  const Feedback& feedback = options.feedback;

  const bool pages = options.replays == ReplayPages::Write;
  if (pages || options.figure6) fs::create_directories(out_dir);
  if (options.figure6)
    extras.figure6_note =
        options.figure6_map == Figure6Map::Evolution
            ? "The best finished run of each approach, re-run exactly as the evolution evaluated "
              "its best genome: its corridor map, the terrain of the generation that found it, "
              "its first trial seed (with one trial per genome the fitness is the run's best)."
            : "The best finished run of each approach, re-run on unseen map 0 of the robustness "
              "maps (rough corridor).";
  std::vector<TrajectoryPanel> panels;
  std::vector<Figure6Panel> captions;
  for (const ArmRuns& a : ex.arms) {
    if (!options.figure6 && !pages) break;
    const BestOfRun* pick = nullptr;
    double best_fitness = -1.0;
    for (const BestOfRun& g : usable) {
      if (g.approach != a.name) continue;
      const RunFolder* run = find_run(ex, g.approach, g.run);
      if (run->summary->best_fitness > best_fitness) {
        best_fitness = run->summary->best_fitness;
        pick = &g;
      }
    }
    if (!pick) continue;
    const RunFolder& run = *find_run(ex, pick->approach, pick->run);
    const std::string title = run_title(a.name, pick->run);
    say(feedback, "report: %s%s%s for %s\n", options.figure6 ? "figure 6" : "",
        options.figure6 && pages ? " and " : "", pages ? "replay page" : "", title.c_str());
    // The trial that scored the best genome, recorded: the replay page's, and Figure 6's on the
    // evolution map.
    std::optional<RunReplay> replay;
    try {
      replay = replay_best_genome(run.dir, 0, evaluator);
    } catch (const InputError& e) {
      extras.simulation_problems.push_back(e.what());
    }
    if (pages && replay && replay->page.result.status != TrialStatus::Error) {
      const std::string file = "replay_" + a.name + ".html";
      write_replay_page(out_dir / file, replay_page_html(replay->page));
      const BestRerun& r = replay->rerun;
      char buf[512];
      std::snprintf(buf, sizeof buf,
                    "%s, its best genome in the trial that scored it: stage-2 generation %d, %s, "
                    "trial seed %" PRIu64 "; fitness %.1f (%s), the re-run %s the recorded %.1f",
                    title.c_str(), r.evolved.generation,
                    scene_text(replay->page.spec.scene).c_str(), replay->page.spec.trial_seed,
                    replay->page.result.fitness,
                    std::string(snakebot::name(replay->page.result.status)).c_str(),
                    replay->identical ? "gives" : "differs from", r.recorded);
      extras.replays.push_back({a.name, pick->run, file, buf});
    } else if (pages && replay) {
      extras.simulation_problems.push_back(title + ": no replay page, the trial could not run (" +
                                           replay->page.result.message + ")");
    }
    if (!options.figure6) continue;

    ReplayTrial unseen;
    const ReplayTrial* shown = nullptr;
    std::string where;
    if (options.figure6_map == Figure6Map::Evolution && replay) {
      shown = &replay->page;
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "its evolution map, %s terrain as at stage-2 generation %d; in evolution "
                    "%.1f over %d trial(s)",
                    std::string(snakebot::name(shown->spec.scene.terrain)).c_str(),
                    replay->rerun.evolved.generation, run.summary->best_fitness,
                    replay->rerun.evolved.trials_per_genome);
      where = buf;
    } else {
      unseen = record_replay_trial(pick->genome, defs.at({pick->approach, pick->run}),
                                   unseen_corridor_trial(trials[0]));
      shown = &unseen;
      where = options.figure6_map == Figure6Map::Unseen
                  ? "unseen map 0"
                  : "unseen map 0: the trial of the evolution could not be re-run, see below";
    }
    if (shown->rows.empty()) {
      extras.simulation_problems.push_back(title + ": no Figure 6, the trial recorded nothing (" +
                                           shown->result.message + ")");
      continue;
    }
    const TrialResult& result = shown->result;
    const std::string status = std::string(snakebot::name(result.status));
    char buf[256];
    // The picture's title is short; the seeds are in the caption beside it.
    std::snprintf(buf, sizeof buf, "%s: fitness %.1f%s", title.c_str(), result.fitness,
                  result.status == TrialStatus::Ok ? "" : (" (" + status + ")").c_str());
    panels.push_back(trajectory_panel("fig6_" + a.name, buf, *shown));
    std::snprintf(buf, sizeof buf,
                  "%s: fitness %.1f (%s), map seed %" PRIu64 ", trial seed %" PRIu64, title.c_str(),
                  result.fitness, status.c_str(), shown->spec.scene.map_seed,
                  shown->spec.trial_seed);
    captions.push_back({a.name, {}, "**" + a.name + "**: " + buf + " (" + where + ")."});
  }
  if (!panels.empty()) {
    const std::vector<FigureResult> figures = write_trajectory_figures(out_dir, panels, rendering);
    for (std::size_t i = 0; i < figures.size(); ++i) {
      captions[i].figure = figures[i];
      extras.figure6.push_back(std::move(captions[i]));
    }
    extras.figure6_stacked = write_stacked_trajectory_figure(out_dir, "fig6", panels, rendering);
  }

  if (options.robustness_trials > 0 && !usable.empty()) {
    say(feedback, "report: robustness: %zu genomes x %zu unseen trials\n", usable.size(),
        trials.size());
    std::vector<ReportJob> jobs;
    for (const RobustnessJob& j : robustness_jobs(usable.size(), trials)) {
      const BestOfRun& g = usable[j.genome];
      jobs.push_back({&g.genome, &defs.at({g.approach, g.run}), unseen_corridor_trial(j.trial)});
    }
    Progress progress("report: robustness", "trials", jobs.size(), feedback.progress);
    std::vector<double> trial_fitness;
    for (const TrialResult& r : evaluator.evaluate(jobs, feedback, &progress))
      trial_fitness.push_back(r.fitness);
    const auto fitness = fitness_by_genome(usable.size(), trials, trial_fitness);
    extras.robustness = robustness_table(usable, fitness, options.success_threshold);
    char note[512];
    std::snprintf(note, sizeof note,
                  "Every finished run's best genome (%zu) re-evaluated on %d unseen corridor maps "
                  "(rough terrain; map and trial seeds derived from report seed %" PRIu64
                  ", stage 3, which no evolution uses), one trial each, with its run's simulation "
                  "settings.",
                  usable.size(), options.robustness_trials, options.report_seed);
    extras.robustness_note = note;
    extras.robustness_fitness = fitness;
    extras.robustness_genomes = usable;
  }
  return extras;
}

}  // namespace snakebot::report
