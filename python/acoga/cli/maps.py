"""The map side of every subcommand that reads a map (plan, animate, experiment): the map, its
world frame and the robot as one option group, the query's start and goal however they are
given (cells, world points, a Moving AI scenario line, snapped), and output in metres. Kept
apart from main.py so that the planner options there stay short."""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from ..errors import Error
from ..io.configspace import coarse_cells
from ..io.maps import LoadedMap, load_map
from ..io.ros import UNKNOWN_POLICIES
from ..io.scenarios import Scenario, read_scenarios
from ..io.world import format_points, parse_point
from ..planning import Snap, Y_CONVENTION, query_endpoints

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
    g.add_argument("--scen", metavar="FILE",
                   help="take start and goal from a Moving AI .scen file (its y counts from the top; "
                        "read as it is), with --scen-line")
    g.add_argument("--scen-line", type=int, metavar="N", help="the line of --scen FILE to plan (as numbered in the file)")
    g.add_argument("--snap", type=float, metavar="M",
                   help="move a blocked start or goal to the nearest free cell within M metres (a goal "
                        "tolerance, as nav2's), and say so (default: off, a blocked end is an error)")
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


# The options' names in the messages of query_endpoints.
_OPTION_NAMES = {"start": "--start", "goal": "--goal", "start_world": "--start-world",
                 "goal_world": "--goal-world", "snap": "--snap M"}


@dataclass(frozen=True)
class Query:
    """A query's ends as the options gave them: the serials planned, the snaps made, the
    scenario line read (if any), and whether a cell was given as ``x,y``."""

    start: int
    goal: int
    snapped: Tuple[Snap, ...] = ()
    scenario: Optional[Scenario] = None
    xy: bool = False

    def failed(self, message: str) -> str:
        """A failed plan's message, with how y counts when a cell was given as ``x,y``."""
        return f"{message} ({Y_CONVENTION})" if self.xy else message


def _cell(text: Optional[str], option: str) -> Union[None, int, Tuple[int, int]]:
    """``--start`` / ``--goal``: a serial, or ``x,y`` with y = 0 the bottom row."""
    if text is None:
        return None
    try:
        if "," in text:
            x, y = (int(v) for v in text.split(","))
            return x, y
        return int(text)
    except ValueError as e:
        raise Error(f"{option} {text!r}: expected a serial or x,y ({e})") from None


def _scenario(args: argparse.Namespace) -> Optional[Scenario]:
    """The --scen line asked for, or None."""
    if args.scen is None:
        if args.scen_line is not None:
            raise Error("--scen-line N needs --scen FILE")
        return None
    given = [o for o in ("start", "goal", "start_world", "goal_world") if getattr(args, o) is not None]
    if given:
        raise Error(f"--scen gives the start and the goal: leave out --{given[0].replace('_', '-')}")
    scenarios = read_scenarios(args.scen)
    if not scenarios:
        raise Error(f"{args.scen}: no scenario lines")
    lines = f"lines {scenarios[0].line} to {scenarios[-1].line}"
    if args.scen_line is None:
        raise Error(f"--scen {args.scen}: say which line with --scen-line N ({lines})")
    for sc in scenarios:
        if sc.line == args.scen_line:
            return sc
    raise Error(f"--scen-line {args.scen_line}: {args.scen} has no scenario there ({lines})")


def _is_thesis_grid(m: LoadedMap) -> bool:
    """Whether the map is one of the thesis's (whose cases run corner to corner)."""
    from ..experiments.experiment import load_cases

    return any(c.grid() == m.grid for c in load_cases())


def query(args: argparse.Namespace, m: LoadedMap) -> Query:
    """Start and goal from --start / --goal (serial or x,y), --start-world / --goal-world
    (metres) or --scen / --scen-line, snapped as --snap allows. Without any, the thesis's
    maps run corner to corner (serial 1 to the last); any other map asks for them."""
    sc = _scenario(args)
    cells = [_cell(args.start, "--start"), _cell(args.goal, "--goal")]
    worlds = [None if t is None else parse_point(t, o)
              for t, o in ((args.start_world, "--start-world"), (args.goal_world, "--goal-world"))]
    conflict = any(c is not None and w is not None for c, w in zip(cells, worlds))  # query_endpoints says so
    if sc is None and not conflict:
        for i, (cell, world) in enumerate(zip(cells, worlds)):
            if cell is None and world is None:
                if not _is_thesis_grid(m):
                    raise Error(f"{args.map} is not one of the thesis's maps, whose cases run from corner to "
                                f"corner: give a {('start', 'goal')[i]} (--start and --goal: a serial or x,y with "
                                "y = 0 the bottom row; --start-world and --goal-world: X,Y in metres; or --scen "
                                "FILE --scen-line N)")
                cells[i] = (1, m.grid.size)[i]
    xy = any(isinstance(c, tuple) for c in cells)
    try:
        start, goal, snapped = query_endpoints(m, sc or cells[0], None if sc else cells[1],
                                               start_world=worlds[0], goal_world=worlds[1], snap=args.snap,
                                               names=_OPTION_NAMES)
    except Error as e:
        if sc is not None:
            raise Error(f"--scen {args.scen} line {sc.line}: {e}") from None
        raise
    return Query(start, goal, snapped, sc, xy)


def query_lines(args: argparse.Namespace, m: LoadedMap, q: Query) -> List[str]:
    """What a subcommand says of its query before its results: the --scen line read, with
    Moving AI's optimum, and the snaps made, a line each (which cell was asked for, which is
    planned, how far)."""
    grid = m.grid
    sc = q.scenario
    scen = [] if sc is None else [f"scenario {args.scen} line {sc.line}: Moving AI's optimum "
                                  f"{sc.optimal_length:.4f} cells"]
    return scen + [f"snapped {s.endpoint}: cell {grid.xy(s.requested)} (serial {s.requested}) is blocked; planning "
            f"{'from' if s.endpoint == 'start' else 'to'} cell {grid.xy(s.serial)} (serial {s.serial}) instead, "
            f"{s.distance:.4g} m away (--snap {args.snap:g})" for s in q.snapped]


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


def world_record(m: LoadedMap, q: Query, path: Sequence[int], length: float) -> Dict[str, Any]:
    """The world-coordinate fields of the JSON output; ``length_m`` is the path's length in
    metres (``length`` is in cells). ``snapped`` lists the snaps made (``Snap.to_dict``),
    ``scenario`` the --scen line read, with Moving AI's optimum, in cells."""
    info = m.info
    sc = q.scenario
    return {
        "length_m": length * info.resolution if path else None,
        "resolution": info.resolution,
        "origin": list(info.origin),
        "width": info.width,
        "height": info.height,
        "start_world": format_points([info.serial_centre(q.start)])[0],
        "goal_world": format_points([info.serial_centre(q.goal)])[0],
        "path_world": format_points(info.path_to_world(path)),
        "snapped": [s.to_dict() for s in q.snapped],
        "scenario": None if sc is None else {"line": sc.line, "optimal_length": sc.optimal_length},
    }


def in_metres(args: argparse.Namespace, m: LoadedMap) -> bool:
    """Whether the map has a resolution to speak in: a ROS yaml states one, --resolution gives one."""
    return m.info.format == "ros" or args.resolution is not None or m.info.resolution != 1.0


def world_text(m: LoadedMap, serials: Sequence[int]) -> str:
    """Cells' centres as ``x,y`` in metres, space-separated."""
    return " ".join(f"{x:g},{y:g}" for x, y in format_points(m.info.path_to_world(serials)))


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
