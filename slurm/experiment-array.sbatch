#!/bin/bash
# The whole experiment as an array job, one task per (approach, run):
#   sbatch --array=0-$((N-1)) slurm/experiment-array.sbatch EXPERIMENT.toml DIR [--set key=value ...]
# with N = the number of lines of `snakebot experiment --config EXPERIMENT.toml --out DIR
# --list-tasks` (slurm/submit.sh computes it and submits the report after the array). Task k runs
#   snakebot experiment --config EXPERIMENT.toml --out DIR --task k
# which runs the k-th (approach, run) pair with the seed the experiment derives for it, resumes it
# from its checkpoint, or skips it when it is finished; so the same submission, repeated, completes
# an interrupted experiment. Signals, requeue, layout (--ntasks workers, one more rank for the
# master) and memory as in evolve.sbatch.
#SBATCH --job-name=snakebot-experiment
#SBATCH --ntasks=3
#SBATCH --cpus-per-task=1
#SBATCH --nodes=1
#SBATCH --mem-per-cpu=100M
#SBATCH --time=02:00:00
#SBATCH --signal=TERM@180
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=snakebot-experiment-%A_%a.out
set -uo pipefail
export SNAKEBOT_HOME=${SNAKEBOT_HOME:-${SLURM_SUBMIT_DIR:-$PWD}}
# shellcheck source=slurm/lib.sh
source "$SNAKEBOT_HOME/slurm/lib.sh" || { echo "experiment-array.sbatch: no $SNAKEBOT_HOME/slurm/lib.sh; set SNAKEBOT_HOME" >&2; exit 2; }
# From here on a signal (preemption, the time limit) is passed to the run, not lost.
snakebot_trap_signals

usage="usage: sbatch --array=0-N experiment-array.sbatch EXPERIMENT.toml DIR [--set key=value ...]"
config=${1:?$usage}
dir=${2:?$usage}
shift 2
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || { echo "experiment-array.sbatch: submit with --array (or use slurm/submit.sh)" >&2; exit 2; }
bin=$(snakebot_bin)
# The task's line of --list-tasks: index approach run seed folder (one process, no launcher).
task=$("$bin" experiment --config "$config" --out "$dir" --list-tasks "$@" | awk -v id="$SLURM_ARRAY_TASK_ID" '$1 == id')
[ -n "$task" ] || { echo "experiment-array.sbatch: task $SLURM_ARRAY_TASK_ID is not in $config" >&2; exit 2; }
read -r _ approach run seed out <<<"$task"
echo "snakebot-slurm: task $SLURM_ARRAY_TASK_ID = $approach run $run, seed $seed, in $out"
snakebot_slurm_run "$out" experiment --config "$config" --out "$dir" --task "$SLURM_ARRAY_TASK_ID" "$@"
