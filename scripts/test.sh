#!/usr/bin/env bash
# The test command of the README: installs what is missing, builds everything and runs every test
# (unit tests, multi-rank tests under mpirun). Idempotent; re-running only rebuilds what changed.
#   ./scripts/test.sh            build in build/ (Release) and run the tests
#   BUILD_DIR=x CMAKE_ARGS=... ./scripts/test.sh   another build folder or extra CMake options
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/install-deps.sh
build="${BUILD_DIR:-build}"
jobs="$(nproc)"
# shellcheck disable=SC2086
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  ${CMAKE_ARGS:-} >/dev/null
cmake --build "$build" -j "$jobs"
# Open MPI refuses root without these (MPICH ignores them).
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
# shellcheck disable=SC2086
# --timeout: the limit of any test that sets none of its own (each of ours does, 60-600 s), so a
# hang fails with the test's name instead of stalling the run.
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 900 ${CTEST_ARGS:-}
