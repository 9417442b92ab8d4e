#include "report/partial_experiment.hpp"

#include <algorithm>

#include "report/gnuplot.hpp"

namespace snakebot::report {

namespace {

// Why a run is not in the statistics, for the reader.
std::string why_unfinished(const RunFolder& r) {
  if (!r.summary) return r.problem.empty() ? "started, no generation recorded yet" : r.problem;
  switch (r.summary->status) {
    case RunStatus::Running:
      return "running (or ended without a signal: `snakebot experiment` resumes it)";
    case RunStatus::Stopped:
      return "stopped by a signal: `snakebot experiment` resumes it";
    case RunStatus::Finished:
      return r.problem;  // finished, but a file could not be read
  }
  return r.problem;
}

// "run-04 … run-24" for consecutive runs, else their names.
std::string run_ranges(const std::vector<int>& runs) {
  std::string s;
  for (std::size_t i = 0; i < runs.size();) {
    std::size_t j = i;
    while (j + 1 < runs.size() && runs[j + 1] == runs[j] + 1)
      ++j;
    s += (s.empty() ? "" : ", ") + run_folder_name(runs[i]);
    if (j > i) s += (j == i + 1 ? ", " : " … ") + run_folder_name(runs[j]);
    i = j + 1;
  }
  return s;
}

// Per arm: how many runs are where (finished, running, stopped, other, without a folder).
std::string arm_counts_table(const ExperimentFolder& ex, const std::optional<DesignedRuns>& design,
                             const std::vector<std::pair<std::string, int>>& missing) {
  std::string md = "| Arm | Runs | Finished | Running | Stopped | Other | No run folder |\n";
  md += "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& a : ex.arms) {
    int f = 0, running = 0, stopped = 0, other = 0;
    for (const auto& r : a.runs) {
      if (r.finished())
        ++f;
      else if (r.summary && r.summary->status == RunStatus::Running)
        ++running;
      else if (r.summary && r.summary->status == RunStatus::Stopped)
        ++stopped;
      else
        ++other;
    }
    const int absent = static_cast<int>(std::count_if(
        missing.begin(), missing.end(), [&](const auto& m) { return m.first == a.name; }));
    const bool in_design =
        design && std::find(design->arms.begin(), design->arms.end(), a.name) != design->arms.end();
    md += "| " + a.name + (design && !in_design ? " (not in the design)" : "") + " | " +
          std::to_string(in_design ? design->runs_per_arm : static_cast<int>(a.runs.size())) +
          " | " + std::to_string(f) + " | " + std::to_string(running) + " | " +
          std::to_string(stopped) + " | " + std::to_string(other) + " | " + std::to_string(absent) +
          " |\n";
  }
  md += "\n";
  return md;
}

// Every run folder left out of the statistics, with why; "" if every one finished.
std::string unfinished_runs_table(const ExperimentFolder& ex) {
  bool any_unfinished = false;
  for (const auto& a : ex.arms)
    for (const auto& r : a.runs)
      any_unfinished = any_unfinished || !r.finished();
  if (!any_unfinished) return "";
  std::string md =
      "Run folders not in the statistics:\n\n"
      "| Approach | Run | Status | Best so far | Stage | Generation | Why |\n"
      "|---|---|---|---:|---:|---:|---|\n";
  for (const auto& a : ex.arms)
    for (const auto& r : a.runs) {
      if (r.finished()) continue;
      const auto& m = r.summary;
      md += "| " + a.name + " | " + run_folder_name(r.index) + " | " +
            std::string(r.status_label()) + " | " +
            (m ? fmt("%.1f", m->best_fitness) : std::string("—")) + " | " +
            (m ? std::to_string(stage_number(m->stage)) : std::string("—")) + " | " +
            (m ? std::to_string(m->generation) : std::string("—")) + " | " + why_unfinished(r) +
            " |\n";
    }
  md += "\n";
  return md;
}

// The design's runs without a run folder, per arm; "" if there is none.
std::string missing_runs_list(const ExperimentFolder& ex,
                              const std::vector<std::pair<std::string, int>>& missing) {
  if (missing.empty()) return "";
  std::string md =
      "Runs of the design without a run folder (not started yet; `snakebot experiment` runs "
      "them):\n\n";
  for (const auto& a : ex.arms) {
    std::vector<int> runs;
    for (const auto& [arm, run] : missing)
      if (arm == a.name) runs.push_back(run);
    if (runs.empty()) continue;
    md += "- " + a.name + ": " +
          (a.runs.empty() ? "all " + std::to_string(runs.size()) + " runs (no run folder at all)"
                          : std::to_string(runs.size()) + " run" + (runs.size() == 1 ? "" : "s") +
                                ": " + run_ranges(runs)) +
          "\n";
  }
  md += "\n";
  return md;
}

}  // namespace

std::string partial_experiment_markdown(const ExperimentFolder& ex,
                                        const std::optional<DesignedRuns>& design,
                                        const std::vector<std::pair<std::string, int>>& missing) {
  int finished = 0, folders = 0;
  for (const auto& a : ex.arms)
    for (const auto& r : a.runs) {
      ++folders;
      finished += r.finished() ? 1 : 0;
    }
  const int total = design ? design->runs_per_arm * static_cast<int>(design->arms.size()) : folders;
  const bool complete = finished == folders && missing.empty();
  const auto count = [](std::size_t n, const char* what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  const std::string designed =
      design ? "the design's " + count(design->arms.size(), "arm") + " × " +
                   count(static_cast<std::size_t>(design->runs_per_arm), "run") + ", `" +
                   design->source + "`"
             : std::string();
  std::string md;
  if (complete) {
    md += "All " + std::to_string(finished) + " runs finished" +
          (design ? " (" + designed + ")" : std::string()) + ".\n\n";
    return md;
  }
  md += "**Partial experiment: " + std::to_string(finished) + " of " + std::to_string(total) +
        " runs finished** (";
  md += design ? designed : "the run folders found; no experiment.toml gives the design";
  md +=
      "). The statistics cover finished runs only (summary.json status \"finished\"); the "
      "others are listed below and drawn dashed in Figure 5, outside the means.\n\n";
  md += arm_counts_table(ex, design, missing);
  md += unfinished_runs_table(ex);
  md += missing_runs_list(ex, missing);
  return md;
}

}  // namespace snakebot::report
