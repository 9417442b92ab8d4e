// What the experiment report is asked for: the success threshold, Koza's effort, the figures'
// rendering and axis, and the design the runs are counted against.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report/figure5.hpp"
#include "report/gnuplot.hpp"

namespace snakebot::report {

// What the experiment's design asks for (DIR/experiment.toml, read by the command that has the
// design's reader): the report counts the run folders against it and names the runs missing.
struct DesignedRuns {
  std::string source;             // the design file, for the text
  std::vector<std::string> arms;  // in the design's order
  int runs_per_arm = 0;
  // The design's arms whose run i starts its corridor stage from the same shared stage-1 run i
  // (experiment.shared_stage1); two arms both in it are *paired*: compared run by run.
  std::vector<std::string> shared_stage1;
};

// The fitness of a trial that reaches the corridor's exit: the cap of the paper's task (a run
// stops once its best reaches it), the "runs at 120" of Table 2.
inline constexpr double kExitFitness = 120.0;

// The paper's hypothesis, highest arm first (the design's arm names): the ordering the report's
// section "The paper's question" reads by default.
inline const std::vector<std::string> kPaperOrdering = {"gt", "seeding", "canonical"};

struct ReportOptions {
  double success_threshold = 100.0;  // fitness a run must exceed to count as successful
  double effort_z = 0.99;            // wanted probability of success for Koza's effort
  std::optional<int> population;     // M; overrides population_size of the runs' config.toml
  Rendering rendering = Rendering::Render;
  std::optional<DesignedRuns> design;          // none: count against the run folders found
  Figure5X figure5_x = Figure5X::Generations;  // Figure 5 against generations or evaluations
  // The ordering the report reads off the pairwise tests, highest arm first (--ordering).
  std::vector<std::string> ordering = kPaperOrdering;
};

}  // namespace snakebot::report
