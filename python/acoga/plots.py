"""Pictures a person looks at: a path on its map (the thesis's Figures 11, 12, 18, 21, 22, 27,
28), the evolution of best and mean lengths over the iterations (Figures 13 to 32), the spread of
the runs' lengths, and the final pheromone field. Each function returns a matplotlib Figure and
writes it when given a file name."""

from __future__ import annotations

import math
from typing import Any, Dict, List, Mapping, Optional, Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure

from ._internal import PathLike, floats
from .grid import Grid
from .paths import path_length

COLORS = {"ga": "tab:green", "aca": "tab:blue", "ga-aca": "tab:orange", "aca-ga": "tab:red"}


def _save(fig: Figure, file: Optional[PathLike]) -> Figure:
    if file is not None:
        fig.savefig(file, dpi=110, bbox_inches="tight")
        plt.close(fig)
    return fig


def _draw_map(ax: Any, grid: Grid, serials: bool) -> None:
    a = grid.to_array()
    ax.imshow(a, cmap=ListedColormap(["white", "0.55"]), vmin=0, vmax=1,
              extent=(0, grid.width, 0, grid.height), interpolation="nearest")
    if grid.width <= 40 and grid.height <= 40:
        ax.set_xticks(range(grid.width + 1))
        ax.set_yticks(range(grid.height + 1))
        ax.grid(color="0.8", linewidth=0.5)
        ax.tick_params(labelbottom=False, labelleft=False, length=0)
    if serials and grid.size <= 400:
        for s in range(1, grid.size + 1):
            x, y = grid.xy(s)
            ax.text(x + 0.5, y + 0.5, str(s), ha="center", va="center", fontsize=6, color="0.35")
    ax.set_xlim(0, grid.width)
    ax.set_ylim(0, grid.height)
    ax.set_aspect("equal")


def _draw_path(ax: Any, grid: Grid, path: Sequence[int], color: str,
               start: Optional[int] = None, goal: Optional[int] = None) -> None:
    if path:
        xy = np.array([grid.centre(s) for s in path])
        ax.plot(xy[:, 0], xy[:, 1], color=color, linewidth=2.2, marker="o", markersize=3)
        start = path[0] if start is None else start
        goal = path[-1] if goal is None else goal
    small = grid.width <= 40 and grid.height <= 40
    for s, mark, mcolor in ((start, "s", "tab:green"), (goal, "*", "tab:red")):
        if s is not None:
            x, y = grid.centre(s)
            ax.plot([x], [y], marker=mark, markersize=12 if small else 8, color=mcolor, markeredgecolor="black")


def plot_path(grid: Grid, path: Sequence[int], file: Optional[PathLike] = None, title: str = "",
              serials: bool = False, start: Optional[int] = None, goal: Optional[int] = None) -> Figure:
    """The map (obstacles grey, free white) with a path through cell centres, start and goal
    marked; ``serials`` writes each cell's serial number (maps up to 400 cells)."""
    fig, ax = plt.subplots(figsize=(5, 5 * grid.height / grid.width))
    _draw_map(ax, grid, serials)
    _draw_path(ax, grid, path, "tab:orange", start, goal)
    ax.set_title(title, fontsize=10)
    return _save(fig, file)


def _bands(histories: List[List[float]]) -> Optional[np.ndarray]:
    """Quartiles per iteration over runs of equal length: rows q1, median, q3."""
    if not histories:
        return None
    n = min(len(h) for h in histories)
    a = np.array([h[:n] for h in histories], dtype=float)
    with np.errstate(all="ignore"):
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN iterations stay NaN
            return np.nanpercentile(a, [25, 50, 75], axis=0)


def plot_evolution(records_by_algorithm: Mapping[str, Sequence[Mapping[str, Any]]],
                   file: Optional[PathLike] = None, title: str = "",
                   optimum: Optional[float] = None) -> Figure:
    """(a) best-so-far length and (b) iteration-mean length against iteration: the median over
    the runs with a band between the quartiles, one line per algorithm."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    for column, ax, label in ((("best"), axes[0], "(a) best length so far"),
                              (("mean"), axes[1], "(b) mean length of the iteration")):
        for algorithm, recs in records_by_algorithm.items():
            q = _bands([floats(r["history"][column]) for r in recs])
            if q is None:
                continue
            it = np.arange(1, q.shape[1] + 1)
            color = COLORS.get(algorithm)
            ax.plot(it, q[1], label=algorithm.upper(), color=color, linewidth=1.6)
            ax.fill_between(it, q[0], q[2], color=color, alpha=0.18, linewidth=0)
        if optimum is not None and math.isfinite(optimum):
            ax.axhline(optimum, color="black", linestyle=":", linewidth=1, label="c* (A*)")
        ax.set_xlabel("iteration")
        ax.set_title(label, fontsize=10)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("path length")
    axes[0].legend(fontsize=8)
    fig.suptitle(title, fontsize=11)
    return _save(fig, file)


def plot_distribution(records_by_algorithm: Mapping[str, Sequence[Mapping[str, Any]]],
                      file: Optional[PathLike] = None, title: str = "",
                      optimum: Optional[float] = None) -> Figure:
    """A box per algorithm of the runs' best lengths, with c* drawn."""
    fig, ax = plt.subplots(figsize=(6, 4))
    names = list(records_by_algorithm)
    data = [[r["length"] for r in records_by_algorithm[a] if r.get("length") is not None] for a in names]
    kept = [(n, d) for n, d in zip(names, data) if d]
    if kept:
        bp = ax.boxplot([d for _, d in kept], patch_artist=True, widths=0.5)
        ax.set_xticks(range(1, len(kept) + 1), [n.upper() for n, _ in kept])
        for patch, (n, _) in zip(bp["boxes"], kept):
            patch.set_facecolor(COLORS.get(n, "0.8"))
            patch.set_alpha(0.5)
    if optimum is not None and math.isfinite(optimum):
        ax.axhline(optimum, color="black", linestyle=":", linewidth=1, label="c* (A*)")
        ax.legend(fontsize=8)
    ax.set_ylabel("best length of a run")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3, axis="y")
    return _save(fig, file)


def plot_pheromone(grid: Grid, pheromone: np.ndarray, file: Optional[PathLike] = None, title: str = "",
                   path: Sequence[int] = ()) -> Figure:
    """A heat map of the final pheromone field: each cell coloured by the largest pheromone on
    its outgoing moves (log scale), obstacles grey, an optional path on top."""
    tau = np.asarray(pheromone, dtype=float)
    if tau.shape != (grid.size, 8):
        raise ValueError(f"a pheromone field for this map has shape ({grid.size}, 8), got {tau.shape}")
    level = tau.max(axis=1).reshape(grid.height, grid.width)[::-1]  # row 0 = the top row
    blocked = grid.to_array().astype(bool)
    shown = np.ma.masked_array(np.log10(level), mask=blocked)
    fig, ax = plt.subplots(figsize=(5.8, 5 * grid.height / grid.width))
    ax.imshow(np.where(blocked, 1.0, np.nan), cmap=ListedColormap(["0.55"]), extent=(0, grid.width, 0, grid.height))
    im = ax.imshow(shown, cmap="viridis", extent=(0, grid.width, 0, grid.height), interpolation="nearest")
    fig.colorbar(im, ax=ax, label="log10 of the largest outgoing pheromone")
    if path:
        xy = np.array([grid.centre(s) for s in path])
        ax.plot(xy[:, 0], xy[:, 1], color="white", linewidth=1.5)
    ax.set_xlim(0, grid.width)
    ax.set_ylim(0, grid.height)
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=10)
    return _save(fig, file)


def plot_paths_grid(grid: Grid, paths: Dict[str, Sequence[int]], file: Optional[PathLike] = None,
                    title: str = "") -> Figure:
    """Several paths side by side on one map, one panel each (as the thesis's paired figures)."""
    n = max(1, len(paths))
    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 4.2 * grid.height / grid.width), squeeze=False)
    for ax, (name, path) in zip(axes[0], paths.items()):
        _draw_map(ax, grid, serials=False)
        _draw_path(ax, grid, path, COLORS.get(name, "tab:orange"))
        ax.set_title(f"{name.upper()}: {path_length(grid, list(path)):.4f}" if path else f"{name.upper()}: no path",
                     fontsize=10)
    fig.suptitle(title, fontsize=11)
    return _save(fig, file)
