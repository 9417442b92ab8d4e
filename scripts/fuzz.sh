#!/usr/bin/env bash
# Builds the libFuzzer target of the genome reader (tests/fuzz/) in build-fuzz/ with clang++-14,
# ASan and UBSan, and runs it for a bounded time. A finding fails the script and leaves the input
# in build-fuzz/findings/ (replay: build-fuzz/tests/fuzz/genome_reader_fuzz FILE).
#   ./scripts/fuzz.sh                 60 seconds
#   FUZZ_SECONDS=600 ./scripts/fuzz.sh
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/install-deps.sh
build=build-fuzz
cmake -S . -B "$build" -G Ninja -DSNAKEBOT_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null
cmake --build "$build" --target genome_reader_fuzz
# The first corpus folder collects what the fuzzer finds interesting; the seeds stay untouched.
mkdir -p "$build/fuzz-corpus" "$build/findings"
"$build/tests/fuzz/genome_reader_fuzz" -max_total_time="${FUZZ_SECONDS:-60}" -max_len=16384 \
  -timeout=10 -rss_limit_mb=2048 -dict=tests/fuzz/genome.dict -artifact_prefix="$build/findings/" \
  -print_final_stats=1 "$build/fuzz-corpus" tests/fuzz/corpus configs/genomes
