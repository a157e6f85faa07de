"""The four planners behind one call: ``plan`` for one seeded run, ``plan_many`` for many."""

from __future__ import annotations

import math
import numbers
import os
from dataclasses import dataclass
from typing import Any, Dict, Iterable, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._internal import as_int, finite_or_none
from .grid import Grid
from .paths import DEFAULT_DIAGONAL_RULE

ALGORITHMS: Tuple[str, ...] = tuple(_core.ALGORITHMS)
PRESETS: Tuple[str, ...] = tuple(_core.PRESETS)
HISTORY_COLUMNS: Tuple[str, ...] = ("iteration", "best", "iteration_best", "mean", "arrived", "phase")
PHASES: Tuple[str, ...] = ("ga", "aca")

ParamValue = Union[int, float, str]


@dataclass(frozen=True)
class Parameter:
    """One planner parameter as the C++ core declares it."""

    name: str
    kind: str  # "int", "float" or "choice"
    min: float
    max: float
    min_exclusive: bool
    choices: Tuple[str, ...]
    default: ParamValue
    thesis: ParamValue
    doc: str

    def range_text(self) -> str:
        if self.kind == "choice":
            return " | ".join(self.choices)
        lo = "(" if self.min_exclusive else "["
        fmt = (lambda v: str(int(v))) if self.kind == "int" else (lambda v: f"{v:g}")
        return f"{lo}{fmt(self.min)}, {fmt(self.max)}]"


def parameters() -> List[Parameter]:
    """Every parameter: name, kind, range, default, the thesis preset's value, meaning."""
    return [Parameter(**{**d, "choices": tuple(d["choices"])}) for d in _core.param_specs()]


def resolve_params(preset: str = "default", **params: ParamValue) -> Dict[str, ParamValue]:
    """The full parameter set a run would use: the preset with ``params`` applied, validated."""
    return dict(_core.resolve_params(preset, params))


def parse_param(name: str, text: str) -> ParamValue:
    """A parameter's value from text (``"7"``, ``"0.25"``, ``"backtrack"``), as the C++ table
    reads it for ``acoga-bench --param``; an unknown name or a bad value is a ValueError."""
    return _core.parse_param(name, text)


class History(Mapping[str, np.ndarray]):
    """A run's per-iteration record, one numpy array per column (read-only views, no copies):

    ``iteration`` (1-based), ``best`` (best-so-far length), ``iteration_best``, ``mean`` (mean
    length of the paths that reached the goal; NaN when none did), ``arrived`` (how many did),
    ``phase`` (0 = GA, 1 = ACA; see ``PHASES``). Lengths are ``inf`` while nothing has arrived.
    ``pandas.DataFrame(dict(history))`` makes a table of it.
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
        return len(self._columns["best"])

    def __repr__(self) -> str:
        return f"History({self.iterations} iterations, columns: {', '.join(self._columns)})"


# What a run's snapshots may hold unless the caller says otherwise (C++ SnapshotOptions).
DEFAULT_SNAPSHOT_MAX_BYTES = 256e6


@dataclass(frozen=True)
class Snapshot:
    """The run at one history row, taken after the row's updates (``plan(snapshot_every=N)``):

    ``iteration`` (1-based history row), ``phase`` (0 = GA, 1 = ACA, as the history's), the
    row's best path ``iteration_best`` and the ``best`` so far (serials; empty when none), for
    colony rows ``pheromone``, one float per cell (row = serial - 1): the largest pheromone on
    the cell's outgoing moves, and for GA rows ``population``, the individuals' paths."""

    iteration: int
    phase: int
    iteration_best: np.ndarray
    best: np.ndarray
    pheromone: Optional[np.ndarray]
    population: Optional[Tuple[np.ndarray, ...]]

    @property
    def phase_name(self) -> str:
        return PHASES[self.phase]


class Result:
    """One run: ``path`` (serials), ``length``, ``optimal_length`` (c*, by A*),
    ``found_iteration`` (1-based history row where ``length`` was first reached; 0 if never),
    ``seconds`` (wall), ``cpu_seconds`` (of the thread that ran it), ``ant_steps`` (the ants'
    moves and backtracks over the run; 0 for the GA), ``status`` (``"solved"``, ``"unreachable"`` or ``"no_path"``), ``history``,
    and what produced it: ``algorithm``, ``seed``, ``diagonal``, ``params``."""

    __slots__ = ("_core", "algorithm", "start", "goal", "_history", "_snapshots")

    def __init__(self, core: _core.RunResult, algorithm: str, start: int, goal: int) -> None:
        self._core = core
        self.algorithm = algorithm
        self.start = start
        self.goal = goal
        self._history: Optional[History] = None
        self._snapshots: Optional[Tuple[Snapshot, ...]] = None

    status = property(lambda self: self._core.status)
    path = property(lambda self: self._core.path, doc="the best path found, as serials")
    length = property(lambda self: self._core.length)
    optimal_length = property(lambda self: self._core.optimal_length)
    found_iteration = property(lambda self: self._core.found_iteration)
    ga_generations = property(lambda self: self._core.ga_generations, doc="GA rows at the head of the history")
    ants = property(lambda self: self._core.ants, doc="ants (or GA individuals) per iteration")
    seconds = property(lambda self: self._core.seconds)
    cpu_seconds = property(lambda self: self._core.cpu_seconds, doc="CPU time of the thread that ran it")
    ant_steps = property(lambda self: self._core.ant_steps, doc="ant steps over the run (0 for the GA)")
    seed = property(lambda self: self._core.seed)
    diagonal = property(lambda self: self._core.diagonal)
    params = property(lambda self: self._core.params, doc="every parameter value the run used")

    @property
    def history(self) -> History:
        if self._history is None:
            self._history = History(self._core.history())
        return self._history

    @property
    def pheromone(self) -> Optional[np.ndarray]:
        """The final pheromone field (cells x 8 directions, row = serial - 1), when the run was
        asked to keep it (``keep_pheromone=True``); None otherwise and for the GA."""
        return self._core.pheromone()

    @property
    def snapshots(self) -> Tuple[Snapshot, ...]:
        """The run's snapshots, in row order: every ``snapshot_every`` history rows and the last
        row of each phase (empty unless ``plan`` was asked for them). Not part of ``to_dict``."""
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
        """(length - c*) / c*: 0 when the optimum was reached."""
        if not self.path or not math.isfinite(self.optimal_length) or self.optimal_length == 0:
            return math.nan if self.path else math.inf
        return (self.length - self.optimal_length) / self.optimal_length

    def to_dict(self, history: bool = True) -> Dict[str, Any]:
        """The run as one flat, JSON-ready record: the query (``algorithm``, ``start``,
        ``goal``), then the fields the C++ core defines for every run (``seed``, ``diagonal``,
        every parameter as ``param_NAME``, ``status``, ``length``, ``optimal_length``,
        ``found_iteration``, ``iterations``, ``ga_generations``, ``ants``, ``ant_steps``,
        ``seconds``, ``cpu_seconds``; NaN and infinity as None), the ``path`` and, unless
        ``history=False``, the ``history`` columns as lists. Experiments, campaigns and the
        command line write this record, each with its own fields added."""
        record: Dict[str, Any] = {"algorithm": self.algorithm, "start": self.start, "goal": self.goal,
                                  **self._core.record(), "path": self.path}
        if history:
            h = self.history
            record["history"] = {
                **{c: [finite_or_none(v) for v in h[c].tolist()] for c in ("best", "iteration_best", "mean")},
                "arrived": h["arrived"].tolist(),
                "phase": h["phase"].tolist(),
            }
        return record

    def __repr__(self) -> str:
        return (
            f"Result({self.algorithm}, status={self.status!r}, length={self.length:.4f}, "
            f"optimal_length={self.optimal_length:.4f}, found_iteration={self.found_iteration}, "
            f"seed={self.seed})"
        )


def _check_seed(seed: Any) -> int:
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise TypeError(f"a seed must be an integer, got {type(seed).__name__}")
    s = int(seed)
    if not 0 <= s < 2**64:
        raise ValueError(f"seed {s} is outside [0, 2**64)")
    return s


def plan(
    grid: Grid,
    start: int,
    goal: int,
    algorithm: str,
    seed: int = 0,
    diagonal: str = DEFAULT_DIAGONAL_RULE,
    *,
    preset: str = "default",
    keep_pheromone: bool = False,
    snapshot_every: int = 0,
    snapshot_max_bytes: Optional[float] = None,
    **params: ParamValue,
) -> Result:
    """Plan one path with ``algorithm`` (``"ga"``, ``"aca"``, ``"ga-aca"``, ``"aca-ga"``).

    ``params`` set parameters by name over the ``preset`` (``"default"`` or ``"thesis"``); see
    ``acoga.parameters()``. The run depends on ``seed`` alone. An unreachable goal gives a result
    with status ``"unreachable"``, an empty path and ``length = inf``.

    ``snapshot_every=N`` records ``Result.snapshots`` every N history rows and at each phase's
    last (0: none). They are a recording option, not a parameter: the run computes the same with
    or without them. Their bytes are estimated first (4 a cell a frame for the field, 4 a path
    cell) and a run over ``snapshot_max_bytes`` (default ``DEFAULT_SNAPSHOT_MAX_BYTES``) is
    refused with a ValueError; a run whose paths outgrow the estimate stops recording at the
    limit (``Result.snapshots_truncated``).
    """
    start, goal = as_int(start, "start"), as_int(goal, "goal")
    every = as_int(snapshot_every, "snapshot_every")
    if not 0 <= every < 2**31:
        raise ValueError(f"snapshot_every {every}: a count of history rows, 0 (none) or more")
    limit = DEFAULT_SNAPSHOT_MAX_BYTES if snapshot_max_bytes is None else float(snapshot_max_bytes)
    core = _core.plan(
        grid._core, start, goal, algorithm, _check_seed(seed), diagonal,
        preset, params, bool(keep_pheromone), every, limit,
    )
    return Result(core, algorithm, start, goal)


# Every result of a plan_many call is held at once (its path and history): more runs than this
# are a loop over calls, or a campaign.
MAX_PLAN_MANY_RUNS = 1_000_000


def plan_many(
    grid: Grid,
    start: int,
    goal: int,
    algorithm: str,
    seeds: Union[int, Iterable[int]],
    workers: Optional[int] = None,
    diagonal: str = DEFAULT_DIAGONAL_RULE,
    *,
    preset: str = "default",
    keep_pheromone: bool = False,
    **params: ParamValue,
) -> List[Result]:
    """Independent runs, one per seed (an int ``n`` means seeds 0..n-1), on ``workers`` C++
    threads (default: every core) with the GIL released. Results come in seed order and each is
    the same as ``plan`` with that seed gives, whatever the number of workers."""
    if isinstance(seeds, numbers.Integral):
        n = int(seeds)
        if not 0 <= n <= MAX_PLAN_MANY_RUNS:  # before the list of them is made
            raise ValueError(f"seeds={n}: a count of runs from 0 to {MAX_PLAN_MANY_RUNS}")
        seed_list = list(range(n))
    else:
        seed_list = [_check_seed(s) for s in seeds]  # type: ignore[union-attr]
        if len(seed_list) > MAX_PLAN_MANY_RUNS:
            raise ValueError(f"{len(seed_list)} seeds: plan_many runs at most {MAX_PLAN_MANY_RUNS} at once")
    if workers is None:
        workers = os.cpu_count() or 1
    workers = as_int(workers, "workers")
    if workers < 1:
        raise ValueError(f"workers must be at least 1, got {workers}")
    start, goal = as_int(start, "start"), as_int(goal, "goal")
    cores = _core.plan_many(
        grid._core, start, goal, algorithm, seed_list, workers, diagonal,
        preset, params, bool(keep_pheromone),
    )
    return [Result(c, algorithm, start, goal) for c in cores]
