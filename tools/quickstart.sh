#!/usr/bin/env bash
# Installs what is missing, builds, and plans the bundled sample mission.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/deps.sh
bash tools/build.sh
if [ -x build/app/formation-planner ] && { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }; then
  exec build/app/formation-planner maps/orchard.mission.json
fi
# The drones leave together ten minutes from now (UTC): switch each to AUTO before then (report.json says how long before).
start=$(date -u -d "+10 minutes" +%H:%M:00)
build/app/formation-planner-cli plan maps/orchard.mission.json --out plan-output --start-utc "$start"
echo "The three drones' missions are in plan-output/ (UAV1.waypoints ...), leaving at $start UTC, with report.json and convergence.csv."
