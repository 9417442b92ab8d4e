// A worker rank's trials: its answer to one trial request, and its life serving them. Never
// throws for a bad request or genome: it becomes a result with status error.
#pragma once

#include <string>
#include <string_view>

#include "common/cluster/transport.hpp"
#include "common/genome/genome_rules.hpp"
#include "common/trial/sim_def.hpp"
#include "worker/serve.hpp"
#include "worker/trial.hpp"

namespace snakebot {

// Decodes a request, reads and checks its genome with `rules`, runs the trial, encodes the
// result. A bad request or genome (InputError) is encoded as a result with status Error.
std::string handle_trial_request(std::string_view request, TrialRunner& runner,
                                 const GenomeRules& rules);

// A worker rank's life: serves trial requests from rank 0 of `transport` with the simulation
// `def` and genome `rules` until the master's Stop.
ServeOutcome serve_trials(Transport& transport, const SimDef& def, const GenomeRules& rules);

}  // namespace snakebot
