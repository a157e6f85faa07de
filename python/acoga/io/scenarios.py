"""Moving AI scenario files (``.map.scen``)."""

from __future__ import annotations

from pathlib import Path
from typing import List, Tuple, Union

from .. import _core
from .._internal import PathLike, require_file, shared_doc
from ..grid import Grid, HasGrid, grid_of

# The grid the methods that place a scenario on a map take.
_grid_doc = shared_doc({
    "grid": """
        Parameters
        ----------
        grid : Grid or LoadedMap
            The scenario's map.""",
})


class Scenario:
    """One line of a Moving AI scenario file: a query on a map with its optimal length.

    ``start_x`` to ``goal_y`` are the file's coordinates (x the column, y the row counted from
    the top, as Moving AI counts), not the ``(x, y)`` that :func:`acoga.plan` takes (y from the
    bottom, as :meth:`Grid.serial` counts): :meth:`serials` gives the query's start and goal as
    serials on the grid the scenario belongs to, ``acoga.plan(m, *sc.serials(m), "aca")``.
    Read them with :func:`acoga.read_scenarios`.
    """

    __slots__ = ("_core",)

    def __init__(self, core: _core.Scenario) -> None:
        self._core = core

    bucket = property(lambda self: self._core.bucket, doc="The file's bucket (Moving AI groups queries by length).")
    map = property(lambda self: self._core.map, doc="The map file's name as the line gives it.")
    map_width = property(lambda self: self._core.map_width, doc="The map's width in cells, as the line gives it.")
    map_height = property(lambda self: self._core.map_height, doc="The map's height in cells, as the line gives it.")
    start_x = property(lambda self: self._core.start_x, doc="The start's column, from 0 at the left.")
    start_y = property(lambda self: self._core.start_y, doc="The start's row, from 0 at the top.")
    goal_x = property(lambda self: self._core.goal_x, doc="The goal's column, from 0 at the left.")
    goal_y = property(lambda self: self._core.goal_y, doc="The goal's row, from 0 at the top.")
    optimal_length = property(lambda self: self._core.optimal_length,
                              doc="The optimal length the file states, in cells (diagonals √2, no corner cutting).")
    line = property(lambda self: self._core.line, doc="Line number in the file.")
    marked_unreachable = property(
        lambda self: self._core.marked_unreachable,
        doc="Whether the file marks the start and goal as not connected (it writes 0 as their optimum).",
    )

    @_grid_doc
    def serials(self, grid: Union[Grid, HasGrid]) -> Tuple[int, int]:
        """The query's start and goal as serials on a grid, which :func:`acoga.plan` takes.

        {grid}

        Returns
        -------
        tuple of int
            ``(start, goal)``: :meth:`start_serial` and :meth:`goal_serial`.

        Raises
        ------
        Error
            When the grid's size is not the one the line states.
        """
        return self.start_serial(grid), self.goal_serial(grid)

    @_grid_doc
    def start_serial(self, grid: Union[Grid, HasGrid]) -> int:
        """The start's serial on a grid.

        {grid}

        Returns
        -------
        int
            The thesis's serial of the start cell (1 the bottom-left): the file's row from the
            top turned into the row from the bottom.

        Raises
        ------
        Error
            When the grid's size is not the one the line states, or the start is off it.
        """
        return self._core.start_serial(grid_of(grid)._core)

    @_grid_doc
    def goal_serial(self, grid: Union[Grid, HasGrid]) -> int:
        """The goal's serial on a grid.

        {grid}

        Returns
        -------
        int
            The thesis's serial of the goal cell (1 the bottom-left), as :meth:`start_serial`.

        Raises
        ------
        Error
            When the grid's size is not the one the line states, or the goal is off it.
        """
        return self._core.goal_serial(grid_of(grid)._core)

    def __repr__(self) -> str:
        return (
            f"Scenario(line={self.line}, bucket={self.bucket}, start=({self.start_x}, "
            f"{self.start_y}), goal=({self.goal_x}, {self.goal_y}), "
            f"optimal_length={self.optimal_length})"
        )


def read_scenarios(path: PathLike) -> List[Scenario]:
    """The scenarios of a Moving AI ``.scen`` file, in file order.

    Parameters
    ----------
    path : PathLike
        The scenario file (``version 1`` and lines of ``bucket map width height start_x
        start_y goal_x goal_y optimal_length``).

    Returns
    -------
    list of Scenario
        One per line.

    Raises
    ------
    MissingFileError
        When the file does not exist (a ``FileNotFoundError``).
    FileFormatError
        When a line is malformed, naming the file and the line.
    """
    p = Path(path)
    require_file(p, "scenario file")
    return [Scenario(s) for s in _core.read_scenarios(str(p))]
