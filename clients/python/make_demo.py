#!/usr/bin/env python3
"""Writes the demo scenario (JSON lines of timed changes) to stdout.

Four UAVs with turning radii from 40 to 120 m; 100 destinations appear over
five minutes of mission time, 25 are cancelled, and the UAVs report their
poses and the destinations they visit. Deterministic (fixed seed).

    python3 clients/python/make_demo.py > scenarios/demo.jsonl
"""
import math
import random

from demo_scenario import Scenario

rng = random.Random(2026)
scenario = Scenario(rng)
emit = scenario.emit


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
        scenario.pose_report(t, uid, pose, live, 0.7)
scenario.print()
