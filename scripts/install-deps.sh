#!/usr/bin/env bash
# Installs, from Debian 12's packages, whatever snakebot needs that is missing. Idempotent: when
# everything is there it only checks. Runs apt through sudo when not root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache git
  libode-dev libopenmpi-dev openmpi-bin libeigen3-dev libpugixml-dev libspdlog-dev
  libgtest-dev libgmock-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  gnuplot-nox clang-14 libclang-rt-14-dev clang-format libxml2-utils python3
)
# The replay page (`snakebot replay`): three.js, inlined at build time, and headless Chromium for
# its browser test (tests/scripts/replay_browser_test.py); nlohmann-json writes the page's data
# (listed here too in case no other line lists it; apt ignores a repeated name).
packages+=(libjs-three chromium nlohmann-json3-dev)
# Videos and filmstrips of a trial (`snakebot replay --video/--filmstrip`): ffmpeg cuts the sheets
# Chromium draws into frames and encodes them (and ffprobe checks them in their test).
packages+=(ffmpeg)
# MPICH beside Open MPI (Debian's alternatives keep Open MPI the default mpirun/mpicxx): CI builds
# snakebot and its MPI and app tests against both (.ci/run; docs/slurm.md, "MPI libraries").
packages+=(mpich libmpich-dev)
# The fault tests (tests/app/faults_test.cpp) kill runs at every rename and fsync with strace.
packages+=(strace)
# Extra packages a caller asks for (e.g. the Slurm test adds the Slurm daemons).
packages+=("$@")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "snakebot: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
