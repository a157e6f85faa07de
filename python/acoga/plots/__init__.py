"""Pictures a person looks at, each returned as a matplotlib Figure and written when given a file
name: a path on its map beside the optimum, in metres for maps with a place in the world
(``paths``, over ``mapview``), the evolution and spread of many runs' lengths (``runs``), their
gap to c* against CPU time spent (``anytime``), and the final pheromone field."""

from .anytime import plot_anytime
from .common import COLORS, save as _save
from .mapview import MARGIN_CELLS, MARGIN_FRACTION, MapView, map_view
from .paths import OPTIMUM_LABEL, gap_percent, plot_path, plot_paths_grid, plot_pheromone
from .runs import plot_distribution, plot_evolution

__all__ = [
    "COLORS",
    "MARGIN_CELLS",
    "MARGIN_FRACTION",
    "MapView",
    "OPTIMUM_LABEL",
    "gap_percent",
    "map_view",
    "plot_anytime",
    "plot_distribution",
    "plot_evolution",
    "plot_path",
    "plot_paths_grid",
    "plot_pheromone",
]
