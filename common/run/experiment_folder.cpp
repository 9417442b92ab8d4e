#include "common/run/experiment_folder.hpp"

#include <algorithm>
#include <cstdio>
#include <tuple>
#include <utility>

#include "common/base/errors.hpp"
#include "common/base/parse_number.hpp"

namespace snakebot {

namespace fs = std::filesystem;

namespace {

int arm_rank(const std::string& name) {
  if (name == "canonical") return 0;
  if (name == "seeding") return 1;
  if (name == "gt") return 2;
  return 3;
}

// The run folders DIR/ARM/run-NN of one arm folder, unread.
std::vector<std::pair<int, fs::path>> run_folders_in(const fs::path& arm_dir) {
  std::vector<std::pair<int, fs::path>> out;
  for (const auto& run : fs::directory_iterator(arm_dir))
    if (const auto index = run_folder_index(run.path().filename().string());
        index && run.is_directory())
      out.emplace_back(*index, run.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::string run_folder_name(int run) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "run-%02d", run);
  return buf;
}

std::optional<int> run_folder_index(std::string_view name) {
  constexpr std::string_view prefix = "run-";
  if (name.size() <= prefix.size() || name.substr(0, prefix.size()) != prefix) return std::nullopt;
  const std::string_view digits = name.substr(prefix.size());
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  return parse_number<int>(digits);
}

fs::path run_folder_path(const fs::path& experiment, const std::string& arm, int run) {
  return experiment / arm / run_folder_name(run);
}

bool is_experiment_folder(const fs::path& dir) {
  if (!fs::is_directory(dir)) return false;
  if (fs::exists(dir / kExperimentDesignFile)) return true;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_directory() && entry.path().filename() != "report" &&
        !run_folders_in(entry.path()).empty())
      return true;
  return false;
}

std::vector<RunFolderPlace> list_run_folders(const fs::path& dir) {
  std::vector<RunFolderPlace> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_directory() || entry.path().filename() == "report") continue;
    const std::string arm = entry.path().filename().string();
    for (const auto& [index, path] : run_folders_in(entry.path()))
      out.push_back(RunFolderPlace{arm, index, path});
  }
  std::sort(out.begin(), out.end(), [](const RunFolderPlace& a, const RunFolderPlace& b) {
    return std::tuple(arm_rank(a.arm), a.arm, a.index) <
           std::tuple(arm_rank(b.arm), b.arm, b.index);
  });
  return out;
}

const RunFolder* find_run(const ExperimentFolder& ex, const std::string& arm, int index) {
  for (const ArmRuns& a : ex.arms)
    if (a.name == arm)
      for (const RunFolder& r : a.runs)
        if (r.index == index) return &r;
  return nullptr;
}

ExperimentFolder read_experiment_folder(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string() + ": not a directory");
  ExperimentFolder ex;
  ex.dir = dir;
  for (const RunFolderPlace& place : list_run_folders(dir)) {
    if (place.arm == kSharedStage1Folder) {
      ex.stage1.push_back(read_run_folder(place.dir, place.arm, place.index));
      continue;
    }
    if (ex.arms.empty() || ex.arms.back().name != place.arm) ex.arms.push_back({place.arm, {}});
    ex.arms.back().runs.push_back(read_run_folder(place.dir, place.arm, place.index));
  }
  if (ex.arms.empty() && ex.stage1.empty())
    throw InputError(dir.string() + ": no run folders (expected DIR/<arm>/run-NN/)");
  return ex;
}

RunFolder with_stage1(const RunFolder& run, const RunFolder* stage1) {
  RunFolder whole = run;
  const std::string where = (fs::path(kSharedStage1Folder) / run_folder_name(run.index)).string();
  if (stage1 == nullptr || !stage1->finished()) {
    if (whole.problem.empty())
      whole.problem =
          "its shared stage-1 run " + where + " is " +
          (stage1 == nullptr ? std::string("missing")
                             : "not finished (" + std::string(stage1->status_label()) + ")");
    return whole;
  }
  whole.rows = stage1->rows;
  const RunSummary& s1 = *stage1->summary;
  // The pool's re-run comes after stage 1's last row: it is in the summary's counters only.
  for (StatsRow row : run.rows) {
    row.evaluations += s1.evaluations;
    row.simulations += s1.simulations;
    row.wall_seconds += s1.wall_seconds;
    whole.rows.push_back(row);
  }
  if (whole.summary) {
    whole.summary->evaluations += s1.evaluations;
    whole.summary->simulations += s1.simulations;
    whole.summary->wall_seconds += s1.wall_seconds;
  }
  return whole;
}

void attach_shared_stage1(ExperimentFolder& ex, const std::vector<std::string>& paired) {
  for (ArmRuns& arm : ex.arms) {
    if (std::find(paired.begin(), paired.end(), arm.name) == paired.end()) continue;
    for (RunFolder& run : arm.runs) {
      const auto s1 = std::find_if(ex.stage1.begin(), ex.stage1.end(),
                                   [&](const RunFolder& s) { return s.index == run.index; });
      run = with_stage1(run, s1 == ex.stage1.end() ? nullptr : &*s1);
    }
  }
}

}  // namespace snakebot
