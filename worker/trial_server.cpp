#include "worker/trial_server.hpp"

#include "common/base/errors.hpp"
#include "common/cluster/protocol.hpp"
#include "common/genome/genome_xml.hpp"

namespace snakebot {

std::string handle_trial_request(std::string_view request, TrialRunner& runner,
                                 const GenomeRules& rules) {
  // A bad request or genome is the trial's result (TrialRunner::run catches its own failures);
  // anything else is a bug, which serve_jobs answers as an error reply.
  try {
    const TrialRequest r = decode_request(request, "trial request");
    // The one check of the genome rules on the worker: reading it with them (the master's
    // checks do not count here, the bytes came over the wire).
    const Genome g = genome_from_xml(r.genome_xml, "trial request genome", rules);
    return encode_result(runner.run(g, r.spec));
  } catch (const InputError& e) {
    return encode_result(trial_error(e.what()));
  }
}

ServeOutcome serve_trials(Transport& transport, const SimDef& def, const GenomeRules& rules) {
  TrialRunner runner(def);
  return serve_jobs(transport,
                    [&](std::string_view r) { return handle_trial_request(r, runner, rules); });
}

}  // namespace snakebot
