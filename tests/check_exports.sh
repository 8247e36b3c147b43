#!/usr/bin/env bash
# Plans the sample mission in each altitude frame, with and without a cruise speed, and holds every exported
# .waypoints and .plan against each reader's rules (tools/check_mission_files.py, written from each reader's
# source). MAVSDK's Mission Planner importer is known to misread every .waypoints (it uploads row 0 as a
# waypoint, and in frame 10 sends unscaled positions): the checker must say exactly that, and the .plan must
# pass it. The checkers must also reject the malformed fixtures.
set -euo pipefail
cli=$1
src=$(cd "$(dirname "$0")/.." && pwd)
check="python3 $src/tools/check_mission_files.py"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
n=0
for frame in relative absolute terrain; do
  for speed in "" 1.5; do  # fractional: it goes in the DO_CHANGE_SPEED items (a faster formation is not ready to fly)
    dir="$out/$frame${speed:+-speed}"
    args=(plan "$src/maps/orchard.mission.json" --out "$dir" --altitude-frame $frame --iterations 20 --quiet --start-utc 12:00:00)
    [ -n "$speed" ] && args+=(--speed "$speed")
    # The absolute frame needs the site's elevation: the sample states it (terrain.datum_amsl_m or a DEM datum).
    "$cli" "${args[@]}"
    $check --ours --reader qgc "$dir"/*.waypoints
    $check --reader mp "$dir"/*.waypoints
    $check --reader pymavlink "$dir"/*.waypoints
    $check --ours --reader all "$dir"/*.plan
    # MAVSDK and .waypoints: row 0 always, unscaled positions in frame 10 (every row but home and DO_CHANGE_SPEED).
    for f in "$dir"/*.waypoints; do
      report=$($check --reader mavsdk "$f" || true)
      echo "$report" | grep -q "row 0 (home), is uploaded as a mission item" || { echo "$f: MAVSDK's row-0 reading not reported"; exit 1; }
      unscaled=$(echo "$report" | grep -c "not scaled by 1e7" || true)
      if [ "$frame" = terrain ]; then [ "$unscaled" -gt 0 ] || { echo "$f: frame 10 scaling not reported"; exit 1; }
      else [ "$unscaled" -eq 0 ] || { echo "$f: unscaled positions reported outside frame 10"; exit 1; }; fi
    done
    # Every leg's own (fractional) ground speed is in a DO_CHANGE_SPEED row (p1 = 1) before its NAV_WAYPOINT: every
    # waypoint but the first, the drone's slot over its take-off spot; the start is a NAV_DELAY (93) to 12:00:00.
    for f in "$dir"/*.waypoints; do
      speeds=$(grep -cP "^\d+\t0\t3\t178\t1\.00000000\t\d+\.\d{8}\t" "$f" || true)
      waypoints=$(grep -cP "^\d+\t0\t\d+\t16\t" "$f" || true)
      [ "$speeds" -eq $((waypoints - 1)) ] && [ "$speeds" -gt 0 ] || { echo "$f: $speeds DO_CHANGE_SPEED rows for $waypoints waypoints"; exit 1; }
      grep -qP "^3\t0\t3\t93\t-1\.00000000\t12\.00000000\t0\.00000000\t0\.00000000\t" "$f" || { echo "$f: no start NAV_DELAY to 12:00:00 in row 3"; exit 1; }
    done
    n=$((n + 1))
  done
done
# The checkers reject what the readers reject.
for r in qgc mp pymavlink mavsdk; do
  if $check --reader $r "$src"/tests/fixtures/interop-bad/{wrong_header,short_row,text_in_command}.waypoints > /dev/null; then
    echo "the $r checker accepted malformed files"; exit 1
  fi
done
if $check --reader mp "$src/tests/fixtures/interop-cases/fractional_speed_header.plan" > /dev/null; then
  echo "the Mission Planner checker accepted a fractional cruiseSpeed"; exit 1
fi
$check --reader qgc "$src/tests/fixtures/interop-cases/fractional_speed_header.plan" > /dev/null || { echo "QGC reads a fractional cruiseSpeed"; exit 1; }
# And the checkers are no stricter than the readers on files those programs wrote themselves (../shared/interop).
shared="${FP_SHARED_DIR:-$src/../shared}/interop"
if [ -d "$shared" ]; then
  for r in qgc mp pymavlink; do $check --reader $r "$shared"/*.txt "$shared"/*.waypoints > /dev/null || { echo "the $r checker refuses a real file"; exit 1; }; done
  for r in qgc mavsdk; do $check --reader $r "$shared"/*.plan > /dev/null || { echo "the $r checker refuses MAVSDK's sample plan"; exit 1; }; done
fi
echo "$n exports checked against QGroundControl, Mission Planner, pymavlink and MAVSDK"
if [ ! -d "$shared" ]; then
  # Reported as skipped (ctest's SKIP_RETURN_CODE), not passed; on CI, which has ../shared, a failure.
  [ -n "${FP_REQUIRE_SHARED:-}" ] && { echo "FAIL: $shared is absent and FP_REQUIRE_SHARED says this machine has it"; exit 1; }
  echo "SKIP: $shared is absent; the checkers were not tried on real ground-station files"
  exit 77
fi
