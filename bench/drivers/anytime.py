#!/usr/bin/env python3
"""The anytime view: a run's best path so far against its planner's CPU time, from the history
(whose rows carry the CPU spent so far). One figure per map family; the plain A*'s CPU (the
median of acoga-bench's `astar` over the same queries) as a vertical line. Every planner of the
registry at the default preset, rule only_when_no_obstacle, one thread; on each map of a family,
the scenarios at a quarter, half and three quarters of its buckets and its top bucket (one
each), seeds 0 and 1. Records in bench/results/anytime/<map>.jsonl.gz, figures beside them.

    python3 bench/run.py anytime run [--family NAME] [--seeds N]
    python3 bench/run.py anytime figure [--family NAME]
    python3 bench/run.py anytime summary [--family NAME]   # the table bench/docs_numbers.py writes
"""
from __future__ import annotations

import argparse
import statistics
from typing import Dict, List

from .common import MOVINGAI, REPO, RESULTS, bench, planners_in, read_jsonl_gz, scenarios, warn_if_dirty, write_jsonl_gz

OUT = RESULTS / "anytime"
FAMILIES: Dict[str, List[str]] = {"city_1024": ["Berlin_0_1024", "Boston_0_1024", "Paris_1_1024"],
                                   "city_256": ["Berlin_0_256", "Boston_0_256", "Paris_1_256"],
                                   "room": ["64room_005"], "maze": ["maze512-32-9", "maze512-8-4"],
                                   "random": ["random512-40-5"]}
RULE = "only_when_no_obstacle"


def quarter_buckets(scen: str) -> List[int]:
    """The buckets at a quarter, half and three quarters of the file's, and its top one."""
    have = sorted({s.bucket for s in scenarios(scen)})
    return sorted({have[round(f * (len(have) - 1))] for f in (0.25, 0.5, 0.75, 1.0)})


def run(family: str, seeds: int) -> None:
    warn_if_dirty()
    for name in FAMILIES[family]:
        mapfile, scen = f"{MOVINGAI}/{name}.map", f"{MOVINGAI}/{name}.map.scen"
        picked = ",".join(map(str, quarter_buckets(scen)))
        recs = bench("--map", mapfile, "--scen", scen, "--bucket", picked, "--per-bucket", "1", "--algorithm",
                     "all,astar", "--runs", str(seeds), "--threads", "1", "--diagonal", RULE, "--history")
        write_jsonl_gz(OUT / f"{name}.jsonl.gz", recs)
        print(f"wrote {(OUT / f'{name}.jsonl.gz').relative_to(REPO)}: {len(recs)} records", flush=True)
    figure(family)


def _records(family: str) -> List[dict]:
    return [r for name in FAMILIES[family] for r in read_jsonl_gz(OUT / f"{name}.jsonl.gz")]


def summary_table(family: str = "city_1024") -> List[str]:
    """Per planner, medians over the family's runs: the CPU by the end of the first history row
    with a path and of the row that found the final best (row 0: before the first row, whose
    end is then the CPU given), that row, the final gap and CPU."""
    recs = _records(family)
    astar = statistics.median(r["cpu_seconds"] for r in recs if r["algorithm"] == "astar")
    lines = ["| planner | runs | first path, CPU ms | final best found, CPU ms (max) | found at row | final gap | "
             "run's CPU ms |", "|---|---|---|---|---|---|---|"]
    for a in planners_in(recs):
        rs = [r for r in recs if r["algorithm"] == a and r["status"] == "solved"]
        cpu = [r["history"]["cpu_seconds"] for r in rs]
        first = [c[next(i for i, b in enumerate(r["history"]["best"]) if b is not None)] for r, c in zip(rs, cpu)]
        # found_iteration 0: the corridor's path, found before the first row ends (its CPU a bound)
        found = [c[max(r["found_iteration"], 1) - 1] for r, c in zip(rs, cpu)]
        lines.append(f"| {a} | {len(rs)} | {statistics.median(first) * 1e3:.0f} | {statistics.median(found) * 1e3:.0f} "
                     f"({max(found) * 1e3:.0f}) | {statistics.median(r['found_iteration'] for r in rs):g} | "
                     f"{statistics.median(r['gap'] for r in rs) * 100:.2f} % | "
                     f"{statistics.median(r['cpu_seconds'] for r in rs) * 1e3:.0f} |")
    lines.append(f"\nA* (acoga-bench's `astar`, the same queries): median {astar * 1e3:.1f} ms CPU.")
    return lines


def figure(family: str) -> None:
    from acoga.plots import plot_anytime

    recs = _records(family)
    by_planner = {a: [r for r in recs if r["algorithm"] == a and r["status"] == "solved"] for a in planners_in(recs)}
    astar = statistics.median(r["cpu_seconds"] for r in recs if r["algorithm"] == "astar")
    queries = len({(r["map"], r["scenario_index"]) for r in recs})
    out = OUT / f"{family}.png"
    plot_anytime(by_planner, out, title=f"{family}: {queries} queries, default preset, {RULE}",
                 astar_cpu_seconds=astar)
    print(f"wrote {out.relative_to(REPO)}")


def main(argv: List[str]) -> int:
    ap = argparse.ArgumentParser(prog="bench/run.py anytime", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="task", required=True)
    r = sub.add_parser("run", help="run the planners, write the records and the figure")
    r.add_argument("--family", default="city_1024", choices=FAMILIES)
    r.add_argument("--seeds", type=int, default=2)
    f = sub.add_parser("figure", help="draw the figure from the committed records")
    f.add_argument("--family", default="city_1024", choices=FAMILIES)
    t = sub.add_parser("summary", help="print the table of the committed records")
    t.add_argument("--family", default="city_1024", choices=FAMILIES)
    a = ap.parse_args(argv)
    if a.task == "run":
        run(a.family, a.seeds)
    elif a.task == "figure":
        figure(a.family)
    else:
        print("\n".join(summary_table(a.family)))
    return 0
