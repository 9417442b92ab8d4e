#!/usr/bin/env bash
# Submits a whole experiment to Slurm: the array job (one task per approach and run) and the
# report job that depends on it.
#   slurm/submit.sh [options] DIR
#     --tasks FILE       approaches, configs and run counts (default slurm/paper.tasks)
#     --seed N           experiment seed (default 1); run seeds derive from it (slurm/lib.sh)
#     --ntasks K         MPI ranks per run (default 4: 1 master + 3 workers)
#     --time T           time limit per array task (default 02:00:00; runs resume past it)
#     --launcher L       srun (default) or mpirun
#     --max-parallel P   at most P array tasks at once (default: no limit)
#     --report-after D   afterok (default: the report waits for every task to succeed) or afterany
#     --sbatch-args "…"  more sbatch options for both jobs (e.g. "--partition=long --account=x")
# Prints the two job ids. Submitting again with the same DIR finishes what was interrupted.
set -euo pipefail
home="$(cd "$(dirname "$0")/.." && pwd)"
tasks="$home/slurm/paper.tasks" seed=1 ntasks=4 time=02:00:00 launcher=srun parallel="" after=afterok extra=""
while [ $# -gt 1 ]; do
  case "$1" in
    --tasks) tasks=$2 ;;
    --seed) seed=$2 ;;
    --ntasks) ntasks=$2 ;;
    --time) time=$2 ;;
    --launcher) launcher=$2 ;;
    --max-parallel) parallel="%$2" ;;
    --report-after) after=$2 ;;
    --sbatch-args) extra=$2 ;;
    *) echo "submit.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift 2
done
dir=${1:?usage: slurm/submit.sh [options] DIR}
[ -f "$tasks" ] || { echo "submit.sh: no tasks file $tasks" >&2; exit 2; }
case "$after" in afterok | afterany) ;; *) echo "submit.sh: --report-after afterok|afterany" >&2; exit 2 ;; esac
# shellcheck source=slurm/lib.sh
source "$home/slurm/lib.sh"
count=$(snakebot_task_count "$tasks")
[ "$count" -gt 0 ] || { echo "submit.sh: $tasks lists no runs" >&2; exit 2; }

mkdir -p "$dir/slurm-logs"
dir="$(cd "$dir" && pwd)"
cp "$tasks" "$dir/experiment.tasks"
case "$launcher" in
  srun) signal="TERM@180" ;;
  mpirun) signal="B:USR1@180" ;;
  *) echo "submit.sh: --launcher srun|mpirun" >&2; exit 2 ;;
esac
export SNAKEBOT_HOME="$home" SNAKEBOT_LAUNCHER="$launcher"
# shellcheck disable=SC2086  # --sbatch-args are words
array=$(sbatch --parsable $extra --array="0-$((count - 1))$parallel" --ntasks="$ntasks" --time="$time" \
  --signal="$signal" --chdir="$dir" --output="$dir/slurm-logs/experiment-%A_%a.out" \
  --export=ALL "$home/slurm/experiment-array.sbatch" "$dir/experiment.tasks" "$dir" "$seed")
array=${array%%;*}
# shellcheck disable=SC2086
report=$(sbatch --parsable $extra --dependency="$after:$array" --kill-on-invalid-dep=no --chdir="$dir" \
  --output="$dir/slurm-logs/report-%j.out" --export=ALL "$home/slurm/report.sbatch" "$dir")
report=${report%%;*}
echo "array $array ($count tasks, seed $seed) report $report"
echo "watch: squeue -j $array,$report; logs in $dir/slurm-logs/; report in $dir/report/"
