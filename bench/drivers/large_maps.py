#!/usr/bin/env python3
"""The planners on every benchmark map of the repository, by issue 13's protocol, one thread.

Moving AI: for each map of maps/benchmarks/movingai/ up to 20 evenly spaced buckets of its
scenario file, 2 scenarios each, 3 seeds (0, 1, 2), every planner and A* on each query
(`movingai`). ROS map_server maps of maps/benchmarks/ros/ larger than 64 x 64 cells, as a
robot plans on them: 20 long random queries a map (c* in the top quarter of 200 random pairs of
free cells, drawn with a fixed seed; `ros-queries` writes them to bench/results/large_maps/ros_queries.json,
committed), 3 seeds a query (`ros`). Rule only_when_no_obstacle, the default preset (PARAMS
adds to it), every planner of acoga.ALGORITHMS (or --planners), results in
bench/results/large_maps/. `summary`, `report` and `buckets` print the tables that
bench/docs_numbers.py writes into the docs; `figure` draws the gap against c* per planner and map.

    python3 bench/run.py large_maps movingai [--maps NAME,...]
    python3 bench/run.py large_maps ros-queries
    python3 bench/run.py large_maps ros
    python3 bench/run.py large_maps summary     # per planner, the maps of 256 x 256 and more
    python3 bench/run.py large_maps targets     # issue 24's quality targets, 1,024² and 256² and more
    python3 bench/run.py large_maps walks       # the colonies' construction walks over c*, and those cut
    python3 bench/run.py large_maps report      # per map and planner
    python3 bench/run.py large_maps buckets     # per planner: buckets meeting the targets
    python3 bench/run.py large_maps figure      # bench/results/large_maps/gap_vs_cstar.png
    python3 bench/run.py large_maps ablation    # the defaults before issue 13, then each change added [--last N]
    python3 bench/run.py large_maps probe       # settings tried on random512-40-5's long buckets
    python3 bench/run.py large_maps probe-relay # relay's settings there, one at a time

A named option is measured apart, in its own folder: `--param NAME=VALUE` (repeatable) on every
task writes and reads bench/results/large_maps/NAME=VALUE[,NAME=VALUE...]/ instead, e.g.
`python3 bench/run.py large_maps movingai --param pheromone=mmas`, then `summary --param pheromone=mmas`;
`--preset NAME` likewise (folder preset=NAME[,NAME=VALUE...]). A slower setting may be run on a
subset of the protocol that the default's records hold too (`--buckets`, `--per-bucket`,
`--seeds`, `--queries`): `beside` then compares it with the default's records of the same runs.

    python3 bench/run.py large_maps movingai --preset plain --maps ... --buckets 5 --per-bucket 1 --seeds 2
    python3 bench/run.py large_maps beside --preset plain   # per planner, both presets, the same runs

Held out (`--held-out`, results in bench/results/large_maps/held_out/): the protocol on what its
defaults were not tuned on: seeds 3, 4, 5 and, in each bucket, the PER_BUCKET scenarios after those
the protocol plans (the ROS maps: their 20 queries, seeds 3 to 5).

    python3 bench/run.py large_maps movingai --held-out && python3 bench/run.py large_maps ros --held-out
    python3 bench/run.py large_maps summary --held-out
"""
from __future__ import annotations

import argparse
import json
import math
import os
import statistics
from pathlib import Path
from typing import Dict, List, Optional, Sequence

from .common import REPO, bench as run_bench, map_size, percentile, planners_in, read_jsonl_gz as read, scenarios
from .common import write_jsonl_gz as write
from .common import RESULTS as ALL_RESULTS

RESULTS = ALL_RESULTS / "large_maps"
ROS_MAPS = {"turtlebot3": "maps/benchmarks/ros/turtlebot3_navigation2/map.yaml",
            "map_circular": "maps/benchmarks/ros/nav2_system_tests/map_circular.yaml",
            "willow-full": "maps/benchmarks/ros/navigation_stage_willow/willow-full.pgm",
            "lse_arena": "maps/benchmarks/ros/roomba_stage/lse_arena.yaml"}
ROS_QUERIES = RESULTS / "ros_queries.json"
ROS_MOVINGAI = REPO / "build" / "large_maps"  # the ROS maps as Moving AI text, for acoga-bench
RULE = "only_when_no_obstacle"
PARAMS: tuple = ()  # --param NAME=VALUE over the preset (main sets it, and RESULTS with it)
PRESET = "default"  # --preset (main sets it, and RESULTS with it)
PLANNERS: tuple = ()  # every planner (acoga.ALGORITHMS) unless --planners; main sets it
# The protocol's size (main sets it from --buckets, --per-bucket, --seeds, --queries): each
# smaller value picks a subset of the full protocol's runs.
BUCKETS, PER_BUCKET, SEEDS, QUERIES = 20, 2, 3, 20
FIRST_SEED, SKIP_PER_BUCKET = 0, 0  # --held-out: 3, PER_BUCKET (main sets them)


def bench(mapfile: str, selection: List[str], runs: int, planners: Optional[Sequence[str]] = None,
          params: Optional[Sequence[str]] = None, echo: bool = True) -> List[dict]:
    """The records of acoga-bench's runs of the planners (PLANNERS unless given) and A* on the
    selected queries, one thread, with params (PARAMS unless given) over PRESET."""
    args = ["--map", mapfile, *selection, "--algorithm", ",".join((*(planners or PLANNERS), "astar")),
            "--runs", str(runs), "--seed", str(FIRST_SEED), "--threads", "1", "--diagonal", RULE, "--preset", PRESET]
    for o in PARAMS if params is None else params:
        args += ["--param", o]
    return run_bench(*args, echo=echo)


def spread(have: List[int], n: int) -> List[int]:
    """Up to n evenly spaced items of the sorted list, both ends included."""
    if len(have) <= n:
        return have
    return sorted({have[round(i * (len(have) - 1) / (n - 1))] for i in range(n)}) if n > 1 else have[:1]


def buckets(scen: Path) -> List[int]:
    """Up to 20 evenly spaced buckets of the file, both ends included; with BUCKETS < 20, that
    many evenly spaced of those 20."""
    return spread(spread(sorted({s.bucket for s in scenarios(os.path.relpath(scen, REPO))}), 20), BUCKETS)


# One long query a map of 256 x 256 and more (map, bucket), and the settings from the defaults
# before issue 13 to today's, one change at a time.
ABLATION_QUERIES = [("Berlin_0_256", 60), ("Boston_0_256", 90), ("Paris_1_256", 90), ("64room_005", 150),
                    ("maze512-32-9", 400), ("maze512-8-4", 800), ("random512-40-5", 300)]
BEFORE_13 = ("ants=40", "q0=0.5", "dead_end=backtrack", "walk_limit=0", "taut=off", "taut_window=0", "stall=0",
             "ga_init=walk", "relay=0")
ABLATION = [("defaults before issue 13", BEFORE_13),
            ("+ dead_end=share", BEFORE_13[:2] + BEFORE_13[3:]),
            ("+ walk_limit=6, q0=0.9", BEFORE_13[:1] + BEFORE_13[4:]),
            ("+ taut=best, taut_window=16", BEFORE_13[:1] + BEFORE_13[6:]),
            ("+ ants=20, stall=10", ("relay=0",)),
            ("+ relay=256: today's defaults", ())]


def task_ablation(args) -> None:
    print("| setting | map, bucket | c* | median gap | median CPU ms | A* ms | walk / c* an iteration |")
    print("|---|---|---|---|---|---|---|")
    for label, params in ABLATION[-args.last:] if args.last else ABLATION:
        for name, bucket in ABLATION_QUERIES:
            mapfile = f"maps/benchmarks/movingai/{name}.map"
            recs = bench(mapfile, ["--scen", mapfile + ".scen", "--bucket", str(bucket), "--per-bucket", "1"], 2,
                         ["aca-ga"], params, echo=False)
            runs = [x for x in recs if x["algorithm"] == "aca-ga"]
            astar = statistics.median(x["cpu_seconds"] for x in recs if x["algorithm"] == "astar")
            walked = statistics.median(walk(x) for x in runs)
            print(f"| {label} | {name}, {bucket} | {runs[0]['optimal_length']:.0f} | "
                  f"{statistics.median(100 * x['gap'] for x in runs):.2f} % | "
                  f"{statistics.median(x['cpu_seconds'] for x in runs) * 1e3:.0f} | {astar * 1e3:.1f} | {walked:.1f} |", flush=True)


# Settings tried on random512-40-5's long buckets, where the defaults miss (bench/README.md).
PROBE_BUCKETS = "110,220,330,440,523"
# What was tried before relay, so each without it (relay=0).
PROBE = [tuple(("relay=0",) + s) for s in (
    (), ("stall=0", "iterations=100"), ("q0=0.5",), ("q0=0.7", "stall=30"), ("beta=2",), ("beta=10",),
    ("ants=40",), ("walk_limit=0",), ("dead_end=backtrack",), ("pheromone=mmas",),
    ("pheromone=mmas", "stall=30"), ("pheromone=mmas", "q0=0.7"), ("pheromone=mmas", "ants=40"))]
# Relay's settings, one at a time from the defaults.
PROBE_RELAY = [("relay=0",), (), ("relay_passes=1",), ("relay_passes=3",), ("relay=128",), ("relay=512",),
               ("relay_ants=20",), ("relay_stall=10",), ("relay_ants=20", "relay_stall=10")]


def task_probe(_args, settings=PROBE) -> None:
    """ACA on random512-40-5, buckets PROBE_BUCKETS x 2 scenarios x 2 seeds, for each PROBE setting."""
    mapfile = "maps/benchmarks/movingai/random512-40-5.map"
    print("| setting | runs | median gap | within 3 % | median CPU / A* | walk / c* an iteration | iterations, median |")
    print("|---|---|---|---|---|---|---|")
    for setting in settings:
        recs = bench(mapfile, ["--scen", mapfile + ".scen", "--bucket", PROBE_BUCKETS, "--per-bucket", "2"], 2,
                     ["aca"], setting, echo=False)
        rs = [x for x in recs if x["algorithm"] == "aca"]
        gaps = [gap_pct(x) for x in rs]
        walks = [walk(x) for x in rs]
        print(f"| {', '.join(setting) or 'the defaults'} | {len(rs)} | {statistics.median(gaps):.2f} % | "
              f"{100 * sum(g <= 3 for g in gaps) / len(gaps):.0f} % | {statistics.median(ratios(recs, 'aca')):.1f} | "
              f"{statistics.median(walks):.1f} | {statistics.median(x['iterations'] for x in rs):.0f} |", flush=True)


def task_movingai(args) -> None:
    for mapfile in sorted((REPO / "maps" / "benchmarks" / "movingai").glob("*.map")):
        name = mapfile.stem
        if args.maps and name not in args.maps.split(","):
            continue
        scen = next(p for p in (Path(str(mapfile) + ".scen"), *mapfile.parent.glob(name + "*.scen")) if p.exists())
        selection = ["--scen", os.path.relpath(scen, REPO), "--bucket", ",".join(map(str, buckets(scen))),
                     "--per-bucket", str(PER_BUCKET), "--skip-per-bucket", str(SKIP_PER_BUCKET)]
        records = bench(os.path.relpath(mapfile, REPO), selection, SEEDS)
        write(RESULTS / f"{name}.jsonl.gz", records)
        print(f"    {name}: {len(records)} runs")


def ros_grid(name: str):
    import acoga  # the installed package, for the ROS loader and A*
    return acoga, acoga.load_map(str(REPO / ROS_MAPS[name])).grid


def task_ros_queries(_args) -> None:
    import numpy as np
    out = {}
    for name in ROS_MAPS:
        acoga, grid = ros_grid(name)
        if grid.width * grid.height <= 64 * 64:
            continue
        rng = np.random.default_rng(20261215)
        free = np.flatnonzero(grid.to_array()[::-1].ravel() == 0) + 1  # serials: row 0 is the bottom
        pairs = []
        while len(pairs) < 200:
            s, g = (int(x) for x in rng.choice(free, 2, replace=False))
            length, _ = acoga.shortest_path(grid, s, g, RULE)
            if length != float("inf"):
                pairs.append((length, s, g))
        pairs.sort()
        top = pairs[150:]  # the top quarter by c*
        chosen = sorted(int(i) for i in rng.choice(len(top), 20, replace=False))
        out[name] = [{"start": top[i][1], "goal": top[i][2], "optimal_length": top[i][0]} for i in chosen]
        print(f"    {name}: c* of the 20 from {min(q['optimal_length'] for q in out[name]):.1f} "
              f"to {max(q['optimal_length'] for q in out[name]):.1f}")
    ROS_QUERIES.write_text(json.dumps({"rule": RULE, "seed": 20261215, "maps": ROS_MAPS, "queries": out}, indent=1) + "\n")


def task_ros(_args) -> None:
    spec = json.loads(ROS_QUERIES.read_text())
    ROS_MOVINGAI.mkdir(parents=True, exist_ok=True)
    for name, queries in spec["queries"].items():
        _, grid = ros_grid(name)
        mapfile = ROS_MOVINGAI / f"{name}.map"
        mapfile.write_text(grid.to_movingai())
        records = []
        for q in queries[:QUERIES]:
            records += bench(os.path.relpath(mapfile, REPO), ["--start", str(q["start"]), "--goal", str(q["goal"])], SEEDS)
        write(RESULTS / f"ros-{name}.jsonl.gz", records)
        print(f"    {name}: {len(records)} runs")


def runs_by_map(results: Optional[Path] = None) -> Dict[str, List[dict]]:
    return {p.name[:-len(".jsonl.gz")]: read(p) for p in sorted((results or RESULTS).glob("*.jsonl.gz"))}


def ratios(recs: List[dict], planner: str) -> List[float]:
    astar = {(r["case"], r["seed"]): r["cpu_seconds"] for r in recs if r["algorithm"] == "astar"}
    return [r["cpu_seconds"] / astar[(r["case"], r["seed"])] for r in recs
            if r["algorithm"] == planner and astar.get((r["case"], r["seed"]), 0) > 0]


def gaps_by_bucket(recs: List[dict]) -> Dict[int, List[float]]:
    """The runs' gaps (%) by the bucket of their scenario; a ROS map's queries have none and are
    one bucket."""
    out: Dict[int, List[float]] = {}
    for r in recs:
        out.setdefault(r["bucket"] if r.get("bucket") is not None else 0, []).append(gap_pct(r))
    return out


def planners_of(runs: Dict[str, List[dict]]) -> List[str]:
    """The planners these records hold: a row each, whatever planners the protocol ran."""
    return planners_in(r for recs in runs.values() for r in recs)


def walk(r: dict) -> float:
    """Ant steps (moves and backtracks) per ant and iteration, over c*."""
    return r["ant_steps"] / (r["ants"] * r["iterations"]) / r["optimal_length"]


def buckets_table(runs: Dict[str, List[dict]]) -> List[str]:
    """Per planner, over the maps of 256 x 256 cells and more: buckets (a ROS map's queries one
    bucket), those whose median gap is at most 1 %, and those with at least 90 % of runs within 3 %."""
    out = ["| planner | buckets | median gap at most 1 % | at least 90 % within 3 % |", "|---|---|---|---|"]
    for planner in planners_of(runs):
        n = median_ok = share_ok = 0
        for recs in runs.values():
            if cells_of(recs) < 256 * 256:
                continue
            for gaps in gaps_by_bucket([r for r in recs if r["algorithm"] == planner and reachable(r)]).values():
                n += 1
                median_ok += statistics.median(gaps) <= 1
                share_ok += sum(g <= 3 for g in gaps) >= 0.9 * len(gaps)
        out.append(f"| {planner} | {n} | {median_ok} | {share_ok} |")
    return out


def report_table(runs: Dict[str, List[dict]]) -> List[str]:
    """Per map and planner (a bucket's median over its scenarios and seeds; ROS maps: all their
    queries as one bucket)."""
    out = ["| map | cells | planner | runs | median gap | within 3 % | worst bucket's median gap | "
           "median CPU / A* | slowest run, s | walk / c* an iteration |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for name, recs in runs.items():
        for planner in planners_in(recs):
            rs = [r for r in recs if r["algorithm"] == planner and reachable(r)]
            if not rs:
                continue
            gaps = [gap_pct(r) for r in rs]
            worst = max(statistics.median(v) for v in gaps_by_bucket(rs).values())
            walks = [walk(r) for r in rs if r["ant_steps"] and r["optimal_length"]]  # c* 0: no walk to compare
            out.append(f"| {name} | {size_of(recs)} | {planner} | {len(rs)} | {statistics.median(gaps):.2f} % | "
                       f"{100 * sum(g <= 3 for g in gaps) / len(gaps):.0f} % | {worst:.2f} % | "
                       f"{statistics.median(ratios(recs, planner)):.1f} | {max(r['cpu_seconds'] for r in rs):.2f} | "
                       f"{statistics.median(walks) if walks else float('nan'):.1f} |")
    return out


def reachable(r: dict) -> bool:
    return r["optimal_length"] is not None and math.isfinite(r["optimal_length"])


def gap_pct(r: dict) -> float:
    """The gap in percent; a start that is the goal (c* 0) has none to miss; no path: infinite."""
    if r["optimal_length"] == 0 and r["status"] == "solved":
        return 0.0
    return 100 * r["gap"] if r["gap"] is not None else math.inf


SUMMARY_COLUMNS = ("runs | median gap | within 1 % | within 3 % | median CPU / A* | CPU / A*, 90th pct | "
                   "slowest run, s | walk / c* an iteration, median")


def big_maps(runs: Dict[str, List[dict]]) -> Dict[str, List[dict]]:
    return {name: recs for name, recs in runs.items() if cells_of(recs) >= 256 * 256}


def summary_cells(big: Dict[str, List[dict]], planner: str) -> str:
    """SUMMARY_COLUMNS' cells of one planner's runs on these maps."""
    rs = [r for recs in big.values() for r in recs if r["algorithm"] == planner and reachable(r)]
    gaps = sorted(gap_pct(r) for r in rs)
    rat = sorted(x for recs in big.values() for x in ratios(recs, planner))
    walks = [walk(r) for r in rs if r["ant_steps"] and r["optimal_length"]]
    walked = f"{statistics.median(walks):.1f}" if walks else "–"  # a GA from random walks walks no ants
    return (f"{len(rs)} | {statistics.median(gaps):.2f} % | {100 * sum(g <= 1 for g in gaps) / len(gaps):.0f} % | "
            f"{100 * sum(g <= 3 for g in gaps) / len(gaps):.0f} % | {statistics.median(rat):.1f} | "
            f"{percentile(rat, 0.9):.1f} | {max(r['cpu_seconds'] for r in rs):.2f} | {walked}")


def summary_table(runs: Dict[str, List[dict]]) -> List[str]:
    """Per planner, over every query on the maps of 256 x 256 cells and more: the issue's targets."""
    out = [f"| planner | {SUMMARY_COLUMNS} |", "|---|" + "---|" * 8]
    big = big_maps(runs)
    out += [f"| {planner} | {summary_cells(big, planner)} |" for planner in planners_of(big)]
    return out + ["", f"Maps: {', '.join(big)}."]


def targets_table(runs: Dict[str, List[dict]]) -> List[str]:
    """Issue 24's quality targets per planner, on the 1,024² maps and on every map of 256² and
    more: median gap (target 0.5 %), shares within 1 % (90 %) and 3 % (98 %), the 90th
    percentile, and the queries whose median over their seeds is above 5 % (none)."""
    big = big_maps(runs)
    out = ["| maps | planner | runs | median gap | within 1 % | within 3 % | 90th pct gap | queries over 5 % (largest median) |",
           "|---|---|---|---|---|---|---|---|"]
    for label, names in (("1,024²", [m for m in big if cells_of(big[m]) >= 1024 * 1024]), ("256² and more", list(big))):
        for planner in planners_of(big):
            rs = [r for m in names for r in big[m] if r["algorithm"] == planner and reachable(r)]
            gaps = sorted(gap_pct(r) for r in rs)
            queries: Dict[tuple, List[float]] = {}
            for r in rs:
                queries.setdefault((r["map"], r["start"], r["goal"]), []).append(gap_pct(r))
            medians = [statistics.median(v) for v in queries.values()]
            out.append(f"| {label} | {planner} | {len(rs)} | {statistics.median(gaps):.2f} % | "
                       f"{100 * sum(g <= 1 for g in gaps) / len(gaps):.1f} % | {100 * sum(g <= 3 for g in gaps) / len(gaps):.1f} % | "
                       f"{percentile(gaps, 0.9):.2f} % | "
                       f"{sum(m > 5 for m in medians)} of {len(medians)} ({max(medians):.2f} %) |")
    return out


def walks_table(runs: Dict[str, List[dict]]) -> List[str]:
    """Issue 24's walk target per planner with a grid colony, on the 1,024² maps and on every map
    of 256² and more: the construction walk (the record's walk_steps / walks: the run's own
    colony, relay legs and the corridor's abstract walks apart) over c*, median and 90th
    percentile over runs (target: median at most 3); the share of those walks the walk_limit cut,
    over all of them; and the share of the run's ant steps the construction took (the rest is the
    relay's legs and the corridor's abstract colony)."""
    big = big_maps(runs)
    out = ["| maps | planner | runs | construction walk / c*, median | 90th pct | walks cut by walk_limit | "
           "ant steps in the construction |", "|---|---|---|---|---|---|---|"]
    for label, names in (("1,024²", [m for m in big if cells_of(big[m]) >= 1024 * 1024]), ("256² and more", list(big))):
        for planner in planners_of(big):
            rs = [r for m in names for r in big[m] if r["algorithm"] == planner and reachable(r)
                  and r["walks"] and r["optimal_length"]]
            if not rs:
                continue  # no grid colony (the GA, SA, A*)
            walked = sorted(r["walk_steps"] / r["walks"] / r["optimal_length"] for r in rs)
            cut = sum(r["walks_cut"] for r in rs) / sum(r["walks"] for r in rs)
            construction = sum(r["walk_steps"] for r in rs) / sum(r["ant_steps"] for r in rs)
            out.append(f"| {label} | {planner} | {len(rs)} | {statistics.median(walked):.2f} | "
                       f"{percentile(walked, 0.9):.2f} | {100 * cut:.1f} % | {100 * construction:.0f} % |")
    return out


def run_key(r: dict) -> tuple:
    return r["map"], r["start"], r["goal"], r["seed"]


def beside_table(setting: Dict[str, List[dict]], default: Dict[str, List[dict]], name: str) -> List[str]:
    """Per planner, a setting's runs on the maps of 256 x 256 and more beside the default's runs
    of the same queries and seeds (the setting's protocol a subset of the default's)."""
    big = big_maps(setting)
    keys = {run_key(r) for recs in big.values() for r in recs}
    same = {m: [r for r in default[m] if run_key(r) in keys] for m in big}
    missing = len(keys - {run_key(r) for recs in same.values() for r in recs})
    if missing:
        raise SystemExit(f"{missing} of the {name} runs' queries are not among the default's records")
    out = [f"| planner | preset | {SUMMARY_COLUMNS} |", "|---|---|" + "---|" * 8]
    for planner in planners_of(big):
        out += [f"| {planner} | {label} | {summary_cells(recs, planner)} |"
                for label, recs in (("default", same), (name.removeprefix("preset="), big))]
    return out + ["", f"Maps: {', '.join(big)}."]


def source_size(recs: List[dict]) -> tuple:
    """(width, height) of the records' map; a ROS map's from its map_server file, since the
    Moving AI text acoga-bench read is built from it under build/, not committed."""
    mapfile = Path(recs[0]["map"])
    if mapfile.parent == ROS_MOVINGAI.relative_to(REPO):
        return map_size(ROS_MAPS[mapfile.stem])
    return map_size(recs[0]["map"])


def cells_of(recs: List[dict]) -> int:
    w, h = source_size(recs)
    return w * h


def size_of(recs: List[dict]) -> str:
    return "{} x {}".format(*source_size(recs))


def task_figure(_args) -> None:
    """Gap against c*, a panel a planner."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    data = runs_by_map()
    planners = planners_of(data)
    names = sorted(data)
    fig, axes = plt.subplots(1, len(planners), figsize=(4.2 * len(planners), 4.2), sharey=True, squeeze=False)
    for ax, planner in zip(axes[0], planners):
        for name, recs in data.items():
            i = names.index(name)
            pts = [(r["optimal_length"], gap_pct(r)) for r in recs
                   if r["algorithm"] == planner and reachable(r) and r["optimal_length"] > 0 and r["gap"] is not None]
            if pts:
                ax.scatter(*zip(*pts), s=7, alpha=0.6, label=name, color=plt.cm.tab20(i % 20),
                           marker="os^D"[i // 20 % 4])
        ax.set_xscale("log")
        ax.set_yscale("symlog", linthresh=1)
        ax.axhline(1, color="grey", lw=0.6, ls="--")
        ax.axhline(3, color="grey", lw=0.6, ls=":")
        ax.set_title(planner)
        ax.set_xlabel("c* (cells)")
    axes[0][0].set_ylabel("gap to c* (%)")
    axes[0][-1].legend(fontsize=6, markerscale=2, loc="upper left", bbox_to_anchor=(1.02, 1))
    fig.tight_layout()
    out = RESULTS / "gap_vs_cstar.png"
    fig.savefig(out, dpi=110)
    print(f"    wrote {os.path.relpath(out, REPO)}")


def printer(table):
    return lambda _args: print("\n".join(table(runs_by_map())))


def task_beside(_args) -> None:
    print("\n".join(beside_table(runs_by_map(), runs_by_map(ALL_RESULTS / "large_maps"), RESULTS.name)))


def main(argv: Optional[Sequence[str]] = None) -> int:
    global PARAMS, PRESET, RESULTS, PLANNERS, BUCKETS, PER_BUCKET, SEEDS, QUERIES, FIRST_SEED, SKIP_PER_BUCKET
    import acoga  # noqa: PLC0415  (every planner the core has)
    ap = argparse.ArgumentParser(prog="bench/run.py large_maps", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("task", choices=("movingai", "ros-queries", "ros", "report", "summary", "figure", "ablation", "probe",
                                       "probe-relay", "buckets", "beside", "targets", "walks"))
    ap.add_argument("--maps", default="", help="movingai: only these maps (comma-separated names)")
    ap.add_argument("--last", type=int, default=0, metavar="N", help="ablation: only its last N settings")
    ap.add_argument("--planners", default=",".join(acoga.ALGORITHMS), help="only these planners (comma-separated)")
    ap.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                    help="over the preset, for every run; results in bench/results/large_maps/NAME=VALUE,.../")
    ap.add_argument("--preset", default="default", choices=acoga.PRESETS,
                    help="the runs' preset; another than default puts the results in .../preset=NAME[,...]/")
    ap.add_argument("--buckets", type=int, default=BUCKETS, help="movingai: at most N evenly spaced of the 20 buckets")
    ap.add_argument("--per-bucket", type=int, default=PER_BUCKET, help="movingai: scenarios a bucket (default 2)")
    ap.add_argument("--seeds", type=int, default=SEEDS, help="seeds a query: 0 .. N-1 (default 3)")
    ap.add_argument("--queries", type=int, default=QUERIES, help="ros: the first N of each map's 20 queries")
    ap.add_argument("--held-out", action="store_true",
                    help="seeds 3 to 5 and each bucket's next scenarios; results in .../held_out/")
    args = ap.parse_args(argv)
    PARAMS, PRESET = tuple(args.param), args.preset
    PLANNERS = tuple(args.planners.split(","))
    BUCKETS, PER_BUCKET, SEEDS, QUERIES = args.buckets, args.per_bucket, args.seeds, args.queries
    folder = ((f"preset={PRESET}",) if PRESET != "default" else ()) + PARAMS + (("held_out",) if args.held_out else ())
    if args.held_out:
        FIRST_SEED, SKIP_PER_BUCKET = 3, PER_BUCKET
    if folder:
        RESULTS = RESULTS / ",".join(folder)
    tasks = {"movingai": task_movingai, "ros-queries": task_ros_queries, "ros": task_ros, "report": printer(report_table),
             "figure": task_figure, "ablation": task_ablation, "summary": printer(summary_table), "probe": task_probe,
             "probe-relay": lambda args: task_probe(args, PROBE_RELAY), "buckets": printer(buckets_table),
             "beside": task_beside, "targets": printer(targets_table), "walks": printer(walks_table)}
    tasks[args.task](args)
    return 0
