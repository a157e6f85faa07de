"""The planners behind one call: ``plan`` for one seeded run, ``plan_many`` for many."""

from __future__ import annotations

import enum
import numbers
import os
from dataclasses import dataclass, field
from typing import Any, Dict, Iterable, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._internal import as_int, as_name, finite_number, finite_or_none, shared_doc, unknown_name
from .errors import ArgumentTypeError, Error
from .grid import CellLike, Grid, HasGrid, checked_serial, grid_of, nearest_free, serial_of
from .paths import DEFAULT_DIAGONAL_RULE
from .planners import ALGORITHMS, DEFAULT_ALGORITHM, PHASES, check_algorithm

PRESETS: Tuple[str, ...] = tuple(_core.PRESETS)
# The row number, then the C++ History's columns (record.hpp).
HISTORY_COLUMNS: Tuple[str, ...] = ("iteration", *(c["name"] for c in _core.history_columns()))
# The record's measured times and the history's (record.hpp): two runs of one seed agree on
# every field and column but these.
TIMING_FIELDS: Tuple[str, ...] = tuple(_core.timing_fields())
TIMING_COLUMNS: Tuple[str, ...] = tuple(_core.timing_columns())


def untimed(record: Mapping[str, Any]) -> Dict[str, Any]:
    """A run's record (:meth:`acoga.Result.to_dict`, an acoga-bench or campaign line) without its
    measured times (:data:`acoga.TIMING_FIELDS`, and the history's :data:`acoga.TIMING_COLUMNS`):
    what two runs of one seed share, whatever the machine did meanwhile."""
    out = {k: v for k, v in record.items() if k not in TIMING_FIELDS}
    if isinstance(out.get("history"), Mapping):
        out["history"] = {k: v for k, v in out["history"].items() if k not in TIMING_COLUMNS}
    return out

PARAMETER_NAMES: Tuple[str, ...] = tuple(d["name"] for d in _core.param_specs())

ParamValue = Union[int, float, str]


def check_preset(name: object) -> str:
    """A preset's name, checked; an unknown one is an :class:`Error` with "did you mean"."""
    name = as_name(name, "preset")
    if name not in PRESETS:
        raise Error(unknown_name("preset", name, PRESETS))
    return name


def check_param_names(names: Iterable[str]) -> None:
    """Every name a parameter's (:func:`parameters`); the first that is not is an :class:`Error`
    with "did you mean". ``preset`` is said to be what it is: the values the parameters start
    from, an argument of its own."""
    for name in names:
        if name == "preset":
            raise Error(f"'preset' is not a parameter but the values the parameters start from "
                        f"({' or '.join(PRESETS)}): an argument of its own, preset= in Python and "
                        "--preset on the command line")
        if name not in PARAMETER_NAMES:
            raise Error(unknown_name("parameter", name, PARAMETER_NAMES))


class Status(enum.StrEnum):
    """How a run ended, as :attr:`Result.status` says it: a string enum, so
    ``result.status == "solved"`` holds and records hold the plain names."""

    #: A path was found.
    SOLVED = "solved"
    #: A* proved the goal cannot be reached from the start; nothing ran.
    UNREACHABLE = "unreachable"
    #: The goal is reachable, but no ant or individual ever arrived.
    NO_PATH = "no_path"


@dataclass(frozen=True)
class Preset:
    """One preset of parameter values as the C++ core declares it (``params.hpp``): what it
    sets and what it is for; see :func:`presets`."""

    #: The name ``plan(preset=...)`` and ``--preset`` take it by.
    name: str
    #: What it sets, beside the thesis's values.
    adds: str
    #: When to use it.
    purpose: str


def presets() -> List[Preset]:
    """Every preset, in the order of :data:`acoga.PRESETS`, with what it sets and is for.

    Returns
    -------
    list of Preset
    """
    return [Preset(**d) for d in _core.PRESET_TABLE]


# The presets' table in the docstrings of plan, plan_many and resolve_params.
_presets_doc = shared_doc({"presets": "One of :data:`acoga.PRESETS`, the values ``params`` change:\n\n" + "\n".join(
    f"- ``{p.name}``: {p.adds}. For {p.purpose}." for p in presets())})


@dataclass(frozen=True)
class Parameter:
    """One planner parameter as the C++ core declares it (``params.hpp``); see
    :func:`parameters` and the parameter table of the docs."""

    #: The name ``plan`` and ``--param`` take it by.
    name: str
    #: ``"int"``, ``"float"`` or ``"choice"``.
    kind: str
    #: The smallest value accepted (0 for a choice).
    min: float
    #: The largest value accepted (0 for a choice).
    max: float
    #: Whether ``min`` itself is refused (the range is open there).
    min_exclusive: bool
    #: The names a choice takes; empty for numbers.
    choices: Tuple[str, ...]
    #: The value under the ``default`` preset.
    default: ParamValue
    #: The value under the ``thesis`` preset.
    thesis: ParamValue
    #: The value under each preset of :data:`acoga.PRESETS`, by name.
    presets: Dict[str, ParamValue] = field(hash=False, compare=True)
    #: What it means, in a sentence (the table's "meaning" column).
    doc: str

    def range_text(self) -> str:
        """The accepted values as the parameter table prints them.

        Returns
        -------
        str
            ``"[1, 1000000]"`` for an int, ``"(0, 1e+12]"`` for a float open at its minimum,
            ``"drop | backtrack | share"`` for a choice.
        """
        if self.kind == "choice":
            return " | ".join(self.choices)
        lo = "(" if self.min_exclusive else "["
        fmt = (lambda v: str(int(v))) if self.kind == "int" else (lambda v: f"{v:g}")
        return f"{lo}{fmt(self.min)}, {fmt(self.max)}]"


def parameters() -> List[Parameter]:
    """Every planner parameter, from the C++ core's table.

    Returns
    -------
    list of Parameter
        One per parameter, in the table's order: name, kind, range, the value under each
        preset and its meaning.
    """
    return [Parameter(**{**d, "choices": tuple(d["choices"])}) for d in _core.param_specs()]


@_presets_doc
def resolve_params(preset: str = "default", **params: ParamValue) -> Dict[str, ParamValue]:
    """The full parameter set a run would use: the preset with ``params`` applied, validated.

    Parameters
    ----------
    preset : str, optional
        {presets}
    **params : int, float or str
        Parameters by name (see :func:`parameters`), over the preset's values.

    Returns
    -------
    dict
        Every parameter's name and value.

    Raises
    ------
    Error
        When the preset or a parameter name is unknown, or a value is out of its range or of
        the wrong kind; the message names the parameter.
    """
    check_param_names(params)
    return dict(_core.resolve_params(check_preset(preset), params))


def parse_param(name: str, text: str) -> ParamValue:
    """A parameter's value from text, as the C++ table reads it for ``acoga-bench --param``.

    Parameters
    ----------
    name : str
        The parameter's name.
    text : str
        Its value as text: ``"7"``, ``"0.25"``, ``"backtrack"``.

    Returns
    -------
    int, float or str
        The value, of the parameter's kind.

    Raises
    ------
    Error
        When the name is unknown, or the text is not a value of the parameter's kind or is out
        of its range.
    """
    check_param_names([as_name(name, "a parameter name")])
    return _core.parse_param(name, as_name(text, f"the text of parameter {name!r}"))


class History(Mapping[str, np.ndarray]):
    """A run's per-iteration record: a read-only mapping of column name to a numpy array with
    one row per iteration (views of the C++ arrays, no copies).
    ``pandas.DataFrame(dict(history))`` makes a table of it. The columns
    (:data:`acoga.HISTORY_COLUMNS`), lengths in cells:

{columns}

    Raises
    ------
    KeyError
        On reading a column that does not exist, naming the columns that do.
    """

    __slots__ = ("_columns",)

    def __init__(self, columns: Dict[str, np.ndarray]) -> None:
        n = len(columns["best"])
        self._columns = {"iteration": np.arange(1, n + 1), **columns}

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self._columns[name]
        except KeyError:
            raise KeyError(f"no history column {name!r} (columns: {', '.join(self._columns)})") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._columns)

    def __len__(self) -> int:
        return len(self._columns)

    @property
    def iterations(self) -> int:
        """The number of rows, one an iteration run, GA generations included."""
        return len(self._columns["best"])

    def __repr__(self) -> str:
        return f"History({self.iterations} iterations, columns: {', '.join(self._columns)})"


# The columns' meanings are record.hpp's, filled in rather than written here again.
History.__doc__ = (History.__doc__ or "").format(columns="\n".join(
    f"    - ``{c['name']}`` ({c['dtype']}): {c['doc']}"
    for c in [{"name": "iteration", "dtype": "int64", "doc": "The 1-based row number."}, *_core.history_columns()]))


# What a run's snapshots may hold unless the caller says otherwise (C++ SnapshotOptions).
DEFAULT_SNAPSHOT_MAX_BYTES: float = 256e6


@dataclass(frozen=True)
class Snapshot:
    """The run at one history row, taken after the row's updates, as
    :attr:`Result.snapshots` holds it (``plan(..., snapshot_every=N)``); what
    :func:`acoga.write_animation` draws. A colony row has a pheromone field and no population, a
    GA row the reverse. Paths are cell serials (see :doc:`grid`)."""

    #: The 1-based history row it was taken at (a GA generation counts as a row).
    iteration: int
    #: 0 for a GA row, 1 for a colony row, as the history's ``phase`` column.
    phase: int
    #: The row's best path, as serials (``int64``); empty when no ant or individual arrived.
    iteration_best: np.ndarray
    #: The best path so far, as serials (``int64``); empty when none has been found yet.
    best: np.ndarray
    #: The pheromone field of a colony row, one ``float32`` a cell (index = serial - 1), the
    #: largest pheromone on the cell's outgoing moves (unitless, as the planner's ``tau``
    #: parameters). None for GA rows.
    pheromone: Optional[np.ndarray]
    #: The population of a GA row, one serial array an individual. None for colony rows.
    population: Optional[Tuple[np.ndarray, ...]]

    @property
    def phase_name(self) -> str:
        """The phase by name, ``"ga"`` or ``"aca"``."""
        return PHASES[self.phase]


def relative_gap(length: float, optimal_length: float) -> float:
    """How much longer than the optimum c* a path is, relative: ``(length - c*) / c*``; the one
    definition (C++ ``acoga::relative_gap``), which acoga-bench's ``gap`` field is too.

    Parameters
    ----------
    length : float
        The path's length (any unit, c*'s).
    optimal_length : float
        c*, in the same unit.

    Returns
    -------
    float
        0 at the optimum; inf when ``length`` is (no path); NaN when c* is not positive and
        finite (start and goal the same cell, or unreachable).
    """
    return _core.relative_gap(float(length), float(optimal_length))


class Result:
    """One run of a planner, as :func:`plan` and :func:`plan_many` return it: what it found
    (``path``, ``length``, ``status``, ``history``), against the optimum (``optimal_length``,
    ``gap``), what it cost (``seconds``, ``cpu_seconds``, ``ant_steps``) and what produced it
    (``algorithm``, ``start``, ``goal``, ``seed``, ``diagonal``, ``params``). A plain value,
    safe to read from several threads; :meth:`to_dict` is its record.
    """

    __slots__ = {
        "_core": "the compiled run",
        "algorithm": "The planner, one of :data:`acoga.ALGORITHMS`.",
        "start": "The serial of the query's start cell.",
        "goal": "The serial of the query's goal cell.",
        "snapped": "The :class:`~acoga.planning.Snap` of each end that ``plan(snap=...)`` moved off a blocked "
                   "cell, start first; empty when none was (not part of :meth:`to_dict`).",
        "_history": "the history, once built",
        "_snapshots": "the snapshots, once built",
    }

    def __init__(self, core: _core.RunResult, algorithm: str, start: int, goal: int,
                 snapped: Tuple["Snap", ...] = ()) -> None:
        self._core = core
        self.algorithm = algorithm
        self.start = start
        self.goal = goal
        self.snapped = snapped
        self._history: Optional[History] = None
        self._snapshots: Optional[Tuple[Snapshot, ...]] = None

    # BEGIN record fields: tools/gen_record.py writes these lines from _core.record_fields()
    @property
    def seed(self) -> int:
        """The seed the run is a function of."""
        return self._core.seed

    @property
    def diagonal(self) -> str:
        """The diagonal rule the run planned under."""
        return self._core.diagonal

    @property
    def status(self) -> Status:
        """One of "solved" (a path was found), "unreachable" (the reference A*, or without one the
        grid's connectivity labels, proved the goal cannot be reached; nothing ran) or "no_path"
        (reachable, but no ant or individual ever arrived)."""
        return Status(self._core.status)

    @property
    def length(self) -> float:
        """The best path's length in cells (inf without a path)."""
        return self._core.length

    @property
    def optimal_length(self) -> float:
        """The exact optimum c* by the reference A*, in cells (inf when unreachable, NaN without a
        reference)."""
        return self._core.optimal_length

    @property
    def found_iteration(self) -> int:
        """The 1-based history row at which length was first reached; 0 if never, or if reached
        before the first row (by the corridor phase)."""
        return self._core.found_iteration

    @property
    def iterations(self) -> int:
        """The history's rows, one an iteration run, GA generations included."""
        return self._core.iterations

    @property
    def ga_generations(self) -> int:
        """How many rows at the head of the history are GA generations (GA-ACA's GA phase; all of
        the GA's)."""
        return self._core.ga_generations

    @property
    def ants(self) -> int:
        """Ants (or GA individuals) per iteration."""
        return self._core.ants

    @property
    def ant_steps(self) -> int:
        """The ants' moves, backtracks and drops over the run (0 for the GA)."""
        return self._core.ant_steps

    @property
    def walks(self) -> int:
        """The colony's construction walks on the grid over the run, one an ant and iteration (relay
        legs' and the corridor's abstract walks apart; 0 for the GA and SA)."""
        return self._core.walks

    @property
    def walk_steps(self) -> int:
        """Their steps, moves, backtracks and drops alike; walk_steps / walks is the mean
        construction walk."""
        return self._core.walk_steps

    @property
    def walks_cut(self) -> int:
        """How many of those walks the walk_limit stopped before they arrived or ran into a dead
        end."""
        return self._core.walks_cut

    @property
    def seconds(self) -> float:
        """Wall time of the run in seconds, the planner's alone (its setup included, the reference's
        not)."""
        return self._core.seconds

    @property
    def cpu_seconds(self) -> float:
        """CPU time of the thread that ran it, in seconds, likewise (NaN where not measured)."""
        return self._core.cpu_seconds

    @property
    def reference_seconds(self) -> float:
        """Wall time of the reference A* that gave optimal_length, in seconds (0 without one)."""
        return self._core.reference_seconds

    @property
    def reference_cpu_seconds(self) -> float:
        """CPU time of the thread that ran the reference A*, in seconds (0 without one)."""
        return self._core.reference_cpu_seconds

    @property
    def stopped_by(self) -> str:
        """What ended the run's last phase, one of "iterations", "time_limit" or "stall"."""
        return self._core.stopped_by

    # END record fields
    @property
    def path(self) -> List[int]:
        """The best path found, as serials from start to goal (empty without one); valid under the
        run's rule."""
        return self._core.path

    @property
    def params(self) -> Dict[str, ParamValue]:
        """Every parameter's value the run used, by name (the preset with the call's parameters
        applied)."""
        return self._core.params

    @property
    def history(self) -> History:
        """The run's per-iteration record (built on first access)."""
        if self._history is None:
            self._history = History(self._core.history())
        return self._history

    @property
    def pheromone(self) -> Optional[np.ndarray]:
        """The final pheromone field, when the run was asked to keep it
        (``keep_pheromone=True``): a (cells, 8) ``float64`` array, row = serial - 1, one column
        per direction of a move out of the cell. None otherwise, and for the GA."""
        return self._core.pheromone()

    @property
    def snapshots(self) -> Tuple[Snapshot, ...]:
        """The run's :class:`Snapshot` records in row order, taken every ``snapshot_every``
        history rows and at the last row of each phase.

        Empty unless :func:`plan` was asked for them (``snapshot_every`` > 0), and short of the
        run's end when :attr:`snapshots_truncated`. Built on first access; not part of
        :meth:`to_dict`."""
        if self._snapshots is None:
            self._snapshots = tuple(
                Snapshot(**{**d, "population": None if d["population"] is None else tuple(d["population"])})
                for d in self._core.snapshots()
            )
        return self._snapshots

    @property
    def snapshots_truncated(self) -> bool:
        """Whether the snapshots stopped at their byte limit before the run ended."""
        return bool(self._core.snapshots_truncated)

    @property
    def gap(self) -> float:
        """The relative gap to the optimum, ``(length - c*) / c*``
        (:func:`acoga.planning.relative_gap`).

        0 when the optimum was reached, inf without a path, NaN when c* is 0 or not finite.
        """
        return relative_gap(self.length, self.optimal_length)

    def to_dict(self, history: bool = True) -> Dict[str, Any]:
        """The run as one JSON-ready record, in the schema ``acoga-bench`` writes too (the same
        keys for the same fields; see "A run's record" in the API reference).

        Experiments, campaigns and the command line write this record, each with its own
        fields added.

        Parameters
        ----------
        history : bool, optional
            Whether to include the history.

        Returns
        -------
        dict
            The query (``algorithm``, ``start``, ``goal``), then the fields the C++ core
            declares for every run, in its order: ``seed``, ``diagonal``, every parameter as
            ``param_NAME``, then ``status`` to ``stopped_by``, each as the property of its name
            (NaN and infinity as None); the ``path`` and, unless ``history=False``, the
            ``history``: each column of :data:`acoga.HISTORY_COLUMNS` but ``iteration``, as a
            list.
        """
        record: Dict[str, Any] = {"algorithm": self.algorithm, "start": self.start, "goal": self.goal,
                                  **self._core.record(), "path": self.path}
        if history:
            h = self.history
            record["history"] = {c: [finite_or_none(v) for v in h[c].tolist()] if h[c].dtype.kind == "f"
                                 else h[c].tolist() for c in HISTORY_COLUMNS[1:]}
        return record

    def __repr__(self) -> str:
        return (
            f"Result({self.algorithm}, status={self.status!r}, length={self.length:.4f}, "
            f"optimal_length={self.optimal_length:.4f}, found_iteration={self.found_iteration}, "
            f"seed={self.seed})"
        )


# A start or goal given as (x, y) that fails says how y counts, the trap of Moving AI's files.
Y_CONVENTION = ("x, y count y from the bottom row (y = 0), as serials do; a Moving AI .scen line counts y "
                "from the top: plan(map, scenario) and --scen FILE --scen-line N read one as it is")

#: How :func:`query_endpoints` names the arguments in its messages: Python's names; the command
#: line passes its options'.
PYTHON_NAMES: Mapping[str, str] = {"start": "start", "goal": "goal", "start_world": "start_world",
                                   "goal_world": "goal_world", "snap": "snap=M"}


@dataclass(frozen=True)
class Snap:
    """A blocked start or goal moved to the nearest free cell, as ``plan(snap=M)`` and
    ``acoga plan --snap M`` do (within M metres; nav2's planners call it a goal tolerance):
    :attr:`~acoga.Result.snapped` holds one per endpoint moved, and ``acoga plan`` prints them."""

    #: ``"start"`` or ``"goal"``.
    endpoint: str
    #: The serial of the blocked cell the query named.
    requested: int
    #: The serial of the free cell planned from (or to) instead.
    serial: int
    #: From the point the query named (a world point, or the blocked cell's centre) to the free
    #: cell's centre: in metres on a map with a resolution (a LoadedMap), in cells on a Grid.
    distance: float

    def to_dict(self) -> Dict[str, Any]:
        """The snap as JSON-ready fields, as ``acoga plan --json`` writes them under ``snapped``."""
        return {"endpoint": self.endpoint, "requested": self.requested, "serial": self.serial,
                "distance": self.distance}


def _is_scenario(value: Any) -> bool:
    return callable(getattr(value, "serials", None)) and hasattr(value, "optimal_length")


def _world_point(value: Any, what: str) -> Tuple[float, float]:
    if isinstance(value, (str, bytes)) or not isinstance(value, (tuple, list, np.ndarray)) or len(value) != 2:
        raise ArgumentTypeError(f"{what} must be an (x, y) pair of numbers in metres, got {value!r}")
    return finite_number(value[0], f"{what}'s x"), finite_number(value[1], f"{what}'s y")


def _endpoint(m: Any, g: Grid, cell: Any, world: Any, key: str, within: float,
              names: Mapping[str, str]) -> Tuple[int, Optional[Snap]]:
    """One end of a query as a serial, snapped when blocked and ``within`` (cells) allows."""
    name, world_name = names[key], names[f"{key}_world"]
    if cell is not None and world is not None:
        raise Error(f"give {name} or {world_name}, not both")
    info = getattr(m, "info", None)
    resolution = float(info.resolution) if info is not None else 1.0
    if world is not None:
        if info is None:
            raise Error(f"{world_name} is a point in metres: it needs a map with a place in the world "
                        "(a LoadedMap from acoga.load_map), not a Grid")
        wx, wy = _world_point(world, world_name)
        try:
            serial = info.serial_at(wx, wy)
        except Error as e:
            raise Error(f"{world_name} ({wx:g}, {wy:g}): {e}") from None
        x, y = info.position_in_cells(wx, wy)
        told = f"{world_name} ({wx:g}, {wy:g}) lies in cell {g.xy(serial)}, which is blocked on the map as planned " \
               "(an obstacle, an unknown cell, or within the robot radius of one)"
    elif cell is None:
        raise Error(f"no {key}: give {name} (a serial, or x, y with y = 0 the bottom row) or {world_name} "
                    "(a point in metres)")
    else:
        pair = not isinstance(cell, numbers.Integral)
        try:
            serial = checked_serial(serial_of(g, cell, name), g.size, name)
        except Error as e:
            raise type(e)(f"{e} ({Y_CONVENTION})" if pair else str(e)) from None
        x, y = (v + 0.5 for v in g.xy(serial))
        told = f"{name} {g.xy(serial) if pair else serial} is an obstacle" + (f" ({Y_CONVENTION})" if pair else "")
    if g.is_free(serial):
        return serial, None
    found = nearest_free(g, x, y, within) if within > 0 else None
    if found is None:
        unit = "metres" if info is not None else "cells"
        more = f"; {names['snap']} moves it to the nearest free cell within M {unit}" if within == 0 else \
               f", and no free cell lies within {within * resolution:g} {unit} of it"
        raise Error(told + more)
    return found[0], Snap(key, serial, found[0], found[1] * resolution)


def query_endpoints(
    m: Union[Grid, HasGrid],
    start: Any = None,
    goal: Any = None,
    *,
    start_world: Optional[Sequence[float]] = None,
    goal_world: Optional[Sequence[float]] = None,
    snap: Optional[float] = None,
    names: Mapping[str, str] = PYTHON_NAMES,
) -> Tuple[int, int, Tuple[Snap, ...]]:
    """A query's start and goal as serials, however :func:`plan` was given them, with the
    snaps made (see :func:`plan` for the arguments). ``names`` are the arguments' names in the
    messages (the command line gives its options'). The one reading of a query's ends: ``plan``
    and every ``acoga`` subcommand use it."""
    g = grid_of(m)
    if _is_scenario(start):
        if goal is not None or start_world is not None or goal_world is not None:
            raise Error("a Scenario gives both the start and the goal: leave goal, start_world and goal_world "
                        "out (plan(map, scenario, algorithm=...))")
        start, goal = start.serials(m)
    if snap is None:
        within = 0.0
    else:
        tolerance = finite_number(snap, names["snap"])
        if tolerance < 0:
            raise Error(f"{names['snap']}: the tolerance must be 0 (off) or more metres, got {snap!r}")
        info = getattr(m, "info", None)
        within = tolerance / (float(info.resolution) if info is not None else 1.0)
    s, s_snap = _endpoint(m, g, start, start_world, "start", within, names)
    t, t_snap = _endpoint(m, g, goal, goal_world, "goal", within, names)
    return s, t, tuple(x for x in (s_snap, t_snap) if x is not None)


def check_seed(seed: Any) -> int:
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise ArgumentTypeError(f"a seed must be an integer, got {type(seed).__name__}")
    s = int(seed)
    if not 0 <= s < 2**64:
        raise Error(f"seed {s} is outside [0, 2**64)")
    return s


@_presets_doc
def plan(
    grid: Union[Grid, HasGrid],
    start: Any = None,
    goal: Optional[CellLike] = None,
    algorithm: str = DEFAULT_ALGORITHM,
    seed: int = 0,
    diagonal: str = DEFAULT_DIAGONAL_RULE,
    *,
    preset: str = "default",
    start_world: Optional[Sequence[float]] = None,
    goal_world: Optional[Sequence[float]] = None,
    snap: Optional[float] = None,
    keep_pheromone: bool = False,
    snapshot_every: int = 0,
    snapshot_max_bytes: Optional[float] = None,
    reference: bool = True,
    **params: ParamValue,
) -> Result:
    """Plan one path with a planner: one seeded run.

    The run is a function of its seed alone (unless ``time_limit`` is set): the same seed gives
    a bit-identical result from C++, Python and :func:`plan_many`. The GIL is released while it
    runs.

    Parameters
    ----------
    grid : Grid or LoadedMap
        The map (a :class:`LoadedMap` plans on its grid).
    start : int, tuple of int or Scenario
        The start cell: its serial, or its ``(x, y)`` with y = 0 the bottom row, as
        :meth:`Grid.serial` counts (a tuple, list or numpy pair). Or a :class:`Scenario` (a
        Moving AI ``.scen`` line, whose y counts from the top): it gives the start and the
        goal, ``plan(m, scenario, algorithm="aca")``, and ``goal`` is left out.
    goal : int or tuple of int
        The goal cell, as ``start``.
    algorithm : str, optional
        A planner of :data:`acoga.ALGORITHMS`; by default ``"aca-ga"``
        (:data:`acoga.planners.DEFAULT_ALGORITHM`, which the command line runs too).
        ``"astar"`` is refused: A* is the reference (:attr:`Result.optimal_length`), and
        :func:`acoga.shortest_path` gives its path. A misspelt name is refused with the
        closest names ("did you mean").
    seed : int, optional
        The random seed, 0 to 2^64 - 1.
    diagonal : str, optional
        The diagonal rule (one of :data:`acoga.DIAGONAL_RULES`).
    preset : str, optional
        {presets}
    start_world : tuple of float, optional
        The start as a world point ``(x, y)`` in metres, instead of ``start``: on a
        :class:`LoadedMap`, the cell holding it (:meth:`MapInfo.serial_at`).
    goal_world : tuple of float, optional
        The goal as a world point, instead of ``goal``.
    snap : float, optional
        A tolerance in metres (cells on a :class:`Grid`), off by default: a start or goal on a
        blocked cell is moved to the free cell whose centre is nearest the point asked for, if
        one is within ``snap`` (equal distances to the lower serial), and
        :attr:`Result.snapped` says which and how far. Without it a blocked end is an error.
    keep_pheromone : bool, optional
        Keep the final pheromone field in :attr:`Result.pheromone`.
    snapshot_every : int, optional
        Record :attr:`Result.snapshots` every this many history rows and at each phase's last
        (0: none). A recording option, not a parameter: the run computes the same with or
        without them.
    snapshot_max_bytes : float, optional
        The snapshots' byte limit (default :data:`acoga.DEFAULT_SNAPSHOT_MAX_BYTES`, 256 MB). Their bytes are
        estimated first (4 a cell a frame for the field, 4 a path cell) and a run over the limit
        is refused; a run whose paths outgrow the estimate stops recording at the limit
        (:attr:`Result.snapshots_truncated`).
    reference : bool, optional
        Run the reference A* for c* (:attr:`Result.optimal_length`, and :attr:`Result.gap`),
        timed apart in :attr:`Result.reference_seconds`; on by default, since the gap is what
        most users read. Off, ``optimal_length`` and ``gap`` are NaN and an unreachable goal is
        told by the grid's connectivity labels, computed once per grid and rule and kept
        (the first query on a grid pays them). Either way ``seconds`` and ``cpu_seconds`` are
        the planner's alone, its setup included.
    **params : int, float or str
        Parameters by name over the preset (``ants=5``, ``beta=3``, ``taut="off"``); see
        :func:`parameters`.

    Returns
    -------
    Result
        The run, its ``start`` and ``goal`` as serials. An unreachable goal gives status
        ``"unreachable"``, an empty path and ``length = inf``; a run in which nothing arrived,
        status ``"no_path"``.

    Raises
    ------
    ArgumentTypeError
        When the map is neither a Grid nor a LoadedMap; start or goal is neither an integer
        nor a pair of them; seed or snapshot_every is not an integer; the algorithm, rule or
        preset is not a str.
    Error
        When start or goal is missing, given twice (as a cell and as a world point), off the
        map or blocked (and not snapped; an ``(x, y)`` end's message says how y counts); a
        world point is given on a Grid; the algorithm (``"astar"`` too), rule, preset or a
        parameter is unknown; a value is out of its range; the seed is outside [0, 2^64); the
        snapshots' estimate exceeds their limit; or
        the run would need more memory than the machine has (said before anything is
        allocated).
    """
    g = grid_of(grid)
    algorithm = check_algorithm(algorithm)
    check_param_names(params)
    start, goal, snapped = query_endpoints(grid, start, goal, start_world=start_world, goal_world=goal_world,
                                           snap=snap)
    every = as_int(snapshot_every, "snapshot_every")
    if not 0 <= every < 2**31:
        raise Error(f"snapshot_every {every}: a count of history rows, 0 (none) or more")
    if snapshot_max_bytes is None:
        limit = DEFAULT_SNAPSHOT_MAX_BYTES
    elif isinstance(snapshot_max_bytes, bool) or not isinstance(snapshot_max_bytes, numbers.Real):
        raise ArgumentTypeError(f"snapshot_max_bytes must be a number, got {type(snapshot_max_bytes).__name__}")
    else:
        limit = float(snapshot_max_bytes)
    core = _core.plan(
        g._core, start, goal, algorithm, check_seed(seed), as_name(diagonal, "diagonal"),
        check_preset(preset), params, bool(keep_pheromone), every, limit, bool(reference),
    )
    return Result(core, algorithm, start, goal, snapped)


# Every result of a plan_many call is held at once (its path and history): more runs than this
# are a loop over calls, or a campaign.
MAX_PLAN_MANY_RUNS = 1_000_000


@_presets_doc
def plan_many(
    grid: Union[Grid, HasGrid],
    start: CellLike,
    goal: CellLike,
    algorithm: str,
    seeds: Union[int, Iterable[int]],
    workers: Optional[int] = None,
    diagonal: str = DEFAULT_DIAGONAL_RULE,
    *,
    preset: str = "default",
    keep_pheromone: bool = False,
    reference: bool = True,
    **params: ParamValue,
) -> List[Result]:
    """Independent runs of one query, one per seed, on C++ threads with the GIL released.

    Results come in seed order and each is the same as :func:`plan` gives with that seed,
    whatever the number of workers.

    Parameters
    ----------
    grid : Grid or LoadedMap
        The map, as :func:`plan` takes it.
    start : int or tuple of int
        The start cell: a serial or ``(x, y)``, y = 0 the bottom row, as :func:`plan` takes it.
    goal : int or tuple of int
        The goal cell, as ``start``.
    algorithm : str
        A planner's name, one of :data:`acoga.ALGORITHMS`.
    seeds : int or iterable of int
        An int ``n`` means seeds 0 to n - 1; otherwise the seeds themselves, each 0 to
        2^64 - 1. At most ``MAX_PLAN_MANY_RUNS`` (1,000,000) runs a call.
    workers : int, optional
        Threads to run on; by default every core.
    diagonal : str, optional
        The diagonal rule (one of :data:`acoga.DIAGONAL_RULES`).
    preset : str, optional
        {presets}
    keep_pheromone : bool, optional
        Keep each run's final pheromone field in :attr:`Result.pheromone`.
    reference : bool, optional
        As :func:`plan` takes it; the reference is one A* for all the runs, its time in each
        result's ``reference_seconds``, and the query's setup is billed to the first seed's run.
    **params : int, float or str
        Parameters by name over the preset; see :func:`parameters`.

    Returns
    -------
    list of Result
        One per seed, in the seeds' order.

    Raises
    ------
    ArgumentTypeError
        As :func:`plan` does, and when workers or a seed is not an integer, or seeds neither a
        count nor an iterable.
    Error
        As :func:`plan` does; and when there are more than ``MAX_PLAN_MANY_RUNS`` seeds,
        ``workers`` is below 1, or the runs at once would need more memory than the machine
        has.
    """
    if isinstance(seeds, numbers.Integral):
        n = int(seeds)
        if not 0 <= n <= MAX_PLAN_MANY_RUNS:  # before the list of them is made
            raise Error(f"seeds={n}: a count of runs from 0 to {MAX_PLAN_MANY_RUNS}")
        seed_list = list(range(n))
    elif isinstance(seeds, Iterable):
        seed_list = [check_seed(s) for s in seeds]
        if len(seed_list) > MAX_PLAN_MANY_RUNS:
            raise Error(f"{len(seed_list)} seeds: plan_many runs at most {MAX_PLAN_MANY_RUNS} at once")
    else:
        raise ArgumentTypeError(f"seeds must be a count or an iterable of seeds, got {type(seeds).__name__}")
    if workers is None:
        workers = os.cpu_count() or 1
    workers = as_int(workers, "workers")
    if workers < 1:
        raise Error(f"workers must be at least 1, got {workers}")
    g = grid_of(grid)
    start, goal = serial_of(g, start, "start"), serial_of(g, goal, "goal")
    check_param_names(params)
    cores = _core.plan_many(
        g._core, start, goal, check_algorithm(algorithm), seed_list, workers, as_name(diagonal, "diagonal"),
        check_preset(preset), params, bool(keep_pheromone), bool(reference),
    )
    return [Result(c, algorithm, start, goal) for c in cores]
