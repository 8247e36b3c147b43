#!/usr/bin/env python3
"""Reads the app's automation probe (FP_AUTOMATION_PROBE, see ui/window/AutomationProbe.h) for tools/clickthrough.sh.

  clickthrough_probe.py PROBE widget NAME          -> "x y" of the widget's centre (exit 1 if it is not shown)
  clickthrough_probe.py PROBE text NAME            -> the widget's text (line edits, combo boxes)
  clickthrough_probe.py PROBE indicator NAME       -> "x y" of a check box's box
  clickthrough_probe.py PROBE checked|enabled NAME -> exit 0 if the button is checked / enabled
  clickthrough_probe.py PROBE button TEXT          -> "x y" of the open dialog's button or check box saying TEXT
  clickthrough_probe.py PROBE dialog-edit          -> "x y" of the open dialog's first line edit
  clickthrough_probe.py PROBE latlon E N           -> "lat, lon" (8 decimals) E, N metres from the box's SW corner
  clickthrough_probe.py PROBE screen E N           -> "x y" on the screen of that point
  clickthrough_probe.py PROBE px-per-m             -> screen pixels per metre (north-south)
  clickthrough_probe.py PROBE count obstacles|waypoints
  clickthrough_probe.py PROBE waypoint J           -> "x y e n" of the plan's centroid waypoint J (negative: from the end)
  clickthrough_probe.py PROBE isolated-waypoint    -> J of the free waypoint farthest from the others
  clickthrough_probe.py PROBE get KEY              -> a top-level value (plan, title, file)
  clickthrough_probe.py PROBE place takeoff|landing -> "lat lon"
  clickthrough_probe.py PROBE worst                -> "x y" of the flight preview's worst-moment mark (exit 1 if none)
The box's corners are taken as the local frame: over a 40 m box a linear map of latitude and longitude is
exact to well under a millimetre.
"""
import json
import math
import sys


def main(argv):
    p = json.load(open(argv[1]))
    cmd, args = argv[2], argv[3:]
    box = p["box"]
    lat0, lon0 = box["swLat"], box["swLon"]
    m_lat = 111132.954 - 559.822 * math.cos(2 * math.radians(lat0))
    m_lon = 111319.49 * math.cos(math.radians(lat0))

    def geo(e, n):
        return lat0 + n / m_lat, lon0 + e / m_lon

    def screen(lat, lon):
        sw, ne = box["sw"], box["ne"]
        fx = (lon - box["swLon"]) / (box["neLon"] - box["swLon"])
        fy = (lat - box["swLat"]) / (box["neLat"] - box["swLat"])
        return sw["x"] + fx * (ne["x"] - sw["x"]), sw["y"] + fy * (ne["y"] - sw["y"])

    if cmd == "widget":
        w = p["widgets"].get(args[0])
        if not w:
            return 1
        print(w["x"] + w["w"] // 2, w["y"] + w["h"] // 2)
    elif cmd == "indicator":  # a check box's box, at its left: the middle of a wide one is not clickable
        w = p["widgets"].get(args[0])
        if not w:
            return 1
        print(w["x"] + 9, w["y"] + w["h"] // 2)
    elif cmd == "checked" or cmd == "enabled":
        return 0 if p["widgets"].get(args[0], {}).get(cmd) else 1
    elif cmd == "text":
        print(p["widgets"].get(args[0], {}).get("text", ""))
    elif cmd == "button":
        for c in p["dialog"]:
            if c.get("text", "").replace("&", "") == args[0] and c["class"] in ("QPushButton", "QCheckBox"):
                print(c["x"] + c["w"] // 2, c["y"] + c["h"] // 2)
                return 0
        return 1
    elif cmd == "worst":
        w = p.get("worst") or {}
        if "x" not in w:
            return 1
        print(round(w["x"]), round(w["y"]))
    elif cmd == "dialog-edit":
        for c in p["dialog"]:
            if c["class"] == "QLineEdit":
                print(c["x"] + c["w"] // 2, c["y"] + c["h"] // 2)
                return 0
        return 1
    elif cmd == "latlon":
        lat, lon = geo(float(args[0]), float(args[1]))
        print("%.8f, %.8f" % (lat, lon))
    elif cmd == "screen":
        x, y = screen(*geo(float(args[0]), float(args[1])))
        print(round(x), round(y))
    elif cmd == "px-per-m":
        print(abs(box["ne"]["y"] - box["sw"]["y"]) / ((box["neLat"] - box["swLat"]) * m_lat))
    elif cmd == "count":
        print(len(p[args[0]]))
    elif cmd == "waypoint":
        w = p["waypoints"][int(args[0])]
        print(round(w["x"]), round(w["y"]), w["e"], w["n"])
    elif cmd == "isolated-waypoint":
        # The free waypoint (not the take-off's or the landing's) farthest from every other: a drag grabs it alone.
        w = p["waypoints"]
        best, far = 1, -1.0
        for i in range(1, len(w) - 1):
            d = min(math.hypot(w[i]["x"] - w[k]["x"], w[i]["y"] - w[k]["y"]) for k in range(len(w)) if k != i)
            if d > far:
                best, far = i, d
        print(best)
    elif cmd == "get":
        print(p.get(args[0], ""))
    elif cmd == "place":
        print(p[args[0]]["lat"], p[args[0]]["lon"])
    else:
        print(__doc__, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
