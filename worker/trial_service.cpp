#include "worker/trial_service.hpp"

#include "common/protocol.hpp"

namespace snakebot {

std::string handle_trial_request(std::string_view request, TrialRunner& runner,
                                 const GenomeRules& rules) {
  try {
    const TrialRequest r = decode_request(request, "trial request");
    const Genome g = genome_from_xml(r.genome_xml, "trial request genome", rules);
    return encode_result(runner.run(g, r.spec));
  } catch (const std::exception& e) {
    TrialResult failed;
    failed.status = TrialStatus::Error;
    failed.fitness = 0;
    failed.message = e.what();
    return encode_result(failed);
  }
}

}  // namespace snakebot
