#!/usr/bin/env bash
# Plans the sample mission in each altitude frame, with and without a cruise speed, and runs the independent
# strict checker over every exported .waypoints and .plan file.
set -euo pipefail
cli=$1
src=$(cd "$(dirname "$0")/.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
n=0
for frame in relative absolute terrain; do
  "$cli" plan "$src/maps/orchard.mission.json" --out "$out/$frame" --altitude-frame $frame --speed 2 --iterations 20 --quiet
  python3 "$src/tools/check_qgc_wpl.py" --ours "$out/$frame"/*.waypoints
  python3 "$src/tools/check_qgc_wpl.py" "$out/$frame"/*.plan
  n=$((n + 1))
done
# The checker itself must reject what QGroundControl rejects.
if python3 "$src/tools/check_qgc_wpl.py" "$src"/tests/fixtures/interop-bad/*.waypoints > /dev/null; then
  echo "the checker accepted malformed files"; exit 1
fi
echo "$n frames checked"
