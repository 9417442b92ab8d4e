#!/bin/bash
# The whole experiment as an array job, one task per (approach, run):
#   sbatch --array=0-$((N-1)) slurm/experiment-array.sbatch TASKS DIR [EXPERIMENT_SEED]
# (slurm/submit.sh computes N and submits the report after it). TASKS lists the approaches, one a
# line: "APPROACH CONFIG RUNS [extra evolve arguments]" (slurm/paper.tasks). Task k runs
#   snakebot evolve --config CONFIG --out DIR/<approach>/run-NN --seed S [extra]
# with S = snakebot_run_seed(EXPERIMENT_SEED, approach, NN) (slurm/lib.sh: derive_seed of
# common/random.hpp), or resumes it from its checkpoint, or skips it when it is finished; so the
# same submission, repeated, completes an interrupted experiment. Signals and requeue as in
# evolve.sbatch.
#SBATCH --job-name=snakebot-experiment
#SBATCH --ntasks=4
#SBATCH --time=02:00:00
#SBATCH --signal=TERM@180
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=snakebot-experiment-%A_%a.out
set -uo pipefail
export SNAKEBOT_HOME=${SNAKEBOT_HOME:-${SLURM_SUBMIT_DIR:-$PWD}}
# shellcheck source=slurm/lib.sh
source "$SNAKEBOT_HOME/slurm/lib.sh" || { echo "experiment-array.sbatch: no $SNAKEBOT_HOME/slurm/lib.sh; set SNAKEBOT_HOME" >&2; exit 2; }

tasks=${1:?usage: sbatch --array=0-N experiment-array.sbatch TASKS DIR [EXPERIMENT_SEED]}
dir=${2:?usage: sbatch --array=0-N experiment-array.sbatch TASKS DIR [EXPERIMENT_SEED]}
seed=${3:-1}
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || { echo "experiment-array.sbatch: submit with --array (or use slurm/submit.sh)" >&2; exit 2; }
read -r approach config run extra < <(snakebot_task "$tasks" "$SLURM_ARRAY_TASK_ID") || exit 2
case "$config" in /*) ;; *) config="$SNAKEBOT_HOME/$config" ;; esac
run_seed=$(snakebot_run_seed "$seed" "$approach" "$run") || exit 2
out=$(printf '%s/%s/run-%02d' "$dir" "$approach" "$run")
mkdir -p "$(dirname "$out")"
echo "snakebot-slurm: task $SLURM_ARRAY_TASK_ID = $approach run $run, seed $run_seed"
# shellcheck disable=SC2086  # extra arguments are words of the task line
snakebot_slurm_run "$out" --config "$config" --out "$out" --seed "$run_seed" $extra
