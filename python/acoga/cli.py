"""The ``acoga`` command line."""

from __future__ import annotations

import argparse
import sys
from typing import List, Optional, Sequence

from . import __version__, cli_maps
from .grid import Grid
from .paths import DEFAULT_DIAGONAL_RULE, DIAGONAL_RULES, check_path, shortest_path


def ascii_map(grid: Grid, path: Sequence[int] = ()) -> str:
    """The map as text, top row first: ``#`` obstacle, ``.`` free, ``*`` path, ``S``/``G`` its ends."""
    a = grid.to_array()
    rows = [["#" if v else "." for v in row] for row in a]
    for i, s in enumerate(path):
        x, y = grid.xy(s)
        mark = "S" if i == 0 else "G" if i == len(path) - 1 else "*"
        rows[grid.height - 1 - y][x] = mark
    return "\n".join("".join(r) for r in rows)


def _cell(grid: Grid, text: Optional[str], default: int, what: str) -> int:
    """A serial, or ``x,y`` with y = 0 the bottom row."""
    if text is None:
        return default
    try:
        if "," in text:
            x, y = (int(v) for v in text.split(","))
            return grid.serial(x, y)
        return int(text)
    except ValueError as e:
        raise ValueError(f"{what} {text!r}: expected a serial or x,y ({e})") from None


def _cmd_plan(args: argparse.Namespace) -> int:
    loaded = cli_maps.load(args)
    grid = loaded.grid
    for a, b in (("--start", "--start-world"), ("--goal", "--goal-world")):
        if getattr(args, a[2:]) is not None and getattr(args, b[2:].replace("-", "_")) is not None:
            raise ValueError(f"give {a} or {b}, not both")
    start = cli_maps.endpoint(loaded, args.start_world, "--start-world")
    if start is None:
        start = _cell(grid, args.start, 1, "--start")
    goal = cli_maps.endpoint(loaded, args.goal_world, "--goal-world")
    if goal is None:
        goal = _cell(grid, args.goal, grid.size, "--goal")
    length, path = shortest_path(grid, start, goal, args.diagonal)
    valid = bool(path) and check_path(grid, start, goal, path, args.diagonal)[0]
    output = args.output_format or ("json" if args.json else "text")
    if output == "csv":
        if not path:
            print("acoga: no path: the goal cannot be reached from the start", file=sys.stderr)
            return 1
        sys.stdout.write(cli_maps.path_csv(loaded, path))
        return 0
    if output == "json":
        record = {
            "map": str(args.map),
            "algorithm": args.algorithm,
            "diagonal": args.diagonal,
            "start": start,
            "goal": goal,
            "length": length if path else None,
            "path": path,
            "valid": valid,
            **cli_maps.world_record(loaded, start, goal, path, length),
        }
        print(cli_maps.dumps(record))
        return 0 if path else 1
    print(f"map {args.map}: {grid.width} x {grid.height}, {grid.obstacle_count} obstacles")
    print(f"{args.algorithm}, diagonal rule {args.diagonal}, {start} -> {goal}")
    if not path:
        print("no path: the goal cannot be reached from the start")
        return 1
    print(f"length {length:.4f}, {len(path)} cells")
    print("path " + "-".join(map(str, path)))
    print(ascii_map(grid, path))
    return 0


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="acoga",
        description="Robot path planning on grid maps with ACA, GA, GA-ACA and ACA-GA.",
    )
    p.add_argument("--version", action="version", version=f"acoga {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    plan = sub.add_parser(
        "plan",
        help="plan one path on a map and print it",
        description="Plan one path on a map and print it with a picture of the map.",
    )
    plan.add_argument("map", help="map file: ROS .yaml, PGM / PNG, .npy, Moving AI .map, 0/1 text")
    plan.add_argument("--start", help="start cell: serial (1 = bottom-left) or x,y (default 1)")
    plan.add_argument("--goal", help="goal cell: serial or x,y (default the last serial, top-right)")
    plan.add_argument(
        "--algorithm",
        default="astar",
        choices=["astar"],
        help="planner (default astar, the exact optimum)",
    )
    plan.add_argument(
        "--diagonal",
        default=DEFAULT_DIAGONAL_RULE,
        choices=DIAGONAL_RULES,
        help=f"when a diagonal move may pass an obstacle corner (default {DEFAULT_DIAGONAL_RULE})",
    )
    plan.add_argument("--json", action="store_true", help="print one JSON object (--output-format json)")
    cli_maps.add_map_arguments(plan)
    plan.set_defaults(run=_cmd_plan)
    return p


def main(argv: Optional[List[str]] = None) -> int:
    args = _parser().parse_args(cli_maps.join_negative_values(sys.argv[1:] if argv is None else argv))
    try:
        return int(args.run(args))
    except (ValueError, OSError) as e:
        print(f"acoga: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
