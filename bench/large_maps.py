#!/usr/bin/env python3
"""The large-map options (issue 13) against the default preset, on the quality study's own cases.

The quality study (`run_benchmarks.py quality`, default preset) left its runs in
bench/results/quality/MAP.jsonl.gz. This reruns the same scenarios and seeds of the maps of
256 x 256 cells and more with the options added (`--param` text below), one thread, A* beside
them on each query, and prints per map and planner: the median and 90th-percentile gap to c*
before and after, the median CPU time as a multiple of A*'s on the same query, and the ants'
mean walk per iteration in multiples of c*.

    python3 bench/large_maps.py run      # writes bench/results/large_maps/MAP.jsonl.gz
    python3 bench/large_maps.py report   # the markdown table of bench/README.md
"""
from __future__ import annotations

import argparse
import gzip
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path
from typing import List

REPO = Path(__file__).resolve().parents[1]
BENCH = Path(os.environ.get("ACOGA_BENCH", REPO / "build" / "cpp" / "bench" / "acoga-bench"))
BEFORE = REPO / "bench" / "results" / "quality"
AFTER = REPO / "bench" / "results" / "large_maps"
MAPS = ("Berlin_0_256", "64room_005", "maze512-8-4", "random512-40-5")
OPTIONS = ("dead_end=share", "walk_limit=6", "taut=best", "taut_window=16", "q0=0.9", "ants=20", "iterations=30")
PLANNERS = ("aca", "aca-ga", "ga-aca", "ga")


def read(path: Path) -> List[dict]:
    with gzip.open(path, "rt") as f:
        return [json.loads(line) for line in f]


def task_run(_args) -> None:
    AFTER.mkdir(parents=True, exist_ok=True)
    for name in MAPS:
        before = read(BEFORE / f"{name}.jsonl.gz")
        indices = sorted({r["scenario_index"] for r in before})
        seeds = sorted({r["seed"] for r in before})
        mapfile = f"maps/benchmarks/movingai/{name}.map"
        records = []
        for index in indices:
            cmd = [str(BENCH), "--map", mapfile, "--scen", mapfile + ".scen", "--scenarios", f"{index}:{index + 1}",
                   "--algorithm", ",".join(PLANNERS + ("astar",)), "--runs", str(len(seeds)), "--seed", str(seeds[0]),
                   "--threads", "1", "--no-progress"]
            for o in OPTIONS:
                cmd += ["--param", o]
            print("  $", os.path.relpath(cmd[0], REPO), " ".join(cmd[1:]), flush=True)
            r = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True)
            if r.returncode != 0:
                sys.exit(f"acoga-bench failed: {r.stderr.strip()}")
            records += [json.loads(x) for x in r.stdout.splitlines()]
        with gzip.open(AFTER / f"{name}.jsonl.gz", "wt") as f:
            for rec in records:
                f.write(json.dumps(rec, separators=(",", ":")) + "\n")
        print(f"    {name}: {len(records)} runs")


def pct(xs: List[float], q: float) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(q * (len(xs) - 1) + 0.5))]


def task_report(_args) -> None:
    print("| map | planner | runs | median gap, default | median gap, options | 90th pct gap, default | "
          "90th pct gap, options | median CPU / A*, default | median CPU / A*, options | walk / c*, options |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name in MAPS:
        before, after = read(BEFORE / f"{name}.jsonl.gz"), read(AFTER / f"{name}.jsonl.gz")
        a_after = {r["scenario_line"]: r["cpu_seconds"] for r in after if r["algorithm"] == "astar"}
        for planner in PLANNERS:
            b = [r for r in before if r["algorithm"] == planner and r["gap"] is not None]
            a = [r for r in after if r["algorithm"] == planner and r["gap"] is not None]
            if not a:
                continue
            gb, ga = [100 * r["gap"] for r in b], [100 * r["gap"] for r in a]
            rb = [r["cpu_seconds"] / a_after[r["scenario_line"]] for r in b if r["scenario_line"] in a_after]
            ra = [r["cpu_seconds"] / a_after[r["scenario_line"]] for r in a]
            walks = [r["ant_steps"] / (r["ants"] * r["iterations"]) / r["optimal_length"] for r in a if r["ant_steps"]]
            cell = lambda xs, f: f.format(statistics.median(xs)) if xs else "n/a"
            print(f"| {name} | {planner} | {len(a)} | {cell(gb, '{:.1f} %')} | {cell(ga, '{:.2f} %')} | "
                  f"{pct(gb, 0.9):.1f} % | {pct(ga, 0.9):.2f} % | {cell(rb, '{:.0f}')} | {cell(ra, '{:.0f}')} | "
                  f"{cell(walks, '{:.1f}')} |")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("task", choices=("run", "report"))
    args = ap.parse_args()
    {"run": task_run, "report": task_report}[args.task](args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
