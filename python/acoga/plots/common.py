"""What every figure shares: the algorithms' colours, writing a figure to a file and the
docstring parts its functions describe alike."""

from __future__ import annotations

from typing import Optional

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from .._internal import PathLike, shared_doc
from ..planners import PLANNERS

# Parameters and returns that the figures describe alike: ``{name}`` lines in their docstrings.
FIGURE_DOCS = {
    "file_title": """
        file : PathLike, optional
            Where to write the figure (format from the suffix: ``.png``, ``.pdf``, ``.svg``); it
            is then closed. None: only returned.
        title : str, optional
            The figure's title.""",
    "info_occupancy": """
        info : acoga.MapInfo, optional
            Where the map lies; overrides the loaded map's (see :func:`acoga.plots.map_view`).
        occupancy : numpy.ndarray, optional
            map_server's occupancy, (H, W), row 0 the top row, -1 unknown; overrides the loaded
            map's. After :meth:`acoga.LoadedMap.inflated`, which drops it, pass the raw map's to
            keep the unknown cells.""",
    "diagonal": """
        diagonal : str, optional
            The rule the paths were planned under (one of :data:`acoga.DIAGONAL_RULES`), for the
            optimum.""",
    "records_by_algorithm": """
        records_by_algorithm : mapping of str to sequence of mapping
            The runs' records (:meth:`acoga.Result.to_dict`, or the lines of ``runs.jsonl``) by
            algorithm; an algorithm's name picks its colour.""",
    "optimum": """
        optimum : float, optional
            The optimum c*, in cells, drawn as a dotted line (left out when None or not finite).""",
    "returns": """
        Returns
        -------
        matplotlib.figure.Figure
            The figure (closed when written to ``file``).""",
}
figure_doc = shared_doc(FIGURE_DOCS)

COLORS = {p.name: p.color for p in PLANNERS}
DPI = 110


def save(fig: Figure, file: Optional[PathLike]) -> Figure:
    """Write ``fig`` to ``file`` (format from its suffix) and close it, when a file is given;
    return the figure either way."""
    if file is not None:
        fig.savefig(file, dpi=DPI, bbox_inches="tight")
        plt.close(fig)
    return fig
