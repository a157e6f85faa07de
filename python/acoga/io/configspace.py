"""Grids derived for planning: obstacles inflated by a robot's radius, and coarser cells.

Inflation builds the configuration space of a round robot so that a path of cell centres
planned on it as for a point is safe for the robot: a cell is blocked when a disc of the
robot's radius centred on the cell's centre overlaps (not merely touches) an obstacle cell's
square. So a radius of 0.5 cells (a robot as wide as a cell) blocks nothing new, a radius of 1
blocks the 8 neighbours of each obstacle. Cells off the map count as obstacles unless
``outside="free"``. Moves between two free cells of the inflated grid keep the robot clear when
diagonal steps may not cut corners (rule ``only_when_no_obstacle``, the default): along a
straight or diagonal step the robot is never closer to an obstacle square than at an end or at
one of the two cells beside the step, which that rule also requires free.
"""

from __future__ import annotations

import math

import numpy as np

from .._internal import check_factor
from ..errors import Error
from ..grid import Grid

OUTSIDE_POLICIES = ("obstacle", "free")
_FAR = np.int32(1 << 30)


def _reach(r: float, ey: float) -> int:
    """The largest dx >= 0 for which the square at (dx, dy) overlaps the disc of radius r at the
    origin, where ey = max(|dy| - 0.5, 0); -1 when none does. Exact in the squares."""
    if ey * ey >= r * r:
        return -1
    d = max(0, math.ceil(math.sqrt(r * r - ey * ey) + 0.5) - 1)

    def overlaps(dx: int) -> bool:
        ex = max(dx - 0.5, 0.0)
        return ex * ex + ey * ey < r * r

    while d > 0 and not overlaps(d):
        d -= 1
    while overlaps(d + 1):
        d += 1
    return d


def _row_distance(blocked: np.ndarray) -> np.ndarray:
    """For each cell, the horizontal distance |dx| to the nearest obstacle in its row."""
    w = blocked.shape[1]
    idx = np.arange(w, dtype=np.int32)
    left = np.where(blocked, idx, -_FAR)
    np.maximum.accumulate(left, axis=1, out=left)
    right = np.where(blocked, idx, _FAR)
    right = np.minimum.accumulate(right[:, ::-1], axis=1)[:, ::-1]
    return np.minimum(idx - left, right - idx)


def inflate(grid: Grid, radius_cells: float, *, outside: str = "obstacle") -> Grid:
    """The configuration space of a round robot: the grid with obstacles grown by its radius.

    A cell is blocked when a disc of the robot's radius centred on the cell's centre overlaps
    (not merely touches) an obstacle cell's square: a radius of 0.5 cells blocks nothing new, a
    radius of 1 the 8 neighbours of each obstacle. A path planned on the result under the
    default diagonal rule ``only_when_no_obstacle`` keeps the whole robot clear of every
    obstacle.

    Parameters
    ----------
    grid : Grid
        The map.
    radius_cells : float
        The robot's radius in cells (divide metres by the resolution, or use
        :meth:`LoadedMap.inflated`), finite and at least 0.
    outside : str, optional
        ``"obstacle"`` (cells off the map count as obstacles) or ``"free"``.

    Returns
    -------
    Grid
        The inflated grid, of the same size.

    Raises
    ------
    Error
        When the radius is not a finite non-negative number or ``outside`` is neither policy.
    """
    if isinstance(radius_cells, bool) or not isinstance(radius_cells, (int, float)):
        raise Error(f"robot radius must be a number of cells, got {radius_cells!r}")
    r = float(radius_cells)
    if not math.isfinite(r) or r < 0:
        raise Error(f"robot radius must be finite and non-negative, got {radius_cells!r}")
    if outside not in OUTSIDE_POLICIES:
        raise Error(f"outside={outside!r}: cells off the map are 'obstacle' or 'free'")
    a = grid.to_array().astype(bool)
    h, w = a.shape
    # No two cells, the ring outside included, are farther apart than this: a larger radius
    # gives the same result, and clamping keeps the padding small.
    r = min(r, float(w + h + 4))
    if r <= 0.5:  # the disc stays inside its own cell
        return Grid.from_array(a)
    reach = math.ceil(r + 0.5) - 1  # the largest |dy| that can overlap
    pad = reach + 1
    padded = np.pad(a, pad, constant_values=(outside == "obstacle"))
    dist = _row_distance(padded)
    out = np.zeros((h, w), dtype=bool)
    for dy in range(-reach, reach + 1):
        dx = _reach(r, max(abs(dy) - 0.5, 0.0))
        if dx < 0:
            continue
        out |= dist[pad + dy : pad + dy + h, pad : pad + w] <= dx
    return Grid.from_array(out | a)


def coarsen(grid: Grid, factor: int) -> Grid:
    """A grid ``factor`` times coarser, blocked wherever any of its fine cells is.

    Coarse cell (X, Y) covers fine cells x in [X*f, X*f + f), y in [Y*f, Y*f + f) (y up, so the
    origin stays the lower-left corner). When the size is not a multiple of the factor, the last
    coarse column and top coarse row reach past the map, and the part outside counts as
    blocked: a coarse cell is free only where the whole of it is known to be free.

    Parameters
    ----------
    grid : Grid
        The map.
    factor : int
        Fine cells per coarse cell along each side, at least 1.

    Returns
    -------
    Grid
        The coarse grid, ceil(width / factor) x ceil(height / factor) cells.

    Raises
    ------
    Error
        When the factor is not a positive integer.
    """
    return Grid.from_array(coarse_cells(grid.to_array().astype(bool), check_factor(factor), every=False))


def coarse_cells(mask: np.ndarray, factor: int, *, every: bool) -> np.ndarray:
    """A cell mask (H, W), row 0 the top row, ``factor`` times coarser, grouped as
    :func:`coarsen` groups cells (from the lower-left corner; the part of a coarse cell past the
    map's edge counting as set): a coarse cell is set when any of its fine cells is, or, with
    ``every``, when all of them are."""
    bottom_first = mask[::-1]
    h, w = bottom_first.shape
    f = factor
    hc, wc = -(-h // f), -(-w // f)
    padded = np.ones((hc * f, wc * f), dtype=bool)
    padded[:h, :w] = bottom_first
    blocks = padded.reshape(hc, f, wc, f)
    coarse = blocks.all(axis=(1, 3)) if every else blocks.any(axis=(1, 3))
    return np.asarray(coarse)[::-1]
