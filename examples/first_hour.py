"""Your first hour: every planner on a ROS map in metres, over seeds, in pandas, with figures.

Loads the Nav2 test map `map_circular` (a map_server .yaml), inflates its obstacles by a robot
radius of 0.2 m, and plans between two world points with every planner of ``acoga.ALGORITHMS``
over 10 seeds each, under the ``plain`` preset: the planners as the thesis defines them plus only
what makes them arrive on a real map, so that the table shows the algorithms' own differences
(``--preset default`` adds the improvement steps, which even them out). The runs go into a
pandas DataFrame, one row a run; the script prints a table per planner (arrived, at c*, median
gap, mean length in metres, median time) and draws the convergence (best length so far against
the iteration, the median over the seeds) and each planner's best path on the map in metres.

    python examples/first_hour.py --out /tmp/first_hour
    python examples/first_hour.py --out /tmp/first_hour --preset default --seeds 20

``--quick``: 3 seeds and 10 iterations, for tests. Writes OUT/runs.csv (a run a line),
OUT/summary.csv, OUT/convergence.png and OUT/paths.png. Needs pandas (``pip install pandas``).
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")  # writes files; no display needed

import pandas as pd  # noqa: E402

import acoga  # noqa: E402
from acoga.plots import plot_evolution, plot_paths_grid  # noqa: E402

MAP = Path(__file__).resolve().parents[1] / "maps/benchmarks/ros/nav2_system_tests/map_circular.yaml"
START, GOAL, RADIUS = (-2.0, -0.5), (1.8, 0.6), 0.2  # metres
DIAGONAL = "only_when_no_obstacle"  # a diagonal move only between four free cells


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description="Every planner on a ROS map over seeds, in pandas, with figures.")
    p.add_argument("--out", type=Path, default=Path("."), help="output directory")
    p.add_argument("--preset", default="plain", choices=acoga.PRESETS, help="parameter preset (default plain)")
    p.add_argument("--seeds", type=int, default=10, help="seeds a planner (default 10)")
    p.add_argument("--quick", action="store_true", help="3 seeds and 10 iterations, for tests")
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    seeds = 3 if args.quick else args.seeds
    params: dict[str, Any] = dict(iterations=10) if args.quick else {}

    raw = acoga.load_map(MAP)
    m = raw.inflated(RADIUS)  # free cells: where the robot's centre fits
    res = m.info.resolution
    start, goal = m.info.serial_at(*START), m.info.serial_at(*GOAL)
    print(f"{MAP.name}: {m.info.width} x {m.info.height} cells of {res} m, robot radius {RADIUS} m, "
          f"preset {args.preset}, {seeds} seeds a planner")

    results = {a: acoga.plan_many(m.grid, start, goal, a, seeds=seeds, diagonal=DIAGONAL, preset=args.preset,
                                  **params) for a in acoga.ALGORITHMS}
    records = {a: [r.to_dict() for r in rs] for a, rs in results.items()}
    df = pd.DataFrame([r for rs in records.values() for r in rs]).drop(columns=["path", "history"])
    df["arrived"] = df["status"] == "solved"
    df["gap_pct"] = 100 * (df["length"] - df["optimal_length"]) / df["optimal_length"]
    df["at_cstar"] = df["gap_pct"] < 1e-9
    df["length_m"] = df["length"] * res
    df.to_csv(args.out / "runs.csv", index=False)

    summary = df.groupby("algorithm", sort=False).agg(
        runs=("seed", "size"),
        arrived_pct=("arrived", lambda s: 100 * s.mean()),
        at_cstar_pct=("at_cstar", lambda s: 100 * s.mean()),
        median_gap_pct=("gap_pct", "median"),
        mean_length_m=("length_m", "mean"),
        median_ms=("seconds", lambda s: 1000 * s.median()),
    )
    summary.to_csv(args.out / "summary.csv")
    print(f"c* {df['optimal_length'].iloc[0] * res:.3f} m")
    with pd.option_context("display.width", 160, "display.max_columns", None, "display.float_format", "{:.2f}".format):
        print(summary)

    plot_evolution(records, args.out / "convergence.png", optimum=df["optimal_length"].iloc[0],
                   title=f"map_circular, preset {args.preset}: median over {seeds} seeds (cells)")
    best = {a: min((r for r in rs if r.path), key=lambda r: (r.length, r.seed)).path if any(r.path for r in rs) else []
            for a, rs in results.items()}
    # The inflated map has no occupancy of its own: hand over the file's, to show its unknowns.
    plot_paths_grid(m, best, args.out / "paths.png", title=f"best path of each planner, preset {args.preset}",
                    occupancy=raw.occupancy, diagonal=DIAGONAL, start=start, goal=goal)
    print(f"wrote {args.out}/runs.csv, summary.csv, convergence.png, paths.png")


if __name__ == "__main__":
    main()
