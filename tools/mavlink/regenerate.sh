#!/usr/bin/env bash
# Regenerates planner/interop/MavCmdTable.inc from the transcriptions beside this script (see each file's comment
# for where its entries were read).
set -euo pipefail
cd "$(dirname "$0")/../.."
python3 tools/gen_mav_cmd_table.py \
  --source "mavlink/mavlink message_definitions/v1.0/common.xml at commit 0014eb4b9a5093eb45f6787a9de93a34b9a59cc4 (<version>3</version>, dialect 0), transcribed in tools/mavlink/common-0014eb4b-mav_cmd.xml (value, name, hasLocation, isDestination, read through code search; 198 and 420 carry no attributes and are false)." \
  --source "mavlink/mavlink message_definitions/v1.0/development.xml (<version>0</version>, dialect 0), transcribed in tools/mavlink/development-mav_cmd.xml: its MAV_CMD enum at commit 0028d7713fd5e8c806e718d23861b3d0d923ec0d (no entry with a location), and NAV_ARC_WAYPOINT (36), whose XML entry none of the versions read through code search holds: its hasLocation/isDestination follow its params 5-7 (Latitude, Longitude, Altitude of the arc's end point) as MAVLink's generated headers give them. That file says how." \
  --source "Regenerate with tools/mavlink/regenerate.sh." \
  tools/mavlink/common-0014eb4b-mav_cmd.xml \
  --dialect development tools/mavlink/development-mav_cmd.xml --locations-only \
  > planner/interop/MavCmdTable.inc
