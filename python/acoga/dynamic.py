"""Planning on a map that changes: :class:`DStarLite`, the exact incremental planner a robot
uses when it learns its map as it drives (Koenig and Likhachev, 2002).

It has the verbs of a planning session: :meth:`~DStarLite.plan` a query, :meth:`~DStarLite.update`
cells of the map, :meth:`~DStarLite.replan` from where the robot now is; each plan returns a
:class:`~acoga.Result` (no history: D* Lite has no iterations). It is a reference beside the
planners of :data:`acoga.ALGORITHMS`, as A* is, not one of them.
"""

from __future__ import annotations

from typing import Any, Iterable, List, Optional, Union

import numpy as np

from . import _core
from ._internal import as_name
from .errors import ArgumentTypeError
from .grid import CellLike, Grid, HasGrid, grid_of, serial_of
from .paths import DEFAULT_DIAGONAL_RULE
from .planning import Result

#: The name results of :class:`DStarLite` carry as their ``algorithm``.
DSTAR_LITE = "dstar-lite"


def cells_of(grid: Grid, cells: Any, what: str) -> List[int]:
    """Cells given as serials or ``(x, y)`` pairs (any iterable of them, or an (n, 2) array) as
    serials; errors name ``what``."""
    if cells is None:
        return []
    if isinstance(cells, (str, bytes)) or not isinstance(cells, (Iterable, np.ndarray)):
        raise ArgumentTypeError(f"{what} must be a list of cells (serials or (x, y) pairs), got {type(cells).__name__}")
    return [serial_of(grid, c, f"{what}[{i}]") for i, c in enumerate(cells)]


class DStarLite:
    """D* Lite on its own copy of a map: exact paths (as A*'s from scratch) on a map that
    changes, each replan repairing only what the changes reach.

    Parameters
    ----------
    grid : Grid or LoadedMap
        The map as first known; the object keeps a copy, which :meth:`update` changes.
    diagonal : str, optional
        The diagonal rule (one of :data:`acoga.DIAGONAL_RULES`).

    Examples
    --------
    >>> import acoga
    >>> d = acoga.DStarLite(acoga.Grid.from_array([[0, 0, 0], [0, 0, 0], [0, 0, 0]]))
    >>> d.plan((0, 0), (2, 2)).length
    2.8284271247461903
    >>> d.update(blocked=[(1, 1)])
    >>> round(d.replan((0, 0)).length, 4)
    4.0
    """

    __slots__ = ("_core", "_goal", "_sized")

    def __init__(self, grid: Union[Grid, HasGrid], diagonal: str = DEFAULT_DIAGONAL_RULE) -> None:
        g = grid_of(grid)
        self._core = _core.DStarLite(g._core, as_name(diagonal, "diagonal"))
        self._goal: Optional[int] = None
        self._sized = g  # the map as given: only its size is read, to count (x, y) cells

    @property
    def grid(self) -> Grid:
        """A copy of the map as it now is (after every :meth:`update`)."""
        return Grid(self._core.grid)

    @property
    def diagonal(self) -> str:
        """The diagonal rule."""
        return self._core.diagonal

    @property
    def goal(self) -> Optional[int]:
        """The serial of the goal of the last :meth:`plan`, None before one."""
        return self._goal

    @property
    def expansions(self) -> int:
        """Vertices expanded since the object was made, the searches' cost with the machine left out."""
        return self._core.expansions

    def plan(self, start: CellLike, goal: CellLike) -> Result:
        """A search from scratch from ``start`` to ``goal`` (serials or ``(x, y)``, y = 0 the
        bottom row), on the map as it now is. Status ``"unreachable"`` when no path exists."""
        s, t = serial_of(self._sized, start, "start"), serial_of(self._sized, goal, "goal")
        core = self._core.plan(s, t)
        self._goal = t
        return Result(core, DSTAR_LITE, s, t)

    def update(self, blocked: Iterable[CellLike] = (), freed: Iterable[CellLike] = ()) -> None:
        """Block and free cells of the map, without planning; the next :meth:`replan` repairs
        what they reach. A cell in both lists, or off the map, is an error and changes nothing."""
        self._core.update(cells_of(self._sized, blocked, "blocked"), cells_of(self._sized, freed, "freed"))

    def replan(self, start: CellLike) -> Result:
        """The path from a new ``start`` to the goal of the last :meth:`plan`, on the map as it
        now is, by repairing the last search."""
        s = serial_of(self._sized, start, "start")
        core = self._core.replan(s)
        return Result(core, DSTAR_LITE, s, self._goal if self._goal is not None else 0)

    def __repr__(self) -> str:
        return f"DStarLite({self._sized.width} x {self._sized.height}, diagonal={self.diagonal!r}, goal={self._goal})"
