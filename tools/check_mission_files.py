#!/usr/bin/env python3
"""Independent checkers of mission files, one per reader, each written from that reader's own source (another
language and another reading than the C++ writer, so a bug in one is not certified by the other).

  --reader qgc        QGroundControl (mavlink/qgroundcontrol)
  --reader mp         Mission Planner (ArduPilot/MissionPlanner)
  --reader pymavlink  pymavlink / MAVProxy (ArduPilot/pymavlink)
  --reader mavsdk     MAVSDK's mission_raw importer (mavlink/MAVSDK)
  --reader all        every one of them (the default)
  --ours              also the planner's own promises (LF only, 8 decimals, home row in frame 0, TAKEOFF
                      second, LAND last, integers written as integers)

Each rule names the file (and the commit read) it comes from. A rule is one of:
  fails     the reader refuses the file, or part of it, or throws;
  misreads  the reader takes it without complaint but reads another value than the file means.
Both are problems here: a file this project writes must be read as written by every reader.

Usage: check_mission_files.py [--reader R] [--ours] FILE... ; exit 0 when every file passes, 1 otherwise.
"""
import json
import math
import re
import sys

INT = re.compile(r"^-?[0-9]+$")
UINT = re.compile(r"^[0-9]+$")
DEC8 = re.compile(r"^-?[0-9]+\.[0-9]{8}$")
# MAV_FRAME values of common.xml (mavlink/mavlink message_definitions/v1.0/common.xml, 0014eb4b).
FRAMES = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}
GLOBAL_SCALED_BY_MAVSDK = {0, 5, 3, 6}


def is_float(text):
    try:
        return math.isfinite(float(text))
    except ValueError:
        return False


def text_lines(data):
    text = data.decode("utf-8", errors="replace")
    lines = text.split("\n")
    terminated = bool(lines) and lines[-1] == ""
    if terminated:
        lines.pop()
    return [l[:-1] if l.endswith("\r") else l for l in lines], terminated


# ---------------------------------------------------------------------------------------------- QGC WPL 110

def wpl_qgc(lines):
    """QGroundControl: MissionController::_loadTextMissionFile (src/MissionManager/MissionController.cc) and
    MissionItem::load(QTextStream&) (src/MissionManager/MissionItem.cc, commit 00f162c0ff61489f3079d32f5b82b671ca43ff3d).
    Header: the first line split on ' ' is exactly QGC, WPL, 110 (or 120). Every following line, to the end of the
    stream, is split on TAB and must have exactly 12 fields, else 'The mission file is corrupted' (so a blank or
    comment line fails). Fields are read with QString::toInt/toDouble, which give 0 for text they cannot read."""
    p = []
    if not lines or lines[0].split(" ") not in (["QGC", "WPL", "110"], ["QGC", "WPL", "120"]):
        return ["qgc fails: line 1 is not the header 'QGC WPL 110' (MissionController::_loadTextMissionFile)"]
    for n, line in enumerate(lines[1:], start=2):
        f = line.split("\t")
        if len(f) != 12:
            p.append(f"qgc fails: line {n} has {len(f)} TAB-separated fields, not 12 (MissionItem::load)")
            continue
        for c in (0, 1, 2, 3, 11):
            if not INT.match(f[c]):
                p.append(f"qgc misreads: line {n} field {c + 1} '{f[c]}' is read by QString::toInt as 0")
        for c in range(4, 11):
            if not is_float(f[c]):
                p.append(f"qgc misreads: line {n} field {c + 1} '{f[c]}' is read by QString::toDouble as 0")
    return p


def wpl_mp(lines):
    """Mission Planner: WaypointFile.ReadWaypointFile (ExtLibs/Utilities/MissionFile.cs, commit
    403428d6594ab076e5632d85210955630b2d867e). Header must contain 'QGC WPL'. Lines starting '#' are skipped; a
    line is split on TAB, space and comma (empty parts removed) and a line of 9 parts or fewer is skipped
    silently. If the first row's index is not '0' a blank home is inserted before it. frame: int.Parse;
    command: Enum.Parse(MAV_CMD) of the text (a whole number); params, lat, lon, alt: float/double.Parse with the
    invariant culture; a row that throws is reported 'Line invalid' and dropped. AUTOCONTINUE is not read."""
    p = []
    if not lines or "QGC WPL" not in lines[0]:
        return ["mp fails: the header does not contain 'QGC WPL' (WaypointFile.ReadWaypointFile)"]
    first = True
    for n, line in enumerate(lines[1:], start=2):
        if line.startswith("#"):
            continue
        f = [x for x in re.split(r"[\t ,]", line) if x != ""]
        if len(f) <= 9:
            p.append(f"mp misreads: line {n} has {len(f)} fields and is skipped without a word")
            continue
        if first and f[0] != "0":
            p.append(f"mp misreads: the first row's index is '{f[0]}', so a blank home is inserted before it")
        first = False
        if not INT.match(f[2]) or not INT.match(f[3]):
            p.append(f"mp fails: line {n} frame '{f[2]}' or command '{f[3]}' is not a whole number (int.Parse, Enum.Parse)")
        for c in (4, 5, 6, 7, 8, 9, 10):
            if c < len(f) and not is_float(f[c]):
                p.append(f"mp fails: line {n} field {c + 1} '{f[c]}' does not parse as a number (double.Parse)")
    return p


def wpl_pymavlink(lines):
    """pymavlink: MAVWPList.load / _read_waypoints_v110 (mavwp.py, ArduPilot/pymavlink commit
    44c6baf746eeb075906887f760fc50ed78f801f1). The first line must start 'QGC WPL 110'; lines starting '#' are
    comments, blank lines are skipped; a line is split on white space and must have exactly 12 values, else
    MAVWPError; int() on index, current, frame, command, autocontinue (int('1.0') raises), float() on the rest."""
    p = []
    if not lines or not lines[0].startswith("QGC WPL 110"):
        return ["pymavlink fails: the first line does not start with 'QGC WPL 110' (MAVWPList.load)"]
    for n, line in enumerate(lines[1:], start=2):
        if line.startswith("#") or not line.strip():
            continue
        a = line.split()
        if len(a) != 12:
            p.append(f"pymavlink fails: line {n} has {len(a)} values, not 12 (MAVWPError)")
            continue
        for c in (0, 1, 2, 3, 11):
            if not INT.match(a[c]):
                p.append(f"pymavlink fails: line {n} value {c + 1} '{a[c]}': int() raises")
        for c in range(4, 11):
            try:
                float(a[c])
            except ValueError:
                p.append(f"pymavlink fails: line {n} value {c + 1} '{a[c]}': float() raises")
    return p


def wpl_mavsdk(lines):
    """MAVSDK: MissionImport::parse_mission_planner / parse_mission_planner_line
    (src/mavsdk/plugins/mission_raw/mission_import.cpp, mavlink/MAVSDK at dc919d02e373e7cac9c1498d8effaecdca3b52ee).
    Every row is uploaded as a mission item, row 0 included (for ArduPilot a home copied from row 0 is put
    before it, so row 0 is flown as a waypoint); a line must have exactly 12 TAB fields, the integer fields read
    whole by strtoul (no sign); x, y are scaled by 1e7 only in frames 0, 3, 5, 6: in frame 10 a latitude of
    12.23 is sent as 12 (1.2e-6 degrees), a point in the Gulf of Guinea."""
    p = []
    if not lines or not lines[0].strip().startswith("QGC WPL"):
        return ["mavsdk fails: not the Mission Planner format (is_mission_planner_format)"]
    rows = 0
    for n, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        f = line.split("\t")
        if len(f) != 12:
            p.append(f"mavsdk fails: line {n} has {len(f)} TAB fields, not 12 (parse_mission_planner_line)")
            continue
        for c in (0, 1, 2, 3, 11):
            if not UINT.match(f[c]):
                p.append(f"mavsdk fails: line {n} field {c + 1} '{f[c]}' is not read whole by strtoul")
        if rows == 0:
            p.append(f"mavsdk misreads: line {n}, row 0 (home), is uploaded as a mission item and flown as a waypoint")
        if UINT.match(f[2]) and int(f[2]) not in GLOBAL_SCALED_BY_MAVSDK and is_float(f[8]) and float(f[8]) != 0:
            p.append(f"mavsdk misreads: line {n} is in frame {f[2]}: its latitude and longitude are not scaled by 1e7")
        rows += 1
    return p


def wpl_ours(data, lines, terminated):
    p = []
    if b"\r" in data:
        p.append("ours: CR found: the planner writes LF line ends")
    if not terminated:
        p.append("ours: the last line is not terminated")
    rows = []
    for n, line in enumerate(lines[1:], start=2):
        f = line.split("\t")
        if len(f) != 12:
            p.append(f"ours: line {n} is not 12 TAB fields")
            continue
        if not (DEC8.match(f[8]) and DEC8.match(f[9])):
            p.append(f"ours: line {n}: latitude and longitude need 8 decimals")
        if not all(INT.match(f[c]) for c in (0, 1, 2, 3, 11)):
            p.append(f"ours: line {n}: integer columns written as integers")
            continue
        seq, cur, frame, cmd, auto = (int(f[c]) for c in (0, 1, 2, 3, 11))
        if seq != len(rows):
            p.append(f"ours: line {n}: index {seq}, expected {len(rows)}")
        if cur not in (0, 1) or auto not in (0, 1):
            p.append(f"ours: line {n}: CURRENT and AUTOCONTINUE must be 0 or 1")
        if frame not in FRAMES:
            p.append(f"ours: line {n}: frame {frame} is not a MAVLink frame")
        lat, lon = float(f[8]), float(f[9])
        if abs(lat) > 90 or abs(lon) > 180:
            p.append(f"ours: line {n}: position {lat}, {lon} is not on Earth")
        rows.append((seq, frame, cmd))
    if rows:
        if rows[0][1] != 0 or rows[0][2] != 16:
            p.append("ours: row 0 is not a home row (NAV_WAYPOINT 16 in frame 0)")
        if len(rows) < 3 or rows[1][2] != 22 or rows[-1][2] != 21:
            p.append("ours: expected TAKEOFF (22) second and LAND (21) last")
    return p


# ---------------------------------------------------------------------------------------------- .plan

def is_num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def is_int(v):
    return isinstance(v, int) and not isinstance(v, bool)


def plan_qgc(plan):
    """QGroundControl: PlanMasterController::loadFromFile (fileType 'Plan', version 1), MissionController::
    _loadJsonMissionFileV2 (mission version 2, plannedHomePosition [lat, lon, alt]), MissionItem::load(json)
    (src/MissionManager/MissionItem.cc, commit 00f162c0ff61489f3079d32f5b82b671ca43ff3d: type, frame, command,
    params, autoContinue required with JSON types String, Double, Double, Array, Bool; params of 7, or 4 and a
    'coordinate' of 3 (never both: a coordinate is appended to params); params 1..4 a number or null),
    SimpleMissionItem::load (AltitudeMode, Altitude, AMSLAltAboveTerrain all three or none, numbers; JsonHelper
    ::validateKeyTypes takes null for a number), GeoFenceController (geoFence version 2: polygons with inclusion
    and 3+ vertices, circles with a centre and a radius), RallyPointController (rallyPoints version 2)."""
    p = []
    if plan.get("fileType") != "Plan":
        p.append("qgc fails: fileType is not 'Plan'")
    if not is_num(plan.get("version")) or plan.get("version") != 1:
        p.append("qgc fails: version must be 1")
    mission = plan.get("mission")
    if not isinstance(mission, dict):
        return p + ["qgc fails: no mission object"]
    if mission.get("version") != 2:
        p.append("qgc fails: mission version must be 2")
    home = mission.get("plannedHomePosition")
    if not (isinstance(home, list) and len(home) == 3 and all(is_num(v) for v in home)):
        p.append("qgc fails: plannedHomePosition must be [lat, lon, alt]")
    items = mission.get("items")
    if not isinstance(items, list):
        return p + ["qgc fails: mission items must be a list"]
    for i, item in enumerate(items):
        if not isinstance(item, dict) or item.get("type") not in ("SimpleItem", "ComplexItem"):
            p.append(f"qgc fails: item {i}: type is not SimpleItem or ComplexItem")
            continue
        if item["type"] != "SimpleItem":
            continue
        if not is_num(item.get("command")) or not is_num(item.get("frame")):
            p.append(f"qgc fails: item {i}: command and frame must be numbers")
        if not isinstance(item.get("autoContinue"), bool):
            p.append(f"qgc fails: item {i}: autoContinue must be true or false")
        params = item.get("params")
        if not isinstance(params, list):
            p.append(f"qgc fails: item {i}: params must be a list")
            continue
        count = len(params) + (3 if "coordinate" in item else 0)
        if count != 7:
            p.append(f"qgc fails: item {i}: params (with any coordinate) hold {count} values, not 7")
        if not all(v is None or is_num(v) for v in params[:4]):
            p.append(f"qgc fails: item {i}: params 1..4 must be numbers or null")
        keys = [k for k in ("AltitudeMode", "Altitude", "AMSLAltAboveTerrain") if k in item]
        if keys and (len(keys) != 3 or not all(item[k] is None or is_num(item[k]) for k in keys)):
            p.append(f"qgc fails: item {i}: AltitudeMode, Altitude, AMSLAltAboveTerrain go together, as numbers")
    fence = plan.get("geoFence", {})
    if fence.get("version") != 2:
        p.append("qgc fails: geoFence must be version 2")
    for i, poly in enumerate(fence.get("polygons", [])):
        if not isinstance(poly.get("inclusion"), bool) or len(poly.get("polygon", [])) < 3:
            p.append(f"qgc fails: fence polygon {i}: needs inclusion and at least 3 vertices")
    for i, c in enumerate(fence.get("circles", [])):
        circle = c.get("circle", {})
        if not isinstance(c.get("inclusion"), bool) or len(circle.get("center", [])) != 2 or not circle.get("radius", 0) > 0:
            p.append(f"qgc fails: fence circle {i}: needs inclusion, a centre and a radius > 0")
    if plan.get("rallyPoints", {}).get("version") != 2:
        p.append("qgc fails: rallyPoints must be version 2")
    return p


def plan_mp(plan):
    """Mission Planner: MissionFile.ReadFile -> JsonConvert.DeserializeObject<RootObject> into the typed classes of
    ExtLibs/Utilities/MissionFile.cs (commit 699bcb9ba1b17e835b83f15927d8842b3a7fab2a, and the later one whose
    Item.params is List<double?>). Newtonsoft throws, and nothing loads, when a JSON value does not fit the type:
    int fields (RootObject.version; Mission.cruiseSpeed, firmwareType, hoverSpeed, vehicleType, version;
    Item.command, doJumpId, frame; GeoFence/Circle/Polygon/RallyPoints version) need a JSON integer (5.0 throws);
    bool fields (autoContinue, inclusion) true/false; List<double> (plannedHomePosition, circle centre, polygon
    vertices, rally points) numbers only; Item.params List<double> before List<double?>: no null."""
    p = []
    def need_int(obj, key, where):
        if key in obj and not is_int(obj[key]):
            p.append(f"mp fails: {where}{key} = {json.dumps(obj[key])} is not a JSON integer (int in MissionFile.cs)")
    need_int(plan, "version", "")
    mission = plan.get("mission", {})
    if not isinstance(mission, dict):
        return p + ["mp fails: mission is not an object"]
    for k in ("cruiseSpeed", "firmwareType", "hoverSpeed", "vehicleType", "version"):
        need_int(mission, k, "mission.")
    home = mission.get("plannedHomePosition")
    if home is not None and not (isinstance(home, list) and all(is_num(v) for v in home) and len(home) >= 3):
        p.append("mp fails: plannedHomePosition must be 3 numbers (List<double>, [2] read as altitude)")
    for i, item in enumerate(mission.get("items", [])):
        for k in ("command", "doJumpId", "frame"):
            need_int(item, k, f"item {i} ")
        if "autoContinue" in item and not isinstance(item["autoContinue"], bool):
            p.append(f"mp fails: item {i} autoContinue is not true/false")
        params = item.get("params", [])
        if any(v is None for v in params):
            p.append(f"mp fails: item {i} params holds null (List<double> in Mission Planner before List<double?>)")
        if not all(v is None or is_num(v) for v in params):
            p.append(f"mp fails: item {i} params holds a value that is not a number")
        if item.get("type") == "SimpleItem" and len(params) < 7 and "coordinate" not in item:
            p.append(f"mp fails: item {i} has fewer than 7 params (Locationwp reads params[4..6])")
    fence = plan.get("geoFence", {})
    need_int(fence, "version", "geoFence.")
    for i, c in enumerate(fence.get("circles", [])):
        need_int(c, "version", f"circle {i} ")
        centre = c.get("circle", {}).get("center", [])
        if not all(is_num(v) for v in centre) or not is_num(c.get("circle", {}).get("radius", 0)):
            p.append(f"mp fails: circle {i} centre/radius must be numbers")
    for i, poly in enumerate(fence.get("polygons", [])):
        need_int(poly, "version", f"polygon {i} ")
        if not all(isinstance(v, list) and all(is_num(x) for x in v) for v in poly.get("polygon", [])):
            p.append(f"mp fails: polygon {i} vertices must be numbers")
    need_int(plan.get("rallyPoints", {}), "version", "rallyPoints.")
    return p


def plan_mavsdk(plan):
    """MAVSDK: MissionImport::parse_json (src/mavsdk/plugins/mission_raw/mission_import.cpp, mavlink/MAVSDK commit
    22b9d1b840842f9d923c9cee43f5e182932a60c7): version 1; mission present with version 2; every item's type
    SimpleItem or ComplexItem (else the import fails); a SimpleItem needs command, autoContinue, frame and a
    params array (params[0..6] read, a null becomes NaN, or 0 for x/y); for ArduPilot plannedHomePosition, when
    present, of 3 values becomes item 0; geoFence must be present with version 2 and rallyPoints present with
    version 2, or nothing is imported. x, y are scaled by 1e7 in every frame but 2 (MISSION)."""
    p = []
    if plan.get("version") != 1:
        p.append("mavsdk fails: version must be 1 (check_overall_version)")
    mission = plan.get("mission")
    if not isinstance(mission, dict) or mission.get("version") != 2:
        return p + ["mavsdk fails: mission must be present with version 2"]
    for i, item in enumerate(mission.get("items", [])):
        t = item.get("type")
        if t not in ("SimpleItem", "ComplexItem"):
            p.append(f"mavsdk fails: item {i} type {t!r} not understood")
            continue
        if t == "SimpleItem":
            if any(k not in item for k in ("command", "autoContinue", "frame", "params")) or not isinstance(item.get("params"), list):
                p.append(f"mavsdk fails: item {i} misses command, autoContinue, frame or a params array")
            elif len(item["params"]) < 7:
                p.append(f"mavsdk misreads: item {i} has {len(item['params'])} params; the rest are read as unset")
    home = mission.get("plannedHomePosition")
    if home is not None and not (isinstance(home, list) and len(home) == 3):
        p.append("mavsdk fails: plannedHomePosition must have 3 values")
    fence = plan.get("geoFence")
    if not isinstance(fence, dict) or fence.get("version") != 2:
        p.append("mavsdk fails: geoFence must be present with version 2 (import_geofence)")
    rally = plan.get("rallyPoints")
    if not isinstance(rally, dict) or rally.get("version") != 2:
        p.append("mavsdk fails: rallyPoints must be present with version 2 (import_rally_points)")
    return p


# ArduCopter's fence store on a board with 8 to 15 KB of storage (ArduPilot libraries/StorageManager/
# StorageManager.cpp, the Copter layout: 48 + 256 bytes of StorageFence). QGroundControl uploads every polygon vertex
# and every circle as one fence item (GeoFenceManager::sendToVehicle) and keeps no count of its own; the vehicle
# refuses the upload past max_items() = bytes / 8 (MissionItemProtocol::handle_mission_count, MAV_MISSION_NO_SPACE)
# and the whole fence past its bytes (AC_PolyFence_loader::write_fence, "Fence exceeds storage size"):
# fence_storage_space_required counts a 4-byte header, per polygon 1 type + 1 count + 8 a vertex, per circle 1 + 12,
# and write_eos_to_storage adds the end marker. docs/interop.md "The geofence an autopilot can hold".
FENCE_STORE_BYTES = 304


def plan_ours(plan):
    p = []
    mission = plan.get("mission", {})
    for i, item in enumerate(mission.get("items", [])):
        if item.get("type") != "SimpleItem" or len(item.get("params", [])) != 7 or "coordinate" in item:
            p.append(f"ours: item {i} is not a SimpleItem of 7 params")
    fence = plan.get("geoFence", {})
    polygons = [len(poly.get("polygon", [])) for poly in fence.get("polygons", [])]
    circles = len(fence.get("circles", []))
    need = 4 + sum(2 + 8 * v for v in polygons) + 13 * circles + 1
    items = sum(polygons) + circles
    if need > FENCE_STORE_BYTES or items > FENCE_STORE_BYTES // 8:
        p.append(f"ours: the geofence ({len(polygons)} polygons of {sum(polygons)} vertices, {circles} circles: {items} items, "
                 f"{need} bytes) does not fit ArduCopter's {FENCE_STORE_BYTES}-byte fence store ({FENCE_STORE_BYTES // 8} items)")
    return p


WPL_READERS = {"qgc": wpl_qgc, "mp": wpl_mp, "pymavlink": wpl_pymavlink, "mavsdk": wpl_mavsdk}
PLAN_READERS = {"qgc": plan_qgc, "mp": plan_mp, "mavsdk": plan_mavsdk}  # pymavlink reads no .plan


def check(path, data, readers, ours):
    if path.endswith(".plan"):
        try:
            plan = json.loads(data.decode("utf-8"))
        except ValueError as e:
            return [f"not JSON: {e}"]
        if not isinstance(plan, dict):
            return ["not a JSON object"]
        problems = []
        for r in readers:
            if r in PLAN_READERS:
                problems += PLAN_READERS[r](plan)
        return problems + (plan_ours(plan) if ours else [])
    lines, terminated = text_lines(data)
    problems = []
    for r in readers:
        problems += WPL_READERS[r](lines)
    return problems + (wpl_ours(data, lines, terminated) if ours else [])


def main(argv):
    ours = "--ours" in argv
    argv = [a for a in argv if a != "--ours"]
    readers = list(WPL_READERS)
    if "--reader" in argv:
        i = argv.index("--reader")
        choice = argv[i + 1]
        argv = argv[:i] + argv[i + 2:]
        if choice != "all":
            if choice not in WPL_READERS:
                print(f"unknown reader {choice}; use qgc, mp, pymavlink, mavsdk or all", file=sys.stderr)
                return 2
            readers = [choice]
    if not argv:
        print(__doc__)
        return 2
    failed = 0
    for path in argv:
        with open(path, "rb") as fh:
            data = fh.read()
        problems = check(path, data, readers, ours)
        for p in problems:
            print(f"{path}: {p}")
        failed += bool(problems)
        if not problems:
            applied = [r for r in readers if r in (PLAN_READERS if path.endswith(".plan") else WPL_READERS)]
            print(f"{path}: ok ({', '.join(applied)})")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
