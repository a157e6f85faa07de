"""The four planners behind one call: ``plan`` for one seeded run, ``plan_many`` for many."""

from __future__ import annotations

import enum
import numbers
import os
from dataclasses import dataclass
from typing import Any, Dict, Iterable, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._internal import as_int, as_name, finite_or_none
from .errors import ArgumentTypeError, Error
from .grid import CellLike, Grid, HasGrid, grid_of, serial_of
from .paths import DEFAULT_DIAGONAL_RULE
from .planners import ALGORITHMS, PHASES

PRESETS: Tuple[str, ...] = tuple(_core.PRESETS)
# The row number, then the C++ History's columns (record.hpp).
HISTORY_COLUMNS: Tuple[str, ...] = ("iteration", *(c["name"] for c in _core.history_columns()))

ParamValue = Union[int, float, str]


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


def resolve_params(preset: str = "default", **params: ParamValue) -> Dict[str, ParamValue]:
    """The full parameter set a run would use: the preset with ``params`` applied, validated.

    Parameters
    ----------
    preset : str, optional
        ``"default"`` or ``"thesis"`` (see :data:`acoga.PRESETS`).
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
    return dict(_core.resolve_params(as_name(preset, "preset"), params))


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
    return _core.parse_param(as_name(name, "a parameter name"), as_name(text, f"the text of parameter {name!r}"))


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
        "_history": "the history, once built",
        "_snapshots": "the snapshots, once built",
    }

    def __init__(self, core: _core.RunResult, algorithm: str, start: int, goal: int) -> None:
        self._core = core
        self.algorithm = algorithm
        self.start = start
        self.goal = goal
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
    def seconds(self) -> float:
        """Wall time of the run, in seconds: the planner's, its setup included, the reference's
        not."""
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


def _check_seed(seed: Any) -> int:
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise ArgumentTypeError(f"a seed must be an integer, got {type(seed).__name__}")
    s = int(seed)
    if not 0 <= s < 2**64:
        raise Error(f"seed {s} is outside [0, 2**64)")
    return s


def plan(
    grid: Union[Grid, HasGrid],
    start: CellLike,
    goal: CellLike,
    algorithm: str,
    seed: int = 0,
    diagonal: str = DEFAULT_DIAGONAL_RULE,
    *,
    preset: str = "default",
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
    start : int or tuple of int
        The start cell: its serial, or its ``(x, y)`` with y = 0 the bottom row, as
        :meth:`Grid.serial` counts (a tuple, list or numpy pair). Moving AI counts y from the
        top: a :class:`Scenario` gives its own serials (:meth:`Scenario.serials`).
    goal : int or tuple of int
        The goal cell, as ``start``.
    algorithm : str
        ``"ga"``, ``"aca"``, ``"ga-aca"`` or ``"aca-ga"`` (:data:`acoga.ALGORITHMS`).
    seed : int, optional
        The random seed, 0 to 2^64 - 1.
    diagonal : str, optional
        The diagonal rule (one of :data:`acoga.DIAGONAL_RULES`).
    preset : str, optional
        ``"default"`` or ``"thesis"``: the parameter values that ``params`` change.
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
        When start or goal is off the map or on an obstacle; the algorithm, rule, preset or a
        parameter is unknown; a value is out of its range; the seed is outside [0, 2^64); the
        snapshots' estimate exceeds their limit; or
        the run would need more memory than the machine has (said before anything is
        allocated).
    """
    g = grid_of(grid)
    start, goal = serial_of(g, start, "start"), serial_of(g, goal, "goal")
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
        g._core, start, goal, as_name(algorithm, "algorithm"), _check_seed(seed), as_name(diagonal, "diagonal"),
        as_name(preset, "preset"), params, bool(keep_pheromone), every, limit, bool(reference),
    )
    return Result(core, algorithm, start, goal)


# Every result of a plan_many call is held at once (its path and history): more runs than this
# are a loop over calls, or a campaign.
MAX_PLAN_MANY_RUNS = 1_000_000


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
        ``"ga"``, ``"aca"``, ``"ga-aca"`` or ``"aca-ga"`` (:data:`acoga.ALGORITHMS`).
    seeds : int or iterable of int
        An int ``n`` means seeds 0 to n - 1; otherwise the seeds themselves, each 0 to
        2^64 - 1. At most ``MAX_PLAN_MANY_RUNS`` (1,000,000) runs a call.
    workers : int, optional
        Threads to run on; by default every core.
    diagonal : str, optional
        The diagonal rule (one of :data:`acoga.DIAGONAL_RULES`).
    preset : str, optional
        ``"default"`` or ``"thesis"``: the parameter values that ``params`` change.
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
        seed_list = [_check_seed(s) for s in seeds]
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
    cores = _core.plan_many(
        g._core, start, goal, as_name(algorithm, "algorithm"), seed_list, workers, as_name(diagonal, "diagonal"),
        as_name(preset, "preset"), params, bool(keep_pheromone), bool(reference),
    )
    return [Result(c, algorithm, start, goal) for c in cores]
