#!/usr/bin/env bash
# Shared by the sbatch scripts of slurm/ (sourced from $SNAKEBOT_HOME/slurm/lib.sh): the run seed
# of an experiment task, the task list, and one run under Slurm with checkpoint, signal and requeue
# handling. See the README's "Slurm" section.

# --- seeds -----------------------------------------------------------------------------------
# SplitMix64's finaliser in bash's 64-bit arithmetic (wrapping multiply; >> is arithmetic in
# bash, so every shift is masked to make it logical). Same as snakebot::mix64 (common/random.cpp).
_snakebot_mix64() {
  local x=$(($1 + 0x9e3779b97f4a7c15))
  x=$(((x ^ ((x >> 30) & 0x3ffffffff)) * 0xbf58476d1ce4e5b9))
  x=$(((x ^ ((x >> 27) & 0x1fffffffff)) * 0x94d049bb133111eb))
  echo $((x ^ ((x >> 31) & 0x1ffffffff)))
}

# The approaches' fixed codes in the seed derivation.
snakebot_approach_code() {
  case "$1" in
    canonical) echo 0 ;;
    seeding) echo 1 ;;
    gt) echo 2 ;;
    *) echo "snakebot: unknown approach '$1' (canonical, seeding, gt)" >&2; return 2 ;;
  esac
}

# snakebot_run_seed EXPERIMENT_SEED APPROACH RUN → the run's --seed, printed unsigned:
#   derive_seed(experiment_seed, stage 0, generation = approach code, index = run, Experiment)
# of common/random.hpp (canonical 0, seeding 1, gt 2; runs from 0).
snakebot_run_seed() {
  local code h
  code=$(snakebot_approach_code "$2") || return 2
  h=$(_snakebot_mix64 "$1")
  h=$(_snakebot_mix64 $((h ^ 7)))  # StreamPurpose::Experiment
  h=$(_snakebot_mix64 $((h ^ 0)))  # stage
  h=$(_snakebot_mix64 $((h ^ code)))
  h=$(_snakebot_mix64 $((h ^ $3)))
  printf '%u\n' "$h"
}

# --- task lists ------------------------------------------------------------------------------
# A task file lists the experiment, one approach a line:
#   APPROACH  CONFIG  RUNS  [extra evolve arguments ...]
# '#' starts a comment; CONFIG is relative to $SNAKEBOT_HOME unless absolute. Tasks are numbered
# from 0 in file order: the first approach's runs 0 .. RUNS−1, then the next approach's.

# snakebot_task_count FILE → the number of tasks.
snakebot_task_count() {
  awk '{sub(/#.*/, "")} NF >= 3 {n += $3} END {print n + 0}' "$1"
}

# snakebot_task FILE ID → "APPROACH CONFIG RUN EXTRA..." of task ID, or an error.
snakebot_task() {
  awk -v id="$2" '{sub(/#.*/, "")} NF >= 3 {
      if (id < n + $3) { extra = ""; for (i = 4; i <= NF; i++) extra = extra " " $i;
                          print $1, $2, id - n extra; found = 1; exit }
      n += $3 }
    END { if (!found) exit 1 }' "$1" || {
    echo "snakebot: task $2 is not in $1 ($(snakebot_task_count "$1") tasks)" >&2
    return 2
  }
}

# --- one run ---------------------------------------------------------------------------------
# summary.json's status of a run folder ("" if there is none).
snakebot_run_status() {
  [ -f "$1/summary.json" ] || return 0
  sed -n 's/.*"status"[[:space:]]*:[[:space:]]*"\([a-z]*\)".*/\1/p' "$1/summary.json" | head -n1
}

_snakebot_forward() {
  local sig=$1
  echo "snakebot-slurm: $(date -u +%FT%TZ) batch shell got SIG$sig; passing it to the run (pid ${_snakebot_child:-none})"
  if [ -n "${_snakebot_child:-}" ]; then kill -s "$sig" "$_snakebot_child" 2>/dev/null || true; fi
}

# snakebot_slurm_run OUT_DIR EVOLVE_ARGS...
# Runs `snakebot evolve EVOLVE_ARGS` (or `snakebot evolve --resume OUT_DIR` when OUT_DIR holds a
# checkpoint) under the launcher, passes TERM/USR1 that reach the batch shell on to it, and when
# the run stopped at a signal (summary status "stopped") requeues this job so that it resumes.
# Returns the run's exit code (0 for finished, stopped or skipped).
snakebot_slurm_run() {
  local out=$1
  shift
  local bin=${SNAKEBOT:-$SNAKEBOT_HOME/build/app/snakebot}
  local launcher=${SNAKEBOT_LAUNCHER:-srun}
  local status
  status=$(snakebot_run_status "$out")
  echo "snakebot-slurm: $(date -u +%FT%TZ) job ${SLURM_JOB_ID:-?} restart ${SLURM_RESTART_COUNT:-0} on $(hostname): $out (status '${status:-new}')"
  if [ "$status" = finished ]; then
    echo "snakebot-slurm: $out is finished already; nothing to do"
    return 0
  fi
  local -a cmd
  if [ -f "$out/checkpoint.xml" ]; then
    cmd=("$bin" evolve --resume "$out")
  else
    cmd=("$bin" evolve "$@")
  fi
  # Open MPI refuses root without these; harmless otherwise.
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  case "$launcher" in
    # srun: --signal=TERM@N reaches every rank directly (PMIx: Debian's Open MPI has no PMI2).
    srun) cmd=(srun --mpi=pmix --kill-on-bad-exit=1 "${cmd[@]}") ;;
    # mpirun: --signal=B:USR1@N reaches this shell, which passes it on; mpirun forwards it to the ranks.
    mpirun) cmd=(mpirun -np "${SLURM_NTASKS:-1}" "${cmd[@]}") ;;
    none) ;;
    *) echo "snakebot-slurm: SNAKEBOT_LAUNCHER must be srun, mpirun or none, not '$launcher'" >&2; return 2 ;;
  esac
  echo "snakebot-slurm: ${cmd[*]}"
  # bash runs a trap only once its foreground child is done: run the child in the background and
  # wait, which a trapped signal interrupts; then wait again for the child to finish its checkpoint.
  _snakebot_child=""
  trap '_snakebot_forward TERM' TERM
  trap '_snakebot_forward USR1' USR1
  trap '_snakebot_forward INT' INT
  "${cmd[@]}" &
  _snakebot_child=$!
  local rc=0
  while true; do
    wait "$_snakebot_child" && rc=0 || rc=$?
    # wait returns > 128 when a trapped signal interrupted it; the child may still be running.
    kill -0 "$_snakebot_child" 2>/dev/null || break
  done
  trap - TERM USR1 INT
  status=$(snakebot_run_status "$out")
  echo "snakebot-slurm: $(date -u +%FT%TZ) run exited with $rc, status '${status:-none}'"
  if [ "$rc" -eq 0 ] && [ "$status" = stopped ]; then
    local restarts=${SLURM_RESTART_COUNT:-0} max=${SNAKEBOT_MAX_RESTARTS:-20}
    if [ "$restarts" -ge "$max" ]; then
      echo "snakebot-slurm: stopped after $restarts restarts (SNAKEBOT_MAX_RESTARTS=$max); resubmit to continue"
      return 0
    fi
    local id=${SLURM_JOB_ID:?}
    [ -n "${SLURM_ARRAY_JOB_ID:-}" ] && id="${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
    echo "snakebot-slurm: checkpoint written; requeueing job $id to resume"
    # The requeued job keeps its id (dependencies stay valid) and runs this script again, which
    # finds the checkpoint and resumes. Slurm ends this instance right after.
    scontrol requeue "$id" || {
      echo "snakebot-slurm: requeue refused; resume with: sbatch ... (same arguments)" >&2
      return 1
    }
    sleep 60 &
    wait $! || true
    return 0
  fi
  return "$rc"
}
