"""The grid model (thesis 3.1): W x H cells, serial numbers 1..W*H from the bottom-left; the
cells a query names, by serial or (x, y), and the maps it is asked on."""

from __future__ import annotations

import math
import operator
from pathlib import Path
from typing import Any, Callable, Optional, Protocol, Tuple, Union

import numpy as np

from . import _core
from ._internal import PathLike, as_int, as_name, shared_doc, shown
from .errors import ArgumentTypeError, Error

# Grid.from_file reads every format that acoga.io knows, and acoga.io builds on Grid: it hands
# its reader over when it is imported (the package's __init__ imports it), so that the lowest
# type never imports the file formats above it.
_file_reader: Optional[Callable[..., "Grid"]] = None


def set_file_reader(reader: Callable[..., "Grid"]) -> None:
    global _file_reader
    _file_reader = reader


# The thesis's numbering, said once for a Grid and for a MapInfo (io.world, which has the size
# but no cells): the same arithmetic and the same errors for the same cell.


def checked_serial(serial: Any, size: int, what: str = "serial") -> int:
    """A serial on a map of ``size`` cells; not an integer or off the map, an error naming ``what``."""
    s = as_int(serial, what)
    if not 1 <= s <= size:
        raise Error(f"{what} {s} is off the map (serials run from 1 to {size})")
    return s


def cell_of_serial(serial: Any, width: int, height: int) -> Tuple[int, int]:
    """The ``(x, y)`` of a serial on a width x height map, y = 0 the bottom row."""
    s = checked_serial(serial, width * height)
    return (s - 1) % width, (s - 1) // width


def serial_of_cell(x: int, y: int, width: int, height: int, what: str = "cell") -> int:
    """The serial of cell ``(x, y)`` (integers) on a width x height map; off it, an error naming ``what``."""
    if not (0 <= x < width and 0 <= y < height):
        raise Error(f"{what} ({x}, {y}) is off the {width} x {height} map")
    return y * width + x + 1


# What the methods that take one cell's serial say alike of it.
_serial_doc = shared_doc({
    "serial": """
        Parameters
        ----------
        serial : int
            The cell's serial, 1 to :attr:`size`.""",
    "serial_errors": """
        Raises
        ------
        ArgumentTypeError
            When ``serial`` is not an integer.
        Error
            When the serial is off the map.""",
})

# What the methods that read a map return.
_reader_doc = shared_doc({"grid_returns": """
        Returns
        -------
        Grid
            The map's cells."""})


class Grid:
    """A map of free and blocked cells, read-only once made.

    Cells are named by the thesis's serial numbers: 1 is the bottom-left cell, numbers run left
    to right, then bottom to top, so cell (x, y) (y = 0 the bottom row) has serial
    ``y * width + x + 1`` and centre ``(x + 0.5, y + 0.5)`` (in cells). Arrays are
    image-oriented: row 0 is the top row.

    Make one with :meth:`from_array`, :meth:`from_file` or :meth:`from_movingai`; the
    constructor takes only the compiled core's grid. A grid compares equal to another of the
    same cells, pickles, and may be shared between threads.

    Raises
    ------
    ArgumentTypeError
        When constructed from anything but the compiled core's grid.
    """

    __slots__ = ("_core",)

    def __init__(self, core: _core.Grid) -> None:
        if not isinstance(core, _core.Grid):
            raise ArgumentTypeError("use Grid.from_array or Grid.from_file to make a Grid")
        self._core = core

    # construction -------------------------------------------------------------------------

    @classmethod
    def from_array(cls, array: Any) -> "Grid":
        """A grid from a 2-D array.

        Parameters
        ----------
        array : array_like
            A 2-D boolean or numeric array of shape (height, width): row 0 is the top row (as
            in an image), non-zero is an obstacle.

        Returns
        -------
        Grid
            The grid, its cells copied.

        Raises
        ------
        Error
            When the array is not 2-D, not boolean or numeric, holds NaN or infinity, has no
            cells, or more than ``MAX_GRID_CELLS`` (2^26).
        """
        a = np.asarray(array)
        if a.ndim != 2:
            raise Error(f"a grid needs a 2-D array, got shape {a.shape}")
        if a.dtype.kind not in "biuf":
            raise Error(f"a grid needs a boolean or numeric array, got dtype {a.dtype}")
        if a.dtype.kind == "f" and not np.all(np.isfinite(a)):
            raise Error("the grid array holds NaN or infinite values")
        return cls(_core.Grid(np.ascontiguousarray(a != 0, dtype=np.uint8)))

    @classmethod
    @_reader_doc
    def from_file(cls, path: PathLike, **options: Any) -> "Grid":
        """Read a map file of any supported format.

        The formats are ROS map_server ``.yaml`` (with its image), PGM / PNG images, numpy
        ``.npy``, Moving AI ``.map`` and 0/1 text matrices; the format comes from the file's
        first bytes (:func:`acoga.detect_format`). Use :func:`acoga.load_map` to get the
        resolution and origin too.

        Parameters
        ----------
        path : PathLike
            The map file.
        **options
            The keyword options of :func:`acoga.load_map` (``unknown="free"``, ``threshold``,
            ``negate``, ``resolution``, ``origin``, ``lethal``).

        {grid_returns}

        Raises
        ------
        MissingFileError
            When the file (or the image a yaml names) does not exist (a ``FileNotFoundError``).
        FileFormatError
            When the file is malformed, too large or of an unknown format: the message starts
            with the file's name (and ``:line`` for text formats).
        Error
            When an option is unknown or out of its range.
        RuntimeError
            When ``acoga.grid`` was imported without the package (``import acoga`` registers
            the file formats).
        """
        if _file_reader is None:  # only if acoga.grid was loaded without the package
            raise RuntimeError("Grid.from_file needs acoga.io: import acoga")
        return _file_reader(path, **options)

    @classmethod
    @_reader_doc
    def from_movingai(cls, text: str, source: str = "<string>") -> "Grid":
        """Parse the text of a Moving AI ``.map`` file.

        Parameters
        ----------
        text : str
            The file's text: the ``type``, ``height``, ``width`` and ``map`` header lines, then
            the rows, ``.``, ``G``, ``S`` free and ``@``, ``O``, ``T``, ``W`` blocked.
        source : str, optional
            The name errors start with.

        {grid_returns}

        Raises
        ------
        FileFormatError
            When the text is malformed, naming ``source`` and the line.
        """
        return cls(_core.parse_map(text, source))

    def save(self, path: PathLike) -> None:
        """Write the grid as a Moving AI ``.map`` file (the text of :meth:`to_movingai`).

        Parameters
        ----------
        path : PathLike
            The file to write; an existing one is replaced.

        Raises
        ------
        OSError
            When the file cannot be written.
        """
        Path(path).write_text(self.to_movingai())

    def to_movingai(self) -> str:
        """The grid as the text of a Moving AI ``.map`` file (``type octile``, ``.`` free,
        ``@`` blocked), which :meth:`from_movingai` reads back to an equal grid.

        Returns
        -------
        str
            The file's text.
        """
        return self._core.to_movingai()

    # shape and cells ----------------------------------------------------------------------

    @property
    def width(self) -> int:
        """Columns of the grid, in cells."""
        return self._core.width

    @property
    def height(self) -> int:
        """Rows of the grid, in cells."""
        return self._core.height

    @property
    def size(self) -> int:
        """The number of cells, width times height, which is also the largest serial."""
        return self._core.size

    @property
    def obstacle_count(self) -> int:
        """How many cells are blocked."""
        return self._core.obstacle_count

    def to_array(self) -> np.ndarray:
        """The cells as an image-oriented array.

        Returns
        -------
        numpy.ndarray
            A read-only (height, width) ``uint8`` view of the grid's cells (no copy): row 0 is
            the top row, 1 an obstacle, 0 free.
        """
        return self._core.to_array()

    @_serial_doc
    def is_free(self, serial: int) -> bool:
        """Whether a cell is free.

        {serial}

        Returns
        -------
        bool
            True when the cell is free, False when it is an obstacle.

        {serial_errors}
        """
        return self._core.is_free(as_int(serial, "serial"))

    def serial(self, x: int, y: int) -> int:
        """The serial of a cell.

        Parameters
        ----------
        x : int
            The column, 0 the leftmost.
        y : int
            The row, 0 the bottom one.

        Returns
        -------
        int
            ``y * width + x + 1``.

        Raises
        ------
        ArgumentTypeError
            When ``x`` or ``y`` is not an integer.
        Error
            When the cell is off the map.
        """
        return serial_of_cell(as_int(x, "x"), as_int(y, "y"), self.width, self.height)

    @_serial_doc
    def xy(self, serial: int) -> Tuple[int, int]:
        """The column and row of a serial, the inverse of :meth:`serial`.

        {serial}

        Returns
        -------
        tuple of int
            ``(x, y)``: the column from the left and the row from the bottom, from 0.

        {serial_errors}
        """
        return cell_of_serial(serial, self.width, self.height)

    @_serial_doc
    def centre(self, serial: int) -> Tuple[float, float]:
        """The thesis's rectangular coordinates of a cell: its centre.

        {serial}

        Returns
        -------
        tuple of float
            ``(x + 0.5, y + 0.5)``, in cells from the map's lower-left corner (for metres, see
            :meth:`MapInfo.serial_centre`).

        {serial_errors}
        """
        x, y = self.xy(serial)
        return x + 0.5, y + 0.5

    @_serial_doc
    def neighbors(self, serial: int, diagonal: str = _core.DEFAULT_DIAGONAL_RULE) -> list[int]:
        """The cells one legal move away.

        {serial}
        diagonal : str, optional
            The diagonal rule (one of :data:`acoga.DIAGONAL_RULES`).

        Returns
        -------
        list of int
            The serials of the free cells a move from this one may reach (up to 8).

        {serial_errors}
        Error
            When the rule is unknown.
        """
        return list(_core.neighbors(self._core, checked_serial(serial, self.size), as_name(diagonal, "diagonal")))

    def distance_matrix(self) -> np.ndarray:
        """The thesis's dense n x n DISTANCE matrix (its Definition 3).

        Returns
        -------
        numpy.ndarray
            An (n, n) ``float64`` array, n = :attr:`size`: entry (i, j) is the straight-line
            distance in cells between the centres of the cells of serials i + 1 and j + 1
            (obstacles do not enter it; neighbours are 1 or √2 apart). No planner uses it.

        Raises
        ------
        Error
            When the grid has more than ``MAX_DISTANCE_MATRIX_CELLS`` (10,000) cells.
        """
        return _core.distance_matrix(self._core)

    # Python protocol ----------------------------------------------------------------------

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Grid) and self._core == other._core

    __hash__ = None  # type: ignore[assignment]

    def __reduce__(self) -> Any:
        return (Grid, (self._core,))

    def __repr__(self) -> str:
        return f"Grid(width={self.width}, height={self.height}, obstacles={self.obstacle_count})"


# the maps and cells a query names ------------------------------------------------------------


class HasGrid(Protocol):
    """Anything that holds a :class:`Grid` as its ``grid``: a :class:`acoga.LoadedMap` (which
    ``acoga.io`` defines, above this module)."""

    @property
    def grid(self) -> Grid: ...


#: A cell as a query names it: its serial, or its (x, y) pair with y = 0 the bottom row.
CellLike = Union[int, Tuple[int, int]]


def grid_of(m: Union[Grid, HasGrid], what: str = "grid") -> Grid:
    """The grid of a map argument: a Grid itself, or a LoadedMap's."""
    if isinstance(m, Grid):
        return m
    g = getattr(m, "grid", None)
    if isinstance(g, Grid):
        return g
    raise ArgumentTypeError(f"{what} must be a Grid or a LoadedMap, got {type(m).__name__}")


def serial_of(grid: Grid, cell: Any, what: str) -> int:
    """The serial of a cell given as a serial or as an (x, y) pair counted as
    :meth:`Grid.serial` counts (a tuple, a list or a numpy array of two integers); errors name
    ``what``. A serial's range is left to the core, whose message says why (off the map, on an
    obstacle)."""
    if isinstance(cell, (bool, np.bool_)):  # True would be serial 1: never what was meant
        raise ArgumentTypeError(f"{what} must be a serial or an (x, y) pair, got {cell!r}")
    try:
        return operator.index(cell)
    except TypeError:
        pass
    if isinstance(cell, (tuple, list, np.ndarray)) and np.ndim(cell) == 1 and len(cell) == 2:
        x, y = (_coordinate(v, f"{what}'s {axis}") for v, axis in zip(cell, "xy"))
        return serial_of_cell(x, y, grid.width, grid.height, what)
    raise ArgumentTypeError(f"{what} must be a serial or an (x, y) pair of integers, got {shown(cell)}")


def _coordinate(value: Any, what: str) -> int:
    if isinstance(value, (bool, np.bool_)):
        raise ArgumentTypeError(f"{what} must be an integer, got {value!r}")
    return as_int(value, what)


def nearest_free(grid: Grid, x: float, y: float, within: float) -> Optional[Tuple[int, float]]:
    """The free cell whose centre is nearest the point ``(x, y)`` of the grid's frame (in cells:
    cell ``(i, j)`` covers ``[i, i + 1) x [j, j + 1)``) and at most ``within`` cells from it, as
    ``(serial, distance in cells)``; None when no free cell is that close. Equal distances go to
    the lower serial, so the answer is the same on every run. What ``plan(snap=...)`` moves a
    blocked start or goal to."""
    reach = int(math.ceil(within)) + 1
    cx, cy = math.floor(x), math.floor(y)
    x0, x1 = max(0, cx - reach), min(grid.width, cx + reach + 1)
    y0, y1 = max(0, cy - reach), min(grid.height, cy + reach + 1)
    if x0 >= x1 or y0 >= y1:
        return None
    # to_array's row 0 is the top row: flip the window's rows so that index j is row y0 + j.
    window = grid.to_array()[grid.height - y1:grid.height - y0][::-1, x0:x1]
    js, is_ = np.nonzero(window == 0)
    xs, ys = is_ + x0, js + y0
    distance = np.hypot(xs + 0.5 - x, ys + 0.5 - y)
    serials = ys * grid.width + xs + 1
    keep = distance <= within
    if not keep.any():
        return None
    best = np.lexsort((serials[keep], distance[keep]))[0]
    return int(serials[keep][best]), float(distance[keep][best])
