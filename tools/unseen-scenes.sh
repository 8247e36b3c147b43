#!/usr/bin/env bash
# Generated scenes with seeds no constant was tuned on (101-110 of each kind), each planned once with the product's
# defaults (plan seed 1, a start time so that files are written) and its files flown by `simulate`; prints a Markdown
# table, one row per kind: how many are ready to fly, the ranges of waypoints, centroid length, heights above the
# terrain and least clearance, and how many simulations met every limit (exit 0).
# Usage: bash tools/unseen-scenes.sh [CLI] [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
cli=${1:-build/app/formation-planner-cli}
out=${2:-$(mktemp -d)}
mkdir -p "$out"
echo "| kind | scene seeds | ready to fly | waypoints | centroid m | height above terrain m | least clearance m | simulate exit 0 |"
echo "|---|---|---|---|---|---|---|---|"
for kind in dense-orchard hill-orchard farm; do
  for s in $(seq 101 110); do
    m="$out/$kind-$s.json" d="$out/$kind-$s"
    "$cli" generate "$kind" --seed "$s" --out "$m" > /dev/null 2>&1
    status=0 sim=0
    "$cli" plan "$m" --seed 1 --out "$d" --start-utc 12:00:00 --quiet > /dev/null 2>&1 || status=$?
    if [ -f "$d/report.json" ]; then "$cli" simulate "$d" --mission "$m" > /dev/null 2>&1 || sim=$?; else sim=none; fi
    echo "$kind $s $status $sim $d/report.json"
  done
done | python3 -c '
import json, os, sys
kinds = {}
for line in sys.stdin:
    kind, seed, status, sim, report = line.split()
    kinds.setdefault(kind, []).append((int(seed), status, sim, report))
rng = lambda xs, fmt: (format(min(xs), fmt) + " .. " + format(max(xs), fmt)) if xs else "-"
for kind, runs in kinds.items():
    reports = [json.load(open(r)) for _, _, _, r in runs if os.path.exists(r)]
    ready = sum(1 for _, st, _, _ in runs if st == "0")
    sims = sum(1 for _, _, sm, _ in runs if sm == "0")
    wp = rng([r["waypoints"] for r in reports], "d")
    length = rng([r["centroid_length_m"] for r in reports], ".1f")
    lo = min(r["height_above_terrain_m"]["min"] for r in reports)
    hi = max(r["height_above_terrain_m"]["max"] for r in reports)
    clear = rng([r["min_clearance_m"] for r in reports], ".3f")
    print(f"| {kind} | {runs[0][0]}-{runs[-1][0]} | {ready}/{len(runs)} | {wp} | {length} | {lo:.2f} .. {hi:.2f} | {clear} | {sims}/{len(runs)} |")
'
