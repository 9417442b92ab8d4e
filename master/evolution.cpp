#include "master/evolution.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "common/base/errors.hpp"
#include "common/base/parse_number.hpp"
#include "common/base/process_usage.hpp"
#include "common/base/sample_summary.hpp"
#include "common/base/stop_signal.hpp"
#include "common/base/text_file.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/run/best_files.hpp"
#include "common/run/effective_config.hpp"
#include "common/run/run_folder.hpp"
#include "common/run/run_lock.hpp"
#include "common/run/run_summary.hpp"
#include "common/run/stats_csv.hpp"
#include "master/breeding.hpp"
#include "master/evaluation.hpp"
#include "master/run_records.hpp"
#include "master/seed_pool.hpp"
#include "master/seeding.hpp"
#include "master/shape_statistics.hpp"
#include "master/stage_policy.hpp"

namespace snakebot {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// One session of a run: the generation loop over the checkpointable state, with the run's parts
// around it — evaluation (master/evaluation.hpp), the stage and curriculum policy
// (master/stage_policy.hpp), records (master/run_records.hpp) and checkpoints
// (master/run_checkpoint.hpp).
class Engine {
 public:
  Engine(const RunConfig& config, std::string dir, BatchEvaluator& evaluator, CheckpointState state)
      : config_(config),
        dir_(std::move(dir)),
        evaluator_(evaluator),
        s_(std::move(state)),
        population_evaluator_(evaluator, s_.cache, config.aggregate),
        checkpoints_(dir_),
        log_(open_run_log(dir_)) {
    // The checkpoint's rows in this snakebot's format (rows of an older one lack incidents).
    stats_ = parse_stats_rows(s_.stats_rows, (fs::path(dir_) / kCheckpointFile).string());
    s_.stats_rows.clear();
    for (const StatsRow& row : stats_)
      s_.stats_rows += format_stats_row(row);
    evaluator_.set_stop_wait_listener([this](const StopWait& w) { on_stop_wait(w); });
  }
  // The evaluator outlives the session (an experiment runs its runs on one).
  ~Engine() { evaluator_.set_stop_wait_listener(nullptr); }
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // Fresh run: the first population of the first stage, evaluated and checkpointed.
  EvolveOutcome start() {
    s_.config_text = config_text(config_);
    s_.stage = first_stage(config_);
    s_.hall_of_fame = new_hall_of_fame(config_);
    if (config_.approach != Approach::Canonical && !config_.seed_pool.empty()) load_pool_file();
    log_->info(
        "run {}: approach {}, seed {}, population {}, {} trial(s) per genome ({}), {} job slot(s)",
        dir_, approach_name(config_.approach), config_.seed, config_.gp.population_size,
        config_.trials, aggregate_name(config_.aggregate), evaluator_.parallelism());
    if (config_.stages == RunStages::Stage1)
      log_->info("run.stages = \"stage1\": the run ends with stage 1 and its pool.xml");
    begin_stage();
    return run_loop();
  }

  // Lines for the log about the folder, before the run goes on.
  void note(const std::vector<std::string>& lines) {
    for (const std::string& line : lines)
      log_->info("{}", line);
  }

  // A session of a run whose checkpoint is the final one: nothing to run. summary.json is
  // written again if it does not say "finished": the run ended (a kill, a crash) between its
  // final checkpoint and its final summary, and `report` would leave it out.
  EvolveOutcome finished_already() {
    std::optional<RunSummary> on_disk;
    try {
      on_disk = read_summary(dir_);
    } catch (const InputError& e) {
      log_->info("{}: {}", kSummaryFile, e.what());
    }
    if (on_disk && on_disk->status == RunStatus::Finished) {
      std::printf("%s: the run has already finished; nothing to resume\n", dir_.c_str());
      return EvolveOutcome::Finished;
    }
    RunSummary r = summary(RunStatus::Finished);
    // The session that finished the run ran it; this one only repairs.
    if (on_disk) {
      r.ranks = on_disk->ranks;
      r.master_cpu_seconds = on_disk->master_cpu_seconds;
      r.master_peak_rss_mib = on_disk->master_peak_rss_mib;
      r.worker_peak_rss_mib = on_disk->worker_peak_rss_mib;
      r.worker_cpu_seconds = on_disk->worker_cpu_seconds;
    }
    write_stats(dir_, stats_);
    write_summary(dir_, r);
    log_->info(
        "the run had finished, but {} said \"{}\" (the run ended between its final checkpoint "
        "and its summary): {} and {} written again from the final checkpoint",
        kSummaryFile, on_disk ? std::string(name(on_disk->status)) : std::string("nothing"),
        kSummaryFile, kStatsFile);
    log_->info("results in {} (best.xml, best.txt, stats.csv, summary.json)", dir_);
    return EvolveOutcome::Finished;
  }

  EvolveOutcome resume() {
    checkpoints_.resumed_from(s_);
    checkpointed_ = summary(RunStatus::Running);
    log_->info("resuming run {} at stage {}, generation {} ({} job slot(s))", dir_,
               stage_number(s_.stage), s_.generation, evaluator_.parallelism());
    if (!s_.hall_of_fame) begin_hall_of_fame_here();
    // Rows written after the checkpoint (if the run was killed between the two) are dropped, and
    // the hall of fame is the checkpoint's.
    write_stats(dir_, stats_);
    write_hall_of_fame(dir_, *s_.hall_of_fame);
    return run_loop();
  }

 private:
  // The trials that score the current generation.
  GenerationTrials current_trials() const {
    return generation_trials(config_.seed, config_.trial_policy(), s_.stage, s_.generation,
                             s_.terrain);
  }

  // A checkpoint of a snakebot before the hall of fame: the hall begins with its generation (its
  // population and fitness are in the checkpoint), and says so in hall_of_fame.xml.
  void begin_hall_of_fame_here() {
    HallOfFame hall = new_hall_of_fame(config_);
    hall.begins = GenerationPlace{s_.stage, s_.generation};
    // The terrain that scored the generation: its stats row's (the curriculum may have switched
    // since, for the next generation).
    const GenerationTrials trials = generation_trials(
        config_.seed, config_.trial_policy(), s_.stage, s_.generation, stats_.back().terrain);
    hall.add_generation(s_.stage, s_.generation, s_.population, s_.fitness, trials);
    s_.hall_of_fame = std::move(hall);
    log_->info(
        "the checkpoint has no hall of fame (written by an older snakebot): {} begins at stage {} "
        "generation {}, and holds the genomes of that generation and the later ones only",
        kHallOfFameFile, stage_number(s_.stage), s_.generation);
  }

  void load_pool_file() {
    std::vector<GenomeRecord> records = read_seed_pool_records(config_.seed_pool, config_.gp);
    s_.pool.clear();
    for (GenomeRecord& r : records) {
      s_.pool.push_back(r.genome);
      // The run's own pool.xml says where each genome came from.
      r.label = "from " + config_.seed_pool + (r.label.empty() ? "" : ": " + r.label);
    }
    s_.pool_fitness.assign(s_.pool.size(), 0.0);
    write_genome_records_file((fs::path(dir_) / kPoolFile).string(), records);
    log_->info("stage 2 seeded from pool file {}: pool of {} distinct genome(s){}",
               config_.seed_pool, s_.pool.size(), pool_shortfall());
  }

  // What the log says when the pool holds fewer than gp.pool_size genomes.
  std::string pool_shortfall() const {
    if (s_.pool.size() >= config_.gp.pool_size) return "";
    return " (only " + std::to_string(s_.pool.size()) +
           " distinct, fewer than gp.pool_size = " + std::to_string(config_.gp.pool_size) + ")";
  }

  // Generation 0 of the current stage.
  void begin_stage() {
    s_.generation = 0;
    s_.best.reset();
    s_.best_fitness = 0;
    s_.best_generation = 0;
    s_.best_terrain = Terrain::Smooth;
    s_.terrain = stage_start_terrain(config_, s_.stage);
    s_.population = initial_population(stage_approach(config_, s_.stage), s_.pool, config_.gp,
                                       stage_sensing(s_.stage), config_.seed, s_.stage);
    log_->info(
        "stage {}: {}, up to {} generations", stage_number(s_.stage),
        s_.stage == Stage::Locomotion ? "sensorless on the plain" : "with sensors in the corridor",
        stage_cap(config_, s_.stage));
  }

  EvolveOutcome run_loop() {
    session_start_ = Clock::now();
    session_cpu_start_ = process_cpu_seconds();
    workers_at_session_start_ = evaluator_.worker_usage();
    wall_at_session_start_ = s_.wall_seconds;
    // A fresh stage's generation 0 has not been evaluated yet (no fitness values).
    if (s_.fitness.size() != s_.population.size()) {
      if (!evaluate_and_record()) return stopped();
    }
    while (true) {
      if (stop_requested()) return stopped();
      if (stage_over(config_, s_.stage, s_.generation, s_.population, s_.fitness)) {
        if (s_.stage == Stage::Locomotion) {
          if (!hand_over_pool()) return stopped();
          // A shared stage 1 ends here: other runs seed their stage 2 from its pool.xml.
          if (config_.stages == RunStages::Stage1) return finish();
          s_.stage = Stage::Sensing;
          begin_stage();
          s_.fitness.clear();
          if (!evaluate_and_record()) return stopped();
          continue;
        }
        return finish();
      }
      BreedingStats bs;
      s_.population =
          next_generation(s_.population, s_.fitness, config_.gp, stage_sensing(s_.stage),
                          config_.seed, s_.stage, s_.generation + 1, &bs);
      s_.operator_give_ups += bs.crossover_give_ups + bs.mutation_give_ups;
      incidents_ = Incidents{0, 0, bs.crossover_give_ups, bs.mutation_give_ups};
      ++s_.generation;
      s_.fitness.clear();
      if (!evaluate_and_record()) return stopped();
    }
  }

  // Stage 1's pool for stage 2 (pool.xml). False if stopped while the
  // candidates were re-run (the run then resumes from stage 1's last checkpoint, and re-runs
  // them again: the same trials, the same pool).
  bool hand_over_pool() {
    HandedPool pool;
    if (config_.pool_from == PoolSource::LastGeneration) {
      pool = stage1_pool(config_, s_.population, s_.fitness, s_.generation);
    } else {
      const std::vector<HallOfFameEntry> entries = s_.hall_of_fame->of_stage(Stage::Locomotion);
      std::vector<Genome> candidates;
      for (const HallOfFameEntry& e : entries)
        candidates.push_back(e.genome);
      const GenerationTrials rerun = pool_rerun_trials(config_, s_.generation);
      std::optional<GenerationScore> score;
      try {
        score = population_evaluator_.evaluate(candidates, rerun);
      } catch (const RuntimeFailure& e) {
        write_summary(dir_, stop_summary());
        log_->error("{}; {}", e.what(), checkpoint_note());
        throw;
      }
      if (!score) return false;
      s_.simulations += score->simulated;
      s_.evaluations += score->evaluations;
      pool = rank_pool(config_, entries, score->fitness, rerun);
    }
    s_.pool = pool.genomes;
    s_.pool_fitness = pool.fitness;
    write_pool_file(pool);
    std::string generations;
    for (std::size_t k = 0; k < pool.generations.size(); ++k)
      generations.append(k == 0 ? "" : ", ").append(std::to_string(pool.generations[k]));
    const auto [lo, hi] =
        std::minmax_element(pool.recorded_fitness.begin(), pool.recorded_fitness.end());
    const bool rerun = config_.pool_from == PoolSource::HallOfFame;
    log_->info(
        "stage 1 ended at generation {} ({}); pool of {} distinct genome(s){} from {}, "
        "{} {:.2f} to {:.2f}{}, from generation(s) {}, written to pool.xml",
        s_.generation, stage1_end(), s_.pool.size(), pool_shortfall(),
        rerun ? "the hall of fame" : "the last generation",
        rerun ? (config_.pool_trials == 1
                     ? std::string("fitness in 1 fresh plain trial")
                     : "mean of " + std::to_string(config_.pool_trials) + " fresh plain trials")
              : std::string("fitness"),
        pool.fitness.empty() ? 0.0 : pool.fitness.front(),
        pool.fitness.empty() ? 0.0 : pool.fitness.back(),
        rerun && !pool.recorded_fitness.empty()
            ? fmt::format(" (recorded in evolution: {:.2f} to {:.2f})", *lo, *hi)
            : std::string(),
        generations);
    return true;
  }

  // pool.xml: each genome with the fitness that ranked it and, from the hall of fame, its recorded
  // fitness and where both came from.
  void write_pool_file(const HandedPool& pool) const {
    std::string seeds;
    for (const std::uint64_t seed : pool.rerun.trial_seeds)
      seeds.append(seeds.empty() ? "" : " ").append(std::to_string(seed));
    std::vector<GenomeRecord> records;
    for (std::size_t k = 0; k < pool.genomes.size(); ++k) {
      GenomeRecord r{pool.genomes[k], pool.fitness[k], {}, std::nullopt};
      // The last generation's pool is written as before issue 21, byte for byte.
      if (config_.pool_from == PoolSource::HallOfFame) {
        r.recorded_fitness = pool.recorded_fitness[k];
        r.label = "stage 1 generation " + std::to_string(pool.generations[k]) +
                  "; fitness: " + std::string(aggregate_name(config_.aggregate)) + " of " +
                  std::to_string(pool.rerun.trial_seeds.size()) +
                  " trials on the plain, trial seeds " + seeds;
      }
      records.push_back(std::move(r));
    }
    write_genome_records_file((fs::path(dir_) / "pool.xml").string(), records);
  }

  // The config key that caps the current stage's generations.
  std::string cap_text() const {
    const char* key = config_.approach == Approach::Canonical ? "run.canonical_generations"
                      : s_.stage == Stage::Locomotion         ? "run.stage1_generations"
                                                              : "run.stage2_generations";
    return "its last: " + std::string(key) + " = " + std::to_string(stage_cap(config_, s_.stage));
  }

  // Why stage 1 ended after the current generation (stage_over said it did): its generation
  // cap, or else run.stage1_stop's rule.
  std::string stage1_end() const {
    if (s_.generation + 1 >= stage_cap(config_, s_.stage)) return cap_text();
    const std::string rule =
        " (run.stage1_stop = \"" + std::string(stage1_stop_name(config_.stage1_stop)) + "\")";
    const std::string target = "run.target_fitness = " + format_double(config_.target_fitness);
    if (config_.stage1_stop == Stage1Stop::Pool)
      return "its " + std::to_string(config_.gp.pool_size) + " best distinct genomes reached " +
             target + rule;
    return "its best reached " + target + rule;
  }

  // Evaluates the current population (every trial of every genome, reusing known results),
  // then writes its stats row, the best genome and a checkpoint. False if stopped midway.
  bool evaluate_and_record() {
    const auto t0 = Clock::now();
    std::optional<GenerationScore> score;
    try {
      score = population_evaluator_.evaluate(s_.population, current_trials());
    } catch (const RuntimeFailure& e) {
      // A worker died or hangs: every rank is aborted next (app/cluster.hpp). Say first what is
      // on disk and how to continue, and leave summary.json saying so too.
      write_summary(dir_, stop_summary());
      log_->error("{}; {}", e.what(), checkpoint_note());
      throw;
    }
    if (!score) return false;
    for (const std::string& message : score->error_messages)
      log_->warn("trial error (fitness 0): {}", message);
    // Fitness 0 either way; the log says how often, so that climbing walls never goes unseen.
    if (score->unstable + score->escaped > 0)
      log_->info("stage {} gen {:>3}: {} unstable, {} escaped of {} simulated trials (fitness 0)",
                 stage_number(s_.stage), s_.generation, score->unstable, score->escaped,
                 score->simulated);
    incidents_.unstable_trials = static_cast<std::uint64_t>(score->unstable);
    incidents_.escaped_trials = static_cast<std::uint64_t>(score->escaped);
    s_.simulations += score->simulated;
    s_.evaluations += score->evaluations;
    s_.fitness = score->fitness;
    record(*score, std::chrono::duration<double>(Clock::now() - t0).count());
    return true;
  }

  double wall_now() const {
    return wall_at_session_start_ +
           std::chrono::duration<double>(Clock::now() - session_start_).count();
  }

  // The generation's records (best, stats row, progress line), the curriculum's switch for the
  // next generation, the checkpoint and the summary.
  void record(const GenerationScore& score, double seconds) {
    const SampleSummary g = summarize(s_.fitness);
    record_best(dir_, s_);
    record_hall_of_fame(dir_, config_, s_);
    s_.wall_seconds = wall_now();
    const StatsRow row =
        stats_row(s_, g, mean_tree_size(s_.population), incidents_,
                  generation_figures(s_.population, g, score.evaluations, score.simulated));
    incidents_ = {};
    s_.stats_rows += format_stats_row(row);
    stats_.push_back(row);
    write_stats(dir_, stats_);

    // Progress line: stage, generation, best, mean, evaluations/s, ETA.
    const double rate = seconds > 0 ? static_cast<double>(score.evaluations) / seconds : 0;
    generations_this_session_ += 1;
    const double per_gen = std::chrono::duration<double>(Clock::now() - session_start_).count() /
                           static_cast<double>(generations_this_session_);
    const double left =
        static_cast<double>(remaining_generations(config_, s_.stage, s_.generation)) * per_gen;
    log_->info(
        "stage {} gen {:>3} (0..{}) best {:7.2f} mean {:7.2f} median {:7.2f}{} | {:6.1f} evals/s, "
        "{} simulated, {} reused | ETA {}",
        stage_number(s_.stage), s_.generation, stage_cap(config_, s_.stage) - 1, g.max, g.mean,
        g.median, s_.terrain == Terrain::Rough ? " rough" : "", rate, score.simulated, score.reused,
        duration_text(left));

    const Terrain next = next_terrain(config_, s_.stage, s_.terrain, g.max);
    if (next != s_.terrain) {
      s_.terrain = next;
      log_->info("best {:.2f} >= {:.0f}: rough terrain from generation {} on", g.max,
                 config_.rough_threshold, s_.generation + 1);
    }
    save_checkpoint();
    checkpointed_ = summary(RunStatus::Running);
    write_summary(dir_, *checkpointed_);
  }

  void save_checkpoint() {
    if (checkpoints_.save(s_) == CheckpointRotation::Damaged)
      log_->info(
          "{} was damaged: replaced by this generation's checkpoint; {} (the one resumed from) "
          "kept as it was",
          kCheckpointFile, kPreviousCheckpointFile);
  }

  RunSummary summary(RunStatus status) const {
    return run_summary(config_, s_, status, session_usage(), total_incidents(stats_));
  }

  SessionUsage session_usage() const {
    const ProcessUsage self = process_usage();
    return SessionUsage{evaluator_.ranks(), self.cpu_seconds - session_cpu_start_,
                        self.peak_rss_mib,
                        usage_since(evaluator_.worker_usage(), workers_at_session_start_)};
  }

  void log_usage() {
    const double wall = std::chrono::duration<double>(Clock::now() - session_start_).count();
    const SessionUsage u = session_usage();
    const double cpu = u.master_cpu_seconds;
    log_->info(
        "this session: {:.1f} s wall, master process {:.1f} s CPU ({:.1f}% of a core), peak "
        "memory {:.1f} MiB",
        wall, cpu, wall > 0 ? 100.0 * cpu / wall : 0.0, u.master_peak_rss_mib);
    if (u.workers.empty()) return;
    const auto [rss_lo, rss_hi] = std::minmax_element(
        u.workers.begin(), u.workers.end(), [](const RankUsage& a, const RankUsage& b) {
          return a.usage.peak_rss_mib < b.usage.peak_rss_mib;
        });
    const auto [cpu_lo, cpu_hi] = std::minmax_element(
        u.workers.begin(), u.workers.end(), [](const RankUsage& a, const RankUsage& b) {
          return a.usage.cpu_seconds < b.usage.cpu_seconds;
        });
    log_->info(
        "worker ranks ({} of {} reported): peak memory {:.1f}-{:.1f} MiB, CPU {:.1f}-{:.1f} s "
        "(summary.json lists each rank)",
        u.workers.size(), u.ranks - 1, rss_lo->usage.peak_rss_mib, rss_hi->usage.peak_rss_mib,
        cpu_lo->usage.cpu_seconds, cpu_hi->usage.cpu_seconds);
  }

  EvolveOutcome finish() {
    s_.status = RunStatus::Finished;
    s_.wall_seconds = wall_now();
    save_checkpoint();
    write_summary(dir_, summary(RunStatus::Finished));
    // The stage ended at its target (the best of the ending generation reached it) or its cap.
    const std::string end =
        s_.stage == Stage::Locomotion ? stage1_end()
        : s_.best_fitness >= config_.target_fitness
            ? "its best reached run.target_fitness = " + format_double(config_.target_fitness)
            : cap_text();
    log_->info(
        "finished at stage {} generation {} ({}): best fitness {:.2f}, first reached at "
        "generation {}; {} evaluations, {} simulations",
        stage_number(s_.stage), s_.generation, end, s_.best_fitness, s_.best_generation,
        s_.evaluations, s_.simulations);
    log_usage();
    log_->info("results in {} (best.xml, best.txt, hall_of_fame.xml, stats.csv, summary.json)",
               dir_);
    return EvolveOutcome::Finished;
  }

  // summary.json of a stopped run: the last checkpoint's (what a resume continues from, so
  // that log, summary and checkpoint name one generation), or, before the first checkpoint, the
  // run as it is.
  RunSummary stop_summary() const {
    RunSummary r = checkpointed_ ? *checkpointed_ : summary(RunStatus::Stopped);
    r.status = RunStatus::Stopped;
    set_session_usage(r, session_usage());
    return r;
  }

  // How to continue: resume from the last checkpoint, or, before the first, start again.
  std::string resume_hint() const {
    if (!checkpoints_.last())
      return "nothing to resume: start the run again with: snakebot evolve --config " +
             (fs::path(dir_) / kConfigFile).string() + " --out " + dir_;
    return "resume with: snakebot evolve --resume " + dir_;
  }

  // What is on disk to continue from, and how.
  std::string checkpoint_note() const {
    const auto last = checkpoints_.last();
    if (!last) return "no generation is complete yet; " + resume_hint();
    return "the checkpoint of stage " + std::to_string(stage_number(last->stage)) + " generation " +
           std::to_string(last->generation) + " is valid; " + resume_hint();
  }

  static std::string stop_cause() {
    const int sig = stop_signal_number();
    return sig != 0 ? "by signal " + std::to_string(sig) : std::string("on request");
  }

  // A stop request waiting for trials that run on workers: summary.json says "stopped" at once,
  // and the log names the ranks (a rank that died never answers; then mpirun ends the job, and
  // this is the last word of the master).
  void on_stop_wait(const StopWait& w) {
    std::string ranks;
    for (const int r : w.ranks)
      ranks += (ranks.empty() ? "" : ", ") + std::to_string(r);
    if (w.waited_s == 0) {
      write_summary(dir_, stop_summary());
      log_->info(
          "stop requested {}: no new trial starts; waiting for the trial(s) running on "
          "worker rank(s) {}",
          stop_cause(), ranks);
      return;
    }
    log_->warn(
        "worker rank(s) {} still silent {:.1f} s after the stop request: if the job ends now, "
        "that rank has died (mpirun names it); {}",
        ranks, w.waited_s, checkpoint_note());
  }

  EvolveOutcome stopped() {
    write_summary(dir_, stop_summary());
    if (const auto last = checkpoints_.last())
      log_->info("stopped {} at a safe point; the checkpoint of stage {} generation {} is valid",
                 stop_cause(), stage_number(last->stage), last->generation);
    else
      log_->info("stopped {} before the first generation was complete", stop_cause());
    log_->info("{}", resume_hint());
    log_usage();
    return EvolveOutcome::Stopped;
  }

  const RunConfig& config_;
  std::string dir_;
  BatchEvaluator& evaluator_;
  CheckpointState s_;
  PopulationEvaluator population_evaluator_;  // keeps s_.cache
  RunCheckpoints checkpoints_;
  std::optional<RunSummary> checkpointed_;  // summary.json as written with the last checkpoint
  std::vector<StatsRow> stats_;             // stats.csv's rows; s_.stats_rows is their text
  Incidents incidents_;  // of the generation being made: breeding, then its trials
  std::shared_ptr<spdlog::logger> log_;
  Clock::time_point session_start_;
  double session_cpu_start_ = 0;
  std::vector<RankUsage> workers_at_session_start_;  // their last reports before this session
  double wall_at_session_start_ = 0;
  std::size_t generations_this_session_ = 0;
};

}  // namespace

namespace {

// Removes what killed writes left in the run folder (the session holds its lock), saying so.
std::vector<std::string> tidy_folder(const std::string& dir) {
  const std::vector<std::string> removed = remove_temporary_files(dir);
  if (removed.empty()) return {};
  std::string names;
  for (std::size_t i = 0; i < removed.size() && i < 3; ++i)
    names += (i ? ", " : "") + removed[i];
  if (removed.size() > 3) names += " and " + std::to_string(removed.size() - 3) + " more";
  return {"removed " + std::to_string(removed.size()) +
          " temporary file(s) of writes that were interrupted: " + names};
}

}  // namespace

EvolveOutcome start_run(const RunConfig& config, const std::string& dir,
                        BatchEvaluator& evaluator) {
  check_new_run_folder(dir);
  fs::create_directories(dir);
  const RunFolderLock lock(dir);
  // Again under the lock: another process may have started a run here meanwhile.
  check_new_run_folder(dir);
  const std::vector<std::string> notes = tidy_folder(dir);
  write_config_toml(dir, config_text(config));
  Engine e(config, dir, evaluator, CheckpointState{});
  e.note(notes);
  return e.start();
}

EvolveOutcome continue_run(const RunConfig& config, const std::string& dir,
                           BatchEvaluator& evaluator, CheckpointFallback fallback) {
  check_run_to_resume(dir);
  const RunFolderLock lock(dir);
  std::vector<std::string> notes = tidy_folder(dir);
  CheckpointState checkpoint = checkpoint_to_resume(config, dir, fallback);
  if (!fs::exists(fs::path(dir) / kConfigFile)) {
    write_config_toml(dir, checkpoint.config_text);
    notes.push_back(std::string(kConfigFile) +
                    " was missing: resumed with the checkpoint's copy of the config, and " +
                    kConfigFile + " written again from it");
  }
  const bool finished = checkpoint.status == RunStatus::Finished;
  Engine e(config, dir, evaluator, std::move(checkpoint));
  e.note(notes);
  return finished ? e.finished_already() : e.resume();
}

}  // namespace snakebot
