// `snakebot eval`: runs one genome (or every genome of a pool) through N trials of the simulation
// and prints each trial's fitness and metrics and their mean, minimum and deviation; re-runs the
// genomes of a run's hall of fame in the trials that scored them, and `--run DIR` a run's best
// genome (docs/manual.md "`snakebot eval`"); `--genome K` picks one genome of a file.
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/genome_input.hpp"
#include "app/trial_options.hpp"
#include "common/base/config_reader.hpp"
#include "common/base/errors.hpp"
#include "common/base/sample_summary.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/trial/batch_evaluator.hpp"
#include "common/trial/fitness_aggregate.hpp"
#include "common/trial/sim_def.hpp"
#include "common/trial/trial_result.hpp"
#include "common/trial/trial_spec.hpp"
#include "report/best_rerun.hpp"
#include "worker/in_process_evaluator.hpp"
#include "worker/trial.hpp"

namespace snakebot::app {

namespace {

// What `eval` runs and how the results are printed.
struct EvalOptions {
  std::string genome_path;  // a <genome> file, a <genomes> pool or a hall of fame; empty with --run
  std::string run_dir;      // --run: a run folder whose best genome is re-run
  TrialOptions spec;        // the first trial; trial k uses its trial seed + k
  int trials = 1;
  // Whether the command line chose the trials (--scene .. --trial-seed, --trials); a hall of
  // fame's genomes are re-run in their recorded trials otherwise.
  bool trials_chosen = false;
  GenomeChoice choice;  // --genome K
  std::string trajectory_path;
  bool json = false;
};

// Any valid genome may be evaluated, sensing or not.
const GenomeRules kEvalRules{Sensing::On, TreeLimits{}};

// The results of `jobs` in their order, run in this process (`eval` installs no stop handler: a
// stop would be a fault).
std::vector<TrialResult> run_trials(BatchEvaluator& evaluator, const std::vector<TrialJob>& jobs) {
  TrialBatch batch = evaluator.evaluate(jobs);
  if (batch.outcome != BatchOutcome::Complete)
    throw RuntimeFailure("eval: the trials were stopped");
  return std::move(batch.results);
}

// --trajectory: the trial `job` run once more, recorded (the same trial to the last bit: a run
// does not depend on being recorded), as CSV into `path`.
void write_trajectory(const std::string& path, const Genome& genome, const SimDef& def,
                      const TrialJob& job) {
  TrajectoryRecorder recorder;
  TrialRunner(def).run(genome, job.trial, &recorder);
  recorder.write_csv_file(path);
}

// The JSON forms keep their keys in the order they are set.
using Json = nlohmann::ordered_json;

// `j` on one line (nlohmann's compact form; a non-finite double is null, bytes that are not UTF-8
// become U+FFFD rather than an exception).
void print_json_line(const Json& j) {
  std::printf("%s\n", j.dump(-1, ' ', false, Json::error_handler_t::replace).c_str());
}

// Mean, minimum and sample standard deviation (0 for one trial) of the fitness. The mean is the
// one evolution gives these trials (fitness.aggregate = "mean", summed in trial order), so that
// `eval --run` gives a run's best_fitness back bit for bit.
SampleSummary summarise(const std::vector<TrialResult>& results) {
  std::vector<double> fitness;
  for (const TrialResult& r : results)
    fitness.push_back(r.fitness);
  SampleSummary s = summarize(fitness);
  s.mean = genome_fitness(results, FitnessAggregate::Mean);
  return s;
}

// One trial as a JSON object (docs/manual.md "`snakebot eval`").
Json trial_json(const TrialResult& r, std::uint64_t seed) {
  char hash[24];
  std::snprintf(hash, sizeof hash, "%016" PRIx64, r.pose_hash);
  Json j;
  j["trial_seed"] = seed;
  j["fitness"] = r.fitness;
  j["progress_m"] = r.progress_m;
  j["distance_m"] = r.distance_m;
  j["peak_progress_m"] = r.peak_progress_m;
  j["peak_height_m"] = r.peak_height_m;
  j["sensor_activations"] = r.sensor_activations;
  j["control_steps"] = r.control_steps;
  j["simulated_s"] = r.simulated_s;
  j["status"] = std::string(name(r.status));
  j["message"] = r.message;
  j["exit_time_s"] = r.exit_time_s ? Json(*r.exit_time_s) : Json(nullptr);
  j["pose_hash"] = hash;
  return j;
}

// The trials of one genome as a JSON array.
Json trials_json(const std::vector<TrialResult>& rs, const std::vector<std::uint64_t>& seeds) {
  Json out = Json::array();
  for (std::size_t i = 0; i < rs.size(); ++i)
    out.push_back(trial_json(rs[i], seeds[i]));
  return out;
}

// "fitness_mean", "fitness_min" and "fitness_sd" of one genome's trials, added to `j`.
void add_summary_json(Json& j, const std::vector<TrialResult>& rs) {
  const SampleSummary s = summarise(rs);
  j["fitness_mean"] = s.mean;
  j["fitness_min"] = s.min;
  j["fitness_sd"] = s.std_dev;
}

// The scene's fields shared by every JSON form, added to `j`.
void add_scene_json(Json& j, const SceneSpec& scene) {
  j["scene"] = std::string(name(scene.kind));
  j["terrain"] = std::string(name(scene.terrain));
  j["map_seed"] = scene.map_seed;
}

// One trial as a line of text.
void print_trial_line(const TrialResult& r, std::uint64_t seed) {
  char exit[64] = "";
  if (r.exit_time_s)
    std::snprintf(exit, sizeof exit, "  out of the corridor at %.2f s", *r.exit_time_s);
  std::printf("trial seed %" PRIu64
              ": fitness %.2f  progress %.3f m  distance %.3f m  peak progress %.3f m  "
              "peak height %.3f m  sensor activations %d  status %s%s%s%s\n",
              seed, r.fitness, r.progress_m, r.distance_m, r.peak_progress_m, r.peak_height_m,
              r.sensor_activations, std::string(name(r.status)).c_str(),
              r.message.empty() ? "" : ": ", r.message.c_str(), exit);
}

void print_json(const EvalOptions& o, const SceneSpec& scene, const std::vector<TrialResult>& rs,
                const std::vector<std::uint64_t>& seeds) {
  Json j;
  j["genome"] = o.genome_path;
  add_scene_json(j, scene);
  j["trials"] = trials_json(rs, seeds);
  add_summary_json(j, rs);
  print_json_line(j);
}

void print_text(const EvalOptions& o, const SceneSpec& scene, const std::vector<TrialResult>& rs,
                const std::vector<std::uint64_t>& seeds) {
  std::printf("%s %s\n", o.genome_path.c_str(), scene_text(scene).c_str());
  for (std::size_t i = 0; i < rs.size(); ++i)
    print_trial_line(rs[i], seeds[i]);
  const SampleSummary s = summarise(rs);
  std::printf("fitness over %zu trial%s: mean %.2f  min %.2f  sd %.2f\n", rs.size(),
              rs.size() == 1 ? "" : "s", s.mean, s.min, s.std_dev);
}

// A pool: one JSON object with one entry per genome, in file order.
void print_pool_json(const EvalOptions& o, const SceneSpec& scene,
                     const std::vector<GenomeRecord>& records,
                     const std::vector<std::size_t>& chosen,
                     const std::vector<std::vector<TrialResult>>& results,
                     const std::vector<std::uint64_t>& seeds) {
  Json j;
  j["pool"] = o.genome_path;
  add_scene_json(j, scene);
  Json genomes = Json::array();
  for (const std::size_t g : chosen) {
    const GenomeRecord& r = records[g];
    Json genome;
    genome["index"] = g;
    genome["label"] = r.label;
    genome["recorded_fitness"] = r.fitness ? Json(*r.fitness) : Json(nullptr);
    genome["trials"] = trials_json(results[g], seeds);
    add_summary_json(genome, results[g]);
    genomes.push_back(std::move(genome));
  }
  j["genomes"] = std::move(genomes);
  print_json_line(j);
}

// A pool: a heading, then one line per genome, in file order.
void print_pool_text(const EvalOptions& o, const SceneSpec& scene,
                     const std::vector<GenomeRecord>& records,
                     const std::vector<std::size_t>& chosen,
                     const std::vector<std::vector<TrialResult>>& results,
                     const std::vector<std::uint64_t>& seeds) {
  const std::string which =
      chosen.size() == records.size()
          ? std::to_string(records.size()) + " genome" + (records.size() == 1 ? "" : "s")
          : "genome " + std::to_string(chosen.front()) + " (0.." +
                std::to_string(records.size() - 1) + ")";
  std::printf("%s: %s %s, %zu trial%s each (trial seeds %" PRIu64 "..%" PRIu64 ")\n",
              o.genome_path.c_str(), which.c_str(), scene_text(scene).c_str(), seeds.size(),
              seeds.size() == 1 ? "" : "s", seeds.front(), seeds.back());
  for (const std::size_t g : chosen) {
    const SampleSummary s = summarise(results[g]);
    std::map<std::string, int> statuses;
    for (const TrialResult& r : results[g])
      ++statuses[std::string(name(r.status))];
    std::string status;
    for (const auto& [n, k] : statuses)
      status += (status.empty() ? "" : ", ") + n + " " + std::to_string(k);
    std::string extra;
    if (!records[g].label.empty()) extra += "  label \"" + records[g].label + "\"";
    if (records[g].fitness) extra += "  recorded " + format_double(*records[g].fitness);
    std::printf("genome %zu (0..%zu): mean %.2f  min %.2f  sd %.2f  status %s%s\n", g,
                records.size() - 1, s.mean, s.min, s.std_dev, status.c_str(), extra.c_str());
  }
}

// A hall of fame without trial options: each chosen genome in the trials that scored it, with
// the recorded and the re-run fitness.
int run_eval_recorded(const EvalOptions& o, const GenomeFile& file,
                      const std::vector<std::size_t>& chosen) {
  const HallOfFame& hall = *file.hall;
  const SimDef def = hall_sim_def(o.spec, o.genome_path);
  InProcessEvaluator evaluator(def, kEvalRules);
  const std::string source = std::filesystem::path(o.genome_path).filename().string();
  Json json;
  json["hall_of_fame"] = o.genome_path;
  json["aggregate"] = std::string(aggregate_name(hall.aggregate));
  // A hall that began late says where (null for a whole one).
  json["begins"] = nullptr;
  if (hall.begins) {
    json["begins"]["stage"] = stage_number(hall.begins->stage);
    json["begins"]["generation"] = hall.begins->generation;
  }
  json["genomes"] = Json::array();
  if (!o.json && hall.begins)
    std::printf("%s: %s\n", o.genome_path.c_str(), hall_begins_note(hall).c_str());
  std::size_t identical = 0;
  for (const std::size_t g : chosen) {
    const HallOfFameEntry& e = hall.entries[g];
    std::vector<TrialJob> jobs;
    for (const std::uint64_t seed : e.trial_seeds)
      jobs.push_back(TrialJob{&e.genome, TrialSpec{e.scene, seed}});
    const std::vector<TrialResult> results = run_trials(evaluator, jobs);
    if (!o.trajectory_path.empty()) write_trajectory(o.trajectory_path, e.genome, def, jobs[0]);
    const double rerun = genome_fitness(results, hall.aggregate);
    const bool same = rerun == e.fitness;
    identical += same ? 1 : 0;
    if (o.json) {
      Json genome;
      genome["index"] = g;
      genome["stage"] = stage_number(e.stage);
      genome["rank"] = hall.rank(g);
      genome["generation"] = e.generation;
      genome["population_index"] = e.index;
      add_scene_json(genome, e.scene);
      genome["trials"] = trials_json(results, e.trial_seeds);
      genome["recorded_fitness"] = e.fitness;
      genome["rerun_fitness"] = rerun;
      genome["identical"] = same;
      json["genomes"].push_back(std::move(genome));
      continue;
    }
    std::printf("genome %zu (0..%zu) of %s: %s\n", g, file.records.size() - 1,
                o.genome_path.c_str(), hall_entry_text(hall, g).c_str());
    for (std::size_t k = 0; k < results.size(); ++k)
      print_trial_line(results[k], e.trial_seeds[k]);
    std::printf("%s\n", rerun_verdict(e.fitness, source, rerun, hall.aggregate, results.size(),
                                      "re-run", same)
                            .c_str());
  }
  if (o.json)
    print_json_line(json);
  else if (chosen.size() > 1)
    std::printf("%zu of %zu genomes re-run identical to their recorded fitness\n", identical,
                chosen.size());
  return 0;
}

int run_eval(const EvalOptions& o) {
  const GenomeFile file = read_genome_input(
      o.genome_path, kEvalRules, "re-runs its best genome in the trial(s) that scored it");
  const bool pool = file.kind != GenomeFileKind::Genome;
  if (file.records.empty())
    throw InputError(o.genome_path + ": " + (file.hall ? "the hall of fame" : "the pool") +
                     " holds no genome, nothing to evaluate");
  const std::vector<std::size_t> chosen = chosen_genomes(file, o.choice);
  if (chosen.size() > 1 && !o.trajectory_path.empty())
    throw InputError("--trajectory records one trial of one genome, and " + o.genome_path +
                     " holds " + std::to_string(chosen.size()) +
                     " genomes; choose one with --genome K (or drop --trajectory)");
  if (file.hall && !o.trials_chosen) return run_eval_recorded(o, file, chosen);
  const SimDef def = trial_sim_def(o.spec);
  const SceneSpec scene = trial_scene(o.spec);

  InProcessEvaluator evaluator(def, kEvalRules);
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < o.trials; ++k)
    seeds.push_back(o.spec.trial_seed + static_cast<std::uint64_t>(k));
  // Every trial of every chosen genome in one batch, genome by genome.
  std::vector<TrialJob> jobs;
  for (const std::size_t g : chosen)
    for (const std::uint64_t seed : seeds)
      jobs.push_back(TrialJob{&file.records[g].genome, TrialSpec{scene, seed}});
  const std::vector<TrialResult> all = run_trials(evaluator, jobs);
  std::vector<std::vector<TrialResult>> results(file.records.size());
  for (std::size_t j = 0; j < jobs.size(); ++j)
    results[chosen[j / seeds.size()]].push_back(all[j]);
  // The trajectory is that of the first trial (seed --trial-seed).
  if (!o.trajectory_path.empty())
    write_trajectory(o.trajectory_path, *jobs[0].genome, def, jobs[0]);
  if (pool && o.json)
    print_pool_json(o, scene, file.records, chosen, results, seeds);
  else if (pool)
    print_pool_text(o, scene, file.records, chosen, results, seeds);
  else if (o.json)
    print_json(o, scene, results.front(), seeds);
  else
    print_text(o, scene, results.front(), seeds);
  return 0;
}

// --run DIR: the run's best genome in the trial(s) that scored it, by the report's functions.
int run_eval_run(const EvalOptions& o) {
  const report::BestRerun r = report::rerun_best_genome(o.run_dir);
  const std::vector<TrialSpec>& trials = r.evolved.trials;
  std::vector<std::uint64_t> seeds;
  for (const TrialSpec& t : trials)
    seeds.push_back(t.trial_seed);
  const std::string genome = (std::filesystem::path(o.run_dir) / "best.xml").string();
  const bool same = r.rerun == r.recorded;
  if (o.json) {
    Json j;
    j["run"] = o.run_dir;
    j["genome"] = genome;
    add_scene_json(j, trials.front().scene);
    j["generation"] = r.evolved.generation;
    j["aggregate"] = std::string(aggregate_name(r.evolved.aggregate));
    j["trials"] = trials_json(r.results, seeds);
    j["recorded_fitness"] = r.recorded;
    j["rerun_fitness"] = r.rerun;
    j["identical"] = same;
    print_json_line(j);
    return 0;
  }
  std::printf("%s %s, the trial%s of stage-2 generation %d that scored it\n", genome.c_str(),
              scene_text(trials.front().scene).c_str(), trials.size() == 1 ? "" : "s",
              r.evolved.generation);
  for (std::size_t i = 0; i < r.results.size(); ++i)
    print_trial_line(r.results[i], seeds[i]);
  std::printf("%s\n", rerun_verdict(r, "re-run", same).c_str());
  return 0;
}

}  // namespace

void add_eval_command(CLI::App& app, CommandRun& run) {
  CLI::App* cmd = app.add_subcommand(
      "eval",
      "Run a genome (or every genome of a pool) through trials of the simulation and print fitness "
      "and metrics; re-run the genomes of a run's hall_of_fame.xml, or with --run DIR its best "
      "genome, in the trial(s) that scored them");
  auto o = std::make_shared<EvalOptions>();
  CLI::Option* genome = cmd->add_option(
      "GENOME", o->genome_path,
      "genome XML file, a <genomes> pool (every genome, in file order), or a run's "
      "hall_of_fame.xml (each genome in its recorded trials, unless trial options are given)");
  CLI::Option* run_dir = cmd->add_option(
      "--run", o->run_dir,
      "run folder: re-run its best.xml in the trial(s) that scored it and print the recorded and "
      "re-run fitness (the run's own settings; the options below do not apply)");
  genome->excludes(run_dir);
  const auto not_with_run = [run_dir](CLI::Option* option) { option->excludes(run_dir); };
  const TrialOptionHandles trial_options = add_trial_options(
      *cmd, o->spec, run_dir,
      "seed of the first trial (ODE's generator, start perturbation); trial k uses this + k");
  CLI::Option* trials = cmd->add_option("--trials", o->trials, "number of trials (per genome)")
                            ->check(CLI::Range(1, 1000000))
                            ->capture_default_str();
  not_with_run(trials);
  add_genome_option(*cmd, o->choice,
                    "evaluate only genome K of the file (from 0, in file order; a hall of fame's "
                    "numbering is the one `show` prints; default: every genome)");
  not_with_run(o->choice.option);
  not_with_run(
      cmd->add_option("--trajectory", o->trajectory_path,
                      "write the first trial's trajectory to this CSV file (one genome: a genome "
                      "file, or --genome K)"));
  cmd->add_flag("--json", o->json, "print one JSON object");
  add_sim_config_option(*cmd, o->spec, run_dir);
  cmd->callback([&run, o, trial_options, trials] {
    if (o->genome_path.empty() && o->run_dir.empty())
      throw CLI::ValidationError("eval", "needs a GENOME file or --run DIR");
    check_trial_options(o->spec, trial_options);
    o->trials_chosen = trial_options.any_given() || trials->count() > 0;
    run = [o] { return o->run_dir.empty() ? run_eval(*o) : run_eval_run(*o); };
  });
}

}  // namespace snakebot::app
