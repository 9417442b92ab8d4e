#!/bin/bash
# The experiment report, after the array job has ended:
#   sbatch --dependency=afterok:ARRAY_JOB_ID slurm/report.sbatch DIR [report options]
# Writes DIR/report/ (`snakebot report DIR`). One task by default (one process); with --ntasks=K
# the report runs under srun (or mpirun, SNAKEBOT_LAUNCHER) on K + 1 ranks: K workers simulate the
# robustness trials, one per core, and the master shares a core (SNAKEBOT_MASTER as in evolve.sbatch).
# Memory: the master read the 100 runs of results/mid in 39 MB peak RSS (docs/slurm.md, "Memory").
# Signals and requeue: the batch shell gets USR1 180 s before the limit (or on preemption, or
# `scancel -b -s USR1`), stops the report and requeues the job, which does the report again from
# the start (it keeps no checkpoint); at the limit itself it ends failed instead, saying to give it
# more time or ranks (slurm/lib.sh, snakebot_slurm_report).
#SBATCH --job-name=snakebot-report
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --nodes=1
#SBATCH --mem-per-cpu=200M
#SBATCH --time=00:30:00
#SBATCH --signal=B:USR1@180
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=snakebot-report-%j.out
set -uo pipefail
export SNAKEBOT_HOME=${SNAKEBOT_HOME:-${SLURM_SUBMIT_DIR:-$PWD}}
# shellcheck source=slurm/lib.sh
source "$SNAKEBOT_HOME/slurm/lib.sh" || { echo "report.sbatch: no $SNAKEBOT_HOME/slurm/lib.sh; set SNAKEBOT_HOME" >&2; exit 2; }
# From here on a signal (preemption, the time limit) is passed to the run, not lost.
snakebot_trap_signals
dir=${1:?usage: sbatch slurm/report.sbatch DIR [report options]}
shift
snakebot_slurm_report "$dir" "$@"
