"""``acoga reproduce``: every thesis case with all four algorithms, under the thesis preset and
the documented defaults, written as run records, index tables, figures and ``report.md`` with
the thesis's numbers beside ours."""

from __future__ import annotations

import csv
import math
import time
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

from .. import plots
from ..planning import ALGORITHMS, resolve_params
from .experiment import THESIS_CASES, Case, load_cases, run_experiment
from .indexes import CONVERGENCE_TOL, CONVERGENCE_WINDOW
from .machine import machine_info
from .records import read_jsonl, write_jsonl
from .tables import fmt, index_markdown, index_rows, markdown_table, write_table_csv

THESIS_TABLES = THESIS_CASES.with_name("thesis_tables.csv")
def read_thesis_tables(path: Path = THESIS_TABLES) -> Dict[Tuple[str, int, int, str], Dict[str, str]]:
    """The thesis's Tables 2 to 6, keyed by (map, start, goal, algorithm in lower case)."""
    with open(path, newline="") as f:
        return {(r["map"], int(r["start"]), int(r["goal"]), r["algorithm"].lower()): r for r in csv.DictReader(f)}


def _thesis_key(case: Case, algorithm: str) -> Tuple[str, int, int, str]:
    return (case.map.stem, case.start, case.goal, algorithm)


def comparison_table(case: Case, rows: Sequence[Mapping[str, Any]], thesis: Mapping[Tuple[str, int, int, str], Mapping[str, str]]) -> str:
    """Ours beside the thesis's for one case: thesis / ours in each cell."""
    header = ["algorithm", "in thesis", "optimal length", "best E_O %", "timing E_T %", "robustness E_R %",
              "optimal found at", "converged at", "success % (ours)"]
    body = []
    for r in rows:
        t = thesis.get(_thesis_key(case, r["algorithm"]))
        pair = (lambda key, ours, d=2: f"{t[key]} / {fmt(ours, d)}") if t else (lambda key, ours, d=2: f"– / {fmt(ours, d)}")
        body.append([r["algorithm"].upper(), "yes" if t else "no (ours only)",
                     pair("optimal_length", r["best_length"], 4), pair("best_pct", r["best_pct"]),
                     pair("timing_pct", r["timing_pct"], 4), pair("robustness_pct", r["robustness_pct"]),
                     pair("optimal_found_iteration", r["found_median"], 0),
                     pair("optimal_convergence_iteration", r["convergence_median"], 0), fmt(r["success_rate"], 0)])
    return markdown_table(header, body)


def _figures(case: Case, records: Sequence[Mapping[str, Any]], results: Sequence[Any], out: Path, tag: str) -> List[Tuple[str, str]]:
    grid = case.grid()
    by_alg = {a: [r for r in records if r["algorithm"] == a] for a in ALGORITHMS}
    optimum = records[0]["optimal_length"]
    figs: List[Tuple[str, str]] = []

    def best_result(algorithm: str) -> Optional[Any]:
        rs = [x for x in results if x.algorithm == algorithm and x.path]
        return min(rs, key=lambda x: (x.length, x.seed)) if rs else None

    best = {a: best_result(a) for a in ALGORITHMS}
    name = f"{tag}_{case.id}_paths.png"
    plots.plot_paths_grid(grid, {a: (b.path if b else []) for a, b in best.items()}, out / name,
                          title=f"{case.id}: best path of each algorithm ({tag} preset)")
    figs.append((name, "best path of each algorithm (thesis Figures 11, 12, 18, 21, 22, 27, 28)"))
    name = f"{tag}_{case.id}_evolution.png"
    plots.plot_evolution(by_alg, out / name, title=f"{case.id} ({tag} preset): median over {len(by_alg['aca'])} runs, quartile bands",
                         optimum=optimum)
    figs.append((name, "best-so-far and iteration-mean length against iteration (thesis Figures 13 to 32)"))
    name = f"{tag}_{case.id}_lengths.png"
    plots.plot_distribution(by_alg, out / name, title=f"{case.id} ({tag} preset): best length of each run", optimum=optimum)
    figs.append((name, "distribution of the runs' best lengths"))
    hybrid = best["aca-ga"]
    if hybrid is not None and hybrid.pheromone is not None:
        name = f"{tag}_{case.id}_pheromone.png"
        plots.plot_pheromone(grid, hybrid.pheromone, out / name, title=f"{case.id}: final pheromone of ACA-GA's best run (seed {hybrid.seed})",
                             path=hybrid.path)
        figs.append((name, "final pheromone field of ACA-GA's best run"))
    return figs


def _claims(rows_by_case: Mapping[str, Mapping[str, Mapping[str, Any]]]) -> List[str]:
    """The thesis's conclusions, each checked against our numbers."""
    def verdict(ok: bool) -> str:
        return "**confirmed**" if ok else "**not confirmed**"

    def lower(a: float, b: float) -> str:
        """Is a lower than b? Equal values (both 0 when every run is optimal, say) are a tie."""
        if abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b)):
            return "**a tie, not confirmed**"
        return verdict(a < b)

    out = []
    g1 = rows_by_case.get("map01")
    if g1:
        eo = {a: g1[a]["best_pct"] for a in g1}
        ok = eo["ga-aca"] == 0 and eo["aca-ga"] == 0 and eo["aca"] == 0 and eo["ga"] > 0
        out.append(f"Group 1 (map01): ACA, GA-ACA and ACA-GA find the optimum (E_O = 0) and the GA does not: "
                   f"{verdict(ok)} (E_O: " + ", ".join(f"{a.upper()} {fmt(v)}" for a, v in eo.items()) + ").")
        et = {a: g1[a]["timing_pct"] for a in g1}
        fastest = min(et, key=lambda a: et[a])
        out.append(f"Group 1: ACA-GA has the lowest timing index: {verdict(fastest == 'aca-ga')} (lowest: {fastest.upper()}; "
                   + ", ".join(f"{a.upper()} {fmt(v, 4)}" for a, v in et.items()) + ").")
        er = {a: g1[a]["robustness_pct"] for a in g1}
        out.append(f"Group 1: the hybrids are more robust (lower E_R) than GA and ACA: "
                   f"{lower(max(er['ga-aca'], er['aca-ga']), min(er['ga'], er['aca']))} (E_R: "
                   + ", ".join(f"{a.upper()} {fmt(v)}" for a, v in er.items()) + ").")
    for case_id, group in (("map02", "Group 2 (map02, one trap)"), ("map03", "Group 3 (map03, one deep trap)"),
                           ("map04", "Group 3 (map04, two deep traps)"), ("map05_6_96", "Group 4 (map05, 6 -> 96)"),
                           ("map05_41_70", "Group 4 (map05, 41 -> 70)")):
        g = rows_by_case.get(case_id)
        if not g:
            continue
        a, b = g["aca-ga"], g["ga-aca"]
        both = a["best_pct"] == 0 and b["best_pct"] == 0
        out.append(f"{group}: GA-ACA and ACA-GA both find the optimum: {verdict(both)} "
                   f"(E_O {fmt(b['best_pct'])} and {fmt(a['best_pct'])}).")
        out.append(f"{group}: ACA-GA is more robust than GA-ACA (lower E_R): {lower(a['robustness_pct'], b['robustness_pct'])} "
                   f"(ACA-GA {fmt(a['robustness_pct'])} %, GA-ACA {fmt(b['robustness_pct'])} %).")
        if case_id in ("map02", "map03", "map04"):
            out.append(f"{group}: ACA-GA converges faster than GA-ACA (lower E_T): {lower(a['timing_pct'], b['timing_pct'])} "
                       f"(ACA-GA {fmt(a['timing_pct'], 4)}, GA-ACA {fmt(b['timing_pct'], 4)}).")
    return out


def reproduce(out: Path, presets: Sequence[str] = ("thesis", "default"), runs: int = 100,
              workers: Optional[int] = None, progress: bool = True, cases_file: Path = THESIS_CASES) -> Path:
    """Run every case of ``cases_file`` with all four algorithms under each preset and write the
    report. Returns the path of ``report.md``."""
    out.mkdir(parents=True, exist_ok=True)
    cases = load_cases(cases_file)
    thesis = read_thesis_tables()
    t0 = time.perf_counter()
    figures: Dict[Tuple[str, str], List[Tuple[str, str]]] = {}
    for preset in presets:
        records: List[Dict[str, Any]] = []
        for case in cases:
            exp = run_experiment(case, ALGORITHMS, runs=runs, preset=preset, workers=workers, progress=progress,
                                 keep_pheromone=True)
            records += exp.records
            figures[(preset, case.id)] = _figures(case, exp.records, exp.results, out, preset)
        write_jsonl(records, out / f"runs_{preset}.jsonl")
    elapsed = time.perf_counter() - t0

    # Every table below is computed from the JSON Lines just written, not from memory.
    sections = []
    for preset in presets:
        rows = index_rows(read_jsonl(out / f"runs_{preset}.jsonl"))
        write_table_csv(rows, out / f"indexes_{preset}.csv")
        (out / f"indexes_{preset}.md").write_text(index_markdown(rows) + "\n")
        sections.append((preset, rows))
    report = _report_text(cases, sections, figures, thesis, runs, elapsed)
    path = out / "report.md"
    path.write_text(report)
    return path


def _report_text(cases: Sequence[Case], sections: Sequence[Tuple[str, List[Dict[str, Any]]]],
                 figures: Mapping[Tuple[str, str], List[Tuple[str, str]]],
                 thesis: Mapping[Tuple[str, int, int, str], Mapping[str, str]], runs: int, elapsed: float) -> str:
    m = machine_info()
    lines = [
        "# acoga: the thesis's experiments reproduced",
        "",
        "C. Wang, *Comparative Research on Robot Path Planning Based on GA-ACA and ACA-GA* (University of "
        "Windsor, 2017), chapter 5: four groups of experiments on 10 x 10 maps, Tables 2 to 6. The thesis's "
        "maps are lost with its figures; ours are rebuilt from what it states (`maps/README.md`). The thesis "
        "ran all four algorithms only in its first group; here every algorithm runs on every case, and the "
        "rows the thesis has are marked.",
        "",
        f"- Runs: {runs} per case, algorithm and preset, seeds 0 to {runs - 1}; diagonal rule `always` "
        "(the thesis's corner-cutting moves).",
        f"- Machine: {m['cpu']}, {m['cores']} cores, {m['system']}; Python {m['python']}; acoga {m['acoga']} "
        f"(commit {m['git_commit']}). All runs took {elapsed:.1f} s.",
        f"- Convergence iteration: the first iteration from which the iteration-mean length stays within "
        f"{100 * CONVERGENCE_TOL:g} % of its final value to the end, after smoothing by a moving average over the last {CONVERGENCE_WINDOW} iterations "
        "(the thesis: \"when the mean path length tends to be stable\"). Timing index E_T = I_a T0 / I_max as "
        "the thesis defines it, with T0 in seconds: our iterations take microseconds where the thesis's "
        "MATLAB took milliseconds, so E_T compares algorithms within a table, not with the thesis.",
        "- Success rate: share of runs whose best length is the exact optimum c* (A*). Arrival rate: share of "
        "ants (GA: individuals) that reached the goal, averaged over iterations.",
        "- Cells of the comparison tables read *thesis / ours*; \"optimal found at\" and \"converged at\" "
        "are our medians over the runs (found: over the runs that found c*).",
        "",
    ]
    for preset, rows in sections:
        params = resolve_params(preset)
        lines += [f"## Preset `{preset}`", "",
                  "Parameters: " + ", ".join(f"`{k}={v}`" for k, v in params.items()) + ".", ""]
        rows_by_case: Dict[str, Dict[str, Dict[str, Any]]] = {}
        for r in rows:
            rows_by_case.setdefault(r["case"], {})[r["algorithm"]] = r
        for case in cases:
            case_rows = [r for r in rows if r["case"] == case.id]
            lines += [f"### Table {case.table}: {case.id} ({case.start} -> {case.goal}), group {case.group}", "",
                      case.description, "", comparison_table(case, case_rows, thesis), ""]
            for name, caption in figures.get((preset, case.id), []):
                lines += [f"![{caption}]({name})", ""]
        lines += ["### All indexes", "", index_markdown(rows), "",
                  f"Data: `runs_{preset}.jsonl` (one run a line), `indexes_{preset}.csv`.", "",
                  "### The thesis's conclusions against these runs", ""]
        lines += [f"- {c}" for c in _claims(rows_by_case)]
        lines.append("")
    return "\n".join(lines)
