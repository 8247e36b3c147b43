#!/usr/bin/env bash
# The picture of Mission > Fetch imagery in docs/user-guide.md: the app on the bundled sample mission at 1280x800
# under Xvfb and matchbox (as tools/clickthrough.sh), the dialog opened from the Mission menu with a URL template
# and zoom remembered from an earlier fetch (QSettings), the box the mission's, the tile count shown; nothing is
# fetched.
#
# Usage: tools/fetch-imagery-screenshot.sh [BUILD_DIR] [OUT.png]
#   OUT defaults to docs/img/fetch-imagery-dialog.png. FP_SHOT_HOME (default: a fresh temporary folder) is the
#   operator's home: the mission is copied to $FP_SHOT_HOME/orchard/ and the tile cache shown is under it
#   (the guide's picture used /tmp/operator). Exits 77 without Xvfb, xdotool, ImageMagick or matchbox.
set -euo pipefail
me=fetch-imagery-screenshot
src=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$src/build}" && pwd)
out=${2:-$src/docs/img/fetch-imagery-dialog.png}
app="$build/app/formation-planner"
. "$src/tools/lib/xsession.sh"
xsession_require Xvfb xdotool xprop import convert matchbox-window-manager
[ -x "$app" ] || { echo "fetch-imagery-screenshot: $app is not built" >&2; exit 1; }

home=${FP_SHOT_HOME:-$work/operator}
mkdir -p "$home/orchard"
cp "$src"/maps/orchard.mission.json "$src"/maps/orchard-ortho.tif "$src"/maps/orchard-dem.tif "$home/orchard/"

xsession_begin
export HOME="$home" XDG_CONFIG_HOME="$work/config" XDG_DATA_HOME="$work/data" XDG_CACHE_HOME="$home/.cache"
mkdir -p "$XDG_CONFIG_HOME/FormationPlanner" "$XDG_DATA_HOME" "$XDG_CACHE_HOME"
# What an earlier fetch left remembered: the URL template and the zoom.
printf '[fetchImagery]\nurlTemplate=https://tiles.example.com/{z}/{x}/{y}.jpg\nzoom=19\n' \
  >"$XDG_CONFIG_HOME/FormationPlanner/formation-planner.conf"
xsession_wm
"$app" "$home/orchard/orchard.mission.json" >"$work/app.log" 2>&1 &
pids+=($!)
timeout 60 xdotool search --sync --onlyvisible --name "Formation Planner" >/dev/null
sleep 3  # the first frames of the map and the 3D view
# Mission > Fetch imagery... (the menu clicked, then its mnemonic).
xdotool mousemove 148 8 click 1
sleep 1
xdotool key f
timeout 30 xdotool search --sync --onlyvisible --name "Fetch imagery" >/dev/null
sleep 1
import -window root "$work/shot.png"
convert "$work/shot.png" PNG8:"$out"
echo "wrote $out"
