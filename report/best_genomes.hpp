// The experiment report's "Best genomes" section: per approach its best finished run's genome in
// infix form and how many of its runs' best genomes have a part of the Eq. 1 form.
#pragma once

#include <string>
#include <vector>

#include "common/run/run_folder.hpp"
#include "report/report_options.hpp"
#include "report/robustness.hpp"

namespace snakebot::report {

// Per approach the best finished run's best.txt (its simplified infix form) and, for the genomes
// in `genomes`, whether a tree has a part of the Eq. 1 form.
std::string best_genomes_markdown(const ExperimentFolder& ex, const std::vector<BestOfRun>& genomes,
                                  const ReportOptions& options);

}  // namespace snakebot::report
