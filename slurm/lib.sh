#!/usr/bin/env bash
# Shared by the sbatch scripts of slurm/ (sourced from $SNAKEBOT_HOME/slurm/lib.sh): one snakebot
# run under Slurm with signal passing and requeue-to-resume. See docs/slurm.md.

# The snakebot binary: SNAKEBOT if set; else the build tree's (SNAKEBOT_HOME/build/app/snakebot)
# when SNAKEBOT_HOME is the repository, or the installed one (PREFIX/bin/snakebot) when
# SNAKEBOT_HOME is an install's PREFIX/share/snakebot.
snakebot_bin() {
  if [ -n "${SNAKEBOT:-}" ]; then
    echo "$SNAKEBOT"
  elif [ -x "$SNAKEBOT_HOME/build/app/snakebot" ] || [ ! -x "$SNAKEBOT_HOME/../../bin/snakebot" ]; then
    echo "$SNAKEBOT_HOME/build/app/snakebot"
  else
    echo "$(cd "$SNAKEBOT_HOME/../../bin" && pwd)/snakebot"
  fi
}

# --- one run ---------------------------------------------------------------------------------
# The status of a run folder as `snakebot status` reads it: new, running, stopped or finished
# ("" when the folder does not exist yet). An unreadable summary.json is reported on stderr and
# returns 2.
snakebot_run_status() {
  [ -e "$1" ] || return 0
  local bin line
  bin=$(snakebot_bin)
  line=$("$bin" status "$1") || return 2
  echo "${line%% *}"
}

# Passes a signal the batch shell got on to the run. Open MPI's mpirun does not forward TERM or
# INT: it ends the job itself (SIGTERM to every rank a second later, SIGKILL a second after that)
# and exits 1, and the run would not be requeued. It forwards USR1, which snakebot takes as the
# same stop: mpirun gets USR1 instead. The signal goes on first; what may be slow (squeue asks
# slurmctld) comes after, so that the run never waits for it. Without a run going (before it is
# started, after it ended) the signal is only recorded: the run is then not started.
_snakebot_forward() {
  local sig=$1 send=$1 first=""
  _snakebot_interrupted=1
  if [ -z "${_snakebot_signalled:-}" ]; then
    _snakebot_signalled=$sig
    first=1
  fi
  [ "${_snakebot_launcher:-}" = mpirun ] && [ "$sig" != USR1 ] && send=USR1
  if [ -n "${_snakebot_child:-}" ]; then
    kill -s "$send" "$_snakebot_child" 2>/dev/null || true
    echo "snakebot-slurm: $(date -u +%FT%TZ) batch shell got SIG$sig; passed SIG$send to the run (pid $_snakebot_child)"
  else
    echo "snakebot-slurm: $(date -u +%FT%TZ) batch shell got SIG$sig; no run is going"
  fi
  if [ -n "$first" ]; then _snakebot_left_at_signal=$(_snakebot_seconds_left); fi
}

# From now on TERM, USR1 and INT to this shell are recorded (the first in _snakebot_signalled)
# and passed on to the run once one is going (see _snakebot_forward), instead of killing the
# shell, which would leave the job unrequeued. The sbatch scripts call it right after sourcing
# lib.sh, so that a signal during their preparation is not lost; snakebot_slurm_run and
# snakebot_slurm_report call it too. Idempotent: a signal recorded already stays recorded.
snakebot_trap_signals() {
  [ -n "${_snakebot_trapping:-}" ] && return 0
  _snakebot_trapping=1
  _snakebot_signalled=""
  _snakebot_child=""
  trap '_snakebot_forward TERM' TERM
  trap '_snakebot_forward USR1' USR1
  trap '_snakebot_forward INT' INT
}

# --- launching ------------------------------------------------------------------------------
# The MPI library the snakebot binary was built against, from `snakebot version`: openmpi, cray
# (Cray MPICH), mpich (MPICH and the stacks derived from it: Intel MPI, MVAPICH) or unknown.
snakebot_mpi_flavour() {
  local bin line
  bin=$(snakebot_bin)
  line=$("$bin" version 2>/dev/null | sed -n 's/^MPI: //p')
  case "$line" in
    "Open MPI"*) echo openmpi ;;
    *[Cc][Rr][Aa][Yy]*) echo cray ;;
    *MPICH* | *"Intel(R) MPI"* | *MVAPICH*) echo mpich ;;
    *) echo unknown ;;
  esac
}

# The flavour of the `mpirun` on PATH (which may differ from the binary's when modules clash).
_snakebot_mpirun_flavour() {
  local v
  v=$(mpirun --version 2>&1 | head -n 5)
  case "$v" in
    *"Open MPI"* | *OpenRTE*) echo openmpi ;;
    *HYDRA* | *MPICH* | *"Intel(R) MPI"*) echo mpich ;;
    *) echo unknown ;;
  esac
}

# The PMI plugin for `srun --mpi=`: SNAKEBOT_SRUN_MPI if set; otherwise the first of those
# `srun --mpi=list` offers in the order the binary's MPI wants (Open MPI: pmix, then pmi2;
# MPICH-derived: pmi2, then pmix; Cray MPICH: cray_shasta, then pmi2; every Slurm lists
# cray_shasta, so it is only for Cray's MPI); with none of them, Slurm's default (empty: no --mpi
# option), with a warning.
snakebot_srun_mpi() {
  if [ -n "${SNAKEBOT_SRUN_MPI:-}" ]; then
    echo "$SNAKEBOT_SRUN_MPI"
    return 0
  fi
  local offered want
  offered=" $(srun --mpi=list 2>&1 | awk 'NF == 1 {printf "%s ", $1}') "
  case "$(snakebot_mpi_flavour)" in
    openmpi) want="pmix pmi2" ;;
    cray) want="cray_shasta pmi2" ;;
    mpich) want="pmi2 pmix" ;;
    *) want="pmix pmi2" ;;
  esac
  local p
  for p in $want; do
    if [[ $offered == *" $p "* ]]; then
      echo "$p"
      return 0
    fi
  done
  echo "snakebot-slurm: srun --mpi=list offers none of: $want (it says:$offered); using Slurm's default; set SNAKEBOT_SRUN_MPI to choose" >&2
  echo ""
}

# The number of MPI ranks for a job of N Slurm tasks (N = SLURM_NTASKS): the master shares a core
# with a worker (SNAKEBOT_MASTER=shared, the default): N + 1 ranks, one worker per allocated core,
# the master sleeping between replies; SNAKEBOT_MASTER=own: N ranks, the master on a core of its
# own (the layout before issue 16).
snakebot_ranks() {
  local n=${SLURM_NTASKS:-1}
  case "${SNAKEBOT_MASTER:-shared}" in
    shared) echo $((n + 1)) ;;
    own) echo "$n" ;;
    *) echo "snakebot-slurm: SNAKEBOT_MASTER must be shared or own, not '${SNAKEBOT_MASTER}'" >&2; return 2 ;;
  esac
}

# snakebot_launch_cmd LAUNCHER: fills the array _snakebot_cmd with the launcher's words (none for
# `none`), for snakebot_ranks ranks. Returns 2 on a bad launcher.
snakebot_launch_cmd() {
  local launcher=$1 ranks mpi
  _snakebot_cmd=()
  ranks=$(snakebot_ranks) || return 2
  # Open MPI refuses root without these; only set them as root (they mean nothing to MPICH).
  if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
  case "$launcher" in
    # srun: --signal=TERM@N reaches every rank directly. One rank more than tasks (the master)
    # needs --overcommit for the step; the allocation stays one core per task.
    srun)
      mpi=$(snakebot_srun_mpi)
      _snakebot_cmd=(srun ${mpi:+"--mpi=$mpi"} --ntasks="$ranks" --kill-on-bad-exit=1)
      if [ "$ranks" -gt "${SLURM_NTASKS:-1}" ]; then _snakebot_cmd+=(--overcommit); fi
      ;;
    # mpirun: --signal=B:USR1@N reaches this shell, which passes it on; mpirun forwards it to the
    # ranks (TERM and INT are passed as USR1: see _snakebot_forward). More ranks than slots:
    # Open MPI needs --oversubscribe; MPICH's Hydra allows it as it is.
    mpirun)
      _snakebot_cmd=(mpirun -np "$ranks")
      if [ "$ranks" -gt "${SLURM_NTASKS:-1}" ] && [ "$(_snakebot_mpirun_flavour)" = openmpi ]; then
        _snakebot_cmd+=(--oversubscribe)
      fi
      ;;
    none) ;;
    *) echo "snakebot-slurm: SNAKEBOT_LAUNCHER must be srun, mpirun or none, not '$launcher'" >&2; return 2 ;;
  esac
}

# --- one run under Slurm ------------------------------------------------------------------------
# snakebot_slurm_run RUN_DIR SNAKEBOT_ARGS...
# Runs `snakebot SNAKEBOT_ARGS` under the launcher (srun, mpirun or none), passes TERM/USR1/INT that
# reach the batch shell on to it, and when the run in RUN_DIR stopped at a signal (summary.json
# status "stopped") requeues this job, whose next start resumes it. A signal that came before the
# run started (snakebot_trap_signals) keeps it from starting, and the job is requeued unless the
# run is finished. Returns snakebot's exit code (0 for finished or stopped).
snakebot_slurm_run() {
  local out=$1
  shift
  snakebot_trap_signals
  local bin
  bin=$(snakebot_bin)
  local launcher=${SNAKEBOT_LAUNCHER:-srun}
  local status
  status=$(snakebot_run_status "$out")
  echo "snakebot-slurm: $(date -u +%FT%TZ) job ${SLURM_JOB_ID:-?} restart ${SLURM_RESTART_COUNT:-0} on $(hostname): $out (status '${status:-new}')"
  snakebot_launch_cmd "$launcher" || return 2
  local -a cmd=("${_snakebot_cmd[@]}" "$bin" "$@")
  if [ -n "$_snakebot_signalled" ]; then
    echo "snakebot-slurm: SIG$_snakebot_signalled came before the run started; not starting it"
    [ "$status" = finished ] && return 0
    _snakebot_requeue "stopped before the start" || return 1
    return 0
  fi
  echo "snakebot-slurm: ${cmd[*]}"
  local rc=0
  _snakebot_run_child "${cmd[@]}" || rc=$?
  status=$(snakebot_run_status "$out")
  echo "snakebot-slurm: $(date -u +%FT%TZ) run exited with $rc, status '${status:-none}'"
  if [ "$rc" -eq 0 ] && [ "$status" = stopped ]; then
    _snakebot_requeue "checkpoint written" || return 1
    return 0
  fi
  return "$rc"
}

# _snakebot_run_child CMD...: runs CMD in the background with TERM/USR1/INT of the batch shell
# passed on to it (bash runs a trap only once its foreground child is done: the child runs in the
# background and the shell waits, which a trapped signal interrupts; then it waits again for the
# child to finish its checkpoint). Returns CMD's exit code; _snakebot_signalled is the first
# signal the batch shell got ("" for none). The traps stay after it returns (the requeue comes
# next); _snakebot_child is "" again, so that no later signal goes to a pid used anew.
_snakebot_run_child() {
  snakebot_trap_signals
  _snakebot_launcher=${SNAKEBOT_LAUNCHER:-srun}
  local before=$_snakebot_signalled
  "$@" &
  _snakebot_child=$!
  # A signal between the caller's look at _snakebot_signalled and the line above found no run.
  if [ -z "$before" ] && [ -n "$_snakebot_signalled" ]; then _snakebot_forward "$_snakebot_signalled"; fi
  local rc=0 status reported=""
  while true; do
    _snakebot_interrupted=""
    wait "$_snakebot_child" 2>/dev/null && status=0 || status=$?
    # 127: the previous wait had the child's status already (a trap ran just after it).
    [ "$status" -eq 127 ] && [ -n "$reported" ] && break
    rc=$status reported=1
    # A trapped signal makes wait return 128 + its number at once, whether the child still runs
    # or ends meanwhile: wait again, for its own exit code (bash keeps that of a child that ended
    # until wait reports it; `kill -0` would lose it, and say 128 + N for a run that stopped).
    if [ -z "$_snakebot_interrupted" ] || [ "$rc" -le 128 ]; then break; fi
  done
  _snakebot_child=""
  return "$rc"
}

# _snakebot_requeue WHY: requeues this job (array task ARRAY_TASK), at most SNAKEBOT_MAX_RESTARTS
# (20) times; returns 1 when scontrol refuses.
_snakebot_requeue() {
  local restarts=${SLURM_RESTART_COUNT:-0} max=${SNAKEBOT_MAX_RESTARTS:-20}
  if [ "$restarts" -ge "$max" ]; then
    echo "snakebot-slurm: stopped after $restarts restarts (SNAKEBOT_MAX_RESTARTS=$max); resubmit to continue"
    return 0
  fi
  local id=${SLURM_JOB_ID:?}
  [ -n "${SLURM_ARRAY_JOB_ID:-}" ] && id="${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
  echo "snakebot-slurm: $1; requeueing job $id to resume"
  # The requeued job keeps its id (dependencies stay valid) and runs its script again, which
  # finds the checkpoint and resumes. Slurm ends this instance right after.
  scontrol requeue "$id" || {
    echo "snakebot-slurm: requeue refused; resume with: sbatch ... (same arguments)" >&2
    return 1
  }
  # Slurm's TERM ends this instance during the wait (the trap records it); the sleep goes with it.
  sleep 60 &
  local pause=$!
  wait "$pause" || true
  kill "$pause" 2>/dev/null || true
  return 0
}

# The seconds left before this job's time limit (squeue's %L), or "" when unknown.
_snakebot_seconds_left() {
  local left d=0 h=0 m=0 sec=0
  left=$(squeue -h -j "${SLURM_JOB_ID:-0}" -o %L 2>/dev/null | head -n1)
  case "$left" in
    *-*) d=${left%%-*}; left=${left#*-} ;;
  esac
  IFS=: read -r -a parts <<<"$left"
  case ${#parts[@]} in
    3) h=${parts[0]} m=${parts[1]} sec=${parts[2]} ;;
    2) m=${parts[0]} sec=${parts[1]} ;;
    1) sec=${parts[0]} ;;
  esac
  [[ "$d$h$m$sec" =~ ^[0-9]+$ ]] || return 0
  echo $((10#$d * 86400 + 10#$h * 3600 + 10#$m * 60 + 10#$sec))
}

# snakebot_slurm_report DIR REPORT_ARGS...
# `snakebot report DIR REPORT_ARGS` under the launcher (one process when the job has one task).
# The report keeps no checkpoint: on a signal (preemption, scancel -b) it is stopped and this job
# requeued, and its next start does the report again from the beginning; a signal that comes
# within SNAKEBOT_REPORT_MARGIN (600) s of the time limit is the limit itself, where a rerun would
# hit the same limit: then the job ends failed, saying to give the report more time or ranks. A
# signal before the report started keeps it from starting, with the same decision.
snakebot_slurm_report() {
  local dir=$1
  shift
  snakebot_trap_signals
  local bin
  bin=$(snakebot_bin)
  local launcher=${SNAKEBOT_LAUNCHER:-srun}
  [ "${SLURM_NTASKS:-1}" -gt 1 ] || launcher=none
  echo "snakebot-slurm: $(date -u +%FT%TZ) job ${SLURM_JOB_ID:-?} restart ${SLURM_RESTART_COUNT:-0} on $(hostname): report $dir"
  SNAKEBOT_LAUNCHER=$launcher snakebot_launch_cmd "$launcher" || return 2
  local -a cmd=("${_snakebot_cmd[@]}" "$bin" report "$dir" "$@")
  local rc=0 left
  if [ -n "$_snakebot_signalled" ]; then
    echo "snakebot-slurm: SIG$_snakebot_signalled came before the report started; not starting it"
    rc=1
  else
    echo "snakebot-slurm: ${cmd[*]}"
    SNAKEBOT_LAUNCHER=$launcher _snakebot_run_child "${cmd[@]}" || rc=$?
    echo "snakebot-slurm: $(date -u +%FT%TZ) report exited with $rc"
  fi
  if [ "$rc" -ne 0 ] && [ -n "$_snakebot_signalled" ]; then
    left=${_snakebot_left_at_signal:-}
    if [ -n "$left" ] && [ "$left" -le "${SNAKEBOT_REPORT_MARGIN:-600}" ]; then
      echo "snakebot-slurm: the report was stopped at its time limit (${left} s left at SIG$_snakebot_signalled) and keeps no checkpoint; submit it with more time (submit.sh --report-time, sbatch --time) or more ranks (--report-ntasks)" >&2
      return "$rc"
    fi
    _snakebot_requeue "report stopped by SIG$_snakebot_signalled" || return 1
    return 0
  fi
  return "$rc"
}
