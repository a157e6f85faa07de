#!/usr/bin/env python3
"""Issue 24's corridor phase on the three 1,024 x 1,024 city maps: ACA with corridor = off
(today's default), colony and hpa (HPA* on the same abstraction: the exact-side yardstick), and
one ant for one iteration with and without the corridor, against A*.

Four scenarios a map (one from the bucket at a quarter, half and three quarters of the file's
buckets, and one from its top bucket), rule only_when_no_obstacle, the default preset plus each
setting's parameters, one thread. `run` writes bench/results/corridor/SEEDS/SETTING.jsonl.gz
(seeds 0-1 were the ones looked at while choosing the settings; 3-5 were not), `table` prints
the table bench/README.md and docs/benchmarks.md show.

    python3 bench/run.py corridor run [--seed 0 --runs 2] [--settings "NAME;NAME..."]
    python3 bench/run.py corridor table [--seed 0 --runs 2]   # bench/docs_numbers.py's `corridor seeds0-1`
    python3 bench/run.py corridor build    # the abstraction's build time and size on each map

The CPU ratio is the run's cpu_seconds over acoga-bench's `astar` pseudo-planner's on the same
query (A* with the library's move table), a median over runs.
"""
from __future__ import annotations

import argparse
import statistics
from typing import Dict, List, Optional

from .common import RESULTS as ALL_RESULTS
from .common import BENCH as BENCH_PATH
from .common import bench, fmt, med, movingai, percentile, read_jsonl_gz, scenarios, write_jsonl_gz

RESULTS = ALL_RESULTS / "corridor"
MAPS = ("Berlin_0_1024", "Boston_0_1024", "Paris_1_1024")
RULE = "only_when_no_obstacle"
ONE_ANT = ("ants=1", "iterations=1", "stall=0")
# Every setting says its corridor in full, as the results were run before the corridor and its
# band (corridor_band) were the default.
NO_BAND = ("corridor_band=0",)
# name -> (planner, parameters over the default preset)
SETTINGS: Dict[str, tuple] = {
    "off": ("aca", ("corridor=off",)),
    "colony": ("aca", ("corridor=colony",) + NO_BAND),
    "colony, pheromone handoff": ("aca", ("corridor=colony", "corridor_handoff=pheromone") + NO_BAND),
    "colony, corridor_eta=goal": ("aca", ("corridor=colony", "corridor_eta=goal") + NO_BAND),
    "colony, grid colony 1 iteration": ("aca", ("corridor=colony", "iterations=1") + NO_BAND),
    "hpa (exact side)": ("aca", ("corridor=hpa",) + NO_BAND),
    "one ant, off": ("aca", ONE_ANT + ("corridor=off",)),
    "one ant, colony": ("aca", ONE_ANT + ("corridor=colony", "corridor_iterations=1") + NO_BAND),
    "one ant, hpa (exact side)": ("aca", ONE_ANT + ("corridor=hpa",) + NO_BAND),
    "aca-ga, colony": ("aca-ga", ("corridor=colony",) + NO_BAND),
}


def picked_buckets(mapname: str) -> List[int]:
    have = sorted({s.bucket for s in scenarios(movingai(mapname + ".map.scen"))})
    return [have[round(q * (len(have) - 1))] for q in (0.25, 0.5, 0.75)] + [have[-1]]


def folder(seed: int, runs: int):
    return RESULTS / f"seeds{seed}-{seed + runs - 1}"


def slug(name: str) -> str:
    return "".join(ch if ch.isalnum() else "_" for ch in name)


def task_run(args) -> None:
    names = args.settings.split(";") if args.settings else list(SETTINGS)
    for name in names:
        planner, params = SETTINGS[name]
        records = []
        for m in MAPS:
            mapfile = movingai(m + ".map")
            sel = ["--scen", mapfile + ".scen", "--bucket", ",".join(map(str, picked_buckets(m))), "--per-bucket", "1"]
            extra = [a for p in params for a in ("--param", p)]
            for r in bench("--map", mapfile, *sel, "--algorithm", f"{planner},astar", "--runs", str(args.runs),
                           "--seed", str(args.seed), "--threads", "1", "--diagonal", RULE, *extra):
                r["setting"] = name
                records.append(r)
        write_jsonl_gz(folder(args.seed, args.runs) / f"{slug(name)}.jsonl.gz", records)


def query_key(r: dict):
    return (r["map"], r.get("scenario", r.get("case")), r["start"], r["goal"])


def row(name: str, records: List[dict]) -> str:
    astar = {query_key(r): r["cpu_seconds"] for r in records if r["algorithm"] == "astar"}
    runs = [r for r in records if r["algorithm"] != "astar"]
    gaps = sorted(100 * r["gap"] for r in runs)
    p90 = percentile(gaps, 0.9)
    within = lambda t: 100 * sum(g <= t for g in gaps) / len(gaps)  # noqa: E731
    ratio = med(r["cpu_seconds"] / astar[query_key(r)] for r in runs)
    lengths: Dict[tuple, set] = {}
    for r in runs:
        lengths.setdefault(query_key(r), set()).add(round(r["length"], 6))
    distinct = statistics.fmean(len(v) for v in lengths.values())
    return (f"| {name} | {len(runs)} | {fmt(med(gaps), '.2f')} % | {p90:.2f} % | {within(1):.0f} % | {within(3):.0f} % | "
            f"{fmt(ratio, '.2f')} | {fmt(med(r['found_iteration'] for r in runs), '.0f')} | "
            f"{100 * sum(r['found_iteration'] > 0 for r in runs) / len(runs):.0f} % | {distinct:.2f} |")


def table(name: str) -> List[str]:
    """The table of one folder of results (seeds0-1, seeds3-5): a row a setting run."""
    lines = ["| setting | runs | median gap | 90th pct gap | within 1 % | within 3 % | CPU / A* (median) | "
             "found_iteration (median) | found by the grid colony | distinct lengths a query (mean) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for setting in SETTINGS:
        path = RESULTS / name / f"{slug(setting)}.jsonl.gz"
        if path.exists():
            lines.append(row(setting, read_jsonl_gz(path)))
    return lines


def task_table(args) -> None:
    print(f"Seeds {args.seed}-{args.seed + args.runs - 1}, 3 maps x 4 scenarios:\n")
    print("\n".join(table(folder(args.seed, args.runs).name)))


BUILD = RESULTS / "build.json"


def task_build(args) -> None:
    """The abstraction's build, billed to the first query that needs it: the first run's CPU
    against the later runs' (one ant, one iteration, corridor = hpa), and acoga-bench's peak
    resident memory with the abstraction and without (corridor = off); into BUILD."""
    import json  # noqa: PLC0415
    import re  # noqa: PLC0415
    from .common import run, write_json  # noqa: PLC0415
    rows = []
    for m in MAPS:
        mapfile = movingai(m + ".map")
        row = {"map": m}
        for mode in ("hpa", "off"):
            r = run([BENCH_PATH, "--map", mapfile, "--scen", mapfile + ".scen", "--bucket", str(picked_buckets(m)[0]),
                     "--per-bucket", "1", "--algorithm", "aca", "--runs", "4", "--threads", "1", "--diagonal", RULE,
                     "--no-reference", "--no-progress", *[a for p in ONE_ANT + (f"corridor={mode}",) for a in ("--param", p)]])
            row[f"peak_rss_mb_{mode}"] = float(re.search(r"peak resident memory ([0-9.]+) MB", r.stderr).group(1))
            row[f"cpu_seconds_{mode}"] = [json.loads(line)["cpu_seconds"] for line in r.stdout.splitlines()]
        rows.append(row)
    write_json(BUILD, rows)
    print("\n".join(build_table()))


def build_table() -> List[str]:
    import json  # noqa: PLC0415
    lines = ["| map | first run CPU s, hpa | later runs, median | first run CPU s, off | peak RSS MB, hpa | peak RSS MB, off |",
             "|---|---|---|---|---|---|"]
    for r in json.loads(BUILD.read_text()):
        hpa, off = r["cpu_seconds_hpa"], r["cpu_seconds_off"]
        lines.append(f"| {r['map']} | {hpa[0]:.3f} | {statistics.median(hpa[1:]):.3f} | {off[0]:.3f} | "
                     f"{r['peak_rss_mb_hpa']:.1f} | {r['peak_rss_mb_off']:.1f} |")
    return lines


def main(argv: Optional[List[str]] = None) -> None:
    ap = argparse.ArgumentParser(prog="bench/run.py corridor", description=__doc__.split("\n\n")[0])
    ap.add_argument("task", choices=("run", "table", "build"))
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--runs", type=int, default=2)
    ap.add_argument("--settings", default="")
    args = ap.parse_args(argv)
    {"run": task_run, "table": task_table, "build": task_build}[args.task](args)
