"""The indexes as tables: one row per group of runs (``index_rows``), written as CSV and as
Markdown. ``acoga experiment``, ``acoga reproduce`` and campaign summaries all write these."""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Any, Dict, Iterable, List, Mapping, Sequence, Tuple

from . import indexes

# Iteration counts are over the colony phase (indexes.run_measures); *_run over the whole run.
TABLE_COLUMNS = ["preset", "case", "algorithm", "runs", "optimal_length", "best_length", "mean_length",
                 "worst_length", "std_length", "best_pct", "timing_pct", "robustness_pct", "solved_rate",
                 "success_rate", "arrival_rate", "found_median", "found_q1", "found_q3", "convergence_median", "convergence_q1",
                 "convergence_q3", "converged_rate", "optimum_convergence_median", "optimum_convergence_q1",
                 "optimum_convergence_q3", "converged_to_optimum_rate", "found_run_median",
                 "convergence_run_median", "iterations", "iterations_run", "seconds_per_iteration"]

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
        row: Dict[str, Any] = {**dict(zip(by, key))}
        row.update({k: s[k] for k in ("runs", "optimal_length", "best_length", "mean_length", "worst_length",
                                      "std_length", "best_pct", "timing_pct", "robustness_pct", "solved_rate",
                                      "success_rate", "arrival_rate", "converged_rate", "converged_to_optimum_rate", "iterations",
                                      "iterations_run", "seconds_per_iteration")})
        for name, field in (("found", "optimum_found_iteration"), ("convergence", "convergence_iteration"),
                            ("optimum_convergence", "optimum_convergence_iteration")):
            row.update({f"{name}_{q}": s[field][q] for q in ("median", "q1", "q3")})
        row["found_run_median"] = s["optimum_found_iteration_run"]["median"]
        row["convergence_run_median"] = s["convergence_iteration_run"]["median"]
        rows.append(row)
    return rows


def has_setting(rows: Sequence[Mapping[str, Any]]) -> bool:
    """Rows of a campaign carry its parameter setting beside the case."""
    return bool(rows) and "setting" in rows[0]


def write_table_csv(rows: Sequence[Mapping[str, Any]], path: Path) -> None:
    columns = TABLE_COLUMNS[:2] + ["setting"] + TABLE_COLUMNS[2:] if has_setting(rows) else TABLE_COLUMNS
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns)
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r[k] is None else r[k]) for k in columns})


def fmt(v: Any, digits: int = 2) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "–"
    if isinstance(v, float):
        return "inf" if math.isinf(v) else f"{v:.{digits}f}"
    return str(v)


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[Any]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(fmt(c) if not isinstance(c, str) else c for c in row) + " |" for row in rows]
    return "\n".join(lines)


# What the columns of index_markdown count, for a reader without the thesis (its section 4.4).
INDEX_LEGEND = (
    "E_O %: the best run's gap to c*, (c_b - c*) / c*; E_R %: the mean run's gap, (c_a - c*) / c*; "
    "E_T %: the thesis's time index I_a T0 / I_max in seconds times 100 (I_a the median iteration "
    "the runs stabilised at, T0 CPU seconds an iteration, I_max the iterations run); arrived %: runs "
    "that found a path; at c* %: runs that found a path of length c* (A*'s); ants arriving %: the "
    "mean share of an iteration's ants (a GA's valid individuals) that reached the goal; found: the "
    "iteration c* was first found at; stabilised: the iteration the mean length settled at.")


def index_markdown(rows: Sequence[Mapping[str, Any]]) -> str:
    """The indexes as a Markdown table, one row per group, then the legend of its columns."""
    header = ["case", "algorithm", "runs", "c*", "best", "mean ± std", "worst", "E_O %", "E_T %", "E_R %",
              "arrived %", "at c* %", "ants arriving %", "found (median [IQR])", "stabilised (median [IQR])",
              "converged to c* (median [IQR]; share)"]
    setting = has_setting(rows)
    if setting:
        header.insert(1, "setting")
    body = []
    for r in rows:
        body.append([r["case"], *([r["setting"]] if setting else []), r["algorithm"].upper(), r["runs"],
                     fmt(r["optimal_length"], 4),
                     fmt(r["best_length"], 4), f"{fmt(r['mean_length'], 4)} ± {fmt(r['std_length'], 4)}",
                     fmt(r["worst_length"], 4), r["best_pct"], fmt(r["timing_pct"], 4), r["robustness_pct"],
                     fmt(r["solved_rate"], 0), fmt(r["success_rate"], 0), fmt(r["arrival_rate"], 1),
                     _iqr(r, "found"), _iqr(r, "convergence"),
                     f"{_iqr(r, 'optimum_convergence')}; {fmt(r['converged_to_optimum_rate'], 0)} %"])
    return markdown_table(header, body) + "\n\n" + INDEX_LEGEND


def _iqr(r: Mapping[str, Any], key: str) -> str:
    if r[f"{key}_median"] is None:
        return "never"
    return f"{r[f'{key}_median']:.0f} [{r[f'{key}_q1']:.0f}, {r[f'{key}_q3']:.0f}]"
