#!/usr/bin/env python3
"""A reference solver's figures for the fleet table of docs/benchmarks.md.

Runs a VROOM executable (built separately; nothing of it is part of
uavroute) on fleet instances written by `uavroute-bench quality --only fleet
--export DIR`: one vehicle per base, starting and ending there, every
destination a job, no capacities or time windows, costs the Euclidean
distances in decimetres (rounded; VROOM takes integers). The routes VROOM
returns are measured again in unrounded metres, so its cost and uavroute's
compare exactly. Prints the cost, cost / W (the instance's MVA forest
weight) and the wall time, over --repeat runs.

    python3 bench/vroom_reference.py VROOM DIR/fleet_100_5.txt --repeat 3
    python3 bench/vroom_reference.py VROOM DIR/fleet_100_5.txt --explore 0
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time


def read_instance(path):
    with open(path, encoding="ascii") as f:
        lines = [line.split() for line in f if line.strip()]
    w = float(lines[0][1])
    m = int(lines[1][1])
    bases = [(float(x), float(y)) for x, y in lines[2:2 + m]]
    n = int(lines[2 + m][1])
    dests = [(float(x), float(y)) for x, y in lines[3 + m:3 + m + n]]
    return w, bases, dests


def vroom_input(bases, dests):
    points = bases + dests  # location i: base i, then destination j at m + j
    matrix = [[round(10.0 * math.dist(a, b)) for b in points] for a in points]
    return {
        "vehicles": [{"id": v, "start_index": v, "end_index": v} for v in range(len(bases))],
        "jobs": [{"id": j, "location_index": len(bases) + j} for j in range(len(dests))],
        "matrices": {"car": {"durations": matrix}},
    }, points


def flown_length(solution, points):
    total, served = 0.0, 0
    for route in solution["routes"]:
        at = None
        for step in route["steps"]:
            p = points[step["location_index"]]
            if at is not None:
                total += math.dist(at, p)
            at = p
            served += step["type"] == "job"
    return total, served


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("vroom", help="the VROOM executable")
    ap.add_argument("instance", help="a fleet_N_M.txt written by uavroute-bench quality --export")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--explore", type=int, default=5, help="VROOM's -x (0..5)")
    ap.add_argument("--threads", type=int, default=2, help="VROOM's -t")
    a = ap.parse_args()
    w, bases, dests = read_instance(a.instance)
    problem, points = vroom_input(bases, dests)
    print(f"{os.path.basename(a.instance)}: {len(dests)} destinations, {len(bases)} bases, "
          f"W = {w:.0f}; vroom -x {a.explore} -t {a.threads}")
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "input.json")
        with open(path, "w", encoding="ascii") as f:
            json.dump(problem, f)
        for k in range(a.repeat):
            t0 = time.perf_counter()
            out = subprocess.run([a.vroom, "-i", path, "-x", str(a.explore), "-t", str(a.threads)],
                                 capture_output=True, text=True, check=True).stdout
            wall = time.perf_counter() - t0
            solution = json.loads(out)
            cost, served = flown_length(solution, points)
            used = sum(1 for r in solution["routes"] if len(r["steps"]) > 2)
            print(f"run {k + 1}: cost {cost:.0f}, / W {cost / w:.3f}, {served} served, "
                  f"{used} vehicles used, {wall:.2f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
