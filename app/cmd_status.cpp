// snakebot status DIR [--json]: the status of a run folder, or of every run of an experiment
// folder, from their summary.json, in lines a script reads (slurm/lib.sh does).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "app/commands.hpp"
#include "common/base/errors.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/run/experiment_folder.hpp"
#include "common/run/run_folder.hpp"
#include "common/run/run_summary.hpp"

namespace snakebot::app {

namespace {

namespace fs = std::filesystem;

// Whether `status` prints lines or one JSON document.
enum class StatusFormat : std::uint8_t { Lines, Json };

// One run folder's status: its summary (none yet: "new"), or why it cannot be read.
struct RunState {
  RunFolderPlace place;
  std::optional<RunSummary> summary;
  std::string problem;  // summary.json is unreadable ("" if it was read or is absent)

  std::string label() const {
    if (!problem.empty()) return "unreadable";
    return summary ? std::string(name(summary->status)) : "new";
  }
};

RunState read_state(const RunFolderPlace& place) {
  RunState s{place, std::nullopt, ""};
  try {
    s.summary = read_summary(place.dir);
  } catch (const InputError& e) {
    s.problem = e.what();
  }
  return s;
}

// "STATUS STAGE GENERATION BEST_FITNESS DIR", '-' where the summary gives nothing.
void print_line(const RunState& s) {
  const auto& m = s.summary;
  std::printf("%s %s %s %s %s\n", s.label().c_str(),
              m ? std::to_string(stage_number(m->stage)).c_str() : "-",
              m ? std::to_string(m->generation).c_str() : "-",
              m ? format_double(m->best_fitness).c_str() : "-", s.place.dir.string().c_str());
}

nlohmann::ordered_json to_json(const RunState& s, bool with_place) {
  nlohmann::ordered_json j;
  if (with_place) {
    j["arm"] = s.place.arm;
    j["run"] = s.place.index;
  }
  j["dir"] = s.place.dir.string();
  j["status"] = s.label();
  const auto& m = s.summary;
  j["stage"] = m ? nlohmann::ordered_json(stage_number(m->stage)) : nullptr;
  j["generation"] = m ? nlohmann::ordered_json(m->generation) : nullptr;
  j["best_fitness"] = m ? nlohmann::ordered_json(m->best_fitness) : nullptr;
  if (!s.problem.empty()) j["problem"] = s.problem;
  return j;
}

int run_status(const fs::path& dir, StatusFormat format) {
  if (!fs::is_directory(dir))
    throw InputError(dir.string() + ": not a folder (give a run folder or an experiment folder)");
  // A run folder, or an empty one that `evolve --out` is about to fill.
  if (is_run_folder(dir) || fs::is_empty(dir)) {
    const RunState s = read_state(RunFolderPlace{"", 0, dir});
    if (!s.problem.empty()) throw InputError(s.problem);
    if (format == StatusFormat::Json)
      std::printf("%s\n", to_json(s, false).dump(2).c_str());
    else
      print_line(s);
    return 0;
  }
  if (!is_experiment_folder(dir))
    throw InputError(dir.string() +
                     ": neither a run folder (summary.json, config.toml or checkpoint.xml) nor "
                     "an experiment folder (experiment.toml or <arm>/run-NN/ folders)");
  int unreadable = 0;
  std::map<std::string, int> counts;
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (const RunFolderPlace& place : list_run_folders(dir)) {
    const RunState s = read_state(place);
    ++counts[s.label()];
    if (!s.problem.empty()) {
      ++unreadable;
      std::fprintf(stderr, "snakebot: error: %s\n", s.problem.c_str());
    }
    if (format == StatusFormat::Json)
      runs.push_back(to_json(s, true));
    else
      print_line(s);
  }
  if (format == StatusFormat::Json) {
    nlohmann::ordered_json j;
    j["dir"] = dir.string();
    j["runs"] = runs;
    j["counts"] = counts;
    std::printf("%s\n", j.dump(2).c_str());
  }
  // Every run is listed first; then an unreadable summary fails the command like a lone one.
  return unreadable > 0 ? static_cast<int>(ExitCode::BadInput) : 0;
}

}  // namespace

void add_status_command(CLI::App& app, CommandRun& run) {
  CLI::App* cmd = app.add_subcommand(
      "status",
      "Print the status of a run folder, or of every run of an experiment folder: lines "
      "\"STATUS STAGE GENERATION BEST_FITNESS DIR\" (STATUS new, running, stopped, finished or "
      "unreadable; '-' where there is no summary yet). Exit 0, or 2 for a folder that is neither "
      "or an unreadable summary.json");
  auto dir = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("DIR", *dir, "run folder or experiment folder")->required();
  cmd->add_flag("--json", *json, "print one JSON document instead of lines");
  cmd->callback([&run, dir, json] {
    run = [dir, json] {
      return run_status(*dir, *json ? StatusFormat::Json : StatusFormat::Lines);
    };
  });
}

}  // namespace snakebot::app
