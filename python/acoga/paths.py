"""Paths as lists of serials: the exact optimum (A*), validity, length, loop erasure."""

from __future__ import annotations

import math
from typing import List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._internal import as_name, shared_doc
from .errors import Error
from .grid import CellLike, Grid, HasGrid, grid_of, serial_of

# What the queries' docstrings say alike (shortest_path, check_path, blocked_step).
_query_doc = shared_doc({
    "path_and_rule": """
        path : sequence of int
            The path as serials.
        diagonal : str, optional
            The diagonal rule (one of :data:`acoga.DIAGONAL_RULES`).""",
    "query_type_errors": """
        ArgumentTypeError
            When the map is neither a Grid nor a LoadedMap, start or goal is neither an integer
            nor a pair of them, or the rule is not a str.""",
})

DIAGONAL_RULES: Tuple[str, ...] = tuple(_core.DIAGONAL_RULES)
DEFAULT_DIAGONAL_RULE: str = _core.DEFAULT_DIAGONAL_RULE


def _serials(path: Sequence[int]) -> np.ndarray:
    a = np.asarray(path)
    if a.size == 0:
        return np.zeros(0, dtype=np.int64)
    if a.ndim != 1 or a.dtype.kind not in "iu":
        raise Error("a path is a 1-D sequence of integer cell serials")
    return a.astype(np.int64, copy=False)


@_query_doc
def shortest_path(
    grid: Union[Grid, HasGrid], start: CellLike, goal: CellLike, diagonal: str = DEFAULT_DIAGONAL_RULE
) -> Tuple[float, List[int]]:
    """The exact optimum c* by A* (octile heuristic), against which the thesis's indexes are
    computed.

    Parameters
    ----------
    grid : Grid or LoadedMap
        The map.
    start : int or tuple of int
        The start cell: its serial, or ``(x, y)`` with y = 0 the bottom row, as
        :func:`acoga.plan` takes it.
    goal : int or tuple of int
        The goal cell, as ``start``.
    diagonal : str, optional
        The diagonal rule (one of :data:`acoga.DIAGONAL_RULES`).

    Returns
    -------
    tuple
        ``(length, path)``: the shortest length in cells (moves cost 1 and √2) and a shortest
        path as serials from start to goal. An unreachable goal gives ``(math.inf, [])``.

    Raises
    ------
    {query_type_errors}
    Error
        When start or goal is off the map or on an obstacle, or the rule is unknown.
    """
    g = grid_of(grid)
    length, path = _core.shortest_path(
        g._core, serial_of(g, start, "start"), serial_of(g, goal, "goal"), as_name(diagonal, "diagonal")
    )
    return (math.inf if math.isinf(length) else float(length)), path.tolist()


@_query_doc
def check_path(
    grid: Union[Grid, HasGrid], start: CellLike, goal: CellLike, path: Sequence[int],
    diagonal: str = DEFAULT_DIAGONAL_RULE,
) -> Tuple[bool, str]:
    """Whether a path is valid: from start to goal by legal moves under the rule, through free
    cells, none twice.

    Parameters
    ----------
    grid : Grid or LoadedMap
        The map.
    start : int or tuple of int
        The cell the path must begin at: a serial or ``(x, y)``, y = 0 the bottom row.
    goal : int or tuple of int
        The cell the path must end at, as ``start``.
    {path_and_rule}

    Returns
    -------
    tuple
        ``(True, "")`` for a valid path, otherwise ``(False, reason)`` with the reason naming
        the first fault and its position (a cell off the map, an obstacle, an illegal move, a
        repeated cell, the wrong end).

    Raises
    ------
    {query_type_errors}
    Error
        When start or goal is off the map, the rule is unknown, or ``path`` is not a 1-D
        sequence of integers.
    """
    g = grid_of(grid)
    return _core.check_path(
        g._core, serial_of(g, start, "start"), serial_of(g, goal, "goal"), _serials(path),
        as_name(diagonal, "diagonal"),
    )


@_query_doc
def blocked_step(grid: Union[Grid, HasGrid], path: Sequence[int], diagonal: str = DEFAULT_DIAGONAL_RULE) -> Optional[int]:
    """Where the map stops a path: the index i of the first step ``path[i] -> path[i + 1]``
    that is not a legal move under the rule (into an obstacle or off the map, not to a
    neighbour, a diagonal the rule forbids), 0 when the first cell is an obstacle, None when
    the whole path is open. It costs the path's length, not the map's (no move table is
    built): what a robot asks of the rest of its plan after each change it senses. Unlike
    :func:`check_path` it does not look at the ends or at repeated cells.

    Parameters
    ----------
    grid : Grid or LoadedMap
        The map.
    {path_and_rule}

    Returns
    -------
    int or None
    """
    g = grid_of(grid)
    i = _core.first_illegal_step(g._core, _serials(path), as_name(diagonal, "diagonal"))
    return None if i < 0 else int(i)


def path_length(grid: Union[Grid, HasGrid], path: Sequence[int]) -> float:
    """The length of a path: the sum of the straight-line distances between consecutive cell
    centres, in cells (1 or √2 a move for a path of legal moves).

    The moves are not checked (see :func:`check_path`).

    Parameters
    ----------
    grid : Grid or LoadedMap
        The map.
    path : sequence of int
        The path as serials; an empty path or a single cell has length 0.

    Returns
    -------
    float
        The length in cells (multiply by :attr:`MapInfo.resolution` for metres).

    Raises
    ------
    Error
        When a serial is off the map, or ``path`` is not a 1-D sequence of integers.
    """
    return float(_core.path_length(grid_of(grid)._core, _serials(path)))


def erase_loops(path: Sequence[int]) -> List[int]:
    """A path with its loops cut out: the part between two visits of a cell is removed, so
    that every cell appears once.

    Parameters
    ----------
    path : sequence of int
        The path as serials (not checked against a map).

    Returns
    -------
    list of int
        The path without loops, from the same first to the same last cell.

    Raises
    ------
    Error
        When ``path`` is not a 1-D sequence of integers.
    """
    return _core.erase_loops(_serials(path)).tolist()
