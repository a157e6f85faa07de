"""Moving AI scenario files (``.map.scen``)."""

from __future__ import annotations

from pathlib import Path
from typing import List

from .. import _core
from .._internal import PathLike, require_file
from ..grid import Grid


class Scenario:
    """One line of a scenario file. ``start_x`` .. ``goal_y`` are the file's coordinates (x the
    column, y the row counted from the top); :meth:`start_serial` and :meth:`goal_serial` give
    the thesis's serials on the grid the scenario belongs to."""

    __slots__ = ("_core",)

    def __init__(self, core: _core.Scenario) -> None:
        self._core = core

    bucket = property(lambda self: self._core.bucket)
    map = property(lambda self: self._core.map)
    map_width = property(lambda self: self._core.map_width)
    map_height = property(lambda self: self._core.map_height)
    start_x = property(lambda self: self._core.start_x)
    start_y = property(lambda self: self._core.start_y)
    goal_x = property(lambda self: self._core.goal_x)
    goal_y = property(lambda self: self._core.goal_y)
    optimal_length = property(lambda self: self._core.optimal_length)
    line = property(lambda self: self._core.line, doc="line number in the file")
    marked_unreachable = property(
        lambda self: self._core.marked_unreachable,
        doc="the file writes 0 as the optimum of a start and goal that are not connected",
    )

    def start_serial(self, grid: Grid) -> int:
        return self._core.start_serial(grid._core)

    def goal_serial(self, grid: Grid) -> int:
        return self._core.goal_serial(grid._core)

    def __repr__(self) -> str:
        return (
            f"Scenario(line={self.line}, bucket={self.bucket}, start=({self.start_x}, "
            f"{self.start_y}), goal=({self.goal_x}, {self.goal_y}), "
            f"optimal_length={self.optimal_length})"
        )


def read_scenarios(path: PathLike) -> List[Scenario]:
    """The scenarios of a ``.scen`` file, in file order."""
    p = Path(path)
    require_file(p, "scenario file")
    return [Scenario(s) for s in _core.read_scenarios(str(p))]
