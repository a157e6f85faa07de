"""acoga: mobile-robot path planning on grid maps with ant colony optimization (ACA), a genetic
algorithm (GA) and their hybrids (GA-ACA, ACA-GA), after C. Wang's 2017 thesis."""

from ._core import __version__
from .configspace import coarsen, inflate
from .grid import Grid
from .maps import LoadedMap, detect_format, load_map
from .paths import (
    DEFAULT_DIAGONAL_RULE,
    DIAGONAL_RULES,
    check_path,
    erase_loops,
    path_length,
    shortest_path,
)
from .planning import (
    ALGORITHMS,
    HISTORY_COLUMNS,
    PRESETS,
    History,
    Parameter,
    Result,
    parameters,
    plan,
    plan_many,
    resolve_params,
)
from .scenarios import Scenario, read_scenarios
from .world import MapInfo

__all__ = [
    "__version__",
    "Grid",
    "DIAGONAL_RULES",
    "DEFAULT_DIAGONAL_RULE",
    "shortest_path",
    "check_path",
    "path_length",
    "erase_loops",
    "ALGORITHMS",
    "PRESETS",
    "HISTORY_COLUMNS",
    "plan",
    "plan_many",
    "parameters",
    "resolve_params",
    "Parameter",
    "Result",
    "History",
    "Scenario",
    "read_scenarios",
    "load_map",
    "detect_format",
    "LoadedMap",
    "MapInfo",
    "inflate",
    "coarsen",
]
