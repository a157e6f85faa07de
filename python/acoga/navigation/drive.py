"""A robot that learns its map as it drives (``acoga navigate``): it holds a belief map, moves
one cell a step along its plan, senses the cells within a radius of it, and replans only when
what it sensed blocks the rest of its path.

The sensor sees every cell whose centre lies within ``sensor_radius`` cells of the robot's (a
disc, no occlusion: walls do not hide what is behind them). A cell the robot has not sensed is
believed free unless the prior says otherwise. Changes of the true map (:class:`Change`, or
``--changes FILE``) happen at given steps, before the robot senses.

The replanners are D* Lite (``"dstar-lite"``, :class:`acoga.DStarLite`, repairing its last
search), A* from scratch at each replan (``"astar"``), both exact, and every planner of
:data:`acoga.ALGORITHMS` in a :class:`acoga.Session` (``reuse`` says what its replans reuse).
"""

from __future__ import annotations

import csv
import math
import statistics
import time
from dataclasses import dataclass, field
from pathlib import Path as FilePath
from typing import Any, Callable, Dict, Iterable, List, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np

from .. import _core
from ..dynamic import DEFAULT_RESET_RADIUS, DEFAULT_REUSE, DStarLite, Session, cells_of
from .._internal import progress_bar
from ..errors import ArgumentTypeError, Error, FileFormatError
from ..grid import CellLike, Grid, HasGrid, grid_of, serial_of
from ..paths import DEFAULT_DIAGONAL_RULE, blocked_step, shortest_path
from ..planners import ALGORITHMS
from ..planning import ParamValue

#: The exact replanners navigate drives beside the planners of :data:`acoga.ALGORITHMS`.
REPLANNERS = ("dstar-lite", "astar")
PRIORS = ("unknown", "map")
#: The sensor must see the 8 cells around the robot, the next of which it moves to.
MIN_SENSOR_RADIUS = 1.5

XY = Tuple[int, int]
#: Changes made as the robot drives (the scenario families' obstacles that appear ahead of it):
#: called at each step with the step, the robot's cell, its remaining plan and the true map
#: (row 0 the top, 1 blocked; not to be changed), it returns the cells to block and to free.
ChangeSource = Callable[[int, XY, List[XY], np.ndarray], Tuple[Sequence[XY], Sequence[XY]]]


@dataclass(frozen=True)
class Change:
    """Cells of the true map blocked and freed at a step (0: before the robot first senses;
    step k: after its k-th move). Cells are serials or ``(x, y)``, y = 0 the bottom row."""

    #: The step it happens at, 0 before the robot first senses and k after its k-th move.
    step: int
    #: The cells that become obstacles.
    blocked: Tuple[CellLike, ...] = ()
    #: The cells that become free.
    freed: Tuple[CellLike, ...] = ()


@dataclass
class DriveLog:
    """What a drive learnt step by step, for its picture (``navigate(record=True)``,
    :func:`acoga.navigation.write_gif`); not part of the record."""

    #: The belief after the robot first sensed, row 0 the top, 1 blocked.
    belief: np.ndarray
    #: The true map as the drive ended, the same way.
    truth: np.ndarray
    #: The cells the robot learnt were blocked and free after each move, move k at index k - 1.
    sensed: List[Tuple[List[XY], List[XY]]] = field(default_factory=list)
    #: The plans by the step each was made at (0 the first), as serials from the robot's cell.
    plans: Dict[int, List[int]] = field(default_factory=dict)


@dataclass
class Navigation:
    """What one drive did; :meth:`to_dict` is its record (``pandas.DataFrame([n.to_dict()])``)."""

    #: Which replanner drove, ``"dstar-lite"``, ``"astar"`` or a planner of :data:`acoga.ALGORITHMS`.
    algorithm: str
    #: The diagonal rule of the robot's moves.
    diagonal: str
    #: The sensor's radius in cells.
    sensor_radius: float
    #: ``"unknown"``, ``"map"``, or ``"file"`` for a prior map given.
    prior: str
    #: The serial of the start cell.
    start: int
    #: The serial of the goal cell.
    goal: int
    #: ``"reached"``, ``"unreachable"`` (a replan found no path on the belief) or ``"max_steps"``.
    status: str
    #: The length driven, in cells.
    travelled: float
    #: c* from the start on the true final map, in cells (inf where there is none).
    omniscient: float
    #: Moves made.
    steps: int
    #: Plans after the first.
    replans: int
    #: The CPU seconds of every plan, the first included.
    plan_cpu_seconds: float
    #: The CPU seconds of each replan, in order.
    replan_cpu_seconds: List[float] = field(default_factory=list)
    #: The cells driven through as serials, the start first.
    trail: List[int] = field(default_factory=list)
    #: The same as ``(x, y)`` pairs, y = 0 the bottom row.
    trail_xy: List[Tuple[int, int]] = field(default_factory=list)
    #: Metres a cell, on a map with a place in the world (None otherwise).
    resolution: Optional[float] = None
    #: The trail as world points in metres, on such a map (None otherwise).
    trail_world: Optional[List[Tuple[float, float]]] = None
    #: A planner's ant steps over every plan (0 for the exact replanners).
    ant_steps: int = 0
    #: A planner's session's reuse (None for the exact replanners).
    reuse: Optional[str] = None
    #: A planner's session's seed (None for the exact replanners).
    seed: Optional[int] = None
    #: With ``reference=True``, each replan's gap to c* on the belief map it planned on, in
    #: order (empty otherwise, and for the exact replanners, whose gap is 0).
    replan_gaps: List[float] = field(default_factory=list)
    #: The cells an exact replanner expanded over every plan, None for a planner; A* from
    #: scratch each time and D* Lite repairing its search count them alike, a cell taken off
    #: the open list and expanded.
    expansions: Optional[int] = None
    #: The same for each replan, in order.
    replan_expansions: List[int] = field(default_factory=list)
    #: The drive step by step, with ``record=True`` (None otherwise; not part of :meth:`to_dict`).
    log: Optional[DriveLog] = field(default=None, repr=False)

    @property
    def reached(self) -> bool:
        """Whether the robot arrived at the goal."""
        return self.status == "reached"

    def to_dict(self) -> Dict[str, Any]:
        """The record: every field above (infinities as None, as JSON has no infinity), the
        median and largest replan CPU, and ``travelled_m`` on a map with a resolution."""
        cpu = self.replan_cpu_seconds
        d: Dict[str, Any] = {
            "algorithm": self.algorithm, "diagonal": self.diagonal, "sensor_radius": self.sensor_radius,
            "prior": self.prior, "start": self.start, "goal": self.goal, "reached": self.reached,
            "status": self.status, "travelled": self.travelled,
            "omniscient": self.omniscient if math.isfinite(self.omniscient) else None,
            "steps": self.steps, "replans": self.replans, "plan_cpu_seconds": self.plan_cpu_seconds,
            "replan_cpu_median": statistics.median(cpu) if cpu else None,
            "replan_cpu_max": max(cpu) if cpu else None,
            "replan_gap_median": statistics.median(self.replan_gaps) if self.replan_gaps else None,
            "replan_gap_max": max(self.replan_gaps) if self.replan_gaps else None,
            "replan_gaps": list(self.replan_gaps),
            "expansions": self.expansions,
            "replan_expansions_median": statistics.median(self.replan_expansions) if self.replan_expansions else None,
            "ant_steps": self.ant_steps, "reuse": self.reuse, "seed": self.seed,
            "trail": list(self.trail), "trail_xy": [list(p) for p in self.trail_xy],
        }
        if self.resolution is not None:
            d["resolution"] = self.resolution
            d["travelled_m"] = self.travelled * self.resolution
            d["trail_world"] = [list(p) for p in self.trail_world or []]
        return d


class _Plan(NamedTuple):
    """What the drive reads of one plan: the path as serials, its CPU, the ant steps, the gap to
    c* on the belief (NaN unmeasured) and the cells an exact search expanded (0 for a planner)."""

    path: List[int]
    cpu_seconds: float
    ant_steps: int
    gap: float
    expansions: int


class _AStarFromScratch:
    """The replanner verbs over A* from scratch: each plan searches the belief as it now is."""

    def __init__(self, belief: np.ndarray, diagonal: str) -> None:
        self._cells = belief.copy()  # row 0 the top, as Grid.from_array takes it
        self._diagonal = diagonal
        self._goal = 0
        self._grid: Optional[Grid] = None  # the belief as a Grid, once asked for since the last update

    def plan(self, start: int, goal: int) -> _Plan:
        self._goal = goal
        return self.replan(start)

    def update(self, blocked: Sequence[Tuple[int, int]], freed: Sequence[Tuple[int, int]]) -> None:
        h = self._cells.shape[0]
        for x, y in blocked:
            self._cells[h - 1 - y, x] = 1
        for x, y in freed:
            self._cells[h - 1 - y, x] = 0
        self._grid = None

    def grid(self) -> Grid:
        if self._grid is None:
            self._grid = Grid.from_array(self._cells)
        return self._grid

    def blocked_step(self, path: Sequence[int]) -> Optional[int]:
        return blocked_step(self.grid(), path, self._diagonal)

    def replan(self, start: int) -> _Plan:
        grid = self.grid()
        if not grid.is_free(self._goal):
            return _Plan([], 0.0, 0, math.nan, 0)
        t0 = time.thread_time()
        _, path, expanded = _core.astar(grid._core, start, self._goal, self._diagonal)
        return _Plan(path.tolist(), time.thread_time() - t0, 0, math.nan, int(expanded))


class _Verbs:
    """The replanner verbs over an object that has them (DStarLite, Session), its Results read."""

    def __init__(self, replanner: Any) -> None:
        self._replanner = replanner
        self._expanded = 0  # DStarLite's expansions before the plan

    def _read(self, r: Any) -> _Plan:
        total = getattr(self._replanner, "expansions", 0)
        expanded, self._expanded = total - self._expanded, total
        return _Plan(r.path, r.cpu_seconds, r.ant_steps, r.gap, expanded)

    def plan(self, start: int, goal: int) -> _Plan:
        return self._read(self._replanner.plan(start, goal))

    def update(self, blocked: Sequence[Tuple[int, int]], freed: Sequence[Tuple[int, int]]) -> None:
        self._replanner.update(blocked=list(blocked), freed=list(freed))

    def replan(self, start: int) -> _Plan:
        return self._read(self._replanner.replan(start))

    def blocked_step(self, path: Sequence[int]) -> Optional[int]:
        return self._replanner.blocked_step(path)


def read_changes(path: Union[str, FilePath]) -> List[Change]:
    """A changes file: CSV with the header ``step,x,y,change`` and a row a cell, ``change``
    ``block`` or ``free``, y = 0 the bottom row. Errors name the file and the line."""
    p = FilePath(path)
    try:
        text = p.read_text()
    except FileNotFoundError:
        raise Error(f"no such changes file: {p}") from None
    rows = list(csv.reader(text.splitlines()))
    if not rows or [c.strip() for c in rows[0]] != ["step", "x", "y", "change"]:
        raise FileFormatError(f"{p}:1: a changes file starts with the header step,x,y,change")
    by_step: Dict[int, Tuple[List[Tuple[int, int]], List[Tuple[int, int]]]] = {}
    for line, row in enumerate(rows[1:], start=2):
        if not row or not "".join(row).strip():
            continue
        if len(row) != 4:
            raise FileFormatError(f"{p}:{line}: expected 4 fields (step,x,y,change), got {len(row)}")
        try:
            step, x, y = (int(v) for v in row[:3])
        except ValueError:
            raise FileFormatError(f"{p}:{line}: step, x and y must be whole numbers, got {','.join(row[:3])}") from None
        if step < 0:
            raise FileFormatError(f"{p}:{line}: step {step} is negative")
        kind = row[3].strip()
        if kind not in ("block", "free"):
            raise FileFormatError(f"{p}:{line}: change must be block or free, got {kind!r}")
        by_step.setdefault(step, ([], []))[0 if kind == "block" else 1].append((x, y))
    return [Change(s, tuple(b), tuple(f)) for s, (b, f) in sorted(by_step.items())]


def _disc(radius: float) -> np.ndarray:
    r = int(math.floor(radius))
    dy, dx = np.mgrid[-r:r + 1, -r:r + 1]
    keep = dx * dx + dy * dy <= radius * radius
    return np.stack([dx[keep], dy[keep]], axis=1)


def navigate(
    grid: Union[Grid, HasGrid],
    start: CellLike,
    goal: CellLike,
    *,
    sensor_radius: float,
    algorithm: str = "dstar-lite",
    diagonal: str = DEFAULT_DIAGONAL_RULE,
    prior: Union[str, Grid, HasGrid] = "unknown",
    changes: Union[Iterable[Change], ChangeSource] = (),
    max_steps: Optional[int] = None,
    seed: int = 0,
    reuse: str = DEFAULT_REUSE,
    preset: str = "default",
    reset_radius: float = DEFAULT_RESET_RADIUS,
    record: bool = False,
    reference: bool = False,
    progress: bool = False,
    **params: ParamValue,
) -> Navigation:
    """Drive a robot from ``start`` to ``goal`` on ``grid`` (the true map at step 0) knowing
    only what its sensor has seen and what the prior says.

    Parameters
    ----------
    grid : Grid or LoadedMap
        The true map at step 0 (``changes`` change it later).
    start, goal : int or tuple of int
        Serials or ``(x, y)``, y = 0 the bottom row; both free on the true map at step 0.
    sensor_radius : float
        The robot senses every cell whose centre is within this many cells of its own (a disc,
        no occlusion); at least 1.5, so that it sees the cell it moves to.
    algorithm : str, optional
        ``"dstar-lite"`` (default), ``"astar"`` (A* from scratch at each replan), or a planner
        of :data:`acoga.ALGORITHMS`, planning in a :class:`acoga.Session` on the belief.
    diagonal : str, optional
        The diagonal rule of the robot's moves.
    prior : str, Grid or LoadedMap, optional
        What the robot believes before it senses: ``"unknown"`` (every cell free), ``"map"``
        (the true map at step 0), or a map of the same size.
    changes : iterable of Change or callable, optional
        Changes of the true map, each at its step (0: before the robot first senses; k: after
        its k-th move, before it senses); or a function that makes them as the robot drives,
        ``changes(step, robot_xy, plan_xy, truth) -> (blocked, freed)`` (the scenario families'
        appearing obstacles; ``truth`` the true map, row 0 the top, not to be changed).
    max_steps : int, optional
        Stop after this many moves (default 4 x the map's cells).
    seed, reuse, preset, reset_radius, **params
        A planner's session's (:class:`acoga.Session`); the exact replanners take none of them.
    record : bool, optional
        Keep the drive step by step in :attr:`Navigation.log`, for
        :func:`acoga.navigation.write_gif`.
    reference : bool, optional
        A planner's session also runs A* at each plan, for the gap of each replan to c* on the
        belief map it planned on (:attr:`Navigation.replan_gaps`). A*'s time is its own, in
        neither the replans' CPU nor the robot's; off by default, as a robot would drive.
    progress : bool, optional
        Count the robot's steps and replans on stderr (tqdm) once the drive takes more than a
        second; off by default (``acoga navigate`` turns it on).

    Returns
    -------
    Navigation
        Whether the goal was reached, the length driven, c* on the true final map, the replans
        and their CPU, and the trail.
    """
    truth_grid = grid_of(grid)
    if algorithm not in REPLANNERS + ALGORITHMS:
        raise Error(f"unknown replanner {algorithm!r}: navigate drives {', '.join(REPLANNERS + ALGORITHMS)}")
    exact = algorithm in REPLANNERS
    if exact and params:
        raise Error(f"{algorithm} is exact and takes no parameters, got {', '.join(params)}")
    if exact and reference:
        raise Error(f"{algorithm} is exact: reference measures the planners' replans against it")
    radius = float(sensor_radius)
    if not math.isfinite(radius) or radius < MIN_SENSOR_RADIUS:
        raise Error(f"sensor_radius must be at least {MIN_SENSOR_RADIUS} cells (the robot must see the cell it "
                    f"moves to), got {sensor_radius!r}")
    w, h = truth_grid.width, truth_grid.height
    s, t = serial_of(truth_grid, start, "start"), serial_of(truth_grid, goal, "goal")
    for what, c in (("start", s), ("goal", t)):
        if not 1 <= c <= truth_grid.size:
            raise Error(f"{what} {c} is off the map (serials run from 1 to {truth_grid.size})")
    truth = truth_grid.to_array().copy()  # row 0 the top
    if isinstance(prior, str):
        if prior not in PRIORS:
            raise Error(f"prior must be one of {', '.join(PRIORS)} or a map, got {prior!r}")
        belief = np.zeros_like(truth) if prior == "unknown" else truth.copy()
        prior_name = prior
    else:
        pg = grid_of(prior, "prior")
        if (pg.width, pg.height) != (w, h):
            raise Error(f"the prior is {pg.width} x {pg.height}, the map {w} x {h}: they must be the same size")
        belief = pg.to_array().copy()
        prior_name = "file"
    schedule: Dict[int, Tuple[List[Tuple[int, int]], List[Tuple[int, int]]]] = {}
    source: Optional[ChangeSource] = changes if callable(changes) else None
    for ch in () if source else changes:  # type: ignore[union-attr]
        if not isinstance(ch, Change):
            raise ArgumentTypeError(f"changes must be Change objects, got {type(ch).__name__}")
        step = int(ch.step)
        if step < 0:
            raise Error(f"a change's step must be 0 or more, got {step}")
        entry = schedule.setdefault(step, ([], []))
        for k, cells in ((0, ch.blocked), (1, ch.freed)):
            entry[k].extend(truth_grid.xy(c) for c in cells_of(truth_grid, cells, f"change at step {step}"))
    for step, (blocked, freed) in schedule.items():
        if set(blocked) & set(freed):
            raise Error(f"the changes at step {step} both block and free cell {sorted(set(blocked) & set(freed))[0]}")
    limit = 4 * truth_grid.size if max_steps is None else int(max_steps)
    if limit < 0:
        raise Error(f"max_steps must be 0 or more, got {max_steps}")

    def xy(serial: int) -> Tuple[int, int]:
        return (serial - 1) % w, (serial - 1) // w

    def serial(x: int, y: int) -> int:
        return y * w + x + 1

    def apply(step: int, pos: Tuple[int, int], plan: Sequence[int]) -> None:
        blocked, freed = schedule.get(step, ([], []))
        if source:
            made = source(step, pos, [xy(c) for c in plan], truth)
            blocked, freed = list(made[0]), list(made[1])
            for x, y in blocked + freed:
                if not (0 <= x < w and 0 <= y < h):
                    raise Error(f"the changes made at step {step} hold cell ({x}, {y}), off the {w} x {h} map")
        for x, y in blocked:
            if (x, y) == pos:
                raise Error(f"the change at step {step} blocks cell ({x}, {y}), where the robot is")
            truth[h - 1 - y, x] = 1
        for x, y in freed:
            truth[h - 1 - y, x] = 0

    disc = _disc(radius)

    def sense(pos: Tuple[int, int]) -> Tuple[List[Tuple[int, int]], List[Tuple[int, int]]]:
        cells = disc + np.array(pos)
        inside = (cells[:, 0] >= 0) & (cells[:, 0] < w) & (cells[:, 1] >= 0) & (cells[:, 1] < h)
        xs, ys = cells[inside, 0], cells[inside, 1]
        rows = h - 1 - ys
        d = np.flatnonzero(truth[rows, xs] != belief[rows, xs])
        cx, cy, cr = xs[d], ys[d], rows[d]
        now = truth[cr, cx]
        belief[cr, cx] = now
        blocked = [(int(x), int(y)) for x, y, v in zip(cx, cy, now) if v]
        freed = [(int(x), int(y)) for x, y, v in zip(cx, cy, now) if not v]
        return blocked, freed

    start_xy, goal_xy = xy(s), xy(t)
    for what, (x, y) in (("start", start_xy), ("goal", goal_xy)):
        if truth[h - 1 - y, x]:
            raise Error(f"{what} ({x}, {y}) is an obstacle on the true map")
    apply(0, start_xy, [])
    sense(start_xy)
    belief[h - 1 - start_xy[1], start_xy[0]] = 0
    if algorithm == "astar":
        planner: Any = _AStarFromScratch(belief, diagonal)
    elif algorithm == "dstar-lite":
        planner = _Verbs(DStarLite(Grid.from_array(belief), diagonal))
    else:  # the reference A*, when asked for, is timed apart: in neither the plan's CPU nor the robot's
        planner = _Verbs(Session(Grid.from_array(belief), algorithm, diagonal, seed=seed, reuse=reuse,
                                 preset=preset, reference=bool(reference), reset_radius=reset_radius, **params))
    path: List[int] = []
    cpu = 0.0
    steps_taken = expansions = 0
    if not belief[h - 1 - goal_xy[1], goal_xy[0]]:  # a goal the prior says is blocked: unreachable at once
        first = planner.plan(s, t)
        path, cpu, steps_taken, expansions = first.path, first.cpu_seconds, first.ant_steps, first.expansions
    total_cpu, replan_cpu, replan_gaps, replan_expansions = cpu, [], [], []
    log = DriveLog(belief.copy(), truth, plans={0: list(path)}) if record else None
    trail = [s]
    pos, at, steps, travelled, replans = start_xy, 0, 0, 0.0, 0
    status = "reached" if s == t else ""
    bar = progress_bar(None, f"{algorithm} drive", enabled=progress, unit="step")
    while not status:
        if not path:
            status = "unreachable"
            break
        if steps >= limit:
            status = "max_steps"
            break
        nxt = xy(path[at + 1])
        travelled += math.sqrt(2.0) if nxt[0] != pos[0] and nxt[1] != pos[1] else 1.0
        pos, at, steps = nxt, at + 1, steps + 1
        bar.update(1)
        trail.append(serial(*pos))
        if pos == goal_xy:
            status = "reached"
            break
        apply(steps, pos, path[at:])
        blocked, freed = sense(pos)
        if log:
            log.sensed.append((blocked, freed))
        if not blocked and not freed:
            continue
        planner.update(blocked, freed)
        if planner.blocked_step(path[at:]) is not None:
            again = planner.replan(serial(*pos))
            path, cpu, more = again.path, again.cpu_seconds, again.ant_steps
            if not exact and math.isfinite(again.gap):
                replan_gaps.append(again.gap)
            expansions += again.expansions
            replan_expansions.append(again.expansions)
            if log:
                log.plans[steps] = list(path)
            steps_taken += more
            at = 0
            replans += 1
            total_cpu += cpu
            replan_cpu.append(cpu)
            bar.set_postfix_str(f"{replans} replans", refresh=False)
    bar.close()
    final = Grid.from_array(truth)
    reachable_now = final.is_free(s) and final.is_free(t)
    omniscient = shortest_path(final, s, t, diagonal)[0] if reachable_now else math.inf
    info = getattr(grid, "info", None)
    nav = Navigation(algorithm, diagonal, radius, prior_name, s, t, status, travelled, omniscient, steps, replans,
                     total_cpu, replan_cpu, trail, [xy(c) for c in trail], ant_steps=steps_taken,
                     reuse=None if exact else reuse, seed=None if exact else int(seed), replan_gaps=replan_gaps,
                     expansions=expansions if exact else None,
                     replan_expansions=replan_expansions if exact else [], log=log)
    if info is not None:
        nav.resolution = float(info.resolution)
        nav.trail_world = [(float(p[0]), float(p[1])) for p in info.path_to_world(trail)]
    return nav
