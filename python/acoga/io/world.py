"""Where a grid lies in the world: resolution and origin, metres to cells and back.

The convention is ROS's (map_server, ``nav_msgs/MapMetaData``): ``origin`` is the pose
``(x, y, yaw)`` in metres and radians of the lower-left corner of the bottom-left cell, x points
right and y up, and cell (x, y) (y = 0 the bottom row, as in the thesis's numbering) has its
centre at ``origin + R(yaw) @ ((x + 0.5) * resolution, (y + 0.5) * resolution)``. With the
defaults (resolution 1, origin 0) a cell's world centre is the thesis's rectangular coordinate
``(x + 0.5, y + 0.5)``. Real maps almost always have yaw 0; a non-zero yaw rotates the grid
about the origin, counter-clockwise, as the ROS message defines it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Iterable, List, Sequence, Tuple

from .._internal import as_int, check_factor, finite_number, shared_doc
from ..errors import Error
from ..grid import cell_of_serial, serial_of_cell

# What the methods that take a world point say of it, and what those that give a cell's centre in
# metres return (with the heading of their errors).
_point_doc = shared_doc({
    "world_point": """
        Parameters
        ----------
        wx, wy : float
            The point, in metres.""",
    "metres_point": """
        Returns
        -------
        tuple of float
            ``(x, y)`` in metres.

        Raises
        ------""",
})

# What the coarsening methods (this one's and LoadedMap's) say of their factor.
factor_doc = shared_doc({
    "factor": """
        Parameters
        ----------
        factor : int
            Fine cells per coarse cell along each side, at least 1.""",
    "factor_errors": """
        Raises
        ------
        Error
            When the factor is not a positive integer.""",
})

Point = Tuple[float, float]


@dataclass(frozen=True)
class MapInfo:
    """A grid's size and its place in the world, and where it was read from.

    World coordinates follow ROS (see the module ``acoga.io.world``): metres, x right, y up,
    ``origin`` the pose of the lower-left corner of the bottom-left cell. A frozen value:
    :meth:`coarsened` makes a new one.

    Raises
    ------
    Error
        When width or height is not a positive integer, the resolution is not positive and
        finite, or the origin is not three finite numbers.
    """

    #: Columns, in cells.
    width: int
    #: Rows, in cells.
    height: int
    #: Metres per cell.
    resolution: float = 1.0
    #: ``(x, y, yaw)`` of the grid's lower-left corner, in metres and radians.
    origin: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    #: The file it was read from ("" for an array).
    source: str = ""
    #: The loader that read it, ``ros``, ``image``, ``npy``, ``movingai``, ``text`` or ``array``.
    format: str = "array"
    #: How many cells the file marked unknown (map_server's -1), counted before the unknown
    #: policy made them obstacles or free.
    unknown_count: int = 0

    def __post_init__(self) -> None:
        for name in ("width", "height"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v <= 0:
                raise Error(f"map {name} must be a positive integer, got {v!r}")
        res = finite_number(self.resolution, "resolution")
        if res <= 0:
            raise Error(f"resolution must be positive (metres per cell), got {self.resolution!r}")
        if len(self.origin) != 3:
            raise Error(f"origin must be (x, y, yaw), got {self.origin!r}")
        origin = tuple(finite_number(v, "origin") for v in self.origin)
        object.__setattr__(self, "resolution", res)
        object.__setattr__(self, "origin", origin)

    # cells and metres ---------------------------------------------------------------------

    def _rotate(self, x: float, y: float, sign: float) -> Point:
        yaw = self.origin[2]
        if yaw == 0.0:
            return x, y
        c, s = math.cos(yaw), sign * math.sin(yaw)
        return c * x - s * y, s * x + c * y

    @_point_doc
    def cell_centre(self, x: int, y: int) -> Point:
        """The world coordinates of a cell's centre.

        Parameters
        ----------
        x, y : int
            The cell: x the column from the left, y the row from the bottom, from 0.

        {metres_point}
        ArgumentTypeError
            When a cell index is not an integer.
        Error
            When the cell is off the map.
        """
        x, y = as_int(x, "x"), as_int(y, "y")
        serial_of_cell(x, y, self.width, self.height)  # checked as Grid.serial checks a cell
        dx, dy = self._rotate((x + 0.5) * self.resolution, (y + 0.5) * self.resolution, 1.0)
        return self.origin[0] + dx, self.origin[1] + dy

    @_point_doc
    def cell_at(self, wx: float, wy: float) -> Tuple[int, int]:
        """The cell holding a world point.

        A point on the border between two cells belongs to the upper / right one, as with
        ``floor``; the map's own top and right edges are off the map.

        {world_point}

        Returns
        -------
        tuple of int
            ``(x, y)``: the column from the left and the row from the bottom, from 0.

        Raises
        ------
        Error
            When the point is off the map (the message gives the map's extent in metres), or a
            coordinate is not a finite number.
        """
        px, py = self.position_in_cells(wx, wy)
        fx, fy = math.floor(px), math.floor(py)
        if not (0 <= fx < self.width and 0 <= fy < self.height):
            raise Error(
                f"world point ({wx:g}, {wy:g}) is off the map, which covers "
                f"{self._extent_text()}"
            )
        return int(fx), int(fy)

    @_point_doc
    def position_in_cells(self, wx: float, wy: float) -> Point:
        """A world point in the grid's frame, counted in cells: cell ``(x, y)`` covers
        ``[x, x + 1) x [y, y + 1)``. What :meth:`cell_at` floors, and what snapping a blocked
        start or goal measures from (``plan(snap=...)``).

        {world_point}

        Returns
        -------
        tuple of float
            ``(x, y)`` in cells from the map's lower-left corner; off the map is not an error here.

        Raises
        ------
        Error
            When a coordinate is not a finite number.
        """
        wx, wy = finite_number(wx, "world x"), finite_number(wy, "world y")
        lx, ly = self._rotate(wx - self.origin[0], wy - self.origin[1], -1.0)
        return lx / self.resolution, ly / self.resolution

    @_point_doc
    def serial_at(self, wx: float, wy: float) -> int:
        """The serial of the cell holding a world point (see :meth:`cell_at`).

        {world_point}

        Returns
        -------
        int
            The thesis's serial, 1 the bottom-left cell.

        Raises
        ------
        Error
            When the point is off the map, or a coordinate is not a finite number.
        """
        return serial_of_cell(*self.cell_at(wx, wy), self.width, self.height)

    @_point_doc
    def serial_centre(self, serial: int) -> Point:
        """The world coordinates of the centre of the cell with a serial.

        Parameters
        ----------
        serial : int
            The cell's serial, 1 to width x height.

        {metres_point}
        ArgumentTypeError
            When the serial is not an integer.
        Error
            When the serial is off the map.
        """
        return self.cell_centre(*cell_of_serial(serial, self.width, self.height))

    def path_to_world(self, path: Iterable[int]) -> List[Point]:
        """A path of serials as the world coordinates of its cell centres.

        Parameters
        ----------
        path : iterable of int
            The path as serials.

        Returns
        -------
        list of tuple of float
            One ``(x, y)`` in metres a cell.

        Raises
        ------
        ArgumentTypeError
            When a serial is not an integer.
        Error
            When a serial is off the map.
        """
        return [self.serial_centre(s) for s in path]

    def cells(self, metres: float) -> float:
        """A length in metres as a (fractional) number of cells.

        Parameters
        ----------
        metres : float
            The length, in metres.

        Returns
        -------
        float
            ``metres / resolution``.

        Raises
        ------
        Error
            When the length is not a finite number.
        """
        return finite_number(metres, "length") / self.resolution

    @property
    def size_metres(self) -> Point:
        """The width and height of the map, in metres."""
        return self.width * self.resolution, self.height * self.resolution

    def _extent_text(self) -> str:
        w, h = self.size_metres
        ox, oy, yaw = self.origin
        text = f"x {ox:g}..{ox + w:g}, y {oy:g}..{oy + h:g}"
        return text + (f" before its yaw of {yaw:g} rad" if yaw else "")

    # derived maps -------------------------------------------------------------------------

    @factor_doc
    def coarsened(self, factor: int) -> "MapInfo":
        """The info of the map coarsened by a factor (see :func:`acoga.coarsen`).

        {factor}

        Returns
        -------
        MapInfo
            The same origin, cells ``factor`` times larger, the size divided by ``factor`` and
            rounded up, no unknown cells.

        {factor_errors}
        """
        f = check_factor(factor)
        return replace(
            self,
            width=-(-self.width // f),
            height=-(-self.height // f),
            resolution=self.resolution * f,
            unknown_count=0,
        )


def parse_point(text: str, what: str) -> Point:
    """``"X,Y"`` (metres) as a point, for command lines."""
    parts = text.split(",")
    if len(parts) != 2:
        raise Error(f"{what} {text!r}: expected X,Y in metres")
    try:
        x, y = (float(p) for p in parts)
    except ValueError:
        raise Error(f"{what} {text!r}: expected X,Y in metres") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise Error(f"{what} {text!r}: coordinates must be finite")
    return x, y


def format_points(points: Sequence[Point]) -> List[List[float]]:
    """Points as JSON-ready ``[x, y]`` lists, rounded to a micrometre to hide float noise."""
    return [[round(x, 6), round(y, 6)] for x, y in points]
