// The opening of the experiment report: whether every run finished, and if not, how many runs
// are where per arm, every run folder left out of the statistics and why, and the design's runs
// without a folder.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/run/run_folder.hpp"
#include "report/report_options.hpp"

namespace snakebot::report {

// "All N runs finished", or "Partial experiment: k of n runs finished" (n from the design when
// there is one) with a count per arm, every run folder left out of the statistics and why, and
// the design's runs without a folder (`missing`, from missing_runs()).
std::string partial_experiment_markdown(const ExperimentFolder& ex,
                                        const std::optional<DesignedRuns>& design,
                                        const std::vector<std::pair<std::string, int>>& missing);

}  // namespace snakebot::report
