#include "common/run/run_folder.hpp"

#include <algorithm>
#include <cstdint>
#include <set>
#include <system_error>

#include <toml++/toml.h>

#include "common/base/errors.hpp"
#include "common/base/text_file.hpp"
#include "common/run/best_files.hpp"
#include "common/run/checkpoint.hpp"
#include "common/run/effective_config.hpp"
#include "common/run/run_lock.hpp"

namespace snakebot {

namespace fs = std::filesystem;

void check_new_run_folder(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) return;
  const std::string where = "--out " + dir.string();
  if (!fs::is_directory(status))
    throw InputError(where + ": exists and is not a folder; give a new or an empty folder");
  for (const char* checkpoint : {kCheckpointFile, kPreviousCheckpointFile})
    if (fs::exists(dir / checkpoint))
      throw InputError(
          where + ": already holds a run (" + checkpoint +
          "); resume it with snakebot evolve --resume " + dir.string() +
          (std::string_view(checkpoint) == kPreviousCheckpointFile ? " --fallback-previous" : "") +
          ", or choose another --out");
  static const std::set<std::string> kRunFiles = {
      kConfigFile,  kStatsFile, kBestGenomeFile, kBestTextFile,           kPoolFile,      kLogFile,
      kSummaryFile, kLockFile,  kCheckpointFile, kPreviousCheckpointFile, kHallOfFameFile};
  std::vector<std::string> foreign;
  std::vector<std::string> run_files;  // beside the lock and temporary files
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const std::optional<std::string> target = temporary_file_target(name);
    if (kRunFiles.contains(target.value_or(name)) && (target || entry.is_regular_file(ec))) {
      if (!target && name != kLockFile) run_files.push_back(name);
      continue;
    }
    foreign.push_back(name);
  }
  // Run files without snakebot's config.toml are someone else's (a config.toml, a log.txt).
  const bool has_config = fs::is_regular_file(dir / kConfigFile);
  bool ours = run_files.empty();
  if (!run_files.empty() && has_config) {
    const std::string config = read_text_file((dir / kConfigFile).string());
    ours = config.rfind(std::string(kConfigHeader) + "\n", 0) == 0;
  }
  if (foreign.empty() && ours) return;
  // The first three names of a list, sorted, and how many more.
  const auto names = [](std::vector<std::string> all) {
    std::string list;
    std::sort(all.begin(), all.end());
    for (std::size_t i = 0; i < all.size() && i < 3; ++i)
      list += (i ? ", " : "") + excerpt(all[i]);
    if (all.size() > 3) list += " and " + std::to_string(all.size() - 3) + " more";
    return list;
  };
  const std::string held = !foreign.empty() ? names(foreign)
                           : has_config
                               ? std::string("a ") + kConfigFile + " snakebot did not write"
                               : names(run_files) + " but no " + kConfigFile + " snakebot wrote";
  throw InputError(where + ": exists and is not a run folder (it holds " + held +
                   "); a new run would overwrite its files: give a new or an empty folder");
}

bool is_run_folder(const fs::path& dir) {
  return fs::exists(dir / kSummaryFile) || fs::exists(dir / kConfigFile) ||
         fs::exists(dir / kCheckpointFile);
}

bool RunFolder::finished() const {
  return summary && summary->status == RunStatus::Finished && problem.empty();
}

std::string_view RunFolder::status_label() const {
  if (summary) return name(summary->status);
  return problem.empty() ? "no summary" : "unreadable";
}

namespace {

// gp.population_size of a config.toml table, if it has one.
std::optional<int> population_of(const toml::table& config, const std::string& source) {
  const toml::node* n = config["gp"]["population_size"].node();
  if (n == nullptr) return std::nullopt;
  const std::optional<std::int64_t> v = n->value<std::int64_t>();
  if (!v || *v < 1 || *v > INT32_MAX)
    throw InputError(located(source, static_cast<long>(n->source().begin.line),
                             "gp.population_size must be an integer >= 1"));
  return static_cast<int>(*v);
}

}  // namespace

RunFolder read_run_folder(const fs::path& dir, const std::string& arm, int index) {
  RunFolder rec;
  rec.dir = dir;
  rec.arm = arm;
  rec.index = index;
  try {
    rec.summary = read_summary(dir);
  } catch (const InputError& e) {
    rec.problem = e.what();
  }
  // stats.csv and config.toml of a damaged folder are still read for the figure, if they can be.
  try {
    if (fs::exists(dir / kStatsFile))
      rec.rows = read_stats(dir);
    else if (rec.summary && rec.summary->status == RunStatus::Finished)
      rec.problem = (dir / kStatsFile).string() + ": missing";
  } catch (const InputError& e) {
    if (rec.problem.empty()) rec.problem = e.what();
  }
  try {
    if (fs::exists(dir / kConfigFile))
      rec.population = population_of(read_config_toml(dir), (dir / kConfigFile).string());
  } catch (const InputError& e) {
    if (rec.problem.empty()) rec.problem = e.what();
  }
  return rec;
}

}  // namespace snakebot
