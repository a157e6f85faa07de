"""A map as a figure shows it: in metres when it has a place in the world, cropped to its known
part, free / obstacle / unknown cells in three colours.

Coordinates follow ROS (see :mod:`acoga.io.world`): the map's ``origin`` is the world position
of the lower-left corner of cell (0, 0), x points right and y up, and a cell is ``resolution``
metres wide. A map is drawn in metres when its :class:`~acoga.MapInfo` says where it lies: it
came from a ROS yaml, or its resolution is not 1 or its origin not 0. Any other map (Moving AI,
the thesis's maps, arrays) is drawn in cells, cell (x, y) covering ``[x, x + 1] x [y, y + 1]``;
the two agree numerically when the resolution is 1 and the origin 0.

The view is cropped to the bounding box of the known cells (occupancy not -1; every cell when
there is no occupancy) and of the path's cells, widened on each side by a margin of
``max(MARGIN_CELLS, MARGIN_FRACTION x the box's longer side)`` cells, and clipped to the map.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, List, Optional, Sequence, Tuple, Union

import numpy as np
from matplotlib.patches import Patch
from matplotlib.transforms import Affine2D

from ..errors import ArgumentTypeError, Error
from ..grid import Grid
from ..io.maps import LoadedMap
from ..io.world import MapInfo
from ..paths import path_length

MARGIN_FRACTION = 0.05
MARGIN_CELLS = 3

FREE, OBSTACLE, UNKNOWN = 0, 1, 2
CLASS_NAMES = ("free", "obstacle", "unknown")
# White free space and near-black obstacles as map_server's images show them; unknown in a
# light blue-grey, so that it reads neither as a wall nor as open floor.
CLASS_COLORS = np.array([[1.0, 1.0, 1.0], [0.18, 0.18, 0.18], [0.74, 0.80, 0.88]])

Box = Tuple[float, float, float, float]  # x0, x1, y0, y1


def is_world(info: Optional[MapInfo]) -> bool:
    """Whether a map with this info is drawn in metres (see the module's docstring)."""
    if info is None:
        return False
    return info.format == "ros" or info.resolution != 1.0 or info.origin != (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class MapView:
    """A grid with what a figure needs to place it in the world and to show its unknown cells,
    as :func:`map_view` builds it; the figures draw through it.

    Lengths it takes are in cells (1 a straight move, √2 a diagonal one); coordinates it gives
    are the figure's, in metres when :attr:`world`, in cells otherwise."""

    #: The map, as the planners see it (unknown cells blocked or not, as it was loaded).
    grid: Grid
    #: Where the map lies in the world (:class:`acoga.MapInfo`), or None to draw it in cells.
    info: Optional[MapInfo] = None
    #: map_server's occupancy, (H, W) ``int8``, row 0 the top row, -1 unknown, 0 to 100 the
    #: cell's occupancy in per cent; None: no cell is unknown.
    occupancy: Optional[np.ndarray] = None

    # units ------------------------------------------------------------------------------------

    @property
    def world(self) -> bool:
        """True when drawn in metres."""
        return is_world(self.info)

    @property
    def resolution(self) -> float:
        """The figure's units per cell, the map's metres per cell (1 when drawn in cells)."""
        return self.info.resolution if self.world and self.info is not None else 1.0

    @property
    def origin(self) -> Tuple[float, float, float]:
        """The world pose (x, y, yaw) of the map's lower-left corner; 0 in cells."""
        return self.info.origin if self.world and self.info is not None else (0.0, 0.0, 0.0)

    @property
    def unit(self) -> str:
        """The unit of the axes and of the lengths shown, ``"m"`` or ``"cells"``."""
        return "m" if self.world else "cells"

    def length_text(self, cells: float) -> str:
        """A length given in cells, in the figure's unit: millimetres shown, or 4 decimals."""
        return f"{cells * self.resolution:.3f} m" if self.world else f"{cells:.4f} cells"

    def path_length(self, path: Sequence[int]) -> float:
        """A path's length in cells (sum of 1 and sqrt 2 steps)."""
        return path_length(self.grid, list(path))

    # geometry ---------------------------------------------------------------------------------

    def to_world(self, cx: np.ndarray, cy: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """Cell coordinates (cell (x, y) spans x..x+1, y..y+1) to figure coordinates."""
        ox, oy, yaw = self.origin
        r = self.resolution
        x, y = np.asarray(cx, dtype=float) * r, np.asarray(cy, dtype=float) * r
        c, s = math.cos(yaw), math.sin(yaw)
        return ox + c * x - s * y, oy + s * x + c * y

    def points(self, path: Union[Sequence[int], np.ndarray]) -> np.ndarray:
        """The (n, 2) figure coordinates of the centres of a path's cells (serials)."""
        if not len(path):
            return np.zeros((0, 2))
        s = np.asarray(path, dtype=np.int64) - 1
        x, y = self.to_world(s % self.grid.width + 0.5, s // self.grid.width + 0.5)
        return np.column_stack([x, y])

    def classes(self) -> np.ndarray:
        """(H, W) uint8, row 0 the top row: FREE, OBSTACLE or UNKNOWN for each cell. Unknown wins
        over blocked: the planner may treat it as an obstacle, but the map does not know it."""
        c = self.grid.to_array().astype(np.uint8)  # 1 = blocked = OBSTACLE
        if self.occupancy is not None:
            c[self.occupancy < 0] = UNKNOWN
        return c

    def known_box(self, paths: Sequence[Sequence[int]] = ()) -> Box:
        """The bounding box, in cells, of the known cells and of the paths' cells."""
        h = self.grid.height
        known = np.ones((h, self.grid.width), dtype=bool) if self.occupancy is None else self.occupancy >= 0
        for p in paths:
            if len(p):
                s = np.asarray(p, dtype=np.int64) - 1
                known[h - 1 - s // self.grid.width, s % self.grid.width] = True
        rows, cols = np.any(known, axis=1), np.any(known, axis=0)
        if not rows.any():  # nothing known: show the whole map
            return 0.0, float(self.grid.width), 0.0, float(h)
        r = np.flatnonzero(rows)
        c = np.flatnonzero(cols)
        return float(c[0]), float(c[-1] + 1), float(h - 1 - r[-1]), float(h - r[0])

    def limits(self, paths: Sequence[Sequence[int]] = ()) -> Box:
        """The figure's ``(xmin, xmax, ymin, ymax)``: the known box plus the margin, clipped to
        the map, in figure coordinates."""
        x0, x1, y0, y1 = self.known_box(paths)
        m = max(MARGIN_CELLS, MARGIN_FRACTION * max(x1 - x0, y1 - y0))
        x0, x1 = max(0.0, x0 - m), min(float(self.grid.width), x1 + m)
        y0, y1 = max(0.0, y0 - m), min(float(self.grid.height), y1 + m)
        wx, wy = self.to_world(np.array([x0, x1, x1, x0]), np.array([y0, y0, y1, y1]))
        return float(wx.min()), float(wx.max()), float(wy.min()), float(wy.max())

    # drawing ----------------------------------------------------------------------------------

    def draw(self, ax: Any, paths: Sequence[Sequence[int]] = (), serials: bool = False) -> List[Patch]:
        """Draw the map on ``ax`` (an RGB image of the cell classes, labelled ``"map"``), set the
        limits and labels, and return legend handles for the classes the map holds."""
        classes = self.classes()
        ox, oy, yaw = self.origin
        r = self.resolution
        w, h = self.grid.width, self.grid.height
        extent = (ox, ox + w * r, oy, oy + h * r)
        transform = ax.transData if yaw == 0.0 else Affine2D().rotate_around(ox, oy, yaw) + ax.transData
        ax.imshow(CLASS_COLORS[classes], extent=extent, interpolation="nearest", transform=transform,
                  label="map")
        x0, x1, y0, y1 = self.limits(paths)
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
        ax.set_xlabel(f"x ({self.unit})")
        ax.set_ylabel(f"y ({self.unit})")
        if not self.world and w <= 40 and h <= 40:
            # The thesis's small maps: a line between cells, numbers only in the serials.
            ax.set_xticks(range(w + 1))
            ax.set_yticks(range(h + 1))
            ax.grid(color="0.8", linewidth=0.5)
            ax.tick_params(labelbottom=False, labelleft=False, length=0)
        if serials and self.grid.size <= 400:
            centres = self.points(range(1, self.grid.size + 1))
            for s, (x, y) in enumerate(centres, start=1):
                ax.text(x, y, str(s), ha="center", va="center", fontsize=6, color="0.35")
        present = np.unique(classes)
        return [Patch(facecolor=CLASS_COLORS[k], edgecolor="0.5", label=CLASS_NAMES[k]) for k in present]


def map_view(m: Union[Grid, LoadedMap], info: Optional[MapInfo] = None,
             occupancy: Optional[np.ndarray] = None) -> MapView:
    """The view a figure draws a map through: in metres when the map has a place in the world.

    Parameters
    ----------
    m : acoga.Grid or acoga.LoadedMap
        The map. A :class:`~acoga.LoadedMap` brings its :class:`~acoga.MapInfo` and occupancy.
    info : acoga.MapInfo, optional
        Where the map lies; wins over the loaded map's. A map is drawn in metres when its info
        came from a ROS yaml, or its resolution is not 1 or its origin not 0.
    occupancy : numpy.ndarray, optional
        map_server's occupancy, (H, W), row 0 the top row, -1 unknown; wins over the loaded
        map's. :meth:`acoga.LoadedMap.inflated` drops it: pass the map's before inflation
        (``occupancy=raw.occupancy``) to show the unknown cells.

    Returns
    -------
    MapView
        The grid with its info and occupancy.

    Raises
    ------
    Error
        When the info's size or the occupancy's shape is not the grid's.
    ArgumentTypeError
        When ``m`` is neither a Grid nor a LoadedMap (a ``TypeError``).
    """
    if isinstance(m, LoadedMap):
        grid = m.grid
        info = m.info if info is None else info
        occupancy = m.occupancy if occupancy is None else occupancy
    elif isinstance(m, Grid):
        grid = m
    else:
        raise ArgumentTypeError(f"a map to draw is a Grid or a LoadedMap, got {type(m).__name__}")
    if info is not None and (info.width, info.height) != (grid.width, grid.height):
        raise Error(f"the map info is for {info.width} x {info.height} cells, the grid has "
                    f"{grid.width} x {grid.height}")
    if occupancy is not None:
        occupancy = np.asarray(occupancy)
        if occupancy.shape != (grid.height, grid.width):
            raise Error(f"the occupancy has shape {occupancy.shape}, the grid needs "
                        f"({grid.height}, {grid.width}) (rows, columns)")
    return MapView(grid, info, occupancy)
