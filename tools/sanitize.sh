#!/usr/bin/env bash
# The non-GUI tests built with clang, AddressSanitizer and UndefinedBehaviorSanitizer (the fuzz targets' build,
# build-fuzz/), run under ctest: any memory error or undefined behaviour fails its test. docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
FP_JOBS=${FP_JOBS:-$(nproc)} bash tools/fuzz.sh --build
cmake --build build-fuzz -j "${FP_JOBS:-$(nproc)}"
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
cd build-fuzz
ctest --output-on-failure -j "${FP_JOBS:-$(nproc)}" "$@"
