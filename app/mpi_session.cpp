#include <cstdlib>
#include <string>

#include "app/commands.hpp"
#include "common/base/errors.hpp"

namespace snakebot::app {

const MpiEnvironment& MpiSession::get() {
  if (env_) return *env_;
  env_.emplace(nullptr, nullptr);
  const char* step_tasks = std::getenv("SLURM_STEP_NUM_TASKS");
  const long tasks = step_tasks != nullptr ? std::strtol(step_tasks, nullptr, 10) : 0;
  if (env_->size() == 1 && tasks > 1)
    throw InputError("srun started " + std::to_string(tasks) +
                     " tasks (SLURM_STEP_NUM_TASKS) but MPI (" + MpiEnvironment::library_version() +
                     ") sees this one as a job of 1 rank: srun's --mpi plugin does not match the "
                     "MPI snakebot was built with. Give the right one (srun --mpi=pmix for Open "
                     "MPI, --mpi=pmi2 for MPICH; `srun --mpi=list` lists them), or "
                     "SNAKEBOT_SRUN_MPI=... to slurm/lib.sh");
  return *env_;
}

}  // namespace snakebot::app
