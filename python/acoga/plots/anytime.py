"""The anytime view of many runs: the best path so far, as a gap to c*, against the planner's
CPU time spent, from the history's rows (each carries the run's CPU so far)."""

from __future__ import annotations

import math
from typing import Any, Mapping, Optional, Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import FuncFormatter

from .._internal import PathLike, floats
from ..errors import Error
from .common import COLORS, save

# Points of the common CPU axis on which the runs are read.
GRID_POINTS = 200


def gap_at(record: Mapping[str, Any], cpu: np.ndarray) -> np.ndarray:
    """A run's best-so-far gap to c* (a fraction) at each CPU time of ``cpu`` (seconds): the gap
    of the last history row that had ended by then; inf before its first path, or before its
    first row ended."""
    h = record["history"]
    at = np.asarray(floats(h["cpu_seconds"]), dtype=float)
    best = np.asarray(floats(h["best"]), dtype=float)
    c_star = record["optimal_length"]
    if c_star is None or not math.isfinite(c_star) or c_star <= 0:
        raise Error(f"a run without a positive finite c* (optimal_length={c_star!r}) has no gap: plan with a reference")
    gaps = np.where(np.isfinite(best), best / c_star - 1, np.inf)
    row = np.searchsorted(at, cpu, side="right") - 1
    return np.where(row >= 0, gaps[np.clip(row, 0, None)], np.inf)


def plot_anytime(records_by_algorithm: Mapping[str, Sequence[Mapping[str, Any]]], file: Optional[PathLike] = None,
                 title: str = "", astar_cpu_seconds: Optional[float] = None) -> Figure:
    """Gap to c* against planner CPU time: at each CPU time, the median over the runs of the
    best path so far, with a band between the quartiles, one line per planner. A run counts
    as an infinite gap until its first path, so a line starts where half the runs have one.
    The CPU axis is logarithmic, in milliseconds; runs stopped earlier keep their last best.

    Parameters
    ----------
    records_by_algorithm : mapping of str to sequence of mapping
        The runs' records with their history (:meth:`acoga.Result.to_dict`, acoga-bench
        ``--history`` lines, ``runs.jsonl``), by planner; a name picks its colour. Every run
        needs its c* (planned with a reference).
    file : PathLike, optional
        Where to write the figure (PNG, SVG, PDF ... by the suffix).
    title : str, optional
        The figure's title.
    astar_cpu_seconds : float, optional
        The plain A*'s CPU time on the same queries (a median, say), drawn as a vertical line.

    Returns
    -------
    matplotlib.figure.Figure
        The figure (closed when written to ``file``).

    Raises
    ------
    Error
        When there are no runs with history rows, or a run has no c*.
    KeyError
        When a record has no ``history`` with ``best`` and ``cpu_seconds`` columns.
    """
    ends = [t for recs in records_by_algorithm.values() for r in recs for t in floats(r["history"]["cpu_seconds"])]
    ends = [t for t in ends if t > 0 and math.isfinite(t)]
    if not ends:
        raise Error("no history rows with a CPU time to draw")
    cpu = np.geomspace(min(ends), max(ends), GRID_POINTS)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for algorithm, recs in records_by_algorithm.items():
        if not recs:
            continue
        gaps = np.array([gap_at(r, cpu) for r in recs]) * 100
        with np.errstate(invalid="ignore"):  # inf where too few runs have a path yet
            q1, median, q3 = np.percentile(gaps, [25, 50, 75], axis=0)
        color = COLORS.get(algorithm)
        ax.plot(cpu * 1e3, median, color=color, linewidth=1.6, label=f"{algorithm.upper()} ({len(recs)} runs)")
        ax.fill_between(cpu * 1e3, q1, np.where(np.isfinite(q3), q3, np.nan), color=color, alpha=0.15, linewidth=0)
    if astar_cpu_seconds is not None and math.isfinite(astar_cpu_seconds):
        ax.axvline(astar_cpu_seconds * 1e3, color="black", linestyle=":", linewidth=1,
                   label=f"plain A* ({astar_cpu_seconds * 1e3:.3g} ms)")
    ax.set_xscale("log")
    plain = FuncFormatter(lambda v, _: f"{v:g}")
    ax.xaxis.set_major_formatter(plain)
    ax.xaxis.set_minor_formatter(plain)
    ax.set_xlabel("planner CPU time (ms, log scale)")
    ax.set_ylabel("best path so far: gap to c* (%)")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax.set_title(title, fontsize=11)
    return save(fig, file)
