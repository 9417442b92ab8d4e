#!/usr/bin/env bash
# The sbatch scripts of slurm/ with the real snakebot on a real single-node Slurm cluster (started
# here, stopped at the end):
#  A. evolve.sbatch (2 ranks under srun) on configs/smoke.toml, preempted with `scancel -s TERM`
#     (what --signal=TERM@N does before a limit): the run checkpoints, the job requeues itself,
#     resumes from the checkpoint and ends with the stats.csv (wall time aside) and best.xml of an
#     uninterrupted run; its log (--open-mode=append) holds both starts.
#  B. the same with SNAKEBOT_LAUNCHER=mpirun and `scancel -b -s USR1` (--signal=B:USR1@N).
#  C. slurm/submit.sh on configs/smoke-experiment.toml: the array job (3 approaches x 2 runs) and the
#     report job (afterok); every run finished with the seed `--list-tasks` gives, and the report
#     exists with Figure 5; --sbatch-args with a quoted value reaches sbatch as one word.
#  D. submit.sh's bad input: a missing value, an unknown option, a bad design: exit 2 with a message,
#     no folder made.
#  E. report.sbatch preempted (`scancel -b -s USR1`): it requeues itself and its rerun writes the report.
#  F. The layout of issue 16: the master sharing its worker's core (SNAKEBOT_MASTER=shared, 1 task,
#     2 ranks) against a core of its own (own, 2 tasks, 2 ranks): allocated core-seconds per
#     simulated trial at most 0.75 of the old layout's, with the same worker count and the
#     master's CPU under 10% of its wall time.
# Usage: sbatch_scripts_test.sh BUILD_DIR. Exit 77 (CTest skip) only where Slurm cannot be installed.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="$(cd "${1:?usage: $0 BUILD_DIR}" && pwd)"
# shellcheck source=tests/slurm/slurm_cluster.sh
source "$here/slurm_cluster.sh"
# shellcheck source=slurm/lib.sh
source "$root/slurm/lib.sh"
start=$SECONDS

slurm_cluster_install || exit $?
slurm_test_scratch snakebot-sbatch-test
slurm_cluster_start "$scratch/cluster" || { failed=1; exit 1; }
cd "$scratch"
export SNAKEBOT="$build/app/snakebot" SNAKEBOT_HOME="$root"
[ -x "$SNAKEBOT" ] || { fail "$SNAKEBOT is not built"; exit 1; }
run_config="$root/configs/smoke.toml"
# Long enough (3 + 60 generations, about 6 s on an idle core) to be preempted in the middle.
run_args=(--set run.stage2_generations=60)

# stats.csv without its wall_seconds column: what must be identical between two runs.
stats_without_time() {
  awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "wall_seconds") skip = i}
    {line = ""; for (i = 1; i <= NF; i++) if (i != skip) line = line (line == "" ? "" : ",") $i; print line}' "$1"
}

rows() { [ -f "$1/stats.csv" ] && echo $(($(wc -l <"$1/stats.csv") - 1)) || echo 0; }

# The snakebot process whose command line holds PATTERN (an extended regex) and, with RANK, whose
# MPI rank is RANK (PMIX_RANK, OMPI_COMM_WORLD_RANK or SLURM_PROCID of its environment, the first
# set); mpirun and srun, whose command lines hold it too, are not snakebot.
snakebot_pid() {
  local pattern=$1 rank=${2:-} pid exe r
  for pid in $(pgrep -f -- "$pattern"); do
    exe=$(tr '\0' '\n' <"/proc/$pid/cmdline" 2>/dev/null | head -n1)
    [ "${exe##*/}" = snakebot ] || continue
    if [ -n "$rank" ]; then
      r=$(tr '\0' '\n' <"/proc/$pid/environ" 2>/dev/null |
        awk -F= '$1 == "PMIX_RANK" {p = $2} $1 == "OMPI_COMM_WORLD_RANK" {o = $2} $1 == "SLURM_PROCID" {s = $2}
          END {print (p != "" ? p : (o != "" ? o : s))}')
      [ "$r" = "$rank" ] || continue
    fi
    echo "$pid"
    return 0
  done
  return 1
}
# Whether process PID is stopped (SIGSTOP), and whether signal SIG is pending for it.
stopped() { [ "$(sed 's/.*) \([A-Z]\).*/\1/' "/proc/$1/stat" 2>/dev/null)" = T ]; }
pending() {
  local mask field
  for field in ShdPnd SigPnd; do
    mask=$(awk -v f="$field:" '$1 == f {print $2}' "/proc/$1/status" 2>/dev/null)
    [ -n "$mask" ] && (((16#$mask >> ($2 - 1)) & 1)) && return 0
  done
  return 1
}
# Whether signal SIG has reached the frozen process PID: pending for it, or Slurm continued it
# (as it does with a signal that ends a job).
reached() { pending "$1" "$2" || ! stopped "$1"; }
# frozen_signal PID SIG WHAT CMD...: freezes process PID (SIGSTOP), so that it cannot end before
# its signal; runs CMD (which checks the target, then signals the job); waits until SIG has
# reached PID, then lets it go on (SIGCONT). So the signal certainly comes mid-run. Fails naming
# WHAT (returns 1) when a step does not happen.
frozen_signal() {
  local pid=$1 sig=$2 what=$3 rc=0
  shift 3
  kill -STOP "$pid" || { fail "$what: process $pid is gone before the signal"; return 1; }
  _slurm_until 10 stopped "$pid" || { fail "$what: process $pid did not stop"; kill -CONT "$pid"; return 1; }
  "$@" || rc=1
  if [ "$rc" -eq 0 ] && ! _slurm_until 30 reached "$pid" "$sig"; then
    fail "$what: signal $sig did not reach process $pid within 30 s"
    rc=1
  fi
  local how="continued by Slurm"
  pending "$pid" "$sig" && how="pending"
  kill -CONT "$pid" 2>/dev/null
  [ "$rc" -ne 0 ] || echo "$what: process $pid frozen until signal $sig reached it ($how)"
  return "$rc"
}
# mid_run_then DIR CMD...: CMD, if the run in DIR is going with at least two generations left.
mid_run_then() {
  local dir=$1
  shift
  [ "$(snakebot_run_status "$dir")" = running ] && [ "$(rows "$dir")" -lt $(($(rows ref) - 1)) ] && "$@"
}
later_than() { [ "$(date +%s)" -gt "$1" ]; }
# Waits until the wall clock's second is later than now's.
next_second() {
  local now
  now=$(date +%s)
  _slurm_until 5 later_than "$now"
}

# The uninterrupted reference, without Slurm.
"$SNAKEBOT" evolve --config "$run_config" --out ref --seed 7 "${run_args[@]}" >/dev/null || fail "reference run failed"

preempt_and_resume() {
  local name=$1 launcher=$2
  shift 2
  local log="$scratch/$name.out" id state
  # One task: 2 ranks, the master sharing the worker's core (srun --overcommit / mpirun --oversubscribe).
  id=$(SNAKEBOT_LAUNCHER=$launcher sbatch --parsable --ntasks=1 --output="$log" "$@" \
    "$root/slurm/evolve.sbatch" --config "$run_config" --out "$scratch/$name" --seed 7 "${run_args[@]}")
  # The master (rank 0) is looked up as soon as it starts, so that from generation 3 on only the
  # freeze is left to do: a lookup after generation 3 raced the run's end on a loaded machine.
  local master sig=10 signal_cmd=(scancel -b -s USR1 "$id")
  if [ "$launcher" = srun ]; then sig=15 signal_cmd=(scancel -s TERM "$id"); fi
  if ! _slurm_until 30 snakebot_pid "--out $scratch/$name( |\$)" 0; then
    fail "$name: no master process of the run found within 30 s (status '$(snakebot_run_status "$scratch/$name")')"
    scancel "$id"
    return
  fi
  master=$(snakebot_pid "--out $scratch/$name( |\$)" 0)
  if ! _slurm_until 30 bash -c "[ \$(( \$(wc -l < $scratch/$name/stats.csv 2>/dev/null || echo 0) )) -ge 4 ]"; then
    fail "$name: the run did not reach generation 3 within 30 s (status '$(snakebot_run_status "$scratch/$name")')"
    scancel "$id"
    return
  fi
  # Frozen from generation 3 until the signal has reached it, the run cannot end first. It must
  # still be running then, with generations left.
  if ! frozen_signal "$master" "$sig" "$name" mid_run_then "$scratch/$name" "${signal_cmd[@]}"; then
    fail "$name: the run was not going with generations left when frozen (status '$(snakebot_run_status "$scratch/$name")', $(rows "$scratch/$name") of $(rows ref) generations), or the signal failed"
    scancel "$id"
    return
  fi
  # The job requeues itself: it comes back PENDING with Restarts=1; Slurm would hold it ~120 s.
  if ! _slurm_until 30 bash -c "[ \"\$(scontrol show job $id | grep -o 'Restarts=[0-9]*')\" = Restarts=1 ] && scontrol show job $id | grep -q 'JobState=PENDING'"; then
    fail "$name: job $id did not requeue itself ($(slurm_job_field "$id" JobState)); log: $(cat "$log")"
    scancel "$id"
    return
  fi
  local stopped_at
  stopped_at=$(rows "$scratch/$name")
  # Slurm would hold the requeued job ~120 s. Starting it at once within the same second as the
  # requeue fails ("Job credential revoked": slurmd compares credential times in whole seconds),
  # so the shortcut waits for the next second.
  next_second
  scontrol update JobId="$id" StartTime=now
  state=$(slurm_wait_job "$id" 40) || fail "$name: job $id still $state 40 s after the requeue"
  [ "$state" = COMPLETED ] || fail "$name: job $id ended $state; slurmctld: $(grep "JobId=$id\b" "$scratch/cluster/log/slurmctld.log")"
  [ "$(snakebot_run_status "$scratch/$name")" = finished ] || fail "$name: status $(snakebot_run_status "$scratch/$name")"
  if [ "$stopped_at" -ge "$(rows ref)" ]; then
    fail "$name: the run was not stopped before its end (stopped at $stopped_at of $(rows ref) generations)"
  fi
  diff <(stats_without_time ref/stats.csv) <(stats_without_time "$name/stats.csv") >/dev/null ||
    fail "$name: stats.csv differs from the uninterrupted run: $(diff <(stats_without_time ref/stats.csv) <(stats_without_time "$name/stats.csv"))"
  cmp -s ref/best.xml "$name/best.xml" || fail "$name: best.xml differs from the uninterrupted run"
  [ "$(grep -c 'restart' "$log")" -ge 2 ] || fail "$name: the log does not hold both starts: $(cat "$log")"
  grep -q "evolve --resume $scratch/$name" "$log" || fail "$name: the second start did not resume: $(cat "$log")"
  grep -q '"ranks": 2,' "$name/summary.json" || fail "$name: not 2 ranks on 1 task: $(grep ranks "$name/summary.json")"
  echo "$name: stopped after $stopped_at generations, requeued, resumed, identical to the uninterrupted run ($((SECONDS - start)) s)"
}

# A. srun pattern (the scripts' --signal=TERM@N reaches the ranks; scancel -s TERM does the same now).
preempt_and_resume run-srun srun
# B. mpirun pattern (--signal=B:USR1@N reaches the batch shell, which passes it to mpirun).
preempt_and_resume run-mpirun mpirun --signal=B:USR1@60

# C. The whole set through submit.sh: the smoke experiment (3 approaches x 2 runs), then the report.
experiment="$root/configs/smoke-experiment.toml"
submitted=$("$root/slurm/submit.sh" --ntasks 1 --time 00:05:00 --report-args "--robustness '2'" --report-ntasks 1 \
  --sbatch-args "--comment='two words' --job-name=snakebot-smoke" "$experiment" exp) ||
  fail "submit.sh failed"
echo "$submitted"
array=$(echo "$submitted" | sed -n 's/^array \([0-9]*\) .*/\1/p')
report=$(echo "$submitted" | sed -n 's/.* report \([0-9]*\)$/\1/p')
if [ -n "$report" ]; then
  state=$(slurm_wait_job "$report" 120) || fail "report job $report still $state after 120 s"
  [ "$state" = COMPLETED ] || fail "report job ended $state: $(cat exp/slurm-logs/*.out 2>/dev/null)"
  total=0
  while read -r _ _ _ seed dir; do
    total=$((total + 1))
    [ "$(snakebot_run_status "$dir")" = finished ] || fail "$dir: status '$(snakebot_run_status "$dir")'"
    grep -q "\"seed\": $seed," "$dir/summary.json" 2>/dev/null || fail "$dir: seed is not $seed: $(cat "$dir/summary.json" 2>/dev/null)"
  done < <("$SNAKEBOT" experiment --config "$experiment" --out "$scratch/exp" --list-tasks)
  [ "$total" -eq 6 ] || fail "the smoke experiment has $total tasks, not 6"
  [ -s exp/report/fig5.png ] || fail "no exp/report/fig5.png"
  scontrol show job "$report" | grep -q "Comment=two words" || fail "--sbatch-args: no Comment='two words' on job $report: $(scontrol show job "$report" | grep -i comment)"
  grep -q "All $total runs finished." exp/report/report.md 2>/dev/null || fail "exp/report/report.md missing or partial"
  echo "submit.sh: array $array and report $report COMPLETED, $total runs finished, report written ($((SECONDS - start)) s)"
else
  fail "submit.sh printed no job ids"
fi

# D. Bad input to submit.sh: exit 2, a message, nothing made.
bad_input() {
  local want=$1 rc=0 msg
  shift
  msg=$("$root/slurm/submit.sh" "$@" 2>&1) || rc=$?
  [ "$rc" -eq 2 ] || fail "submit.sh $*: exit $rc, not 2"
  [[ $msg == *"$want"* ]] || fail "submit.sh $*: the message does not say '$want': $msg"
  [ ! -e "$scratch/never" ] || fail "submit.sh $*: made $scratch/never"
}
bad_input "--report-time needs a value" --ntasks 1 --report-time
bad_input "--time needs a value" --time
bad_input "unknown option --ntask" --ntask 2 "$experiment" never
bad_input "--max-parallel takes a positive integer" --max-parallel x "$experiment" never
bad_input "unmatched" --sbatch-args "--comment='a" "$experiment" never
printf '[experiment]\nruns = 2\n' >"$scratch/bad.toml"
bad_input "bad.toml" "$scratch/bad.toml" never
echo "submit.sh: bad input exits 2 with a message and makes no folder ($((SECONDS - start)) s)"

# E. report.sbatch preempted by USR1 to its batch shell: it requeues itself and the rerun finishes.
rlog="$scratch/report-requeue.out"
rid=$(sbatch --parsable --output="$rlog" "$root/slurm/report.sbatch" "$scratch/exp" --robustness 40)
# The report process is frozen from its start until the USR1 passed on by the batch shell has
# reached it: it cannot finish first.
report_pid=""
if _slurm_until 30 snakebot_pid "report $scratch/exp --robustness 40" &&
  report_pid=$(snakebot_pid "report $scratch/exp --robustness 40") &&
  frozen_signal "$report_pid" 10 "report" scancel -b -s USR1 "$rid"; then
  if _slurm_until 30 bash -c "scontrol show job $rid | grep -q 'Restarts=1' && scontrol show job $rid | grep -q 'JobState=PENDING'"; then
    next_second
    scontrol update JobId="$rid" StartTime=now
    state=$(slurm_wait_job "$rid" 120) || fail "report job $rid still $state 120 s after its requeue"
    [ "$state" = COMPLETED ] || fail "report job $rid ended $state after its requeue: $(cat "$rlog")"
    grep -q "report stopped by SIGUSR1; requeueing job $rid" "$rlog" || fail "report: no requeue line: $(cat "$rlog")"
    [ "$(grep -c 'restart' "$rlog")" -ge 2 ] || fail "report: the log does not hold both starts"
    echo "report.sbatch: preempted, requeued, rerun $state ($((SECONDS - start)) s)"
  else
    fail "report job $rid did not requeue itself: $(slurm_job_field "$rid" JobState); $(cat "$rlog")"
    scancel "$rid"
  fi
else
  fail "report job $rid: its report was not frozen and signalled (pid '${report_pid}'): $(cat "$rlog" 2>/dev/null)"
  scancel "$rid"
fi

# F. Core-seconds per simulated trial: shared master (1 task) against its own core (2 tasks).
layout() {
  local name=$1 master=$2 ntasks=$3 id
  id=$(SNAKEBOT_MASTER=$master sbatch --parsable --ntasks="$ntasks" --output="$scratch/$name.out" \
    "$root/slurm/evolve.sbatch" --config "$run_config" --out "$scratch/$name" --seed 11 \
    --set run.stage2_generations=40)
  state=$(slurm_wait_job "$id" 200) || fail "$name: job $id still $state after 200 s"
  if [ "$state" != COMPLETED ] || [ ! -f "$scratch/$name/summary.json" ]; then
    echo "FAIL: $name: job $id ended $state: $(cat "$scratch/$name.out")" >&2
    return 1
  fi
  python3 - "$scratch/$name/summary.json" "$ntasks" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
cores = int(sys.argv[2])
print(f"{s['ranks']} {cores} {s['simulations']} {s['wall_seconds']:.3f} {s['master_cpu_seconds']:.3f} "
      f"{cores * s['wall_seconds'] / s['simulations']:.5f}")
PY
}
own_ranks="" sh_ranks=""
if own=$(layout layout-own own 2) && shared=$(layout layout-shared shared 1); then
  read -r own_ranks own_cores own_sims own_wall own_cpu own_cost <<<"$own"
  read -r sh_ranks sh_cores sh_sims sh_wall sh_cpu sh_cost <<<"$shared"
  echo "layout own:    $own_ranks ranks on $own_cores cores, $own_sims trials in $own_wall s, master CPU $own_cpu s, $own_cost core-s/trial"
  echo "layout shared: $sh_ranks ranks on $sh_cores cores, $sh_sims trials in $sh_wall s, master CPU $sh_cpu s, $sh_cost core-s/trial"
  [ "$own_sims" = "$sh_sims" ] || fail "layouts: the same run simulated $own_sims and $sh_sims trials"
  python3 -c "print(f'throughput, shared/own: {$own_wall / $sh_wall:.3f} (trials per second, same trials)')"
else
  fail "a layout job failed"
fi
if [ -n "$sh_ranks" ] && [ -n "$own_ranks" ]; then
  { [ "$own_ranks" = 2 ] && [ "$sh_ranks" = 2 ]; } || fail "layouts: ranks $own_ranks and $sh_ranks, not 2 and 2"
  python3 -c "import sys; r = $sh_cost / $own_cost; print(f'core-seconds per trial, shared/own: {r:.3f}'); sys.exit(r > 0.75)" ||
    fail "the shared layout costs more than 0.75 of the old one per trial"
  python3 -c "import sys; f = $sh_cpu / $sh_wall; print(f'master CPU / wall (shared): {f:.3f}'); sys.exit(f > 0.10)" ||
    fail "the master is not sleeping: CPU $sh_cpu s in $sh_wall s"
fi

echo "sbatch scripts test: $([ $failed -eq 0 ] && echo passed || echo FAILED) in $((SECONDS - start)) s"
