// The run folder and the experiment folder (docs/formats.md "Run folder"): the one place that
// writes and reads summary.json, stats.csv, best.xml/best.txt, hall_of_fame.xml and config.toml,
// and that names
// DIR/<arm>/run-NN/. evolve writes through it; report, experiment and `snakebot status` read
// through it. The checkpoint files are common/checkpoint.hpp's.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "common/genome.hpp"
#include "common/genome_rules.hpp"
#include "common/hall_of_fame.hpp"
#include "common/run_status.hpp"
#include "common/stage.hpp"
#include "common/trial_types.hpp"

namespace snakebot {

inline constexpr const char* kSummaryFile = "summary.json";
inline constexpr const char* kStatsFile = "stats.csv";
inline constexpr const char* kBestGenomeFile = "best.xml";
inline constexpr const char* kBestTextFile = "best.txt";
inline constexpr const char* kConfigFile = "config.toml";
inline constexpr const char* kPoolFile = "pool.xml";
inline constexpr const char* kHallOfFameFile = "hall_of_fame.xml";
inline constexpr const char* kLogFile = "log.txt";
// The lock of the process that writes the run folder (RunFolderLock).
inline constexpr const char* kLockFile = "run.lock";
// The first line of the config.toml snakebot writes: what tells a run folder that never wrote a
// checkpoint from a folder of the user's that merely holds a config.toml.
inline constexpr const char* kConfigHeader =
    "# Effective configuration of this run (defaults filled in), written by snakebot.";
// The experiment folder's copy of its design (written by `snakebot experiment`).
inline constexpr const char* kExperimentDesignFile = "experiment.toml";

// Times in run-folder files are published to the millisecond (finer is clock noise): the
// nearest multiple of 0.001 s. The writers below write any double exactly; the run rounds.
double round_to_milliseconds(double seconds);

// Trials that scored fitness 0 for a reason worth seeing, and offspring whose operator gave up
// (master/breeding.hpp's BreedingStats): of one generation in stats.csv, summed over the run in
// summary.json.
struct Incidents {
  std::uint64_t unstable_trials = 0;     // simulated trials that ended Unstable
  std::uint64_t escaped_trials = 0;      // ... that ended Escaped (a segment out of the corridor)
  std::uint64_t crossover_give_ups = 0;  // crossovers that returned the first parent unchanged
  std::uint64_t mutation_give_ups = 0;   // mutations that left the offspring unchanged
  Incidents& operator+=(const Incidents& o);
  bool operator==(const Incidents&) const = default;
};

// --- stats.csv: a header, then one row per evaluated generation ------------------------------

// The header this snakebot writes, and those of older ones (still read): before the
// generation's own figures, and before the incident columns too.
inline constexpr const char* kStatsHeader =
    "stage,generation,evaluations,simulations,best,mean,median,std,mean_tree_size,rough,"
    "wall_seconds,unstable_trials,escaped_trials,crossover_give_ups,mutation_give_ups,"
    "generation_evaluations,generation_simulations,worst,distinct_genomes,mean_tree_depth";
inline constexpr const char* kStatsHeaderWithoutFigures =
    "stage,generation,evaluations,simulations,best,mean,median,std,mean_tree_size,rough,"
    "wall_seconds,unstable_trials,escaped_trials,crossover_give_ups,mutation_give_ups";
inline constexpr const char* kStatsHeaderWithoutIncidents =
    "stage,generation,evaluations,simulations,best,mean,median,std,mean_tree_size,rough,"
    "wall_seconds";

// A generation's own figures in stats.csv: what it cost (not cumulative) and the population's
// spread, diversity and shape.
struct GenerationFigures {
  std::uint64_t evaluations = 0;       // (genome, trial) fitness values this generation used
  std::uint64_t simulations = 0;       // trials simulated for it (the others were known)
  double worst = 0;                    // the population's lowest fitness
  std::uint64_t distinct_genomes = 0;  // genomes of different identity (common/genome_key.hpp)
  double mean_tree_depth = 0;          // levels per tree, over both trees of every genome
  bool operator==(const GenerationFigures&) const = default;
};

struct StatsRow {
  Stage stage = Stage::Sensing;
  std::uint32_t generation = 0;   // from 0 within each stage
  std::uint64_t evaluations = 0;  // (genome, trial) fitness values used so far, cumulative
  std::uint64_t simulations = 0;  // trials simulated so far (the others were known), cumulative
  double best = 0, mean = 0, median = 0, std_dev = 0;  // of the population's fitness
  double mean_tree_size = 0;                           // nodes per tree
  Terrain terrain = Terrain::Smooth;                   // column "rough": 1 for Rough
  double wall_seconds = 0;  // since the run started, summed over sessions, s
  // This generation's; none in rows of an older snakebot (empty cells under the new header).
  std::optional<Incidents> incidents;
  // This generation's; none in rows of an older snakebot (empty cells under the new header).
  std::optional<GenerationFigures> figures = std::nullopt;
  bool operator==(const StatsRow&) const = default;
};

// One row as a CSV line (with its '\n'); doubles in shortest round-trip form.
std::string format_stats_row(const StatsRow& row);
// The header line and every row.
std::string format_stats_csv(const std::vector<StatsRow>& rows);
// Reads stats.csv text: the header must be kStatsHeader, kStatsHeaderWithoutFigures or
// kStatsHeaderWithoutIncidents. InputError "source:line: ..." naming the column and what it
// must be.
std::vector<StatsRow> parse_stats_csv(const std::string& text, const std::string& source);
// Reads rows without a header (a checkpoint's copy), each of any of the three column counts.
std::vector<StatsRow> parse_stats_rows(const std::string& text, const std::string& source);
// Sums the rows' incidents; none if a row has none (a run begun by an older snakebot).
std::optional<Incidents> total_incidents(const std::vector<StatsRow>& rows);

// Rewrites DIR/stats.csv atomically. RuntimeFailure if it cannot be written.
void write_stats(const std::filesystem::path& dir, const std::vector<StatsRow>& rows);
// DIR/stats.csv's rows. InputError naming the file when missing or malformed.
std::vector<StatsRow> read_stats(const std::filesystem::path& dir);

// --- summary.json: the run so far, or at its end ---------------------------------------------

// The trials that scored the best genome: what a re-run needs to give its fitness back exactly.
struct BestTrials {
  Stage stage = Stage::Sensing;
  std::uint32_t generation = 0;  // of that stage
  SceneSpec scene;               // kind, terrain, map seed
  std::vector<std::uint64_t> trial_seeds;
  bool operator==(const BestTrials&) const = default;
};

// Keys in optionals are absent from the summary.json files of older snakebots.
struct RunSummary {
  RunStatus status = RunStatus::Running;
  std::string approach;  // canonical | seeding | gt
  std::uint64_t seed = 0;
  double best_fitness = 0;  // the corridor stage's best so far; 0 while in stage 1
  Stage stage = Stage::Sensing;
  std::uint32_t generation = 0;
  std::uint64_t evaluations = 0;
  std::uint64_t simulations = 0;
  double wall_seconds = 0;  // of all sessions, s
  bool reached_target = false;
  double master_cpu_seconds = 0;                 // this session's CPU time of the master process, s
  int ranks = 1;                                 // MPI ranks of this session
  std::optional<std::uint64_t> unstable_trials;  // Incidents summed over the run
  std::optional<std::uint64_t> escaped_trials;
  std::optional<std::uint64_t> crossover_give_ups;
  std::optional<std::uint64_t> mutation_give_ups;
  std::optional<std::uint64_t> pool_size;     // gp.pool_size of a two-stage approach (0: canonical)
  std::optional<std::uint64_t> pool_genomes;  // distinct genomes in the pool
  std::optional<BestTrials> best_trials;      // of the genome in best.xml, once there is one
  // This session's processes, to size jobs: the master's peak memory, and each worker rank's
  // (index 0 = rank 1) peak memory and CPU time as of its last reply, nothing for a rank not
  // heard from (both lists empty when the trials ran in the master's process).
  std::optional<double> master_peak_rss_mib;
  std::vector<std::optional<double>> worker_peak_rss_mib;
  std::vector<std::optional<double>> worker_cpu_seconds;
  bool operator==(const RunSummary&) const = default;
};

// Sets the four incident totals (or clears them).
void set_incidents(RunSummary& s, const std::optional<Incidents>& totals);

// summary.json text: one key per line, arrays on one line, doubles in shortest round-trip form.
std::string format_summary(const RunSummary& s);
// Reads summary.json text. InputError naming `source`, the line of a syntax error, or the key
// and what it must be (a missing, unknown, mistyped or out-of-range key).
RunSummary parse_summary(const std::string& text, const std::string& source);
// Writes DIR/summary.json atomically.
void write_summary(const std::filesystem::path& dir, const RunSummary& s);
// DIR/summary.json, or nothing if there is none yet; InputError if it cannot be read.
std::optional<RunSummary> read_summary(const std::filesystem::path& dir);

// --- best.xml, best.txt, config.toml ---------------------------------------------------------

// Human-readable text of a genome: both trees simplified, LRF decoded with units.
std::string describe_genome(const Genome& g);
// best.xml (the genome) and best.txt ("fitness F", then describe_genome()), each atomically.
void write_best(const std::filesystem::path& dir, const Genome& best, double fitness);
// DIR/best.xml read under `rules`; InputError naming the file.
Genome read_best_genome(const std::filesystem::path& dir, const GenomeRules& rules);
// DIR/best.txt's text, or nothing if there is none.
std::optional<std::string> read_best_text(const std::filesystem::path& dir);

// Writes DIR/hall_of_fame.xml (common/hall_of_fame.hpp) atomically.
void write_hall_of_fame(const std::filesystem::path& dir, const HallOfFame& hall);
// Reads a hall-of-fame file (DIR/hall_of_fame.xml, or a copy of it anywhere); InputError naming
// the file and line when it is missing, malformed or not a hall of fame.
HallOfFame read_hall_of_fame_file(const std::filesystem::path& path);

// Writes DIR/config.toml (the run's effective config, TOML text) atomically.
void write_config_toml(const std::filesystem::path& dir, const std::string& text);
// DIR/config.toml parsed (and completed as complete_legacy_config says); InputError
// "file:line: ..." when malformed or missing.
toml::table read_config_toml(const std::filesystem::path& dir);
// An effective config (`text` begins with kConfigHeader) written before issue 21 names neither
// scene.preset nor run.pool_from: its scene was easy-v1 (whose exit rule it could not write) and
// its pool the last generation's best. Adds scene.preset = "easy-v1" and run.pool_from =
// "last_generation" where absent, so that it reads as what the run did; any other config is left
// alone.
void complete_legacy_config(toml::table& config, std::string_view text);

// --- the process that writes a run folder --------------------------------------------------

// How long RunFolderLock waits, in seconds, for a holder that is exiting to release the lock
// before refusing the folder: a process killed with SIGKILL (a whole mpirun job, say) holds its
// flock until the kernel has closed its descriptors, a few milliseconds, longer on a loaded host.
inline constexpr double kExitingHolderWaitS = 10.0;

// Whether process `pid` on this host is exiting: its /proc/PID is gone, it is a zombie (or
// dead), its flags have PF_EXITING, or a SIGKILL is pending for it. False for a live process.
bool process_is_exiting(int pid);

// The right of one process to write a run folder: an exclusive flock(2) on DIR/run.lock, which
// the kernel releases when the process ends, however it ends (SIGKILL included); the file stays.
// The holder's pid and host are written into it, for the message of a second process.
class RunFolderLock {
 public:
  // Takes the lock. When another process has it: a live holder (or one on another host) is
  // refused at once, InputError naming it (the folder is in use); a holder on this host that is
  // exiting (process_is_exiting) is waited for, up to `exiting_wait_s` seconds, saying once on
  // `say` "waiting for process N to release DIR", and refused the same way if it has not
  // released the lock by then. RuntimeFailure when DIR/run.lock cannot be created or locked.
  explicit RunFolderLock(const std::filesystem::path& dir,
                         double exiting_wait_s = kExitingHolderWaitS, std::FILE* say = stderr);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_ = -1;
};

// Checks that `dir` may receive a new run: it does not exist, is empty, or holds only the files
// of a run that never wrote a checkpoint (stopped or killed in its first generation: its
// config.toml begins with kConfigHeader). InputError otherwise, naming what is in the way: a run
// to resume (a checkpoint), a file that is not a folder, or files that are not a run's (which a
// new run would overwrite).
void check_new_run_folder(const std::filesystem::path& dir);

// --- reading whole folders -------------------------------------------------------------------

// Whether DIR holds a run's files (summary.json, config.toml or checkpoint.xml).
bool is_run_folder(const std::filesystem::path& dir);

// What a reader finds in one run folder.
struct RunFolder {
  std::filesystem::path dir;
  std::string arm;  // the experiment sub-folder it is in ("" when read on its own)
  int index = 0;    // NN of run-NN
  std::optional<RunSummary> summary;  // none: no summary.json yet, or unreadable (`problem`)
  std::vector<StatsRow> rows;         // in file order: stage-1 rows (if any), then stage 2
  std::optional<int> population;      // gp.population_size of config.toml, if it has one
  std::string problem;  // why the folder could not be read completely ("" if it could)

  // A finished run whose files were all read.
  bool finished() const;
  // The summary's status name, or "no summary" / "unreadable".
  std::string_view status_label() const;
};

// Reads one run folder. Never throws for a damaged folder: the problem is recorded instead, so a
// report over a partial experiment lists it.
RunFolder read_run_folder(const std::filesystem::path& dir, const std::string& arm = "",
                          int index = 0);

// --- the experiment folder: DIR/<arm>/run-NN/ ------------------------------------------------

// Zero-padded run folder name, "run-07".
std::string run_folder_name(int run);
// NN of a folder named "run-NN" (digits only), else nothing.
std::optional<int> run_folder_index(std::string_view name);
// EXPERIMENT/ARM/run-NN.
std::filesystem::path run_folder_path(const std::filesystem::path& experiment,
                                      const std::string& arm, int run);

struct ArmRuns {
  std::string name;             // the arm's folder name
  std::vector<RunFolder> runs;  // by run index
};

// The run folders of an experiment folder, as found on disk (its design: master/experiment.hpp).
struct ExperimentFolder {
  std::filesystem::path dir;
  std::vector<ArmRuns> arms;  // canonical, seeding, gt first, others by name
};

// Whether DIR is an experiment folder: it holds experiment.toml or DIR/<arm>/run-NN/ folders.
bool is_experiment_folder(const std::filesystem::path& dir);

// Where one run folder of an experiment folder is, before it is read.
struct RunFolderPlace {
  std::string arm;
  int index = 0;
  std::filesystem::path dir;
};
// Every DIR/<arm>/run-NN/ folder (not under DIR/report), arms in the order of ExperimentFolder,
// runs by index. Empty when there is none.
std::vector<RunFolderPlace> list_run_folders(const std::filesystem::path& dir);

// Reads DIR/<arm>/run-NN/ for every arm folder holding run folders (not DIR/report). Throws
// InputError if DIR does not exist or holds no run folder at all.
ExperimentFolder read_experiment_folder(const std::filesystem::path& dir);

}  // namespace snakebot
