// The generation loop of one run: breeding, then evaluation (master/evaluation.hpp), records
// (master/run_records.hpp) and a checkpoint (master/run_checkpoint.hpp) after every generation, the
// stages and the curriculum as master/stage_policy.hpp says, and a graceful stop.
#pragma once

#include <string>

#include "common/run/checkpoint.hpp"
#include "common/trial/batch_evaluator.hpp"
#include "master/run_checkpoint.hpp"
#include "master/run_config.hpp"

namespace snakebot {

enum class EvolveOutcome { Finished, Stopped };

// Starts a new run of `config` in folder `dir`, created if needed. `dir` must be new, empty or a
// run that never wrote a checkpoint (check_new_run_folder()); InputError otherwise. The session
// holds the folder's lock (RunFolderLock) and removes the temporary files of killed writes.
EvolveOutcome start_run(const RunConfig& config, const std::string& dir, BatchEvaluator& evaluator);

// Continues the run in `dir` (check_run_to_resume()), under the folder's lock: reads its
// checkpoint (the previous one only with CheckpointFallback::Previous, and saying so), refuses a
// `config` that changes the evolution (InputError naming the keys), writes config.toml again
// from the checkpoint if it is missing, and resumes. A finished run is not run again; its
// summary.json is repaired if the run ended before writing it.
EvolveOutcome continue_run(const RunConfig& config, const std::string& dir,
                           BatchEvaluator& evaluator, CheckpointFallback fallback);

}  // namespace snakebot
