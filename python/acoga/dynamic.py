"""Planning on a map that changes: a planner of the registry in a :class:`Session`, and
:class:`DStarLite`, the exact incremental planner a robot uses when it learns its map as it
drives (Koenig and Likhachev, 2002).

Both have the same verbs: ``plan`` a query, ``update`` cells of the map, ``replan`` from where
the robot now is; each plan returns a :class:`~acoga.Result`. D* Lite is a reference beside the
planners of :data:`acoga.ALGORITHMS`, as A* is, not one of them.
"""

from __future__ import annotations

from typing import Any, Iterable, List, Optional, Union

import numpy as np

from . import _core
from ._internal import as_name, unknown_name
from .errors import ArgumentTypeError, Error
from .grid import CellLike, Grid, HasGrid, grid_of, serial_of
from .paths import DEFAULT_DIAGONAL_RULE
from .planners import DEFAULT_ALGORITHM, check_algorithm
from .planning import ParamValue, Result, check_param_names, check_preset, check_seed

#: The name results of :class:`DStarLite` carry as their ``algorithm``.
DSTAR_LITE = "dstar-lite"
#: What a :class:`Session`'s replan reuses of the plans before it.
REUSES = tuple(_core.REUSES)
#: The reuse a session has unless told: the last path, carried over.
DEFAULT_REUSE = "path"
#: ``reuse="local"``'s radius unless told, in cells.
DEFAULT_RESET_RADIUS = float(_core.DEFAULT_RESET_RADIUS)


def stream_seed(seed: int, k: int) -> int:
    """The seed plan k of a session seeded ``seed`` draws from: ``seed`` itself for the first
    plan (k = 0), a SplitMix64 mix of the two for replan k. With ``reuse="none"``, replan k is
    :func:`acoga.plan` with this seed on the map as it then is, record for record."""
    return _core.stream_seed(check_seed(seed), int(k))


def cells_of(grid: Grid, cells: Any, what: str) -> List[int]:
    """Cells given as serials or ``(x, y)`` pairs (any iterable of them, or an (n, 2) array) as
    serials; errors name ``what``."""
    if cells is None:
        return []
    if isinstance(cells, (str, bytes)) or not isinstance(cells, (Iterable, np.ndarray)):
        raise ArgumentTypeError(f"{what} must be a list of cells (serials or (x, y) pairs), got {type(cells).__name__}")
    return [serial_of(grid, c, f"{what}[{i}]") for i, c in enumerate(cells)]


class _OnAChangingMap:
    """What a Session and DStarLite share: a compiled object with plan, update and replan on
    its own copy of a map, cells read as serials or (x, y) pairs of the map as given."""

    __slots__ = ("_core", "_goal", "_sized")
    _name = ""  # the algorithm results carry

    def __init__(self, core: Any, grid: Grid) -> None:
        self._core = core
        self._goal: Optional[int] = None
        self._sized = grid  # the map as given: only its size is read, to count (x, y) cells

    @property
    def grid(self) -> Grid:
        """A copy of the map as it now is (after every :meth:`update`)."""
        return Grid(self._core.grid)

    @property
    def goal(self) -> Optional[int]:
        """The serial of the goal of the last :meth:`plan`, None before one."""
        return self._goal

    def _plan(self, start: CellLike, goal: CellLike) -> Result:
        s, t = serial_of(self._sized, start, "start"), serial_of(self._sized, goal, "goal")
        core = self._core.plan(s, t)
        self._goal = t
        return Result(core, self._algorithm(), s, t)

    def update(self, blocked: Iterable[CellLike] = (), freed: Iterable[CellLike] = ()) -> None:
        """Block and free cells of the map, without planning. A cell in both lists, or off the
        map, is an error and changes nothing."""
        self._core.update(cells_of(self._sized, blocked, "blocked"), cells_of(self._sized, freed, "freed"))

    def blocked_step(self, path: Iterable[CellLike]) -> Optional[int]:
        """Where the map as it now is stops a path, under this object's rule: the index i of the
        first step ``path[i] -> path[i + 1]`` that is not a legal move, 0 when the first cell is
        an obstacle, None when the whole path is open (as :func:`acoga.blocked_step`). After an
        :meth:`update`, whether the robot's plan still holds, at the cost of the path's length."""
        a = np.asarray(path)
        # Serials go straight to the core, which checks them: this runs after every sensed change.
        serials = a.tolist() if a.ndim == 1 and a.dtype.kind in "iu" else cells_of(self._sized, path, "path")
        i = self._core.first_illegal_step(serials)
        return None if i < 0 else int(i)

    def _replan(self, start: CellLike) -> Result:
        s = serial_of(self._sized, start, "start")
        core = self._core.replan(s)
        return Result(core, self._algorithm(), s, self._goal if self._goal is not None else 0)

    def _algorithm(self) -> str:
        return self._name


class Session(_OnAChangingMap):
    """A planner of the registry on its own copy of a map that changes, asked again and again
    for one goal from where the robot now is.

    Parameters
    ----------
    grid : Grid or LoadedMap
        The map as first known; the session keeps a copy, which :meth:`update` changes.
    algorithm : str, optional
        A planner of :data:`acoga.ALGORITHMS` (default ``"aca-ga"``, as :func:`acoga.plan`).
    diagonal : str, optional
        The diagonal rule (one of :data:`acoga.DIAGONAL_RULES`).
    seed : int, optional
        The session's seed: plan k draws from :func:`stream_seed` of it and k.
    reuse : str, optional
        What a replan takes from the plans before it, one of :data:`REUSES`: ``"none"``, a cold
        plan; ``"path"`` (default), the last plan's path carried over (cut behind the robot, its
        cells blocked since dropped and the gaps rejoined by the GA's insertion walks) and handed
        to the planner in place of the corridor's paths (a colony's path to beat, an individual
        of the GA's first population, SA's first solution), the corridor's phase then not run;
        ``"keep"``, also what the planner learnt: a colony's pheromone field where it moved from
        its first level, the GA's final population and SA's current solution, the paths carried
        over as the best one is; ``"local"``, keep less what lies within ``reset_radius`` cells
        of a cell changed since the last plan (the field there back to its first level, the
        paths through there dropped). The default is ``"path"`` because, in the benchmark of
        docs/dynamic.md, keep and local drove as far and cost more per replan.
    reset_radius : float, optional
        ``"local"``'s radius in cells (default 8).
    preset : str, optional
        The parameters' preset, as :func:`acoga.plan` takes it.
    reference : bool, optional
        An A* for c* on every plan, timed apart, as :func:`acoga.plan` does (default True).
    **params : int, float or str
        Parameters by name over the preset.
    """

    __slots__ = {
        "algorithm": "The planner, one of :data:`acoga.ALGORITHMS`.",
        "reuse": "What a replan reuses, one of :data:`REUSES`.",
        "seed": "The session's seed; plan k draws from ``stream_seed(seed, k)``.",
        "diagonal": "The diagonal rule.",
    }

    def __init__(self, grid: Union[Grid, HasGrid], algorithm: str = DEFAULT_ALGORITHM,
                 diagonal: str = DEFAULT_DIAGONAL_RULE, *, seed: int = 0, reuse: str = DEFAULT_REUSE,
                 preset: str = "default", reference: bool = True, reset_radius: float = DEFAULT_RESET_RADIUS,
                 **params: ParamValue) -> None:
        g = grid_of(grid)
        self.algorithm = check_algorithm(algorithm)
        self.reuse = as_name(reuse, "reuse")
        if self.reuse not in REUSES:
            raise Error(unknown_name("reuse", self.reuse, REUSES))
        self.seed = check_seed(seed)
        self.diagonal = as_name(diagonal, "diagonal")
        check_param_names(params)
        super().__init__(_core.Session(g._core, self.algorithm, self.diagonal, self.seed, self.reuse,
                                       check_preset(preset), params, bool(reference), float(reset_radius)), g)

    def _algorithm(self) -> str:
        return self.algorithm

    @property
    def replans(self) -> int:
        """Replans since the last :meth:`plan`."""
        return self._core.replans

    def plan(self, start: CellLike, goal: CellLike) -> Result:
        """A new query, planned as :func:`acoga.plan` plans it with the session's seed (what
        was carried from an earlier query is dropped)."""
        return self._plan(start, goal)

    def replan(self, start: CellLike) -> Result:
        """The path from a new ``start`` to the goal of the last :meth:`plan` on the map as it
        now is, warm as ``reuse`` says. Its ``seconds``, ``cpu_seconds`` and ``ant_steps``
        include carrying the last path over; status ``"unreachable"`` when an update blocked
        the goal or cut it off."""
        return self._replan(start)

    def __repr__(self) -> str:
        return (f"Session({self.algorithm}, {self._sized.width} x {self._sized.height}, reuse={self.reuse!r}, "
                f"seed={self.seed}, goal={self._goal})")


class DStarLite(_OnAChangingMap):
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

    __slots__ = ()
    _name = DSTAR_LITE

    def __init__(self, grid: Union[Grid, HasGrid], diagonal: str = DEFAULT_DIAGONAL_RULE) -> None:
        g = grid_of(grid)
        super().__init__(_core.DStarLite(g._core, as_name(diagonal, "diagonal")), g)

    @property
    def diagonal(self) -> str:
        """The diagonal rule."""
        return self._core.diagonal

    @property
    def expansions(self) -> int:
        """Vertices expanded since the object was made, the searches' cost with the machine left out."""
        return self._core.expansions

    def plan(self, start: CellLike, goal: CellLike) -> Result:
        """A search from scratch from ``start`` to ``goal`` (serials or ``(x, y)``, y = 0 the
        bottom row), on the map as it now is. Status ``"unreachable"`` when no path exists."""
        return self._plan(start, goal)

    def replan(self, start: CellLike) -> Result:
        """The path from a new ``start`` to the goal of the last :meth:`plan`, on the map as it
        now is, by repairing the last search."""
        return self._replan(start)

    def __repr__(self) -> str:
        return f"DStarLite({self._sized.width} x {self._sized.height}, diagonal={self.diagonal!r}, goal={self._goal})"
