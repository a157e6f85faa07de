"""A robot on a map that changes: D* Lite, A* from scratch and a planner in a session, one drive each.

On the Nav2 test map `map_circular` (obstacles inflated by a robot radius of 0.2 m), a robot
drives between two world points, sensing every cell within a disc of ``--sensor-radius`` cells
and replanning only when what it senses blocks the rest of its path (``acoga.navigate``). Two
scenario families of ``acoga.navigation``: ``unknown_terrain`` (it knows nothing of the map at
the start) and ``appearing_obstacles`` (it knows the map; boxes appear on its path, out of its
sensor's reach when they do). Each family is driven by D* Lite, by A* from scratch at each
replan, and by ``--algorithm`` in a planning session with ``reuse="none"`` (a cold plan at each
replan) and ``reuse="path"`` (the last path carried over; the default). The script prints a
table (arrived, metres driven against D* Lite's, replans, CPU a replan, the planner's replans'
gap to c* on what it knew) and draws the planner's drive on the unknown map.

    python examples/drive_a_changing_map.py --out /tmp/drive
    python examples/drive_a_changing_map.py --out /tmp/drive --algorithm ga --sensor-radius 6

``--quick``: a small colony, for tests. Writes OUT/drives.csv (a drive a row; pandas reads it)
and OUT/drive.gif. Needs pandas (``pip install pandas``).
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import pandas as pd

import acoga
from acoga.navigation import FAMILIES, write_gif

MAP = Path(__file__).resolve().parents[1] / "maps/benchmarks/ros/nav2_system_tests/map_circular.yaml"
START, GOAL, RADIUS = (-2.0, -0.5), (1.8, 0.6), 0.2  # metres
DIAGONAL = "only_when_no_obstacle"


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description="D* Lite, A* and a planner driving a map that changes.")
    p.add_argument("--out", type=Path, default=Path("."), help="output directory")
    p.add_argument("--algorithm", default="aca-ga", choices=acoga.ALGORITHMS, help="the planner (default aca-ga)")
    p.add_argument("--sensor-radius", type=float, default=8, help="the sensor's radius in cells (default 8)")
    p.add_argument("--seed", type=int, default=0, help="the session's and the families' seed (default 0)")
    p.add_argument("--quick", action="store_true", help="a small colony, for tests")
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    params: dict[str, Any] = dict(ants=6, population=6, iterations=6, generations=3, stall=3) if args.quick else {}

    m = acoga.load_map(MAP).inflated(RADIUS)
    start, goal = m.info.serial_at(*START), m.info.serial_at(*GOAL)
    rows, drawn = [], None
    for family in ("unknown_terrain", "appearing_obstacles"):
        scenario = FAMILIES[family](m.grid, start, goal, seed=args.seed, sensor_radius=args.sensor_radius)
        drivers: list[tuple[str, dict[str, Any]]] = [("dstar-lite", {}), ("astar", {})]
        drivers += [(args.algorithm, dict(reuse=r, seed=args.seed, reference=True, **params)) for r in ("none", "path")]
        for algorithm, kw in drivers:
            # The map with its resolution, so that the record has the trail in metres too.
            n = acoga.navigate(m, start, goal, sensor_radius=args.sensor_radius, algorithm=algorithm, diagonal=DIAGONAL,
                               record=family == "unknown_terrain" and kw.get("reuse") == "path",
                               **scenario.navigate_kwargs(), **kw)
            if n.log is not None:
                drawn = n
            rows.append({"family": family, **{k: v for k, v in n.to_dict().items() if not k.startswith("trail")}})
    runs = pd.DataFrame(rows)
    runs["replanner"] = runs["algorithm"] + runs["reuse"].map(lambda r: f" ({r})" if isinstance(r, str) else "")
    dstar = runs[runs["algorithm"] == "dstar-lite"].set_index("family")["travelled_m"]
    runs["vs_dstar_lite"] = runs["travelled_m"] / runs["family"].map(dstar)
    runs.drop(columns=["replan_gaps"]).to_csv(args.out / "drives.csv", index=False)

    print(f"{MAP.name}: {m.grid.width} x {m.grid.height} cells of {m.info.resolution:g} m, "
          f"{START} -> {GOAL} m, sensor radius {args.sensor_radius:g} cells")
    print(f"{'family':20} {'replanner':18} {'arrived':>7} {'driven m':>9} {'/ D* Lite':>9} {'replans':>7} "
          f"{'ms a replan':>11} {'gap %':>6}")
    for r in runs.itertuples():
        ms = f"{1e3 * r.replan_cpu_median:.2f}" if r.replans else "-"
        gap = f"{100 * r.replan_gap_median:.2f}" if pd.notna(r.replan_gap_median) else "-"
        print(f"{r.family:20} {r.replanner:18} {'yes' if r.reached else 'no':>7} {r.travelled_m:9.2f} "
              f"{r.vs_dstar_lite:9.3f} {r.replans:7d} {ms:>11} {gap:>6}")
    if drawn is not None:
        frames = write_gif(drawn, args.out / "drive.gif")
        print(f"wrote {args.out / 'drives.csv'} and {args.out / 'drive.gif'} ({frames} frames)")


if __name__ == "__main__":
    main()
