#!/usr/bin/env bash
# The operator's whole job in the real app, driven from outside it with xdotool on Xvfb and a small window
# manager (matchbox: every application window full-screen and focused, dialogs centred; no configuration):
# File > New mission from image (../shared/maps/OSBS_029.tif), the take-off and landing typed in Places, five
# obstacles placed on tree crowns with the Obstacle tool (the first dragged to a 1.2 m radius, the next four
# following it), a line formation chosen from the Shape list, Plan, a centroid waypoint dragged 1.5 m north,
# Export (the files checked by tools/check_mission_files.py), Save As, quit, start again, File > Open: the same
# mission comes back.
#
# Usage: tools/clickthrough.sh [BUILD_DIR] [SCREENSHOT_DIR]
#   BUILD_DIR defaults to ./build (it needs app/formation-planner); SCREENSHOT_DIR, if given, gets one PNG
#   (1024x768) per step: docs/img/click-*.png for the user guide. Exits non-zero, naming the step, if any step
#   fails; 77 (skipped) without the shared tile or without Xvfb, xdotool, ImageMagick or matchbox.
#
# Where to click: the app, started with FP_AUTOMATION_PROBE=FILE, writes FILE on Ctrl+Alt+Shift+F12 with the
# screen rectangles of its named widgets and the open dialog's controls, and the screen positions of the box
# corners, obstacles and waypoints (ui/window/AutomationProbe.h); tools/clickthrough_probe.py reads it. Every wait is
# for a window (xdotool search --sync) or for the probe to show the step's result, polled a bounded number of
# times; nothing is timed by a sleep alone.
set -euo pipefail
me=clickthrough
src=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$src/build}" && pwd)
shots=${2:-}
app="$build/app/formation-planner"
tile=${FP_TILE:-$src/../shared/maps/OSBS_029.tif}
probe_py="$src/tools/clickthrough_probe.py"

. "$src/tools/lib/xsession.sh"
xsession_require Xvfb xdotool xprop import matchbox-window-manager python3
[ -f "$tile" ] || { echo "clickthrough: $tile is not there (../shared/maps/OSBS_029.tif); skipped" >&2; exit 77; }
[ -x "$app" ] || { echo "clickthrough: $app is not built" >&2; exit 1; }
[ -z "$shots" ] || mkdir -p "$shots"


. "$src/tools/lib/probe.sh"
probe_session_begin
shot() {
  [ -n "$shots" ] || return 0
  refresh  # a round trip through the app's event loop: what was asked for is painted
  import -window root -depth 8 "PNG8:$shots/click-$1.png"
}
# A press, eight moves and a release, as a hand drags.
drag() {
  local x0=$1 y0=$2 x1=$3 y1=$4
  xdotool mousemove --sync "$x0" "$y0" mousedown 1
  for i in 1 2 3 4 5 6 7 8; do
    xdotool mousemove --sync $((x0 + (x1 - x0) * i / 8)) $((y0 + (y1 - y0) * i / 8))
  done
  xdotool mouseup 1
}
type_field() {  # replaces the focused line edit's text and commits it with Enter
  xdotool key --clearmodifiers ctrl+a
  xdotool type --delay 5 "$1"
  xdotool key Return
}

button() {  # clicks the button (toolbar, map corner) saying $1
  refresh
  local x y
  read -r x y < <(P widget "button:$1" || P widget "$1") || fail "no button '$1' is shown"
  click_at "$x" "$y"
}

step="1 start the app"
start_app
refresh

step="2 File > New mission from image"
xdotool key --clearmodifiers ctrl+shift+n
file_dialog "New mission from an image" "$tile"
until_probe '[ "$(P get file)" = "" ] && [ "$(P screen 40 40)" != "$(P screen 0 0)" ]'
button zoomFit
shot 1-new-from-image

step="3 take-off and landing typed in Places"
takeoff=$(P latlon 4 20)
landing=$(P latlon 36 20)
xdotool key --clearmodifiers ctrl+g          # Go to: the Places panel, its Go-to field focused
xdotool key --clearmodifiers shift+Tab       # Landing
type_field "$landing"
xdotool key --clearmodifiers shift+Tab       # Take-off (Enter left the focus on Landing)
type_field "$takeoff"
same_place() {  # the mission's place $1 is the typed "lat, lon" $2, to 1e-8 degrees
  python3 -c "import sys; a=[float(v) for v in sys.argv[1:]]; sys.exit(0 if abs(a[0]-a[2])<1e-8 and abs(a[1]-a[3])<1e-8 else 1)" \
    $(P place "$1") ${2/,/}
}
until_probe 'same_place takeoff "$takeoff" && same_place landing "$landing"'

step="4 five obstacles on the crowns"
button Obstacle
# The first: a click on the crown's centre dragged 1.2 m east sets its radius; the next four follow it.
read -r x0 y0 < <(P screen 6.8 30.8)
read -r x1 y1 < <(P screen 8.0 30.8)
drag "$x0" "$y0" "$x1" "$y1"
for en in "17.5 22.0" "24.0 17.5" "30.0 29.0" "10.0 11.0"; do
  read -r x y < <(P screen $en)
  click_at "$x" "$y"
done
button Select
until_probe '[ "$(P count obstacles)" = 5 ]'
shot 2-obstacles

step="5 a line formation from the Shape list"
read -r x y < <(P widget formationPreset) || fail "the formation Shape list is not shown"
click_at "$x" "$y"
xdotool key Down Return
until_probe '[ "$(P text formationPreset)" = "Line abreast" ]'

step="6 Plan"
xdotool key --clearmodifiers ctrl+p
polls=6000 until_probe '[ "$(P count waypoints)" -gt 2 ] && [ -n "$(P get plan)" ]'  # 100 iterations of the swarm
verdict=$(P get plan)
echo "clickthrough: planned: $verdict"
shot 3-planned

step="7 a waypoint dragged 1.5 m north"
j=$(P isolated-waypoint)
read -r wx wy we wn < <(P waypoint "$j")
ppm=$(P px-per-m)
dy=$(python3 -c "print(round(1.5 * $ppm))")
drag "$wx" "$wy" "$wx" $((wy - dy))
until_probe 'P get plan | grep -q "Edited by hand"'
read -r _ _ we2 wn2 < <(P waypoint "$j")
python3 -c "import sys; de=$we2-$we; dn=$wn2-$wn; sys.exit(0 if abs(de)<0.3 and abs(dn-1.5)<0.3 else 1)" \
  || fail "waypoint $j moved by ($we2-$we, $wn2-$wn) m, not 1.5 m north"
shot 4-edited

step="8 Export"
out="$work/plan-output"
mkdir -p "$out"
xdotool key --clearmodifiers ctrl+e
timeout 60 xdotool search --sync --onlyvisible --name "Export" >/dev/null || fail "no Export dialog"
refresh
read -r x y < <(P widget exportFolder) || fail "the Export dialog has no folder field"
click_at "$x" "$y"
xdotool key --clearmodifiers ctrl+a
xdotool type --delay 5 "$out"
until_probe '[ "$(P text exportFolder)" = "$out" ]'
refresh  # the dialog has laid itself out again for the folder: where its controls are now
if read -r x y < <(P indicator exportOverride); then
  click_at "$x" "$y"
  until_probe 'P checked exportOverride'
  echo "clickthrough: not ready to fly: exported with the override"
fi
until_probe 'P enabled exportOk'
shot 5-export
refresh
read -r x y < <(P widget exportOk) || fail "the Export dialog has no Export button"
click_at "$x" "$y"
wait_gone "Export"
files=()
for d in UAV1 UAV2 UAV3; do files+=("$out/$d.waypoints" "$out/$d.plan"); done
for f in "${files[@]}"; do [ -s "$f" ] || fail "$f was not written"; done
# As tests/check_exports.sh holds the CLI's exports: the .waypoints against the ground stations that load them
# (QGroundControl, Mission Planner, pymavlink) and the project's own promises, the .plan against every reader
# (MAVSDK takes the .plan: docs/interop.md says why).
check="python3 $src/tools/check_mission_files.py"
wpl=("$out"/UAV?.waypoints)
$check --ours --reader qgc "${wpl[@]}" || fail "the .waypoints fail QGroundControl's rules"
$check --reader mp "${wpl[@]}" || fail "the .waypoints fail Mission Planner's rules"
$check --reader pymavlink "${wpl[@]}" || fail "the .waypoints fail pymavlink's rules"
$check --ours --reader all "$out"/UAV?.plan || fail "the .plan files fail a reader's rules"

step="9 Save As, quit"
saved="$work/osbs"
xdotool key --clearmodifiers alt+f a          # File > Save As, from the menu
file_dialog "Save mission as" "$saved"
until_probe '[ "$(P get file)" = "$saved.mission.json" ]'
xdotool key --clearmodifiers alt+f q          # File > Quit
for _ in $(seq 600); do kill -0 "$app_pid" 2>/dev/null || break; sleep 0.05; done
kill -0 "$app_pid" 2>/dev/null && fail "the app did not quit"

step="10 start again, File > Open"
start_app
xdotool key --clearmodifiers ctrl+o
file_dialog "Open mission" "$saved.mission.json"
until_probe '[ "$(P count obstacles)" = 5 ] && [ "$(P get file)" = "$saved.mission.json" ]'
button zoomFit
shot 6-reopened
xdotool key --clearmodifiers ctrl+shift+s     # Save As, from its key this time
file_dialog "Save mission as" "$work/osbs-again"
until_probe '[ "$(P get file)" = "$work/osbs-again.mission.json" ]'
python3 -c "import json,sys; a,b=(json.load(open(p)) for p in sys.argv[1:]); sys.exit(0 if a==b else 1)" \
  "$saved.mission.json" "$work/osbs-again.mission.json" || fail "the reopened mission is not the one saved"
echo "clickthrough: all steps passed ($verdict)"
