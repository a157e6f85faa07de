#!/usr/bin/env python3
"""The thesis preset's share of runs at c* on three of the thesis's cases and on their mirror
images (left to right, start and goal carried along), 100 seeds each: a planner that does not
depend on the map's orientation gives the same shares up to noise (a 95 % interval of a share
near 50 % over 100 seeds is about +-10 points).

    python3 bench/mirror_check.py [--runs 100]
"""
import argparse
from pathlib import Path

import acoga
from acoga.experiments.stats import two_proportion_z
from acoga.experiments.symmetry import transformed_problem

MAPS = Path(__file__).resolve().parents[1] / "maps"
CASES = [("map01", 1, 100), ("map05", 41, 70), ("map04", 1, 100)]


def share(grid, start, goal, algorithm, runs):
    rs = acoga.plan_many(grid, start, goal, algorithm, runs, diagonal="always", preset="thesis")
    return sum(bool(r.path) and r.length <= r.optimal_length * (1 + 1e-9) for r in rs)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=100)
    runs = ap.parse_args().runs
    print("| case | mirrored | algorithm | at c* | mirrored at c* | z test p |\n|---|---|---|---|---|---|")
    for name, start, goal in CASES:
        grid = acoga.Grid.from_file(MAPS / f"{name}.map")
        m, ms, mg = transformed_problem(grid, start, goal, "mirror_lr")
        for algorithm in ("aca", "aca-ga", "ga-aca"):
            a, b = share(grid, start, goal, algorithm, runs), share(m, ms, mg, algorithm, runs)
            _, p = two_proportion_z(a, runs, b, runs)
            print(f"| {name} {start}->{goal} | {ms}->{mg} | {algorithm} | {100 * a / runs:.0f} % | "
                  f"{100 * b / runs:.0f} % | {p:.2f} |")


if __name__ == "__main__":
    main()
