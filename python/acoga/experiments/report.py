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
from ..planners import THESIS_ALGORITHMS
from ..planning import resolve_params
from .claims import LEVEL, RESAMPLES, Verdict, judge_all
from .experiment import THESIS_CASES, Case, load_cases, run_experiment
from .indexes import CONVERGENCE_TOL, CONVERGENCE_WINDOW
from .machine import machine_info
from .records import read_jsonl, write_jsonl
from .robustness import READINGS, survival, survival_table
from .tables import fmt, index_markdown, index_rows, markdown_table, write_table_csv

THESIS_TABLES = THESIS_CASES.with_name("thesis_tables.csv")
def read_thesis_tables(path: Path = THESIS_TABLES) -> Dict[Tuple[str, int, int, str], Dict[str, str]]:
    """The thesis's Tables 2 to 6, keyed by (map, start, goal, algorithm in lower case)."""
    with open(path, newline="") as f:
        return {(r["map"], int(r["start"]), int(r["goal"]), r["algorithm"].lower()): r for r in csv.DictReader(f)}


def _thesis_key(case: Case, algorithm: str) -> Tuple[str, int, int, str]:
    return (case.map.stem, case.start, case.goal, algorithm)


def _count(r: Mapping[str, Any], key: str, run_key: str) -> str:
    """A colony-phase median, with the whole run's beside it where the two differ (GA-ACA)."""
    colony, run = r[key], r[run_key]
    if colony is None:
        return "never"
    return f"{colony:.0f}" if run == colony or run is None else f"{colony:.0f} ({run:.0f} in the run)"


def comparison_table(case: Case, rows: Sequence[Mapping[str, Any]], thesis: Mapping[Tuple[str, int, int, str], Mapping[str, str]]) -> str:
    """Ours beside the thesis's for one case: thesis / ours in each cell."""
    header = ["algorithm", "in thesis", "optimal length", "best E_O %", "timing E_T %", "robustness E_R %",
              "optimal found at", "stabilised at", "converged to c* at (share)", "at c* % (ours)"]
    body = []
    for r in rows:
        t = thesis.get(_thesis_key(case, r["algorithm"]))
        def pair(key: str, ours: Any, d: int = 2) -> str:
            return f"{t[key] if t else '–'} / {ours if isinstance(ours, str) else fmt(ours, d)}"
        body.append([r["algorithm"].upper(), "yes" if t else "no (ours only)",
                     pair("optimal_length", r["best_length"], 4), pair("best_pct", r["best_pct"]),
                     pair("timing_pct", r["timing_pct"], 4), pair("robustness_pct", r["robustness_pct"]),
                     pair("optimal_found_iteration", _count(r, "found_median", "found_run_median")),
                     pair("optimal_convergence_iteration", _count(r, "convergence_median", "convergence_run_median")),
                     f"{_count(r, 'optimum_convergence_median', 'optimum_convergence_median')} "
                     f"({fmt(r['converged_to_optimum_rate'], 0)} %)",
                     fmt(r["success_rate"], 0)])
    return markdown_table(header, body)


def _figures(case: Case, records: Sequence[Mapping[str, Any]], results: Sequence[Any], out: Path, tag: str) -> List[Tuple[str, str]]:
    grid = case.grid()
    by_alg = {a: [r for r in records if r["algorithm"] == a] for a in THESIS_ALGORITHMS}
    optimum = records[0]["optimal_length"]
    figs: List[Tuple[str, str]] = []

    def best_result(algorithm: str) -> Optional[Any]:
        rs = [x for x in results if x.algorithm == algorithm and x.path]
        return min(rs, key=lambda x: (x.length, x.seed)) if rs else None

    best = {a: best_result(a) for a in THESIS_ALGORITHMS}
    name = f"{tag}_{case.id}_paths.png"
    plots.plot_paths_grid(grid, {a: (b.path if b else []) for a, b in best.items()}, out / name,
                          title=f"{case.id}: best path of each algorithm ({tag} preset)",
                          diagonal=case.diagonal, start=case.start, goal=case.goal)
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


def _verdict_lines(verdicts: Sequence[Verdict]) -> List[str]:
    return [f"- {v.claim.text}: **{v.verdict}** ({v.detail})." for v in verdicts]


def reproduce(out: Path, presets: Sequence[str] = ("thesis", "default"), runs: int = 100,
              workers: Optional[int] = None, progress: bool = True, cases_file: Path = THESIS_CASES,
              robustness_runs: int = 100) -> Path:
    """Run every case of ``cases_file`` with all four algorithms under each preset and write the
    report; with the thesis preset among them, judge its conclusions again on the other
    orientations of the maps and under each reading, with ``robustness_runs`` seeds (0: not).
    Returns the path of ``report.md``."""
    out.mkdir(parents=True, exist_ok=True)
    cases = load_cases(cases_file)
    thesis = read_thesis_tables()
    t0 = time.perf_counter()
    figures: Dict[Tuple[str, str], List[Tuple[str, str]]] = {}
    for preset in presets:
        records: List[Dict[str, Any]] = []
        for case in cases:
            exp = run_experiment(case, THESIS_ALGORITHMS, runs=runs, preset=preset, workers=workers, progress=progress,
                                 keep_pheromone=True)
            records += exp.records
            figures[(preset, case.id)] = _figures(case, exp.records, exp.results, out, preset)
        write_jsonl(records, out / f"runs_{preset}.jsonl")
    elapsed = time.perf_counter() - t0

    # Every table below is computed from the JSON Lines just written, not from memory.
    sections = []
    for preset in presets:
        records = read_jsonl(out / f"runs_{preset}.jsonl")
        rows = index_rows(records)
        write_table_csv(rows, out / f"indexes_{preset}.csv")
        (out / f"indexes_{preset}.md").write_text(index_markdown(rows) + "\n")
        sections.append((preset, rows, judge_all(records)))
    columns: List[Tuple[str, List[Verdict]]] = []
    if "thesis" in presets and robustness_runs > 0:
        t1 = time.perf_counter()
        columns = survival(cases, read_jsonl(out / "runs_thesis.jsonl"), robustness_runs, workers, progress)
        elapsed += time.perf_counter() - t1
        header, body = survival_table(columns)
        with open(out / "robustness.csv", "w", newline="") as f:
            csv.writer(f).writerows([header, *body])
    report = _report_text(cases, sections, figures, thesis, runs, elapsed, columns, robustness_runs)
    path = out / "report.md"
    path.write_text(report)
    return path


def _report_text(cases: Sequence[Case], sections: Sequence[Tuple[str, List[Dict[str, Any]], List[Verdict]]],
                 figures: Mapping[Tuple[str, str], List[Tuple[str, str]]],
                 thesis: Mapping[Tuple[str, int, int, str], Mapping[str, str]], runs: int, elapsed: float,
                 columns: Sequence[Tuple[str, Sequence[Verdict]]], robustness_runs: int) -> str:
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
        f"- Iterations are counted over the colony, as the thesis's figures count them (1 to 100): GA-ACA's "
        "GA generations come first and are left out, and its whole-run count stands beside in brackets. "
        "I_max is the colony's iterations.",
        f"- *Stabilised at*: the first iteration from which the iteration-mean length stays within "
        f"{100 * CONVERGENCE_TOL:g} % of its final value to the end, after smoothing by a moving average over the last "
        f"{CONVERGENCE_WINDOW} iterations (the thesis's \"converged\": \"when the mean path length tends to be "
        "stable\"). It says the mean stopped moving, not where: *converged to c\\* at* is the first iteration "
        f"from which the smoothed mean stays within {100 * CONVERGENCE_TOL:g} % of c\\* itself (median over the "
        "runs that did; their share beside), or never.",
        "- Timing index E_T = I_a T0 / I_max as the thesis defines it, I_a the median iteration at which the "
        "runs stabilised, T0 the mean CPU seconds per iteration (CPU time, unlike wall time, does not move "
        "with the machine's other work): our iterations take microseconds where the thesis's MATLAB took "
        "milliseconds, so E_T compares algorithms within a table, not with the thesis.",
        "- Success rate: share of runs whose best length is the exact optimum c* (A*). Arrival rate: share of "
        "ants (GA: individuals) that reached the goal, averaged over iterations.",
        "- Cells of the comparison tables read *thesis / ours*; \"optimal found at\" and \"stabilised at\" "
        "are our medians over the runs (found: over the runs that found c*).",
        f"- Verdicts: each conclusion is judged with a {100 * LEVEL:g} % percentile bootstrap interval over the "
        f"seeds ({RESAMPLES} resamples, each algorithm's runs resampled on their own): a difference of E_R or "
        "E_T is *confirmed* when its interval lies wholly on the claimed side, *contradicted* when wholly on "
        "the other, *inconclusive* when it holds 0; \"finds the optimum\" is confirmed when the interval "
        "of the share of runs at c* lies above 0, contradicted when no run reached it (\"does not\": the "
        "reverse).",
        "",
    ]
    lines += ["## In short", ""]
    for preset, _, verdicts in sections:
        n = {v: sum(x.verdict == v for x in verdicts) for v in ("confirmed", "contradicted", "inconclusive")}
        lines.append(f"- Preset `{preset}`: of the thesis's {len(verdicts)} conclusions, {n['confirmed']} are "
                     f"confirmed, {n['contradicted']} contradicted and {n['inconclusive']} inconclusive.")
    if columns:
        _, body = survival_table(columns)
        kept = sum(row[-1].startswith(f"{len(columns)} of") for row in body)
        lost = sum(row[-1].startswith("0 of") for row in body)
        lines.append(f"- Across the eight orientations of the maps and six readings of the thesis's gaps "
                     f"(`thesis` preset): {kept} conclusions are confirmed in every one, {lost} in none "
                     "(\"Which conclusions survive\", at the end).")
    lines.append("")
    for preset, rows, verdicts in sections:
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
        lines += _verdict_lines(verdicts)
        n = {v: sum(x.verdict == v for x in verdicts) for v in ("confirmed", "contradicted", "inconclusive")}
        lines += ["", f"Of {len(verdicts)} conclusions, {n['confirmed']} are confirmed, {n['contradicted']} "
                      f"contradicted and {n['inconclusive']} inconclusive under this preset.", ""]
    if columns:
        lines += _survival_text(columns, robustness_runs)
    return "\n".join(lines)


def _survival_text(columns: Sequence[Tuple[str, Sequence[Verdict]]], runs: int) -> List[str]:
    header, body = survival_table(columns)
    survivors = [row[0] for row in body if row[-1].startswith(f"{len(columns)} of")]
    lines = ["## Which conclusions survive", "",
             f"Each conclusion judged again under the `thesis` preset ({runs} seeds a case and algorithm) on "
             "the seven other orientations of its map (rotations and mirrors, start and goal carried along) "
             "and under each reading of what the thesis leaves open or likely misprints, one at a time. "
             "✓ confirmed, ✗ contradicted, ? inconclusive (the same 95 % rule as above). A planner that "
             "does not depend on the map's orientation gives the same verdicts on all eight up to noise.", "",
             markdown_table(header, body), "", "The readings:", ""]
    lines += [f"- `{name}`: {text}." for name, text, _ in READINGS]
    lines += ["", f"{len(survivors)} of {len(body)} conclusions are confirmed in every column"
              + (": " + "; ".join(survivors) + "." if survivors else "."), "",
              "Data: `robustness.csv`.", ""]
    return lines
