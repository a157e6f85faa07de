"""What every figure shares: the algorithms' colours and writing a figure to a file."""

from __future__ import annotations

from typing import Optional

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from .._internal import PathLike
from ..planners import PLANNERS

COLORS = {p.name: p.color for p in PLANNERS}
DPI = 110


def save(fig: Figure, file: Optional[PathLike]) -> Figure:
    """Write ``fig`` to ``file`` (format from its suffix) and close it, when a file is given;
    return the figure either way."""
    if file is not None:
        fig.savefig(file, dpi=DPI, bbox_inches="tight")
        plt.close(fig)
    return fig
