#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite: the tests (build/), then the non-GUI tests
# again under AddressSanitizer and UndefinedBehaviorSanitizer, and each fuzz target for a fixed number of inputs
# (build-fuzz/; FP_FUZZ_RUNS, default 20000). Any failure, memory error, undefined behaviour or fuzz finding fails
# it. docs/reliability.md.
# After each ctest it prints how many tests were skipped and why (a clone without ../shared or Xvfb skips those
# tests, and says so); with FP_REQUIRE_EVERY_TEST set (CI) a skip in build/ fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
# Each stage's time, for docs/performance.md's CI figures.
stage() { echo "== stage $1: $((SECONDS - stage_start)) s"; stage_start=$SECONDS; }
stage_start=$SECONDS
bash tools/deps.sh
stage deps
bash tools/build.sh
stage "Release build"
status=0
# Each suite's whole output in the JUnit file (ctest keeps 1 kB of a passed test's): its totals and skip reasons.
report=(--test-output-size-passed 4000000 --test-output-size-failed 4000000)
# One slot more than the cores: hostile_tiles (tests/CMakeLists.txt) spends most of its minute waiting on a server.
(cd build && ctest --output-on-failure -j "$(( $(nproc) + 1 ))" "${report[@]}" --output-junit "$root/build/Testing/ctest-junit.xml") || status=$?
python3 tools/test-summary.py build/Testing/ctest-junit.xml ${FP_REQUIRE_EVERY_TEST:+--fail-on-skips} || status=1
[ "$status" -eq 0 ] || exit "$status"
stage "Release tests"
# Under the sanitizers a few tests cannot run (an address-space limit under ASan): they are reported, not failed.
bash tools/sanitize.sh "${report[@]}" --output-junit "$root/build-fuzz/Testing/ctest-junit.xml" || status=$?
python3 tools/test-summary.py build-fuzz/Testing/ctest-junit.xml
[ "$status" -eq 0 ] || exit "$status"
stage "sanitizer build and tests"
bash tools/fuzz.sh --runs "${FP_FUZZ_RUNS:-20000}"
stage fuzz
