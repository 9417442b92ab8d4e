#!/usr/bin/env bash
# Submits a whole experiment to Slurm: the array job (one task per approach and run) and the
# report job that depends on it.
#   slurm/submit.sh [options] EXPERIMENT.toml DIR [--set key=value ...]
#     --ntasks K         MPI ranks per run (default 4: 1 master + 3 workers)
#     --time T           time limit per array task (default 02:00:00; runs resume past it)
#     --launcher L       srun (default) or mpirun
#     --max-parallel P   at most P array tasks at once (default: no limit)
#     --report-after D   afterok (default: the report waits for every task to succeed) or afterany
#     --report-args "…"  options for `snakebot report` (e.g. "--robustness 10")
#     --report-ntasks K  ranks of the report job (default 1; K-1 of them run the robustness trials)
#     --sbatch-args "…"  more sbatch options for both jobs (e.g. "--partition=long --account=x")
# Prints the two job ids. Submitting again with the same DIR finishes what was interrupted.
set -euo pipefail
home="$(cd "$(dirname "$0")/.." && pwd)"
ntasks=4 time=02:00:00 launcher=srun parallel="" after=afterok extra="" report_args="" report_ntasks=1
while [ $# -gt 0 ]; do
  case "$1" in
    --ntasks) ntasks=$2 ;;
    --time) time=$2 ;;
    --launcher) launcher=$2 ;;
    --max-parallel) parallel="%$2" ;;
    --report-after) after=$2 ;;
    --report-args) report_args=$2 ;;
    --report-ntasks) report_ntasks=$2 ;;
    --sbatch-args) extra=$2 ;;
    --*) echo "submit.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
  shift 2
done
usage="usage: slurm/submit.sh [options] EXPERIMENT.toml DIR [--set key=value ...]"
config=${1:?$usage}
dir=${2:?$usage}
shift 2
case "$after" in afterok | afterany) ;; *) echo "submit.sh: --report-after afterok|afterany" >&2; exit 2 ;; esac
case "$report_ntasks" in '' | *[!0-9]* | 0) echo "submit.sh: --report-ntasks takes a positive integer, not '$report_ntasks'" >&2; exit 2 ;; esac
case "$launcher" in
  srun) signal="TERM@180" ;;
  mpirun) signal="B:USR1@180" ;;
  *) echo "submit.sh: --launcher srun|mpirun" >&2; exit 2 ;;
esac
bin=${SNAKEBOT:-$home/build/app/snakebot}
[ -x "$bin" ] || { echo "submit.sh: $bin is not built (cmake --build build), or set SNAKEBOT" >&2; exit 2; }
config="$(cd "$(dirname "$config")" && pwd)/$(basename "$config")"
mkdir -p "$dir/slurm-logs"
dir="$(cd "$dir" && pwd)"
# The experiment checks the design (bad input fails here, before anything is queued).
count=$("$bin" experiment --config "$config" --out "$dir" --list-tasks "$@" | wc -l)
[ "$count" -gt 0 ] || { echo "submit.sh: $config lists no runs" >&2; exit 2; }

export SNAKEBOT_HOME="$home" SNAKEBOT_LAUNCHER="$launcher" SNAKEBOT="$bin"
# shellcheck disable=SC2086  # --sbatch-args are words
array=$(sbatch --parsable $extra --array="0-$((count - 1))$parallel" --ntasks="$ntasks" --time="$time" \
  --signal="$signal" --chdir="$dir" --output="$dir/slurm-logs/experiment-%A_%a.out" \
  --export=ALL "$home/slurm/experiment-array.sbatch" "$config" "$dir" "$@")
array=${array%%;*}
# shellcheck disable=SC2086  # --sbatch-args and --report-args are words
report=$(sbatch --parsable $extra --dependency="$after:$array" --kill-on-invalid-dep=no --chdir="$dir" \
  --ntasks="$report_ntasks" \
  --output="$dir/slurm-logs/report-%j.out" --export=ALL "$home/slurm/report.sbatch" "$dir" $report_args)
report=${report%%;*}
echo "array $array ($count tasks) report $report"
echo "watch: squeue -j $array,$report; logs in $dir/slurm-logs/; report in $dir/report/"
