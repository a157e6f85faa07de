"""Figures of many runs: the evolution of best and mean lengths over the iterations (the
thesis's Figures 13 to 32) and the spread of the runs' best lengths, one colour per algorithm."""

from __future__ import annotations

import math
from typing import Any, List, Mapping, Optional, Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from .._internal import PathLike, floats, shared_doc
from .common import COLORS, FIGURE_DOCS, save

# The figures of runs take the same arguments and return alike.
_runs_doc = shared_doc({"arguments": "\n        Parameters\n        ----------" + "".join(
    FIGURE_DOCS[k] for k in ("records_by_algorithm", "file_title", "optimum")) + "\n" + FIGURE_DOCS["returns"]})


def _padded(histories: List[List[float]], carry: bool) -> Optional[np.ndarray]:
    """The runs' histories as rows of the longest one's length. A run stops when its budget
    (stall, time) ends it, not when the others do: with ``carry`` its last value holds to the
    end (a best so far stays the best), otherwise the rows after it are NaN (no mean to count)."""
    if not histories:
        return None
    n = max(len(h) for h in histories)
    a = np.full((len(histories), n), np.nan)
    for row, h in zip(a, histories):
        row[:len(h)] = h
        if carry and h:
            row[len(h):] = h[-1]
    return a


def _bands(a: np.ndarray) -> np.ndarray:
    """Quartiles per iteration over the runs: rows q1, median, q3."""
    import warnings

    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN iterations stay NaN
        return np.nanpercentile(a, [25, 50, 75], axis=0)


def _never_arrived(records_by_algorithm: Mapping[str, Sequence[Mapping[str, Any]]]) -> List[str]:
    """The algorithms none of whose runs found a path: the figures say so instead of drawing
    nothing."""
    return [a for a, recs in records_by_algorithm.items()
            if not any(r.get("length") is not None and math.isfinite(r["length"]) for r in recs)]


@_runs_doc
def plot_evolution(records_by_algorithm: Mapping[str, Sequence[Mapping[str, Any]]],
                   file: Optional[PathLike] = None, title: str = "",
                   optimum: Optional[float] = None) -> Figure:
    """The evolution of the runs' lengths: (a) the best length so far and (b) the iteration's
    mean length against the iteration, the median over the runs with a band between the
    quartiles, one line per algorithm. Lengths in cells.

    Runs stop at different iterations (``stall``, ``time_limit``): the figure runs to the
    longest history, (a) carrying each run's last best forward to it and (b) counting a run's
    means only while it ran. Algorithms none of whose runs arrived have no line; a note under
    the panels names them ("never arrived: ...").

    {arguments}

    Raises
    ------
    KeyError
        When a record has no ``history`` with ``best`` and ``mean`` columns (a record written
        with ``to_dict(history=False)``).
    """
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    missing = _never_arrived(records_by_algorithm)
    for column, ax, label in ((("best"), axes[0], "(a) best length so far"),
                              (("mean"), axes[1], "(b) mean length of the iteration")):
        for algorithm, recs in records_by_algorithm.items():
            a = _padded([floats(r["history"][column]) for r in recs], carry=column == "best")
            if a is None or algorithm in missing:
                continue
            q = _bands(a)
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
    if missing:
        fig.text(0.5, 0.01, "never arrived: " + ", ".join(a.upper() for a in missing), ha="center", fontsize=9)
    fig.suptitle(title, fontsize=11)
    return save(fig, file)


@_runs_doc
def plot_distribution(records_by_algorithm: Mapping[str, Sequence[Mapping[str, Any]]],
                      file: Optional[PathLike] = None, title: str = "",
                      optimum: Optional[float] = None) -> Figure:
    """The spread of the runs' best lengths: a box per algorithm (quartiles, whiskers at 1.5
    IQR), in cells, with c* drawn; runs without a length are left out.

    {arguments}
    """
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
    return save(fig, file)
