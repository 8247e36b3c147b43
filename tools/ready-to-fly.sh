#!/usr/bin/env bash
# The ready-to-fly table of docs/results.md: generated scenes (hill-orchard, farm; seeds 1-5) and the scene drawn
# over the NEON tile (maps/osbs-029.mission.json and maps/osbs-029-triangle.mission.json, plan seeds 1-5 each), each
# planned with the product's defaults and a start time (12:00:00 UTC); the verdict includes the flight as
# ArduCopter flies the files (docs/planner.md), whose cruise is the last column.
# Usage: bash tools/ready-to-fly.sh [OUT]   (default OUT: studies/ready-to-fly); prints the table, writes table.md.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-studies/ready-to-fly}
cli=${CLI:-build/app/formation-planner-cli}
mkdir -p "$out"
row() {  # scene label, mission file, plan seed, output folder
  local status=0
  $cli plan "$2" --seed "$3" --out "$4" --start-utc 12:00:00 --quiet 2>/dev/null || status=$?
  python3 - "$1" "$4/report.json" "$status" <<'PY'
import json, sys
label, path, status = sys.argv[1], sys.argv[2], sys.argv[3]
r = json.load(open(path))
h = r["height_above_terrain_m"]
ref = r.get("reference", {}).get("formation_disc_m")
ratio = f'{r["centroid_length_m"] / ref:.3f}' if ref else "-"
route = "yes" if r["route_seed"]["found"] else "no"
print(f'| {label} | {r["verdict"]["level"]} | {status} | {r["waypoints"]} | {r["centroid_length_m"]:.1f} | {ratio} | '
      f'{h["min"]:.2f} .. {h["max"]:.2f} | {r["min_clearance_m"]:.3f} | {route} | {r["schedule"]["cruise_factor"]:.2f} x |')
PY
}
{
  echo "| scene | verdict | exit | waypoints | centroid m | / formation_disc_m | height above terrain m | least clearance m | route found | cruise |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
  for kind in hill-orchard farm; do
    for seed in 1 2 3 4 5; do
      $cli generate $kind --seed $seed --out "$out/$kind-$seed.json" 2>/dev/null
      row "$kind $seed" "$out/$kind-$seed.json" 1 "$out/$kind-$seed"
    done
  done
  for seed in 1 2 3 4 5; do row "osbs-029, plan seed $seed" maps/osbs-029.mission.json $seed "$out/osbs-029-$seed"; done
  for seed in 1 2 3 4 5; do
    row "osbs-029 triangle, plan seed $seed" maps/osbs-029-triangle.mission.json $seed "$out/osbs-029-triangle-$seed"
  done
} | tee "$out/table.md"
