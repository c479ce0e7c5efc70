#!/usr/bin/env python3
"""The reference solver's row of the TSPLIB table in docs/benchmarks.md.

Runs an LKH-3 executable (built separately; nothing of it is part of
uavroute) on the TSPLIB instances of a directory whose README.md lists the
optima, the way uavroute-bench quality --only tsplib runs `best`: one run
per seed (RUNS = 1, seeds 1 .. R), LKH's other parameters at their
defaults, or with --time-limit its per-run TIME_LIMIT (LKH starts that
clock after its ascent). Prints a Markdown table: the median length and
how far above the optimum it is, the spread over the seeds, LKH's own
wall time (process start to exit: reading, ascent, all MAX_TRIALS trials),
when its best tour was found (preprocessing plus the time of the last
improvement), and the Held-Karp lower bound its ascent reports (on TSPLIB's
rounded lengths).

    python3 bench/lkh_reference.py LKH ../shared/instances/tsplib --repeat 3
"""

import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time


def optima(readme):
    rows = re.findall(r"\|\s*([A-Za-z0-9]+)\s*\|\s*([0-9]+)\s*\|\s*([0-9]+)\s*\|", readme)
    return {name: (int(n), int(opt)) for name, n, opt in rows}


def run_lkh(lkh, problem, seed, time_limit, work):
    par = os.path.join(work, "run.par")
    with open(par, "w", encoding="ascii") as f:
        f.write(f"PROBLEM_FILE = {problem}\nRUNS = 1\nSEED = {seed}\nTRACE_LEVEL = 1\n")
        if time_limit > 0:
            f.write(f"TIME_LIMIT = {time_limit}\n")
    t0 = time.perf_counter()
    out = subprocess.run([lkh, par], capture_output=True, text=True, check=True).stdout
    wall = time.perf_counter() - t0
    cost = int(re.search(r"Cost\.min = (\d+)", out).group(1))
    bound = float(re.search(r"Lower bound = ([0-9.]+)", out).group(1))
    # When the run's best tour was found: preprocessing (the ascent) plus the
    # time of its last improvement ("* trial: Cost = c, Time = t sec.").
    pre = float(re.search(r"Preprocessing time = ([0-9.]+)", out).group(1))
    found = re.findall(r"^\* \d+: Cost = \d+, Time = ([0-9.]+)", out, re.M)
    return cost, wall, bound, pre + (float(found[-1]) if found else 0.0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("lkh", help="the LKH-3 executable")
    ap.add_argument("tsplib", help="directory of .tsp files and README.md with optima")
    ap.add_argument("--repeat", type=int, default=3, help="runs, seeds 1 .. R")
    ap.add_argument("--max-cities", type=int, default=1002)
    ap.add_argument("--time-limit", type=float, default=0.0, help="LKH TIME_LIMIT per run, s")
    a = ap.parse_args()
    with open(os.path.join(a.tsplib, "README.md"), encoding="utf-8") as f:
        table = optima(f.read())
    print("| instance | cities | optimum | LKH-3 | above | spread | wall (s) | best found at (s) "
          "| HK bound | below |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    above_all, worst = [], 0.0
    with tempfile.TemporaryDirectory() as work:
        for name in sorted(table):
            n, opt = table[name]
            path = os.path.join(a.tsplib, name + ".tsp")
            if n > a.max_cities or not os.path.exists(path):
                continue
            runs = [run_lkh(a.lkh, path, k, a.time_limit, work) for k in range(1, a.repeat + 1)]
            costs = sorted(c for c, _, _, _ in runs)
            med = costs[len(costs) // 2]
            times = sorted(t for _, t, _, _ in runs)
            found = sorted(f for _, _, _, f in runs)
            bound = max(b for _, _, b, _ in runs)
            pct = [100.0 * (c / opt - 1.0) for c in costs]
            above_all.append(100.0 * (med / opt - 1.0))
            worst = max(worst, pct[-1])
            print(f"| {name} | {n} | {opt} | {med} | {above_all[-1]:.2f}% | "
                  f"{pct[0]:.2f}–{pct[-1]:.2f}% | {times[len(times) // 2]:.2f} "
                  f"({times[0]:.2f}–{times[-1]:.2f}) | {found[len(found) // 2]:.2f} | {bound:.1f} | "
                  f"{100.0 * (1.0 - bound / opt):.2f}% |", flush=True)
    if above_all:
        print(f"\nworst run {worst:.2f}%, mean of medians {statistics.mean(above_all):.2f}%")
    return 0


if __name__ == "__main__":
    sys.exit(main())
