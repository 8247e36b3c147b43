#!/usr/bin/env bash
# The picture of the Drones panel in docs/user-guide.md: the app on the bundled sample at 1280x800 under
# Xvfb and matchbox, planned (Ctrl+P), the panel's tab raised, UAV2 chosen and one of its waypoint rows selected
# (ringed on the map, marked in the profile), a 15-minute endurance typed.
#
# Usage: tools/drone-results-screenshot.sh [BUILD_DIR] [OUT.png]   (OUT: docs/img/drone-results.png)
set -euo pipefail
me=drone-results-screenshot
src=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$src/build}" && pwd)
out=${2:-$src/docs/img/drone-results.png}
app="$build/app/formation-planner"
probe_py="$src/tools/clickthrough_probe.py"
. "$src/tools/lib/xsession.sh"
xsession_require Xvfb xdotool xprop import matchbox-window-manager python3
. "$src/tools/lib/probe.sh"
probe_session_begin

step="start the app on the sample"
start_app "$src/maps/orchard.mission.json"
until_probe '[ -n "$(P get file)" ]'

step="plan"
xdotool key --clearmodifiers ctrl+p
polls=6000 until_probe '[ -n "$(P get plan)" ] && [ "$(P count waypoints)" -gt 2 ]'

step="the Drones panel"
widget "tab:Drones"
step="UAV2"
widget "droneSelector"  # opens its list: closed again, the arrow key picks the next drone
sleep 0.5
xdotool key Escape
sleep 0.3
xdotool key Down
step="a 15-minute endurance"
widget "enduranceMin"
xdotool key ctrl+a
xdotool type "15"
xdotool key Tab
sleep 2  # judged again with the battery
step="a waypoint row"
widget "droneRows"
xdotool key ctrl+Home
for _ in 1 2 3 4 5 6 7 8 9 10 11; do xdotool key Down; done
sleep 1
refresh
import -window root -depth 8 "PNG8:$out"
echo "wrote $out"
