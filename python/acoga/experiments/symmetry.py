"""The eight symmetries of the square (rotations and mirrors) applied to a planning problem: the
map and its start and goal carried along. A planner whose answer does not depend on which way
the map faces gives the same distribution of results on all eight."""

from __future__ import annotations

from typing import Callable, Dict, Tuple

import numpy as np

from ..errors import Error
from ..grid import Grid

# Each acts on an image-oriented array (row 0 the top row); "rot90" turns the map a quarter
# counter-clockwise, "mirror_lr" swaps left and right, "transpose" mirrors about the main diagonal.
SYMMETRIES: Dict[str, Callable[[np.ndarray], np.ndarray]] = {
    "identity": lambda a: a,
    "rot90": lambda a: np.rot90(a, 1),
    "rot180": lambda a: np.rot90(a, 2),
    "rot270": lambda a: np.rot90(a, 3),
    "mirror_lr": lambda a: a[:, ::-1],
    "mirror_ud": lambda a: a[::-1, :],
    "transpose": lambda a: a.T,
    "antitranspose": lambda a: np.rot90(a, 2).T,
}


def transformed(grid: Grid, symmetry: str) -> Tuple[Grid, np.ndarray]:
    """The grid under ``symmetry`` and where each cell went: ``serials[s]`` is the new serial of
    old serial ``s`` (``serials[0]`` unused)."""
    try:
        f = SYMMETRIES[symmetry]
    except KeyError:
        raise Error(f"unknown symmetry {symmetry!r} (known: {', '.join(SYMMETRIES)})") from None
    h, w = grid.height, grid.width
    # Each array cell holds its serial: row r (from the top), column x is serial (h-1-r)*w + x + 1.
    serial_of = (np.arange(h)[::-1, None] * w + np.arange(w)[None, :] + 1)
    moved = np.ascontiguousarray(f(serial_of))
    new_h, new_w = moved.shape
    new_serial = (np.arange(new_h)[::-1, None] * new_w + np.arange(new_w)[None, :] + 1)
    serials = np.zeros(grid.size + 1, dtype=np.int64)
    serials[moved.ravel()] = new_serial.ravel()
    return Grid.from_array(np.ascontiguousarray(f(grid.to_array()))), serials


def transformed_problem(grid: Grid, start: int, goal: int, symmetry: str) -> Tuple[Grid, int, int]:
    """The grid, start and goal under ``symmetry``."""
    g, serials = transformed(grid, symmetry)
    return g, int(serials[start]), int(serials[goal])
