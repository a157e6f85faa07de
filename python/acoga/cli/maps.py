"""The map side of ``acoga plan``: loading options, world-coordinate endpoints, CSV / JSON
output in metres. Kept apart from cli.py so that the planner options there stay short."""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from ..errors import Error
from ..io.configspace import coarse_cells
from ..io.maps import LoadedMap, load_map
from ..io.ros import UNKNOWN_POLICIES
from ..io.world import format_points, parse_point

OUTPUT_FORMATS = ("text", "csv", "json")


def add_map_arguments(p: argparse.ArgumentParser, output_format: bool = True) -> None:
    """The map and world-coordinate options; ``output_format`` adds --output-format (for the
    commands that print a path)."""
    g = p.add_argument_group("map and world coordinates")
    g.add_argument(
        "--unknown",
        default="obstacle",
        choices=UNKNOWN_POLICIES,
        help="what a cell map_server calls unknown is (default obstacle)",
    )
    g.add_argument("--resolution", type=float, help="metres per cell, for maps without a yaml (default 1)")
    g.add_argument("--origin", help="X,Y[,YAW] of the map's lower-left corner, for maps without a yaml")
    g.add_argument(
        "--threshold",
        type=float,
        help="images without a yaml: obstacle when the occupancy 1 - grey/255 exceeds this "
        "(default: map_server's trinary 0.65 / 0.196)",
    )
    g.add_argument("--robot-radius", type=float, metavar="M", help="inflate obstacles by this radius in metres")
    g.add_argument("--coarsen", type=int, metavar="N", help="plan on cells N times larger (after inflating)")
    g.add_argument("--start-world", metavar="X,Y", help="start as a world point in metres (instead of --start)")
    g.add_argument("--goal-world", metavar="X,Y", help="goal as a world point in metres (instead of --goal)")
    if not output_format:
        return
    g.add_argument(
        "--output-format",
        choices=OUTPUT_FORMATS,
        help="text (default), csv (one line per path cell: serial, x, y in metres) or json",
    )


def _origin(args: argparse.Namespace) -> Optional[List[float]]:
    """``--origin X,Y[,YAW]`` as numbers, or None."""
    if args.origin is None:
        return None
    try:
        origin = [float(v) for v in args.origin.split(",")]
    except ValueError:
        raise Error(f"--origin {args.origin!r}: expected X,Y or X,Y,YAW") from None
    if len(origin) not in (2, 3) or not all(math.isfinite(v) for v in origin):
        raise Error(f"--origin {args.origin!r}: expected X,Y or X,Y,YAW")
    return origin


def read(args: argparse.Namespace) -> LoadedMap:
    """The map file as the loading options read it (before --robot-radius and --coarsen)."""
    return load_map(
        args.map,
        unknown=args.unknown,
        threshold=args.threshold,
        resolution=args.resolution,
        origin=_origin(args),
    )


def prepare(args: argparse.Namespace, m: LoadedMap) -> LoadedMap:
    """The map as planned: inflated by the robot's radius, then coarsened, as the options ask."""
    if args.robot_radius is not None:
        if not (math.isfinite(args.robot_radius) and args.robot_radius >= 0):
            raise Error(f"--robot-radius {args.robot_radius}: must be a non-negative length in metres")
        m = m.inflated(args.robot_radius)
    if args.coarsen is not None:
        m = m.coarsened(args.coarsen)
    return m


def load(args: argparse.Namespace) -> LoadedMap:
    """The map as the options ask: loaded, inflated by the robot's radius, then coarsened."""
    return prepare(args, read(args))


def plot_occupancy(args: argparse.Namespace, raw: LoadedMap) -> Optional[np.ndarray]:
    """What a figure of the planned map needs of the file's occupancy: its unknown cells (-1),
    which inflating and coarsening drop. Inflating keeps the cells, so the file's occupancy
    fits as it is; a coarse cell is unknown when every fine cell it covers is (the part past
    the map's edge counting as unknown), and known (0) otherwise."""
    occ = raw.occupancy
    if occ is None or args.coarsen is None:
        return occ
    unknown = coarse_cells(occ < 0, int(args.coarsen), every=True)  # the factor: checked by prepare() already
    return np.where(unknown, -1, 0).astype(np.int8)


def endpoint(m: LoadedMap, text: Optional[str], option: str) -> Optional[int]:
    """The serial of the cell holding a world point given on the command line, or None. A point
    on an obstacle is an error that says so in metres (A* would only give the serial)."""
    if text is None:
        return None
    wx, wy = parse_point(text, option)
    try:
        serial = m.info.serial_at(wx, wy)
    except ValueError as e:
        raise Error(f"{option} {text}: {e}") from None
    if not m.grid.is_free(serial):
        x, y = (serial - 1) % m.grid.width, (serial - 1) // m.grid.width
        raise Error(
            f"{option} {text} lies in cell ({x}, {y}), which is blocked on the map as planned "
            "(an obstacle, an unknown cell, or within the robot radius of one)"
        )
    return serial


_POINT_OPTIONS = ("--start-world", "--goal-world", "--origin")


def join_negative_values(argv: Sequence[str]) -> List[str]:
    """``--start-world -2,-0.5`` as ``--start-world=-2,-0.5``: argparse takes a value that
    starts with '-' and is not a plain negative number for an option, and world coordinates
    are often negative."""
    out: List[str] = []
    i = 0
    while i < len(argv):
        a = argv[i]
        nxt = argv[i + 1] if i + 1 < len(argv) else ""
        if a in _POINT_OPTIONS and len(nxt) > 1 and nxt[0] == "-" and (nxt[1].isdigit() or nxt[1] == "."):
            out.append(f"{a}={nxt}")
            i += 2
            continue
        out.append(a)
        i += 1
    return out


def world_record(
    m: LoadedMap, start: int, goal: int, path: Sequence[int], length: float
) -> Dict[str, Any]:
    """The world-coordinate fields of the JSON output; ``length_m`` is the path's length in
    metres (``length`` is in cells)."""
    info = m.info
    return {
        "length_m": length * info.resolution if path else None,
        "resolution": info.resolution,
        "origin": list(info.origin),
        "width": info.width,
        "height": info.height,
        "start_world": format_points([info.serial_centre(start)])[0],
        "goal_world": format_points([info.serial_centre(goal)])[0],
        "path_world": format_points(info.path_to_world(path)),
    }


def path_csv(m: LoadedMap, path: Sequence[int]) -> str:
    """One line per path cell: its serial and the world coordinates of its centre."""
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["serial", "x", "y"])
    for s, (x, y) in zip(path, format_points(m.info.path_to_world(path))):
        w.writerow([s, repr(x), repr(y)])
    return out.getvalue()


def dumps(record: Dict[str, Any]) -> str:
    return json.dumps(record, allow_nan=False)
