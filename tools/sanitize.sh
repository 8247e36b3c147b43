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
# Loops of whole CLI processes (labelled release_only in tests/CMakeLists.txt) test the files' transactions, not
# memory; they ran in Release before this.
echo "not run under the sanitizers (release_only, run in Release): $(ctest -N -L release_only | sed -n 's/^ *Test *#[0-9]*: //p' | tr '\n' ' ')"
ctest --output-on-failure -j "${FP_JOBS:-$(nproc)}" -LE release_only "$@"
