"""The docs' path figures, drawn by the committed code through the public API:

- ``plan_turtlebot3.png``: ACA-GA on the turtlebot3 (Nav2) map, obstacles inflated by the
  Burger's 0.105 m radius, from (-2, -0.5) to (1.5, 1.5) m, beside the optimum, in metres,
  cropped to the known arena;
- ``experiment_turtlebot3_paths.png``: the best path of each of the four planners over a few
  seeds on the same query, one panel each.

Run from anywhere: ``python docs/figures/paths_in_metres.py`` (writes into ``docs/images/``);
``--out DIR`` writes elsewhere, ``--quick`` uses small planner settings (the test does).
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")  # a script that writes files: no display needed

import acoga  # noqa: E402
from acoga.plots import plot_path, plot_paths_grid  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
MAP = REPO / "maps" / "benchmarks" / "ros" / "turtlebot3_navigation2" / "map.yaml"
START, GOAL = (-2.0, -0.5), (1.5, 1.5)  # metres
ROBOT_RADIUS = 0.105  # metres: a TurtleBot3 Burger
DIAGONAL = "only_when_no_obstacle"
SEEDS = 5


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", type=Path, default=REPO / "docs" / "images", help="output directory")
    p.add_argument("--quick", action="store_true", help="small planner settings (for tests)")
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    params: dict[str, Any] = dict(ants=5, iterations=5) if args.quick else {}  # planner parameters

    raw = acoga.load_map(MAP)
    m = raw.inflated(ROBOT_RADIUS)
    start, goal = m.info.serial_at(*START), m.info.serial_at(*GOAL)

    r = acoga.plan(m.grid, start, goal, "aca-ga", seed=0, diagonal=DIAGONAL, **params)
    out = args.out / "plan_turtlebot3.png"
    # Inflating drops the file's occupancy; hand it over so that unknown cells show as such.
    plot_path(m, r.path, out, title=f"ACA-GA on turtlebot3, robot radius {ROBOT_RADIUS} m",
              occupancy=raw.occupancy, diagonal=DIAGONAL, label="ACA-GA")
    print(f"wrote {out}: ACA-GA {r.length * m.info.resolution:.3f} m, optimum "
          f"{r.optimal_length * m.info.resolution:.3f} m")

    best = {}
    for algorithm in acoga.ALGORITHMS:
        runs = acoga.plan_many(m.grid, start, goal, algorithm, SEEDS, diagonal=DIAGONAL, **params)
        found = [x for x in runs if x.path]
        best[algorithm] = min(found, key=lambda x: x.length).path if found else []
    out = args.out / "experiment_turtlebot3_paths.png"
    plot_paths_grid(m, best, out, title=f"turtlebot3: best of {SEEDS} seeds of each planner",
                    occupancy=raw.occupancy, diagonal=DIAGONAL, start=start, goal=goal)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
