"""The scenario families a robot is benchmarked on with :func:`~acoga.navigate`, each generated
from a map, a query and a seed:

- ``unknown_terrain``: the map is true and the robot knows none of it (``prior="unknown"``).
- ``appearing_obstacles``: the robot knows the map; boxes of 3 x 3 cells appear on its remaining
  path at random steps, at least ``sensor_radius + 2`` cells ahead of it (out of its sensor's
  reach when they appear), never cutting it off from the goal. They are placed on the path the
  robot is following, so each replanner meets its own.
- ``stale_prior``: the robot knows the map as it was; the true map has random boxes added (2 to
  6 cells a side, one for every 1,024 cells of the map and at least 4, half of them centred on
  random cells of the prior's shortest path so that the prior is wrong where it matters), none
  cutting the start off from the goal.

A family's draws come from ``numpy.random.default_rng(seed)`` alone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Dict, List, Sequence, Tuple, Union

import numpy as np

from ..grid import Grid
from ..paths import shortest_path
from .drive import XY, ChangeSource

#: The side of an appearing obstacle, in cells.
APPEARING_SIDE = 3
#: Appearing obstacles a scenario: at most this many, at random steps of the drive.
APPEARING_COUNT = 3
#: stale_prior: a box for every this many cells of the map (at least STALE_MIN_BOXES).
STALE_CELLS_A_BOX = 1024
STALE_MIN_BOXES = 4
STALE_SIDES = (2, 6)


@dataclass(frozen=True)
class Scenario:
    """One scenario of a family: the true map at step 0, what the robot believes, the changes
    (none, or a function making them as the robot drives), the query and the seed."""

    family: str
    truth: Grid
    prior: Union[str, Grid]
    changes: Union[Tuple[()], ChangeSource]
    start: int
    goal: int
    seed: int

    def navigate_kwargs(self) -> Dict[str, Any]:
        """What :func:`acoga.navigate` takes of it beside the map and the query."""
        return {"prior": self.prior, "changes": self.changes}


def unknown_terrain(grid: Grid, start: int, goal: int, *, seed: int, sensor_radius: float) -> Scenario:
    """The map as it is, unknown to the robot."""
    return Scenario("unknown_terrain", grid, "unknown", (), start, goal, seed)


def _connected(cells: np.ndarray, a: XY, b: XY) -> bool:
    g = Grid.from_array(cells)
    return math.isfinite(shortest_path(g, g.serial(*a), g.serial(*b))[0])


def appearing_obstacles(grid: Grid, start: int, goal: int, *, seed: int, sensor_radius: float) -> Scenario:
    """The map known; 3 x 3 boxes appear on the robot's remaining path as it drives."""
    rng = np.random.default_rng(seed)
    length, path = shortest_path(grid, start, goal)
    horizon = max(2, int(0.7 * len(path))) if path else 2
    when = set(int(s) for s in rng.integers(1, horizon, APPEARING_COUNT))
    goal_xy = grid.xy(goal)
    half = APPEARING_SIDE // 2
    reach = sensor_radius + 2

    def source(step: int, robot: XY, plan: List[XY], truth: np.ndarray) -> Tuple[Sequence[XY], Sequence[XY]]:
        if step not in when:
            return (), ()
        h, w = truth.shape
        ahead = [p for p in plan if math.hypot(p[0] - robot[0], p[1] - robot[1]) >= reach and p != goal_xy]
        for i in rng.permutation(len(ahead))[:20]:
            cx, cy = ahead[int(i)]
            box = [(x, y) for y in range(cy - half, cy + half + 1) for x in range(cx - half, cx + half + 1)
                   if 0 <= x < w and 0 <= y < h and not truth[h - 1 - y, x] and (x, y) != goal_xy
                   and math.hypot(x - robot[0], y - robot[1]) >= reach]
            trial = truth.copy()
            for x, y in box:
                trial[h - 1 - y, x] = 1
            if box and _connected(trial, robot, goal_xy):
                return box, ()
        return (), ()

    return Scenario("appearing_obstacles", grid, "map", source, start, goal, seed)


def stale_prior(grid: Grid, start: int, goal: int, *, seed: int, sensor_radius: float) -> Scenario:
    """The robot believes the map; the truth has random boxes added, the query still connected."""
    rng = np.random.default_rng(seed)
    truth = grid.to_array().copy()
    h, w = truth.shape
    ends = {grid.xy(start), grid.xy(goal)}
    _, known = shortest_path(grid, start, goal)
    for k in range(max(STALE_MIN_BOXES, grid.size // STALE_CELLS_A_BOX)):
        side = int(rng.integers(STALE_SIDES[0], STALE_SIDES[1] + 1))
        if k % 2 and known:  # on the path the prior knows
            cx, cy = grid.xy(known[int(rng.integers(0, len(known)))])
            x0, y0 = max(0, cx - side // 2), max(0, cy - side // 2)
        else:
            x0, y0 = int(rng.integers(0, max(1, w - side + 1))), int(rng.integers(0, max(1, h - side + 1)))
        cells = [(x, y) for y in range(y0, min(h, y0 + side)) for x in range(x0, min(w, x0 + side))]
        if ends & set(cells):
            continue
        trial = truth.copy()
        for x, y in cells:
            trial[h - 1 - y, x] = 1
        if _connected(trial, grid.xy(start), grid.xy(goal)):
            truth = trial
    return Scenario("stale_prior", Grid.from_array(truth), grid, (), start, goal, seed)


#: The families by name, each ``family(grid, start, goal, seed=..., sensor_radius=...)``.
FAMILIES: Dict[str, Callable[..., Scenario]] = {
    "unknown_terrain": unknown_terrain,
    "appearing_obstacles": appearing_obstacles,
    "stale_prior": stale_prior,
}
