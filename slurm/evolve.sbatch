#!/bin/bash
# One evolution run on Slurm, checkpointed before the time limit and resumed automatically:
#   sbatch slurm/evolve.sbatch --config configs/gt.toml --out runs/gt-1 [--seed N] [--set k=v ...]
# (submit from the repository root, or export SNAKEBOT_HOME=/path/to/snakebot). The arguments are
# those of `snakebot evolve`; --out is required. If the run folder holds a checkpoint the script
# runs `snakebot evolve --resume DIR` instead; if it is finished it does nothing.
#
# Before the limit Slurm sends TERM to every rank (--signal=TERM@180: 180 s, because limits are
# checked only every ~30 s and the checkpoint needs time); snakebot writes its checkpoint and exits
# 0 with status "stopped"; the script then requeues the job, which resumes (same job id, log
# appended). Ranks are started by `srun --mpi=P` (P from `srun --mpi=list`: see slurm/lib.sh). For
# `mpirun` instead:
#   SNAKEBOT_LAUNCHER=mpirun sbatch --signal=B:USR1@180 slurm/evolve.sbatch ...
# Layout: one core per worker; the master is one more rank, sharing a core (it sleeps while it
# waits): --ntasks=3 runs 4 ranks, 1 master + 3 workers (SNAKEBOT_MASTER=own: 3 ranks). Memory:
# --mem-per-cpu=100M: measured peak RSS 23 MB (master) and 19 MB (worker) per rank (docs/slurm.md, "Memory").
# Environment: SNAKEBOT (binary, default $SNAKEBOT_HOME/build/app/snakebot), SNAKEBOT_LAUNCHER
# (srun | mpirun | none), SNAKEBOT_SRUN_MPI (srun's --mpi plugin), SNAKEBOT_MASTER (shared | own),
# SNAKEBOT_MAX_RESTARTS (default 20).
#SBATCH --job-name=snakebot-evolve
#SBATCH --ntasks=3
#SBATCH --cpus-per-task=1
#SBATCH --nodes=1
#SBATCH --mem-per-cpu=100M
#SBATCH --time=02:00:00
#SBATCH --signal=TERM@180
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=snakebot-evolve-%j.out
set -uo pipefail
export SNAKEBOT_HOME=${SNAKEBOT_HOME:-${SLURM_SUBMIT_DIR:-$PWD}}
# shellcheck source=slurm/lib.sh
source "$SNAKEBOT_HOME/slurm/lib.sh" || { echo "evolve.sbatch: no $SNAKEBOT_HOME/slurm/lib.sh; set SNAKEBOT_HOME" >&2; exit 2; }
# From here on a signal (preemption, the time limit) is passed to the run, not lost.
snakebot_trap_signals

out=""
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do
  case "${args[i]}" in
    --out) out=${args[i + 1]:-} ;;
    --out=*) out=${args[i]#--out=} ;;
    --resume) out=${args[i + 1]:-} ;;
    --resume=*) out=${args[i]#--resume=} ;;
  esac
done
[ -n "$out" ] || { echo "evolve.sbatch: give the run folder with --out DIR (or --resume DIR)" >&2; exit 2; }
if [ "$(snakebot_run_status "$out")" = finished ]; then
  echo "snakebot-slurm: $out is finished already; nothing to do"
  exit 0
fi
# A run folder with a checkpoint resumes (after a requeue, or a resubmission of the same command).
if [ -f "$out/checkpoint.xml" ]; then
  snakebot_slurm_run "$out" evolve --resume "$out"
else
  snakebot_slurm_run "$out" evolve "$@"
fi
