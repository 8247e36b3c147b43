#!/usr/bin/env python3
# A line-abreast mission over the NEON OSBS_029 tile (never copied into the repository: its path is given).
# Usage: make-osbs-mission.py PATH/TO/OSBS_029.tif OUT.mission.json
import json, subprocess, sys
def ll(x, y):
    out = subprocess.run(['gdaltransform', '-s_srs', 'EPSG:32617', '-t_srs', 'EPSG:4326', '-output_xy'], input=f"{x} {y}\n", capture_output=True, text=True).stdout.split()
    return [round(float(out[1]), 8), round(float(out[0]), 8)]
X0, Y0 = 404211.9, 3285142.9
def px(u, v): return ll(X0 + u * 0.1, Y0 - v * 0.1)
trees = [(215, 105, 2.5, 10), (95, 285, 2.5, 9), (320, 115, 2.0, 8), (180, 180, 1.5, 7), (250, 240, 1.5, 8)]
m = {
 "format": "formation-mission/1", "name": "osbs-line-abreast",
 "description": "A line-abreast formation 6 m wide over the NEON OSBS_029 tile (40 m x 40 m, UTM 17N), five pines drawn on it, take-off and landing 3 m from the box's corners.",
 "imagery": {"file": sys.argv[1]},
 "workspace": {"sw": ll(X0 + 1, Y0 - 39), "ne": ll(X0 + 39, Y0 - 1), "max_height_m": 30.0},
 "takeoff": ll(X0 + 4, Y0 - 36), "landing": ll(X0 + 36, Y0 - 4),
 "formation": {"turn_with_heading": True, "drones": [
    {"name": "UAV1", "offset_m": [-3.0, 0.0, 0.0], "safe_radius_m": 0.5},
    {"name": "UAV2", "offset_m": [0.0, 0.0, 0.0], "safe_radius_m": 0.5},
    {"name": "UAV3", "offset_m": [3.0, 0.0, 0.0], "safe_radius_m": 0.5}]},
 "altitude_above_terrain_m": {"min": 4.0, "max": 5.0},
 "terrain": {"kind": "flat", "elevation_m": 0.0},
 "waypoints": 10, "seed": 1,
 "obstacles": [{"name": f"pine {i+1}", "kind": "tree", "lat": px(u, v)[0], "lon": px(u, v)[1], "radius_m": r, "height_m": h, "danger": 1.0, "inspect": False} for i, (u, v, r, h) in enumerate(trees)],
}
json.dump(m, open(sys.argv[2], 'w'), indent=1)
