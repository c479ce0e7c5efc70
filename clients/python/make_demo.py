#!/usr/bin/env python3
"""Writes the demo scenario (JSON lines of timed changes) to stdout.

Four UAVs with turning radii from 40 to 120 m; 100 destinations appear over
five minutes of mission time, 25 are cancelled, and the UAVs report their
poses and the destinations they visit. Deterministic (fixed seed).

    python3 clients/python/make_demo.py > scenarios/demo.jsonl
"""
import json
import math
import random

rng = random.Random(2026)
lines = []


def emit(t, method, params):
    lines.append({"t": round(t, 1), "method": method, "params": params})


uavs = [
    {"id": "hawk", "x": 0.0, "y": 0.0, "heading": 0.0, "turn_radius": 40.0},
    {"id": "kite", "x": 3000.0, "y": 0.0, "heading": math.pi / 2, "turn_radius": 60.0},
    {"id": "owl", "x": 3000.0, "y": 3000.0, "heading": math.pi, "turn_radius": 90.0},
    {"id": "swift", "x": 0.0, "y": 3000.0, "heading": -math.pi / 2, "turn_radius": 120.0},
]
emit(0.0, "mission.create", {"uavs": uavs, "destinations": []})
live = []
pose = {u["id"]: [u["x"], u["y"], u["heading"]] for u in uavs}
next_id = 1
for step in range(300):
    t = step * 1.0
    if next_id <= 100 and rng.random() < 0.4:
        d = {"id": f"d{next_id:03d}", "x": round(rng.uniform(0, 3000), 1),
             "y": round(rng.uniform(0, 3000), 1)}
        next_id += 1
        live.append(d)
        emit(t, "destinations.add", {"destinations": [d]})
    if live and rng.random() < 0.09:
        gone = live.pop(rng.randrange(len(live)))
        emit(t, "destinations.remove", {"ids": [gone["id"]]})
    if step % 10 == 5:
        uid = uavs[(step // 10) % 4]["id"]
        visited = []
        if live and rng.random() < 0.7:
            v = live.pop(rng.randrange(len(live)))
            heading = math.atan2(v["y"] - pose[uid][1], v["x"] - pose[uid][0])
            pose[uid] = [v["x"], v["y"], heading]
            visited = [v["id"]]
        else:
            pose[uid][0] += 40 * math.cos(pose[uid][2])
            pose[uid][1] += 40 * math.sin(pose[uid][2])
        emit(t, "uavs.update", {"uav": {"id": uid, "x": round(pose[uid][0], 1),
                                        "y": round(pose[uid][1], 1),
                                        "heading": round(pose[uid][2], 4)},
                                "visited": visited})
for line in lines:
    print(json.dumps(line, separators=(",", ":")))
