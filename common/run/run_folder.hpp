// A run folder as a whole (docs/formats.md "The run folder"): what one is, whether a new run may go
// into a folder, and reading all of its files at once (RunFolder), as the report, the experiment
// and `snakebot status` do. Each file has its own module: common/run/stats_csv.hpp,
// common/run/run_summary.hpp, common/run/best_files.hpp, common/run/effective_config.hpp,
// common/run/run_lock.hpp; the checkpoint files are common/run/checkpoint.hpp's.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/run/run_summary.hpp"
#include "common/run/stats_csv.hpp"

namespace snakebot {

// The run folder's other files: stage 1's pool (master/seed_pool.hpp) and the run's log.
inline constexpr const char* kPoolFile = "pool.xml";
inline constexpr const char* kLogFile = "log.txt";

// Checks that `dir` may receive a new run: it does not exist, is empty, or holds only the files
// of a run that never wrote a checkpoint (stopped or killed in its first generation: its
// config.toml begins with kConfigHeader). InputError otherwise, naming what is in the way: a run
// to resume (a checkpoint), a file that is not a folder, or files that are not a run's (which a
// new run would overwrite).
void check_new_run_folder(const std::filesystem::path& dir);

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

}  // namespace snakebot
