"""Paths as lists of serials: the exact optimum (A*), validity, length, loop erasure."""

from __future__ import annotations

import math
from typing import List, Sequence, Tuple

import numpy as np

from . import _core
from ._internal import as_int
from .grid import Grid

DIAGONAL_RULES: Tuple[str, ...] = tuple(_core.DIAGONAL_RULES)
DEFAULT_DIAGONAL_RULE: str = _core.DEFAULT_DIAGONAL_RULE


def _serials(path: Sequence[int]) -> np.ndarray:
    a = np.asarray(path)
    if a.size == 0:
        return np.zeros(0, dtype=np.int64)
    if a.ndim != 1 or a.dtype.kind not in "iu":
        raise ValueError("a path is a 1-D sequence of integer cell serials")
    return a.astype(np.int64, copy=False)


def shortest_path(
    grid: Grid, start: int, goal: int, diagonal: str = DEFAULT_DIAGONAL_RULE
) -> Tuple[float, List[int]]:
    """The exact optimum by A*: ``(length, path)`` with the path as serials.

    Raises ``ValueError`` when start or goal is off the map or on an obstacle, or the rule is
    unknown. An unreachable goal gives ``(math.inf, [])``.
    """
    length, path = _core.shortest_path(
        grid._core, as_int(start, "start"), as_int(goal, "goal"), diagonal
    )
    return (math.inf if math.isinf(length) else float(length)), path.tolist()


def check_path(
    grid: Grid, start: int, goal: int, path: Sequence[int], diagonal: str = DEFAULT_DIAGONAL_RULE
) -> Tuple[bool, str]:
    """``(True, "")`` when the path runs from start to goal by legal moves under the rule,
    through free cells, none twice; otherwise ``(False, reason)``."""
    return _core.check_path(
        grid._core, as_int(start, "start"), as_int(goal, "goal"), _serials(path), diagonal
    )


def path_length(grid: Grid, path: Sequence[int]) -> float:
    """Sum of the distances between consecutive cell centres (1 or sqrt 2 per legal move)."""
    return float(_core.path_length(grid._core, _serials(path)))


def erase_loops(path: Sequence[int]) -> List[int]:
    """Cut out the segment between two visits of a cell, so that every cell appears once."""
    return _core.erase_loops(_serials(path)).tolist()
