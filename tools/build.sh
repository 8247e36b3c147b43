#!/usr/bin/env bash
# Configures and builds into build/ (Release), using every core, through ccache when it is installed.
set -euo pipefail
cd "$(dirname "$0")/.."
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# FP_BUILD_BENCH=OFF (set by .ci/run) leaves the benchmarks out: CI runs the tests, not the measurements.
bench=()
[ -n "${FP_BUILD_BENCH:-}" ] && bench=(-DFP_BUILD_BENCH="$FP_BUILD_BENCH")
# FP_UNITY_BUILD=ON (set by .ci/run) compiles each target's sources in batches: a cold build in about half the
# time (docs/performance.md). Day to day ccache serves better, so it is off here by default.
unity=(-DCMAKE_UNITY_BUILD="${FP_UNITY_BUILD:-OFF}")
# FP_PCH=ON (set by .ci/run) precompiles the test suites' third-party headers once (tests/CMakeLists.txt).
pch=(-DFP_PCH="${FP_PCH:-OFF}")
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "${bench[@]}" "${unity[@]}" "${pch[@]}" "$@" > /dev/null
cmake --build build -j "$(nproc)"
