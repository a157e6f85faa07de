"""Multi-run experiments: algorithms x seeded runs on one case (map, start, goal, rule), run with
``plan_many`` and kept as flat run records (one JSON object per line on disk)."""

from __future__ import annotations

import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, Iterable, Iterator, List, Mapping, Optional, Sequence, Tuple

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

from . import indexes
from .grid import Grid, PathLike
from .planning import ParamValue, Result, plan_many, resolve_params

THESIS_CASES = Path(__file__).with_name("thesis") / "thesis.toml"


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


def read_toml(path: PathLike) -> Dict[str, Any]:
    """A TOML file as a dict; a missing file or a syntax error is an error naming the file."""
    p = Path(path)
    try:
        return tomllib.loads(p.read_text())
    except FileNotFoundError:
        raise FileNotFoundError(f"no such file: {p}") from None
    except tomllib.TOMLDecodeError as e:
        raise ValueError(f"{p}: {e}") from None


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


def _finite(x: float) -> Optional[float]:
    return x if math.isfinite(x) else None


def run_record(case: Case, result: Result, preset: str) -> Dict[str, Any]:
    """The flat record of one run: the case, what produced it, what it found, its history.
    NaN and infinity become null (JSON has neither)."""
    h = result.history
    return {
        "case": case.id,
        "map": str(case.map),
        "start": case.start,
        "goal": case.goal,
        "diagonal": result.diagonal,
        "algorithm": result.algorithm,
        "preset": preset,
        "seed": result.seed,
        **{f"param_{k}": v for k, v in result.params.items()},
        "status": result.status,
        "length": result.length if result.path else None,
        "optimal_length": _finite(result.optimal_length),
        "found_iteration": result.found_iteration,
        "iterations": h.iterations,
        "ga_generations": result.ga_generations,
        "ants": result.ants,
        "seconds": result.seconds,
        "path": result.path,
        "history": {
            "best": [_finite(v) for v in h["best"].tolist()],
            "iteration_best": [_finite(v) for v in h["iteration_best"].tolist()],
            "mean": [_finite(v) for v in h["mean"].tolist()],
            "arrived": h["arrived"].tolist(),
            "phase": h["phase"].tolist(),
        },
    }


ProgressFactory = Callable[[int, str], Any]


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
    bar = _progress_bar(len(algorithms) * runs, f"{case.id}", enabled=progress)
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


class _NoBar:
    def update(self, n: int) -> None:
        pass

    def close(self) -> None:
        pass


def _progress_bar(total: int, label: str, enabled: bool) -> Any:
    if not enabled:
        return _NoBar()
    from tqdm import tqdm

    # mininterval and delay keep short experiments quiet: the bar appears after a moment.
    return tqdm(total=total, desc=label, unit="run", delay=1.0, mininterval=0.5, leave=False)


def write_jsonl(records: Iterable[Mapping[str, Any]], path: PathLike) -> None:
    with open(path, "w") as f:
        for r in records:
            f.write(json.dumps(r, allow_nan=False) + "\n")


def read_jsonl(path: PathLike) -> List[Dict[str, Any]]:
    """Run records from a JSON Lines file; a malformed line is an error naming file and line."""
    out = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                out.append(json.loads(line))
            except json.JSONDecodeError as e:
                raise ValueError(f"{path}:{n}: not a JSON record ({e.msg})") from None
    return out


GROUP_KEYS: Tuple[str, ...] = ("preset", "case", "algorithm")


def group_records(records: Iterable[Mapping[str, Any]],
                  by: Sequence[str] = GROUP_KEYS) -> Dict[Tuple[Any, ...], List[Dict[str, Any]]]:
    """Records grouped by the values of the fields ``by`` (default: preset, case, algorithm), in
    first-seen order."""
    groups: Dict[Tuple[Any, ...], List[Dict[str, Any]]] = {}
    for r in records:
        groups.setdefault(tuple(r[k] for k in by), []).append(dict(r))
    return groups


def index_rows(records: Iterable[Mapping[str, Any]], by: Sequence[str] = GROUP_KEYS) -> List[Dict[str, Any]]:
    """One row of indexes per group of ``by`` (default: preset, case, algorithm; a campaign adds
    its setting): what the CSV and Markdown tables hold. The row starts with the ``by`` fields."""
    rows = []
    for key, recs in group_records(records, by).items():
        s = indexes.summarize(recs)
        rows.append({
            **dict(zip(by, key)), "runs": s["runs"],
            "optimal_length": s["optimal_length"], "best_length": s["best_length"],
            "mean_length": s["mean_length"], "worst_length": s["worst_length"], "std_length": s["std_length"],
            "best_pct": s["best_pct"], "timing_pct": s["timing_pct"], "robustness_pct": s["robustness_pct"],
            "success_rate": s["success_rate"], "arrival_rate": s["arrival_rate"],
            "found_median": s["optimum_found_iteration"]["median"],
            "found_q1": s["optimum_found_iteration"]["q1"], "found_q3": s["optimum_found_iteration"]["q3"],
            "convergence_median": s["convergence_iteration"]["median"],
            "convergence_q1": s["convergence_iteration"]["q1"], "convergence_q3": s["convergence_iteration"]["q3"],
            "converged_rate": s["converged_rate"], "seconds_per_iteration": s["seconds_per_iteration"],
        })
    return rows


def iter_histories(records: Iterable[Mapping[str, Any]], column: str) -> Iterator[List[float]]:
    for r in records:
        yield indexes._floats(r["history"][column])
