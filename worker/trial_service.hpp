// A worker's answer to one trial request: decode it, read and check the genome, run the trial,
// encode the result. Never throws: a bad request or genome becomes a result with status error.
#pragma once

#include <string>
#include <string_view>

#include "common/genome_xml.hpp"
#include "worker/trial.hpp"

namespace snakebot {

std::string handle_trial_request(std::string_view request, TrialRunner& runner,
                                 const GenomeRules& rules);

}  // namespace snakebot
