"""Plan on a ROS map in metres with a robot radius.

Loads a map_server map (its .yaml and image), inflates the obstacles by the robot's radius in
metres, plans between two world points with ACA-GA, prints the path as world coordinates and
its length in metres beside the optimum, and draws it cropped to the known part of the map.

    python examples/plan_ros_in_metres.py --out /tmp/plan
    python examples/plan_ros_in_metres.py --map my_map.yaml --start=-1,0.5 --goal=2,1 --radius 0.2

``--quick`` plans with a tiny colony (5 ants, 5 iterations): for tests, not for paths.
Writes OUT/plan.png and OUT/path.csv (x, y in metres, one line per cell of the path).
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")  # writes files; no display needed

import acoga  # noqa: E402
from acoga.plots import plot_path  # noqa: E402

TURTLEBOT3 = Path(__file__).resolve().parents[1] / "maps/benchmarks/ros/turtlebot3_navigation2/map.yaml"
DIAGONAL = "only_when_no_obstacle"  # a diagonal move only between four free cells


def point(text: str) -> tuple[float, float]:
    x, y = text.split(",")
    return float(x), float(y)


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description="Plan on a ROS map between world points in metres.")
    p.add_argument("--map", type=Path, default=TURTLEBOT3, help="a map_server .yaml")
    p.add_argument("--start", type=point, default=(-2.0, -0.5), help="X,Y in metres")
    p.add_argument("--goal", type=point, default=(1.5, 1.5), help="X,Y in metres")
    p.add_argument("--radius", type=float, default=0.105, help="robot radius in metres")
    p.add_argument("--out", type=Path, default=Path("."), help="output directory")
    p.add_argument("--quick", action="store_true", help="tiny planner settings, for tests")
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    raw = acoga.load_map(args.map)  # unknown cells are obstacles (Nav2's default)
    m = raw.inflated(args.radius)  # the configuration space: free = the robot fits
    info = m.info
    print(f"{args.map.name}: {info.width} x {info.height} cells of {info.resolution} m, origin {info.origin[:2]}, "
          f"{info.unknown_count} unknown")
    start, goal = info.serial_at(*args.start), info.serial_at(*args.goal)
    params: dict[str, Any] = dict(ants=5, iterations=5) if args.quick else {}  # planner parameters
    r = acoga.plan(m.grid, start, goal, "aca-ga", seed=0, diagonal=DIAGONAL, **params)
    if not r.path:
        raise SystemExit(f"no path: {r.status}")

    metres = r.length * info.resolution  # lengths are in cells
    optimum = r.optimal_length * info.resolution
    print(f"length {metres:.3f} m, optimum {optimum:.3f} m, gap {100 * (metres - optimum) / optimum:.2f} %")
    points = info.path_to_world(r.path)  # cell centres in metres
    with open(args.out / "path.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["x", "y"])
        w.writerows([(round(x, 4), round(y, 4)) for x, y in points])
    print("path (m): " + " ".join(f"({x:.2f}, {y:.2f})" for x, y in points[:3]) + f" ... {len(points)} points")

    # The inflated map has no occupancy of its own: hand over the file's, to show its unknowns.
    plot_path(m, r.path, args.out / "plan.png", title=f"ACA-GA, robot radius {args.radius} m",
              occupancy=raw.occupancy, diagonal=DIAGONAL, label="ACA-GA")
    print(f"wrote {args.out / 'plan.png'}, {args.out / 'path.csv'}")


if __name__ == "__main__":
    main()
