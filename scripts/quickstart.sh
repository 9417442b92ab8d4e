#!/usr/bin/env bash
# The README's first command: installs what is missing, builds snakebot, and runs the main job.
# Idempotent.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null
cmake --build build -j "$(nproc)"
echo "snakebot: built build/app/snakebot"
./build/app/snakebot version
