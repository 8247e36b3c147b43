#!/usr/bin/env bash
# Instructions per call of issue 16's benchmarks (one cost evaluation, one route search), counted by callgrind:
# the same for the same binary and inputs whatever else the machine is doing, so two builds can be compared on
# a loaded or noisy machine where times cannot (docs/performance.md). Needs valgrind (Debian's package).
#   bash tools/count-instructions.sh [BENCH_BINARY] [BENCHMARK...]
# BENCH_BINARY defaults to build/bench/bench_planner; BENCHMARK names default to the targets' four:
# evaluate/orchard-36 evaluate/farm-600 route/orchard-block-2000 route/orchard-block-20000.
set -euo pipefail
cd "$(dirname "$0")/.."
bench=${1:-build/bench/bench_planner}
[ $# -gt 0 ] && shift
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(evaluate/orchard-36 evaluate/farm-600 route/orchard-block-2000 route/orchard-block-20000)
command -v valgrind > /dev/null || { echo "count-instructions: valgrind is not installed (apt-get install valgrind)" >&2; exit 2; }
[ -x "$bench" ] || { echo "count-instructions: no benchmark binary $bench (build with bash tools/build.sh)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '%-32s %16s %8s\n' benchmark "instructions/call" calls
for name in "${names[@]}"; do
  # Only the measured call is counted: the problem's evaluate or the route search, not the scene's set-up.
  case "$name" in
    # An evaluation is averaged over the benchmark's 100 paths, each taken 5 times (the first call alone is a cold
    # one; a count that is not a multiple of 100 would weigh some paths more); a route search is the same every
    # call, so one is enough.
    evaluate/*) fn='fp::PathProblem::evaluate*'; runFor=(--evaluations 500) ;;
    route/*) fn='fp::findProblemRoute*'; runFor=(--benchmark_min_time=0.01) ;;
    *) echo "count-instructions: $name is neither evaluate/ nor route/" >&2; exit 2 ;;
  esac
  valgrind --tool=callgrind --callgrind-out-file="$tmp/out" --toggle-collect="$fn" "$bench" \
    --benchmark_filter="^$name(/iterations:[0-9]+)?\$" "${runFor[@]}" --benchmark_format=csv > "$tmp/csv" 2> "$tmp/err" || {
    cat "$tmp/err" >&2; exit 1; }
  collected=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$tmp/err")
  # A fixed count of calls names the row "NAME/iterations:N".
  calls=$(awk -F, -v n="$name" '{r = $1; gsub(/"/, "", r); sub(/\/iterations:[0-9]+$/, "", r)} r == n {print $2}' "$tmp/csv")
  [ -n "$collected" ] && [ -n "$calls" ] && [ "$calls" -gt 0 ] || { echo "count-instructions: no figures for $name" >&2; exit 1; }
  printf '%-32s %16d %8d\n' "$name" $((collected / calls)) "$calls"
done
