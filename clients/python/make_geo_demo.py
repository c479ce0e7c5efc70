#!/usr/bin/env python3
"""Writes the geographic demo scenario (JSON lines of timed changes, in
WGS84) to stdout.

An inspection fleet over the Zürich area: five UAVs from four bases
(Dübendorf airfield, Kloten, Birmensdorf and Thalwil on the lake), turning
radii from 60 to 150 m; 90 inspection points appear over five minutes of
mission time across a 20 km × 20 km area, 20 are cancelled, and the UAVs
report their positions (lat/lon) and headings (degrees clockwise from true
north) and the points they visit. The mission is "frame": "wgs84" with its
origin at Zürich's centre. Deterministic (fixed seed).

    python3 clients/python/make_geo_demo.py > scenarios/zurich.jsonl

Positions are made in a local east-north plane in metres and written as
latitude and longitude on a sphere of the Earth's mean radius: they are
the scenario's data (rounded to 1e-6 degrees, about 0.1 m), not a
projection anyone relies on; the server projects them with GeographicLib.
"""
import json
import math
import random

ORIGIN = (47.3769, 8.5417)  # Zürich, Hauptbahnhof
R = 6371008.8
rng = random.Random(1515)
lines = []


def to_geo(east, north):
    lat = ORIGIN[0] + math.degrees(north / R)
    lon = ORIGIN[1] + math.degrees(east / (R * math.cos(math.radians(ORIGIN[0]))))
    return round(lat, 6), round(lon, 6)


def to_plane(lat, lon):
    north = math.radians(lat - ORIGIN[0]) * R
    east = math.radians(lon - ORIGIN[1]) * R * math.cos(math.radians(ORIGIN[0]))
    return east, north


def bearing(dx, dy):
    """Degrees clockwise from north of the direction (dx east, dy north)."""
    return round((90.0 - math.degrees(math.atan2(dy, dx))) % 360.0, 1)


def emit(t, method, params):
    lines.append({"t": round(t, 1), "method": method, "params": params})


bases = {  # name: (lat, lon)
    "duebendorf": (47.3986, 8.6481),
    "kloten": (47.4502, 8.5836),
    "birmensdorf": (47.3552, 8.4377),
    "thalwil": (47.2917, 8.5636),
}
fleet = [  # id, base, heading (degrees), turning radius (m)
    ("heron", "duebendorf", 270.0, 80.0),
    ("falcon", "duebendorf", 225.0, 150.0),
    ("swallow", "kloten", 180.0, 60.0),
    ("kestrel", "birmensdorf", 90.0, 100.0),
    ("osprey", "thalwil", 0.0, 120.0),
]
uavs = []
pose = {}
for uid, base, heading, radius in fleet:
    lat, lon = bases[base]
    uavs.append({"id": uid, "lat": lat, "lon": lon, "heading": heading, "turn_radius": radius})
    e, n = to_plane(lat, lon)
    pose[uid] = [e, n, math.radians(90.0 - heading)]
emit(0.0, "mission.create", {"frame": "wgs84", "origin": {"lat": ORIGIN[0], "lon": ORIGIN[1]},
                             "uavs": uavs, "destinations": []})
live = []
next_id = 1
for step in range(300):
    t = step * 1.0
    if next_id <= 90 and rng.random() < 0.35:
        e, n = rng.uniform(-9000, 11000), rng.uniform(-9500, 9500)
        lat, lon = to_geo(e, n)
        d = {"id": f"p{next_id:02d}", "lat": lat, "lon": lon}
        next_id += 1
        live.append(d)
        emit(t, "destinations.add", {"destinations": [d]})
    if live and rng.random() < 0.07:
        gone = live.pop(rng.randrange(len(live)))
        emit(t, "destinations.remove", {"ids": [gone["id"]]})
    if step % 8 == 4:
        uid = fleet[(step // 8) % len(fleet)][0]
        visited = []
        if live and rng.random() < 0.6:
            v = live.pop(rng.randrange(len(live)))
            e, n = to_plane(v["lat"], v["lon"])
            pose[uid] = [e, n, math.atan2(n - pose[uid][1], e - pose[uid][0])]
            visited = [v["id"]]
        else:
            pose[uid][0] += 150 * math.cos(pose[uid][2])
            pose[uid][1] += 150 * math.sin(pose[uid][2])
        lat, lon = to_geo(pose[uid][0], pose[uid][1])
        heading = bearing(math.cos(pose[uid][2]), math.sin(pose[uid][2]))
        emit(t, "uavs.update", {"uav": {"id": uid, "lat": lat, "lon": lon, "heading": heading},
                                "visited": visited})
for line in lines:
    print(json.dumps(line, separators=(",", ":")))
