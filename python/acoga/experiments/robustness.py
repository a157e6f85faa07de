"""Which of the thesis's conclusions survive: each one judged again on the seven other
orientations of its maps and under each plausible reading of what the thesis leaves open or
likely misprints, one reading at a time over the ``thesis`` preset."""

from __future__ import annotations

from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

from .._internal import progress_bar
from ..planners import THESIS_ALGORITHMS
from ..planning import ParamValue, plan_many
from .claims import CONFIRMED, CONTRADICTED, Verdict, judge_all
from .experiment import Case, run_record
from .symmetry import SYMMETRIES, transformed_problem

# (short name, what it reads differently, parameters over the thesis preset)
READINGS: Tuple[Tuple[str, str, Dict[str, ParamValue]], ...] = (
    ("beta=5", "β = 5, a working heuristic; the thesis prints β = 0, which switches its eq. 5 off", {"beta": 5}),
    ("local=iteration", "ρ's local update (eq. 6) once an iteration on each move made, not after every step "
                        "(its step 4)", {"local_update": "iteration"}),
    ("rate=0.5", "eq. 7's rate 0.5; the preset takes the printed α = 1 for eq. 7's α too", {"global_rate": 0.5}),
    ("seed=each", "GA-ACA's GA lays Q/L on each of its distinct paths; the preset splits Q/L among them",
     {"ga_seeding": "each"}),
    ("q0=0", "q0 = 0, no exploitation; the thesis names the rule (eq. 4) but not its q0 (preset 0.5)", {"q0": 0.0}),
    ("q0=0.9", "q0 = 0.9, the usual value of Ant Colony System", {"q0": 0.9}),
)
MARK = {CONFIRMED: "✓", CONTRADICTED: "✗"}  # anything else: "?"


def _records(cases: Sequence[Case], runs: int, workers: Optional[int], bar: Any, symmetry: str = "identity",
             **params: ParamValue) -> List[Dict[str, Any]]:
    out = []
    for case in cases:
        grid, start, goal = transformed_problem(case.grid(), case.start, case.goal, symmetry)
        for algorithm in THESIS_ALGORITHMS:
            for r in plan_many(grid, start, goal, algorithm, runs, workers=workers, diagonal=case.diagonal,
                               preset="thesis", **params):  # type: ignore[arg-type]
                out.append(run_record(case, r, "thesis"))
            bar.update(runs)
    return out


def variants() -> List[Tuple[str, str, Mapping[str, ParamValue]]]:
    """(column, symmetry, parameters) of every variant but the original."""
    return ([(name, name, {}) for name in list(SYMMETRIES)[1:]]
            + [(name, "identity", params) for name, _, params in READINGS])


def survival(cases: Sequence[Case], original: Sequence[Mapping[str, Any]], runs: int = 100,
             workers: Optional[int] = None, progress: bool = True) -> List[Tuple[str, List[Verdict]]]:
    """(column, verdicts) for the original runs (the thesis preset's ``original`` records) and
    every variant, with ``runs`` seeds a case and algorithm."""
    columns = [("original", judge_all(original))]
    todo = variants()
    bar = progress_bar(len(todo) * len(cases) * len(THESIS_ALGORITHMS) * runs, "robustness", enabled=progress)
    try:
        for name, symmetry, params in todo:
            columns.append((name, judge_all(_records(cases, runs, workers, bar, symmetry, **params))))
    finally:
        bar.close()
    return columns


def survival_table(columns: Sequence[Tuple[str, Sequence[Verdict]]]) -> Tuple[List[str], List[List[str]]]:
    """Header and rows: a claim a row, a mark per column, and how many columns confirm it."""
    header = ["conclusion", *(name for name, _ in columns), "confirmed in"]
    rows = []
    for i, v in enumerate(columns[0][1]):
        marks = [MARK.get(col[i].verdict, "?") for _, col in columns]
        rows.append([v.claim.text, *marks, f"{marks.count('✓')} of {len(marks)}"])
    return header, rows
