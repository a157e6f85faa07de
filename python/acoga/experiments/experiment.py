"""Multi-run experiments: algorithms x seeded runs on one case (map, start, goal, rule), run with
``plan_many`` and kept as flat run records (one JSON object per line on disk)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple

from .._internal import PathLike, progress_bar, read_toml
from ..grid import Grid
from ..planning import ParamValue, Result, plan_many, resolve_params
from . import indexes

# The thesis's maps and cases are installed with the package (CMakeLists.txt), as acoga/thesis/.
THESIS_CASES = Path(__file__).resolve().parents[1] / "thesis" / "thesis.toml"


@dataclass(frozen=True)
class Case:
    """One planning problem of an experiment."""

    id: str
    map: Path
    start: int
    goal: int
    diagonal: str
    table: Optional[int] = None        # the thesis table it belongs to, if any
    group: Optional[int] = None
    thesis_algorithms: Tuple[str, ...] = ()
    description: str = ""

    def grid(self) -> Grid:
        return Grid.from_file(self.map)


def load_cases(path: PathLike = THESIS_CASES) -> List[Case]:
    """Cases from a TOML file of ``[[case]]`` tables (the format of ``maps/thesis.toml``)."""
    p = Path(path)
    doc = read_toml(p)
    cases = []
    for i, c in enumerate(doc.get("case", [])):
        try:
            cases.append(Case(
                id=str(c["id"]), map=p.parent / c["map"], start=int(c["start"]), goal=int(c["goal"]),
                diagonal=str(c.get("rule", "only_when_no_obstacle")), table=c.get("table"), group=c.get("group"),
                thesis_algorithms=tuple(a.lower() for a in c.get("thesis_algorithms", ())),
                description=str(c.get("description", "")),
            ))
        except KeyError as e:
            raise ValueError(f"{p}: case {i + 1} has no {e.args[0]!r}") from None
    if not cases:
        raise ValueError(f"{p}: no [[case]] tables")
    return cases


def run_record(case: Case, result: Result, preset: str) -> Dict[str, Any]:
    """The flat record of one run of an experiment: the case and the preset, then
    ``Result.to_dict()`` (what produced the run, what it found, its path and history). NaN and
    infinity are null (JSON has neither). A campaign adds its name and the setting's."""
    return {"case": case.id, "map": str(case.map), "preset": preset, **result.to_dict()}



@dataclass
class Experiment:
    """The runs of one or more algorithms on one case."""

    case: Case
    preset: str
    params: Dict[str, ParamValue]
    records: List[Dict[str, Any]] = field(default_factory=list)
    results: List[Result] = field(default_factory=list)  # in memory only: paths, pheromone

    def algorithms(self) -> List[str]:
        return list(dict.fromkeys(r["algorithm"] for r in self.records))

    def by_algorithm(self, algorithm: str) -> List[Dict[str, Any]]:
        return [r for r in self.records if r["algorithm"] == algorithm]

    def summary(self, algorithm: str) -> Dict[str, Any]:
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
    **params: ParamValue,
) -> Experiment:
    """``runs`` seeded runs (seeds ``seed`` .. ``seed + runs - 1``) of each algorithm on the case.
    A progress bar (tqdm) shows on stderr when ``progress`` is true."""
    if runs < 1:
        raise ValueError(f"runs must be at least 1, got {runs}")
    resolve_params(preset, **params)  # fail on a bad parameter before any run
    grid = case.grid()
    exp = Experiment(case, preset, dict(params))
    seeds = list(range(seed, seed + runs))
    chunk = max(1, min(25, runs))
    bar = progress_bar(len(algorithms) * runs, f"{case.id}", enabled=progress)
    try:
        for algorithm in algorithms:
            for i in range(0, runs, chunk):
                batch = plan_many(grid, case.start, case.goal, algorithm, seeds[i:i + chunk], workers=workers,
                                  diagonal=case.diagonal, preset=preset, keep_pheromone=keep_pheromone, **params)
                for res in batch:
                    exp.records.append(run_record(case, res, preset))
                    exp.results.append(res)
                bar.update(len(batch))
    finally:
        bar.close()
    return exp
