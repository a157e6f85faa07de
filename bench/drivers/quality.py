"""How the planners fare: the thesis's cases (both presets, 100 seeds) and a spread of each
Moving AI map's buckets (the default preset, then the thesis's). Raw results under
bench/results/thesis/ and bench/results/quality/<preset>/; the tables bench/docs_numbers.py
writes into the docs are this module's ``*_table(s)`` functions of them.

    python3 bench/run.py quality TASK... [--force] [--buckets N]    (``all``: every task)

Tasks:
  thesis    the thesis's cases (maps/thesis.toml), default and thesis presets, every planner, 100 seeds
  default   every planner on a spread of each map's buckets, default preset
  thesis-preset  the same with the thesis preset (beta = 0, ants dropped in dead ends)
"""

from __future__ import annotations

from typing import List, Optional, Sequence, Tuple

from .common import (RESULTS, bench, fmt, load, mean, med, movingai, optimal, planners_in, read_jsonl_gz, rel,
                     scenarios, thesis_cases, run_tasks, task_parser, write_jsonl_gz)
from .costs import LARGE, MOVINGAI

PRESETS = ("default", "thesis")


def task_thesis(_args) -> None:
    """The thesis's cases, both presets, every planner, 100 seeds (its studies' size)."""
    records = []
    for case in thesis_cases():
        for preset in PRESETS:
            recs = bench("--map", rel(case.map), "--start", case.start, "--goal", case.goal, "--diagonal",
                         case.diagonal, "--algorithm", "all", "--runs", "100", "--preset", preset, "--threads", "2")
            for r in recs:
                r["case_name"] = case.id
            records += recs
    write_jsonl_gz(RESULTS / "thesis" / "runs.jsonl.gz", records)


def spread(top: int, n: int) -> List[int]:
    """n buckets evenly spread over 0..top, both ends included."""
    return sorted({round(i * top / (n - 1)) for i in range(n)}) if n > 1 else [top]


def quality_plan(args) -> List[Tuple[str, str, List[int], int, int]]:
    """(map, scen, buckets, scenarios per bucket, runs) for each map."""
    plan = []
    for name, scen in MOVINGAI:
        top = max(s.bucket for s in scenarios(movingai(scen)))
        # Runs on the 512 x 512 maps take tens of seconds each (bench/README.md, scaling).
        per_bucket, runs = (2, 3) if name == "Berlin_0_256" else (1, 2) if name in LARGE else (3, 5)
        plan.append((name, scen, spread(top, args.buckets), per_bucket, runs))
    return plan


def quality(args, preset: str) -> None:
    for name, scen, buckets, per_bucket, runs in quality_plan(args):
        path = RESULTS / "quality" / preset / f"{name}.jsonl.gz"
        if path.exists() and not args.force:
            print(f"    {name}: kept {rel(path)} (--force reruns it)")
            continue
        if preset == "thesis":  # dropped ants make these runs short; one scenario a bucket, three seeds
            per_bucket, runs = 1, 3
        recs = bench("--map", movingai(name + ".map"), "--scen", movingai(scen), "--bucket",
                     ",".join(map(str, buckets)), "--per-bucket", per_bucket, "--algorithm", "all",
                     "--runs", runs, "--threads", "2", "--preset", preset)
        write_jsonl_gz(path, recs)
        print(f"    {name}: {len(recs)} runs, load {load():.1f}")


# ---------------------------------------------------------------------------------------------
# The tables of the results, as bench/docs_numbers.py writes them into the docs.
def by_case_and_preset(recs: List[dict]) -> List[Tuple[Tuple[str, str], List[dict]]]:
    """The thesis records by case ("map05 6->96") and preset, in the order they were run."""
    groups: dict = {}
    for r in recs:
        groups.setdefault((f"{r['map'].split('/')[-1][:-4]} {r['start']}->{r['goal']}", r["preset"]), []).append(r)
    return list(groups.items())


def thesis_table() -> List[str]:
    """Per case and preset, per planner: the share of runs at c* and the median CPU time a run."""
    recs = read_jsonl_gz(RESULTS / "thesis" / "runs.jsonl.gz")
    planners = planners_in(recs)
    out = ["| case | c* | preset | " + " | ".join(planners) + " |", "|---|---|---|" + "---|" * len(planners)]
    for (label, preset), rs in by_case_and_preset(recs):
        cells = []
        for a in planners:
            ra = [r for r in rs if r["algorithm"] == a]
            cells.append(f"{100 * sum(optimal(r) for r in ra) / len(ra):.0f}%, "
                         f"{med(r['cpu_seconds'] for r in ra) * 1e3:.2f} ms" if ra else "-")
        out.append(f"| {label} | {rs[0]['optimal_length']:.4f} | {preset} | " + " | ".join(cells) + " |")
    return out


def thesis_shares_table() -> List[str]:
    """Per case and preset, per planner: the share of runs at c* (what ``acoga reproduce`` reports
    as ``success_rate`` for the same seeds)."""
    recs = read_jsonl_gz(RESULTS / "thesis" / "runs.jsonl.gz")
    planners = planners_in(recs)
    out = ["| case | preset | " + " | ".join(a.upper() for a in planners) + " |", "|---|---|" + "---|" * len(planners)]
    for (label, preset), rs in by_case_and_preset(recs):
        shares = [[optimal(r) for r in rs if r["algorithm"] == a] for a in planners]
        out.append(f"| {label} | {preset} | " + " | ".join(f"{100 * sum(s) / len(s):.1f}%" if s else "-" for s in shares) + " |")
    return out


def quality_cell(ra: List[dict]) -> str:
    solved = [r for r in ra if r["status"] == "solved"]
    cell = f"{100 * sum(optimal(r) for r in ra) / max(1, len(ra)):.0f}% / {fmt(mean(r['gap'] for r in solved) * 100, '.1f')}%"
    if len(solved) < len(ra):
        cell += f" (found {100 * len(solved) / len(ra):.0f}%)"
    return cell


def ant_walk(rb: List[dict]) -> float:
    """Steps an ACA ant takes in an iteration (moves and backtracks), against the optimum."""
    return mean(r["ant_steps"] / (r["param_ants"] * r["iterations"]) / r["optimal_length"]
                for r in rb if r["algorithm"] == "aca" and r["iterations"] and r["optimal_length"] > 0)


def quality_table(name: str, recs: List[dict]) -> List[str]:
    planners = planners_in(recs)
    out = [f"**{name}** ({len(recs)} runs; {len({r['case'] for r in recs})} scenarios)", "",
           "| bucket | c* | " + " | ".join(planners) + " | ACA walk / c* |", "|---|---|" + "---|" * len(planners) + "---|"]
    for b in sorted({r["bucket"] for r in recs}):
        rb = [r for r in recs if r["bucket"] == b]
        cells = [quality_cell([r for r in rb if r["algorithm"] == a]) for a in planners]
        copt = sorted({round(r["optimal_length"], 1) for r in rb})
        out.append(f"| {b} | {copt[0]}" + (f"-{copt[-1]}" if len(copt) > 1 else "") + " | " + " | ".join(cells) +
                   f" | {fmt(ant_walk(rb), '.1f')} |")
    return out


def quality_tables(preset: str) -> List[str]:
    """A table a map of the preset's results, smallest map first."""
    out: List[str] = []
    for name, _ in MOVINGAI:
        path = RESULTS / "quality" / preset / f"{name}.jsonl.gz"
        if path.exists():
            out += ([""] if out else []) + quality_table(name, read_jsonl_gz(path))
    return out


TASKS = {"thesis": task_thesis, "default": lambda args: quality(args, "default"),
         "thesis-preset": lambda args: quality(args, "thesis")}


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = task_parser("quality", __doc__, TASKS)
    ap.add_argument("--buckets", type=int, default=6, help="buckets spread over each map (default 6)")
    ap.add_argument("--force", action="store_true", help="rerun maps that have results")
    return run_tasks(TASKS, ap.parse_args(argv))
