"""acoga: mobile-robot path planning on grid maps with ant colony optimization (ACA), a genetic
algorithm (GA) and their hybrids (GA-ACA, ACA-GA), after C. Wang's 2017 thesis.

The public API is re-exported here; every error it raises for bad input is an :class:`Error`
(a ``ValueError``). Below it: the core types (``grid``, ``paths``, ``planning``
over the compiled ``_core``), the map formats (``io``), figures (``plots``), animations of a
run (``animation``), many runs and their
indexes (``experiments``) and the command line (``cli``); ARCHITECTURE.md draws how they depend.
"""

from ._core import __version__
from ._internal import lazy_submodules
from .animation import Animation, animate, write_animation
from .dynamic import REUSES, DStarLite, Session, stream_seed
from .navigation import Change, Navigation, navigate
from .errors import ArgumentTypeError, Error, FileFormatError, MissingFileError
from .experiments import indexes
from .experiments.experiment import Case, load_cases, run_experiment
from .grid import Grid
from .io import LoadedMap, MapInfo, Scenario, coarsen, detect_format, inflate, load_map, read_scenarios
from .paths import (
    DEFAULT_DIAGONAL_RULE,
    DIAGONAL_RULES,
    blocked_step,
    check_path,
    erase_loops,
    path_length,
    shortest_path,
)
from .planners import PLANNERS, THESIS_ALGORITHMS, Planner, PlannerPhase, planner
from .planning import (
    ALGORITHMS,
    DEFAULT_SNAPSHOT_MAX_BYTES,
    HISTORY_COLUMNS,
    PRESETS,
    TIMING_COLUMNS,
    TIMING_FIELDS,
    History,
    Preset,
    Parameter,
    Result,
    Snapshot,
    Status,
    parameters,
    parse_param,
    plan,
    plan_many,
    presets,
    resolve_params,
)

# acoga.plots, acoga.cli and the rest on first use: import acoga loads no matplotlib.
__getattr__, __dir__ = lazy_submodules(__name__, __path__)

__all__ = [
    "__version__",
    "Error",
    "FileFormatError",
    "MissingFileError",
    "ArgumentTypeError",
    "Grid",
    "DStarLite",
    "Session",
    "REUSES",
    "stream_seed",
    "navigate",
    "Navigation",
    "Change",
    "DIAGONAL_RULES",
    "DEFAULT_DIAGONAL_RULE",
    "shortest_path",
    "check_path",
    "blocked_step",
    "path_length",
    "erase_loops",
    "ALGORITHMS",
    "THESIS_ALGORITHMS",
    "PLANNERS",
    "Planner",
    "PlannerPhase",
    "planner",
    "PRESETS",
    "Preset",
    "presets",
    "HISTORY_COLUMNS",
    "TIMING_COLUMNS",
    "TIMING_FIELDS",
    "plan",
    "plan_many",
    "parameters",
    "parse_param",
    "resolve_params",
    "Parameter",
    "Result",
    "Status",
    "History",
    "Snapshot",
    "DEFAULT_SNAPSHOT_MAX_BYTES",
    "animate",
    "write_animation",
    "Animation",
    "Scenario",
    "read_scenarios",
    "load_map",
    "detect_format",
    "LoadedMap",
    "MapInfo",
    "inflate",
    "coarsen",
    "Case",
    "load_cases",
    "run_experiment",
    "indexes",
]
