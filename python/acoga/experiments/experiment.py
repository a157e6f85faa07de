"""Multi-run experiments: algorithms x seeded runs on one case (map, start, goal, rule), run with
``plan_many`` and kept as flat run records (one JSON object per line on disk)."""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import AbstractSet, Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple

from .._internal import PathLike, progress_bar, read_toml, shared_doc
from ..errors import Error, FileFormatError
from ..grid import Grid
from ..paths import DIAGONAL_RULES
from ..planning import ParamValue, Result, plan_many, resolve_params
from . import indexes

# What the methods that take one algorithm's name say of it.
_algorithm_doc = shared_doc({"algorithm": """
        Parameters
        ----------
        algorithm : str
            The algorithm's name."""})

# The thesis's maps and cases are installed with the package (CMakeLists.txt), as acoga/thesis/.
THESIS_CASES = Path(__file__).resolve().parents[1] / "thesis" / "thesis.toml"


@dataclass(frozen=True)
class Case:
    """One planning problem of an experiment: a map, a start and a goal, a diagonal rule.

    :func:`load_cases` reads them from a TOML file's ``[[case]]`` tables.
    """

    #: The case's name in records and tables.
    id: str
    #: The map file, in any format :func:`acoga.load_map` reads.
    map: Path
    #: The start cell's serial.
    start: int
    #: The goal cell's serial.
    goal: int
    #: The diagonal rule (one of :data:`acoga.DIAGONAL_RULES`).
    diagonal: str
    #: The thesis table the case belongs to, if any.
    table: Optional[int] = None
    #: The thesis's group of experiments, if any.
    group: Optional[int] = None
    #: The algorithms the thesis ran on it (lower case).
    thesis_algorithms: Tuple[str, ...] = ()
    #: What the case is, in words.
    description: str = ""

    def grid(self) -> Grid:
        """The case's map, read from :attr:`map` by :meth:`Grid.from_file` (whose errors it raises).

        Returns
        -------
        Grid
            The map's cells.
        """
        return Grid.from_file(self.map)


# The keys of a ``[[case]]`` table: what the case is (read by every reader), and what the
# thesis's file says of its cases beside (``maps/thesis.toml``; kept on the Case where it is used).
CASE_KEYS = frozenset({"id", "map", "start", "goal", "rule", "description"})
THESIS_CASE_KEYS = CASE_KEYS | {"table", "group", "thesis_algorithms", "optimal_length",
                                "optimal_length_only_when_no_obstacle", "obstacles", "traps"}

#: Reads a start or goal value of a case on its map: (map file, "start" or "goal", the value) -> serial.
CellReader = Callable[[Path, str, Any], int]


def case_from_table(table: Mapping[str, Any], base: Path, where: str, known: AbstractSet[str] = THESIS_CASE_KEYS,
                    default_rule: str = "only_when_no_obstacle", cell: Optional[CellReader] = None) -> Case:
    """One ``[[case]]`` table of a TOML file (the thesis's cases and a campaign's): the one
    reader of the format, so that a key means the same in both.

    ``map`` is relative to ``base`` (the file's folder); ``cell`` reads ``start`` and ``goal``
    on the map (a campaign's also take ``[x, y]`` and check the cell); without it they are
    serials. Errors are ``FileFormatError`` starting with ``where`` (the file and the case)."""
    unknown = sorted(set(table) - set(known))
    if unknown:
        raise FileFormatError(f"{where}: unknown key {unknown[0]!r} (known: {', '.join(sorted(known))})")
    for k in ("id", "map", "start", "goal"):
        if k not in table:
            raise FileFormatError(f"{where}: has no {k!r}")
    map_path = file_near(base, table["map"], f"{where}.map")
    rule = rule_of(table, default_rule, where)
    read = cell or (lambda _map, _key, value: int(value))
    return Case(id=str(table["id"]), map=map_path, start=read(map_path, "start", table["start"]),
                goal=read(map_path, "goal", table["goal"]), diagonal=rule,
                table=table.get("table"), group=table.get("group"),
                thesis_algorithms=tuple(a.lower() for a in table.get("thesis_algorithms", ())),
                description=str(table.get("description", "")))


def file_near(base: Path, name: Any, where: str) -> Path:
    """A file named relative to a TOML file's folder, without the ``..`` (records show it)."""
    if not isinstance(name, str) or not name:
        raise FileFormatError(f"{where}: expected a file name, got {name!r}")
    return Path(os.path.normpath(base / name))


def rule_of(table: Mapping[str, Any], default: str, where: str) -> str:
    """A case table's diagonal rule (``rule``, else ``default``), one of :data:`acoga.DIAGONAL_RULES`."""
    rule = table.get("rule", default)
    if rule not in DIAGONAL_RULES:
        raise FileFormatError(f"{where}.rule: unknown rule {rule!r} (known: {', '.join(DIAGONAL_RULES)})")
    return str(rule)


def load_cases(path: PathLike = THESIS_CASES) -> List[Case]:
    """Cases from a TOML file of ``[[case]]`` tables (the format of ``maps/thesis.toml``).

    Each table has ``id``, ``map`` (relative to the file), ``start`` and ``goal`` (serials),
    and optionally ``rule`` (default ``only_when_no_obstacle``), ``table``, ``group``,
    ``thesis_algorithms`` and ``description``; the thesis's file also says each case's
    ``optimal_length``, ``obstacles`` and ``traps``, which are not read.

    Parameters
    ----------
    path : PathLike, optional
        The TOML file; by default the thesis's cases, installed with the package.

    Returns
    -------
    list of Case
        In the file's order.

    Raises
    ------
    MissingFileError
        When the file does not exist (a ``FileNotFoundError``).
    FileFormatError
        When the file is not valid TOML, has no ``[[case]]`` tables, or a case lacks a key, has
        one not named above or an unknown rule (naming the file, the case and the key).
    """
    p = Path(path)
    doc = read_toml(p)
    cases = [case_from_table(c, p.parent, f"{p}: case {i}") for i, c in enumerate(doc.get("case", []), 1)]
    if not cases:
        raise FileFormatError(f"{p}: no [[case]] tables")
    return cases


def run_record(case: Case, result: Result, preset: str) -> Dict[str, Any]:
    """The flat record of one run of an experiment: the case and the preset, then
    ``Result.to_dict()`` (what produced the run, what it found, its path and history). NaN and
    infinity are null (JSON has neither). A campaign adds its name and the setting's."""
    return {"case": case.id, "map": str(case.map), "preset": preset, **result.to_dict()}



@dataclass
class Experiment:
    """The runs of one or more algorithms on one case, as :func:`acoga.run_experiment` returns
    them."""

    #: The case the runs planned on.
    case: Case
    #: The preset the parameters were set over.
    preset: str
    #: The parameters the call set, by name (over the preset).
    params: Dict[str, ParamValue]
    #: One flat record a run (``Result.to_dict()`` with ``case``, ``map`` and ``preset`` in
    #: front), in run order: what ``runs.jsonl`` holds.
    records: List[Dict[str, Any]] = field(default_factory=list)
    #: The runs themselves, in the same order, kept in memory only (paths, pheromone fields).
    results: List[Result] = field(default_factory=list)

    def algorithms(self) -> List[str]:
        """The algorithms run, in the order they ran.

        Returns
        -------
        list of str
            Each algorithm's name once.
        """
        return list(dict.fromkeys(r["algorithm"] for r in self.records))

    @_algorithm_doc
    def by_algorithm(self, algorithm: str) -> List[Dict[str, Any]]:
        """The records of one algorithm's runs.

        {algorithm}

        Returns
        -------
        list of dict
            Its runs' records, in seed order (empty when it was not run).
        """
        return [r for r in self.records if r["algorithm"] == algorithm]

    @_algorithm_doc
    def summary(self, algorithm: str) -> Dict[str, Any]:
        """The thesis's indexes and the others of one algorithm's runs
        (:func:`acoga.indexes.summarize`).

        {algorithm}

        Returns
        -------
        dict
            The indexes, as :func:`acoga.indexes.summarize` names them.

        Raises
        ------
        Error
            When the algorithm has no runs here.
        """
        return indexes.summarize(self.by_algorithm(algorithm))


def run_experiment(
    case: Case,
    algorithms: Sequence[str],
    runs: int = 100,
    seed: int = 0,
    preset: str = "default",
    workers: Optional[int] = None,
    progress: bool = True,
    keep_pheromone: bool = False,
    reference: bool = True,
    grid: Optional[Grid] = None,
    **params: ParamValue,
) -> Experiment:
    """Seeded runs of each algorithm on one case, with :func:`acoga.plan_many`.

    Every parameter is checked before the first run.

    Parameters
    ----------
    case : Case
        The map, start, goal and rule.
    algorithms : sequence of str
        The planners to run, each of :data:`acoga.ALGORITHMS`.
    runs : int, optional
        Runs an algorithm, at least 1: seeds ``seed`` to ``seed + runs - 1``.
    seed : int, optional
        The first seed.
    preset : str, optional
        ``"default"`` or ``"thesis"``: the parameter values that ``params`` change.
    workers : int, optional
        Threads to run on; by default every core.
    progress : bool, optional
        Show a progress bar (tqdm) on stderr, once the runs take more than a second.
    keep_pheromone : bool, optional
        Keep each run's final pheromone field (in the experiment's ``results``).
    reference : bool, optional
        The reference A* for c*, as :func:`acoga.plan` takes it; on by default, since the
        thesis's indexes compare against c* (off, they have nothing to compare with).
    grid : Grid, optional
        The map as planned, when it is not the case's file as :meth:`Case.grid` reads it (a
        ROS map inflated by the robot's radius, say, as ``acoga experiment --robot-radius``
        plans); the records still name the case's file.
    **params : int, float or str
        Parameters by name over the preset; see :func:`acoga.parameters`.

    Returns
    -------
    ~acoga.experiments.experiment.Experiment
        The records and results of every run, algorithm by algorithm, in seed order.

    Raises
    ------
    MissingFileError
        When the case's map file does not exist (a ``FileNotFoundError``).
    FileFormatError
        When the case's map file is malformed.
    Error
        When ``runs`` is below 1, the preset, an algorithm or a parameter is unknown or out of
        range, or the start or goal is off the map or on an obstacle.
    """
    if runs < 1:
        raise Error(f"runs must be at least 1, got {runs}")
    resolve_params(preset, **params)  # fail on a bad parameter before any run
    grid = case.grid() if grid is None else grid
    exp = Experiment(case, preset, dict(params))
    seeds = list(range(seed, seed + runs))
    chunk = max(1, min(25, runs))
    bar = progress_bar(len(algorithms) * runs, f"{case.id}", enabled=progress)
    try:
        for algorithm in algorithms:
            for i in range(0, runs, chunk):
                batch = plan_many(grid, case.start, case.goal, algorithm, seeds[i:i + chunk], workers=workers,
                                  diagonal=case.diagonal, preset=preset, keep_pheromone=keep_pheromone,
                                  reference=reference, **params)
                for res in batch:
                    exp.records.append(run_record(case, res, preset))
                    exp.results.append(res)
                bar.update(len(batch))
    finally:
        bar.close()
    return exp
