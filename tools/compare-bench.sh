#!/usr/bin/env bash
# Two builds of bench_planner timed against each other on a noisy machine: both run at the same moment, one on
# each of the two cores (swapping cores every round), so what the host does to one it does to the other, and the
# per-round ratio B/A is what is reported. On the session-8 machine one binary's medians moved 20-35 % between
# runs minutes apart, but the ratio of a binary against itself was 0.95-1.08 over 6 rounds (median 1.01; 0.98-1.14
# over 2): take 10 rounds or more, and read a median under 0.95 or over 1.05 as a change.
# Both run slower side by side than alone (they share caches and perhaps a physical core): the times are for the
# comparison, not for the targets.
#   bash tools/compare-bench.sh BENCH_A BENCH_B [ROUNDS] [FILTER]
# ROUNDS defaults to 10; FILTER (Google Benchmark's regex) to the sample's and the farm's evaluations.
# MIN_TIME (seconds a benchmark runs, default 0.3) is read from the environment.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: compare-bench.sh BENCH_A BENCH_B [ROUNDS] [FILTER]" >&2; exit 2; }
a=$1; b=$2; rounds=${3:-10}; filter=${4:-'evaluate/orchard-36$|evaluate/farm-600$'}
for bin in "$a" "$b"; do [ -x "$bin" ] || { echo "compare-bench: $bin is not an executable" >&2; exit 2; }; done
command -v taskset > /dev/null || { echo "compare-bench: taskset is missing (util-linux)" >&2; exit 2; }
[ "$(nproc)" -ge 2 ] || { echo "compare-bench: needs two cores" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for r in $(seq 1 "$rounds"); do
  ca=$((r % 2)); cb=$((1 - ca))
  taskset -c "$ca" "$a" --benchmark_filter="$filter" --benchmark_min_time="${MIN_TIME:-0.3}" --benchmark_format=csv 2> /dev/null | grep '^"' > "$tmp/a$r" &
  taskset -c "$cb" "$b" --benchmark_filter="$filter" --benchmark_min_time="${MIN_TIME:-0.3}" --benchmark_format=csv 2> /dev/null | grep '^"' > "$tmp/b$r" &
  wait
done
python3 - "$tmp" "$rounds" <<'PY'
import collections, statistics, sys
folder, rounds = sys.argv[1], int(sys.argv[2])
ratio, ta, tb = collections.defaultdict(list), collections.defaultdict(list), collections.defaultdict(list)
def rows(path):  # name -> real time (the CSV's third column)
    return {line.split(",")[0].strip('"'): float(line.split(",")[2]) for line in open(path)}
for r in range(1, rounds + 1):
    A, B = rows(f"{folder}/a{r}"), rows(f"{folder}/b{r}")
    for name in A.keys() & B.keys():
        ratio[name].append(B[name] / A[name]); ta[name].append(A[name]); tb[name].append(B[name])
print(f"{'benchmark':32s} {'B/A median':>10s} {'range':>13s} {'A median':>10s} {'B median':>10s}  (ns, side by side)")
for name in sorted(ratio):
    v = sorted(ratio[name])
    print(f"{name:32s} {statistics.median(v):10.3f} {v[0]:6.3f}-{v[-1]:.3f} {statistics.median(ta[name]):10.0f} {statistics.median(tb[name]):10.0f}")
PY
