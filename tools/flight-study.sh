#!/usr/bin/env bash
# The formation as ArduCopter flies it (docs/results.md "Flown as ArduCopter flies it"): plans each scene with a
# start time, flies the written files with `simulate` (the flight model of ArduCopter's AUTO mode) with the drones
# switched to AUTO 1.5 s apart, the first 15 s before the start, and prints a Markdown table row per plan: the
# verdict, the flown figures against every limit of the verdict, the cruise against the centroid's path at the cruise
# speed (limit 1.6 x), the flight time and the largest switch-on skew the files tolerate.
# Scenes: the sample (seeds 1-5), generated dense and hill orchards and a farm (seeds 1-3, plan seed 1), a
# 2,000-tree block, the two missions of maps/ drawn over the NEON tile, and a line-abreast mission that
# tools/make-osbs-mission.py draws over ../shared/maps/OSBS_029.tif (plan seeds 1-3 each).
# Usage: bash tools/flight-study.sh [CLI] [OUT_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cli="${1:-$here/build/app/formation-planner-cli}"
out="${2:-$(mktemp -d)}"
shared="$here/../shared"
bench="$(dirname "$cli")/../bench/bench_planner"
mkdir -p "$out"

row() {  # name mission seed
    local name="$1" mission="$2" seed="$3" dir="$out/$1-$3"
    local status=0 sim=0
    # Files are written for plans that are not ready to fly too (--allow-out-of-band), so that every plan can be
    # flown and measured; the plan's own exit status is in the last column (0 ready, 3 not ready, 2 unsafe).
    local t0 t1
    t0=$(date +%s.%N)
    "$cli" plan "$mission" --out "$dir" --seed "$seed" --start-utc 12:00:00 --allow-out-of-band --quiet >/dev/null 2>"$dir.plan.log" || status=$?
    t1=$(date +%s.%N)
    if [ ! -f "$dir/report.json" ] || ! ls "$dir"/*.waypoints >/dev/null 2>&1; then
        echo "| $name | $seed | no files (plan exit $status) | | | | | | | | |"
        return
    fi
    "$cli" simulate "$dir" --start-skew 1.5 --lead 15 >/dev/null 2>"$dir.sim.log" || sim=$?
    python3 - "$dir" "$status" "$sim" "$t0" "$t1" "$name" <<'PY'
import json, sys
d, plan, sim, t0, t1, name = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5]), sys.argv[6]
r = json.load(open(d + "/report.json"))
s = json.load(open(d + "/simulation.json"))
f = s["flight"]
sch = r["schedule"]
band = r["height_above_terrain_m"]
ok = s["ok"] and sch["cruise_factor"] <= 1.6
clear = f.get("least_clearance_m")
print(f"| {name} | {r['seed']} | {'ready' if plan == '0' else 'exit ' + plan} | {f['max_formation_error_m']:.3f} | "
      f"{f['min_separation_m']:.2f} / {f['min_separation_allowed_m']:.2f} | {f['max_arrival_spread_s']:.3f} | "
      f"{'-' if clear is None else format(clear, '.3f')} | {f['min_height_above_ground_m']:.2f} .. {f['max_height_above_ground_m']:.2f} | "
      f"{sch['cruise_s']:.1f} s, {sch['cruise_factor']:.2f} x ({len(sch['stops'])} stops) | {f['mission_time_s']:.1f} | "
      f"{s['largest_skew_s']:.1f} | {'yes' if ok else 'NO'} | {t1 - t0:.2f} s | plan {plan}, simulate {sim} |")
PY
}

echo "| mission | seed | verdict | formation error m | least separation m / allowed | arrival spread s | least clearance m | heights m | cruise | flight s | skew tolerated s | holds | plan time | exit statuses |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for s in 1 2 3 4 5; do row sample "$here/maps/orchard.mission.json" "$s"; done
for kind in dense-orchard hill-orchard farm; do
    for s in 1 2 3; do
        "$cli" generate "$kind" --seed "$s" --out "$out/$kind-$s.json" >/dev/null 2>&1
        row "$kind-$s" "$out/$kind-$s.json" 1
    done
done
if [ -x "$bench" ]; then
    "$bench" --write-block 2000 "$out/block-2000.json" >/dev/null 2>&1
    row block-2000 "$out/block-2000.json" 1
fi
# The two missions drawn over the tile by hand in earlier sessions (maps/), plan seeds 1-3.
for s in 1 2 3; do row osbs-029 "$here/maps/osbs-029.mission.json" "$s"; done
for s in 1 2 3; do row osbs-029-triangle "$here/maps/osbs-029-triangle.mission.json" "$s"; done
if [ -f "$shared/maps/OSBS_029.tif" ]; then
    python3 "$here/tools/make-osbs-mission.py" "$shared/maps/OSBS_029.tif" "$out/osbs.mission.json"
    for s in 1 2 3; do row osbs "$out/osbs.mission.json" "$s"; done
else
    echo "(../shared/maps/OSBS_029.tif is absent: the OSBS rows are skipped)" >&2
fi
