#!/usr/bin/env bash
# On a real single-node Slurm cluster (started here, stopped at the end):
#  1. an sbatch job runs the MPI round-trip test under `srun --mpi=pmix -n 2` and ends COMPLETED;
#  2. the signal patterns the sbatch scripts of slurm/ rely on: a 2-rank step whose ranks trap
#     TERM/USR1 and write a marker; `scancel -s TERM` with srun (what --signal=TERM@N does) and
#     `scancel -b -s USR1` with `exec mpirun` (what --signal=B:USR1@N does) reach every rank, and
#     the job still ends COMPLETED.
# Usage: run_mpi_job_test.sh BUILD_DIR. Exit 77 (CTest skip) only where Slurm cannot be installed.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:?usage: $0 BUILD_DIR}" && pwd)"
# shellcheck source=tests/slurm/slurm_cluster.sh
source "$here/slurm_cluster.sh"
start=$SECONDS

slurm_cluster_install || exit $?
slurm_test_scratch snakebot-slurm-test
slurm_cluster_start "$scratch/cluster" || { failed=1; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$scratch"

# 1. The MPI round trip under srun --mpi=pmix.
binary="$build/tests/mpi_roundtrip_test"
[ -x "$binary" ] || { echo "FAIL: $binary is not built"; failed=1; exit 1; }
cat >mpi.sbatch <<JOB
#!/bin/bash
#SBATCH --ntasks=2
#SBATCH --output=$scratch/mpi.out
srun --mpi=pmix -n 2 $binary
JOB
id=$(sbatch --parsable mpi.sbatch)
state=$(slurm_wait_job "$id" 30) || fail "MPI job $id still $state after 30 s"
[ "$state" = COMPLETED ] || fail "MPI job $id ended $state"
[ "$(slurm_job_field "$id" ExitCode)" = "0:0" ] || fail "MPI job exit code $(slurm_job_field "$id" ExitCode)"
grep -q "PASSED" mpi.out || fail "no PASSED in the MPI job's output: $(cat mpi.out)"
echo "MPI round trip under srun --mpi=pmix: $state ($((SECONDS - start)) s)"

# 2. The signal patterns, with a program that traps TERM/USR1 and writes a marker per rank.
cat >trap.sh <<'PROG'
#!/bin/bash
rank=${OMPI_COMM_WORLD_RANK:-${SLURM_PROCID:-0}}
trap 'echo TERM > "$MARKERS/signal.$rank"; exit 0' TERM
trap 'echo USR1 > "$MARKERS/signal.$rank"; exit 0' USR1
echo started > "$MARKERS/started.$rank"
while true; do sleep 0.1; done
PROG
chmod +x trap.sh
cat >srun.sbatch <<JOB
#!/bin/bash
#SBATCH --ntasks=2
#SBATCH --signal=TERM@60
#SBATCH --output=$scratch/srun.out
trap 'echo "batch shell: TERM"' TERM
srun --mpi=pmix -n 2 $scratch/trap.sh &
wait \$!
JOB
cat >mpirun.sbatch <<JOB
#!/bin/bash
#SBATCH --ntasks=2
#SBATCH --signal=B:USR1@60
#SBATCH --output=$scratch/mpirun.out
exec mpirun -np 2 $scratch/trap.sh
JOB
for pattern in srun mpirun; do
  export MARKERS="$scratch/markers-$pattern"
  mkdir -p "$MARKERS"
  id=$(sbatch --parsable --export=ALL "$pattern.sbatch")
  if ! _slurm_until 20 bash -c "[ -e $MARKERS/started.0 ] && [ -e $MARKERS/started.1 ]"; then
    fail "$pattern: the ranks did not start within 20 s"
    scancel "$id"
    continue
  fi
  if [ "$pattern" = srun ]; then scancel -s TERM "$id"; want=TERM; else scancel -b -s USR1 "$id"; want=USR1; fi
  state=$(slurm_wait_job "$id" 30) || fail "$pattern job $id still $state 30 s after the signal"
  [ "$state" = COMPLETED ] || fail "$pattern job $id ended $state, not COMPLETED"
  for rank in 0 1; do
    [ "$(cat "$MARKERS/signal.$rank" 2>/dev/null)" = "$want" ] || fail "$pattern: rank $rank did not get $want"
  done
  echo "$pattern pattern: both ranks got $want, job $state ($((SECONDS - start)) s)"
done

echo "slurm MPI job test: $([ $failed -eq 0 ] && echo passed || echo FAILED) in $((SECONDS - start)) s"
exit $failed
