#!/usr/bin/env bash
# The formation as flown (docs/planner.md "Measured: the formation as flown"): plans the sample (seeds 1-10),
# generated dense and hill orchards (seeds 1-3) and a line-abreast mission over ../shared/maps/OSBS_029.tif,
# flies each plan's files with `simulate`, and prints a Markdown table row per plan.
# Usage: bash tools/flight-study.sh [CLI] [OUT_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cli="${1:-$here/build/app/formation-planner-cli}"
out="${2:-$(mktemp -d)}"
shared="$here/../shared"
mkdir -p "$out"

row() {  # name mission seed
    local name="$1" mission="$2" seed="$3" dir="$out/$1-$3"
    local status=0
    # Files are written for plans that are not ready to fly too (--allow-out-of-band), so that every plan can be
    # flown and measured; the plan's own exit status is in the last column (0 ready, 3 not ready, 2 unsafe).
    "$cli" plan "$mission" --out "$dir" --seed "$seed" --allow-out-of-band --quiet >/dev/null 2>"$dir.plan.log" || status=$?
    if [ ! -f "$dir/report.json" ] || ! ls "$dir"/*.waypoints >/dev/null 2>&1; then
            echo "| $name | $seed | no files (plan exit $status) | | | | | |"
        return
    fi
    local sim=0
    "$cli" simulate "$dir" >/dev/null 2>"$dir.sim.log" || sim=$?
    python3 - "$dir" "$status" "$sim" <<'PY'
import json, sys
d, plan, sim = sys.argv[1], sys.argv[2], sys.argv[3]
r = json.load(open(d + "/report.json"))
s = json.load(open(d + "/simulation.json"))["formation"]
ok = s["max_formation_error_m"] <= 0.3 and s["min_separation_m"] >= s["nominal_distance_of_that_pair_m"] - 0.5 and s["max_arrival_spread_s"] <= 0.25
name = r["mission"]
print(f"| {name} | {r['seed']} | {s['mission_time_s']:.1f} | {s['max_formation_error_m']:.3f} | {s['min_separation_m']:.2f} / {s['nominal_distance_of_that_pair_m']:.2f} | {s['max_arrival_spread_s']:.3f} | {'yes' if ok else 'NO'} | plan {plan}, simulate {sim} |")
PY
}

echo "| mission | seed | flight s | largest formation error m | least separation m / that pair's nominal | arrival spread s | holds | exit statuses |"
echo "|---|---|---|---|---|---|---|---|"
for s in 1 2 3 4 5 6 7 8 9 10; do row sample "$here/maps/orchard.mission.json" "$s"; done
for kind in dense-orchard hill-orchard; do
    for s in 1 2 3; do
        "$cli" generate "$kind" --seed "$s" --out "$out/$kind-$s.json" >/dev/null 2>&1
        row "$kind-$s" "$out/$kind-$s.json" 1
    done
done
if [ -f "$shared/maps/OSBS_029.tif" ]; then
    python3 "$here/tools/make-osbs-mission.py" "$shared/maps/OSBS_029.tif" "$out/osbs.mission.json"
    for s in 1 2 3; do row osbs "$out/osbs.mission.json" "$s"; done
else
    echo "(../shared/maps/OSBS_029.tif is absent: the OSBS rows are skipped)" >&2
fi
