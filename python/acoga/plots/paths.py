"""Paths on their map (the thesis's Figures 11, 12, 18, 21, 22, 27, 28), each beside the
optimum, and the final pheromone field.

A path figure draws the map as :mod:`acoga.plots.mapview` does (metres when the map has a
place in the world, cropped to its known part, free / obstacle / unknown apart), the planner's
path, the exact optimum between the same ends (A*, :func:`acoga.shortest_path`, under the same
diagonal rule) as a dashed line, and a legend with both lengths and the gap in per cent.
"""

from __future__ import annotations

from typing import Any, List, Mapping, Optional, Sequence, Union

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from .._internal import PathLike
from ..errors import Error
from ..grid import Grid
from ..io.maps import LoadedMap
from ..io.world import MapInfo
from ..paths import DEFAULT_DIAGONAL_RULE, shortest_path
from ..planning import relative_gap
from .common import COLORS, figure_doc, save
from .mapview import MapView, map_view

MapLike = Union[Grid, LoadedMap]
OPTIMUM_LABEL = "optimum (A*)"
OPTIMUM_COLOR = "black"  # none of the algorithms' colours (COLORS)
PATH_COLOR = "tab:orange"


def gap_percent(length: float, optimum: float) -> float:
    """How much longer than the optimum a path is, in per cent: ``100 (length - optimum) / optimum``
    (:func:`acoga.planning.relative_gap` in per cent).

    Parameters
    ----------
    length : float
        The path's length (any unit, the optimum's).
    optimum : float
        The optimum's length c*, in the same unit.

    Returns
    -------
    float
        The gap in per cent, 0 for an optimal path, and 0 when the optimum is not positive
        (start = goal).
    """
    return 100.0 * relative_gap(length, optimum) if optimum > 0 else 0.0


def _optimum(view: MapView, start: Optional[int], goal: Optional[int], diagonal: str) -> List[int]:
    if start is None or goal is None:
        return []
    return shortest_path(view.grid, start, goal, diagonal)[1]


def _draw_paths(ax: Any, view: MapView, path: Sequence[int], label: str, color: str,
                start: Optional[int], goal: Optional[int], diagonal: str, optimum: bool,
                serials: bool = False) -> None:
    """The map, the optimum, the path, its ends and the legend on one axes."""
    if path:
        start = path[0] if start is None else start
        goal = path[-1] if goal is None else goal
    best = _optimum(view, start, goal, diagonal) if optimum else []
    classes = view.draw(ax, [path, best], serials)
    handles: List[Any] = []
    small = view.grid.width <= 40 and view.grid.height <= 40
    if path:
        xy = view.points(path)
        length = view.path_length(path)
        text = f"{label}: {view.length_text(length)}"
        if best:
            text += f", gap {gap_percent(length, view.path_length(best)):.2f} %"
        (line,) = ax.plot(xy[:, 0], xy[:, 1], color=color, linewidth=2.2, marker="o",
                          markersize=4 if small else 2.5, label=text, zorder=3)
        handles.append(line)
    else:
        handles.append(Line2D([], [], color=color, linewidth=2.2, label=f"{label}: no path"))
    if best:
        xy = view.points(best)
        # On top of the planner's path and thinner, so that it shows where the two coincide.
        (line,) = ax.plot(xy[:, 0], xy[:, 1], color=OPTIMUM_COLOR, linewidth=1.3, linestyle="--",
                          label=f"{OPTIMUM_LABEL}: {view.length_text(view.path_length(best))}", zorder=4)
        handles.append(line)
    elif optimum and start is not None and goal is not None:
        handles.append(Line2D([], [], color=OPTIMUM_COLOR, linestyle="--", label=f"{OPTIMUM_LABEL}: unreachable"))
    for s, mark, mcolor, name in ((start, "s", "tab:green", "start"), (goal, "*", "tab:red", "goal")):
        if s is not None:
            (x, y), = view.points([s])
            (m,) = ax.plot([x], [y], marker=mark, markersize=12 if small else 9, color=mcolor,
                           markeredgecolor="black", linestyle="none", label=name, zorder=5)
            handles.append(m)
    ax.legend(handles=handles + classes, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, fontsize=8,
              frameon=False)


def _figure_size(view: MapView, width: float, paths: Sequence[Sequence[int]]) -> float:
    """The height that keeps a panel of this width at the cropped map's aspect."""
    x0, x1, y0, y1 = view.limits(paths)
    return min(2.0 * width, max(0.4 * width, width * (y1 - y0) / (x1 - x0)))


@figure_doc
def plot_path(grid: MapLike, path: Sequence[int], file: Optional[PathLike] = None, title: str = "",
              serials: bool = False, start: Optional[int] = None, goal: Optional[int] = None, *,
              info: Optional[MapInfo] = None, occupancy: Optional[np.ndarray] = None,
              diagonal: str = DEFAULT_DIAGONAL_RULE, label: str = "path", optimum: bool = True) -> Figure:
    """One path on its map, beside the optimum (A* under the same diagonal rule, dashed).

    A map with a place in the world is drawn in metres as ROS draws it, cropped to its known
    cells plus a margin, free, obstacle and unknown cells in three colours; any other map in
    cells. The legend gives both lengths (metres or cells, as the axes) and the gap,
    ``100 (L - c*) / c*`` per cent.

    Parameters
    ----------
    grid : MapLike
        A :class:`~acoga.Grid`, or a :class:`~acoga.LoadedMap` whose info and occupancy place
        it in the world.
    path : sequence of int
        The path, as serials from start to goal; may be empty (no path found).
    {file_title}
    serials : bool, optional
        Write each cell's serial number (maps up to 400 cells).
    start : int, optional
        The start's serial; by default the path's first cell. Give it with ``goal`` when the
        path is empty, to mark both and draw the optimum.
    goal : int, optional
        The goal's serial; by default the path's last cell.
    {info_occupancy}
    {diagonal}
    label : str, optional
        The planner's name in the legend.
    optimum : bool, optional
        Draw the optimum (False leaves it and the gap out).

    {returns}

    Raises
    ------
    Error
        When start or goal is off the map or blocked, the rule is unknown, or the info's or
        occupancy's size is not the grid's (an :class:`acoga.Error`, a ``ValueError``).
    ArgumentTypeError
        When ``grid`` is neither a Grid nor a LoadedMap (a ``TypeError`` too).
    """
    view = map_view(grid, info, occupancy)
    width = 6.0
    fig, ax = plt.subplots(figsize=(width, _figure_size(view, width, [path])))
    _draw_paths(ax, view, list(path), label, PATH_COLOR, start, goal, diagonal, optimum, serials)
    ax.set_title(title, fontsize=10)
    return save(fig, file)


@figure_doc
def plot_paths_grid(grid: MapLike, paths: Mapping[str, Sequence[int]], file: Optional[PathLike] = None,
                    title: str = "", *, info: Optional[MapInfo] = None,
                    occupancy: Optional[np.ndarray] = None, diagonal: str = DEFAULT_DIAGONAL_RULE,
                    start: Optional[int] = None, goal: Optional[int] = None,
                    optimum: bool = True) -> Figure:
    """Several paths side by side on one map, one panel each as the thesis's paired figures,
    each with the optimum and a legend of both lengths and the gap (see :func:`plot_path`);
    every panel shows the same crop, so that the paths compare by eye.

    Parameters
    ----------
    grid : MapLike
        A :class:`~acoga.Grid` or a :class:`~acoga.LoadedMap` (metres when it has a place in
        the world).
    paths : dict of str to sequence of int
        The paths by algorithm (``{"aca": serials, ...}``), one panel each in order; an
        algorithm's name picks its colour.
    {file_title}
    {info_occupancy}
    {diagonal}
    start : int, optional
        The start's serial, for a panel whose path is empty; otherwise the path's first cell.
    goal : int, optional
        The goal's serial, likewise.
    optimum : bool, optional
        Draw the optimum in each panel.

    {returns}

    Raises
    ------
    Error
        As :func:`plot_path`.
    ArgumentTypeError
        As :func:`plot_path`.
    """
    view = map_view(grid, info, occupancy)
    n = max(1, len(paths))
    everything = [list(p) for p in paths.values()]
    width = 4.2
    fig, axes = plt.subplots(1, n, figsize=(width * n, _figure_size(view, width, everything)),
                             squeeze=False)
    for ax, (name, path) in zip(axes[0], paths.items()):
        _draw_paths(ax, view, list(path), name.upper(), COLORS.get(name, PATH_COLOR), start, goal,
                    diagonal, optimum)
        # The same crop in every panel, so that the paths compare by eye.
        x0, x1, y0, y1 = view.limits(everything)
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_title(name.upper(), fontsize=10)
    fig.suptitle(title, fontsize=11)
    return save(fig, file)


@figure_doc
def plot_pheromone(grid: Grid, pheromone: np.ndarray, file: Optional[PathLike] = None, title: str = "",
                   path: Sequence[int] = ()) -> Figure:
    """A heat map of the final pheromone field: each cell coloured by the largest pheromone on
    its outgoing moves (log scale), obstacles grey, an optional path on top. In cells.

    Parameters
    ----------
    grid : acoga.Grid
        The run's map.
    pheromone : numpy.ndarray
        The field, (cells, 8), row = serial - 1, as :attr:`acoga.Result.pheromone` gives it
        (a run with ``keep_pheromone=True``), whose values are positive.
    {file_title}
    path : sequence of int, optional
        A path to draw on top, as serials.

    {returns}

    Raises
    ------
    Error
        When the field's shape is not (cells, 8).
    """
    tau = np.asarray(pheromone, dtype=float)
    if tau.shape != (grid.size, 8):
        raise Error(f"a pheromone field for this map has shape ({grid.size}, 8), got {tau.shape}")
    level = tau.max(axis=1).reshape(grid.height, grid.width)[::-1]  # row 0 = the top row
    blocked = grid.to_array().astype(bool)
    shown = np.ma.masked_array(np.log10(level), mask=blocked)
    fig, ax = plt.subplots(figsize=(5.8, 5 * grid.height / grid.width))
    ax.imshow(np.where(blocked, 1.0, np.nan), cmap=ListedColormap(["0.55"]), extent=(0, grid.width, 0, grid.height))
    im = ax.imshow(shown, cmap="viridis", extent=(0, grid.width, 0, grid.height), interpolation="nearest")
    fig.colorbar(im, ax=ax, label="log10 of the largest outgoing pheromone")
    if path:
        xy = MapView(grid).points(list(path))
        ax.plot(xy[:, 0], xy[:, 1], color="white", linewidth=1.5)
    ax.set_xlim(0, grid.width)
    ax.set_ylim(0, grid.height)
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=10)
    return save(fig, file)

