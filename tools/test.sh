#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite: the tests (build/), then the non-GUI tests
# again under AddressSanitizer and UndefinedBehaviorSanitizer, and each fuzz target for a fixed number of inputs
# (build-fuzz/; FP_FUZZ_RUNS, default 20000). Any failure, memory error, undefined behaviour or fuzz finding fails
# it. docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/deps.sh
bash tools/build.sh
(cd build && ctest --output-on-failure -j "$(nproc)")
bash tools/sanitize.sh
bash tools/fuzz.sh --runs "${FP_FUZZ_RUNS:-20000}"
