#!/usr/bin/env bash
# The app driven as an operator drives it, on a real X server (Xvfb) with xdotool: a new mission from the
# shared real tile (../shared/maps/OSBS_029.tif, never copied into the repo), take-off and landing typed, five
# obstacles clicked, a line formation, Plan, a waypoint dragged, Export, Save, and the mission reopened. Takes a
# screenshot at each step (the user guide's pictures) and checks the exported files with tools/check_qgc_wpl.py.
#
#   bash tools/clickthrough.sh [OUT_DIR]        (after bash tools/build.sh; OUT_DIR defaults to a temp folder)
#   FP_GUIDE_IMAGES=1 bash tools/clickthrough.sh   also copies the screenshots to docs/img/guide-*.png
#
# The coordinates below are for the layout a new user gets on a 1600 x 1000 screen (a clean settings folder).
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
tile=${FP_TILE:-$repo/../shared/maps/OSBS_029.tif}
app=$repo/build/app/formation-planner
out=${1:-$(mktemp -d)}
mkdir -p "$out"
out=$(cd "$out" && pwd)
[ -f "$tile" ] || { echo "clickthrough: $tile not found (it is in ../shared beside the repository)" >&2; exit 1; }
[ -x "$app" ] || { echo "clickthrough: build the app first (bash tools/build.sh)" >&2; exit 1; }

# A display of our own and a clean settings folder (the default layout).
display=:$((90 + RANDOM % 100))
Xvfb "$display" -screen 0 1600x1000x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
export DISPLAY=$display XDG_CONFIG_HOME=$out/config XDG_DATA_HOME=$out/data QT_QPA_PLATFORM=xcb
cleanup() { [ -n "${appPid:-}" ] && kill "$appPid" 2>/dev/null; kill "$xvfb" 2>/dev/null; }
trap cleanup EXIT
sleep 1

step=0
shot() {  # shot NAME: the whole screen as the operator sees it
    step=$((step + 1))
    sleep "${2:-0.6}"
    import -window root "$out/$(printf '%02d' $step)-$1.png"
    echo "clickthrough: $(printf '%02d' $step) $1"
}
key() { xdotool key --clearmodifiers "$@"; sleep 0.3; }
typeText() { xdotool type --delay 15 "$1"; sleep 0.3; }
click() { xdotool mousemove "$1" "$2" click 1; sleep 0.4; }
rightClick() { xdotool mousemove "$1" "$2" click 3; sleep 0.5; }
dragFromTo() {  # x0 y0 x1 y1, in steps as a hand moves
    xdotool mousemove "$1" "$2" mousedown 1
    for i in 1 2 3 4 5 6 7 8; do
        xdotool mousemove $(( $1 + ($3 - $1) * i / 8 )) $(( $2 + ($4 - $2) * i / 8 )); sleep 0.05
    done
    xdotool mouseup 1; sleep 0.5
}

"$app" >"$out/app.log" 2>&1 &
appPid=$!
for _ in $(seq 50); do xdotool search --name "Formation Planner" >/dev/null 2>&1 && break; sleep 0.2; done
win=$(xdotool search --name "Formation Planner" | head -1)
xdotool windowmove "$win" 0 0 windowsize "$win" 1600 1000
sleep 1
shot empty-mission 1

# 1. New mission from the image (File > New mission from image, Ctrl+Shift+N), path typed in the file dialog.
xdotool mousemove 800 500
key ctrl+shift+n
sleep 1
typeText "$tile"
key Return
shot new-from-image 1.5
