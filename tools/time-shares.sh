#!/usr/bin/env bash
# Where two builds spend their time, measured against code neither changed: each build runs the same command under
# `perf record -e cpu-clock` (a timer, so it needs no hardware counters, which this project's VMs do not have),
# alternately, ROUNDS times; every function's share of the samples is divided by the yardstick's share in the
# same run. A machine that runs slower for a while slows the yardstick with the rest, so these ratios hold still
# where whole times move 20-35 % between runs (docs/performance.md), and a change to one function
# shows as its ratio falling, the others' staying. The yardstick must be code the change did not touch (and whose
# speed it cannot move, as through shared caches); a few such functions together (a regex with |) that take 5 %
# or more of the samples hold stiller than one small one. The first row, every sample over the yardstick's, is the
# whole run's time against the yardstick's: its new/old is the change's effect on the run.
#   bash tools/time-shares.sh OLD_BINARY NEW_BINARY ROUNDS YARDSTICK_REGEX -- ARGS...
# ARGS are given to both binaries, run from the repository (for example: compare maps/orchard.mission.json
# --runs 8 --algorithms gepso,pso,theta-pso,tlbo --threads 1 --out /tmp/ts --quiet, or a bench_planner filter).
set -euo pipefail
[ $# -ge 5 ] && [ "$5" = "--" ] || { echo "usage: time-shares.sh OLD NEW ROUNDS YARDSTICK_REGEX -- ARGS..." >&2; exit 2; }
old=$1; new=$2; rounds=$3; yard=$4; shift 5
command -v perf > /dev/null || { echo "time-shares: perf is not installed (apt-get install linux-perf)" >&2; exit 2; }
for bin in "$old" "$new"; do [ -x "$bin" ] || { echo "time-shares: $bin is not an executable" >&2; exit 2; }; done
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for r in $(seq 1 "$rounds"); do
  for side in old new; do
    bin=$old; [ "$side" = new ] && bin=$new
    perf record -q -e cpu-clock -F 4000 -o "$tmp/perf.data" "$bin" "$@" > /dev/null 2> "$tmp/err" \
      || { echo "time-shares: $bin $* failed:" >&2; cat "$tmp/err" >&2; exit 1; }
    perf report -i "$tmp/perf.data" --no-children --sort symbol --stdio 2> /dev/null | grep -v '^#' > "$tmp/$side.$r" || true
  done
done
python3 - "$tmp" "$rounds" "$yard" <<'PY'
import collections, re, statistics, sys
folder, rounds, yard = sys.argv[1], int(sys.argv[2]), re.compile(sys.argv[3])
def shares(path):
    out = collections.defaultdict(float)
    for line in open(path):
        m = re.match(r"\s*([0-9.]+)%\s+\[\.\]\s+(.*\S)", line)
        if m:
            out[m.group(2)[:70]] += float(m.group(1))
    return out
ratios = {"old": collections.defaultdict(list), "new": collections.defaultdict(list)}
top = collections.Counter()
for side in ("old", "new"):
    for r in range(1, rounds + 1):
        s = shares(f"{folder}/{side}.{r}")
        y = sum(v for k, v in s.items() if yard.search(k))
        if y <= 0:
            sys.exit(f"time-shares: the yardstick {yard.pattern!r} has no samples in the {side} build's run {r}")
        for k, v in s.items():
            ratios[side][k].append(v / y)
            top[k] += v
        ratios[side]["(every sample: the whole run)"].append(sum(s.values()) / y)
print(f"{'function (share / yardstick share, median of ' + str(rounds) + ' runs)':<72} {'old':>7} {'new':>7} {'new/old':>8}")
for k in ["(every sample: the whole run)"] + [k for k, _ in top.most_common(16)]:
    o = statistics.median(ratios["old"][k]) if ratios["old"][k] else 0.0
    n = statistics.median(ratios["new"][k]) if ratios["new"][k] else 0.0
    print(f"{k:<72} {o:7.3f} {n:7.3f} {(n / o if o > 0 else float('nan')):8.3f}")
PY
