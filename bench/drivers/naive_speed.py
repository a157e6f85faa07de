#!/usr/bin/env python3
"""An acoga ant step against a plain pure-Python one (bench/baselines/naive_aca.py), per ant step,
in one process, under the same rules: the thesis's ACS (q0 0.5, alpha 1, beta 7, rho 0.5, global
rate 0.5 on the best path so far, tau0 1 within [0.01, 10]), dead-end ants dropped, diagonal
moves whenever the target is free (naive_aca's corner_cutting=True, acoga's rule "always").

The baseline's steps are counted on a second, traced run of the same seed (the trace would slow
the timed one); its time is the CPU time of its aca() call. acoga's is the run's own CPU time
(`Result.cpu_seconds`) over its `ant_steps`. Rounds alternate the two; medians are printed.

    python3 bench/run.py naive_speed [--rounds 5] [--iterations 20]
"""
from __future__ import annotations

import argparse
import inspect
import statistics
import sys
import time

from typing import List, Optional

import acoga

from .common import REPO

sys.path.insert(0, str(REPO / "bench" / "baselines"))
import naive_aca  # noqa: E402
import refgrid  # noqa: E402

CASES = [("maps/map04.map", 1, 100), ("maps/benchmarks/movingai/arena.map", None, None)]
RULES = dict(alpha=1.0, beta=7.0, rho=0.5, q0=0.5, tau0=1.0, tau_min=0.01, tau_max=10.0)


def naive_steps(grid, start, goal, **kw) -> int:
    """The ant steps of one naive run, counted by tracing the line that makes a step."""
    src, first = inspect.getsourcelines(naive_aca.aca)
    line = first + next(i for i, s in enumerate(src) if "path.append(t); seen.add(t)" in s)
    count = 0

    def local(frame, event, arg):
        nonlocal count
        if event == "line" and frame.f_lineno == line:
            count += 1
        return local

    def glob(frame, event, arg):
        return local if frame.f_code is naive_aca.aca.__code__ else None

    sys.settrace(glob)
    try:
        naive_aca.aca(grid, start, goal, **kw)
    finally:
        sys.settrace(None)
    return count


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(prog="bench/run.py naive_speed", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--iterations", type=int, default=20)
    args = ap.parse_args(argv)
    print("| map | start -> goal | naive: ant steps | naive: ns a step | acoga: ant steps | acoga: ns a step | ratio |")
    print("|---|---|---|---|---|---|---|")
    for mapfile, start, goal in CASES:
        ref = refgrid.load_map(str(REPO / mapfile))
        grid = acoga.load_map(str(REPO / mapfile)).grid
        if start is None:  # the two farthest corners' free cells, bottom-left to top-right
            free = [s for s in range(1, ref.width * ref.height + 1) if ref.free(*ref.xy(s))]
            start, goal = free[0], free[-1]
        kw = dict(ants=40, iterations=args.iterations, seed=0, corner_cutting=True, a_global=0.5, **RULES)
        steps = naive_steps(ref, start, goal, **kw)
        naive_ns, acoga_ns, acoga_steps = [], [], 0
        for _ in range(args.rounds):
            t0 = time.process_time()
            naive_aca.aca(ref, start, goal, **kw)
            naive_ns.append((time.process_time() - t0) / steps * 1e9)
            r = acoga.plan(grid, start, goal, "aca", seed=0, diagonal="always", preset="thesis", ants=40,
                           iterations=args.iterations, global_rate=0.5, reinforce="best_so_far", dead_end="drop",
                           **RULES)
            acoga_steps = r.ant_steps
            acoga_ns.append(r.cpu_seconds / r.ant_steps * 1e9)
        n, a = statistics.median(naive_ns), statistics.median(acoga_ns)
        print(f"| {mapfile} | {start} -> {goal} | {steps:,} | {n:,.0f} | {acoga_steps:,} | {a:.1f} | {n / a:.0f} |")
    return 0

