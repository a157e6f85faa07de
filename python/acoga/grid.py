"""The grid model (thesis 3.1): W x H cells, serial numbers 1..W*H from the bottom-left."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable, Optional, Tuple

import numpy as np

from . import _core
from ._internal import PathLike, as_int

# Grid.from_file reads every format that acoga.io knows, and acoga.io builds on Grid: it hands
# its reader over when it is imported (the package's __init__ imports it), so that the lowest
# type never imports the file formats above it.
_file_reader: Optional[Callable[..., "Grid"]] = None


def set_file_reader(reader: Callable[..., "Grid"]) -> None:
    global _file_reader
    _file_reader = reader


class Grid:
    """A map of free and blocked cells.

    Cells are named by the thesis's serial numbers: 1 is the bottom-left cell, numbers run left
    to right, then bottom to top, so cell (x, y) (y = 0 the bottom row) has serial
    ``y * width + x + 1`` and centre ``(x + 0.5, y + 0.5)``. Arrays are image-oriented: row 0
    is the top row.
    """

    __slots__ = ("_core",)

    def __init__(self, core: _core.Grid) -> None:
        if not isinstance(core, _core.Grid):
            raise TypeError("use Grid.from_array or Grid.from_file to make a Grid")
        self._core = core

    # construction -------------------------------------------------------------------------

    @classmethod
    def from_array(cls, array: Any) -> "Grid":
        """A grid from a 2-D array: row 0 = the top row (as in an image), non-zero = obstacle."""
        a = np.asarray(array)
        if a.ndim != 2:
            raise ValueError(f"a grid needs a 2-D array, got shape {a.shape}")
        if a.dtype.kind not in "biuf":
            raise ValueError(f"a grid needs a boolean or numeric array, got dtype {a.dtype}")
        if a.dtype.kind == "f" and not np.all(np.isfinite(a)):
            raise ValueError("the grid array holds NaN or infinite values")
        return cls(_core.Grid(np.ascontiguousarray(a != 0, dtype=np.uint8)))

    @classmethod
    def from_file(cls, path: PathLike, **options: Any) -> "Grid":
        """Read a map file of any supported format: ROS map_server ``.yaml`` (+ its image),
        PGM / PNG images, numpy ``.npy``, Moving AI ``.map`` and 0/1 text matrices. The format
        comes from the file's first bytes; ``options`` are those of :func:`acoga.load_map`
        (``unknown="free"``, ``threshold`` ...). Use ``load_map`` to get the resolution and
        origin too."""
        if _file_reader is None:  # only if acoga.grid was loaded without the package
            raise RuntimeError("Grid.from_file needs acoga.io: import acoga")
        return _file_reader(path, **options)

    @classmethod
    def from_movingai(cls, text: str, source: str = "<string>") -> "Grid":
        """Parse the text of a Moving AI ``.map`` file."""
        return cls(_core.parse_map(text, source))

    def save(self, path: PathLike) -> None:
        """Write the grid as a Moving AI ``.map`` file."""
        Path(path).write_text(self.to_movingai())

    def to_movingai(self) -> str:
        return self._core.to_movingai()

    # shape and cells ----------------------------------------------------------------------

    @property
    def width(self) -> int:
        return self._core.width

    @property
    def height(self) -> int:
        return self._core.height

    @property
    def size(self) -> int:
        """Number of cells, W * H: the largest serial."""
        return self._core.size

    @property
    def obstacle_count(self) -> int:
        return self._core.obstacle_count

    def to_array(self) -> np.ndarray:
        """A read-only (H, W) uint8 view of the grid, row 0 = the top row, 1 = obstacle."""
        return self._core.to_array()

    def is_free(self, serial: int) -> bool:
        return self._core.is_free(as_int(serial, "serial"))

    def serial(self, x: int, y: int) -> int:
        """The serial of cell (x, y), x the column from the left, y the row from the bottom."""
        x, y = as_int(x, "x"), as_int(y, "y")
        if not (0 <= x < self.width and 0 <= y < self.height):
            raise ValueError(f"cell ({x}, {y}) is off the {self.width} x {self.height} map")
        return y * self.width + x + 1

    def xy(self, serial: int) -> Tuple[int, int]:
        """(x, y) of a serial, the inverse of :meth:`serial`."""
        s = self._check_serial(serial)
        return (s - 1) % self.width, (s - 1) // self.width

    def centre(self, serial: int) -> Tuple[float, float]:
        """The thesis's rectangular coordinates of a cell: its centre (x + 0.5, y + 0.5)."""
        x, y = self.xy(serial)
        return x + 0.5, y + 0.5

    def neighbors(self, serial: int, diagonal: str = _core.DEFAULT_DIAGONAL_RULE) -> list[int]:
        """The cells one legal move away under a diagonal rule."""
        return list(_core.neighbors(self._core, self._check_serial(serial), diagonal))

    def distance_matrix(self) -> np.ndarray:
        """The thesis's dense n x n DISTANCE matrix (Definition 3); maps up to 10,000 cells."""
        return _core.distance_matrix(self._core)

    def _check_serial(self, serial: Any, what: str = "serial") -> int:
        s = as_int(serial, what)
        if not 1 <= s <= self.size:
            raise ValueError(f"{what} {s} is off the map (serials run from 1 to {self.size})")
        return s

    # Python protocol ----------------------------------------------------------------------

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Grid) and self._core == other._core

    __hash__ = None  # type: ignore[assignment]

    def __reduce__(self) -> Any:
        return (Grid, (self._core,))

    def __repr__(self) -> str:
        return f"Grid(width={self.width}, height={self.height}, obstacles={self.obstacle_count})"
