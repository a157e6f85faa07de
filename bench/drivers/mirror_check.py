#!/usr/bin/env python3
"""The thesis preset's share of runs at c* on three of the thesis's cases and on their mirror
images (left to right, start and goal carried along), 100 seeds each: a planner that does not
depend on the map's orientation gives the same shares up to noise (a 95 % interval of a share
near 50 % over 100 seeds is about +-10 points).

    python3 bench/run.py mirror_check [--runs 100]
"""
from __future__ import annotations

import argparse
from typing import List, Optional

import acoga
from acoga.experiments.stats import two_proportion_z
from acoga.experiments.symmetry import transformed_problem

from .common import thesis_cases

CASES = ("map01", "map05_41_70", "map04")  # of maps/thesis.toml
COLONIES = tuple(p.name for p in acoga.PLANNERS if p.pheromone)  # the planners with a colony


def share(grid, start, goal, algorithm, runs):
    rs = acoga.plan_many(grid, start, goal, algorithm, runs, diagonal="always", preset="thesis")
    return sum(bool(r.path) and r.length <= r.optimal_length * (1 + 1e-9) for r in rs)


def main(argv: Optional[List[str]] = None) -> None:
    ap = argparse.ArgumentParser(prog="bench/run.py mirror_check", description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=100)
    runs = ap.parse_args(argv).runs
    print("| case | mirrored | algorithm | at c* | mirrored at c* | z test p |\n|---|---|---|---|---|---|")
    for case in sorted((c for c in thesis_cases() if c.id in CASES), key=lambda c: CASES.index(c.id)):
        grid, start, goal = case.grid(), case.start, case.goal
        m, ms, mg = transformed_problem(grid, start, goal, "mirror_lr")
        for algorithm in COLONIES:
            a, b = share(grid, start, goal, algorithm, runs), share(m, ms, mg, algorithm, runs)
            _, p = two_proportion_z(a, runs, b, runs)
            print(f"| {case.map.stem} {start}->{goal} | {ms}->{mg} | {algorithm} | {100 * a / runs:.0f} % | "
                  f"{100 * b / runs:.0f} % | {p:.2f} |")

