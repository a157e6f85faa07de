"""Compare every planner on a Moving AI scenario file: the gap to c* against c*.

Reads a ``.map.scen`` (its map beside it), takes every ``--every``-th scenario, runs GA, ACA,
GA-ACA and ACA-GA on each (one seed each), and measures each path against the optimum the
scenario file states (c*, which A* reproduces under Moving AI's rule: a diagonal only between
four free cells; the script checks that it does). Prints the mean gap per planner, writes every run to OUT/gaps.csv and plots
the gap against c* to OUT/gap_vs_cstar.png: longer queries, larger gaps?

    python examples/compare_planners_on_scenarios.py --out /tmp/compare
    python examples/compare_planners_on_scenarios.py --scen maps/benchmarks/movingai/arena.map.scen --every 20

``--quick``: 4 scenarios and a tiny colony (5 ants, 5 iterations), for tests.
"""

from __future__ import annotations

import argparse
import csv
import math
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")  # writes files; no display needed

import matplotlib.pyplot as plt  # noqa: E402

import acoga  # noqa: E402
from acoga.plots import COLORS  # noqa: E402

SCEN = Path(__file__).resolve().parents[1] / "maps/benchmarks/movingai/random-32-32-10-random-1.scen"
DIAGONAL = "only_when_no_obstacle"  # Moving AI's rule, under which its optima hold
MARKERS = dict(zip(acoga.ALGORITHMS, "osD^vph"))  # a shape a planner, in the registry's order


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description="Every planner on a Moving AI scenario file.")
    p.add_argument("--scen", type=Path, default=SCEN, help="a Moving AI .scen file")
    p.add_argument("--map", type=Path, help="its map (default: the scenario's map, beside the .scen)")
    p.add_argument("--every", type=int, default=5, help="take every N-th scenario (default 5)")
    p.add_argument("--out", type=Path, default=Path("."), help="output directory")
    p.add_argument("--quick", action="store_true", help="4 scenarios, tiny planner settings, for tests")
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    scenarios = acoga.read_scenarios(args.scen)[:: max(1, args.every)]
    if args.quick:
        scenarios = scenarios[:4]
    grid = acoga.Grid.from_file(args.map or args.scen.parent / scenarios[0].map)
    params: dict[str, Any] = dict(ants=5, iterations=5) if args.quick else {}  # planner parameters

    rows = []
    for sc in scenarios:
        start, goal = sc.start_serial(grid), sc.goal_serial(grid)
        for algorithm in acoga.ALGORITHMS:
            r = acoga.plan(grid, start, goal, algorithm, seed=0, diagonal=DIAGONAL, **params)
            # Each run carries c* by A*; the file rounds it to 8 decimals, so check they agree.
            if abs(r.optimal_length - sc.optimal_length) > 1e-6:
                raise SystemExit(f"line {sc.line}: A*'s c* {r.optimal_length} is not the file's {sc.optimal_length}")
            rows.append({"line": sc.line, "bucket": sc.bucket, "c_star": r.optimal_length, "algorithm": algorithm,
                         "length": r.length if r.path else math.nan,
                         "gap_pct": 100 * r.gap if r.path else math.nan, "seconds": r.seconds})

    with open(args.out / "gaps.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)

    fig, ax = plt.subplots(figsize=(6, 4))
    print(f"{len(scenarios)} scenarios of {args.scen.name}; A*'s c* equals the file's for each")
    print(f"{'planner':8} {'solved':>7} {'mean gap %':>11} {'worst gap %':>12}")
    for algorithm in acoga.ALGORITHMS:
        mine = [r for r in rows if r["algorithm"] == algorithm]
        solved = [r for r in mine if not math.isnan(r["gap_pct"])]
        gaps = [r["gap_pct"] for r in solved]
        mean = sum(gaps) / len(gaps) if gaps else math.nan
        print(f"{algorithm:8} {len(solved):>3}/{len(mine):<3} {mean:11.2f} {max(gaps, default=math.nan):12.2f}")
        # Hollow markers, a shape a planner: where planners find the same path, all of them show.
        ax.scatter([r["c_star"] for r in solved], gaps, s=30, facecolors="none", edgecolors=COLORS[algorithm],
                   marker=MARKERS[algorithm], label=acoga.planner(algorithm).label)
    ax.set_xlabel("c* (cells)")
    ax.set_ylabel("gap to c* (%)")
    ax.set_title(f"{args.scen.name}: gap against c*", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.savefig(args.out / "gap_vs_cstar.png", dpi=110, bbox_inches="tight")
    print(f"wrote {args.out / 'gaps.csv'}, {args.out / 'gap_vs_cstar.png'}")


if __name__ == "__main__":
    main()
