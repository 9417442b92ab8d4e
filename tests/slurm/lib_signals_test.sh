#!/usr/bin/env bash
# slurm/lib.sh's signal passing without a cluster, under the mpirun launcher (3 tasks, 4 ranks, the
# smoke config with a stage 1 of 100000 generations, so that no run can end before its signal):
#  1. TERM, then INT, to the batch shell mid-run: Open MPI's mpirun ends a job with exit 1 on TERM
#     or INT, so the shell passes them as USR1 (which mpirun forwards); the run stops with exit 0
#     and summary.json "stopped" at its checkpoint, the condition of the requeue. After the TERM the
#     job requeues itself (scontrol is a stub here) and a second TERM (Slurm ending the instance)
#     finds the shell still trapping after the run: it exits 0. After the INT, SNAKEBOT_MAX_RESTARTS=0 stands in
#     for scontrol.
#  2. TERM while squeue (asked for the time left at the signal) answers only once the run is over:
#     the signal reaches the run first, and the run's exit code survives the trap (it used to be
#     128 + the signal's number when the run ended while the trap ran).
#  3. USR1 while slurm/evolve.sbatch prepares (its status check, held until the signal came): the
#     batch shell survives it, does not start the run and requeues the job.
# Every wait has a deadline that fails the test; every check of the target is made when it must
# hold (the run going when it is signalled, stopped afterwards, nothing of it left at the end).
# Usage: lib_signals_test.sh BUILD_DIR.
# shellcheck disable=SC2317  # functions called through until_within and the EXIT trap
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:?usage: $0 BUILD_DIR}" && pwd)"
SNAKEBOT_HOME="$(cd "$here/../.." && pwd)"
real_snakebot="$build/app/snakebot"
export SNAKEBOT_HOME SNAKEBOT="$real_snakebot"
export SNAKEBOT_LAUNCHER=mpirun SLURM_NTASKS=3 SLURM_JOB_ID=1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
scratch=$(mktemp -d "${TMPDIR:-/tmp}/snakebot-lib-signals.XXXXXX")
failed=0
fail() { echo "FAIL: $*"; failed=1; }
start=$SECONDS

# The stand-ins (first on PATH): scontrol records its arguments; squeue answers "1:00" (60 s
# left), after waiting, when LIBSIG_SQUEUE_AFTER_STOP is set, until the run in LIBSIG_RUN has
# stopped and none of its processes is left (at most 30 s; then it says so in LIBSIG_RUN.squeue).
stubs=$scratch/bin
mkdir -p "$stubs"
cat >"$stubs/scontrol" <<'STUB'
#!/bin/bash
echo "$*" >>"$LIBSIG_RUN.scontrol"
STUB
cat >"$stubs/squeue" <<STUB
#!/bin/bash
if [ -n "\${LIBSIG_SQUEUE_AFTER_STOP:-}" ]; then
  deadline=\$((SECONDS + 30))
  until [ "\$("$real_snakebot" status "\$LIBSIG_RUN" 2>/dev/null | cut -d' ' -f1)" = stopped ] &&
    ! pgrep -f -- "--out \$LIBSIG_RUN( |\$)" >/dev/null; do
    [ \$SECONDS -lt \$deadline ] || { echo "timed out waiting for the run to stop" >"\$LIBSIG_RUN.squeue"; break; }
    sleep 0.05
  done
fi
echo "1:00"
STUB
chmod +x "$stubs/scontrol" "$stubs/squeue"
export PATH="$stubs:$PATH"

# Processes of the run in folder $1 (mpirun and its ranks: their command line holds --out DIR).
run_pids() { pgrep -f -- "--out $1( |\$)"; }
# A process that exists and is not a zombie.
alive() {
  local state
  state=$(sed 's/.*) \([A-Z]\).*/\1/' "/proc/$1/stat" 2>/dev/null) || return 1
  [ -n "$state" ] && [ "$state" != Z ] && [ "$state" != X ]
}
# until_within LIMIT_S WHAT CMD...: polls CMD every 0.1 s; fails the test naming WHAT (and
# returns 1) when it has not succeeded within LIMIT_S seconds.
until_within() {
  local limit=$1 what=$2 deadline=$((SECONDS + $1))
  shift 2
  until "$@" >/dev/null 2>&1; do
    if [ $SECONDS -ge $deadline ]; then
      fail "$what: not within $limit s"
      return 1
    fi
    sleep 0.1
  done
}
rows_at_least() { [ -f "$1/stats.csv" ] && [ "$(($(wc -l <"$1/stats.csv") - 1))" -ge "$2" ]; }
status_of() { "$real_snakebot" status "$1" 2>/dev/null | cut -d' ' -f1; }
shell_gone() { ! alive "$shell"; }
run_gone() { ! run_pids "$1" >/dev/null; }

# Job control on: a non-interactive shell would start the batch shell with INT ignored (as every
# background command), and an ignored signal cannot be trapped; Slurm starts it without that.
# Each batch shell is also the leader of its own process group, which the cleanup ends.
set -m
shell=""
cleanup() {
  if [ -n "$shell" ] && alive "$shell"; then kill -KILL -- "-$shell" 2>/dev/null; fi
  local d pid
  for d in "$scratch"/run-*; do
    [ -d "$d" ] || continue
    for pid in $(run_pids "$d"); do kill -KILL "$pid" 2>/dev/null; done
  done
  rm -rf "$scratch"
}
trap cleanup EXIT

run_args=(evolve --config "$SNAKEBOT_HOME/configs/smoke.toml" --set run.stage1_generations=100000
  run.stage1_stop=generations)
# start_shell NAME [VAR=VALUE...]: the batch shell, a bash that sources lib.sh and runs one evolve
# under mpirun in $scratch/run-NAME (dir), with the given environment; its output in $dir.log.
start_shell() {
  dir=$scratch/run-$1
  shift
  # shellcheck disable=SC2016  # expanded by the batch shell
  env LIBSIG_RUN="$dir" "$@" bash -c 'source "$SNAKEBOT_HOME/slurm/lib.sh"
    run=$1
    shift
    snakebot_slurm_run "$run" "$@" --out "$run"' shell "$dir" "${run_args[@]}" >"$dir.log" 2>&1 &
  shell=$!
}
# signal_mid_run SIG: sends SIG to the batch shell once the run has recorded two generations,
# after checking that the shell and the run are alive and the run is going.
signal_mid_run() {
  until_within 120 "$dir: two generations recorded" rows_at_least "$dir" 2 || return 1
  alive "$shell" || { fail "$dir: the batch shell ended before the signal: $(tail -5 "$dir.log")"; return 1; }
  [ "$(status_of "$dir")" = running ] || { fail "$dir: status '$(status_of "$dir")' before the signal, not running"; return 1; }
  run_pids "$dir" >/dev/null || { fail "$dir: no process of the run before the signal"; return 1; }
  kill -s "$1" "$shell"
}
# finish_shell: waits (at most 60 s) for the batch shell; sets rc to its exit code.
finish_shell() {
  rc=-1
  until_within 60 "$dir: the batch shell's exit" shell_gone || return 1
  rc=0
  wait "$shell" || rc=$?
}
# expect_stopped SIG: the run was interrupted by SIG passed as USR1 and stopped cleanly.
expect_stopped() {
  local sig=$1
  grep -q "batch shell got SIG$sig; passed SIGUSR1 to the run" "$dir.log" ||
    fail "$dir: SIG$sig not passed as SIGUSR1: $(grep snakebot-slurm "$dir.log")"
  grep -q "run exited with 0, status 'stopped'" "$dir.log" ||
    fail "$dir: the run did not stop cleanly: $(grep snakebot-slurm "$dir.log")"
  grep -q "stopped by signal 10 at a safe point" "$dir/log.txt" 2>/dev/null ||
    fail "$dir: the run's log does not say it stopped at SIGUSR1: $(tail -3 "$dir/log.txt" 2>/dev/null)"
  [ "$(status_of "$dir")" = stopped ] || fail "$dir: status '$(status_of "$dir")', not stopped"
  [ -f "$dir/checkpoint.xml" ] || fail "$dir: no checkpoint.xml"
  until_within 30 "$dir: every process of the run gone" run_gone "$dir"
}

# 1. TERM then INT mid-run.
start_shell TERM
if signal_mid_run TERM; then
  # Slurm ends a requeued instance with TERM to each of its processes: the batch shell, which
  # waits for its pause (a sleep) after the requeue, and the pause.
  if until_within 60 "$dir: the requeue's pause" pgrep -P "$shell" -x sleep; then
    kill -s TERM "$shell" $(pgrep -P "$shell" -x sleep)
  fi
  finish_shell
  [ "$rc" -eq 0 ] || fail "SIGTERM: the batch shell returned $rc: $(tail -5 "$dir.log")"
  expect_stopped TERM
  [ "$(cat "$dir.scontrol" 2>/dev/null)" = "requeue 1" ] || fail "SIGTERM: scontrol got '$(cat "$dir.scontrol" 2>/dev/null)', not 'requeue 1'"
  [ "$(grep -c "batch shell got SIGTERM" "$dir.log")" -eq 2 ] ||
    fail "SIGTERM: the TERM after the requeue was not trapped: $(grep snakebot-slurm "$dir.log")"
  echo "SIGTERM to the batch shell, then after the requeue: exit $rc, $(status_of "$dir"), scontrol '$(cat "$dir.scontrol" 2>/dev/null)' ($((SECONDS - start)) s)"
fi

start_shell INT SNAKEBOT_MAX_RESTARTS=0
if signal_mid_run INT; then
  finish_shell
  [ "$rc" -eq 0 ] || fail "SIGINT: the batch shell returned $rc: $(tail -5 "$dir.log")"
  expect_stopped INT
  grep -q "stopped after 0 restarts" "$dir.log" || fail "SIGINT: no requeue decision"
  echo "SIGINT to the batch shell: exit $rc, $(status_of "$dir") ($((SECONDS - start)) s)"
fi

# 2. TERM while squeue answers only after the run is over.
start_shell slow-squeue SNAKEBOT_MAX_RESTARTS=0 LIBSIG_SQUEUE_AFTER_STOP=1
if signal_mid_run TERM; then
  finish_shell
  [ "$rc" -eq 0 ] || fail "slow squeue: the batch shell returned $rc: $(tail -5 "$dir.log")"
  [ ! -e "$dir.squeue" ] || fail "slow squeue: the run was not stopped before squeue answered: $(cat "$dir.squeue")"
  expect_stopped TERM
  grep -q "stopped after 0 restarts" "$dir.log" || fail "slow squeue: no requeue decision"
  echo "SIGTERM with a slow squeue: exit $rc, $(status_of "$dir") ($((SECONDS - start)) s)"
fi

# 3. USR1 while evolve.sbatch prepares: its first `snakebot status` of the (empty, new) run folder
# holds until the signal was sent; the stand-in snakebot records every call.
dir=$scratch/run-early
mkdir -p "$dir"
cat >"$stubs/snakebot" <<STUB
#!/bin/bash
echo "\$*" >>"$dir.calls"
if [ "\$1" = status ] && [ ! -e "$dir.prepared" ]; then
  touch "$dir.prepared"
  deadline=\$((SECONDS + 30))
  until [ -e "$dir.signalled" ] || [ \$SECONDS -ge \$deadline ]; do sleep 0.05; done
fi
exec "$real_snakebot" "\$@"
STUB
chmod +x "$stubs/snakebot"
env SNAKEBOT="$stubs/snakebot" SNAKEBOT_MAX_RESTARTS=0 bash "$SNAKEBOT_HOME/slurm/evolve.sbatch" \
  "${run_args[@]:1}" --out "$dir" >"$dir.log" 2>&1 &
shell=$!
if until_within 30 "evolve.sbatch's status check" test -e "$dir.prepared"; then
  kill -s USR1 "$shell"
  touch "$dir.signalled"
  finish_shell
  [ "$rc" -eq 0 ] || fail "early USR1: evolve.sbatch returned $rc: $(tail -5 "$dir.log")"
  grep -q "batch shell got SIGUSR1; no run is going" "$dir.log" || fail "early USR1: not trapped: $(cat "$dir.log")"
  grep -q "SIGUSR1 came before the run started; not starting it" "$dir.log" || fail "early USR1: no refusal to start: $(cat "$dir.log")"
  grep -q "stopped after 0 restarts" "$dir.log" || fail "early USR1: no requeue decision: $(cat "$dir.log")"
  ! grep -q "^evolve" "$dir.calls" || fail "early USR1: the run was started: $(cat "$dir.calls")"
  echo "SIGUSR1 before the run: exit $rc, snakebot called for: $(cut -d' ' -f1 "$dir.calls" | sort -u | tr '\n' ' ')($((SECONDS - start)) s)"
fi
exit "$failed"
