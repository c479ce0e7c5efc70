#!/usr/bin/env python3
"""Writes the landing-sites demo scenario (JSON lines of timed changes).

Four UAVs leave from one corner of a 3 km square and each ends its route at
a landing site: six sites at the start, one added and two removed (one of
them in use: the nearest free site takes over) during the mission. Sixty
destinations appear over three minutes, ten are cancelled, and the UAVs
report their poses and the destinations they visit. Deterministic.

    python3 clients/python/make_landing_demo.py > scenarios/landing.jsonl
    uavroute replay scenarios/landing.jsonl --mission landing --speed 10
"""
import random

from demo_scenario import Scenario

rng = random.Random(16)
scenario = Scenario(rng)
emit = scenario.emit


uavs = [
    {"id": "heron", "x": 0.0, "y": 0.0, "heading": 0.0, "turn_radius": 50.0},
    {"id": "ibis", "x": 150.0, "y": 0.0, "heading": 0.8, "turn_radius": 70.0},
    {"id": "crane", "x": 0.0, "y": 150.0, "heading": 0.8, "turn_radius": 90.0},
    {"id": "stork", "x": 150.0, "y": 150.0, "heading": 1.57, "turn_radius": 110.0},
]
sites = [
    {"id": "pad-n", "x": 1500.0, "y": 3000.0},
    {"id": "pad-e", "x": 3000.0, "y": 1500.0},
    {"id": "pad-ne", "x": 3000.0, "y": 3000.0},
    {"id": "pad-c", "x": 1500.0, "y": 1500.0},
    {"id": "pad-s", "x": 2500.0, "y": 200.0},
    {"id": "pad-w", "x": 200.0, "y": 2500.0},
]
emit(0.0, "mission.create", {"uavs": uavs, "destinations": [], "terminals": sites})
live = []
pose = {u["id"]: [u["x"], u["y"], u["heading"]] for u in uavs}
next_id = 1
for step in range(180):
    t = step * 1.0
    if next_id <= 60 and rng.random() < 0.5:
        d = {"id": f"p{next_id:03d}", "x": round(rng.uniform(300, 2900), 1),
             "y": round(rng.uniform(300, 2900), 1)}
        next_id += 1
        live.append(d)
        emit(t, "destinations.add", {"destinations": [d]})
    if live and next_id > 10 and rng.random() < 0.06:
        gone = live.pop(rng.randrange(len(live)))
        emit(t, "destinations.remove", {"ids": [gone["id"]]})
    if step == 60:
        emit(t, "terminals.add", {"terminals": [{"id": "pad-x", "x": 2900.0, "y": 2200.0}]})
    if step == 90:
        emit(t, "terminals.remove", {"ids": ["pad-ne"]})
    if step == 120:
        emit(t, "terminals.remove", {"ids": ["pad-w"]})
    if step % 8 == 4:
        uid = uavs[(step // 8) % 4]["id"]
        scenario.pose_report(t, uid, pose, live, 0.6)
scenario.print()
