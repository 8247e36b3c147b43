#!/usr/bin/env bash
# Issue 32's "Done when", as an operator does it in the app alone (no JSON edited, no command line), over the real
# aerial tile ../shared/maps/OSBS_029.tif, at 1280x800 under Xvfb and matchbox, driven from outside with xdotool:
#
#   1 File > New mission from image (the tile); the workspace box is the image's extent, accepted as it is
#   2 the Take-off and Landing tools, one click each on open ground
#   3 five obstacles on real crowns with the Obstacle tool, then each one's radius and height typed in the
#     Obstacles table (F2 on the cell, as a keyboard operator edits a table)
#   4 Mission settings: the Flight tab, a cruise speed of 1.5 m/s typed; the Drones panel: a 12-minute endurance
#   5 Plan (Ctrl+P), waited for until the probe shows the verdict
#   6 the Drones panel, UAV2 chosen, its row 5 (a NAV_WAYPOINT) given an altitude of 4.80 m in the Alt cell:
#     "Edited by hand"
#   7 Undo (Ctrl+Z): the plan as planned; Redo (Ctrl+Shift+Z): the edit again; Ctrl+Y (Mission Planner's redo)
#     is tried too
#   8 File > Save As into a temporary folder; File > Quit
#   9 the app started again, File > Open Recent: the edited plan is back ("Saved with the mission and judged again
#     on opening"), UAV2's row 5 at 4.80 m
#  10 Export (Ctrl+E) with a start time typed 15 minutes ahead, into a temporary folder; the files checked by
#     tools/check_mission_files.py, the start in each drone's NAV_DELAY
# At each step the verdict and the Problems are searched for a mission file's field name ("flight.cruise_speed_mps",
# "takeoff_heading_deg", "report.json"...): the app must name its own controls. The saved mission is checked for
# the typed values (radii, heights, cruise speed, endurance, the edited altitude).
#
# Usage: tools/osbs-walkthrough.sh [BUILD_DIR] [SCREENSHOT_DIR]
#   BUILD_DIR defaults to ./build; SCREENSHOT_DIR, if given, gets walk-*.png per step (the full 1280x800 screen;
#   docs/img/walk-*.png are these, scaled: convert F -resize 1024x640 -strip +dither -colors 256 PNG8:docs/img/F).
#   Exits 77 (skipped), saying why, without ../shared/maps/OSBS_029.tif or
#   without Xvfb, xdotool, ImageMagick or matchbox; non-zero, naming the step, when a step fails.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$src/build}" && pwd)
shots=${2:-}
app="$build/app/formation-planner"
tile=${FP_TILE:-$src/../shared/maps/OSBS_029.tif}
probe_py="$src/tools/clickthrough_probe.py"
me=osbs-walkthrough

. "$src/tools/lib/xsession.sh"
xsession_require Xvfb xdotool xprop import matchbox-window-manager python3
[ -f "$tile" ] || { echo "$me: the real tile $tile is not there (../shared is absent in this clone); skipped" >&2; exit 77; }
[ -x "$app" ] || { echo "$me: $app is not built (tools/build.sh)" >&2; exit 1; }
[ -z "$shots" ] || { mkdir -p "$shots"; shots=$(cd "$shots" && pwd); }

. "$src/tools/lib/probe.sh"
probe_session_begin

say() { echo "$me: $*"; }
shot() {
  [ -n "$shots" ] || return 0
  refresh  # a round trip through the app's event loop: what was asked for is painted
  sleep 0.3
  refresh
  import -window root "$shots/walk-$1.png"
}
# The Drones panel's UAV2 and its row 5 (UAV2's first free NAV_WAYPOINT) made current. The selector's list is
# opened and closed again; the arrow key then picks the next drone.
uav2_row5() {
  widget droneSelector
  sleep 0.5
  xdotool key Escape
  sleep 0.3
  xdotool key Down
  until_probe '[ "$(P text droneSelector)" = UAV2 ]'
  widget droneRows
  xdotool key --clearmodifiers ctrl+Home
  for _ in 1 2 3 4 5; do xdotool key Down; done
}
edit_cell() {  # the current cell of the focused table: F2, the text, Enter
  xdotool key F2
  xdotool key --clearmodifiers ctrl+a
  xdotool type --delay 5 "$1"
  xdotool key Return
}
# A mission file's field name in what the app says: snake_case with a unit suffix, a dotted key, report.json.
field_names() { grep -oE '\b[a-z]+(_[a-z0-9]+)*_(m|s|deg|mps|pct|amsl_m)\b|\b[a-z_]+\.[a-z_]+_[a-z_]+\b|report\.json|vertical_datum' || true; }
check_words() {  # $1: where; stdin: the text
  local found
  found=$(field_names | sort -u | tr '\n' ' ')
  if [ -n "$found" ]; then say "DEFECT: $1 names mission-file fields the app does not show: $found"; defects=$((defects + 1)); fi
}
defects=0
verdict() { refresh; P get plan; }

step="1 File > New mission from image, the box accepted"
start_app
refresh
xdotool key --clearmodifiers ctrl+shift+n
file_dialog "New mission from an image" "$tile"
until_probe '[ "$(P get file)" = "" ] && [ "$(P screen 40 40)" != "$(P screen 0 0)" ]'
widget zoomFit
shot 1-new-from-image

step="2 take-off and landing with their tools"
read -r x y < <(P screen 4 20)
widget "button:Take-off"
click_at "$x" "$y"
read -r x y < <(P screen 36 20)
widget "button:Landing"
click_at "$x" "$y"
widget "button:Select"
until_probe '[ "$(P place takeoff | cut -c1-6)" != "0 0" ] && [ "$(P place landing | cut -c1-6)" != "0 0" ]'

step="3 five obstacles on crowns, radii and heights typed in the table"
# Crown centres read off the tile (metres east, north of its south-west corner) and what the operator types.
crowns=("6.5 31" "18 23" "22 18" "28 14" "8.5 10")
radii=(2 1.8 2.2 1.6 2)
heights=(9 11 12 8 10)
widget "button:Obstacle"
for en in "${crowns[@]}"; do
  read -r x y < <(P screen $en)
  click_at "$x" "$y"
done
widget "button:Select"
until_probe '[ "$(P count obstacles)" = 5 ]'
widget obstacleTable
xdotool key --clearmodifiers ctrl+Home
xdotool key Right Right Right   # Name, Latitude, Longitude, Radius m
for i in 0 1 2 3 4; do
  edit_cell "${radii[$i]}"
  xdotool key Right
  edit_cell "${heights[$i]}"
  xdotool key Left Down
done
refresh
P get plan >/dev/null
shot 2-obstacles

step="4 Mission settings: cruise speed; the Drones panel: endurance"
widget "tab:Mission settings"
widget "tab:settingsPages/Flight"
widget cruiseSpeed
xdotool key --clearmodifiers ctrl+a
xdotool type --delay 5 "1.5"
xdotool key Tab
until_probe 'P text cruiseSpeed | grep -q "^1[.,]50"'
shot 3-settings-flight
widget "tab:Drones"
widget enduranceMin
xdotool key --clearmodifiers ctrl+a
xdotool type --delay 5 "12"
xdotool key Tab
until_probe 'P text enduranceMin | grep -q "^12"'

step="5 Plan"
xdotool key --clearmodifiers ctrl+p
polls=6000 until_probe '[ "$(P count waypoints)" -gt 2 ] && [ -n "$(P get plan)" ]'
planned=$(P get plan)
say "planned: $planned"
check_words "the verdict" <<<"$planned"
widget "tab:Results"
shot 4-planned

step="6 UAV2's row 5 given an altitude of 4.80 m in the Drones panel"
widget "tab:Drones"
uav2_row5
xdotool key Right Right                          # Row, Command, Alt m
edit_cell "4.8"
until_probe 'P get plan | grep -q "^Edited by hand"'
edited=$(P get plan)
say "edited: $edited"
check_words "the edited plan's verdict" <<<"$edited"
shot 5-edited

step="7 Undo, Redo"
xdotool key --clearmodifiers ctrl+z
until_probe '! P get plan | grep -q "^Edited by hand"'
[ "$(P get plan)" = "$planned" ] || fail "Undo did not bring back the plan as planned"
xdotool key --clearmodifiers ctrl+y
sleep 1
if P get plan >/dev/null && refresh && P get plan | grep -q "^Edited by hand"; then
  say "Ctrl+Y redid the edit"
  xdotool key --clearmodifiers ctrl+z
  until_probe '! P get plan | grep -q "^Edited by hand"'
else
  say "DEFECT: Ctrl+Y (Mission Planner's redo) does not redo (Ctrl+Shift+Z does)"
  defects=$((defects + 1))
fi
xdotool key --clearmodifiers ctrl+shift+z
until_probe 'P get plan | grep -q "^Edited by hand"'

step="8 Save As, quit"
out="$work/missions"
mkdir -p "$out"
saved="$out/osbs"
xdotool key --clearmodifiers ctrl+shift+s
file_dialog "Save mission as" "$saved"
until_probe '[ "$(P get file)" = "$saved.mission.json" ]'
python3 - "$saved.mission.json" <<'EOF' || fail "the saved mission does not hold what was typed"
import json, sys
m = json.load(open(sys.argv[1]))
r = [o["radius_m"] for o in m["obstacles"]]
h = [o["height_m"] for o in m["obstacles"]]
assert r == [2, 1.8, 2.2, 1.6, 2], r
assert h == [9, 11, 12, 8, 10], h
assert m["flight"]["cruise_speed_mps"] == 1.5, m["flight"]
assert m["flight"]["endurance_s"] == 720, m["flight"]
assert m["plan"]["edited_by_hand"], m["plan"]
EOF
xdotool key --clearmodifiers ctrl+q
for _ in $(seq 600); do kill -0 "$app_pid" 2>/dev/null || break; sleep 0.05; done
kill -0 "$app_pid" 2>/dev/null && fail "the app did not quit (did it ask about unsaved changes?)"

step="9 start again, File > Open Recent"
start_app
widget "menu:File"
sleep 0.5
xdotool key Down Down Down Down   # New, Open..., New mission from image..., Open Recent
xdotool key Right                 # its list, the last mission saved first
sleep 0.3
xdotool key Return
until_probe '[ "$(P get file)" = "$saved.mission.json" ] && [ "$(P count obstacles)" = 5 ] && [ -n "$(P get plan)" ]'
reopened=$(P get plan)
say "reopened: $reopened"
echo "$reopened" | grep -q "^Edited by hand. Saved with the mission and judged again on opening" || fail "the edited plan did not come back"
check_words "the reopened plan's verdict" <<<"$reopened"
widget "tab:Drones"
uav2_row5
shot 6-reopened

step="10 Export with a start time"
exp="$work/export"
start=$(date -u -d "+15 min" +%H:%M:00)
xdotool key --clearmodifiers ctrl+e
timeout 60 xdotool search --sync --onlyvisible --name "Export" >/dev/null || fail "no Export dialog"
refresh
read -r x y < <(P widget exportStart) || fail "the Export dialog has no start time"
read -r sx _ < <(python3 -c "import json; w=json.load(open('$probe'))['widgets']['exportStart']; print(w['x'] + 8, 0)")
# A click on the hours selects them; each section, once typed whole, hands on to the next: six digits, no ':'
# (a ':' typed after the hours skips the minutes).
xdotool mousemove --sync "$sx" "$y" click 1
xdotool type --delay 40 "${start//:/}"
until_probe 'python3 -c "import json,sys; p=json.load(open(\"$probe\")); sys.exit(0 if any(c.get(\"text\")==\"$start\" for c in p[\"dialog\"]) else 1)"'
widget exportFolder
xdotool key --clearmodifiers ctrl+a
xdotool type --delay 5 "$exp"
until_probe '[ "$(P text exportFolder)" = "$exp" ]'
refresh
if read -r x y < <(P indicator exportOverride); then
  say "DEFECT: the export asks for the override: the plan is not ready to fly"
  defects=$((defects + 1))
  click_at "$x" "$y"
fi
until_probe 'P enabled exportOk'
shot 7-export
widget exportOk
wait_gone "Export"
# The folder is written as one change after the dialog closes: MANIFEST.txt comes last.
for _ in $(seq 600); do [ -s "$exp/MANIFEST.txt" ] && break; sleep 0.05; done
[ -s "$exp/MANIFEST.txt" ] || fail "nothing was exported to $exp"
refresh
for d in UAV1 UAV2 UAV3; do
  for f in "$exp/$d.waypoints" "$exp/$d.plan"; do [ -s "$f" ] || fail "$f was not written"; done
  # The start in the drone's NAV_DELAY (93): param 2 the hour, 3 the minute, 4 the second (UTC).
  awk -v h="${start:0:2}" -v m="${start:3:2}" '$4 == 93 && $6 + 0 == h + 0 && $7 + 0 == m + 0 { ok = 1 } END { exit !ok }' "$exp/$d.waypoints" \
    || fail "$d.waypoints does not wait for the start $start"
done
check="python3 $src/tools/check_mission_files.py"
for reader in qgc mp pymavlink; do
  $check --ours --reader $reader "$exp"/UAV?.waypoints >/dev/null || fail "the .waypoints fail $reader's rules"
done
$check --ours --reader all "$exp"/UAV?.plan >/dev/null || fail "the .plan files fail a reader's rules"
say "exported to $exp: $(cd "$exp" && ls | tr '\n' ' ')"
say "all steps passed; $defects defect(s) noted above"
