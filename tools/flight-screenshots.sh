#!/usr/bin/env bash
# Screenshots of the app's flight side (issue 29) at 1280x800 on a private Xvfb with matchbox, for looking at:
# the sample orchard planned, the flight preview at the worst moment with its mark on the map (the mark's tooltip
# shown), Mission > Vehicle parameters before and after an operator's .param file is loaded, the export dialog with
# its default start and with a start too soon.
#
# Usage: tools/flight-screenshots.sh [BUILD_DIR] OUT_DIR
# Waits are for windows (xdotool search --sync) or for the app's probe (ui/window/AutomationProbe.h), bounded.
set -euo pipefail
me=flight-screenshots
src=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$src/build}" && pwd)
shots=${2:?give the folder for the screenshots}
mkdir -p "$shots"
shots=$(cd "$shots" && pwd)
app="$build/app/formation-planner"
probe_py="$src/tools/clickthrough_probe.py"
. "$src/tools/lib/xsession.sh"
xsession_require Xvfb xdotool xprop import matchbox-window-manager python3
. "$src/tools/lib/probe.sh"
probe_session_begin
shot() { refresh; import -window root -depth 8 "PNG8:$shots/$1.png"; echo "flight-screenshots: $shots/$1.png"; }

# An operator's saved parameter list (Mission Planner's NAME,VALUE), the drones' own speed and time constant.
cat > "$work/drone.param" <<'EOF'
#NOTE: 2024-05-01 Frame: QUAD
SYSID_THISMAV,1
WPNAV_SPEED,500
WPNAV_SPEED_UP,250
WPNAV_SPEED_DN,150
WPNAV_ACCEL,250
WPNAV_ACCEL_Z,100
WPNAV_ACCEL_C,0
WPNAV_JERK,1
WPNAV_RADIUS,200
ATC_INPUT_TC,0.1
ATC_ACCEL_R_MAX,110000
ATC_ACCEL_P_MAX,110000
ATC_RATE_R_MAX,0
ATC_RATE_P_MAX,0
LAND_SPEED,50
LAND_SPEED_HIGH,0
LAND_ALT_LOW,1000
PSC_JERK_Z,5
MOT_SPOOL_TIME,0.5
EOF

step="start the app on the sample"
start_app "$src/maps/orchard.mission.json"
until_probe '[ -n "$(P get file)" ]'

step="plan"
xdotool key --clearmodifiers ctrl+p
polls=6000 until_probe '[ -n "$(P get plan)" ] && [ "$(P count waypoints)" -gt 2 ]'
echo "flight-screenshots: planned: $(P get plan)"

step="the flight preview at the worst moment"
widget "tab:Flight"
widget "button:Worst moment"
read -r wx wy < <(P worst) || fail "no worst-moment mark on the map"
xdotool mousemove --sync "$wx" "$wy"
sleep 1.5  # the tooltip's own delay (Qt's 700 ms); a screenshot, not a check
shot 1-flight-worst-moment

step="Mission > Vehicle parameters"
xdotool mousemove --sync 5 5
# The menu clicked open, then its item by its mnemonic.
widget "menu:Mission"
xdotool key v
timeout 30 xdotool search --sync --onlyvisible --name "Vehicle parameters" >/dev/null || fail "no Vehicle parameters window"
shot 2-vehicle-params-defaults
widget vehicleParamsLoad
timeout 30 xdotool search --sync --onlyvisible --name "Load the vehicle's parameters" >/dev/null || fail "no file dialog"
xdotool key --clearmodifiers ctrl+a
xdotool type --delay 5 "$work/drone.param"
xdotool key Return
until_probe 'P enabled vehicleParamsDefaults'
shot 3-vehicle-params-loaded
xdotool key --clearmodifiers Escape
step="plan again for the vehicle's values"
xdotool windowactivate --sync "$win" 2>/dev/null || true
xdotool key --clearmodifiers ctrl+p
polls=6000 until_probe '[ -n "$(P get plan)" ] && [ "$(P count waypoints)" -gt 2 ]'
echo "flight-screenshots: planned for the vehicle's values: $(P get plan)"
shot 4-planned-vehicle-params

step="the export dialog"
xdotool key --clearmodifiers ctrl+e
timeout 30 xdotool search --sync --onlyvisible --name "Export the drones' missions" >/dev/null || fail "no export dialog"
shot 5-export-default-start
widget exportStart
# A start 30 s from now, typed over the sections from the hours: digits replace a selected section only, and an
# arrow key selects the section it steps (Up then Down leaves the hours as they were, selected).
soon=$(date -u -d '+30 seconds' +%H%M%S)
xdotool key --clearmodifiers Home Up Down
xdotool type --delay 50 "$soon"
shot 6-export-start-too-soon
xdotool key Escape
