#!/usr/bin/env python3
"""What does the work on large maps: every planner of the registry under settings that switch
one mechanism off at a time, beside the simplest baseline and beside restarts of it.

Queries: the three 1,024 x 1,024 city maps and six of the large-maps protocol's maps of 256 x 256
and more (QUERY_MAPS), four scenarios a map (the first of the bucket at a quarter, half and three
quarters of the scenario file's buckets, and the first of its top bucket), rule
only_when_no_obstacle, two seeds (3 and 4 by default: not the ones looked at while tuning), the
default preset plus each setting's parameters (SETTINGS), one thread a run.

"one ant" is ants=1, population=2 (the GA's least), iterations=1, generations=1, sa_moves=1,
stall=0, with the default repair. "restarts" are independent runs of a one-ant setting, seeds
RESTART_SEED * (seed + 1) + k for k = 0, 1, ..., until their ant steps (relay legs and the
abstract colony included, as the record counts them) reach those of the setting they stand
beside, on the same query and seed; the best of them is the row's run and its CPU is theirs
together. They separate learning from resampling: a search that learns beats them at equal
steps. `hpa` rows are the exact-side yardstick, HPA* on the same abstraction, not a
metaheuristic.

The price is the plain A* of bench/baselines/astar_ref.cpp (the `astar_ref` target) on the same
query: its CPU per search, the mean of 5, in milliseconds beside the ratio. A planner's CPU is
the record's `cpu_seconds` (its setup included; the abstraction, built once a map, is billed to
the first corridor run on the map).

    python3 bench/run.py ablation run [--seed 3] [--planners aca,ga] [--settings "NAME;NAME"] [--maps A,B --out DIR]
    python3 bench/run.py ablation table [--seed 3]     # bench/docs_numbers.py's `ablation seeds3-4`

Results: bench/results/ablation/seedsS-T/PLANNER.jsonl.gz, one summary record a run (no path,
no history) with its setting, map, family and query; host-PLANNERS.json beside them says which
commit, version and machine made them.
"""
from __future__ import annotations

import argparse
import math
import os
import statistics
import subprocess
from itertools import product
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

from .common import REPO, RESULTS as ALL_RESULTS, fmt, med, movingai, percentile, read_jsonl_gz, write_json, write_jsonl_gz
from .corridor import picked_buckets

RESULTS = ALL_RESULTS / "ablation"
ASTAR_REF = REPO / "build" / "cpp" / "bench" / "astar_ref"
RULE = "only_when_no_obstacle"
QUERY_MAPS = ("Berlin_0_1024", "Boston_0_1024", "Paris_1_1024",
              "Berlin_0_256", "Boston_0_256", "64room_005", "maze512-32-9", "maze512-8-4", "random512-40-5")
ONE_ANT = {"ants": 1, "population": 2, "iterations": 1, "generations": 1, "sa_moves": 1, "stall": 0}
OFF = {"corridor": "off"}  # the default preset before the corridor was its own
RESTART_SEED = 1_000_003
# name -> parameters over the default preset, or ("restarts", one-ant setting, setting matched)
SETTINGS: Dict[str, object] = {
    "default": {},
    "no corridor": OFF,
    "abstract score": {"corridor_score": "abstract"},
    "no band": {"corridor_band": 0},
    "alpha=0": {"alpha": 0},
    "no taut": {"taut": "off"},
    "no relay": {"relay": 0},
    "one ant": {**ONE_ANT, "corridor_iterations": 1},
    "one ant, no corridor": {**ONE_ANT, **OFF},
    "hpa (exact side)": {"corridor": "hpa"},
    "one ant, hpa (exact side)": {**ONE_ANT, "corridor": "hpa"},
    "restarts of one ant, steps of default": ("restarts", "one ant", "default"),
    "restarts of one ant without corridor, steps of no corridor": ("restarts", "one ant, no corridor", "no corridor"),
}  # run in this order (the restarts, the dearest, after what they match), every planner a setting

KEEP = ("algorithm", "seed", "status", "length", "cpu_seconds", "seconds", "ant_steps", "found_iteration",
        "iterations", "stopped_by")


def family(name: str) -> str:
    if name.startswith("maze"):
        return "maze"
    if name.startswith("random"):
        return "random"
    if "room" in name:
        return "room"
    return "city 1024" if name.endswith("_1024") else "city 256"


FAMILIES = ("city 1024", "city 256", "room", "maze", "random")


def queries(maps: Sequence[str] = QUERY_MAPS) -> List[Tuple[str, object]]:
    """(map name, scenario) for every query of the protocol on `maps`."""
    import acoga  # noqa: PLC0415
    out = []
    for name in maps:
        scen = acoga.read_scenarios(REPO / movingai(name + ".map.scen"))
        for bucket in picked_buckets(name):
            out.append((name, next(s for s in scen if s.bucket == bucket)))
    return out


def astar_ms(name: str, sc) -> float:
    """The plain A*'s CPU per search in ms (astar_ref, the mean of 5 searches)."""
    if not ASTAR_REF.exists():
        raise SystemExit(f"astar_ref is not built at {ASTAR_REF} (cmake --build build/cpp --target astar_ref)")
    out = subprocess.run([str(ASTAR_REF), str(REPO / movingai(name + ".map")), str(sc.start_x), str(sc.start_y),
                          str(sc.goal_x), str(sc.goal_y), "5"], capture_output=True, text=True, check=True).stdout
    length, _expansions, seconds = out.split()
    if abs(float(length) - sc.optimal_length) > 1e-3 * max(1.0, sc.optimal_length):
        raise SystemExit(f"astar_ref gives {length} on {name} line {sc.line}, the file says {sc.optimal_length}")
    return 1e3 * float(seconds)


def summary(result, optimum: float) -> dict:
    """The fields the tables read; the gap is to the scenario file's c* (the runs compute no
    reference A*: astar_ref checks the file's c* instead)."""
    record = result.to_dict(history=False)
    gap = record["length"] / optimum - 1 if record["status"] == "solved" else math.nan
    return {**{k: record[k] for k in KEEP}, "optimal_length": optimum, "gap": gap}


def plan(m, s, g, planner: str, seeds: List[int], params: dict):
    import acoga  # noqa: PLC0415
    return acoga.plan_many(m, s, g, planner, seeds, workers=1, diagonal=RULE, reference=False, **params)


def restarts(m, s, g, planner: str, params: dict, seed: int, steps: int, optimum: float) -> dict:
    """The best of one-ant runs until their steps reach `steps`: a summary record of them all."""
    best, cpu, used, runs = None, 0.0, 0, 0
    base = RESTART_SEED * (seed + 1)
    while used < max(1, steps):
        batch = plan(m, s, g, planner, [base + runs + i for i in range(8)], params)
        for r in batch:
            if used >= max(1, steps):
                break
            runs, used, cpu = runs + 1, used + r.ant_steps, cpu + r.cpu_seconds
            if r.status == "solved" and (best is None or r.length < best.length - 1e-9):
                best = r
    record = summary(best, optimum) if best is not None else {"algorithm": planner, "status": "no_path", "gap": math.nan}
    record.update(seed=seed, cpu_seconds=cpu, ant_steps=used, restarts=runs)
    return record


def host_record() -> dict:
    """What the run was made with and on: the commit, the package's version, the machine."""
    import platform  # noqa: PLC0415
    import acoga  # noqa: PLC0415
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=REPO, capture_output=True, text=True).stdout
    return {"commit": commit.strip(), "version": acoga.__version__, "host": platform.node(),
            "machine": platform.machine(), "cpus": os.cpu_count(), "load_average": os.getloadavg(),
            "python": platform.python_version()}


def task_run(args) -> None:
    import acoga  # noqa: PLC0415
    planners = args.planners.split(",") if args.planners else list(acoga.ALGORITHMS)
    names = args.settings.split(";") if args.settings else list(SETTINGS)
    unknown = [n for n in names if n not in SETTINGS]
    if unknown:
        raise SystemExit(f"unknown settings {unknown}; known: {list(SETTINGS)}")
    seeds = [args.seed, args.seed + 1]
    names_of_maps = args.maps.split(",") if args.maps else QUERY_MAPS
    qs = queries(names_of_maps)
    astar = {(n, sc.line): astar_ms(n, sc) for n, sc in qs}
    maps = {n: acoga.load_map(str(REPO / movingai(n + ".map"))) for n in names_of_maps}
    folder = Path(args.out) if args.out else RESULTS / f"seeds{seeds[0]}-{seeds[-1]}"
    write_json(folder / f"host-{'+'.join(planners)}.json", host_record())
    paths = {p: folder / f"{p}.jsonl.gz" for p in planners}
    records = {p: [r for r in (read_jsonl_gz(paths[p]) if paths[p].exists() else []) if r["setting"] not in names]
               for p in planners}
    for name in [n for n in SETTINGS if n in names]:
        spec = SETTINGS[name]
        for planner in planners:
            print(f"{planner}: {name}", flush=True)
            for (n, sc), seed in product(qs, seeds):
                m = maps[n]
                s, g = sc.serials(m.grid)
                where = dict(setting=name, map=n, family=family(n), line=sc.line, bucket=sc.bucket,
                             astar_ms=astar[(n, sc.line)])
                if isinstance(spec, tuple):
                    _, one, matched = spec
                    steps = next(r["ant_steps"] for r in records[planner]
                                 if (r["setting"], r["map"], r["line"], r["seed"]) == (matched, n, sc.line, seed))
                    rec = restarts(m, s, g, planner, SETTINGS[one], seed, steps, sc.optimal_length)
                else:
                    rec = summary(plan(m, s, g, planner, [seed], spec)[0], sc.optimal_length)
                rec.update(where)
                records[planner].append(rec)
            write_jsonl_gz(paths[planner], records[planner])  # after every setting: a long run keeps what it did


def wilcoxon_less(a: Sequence[float], b: Sequence[float]) -> float:
    """One-sided Wilcoxon signed-rank p-value that a is below b (paired; exact for n <= 20)."""
    from scipy.stats import wilcoxon  # noqa: PLC0415
    d = [x - y for x, y in zip(a, b) if abs(x - y) > 1e-12]
    if not d:
        return 1.0
    return float(wilcoxon(d, alternative="less").pvalue)


def gaps_pct(runs: List[dict]) -> List[float]:
    return [100 * r["gap"] if r["gap"] is not None and not math.isnan(r["gap"]) else math.inf for r in runs]


def row(planner: str, setting: str, runs: List[dict]) -> str:
    gaps = gaps_pct(runs)
    within = lambda t, rs=runs: 100 * sum(g <= t for g in gaps_pct(rs)) / max(1, len(rs))  # noqa: E731
    ratio = med(r["cpu_seconds"] * 1e3 / r["astar_ms"] for r in runs)
    lengths: Dict[tuple, set] = {}
    for r in runs:
        lengths.setdefault((r["map"], r["line"]), set()).add(round(r["length"] or -1, 6))
    distinct = statistics.fmean(len(v) for v in lengths.values())
    fams = " / ".join(f"{within(1, [r for r in runs if r['family'] == f]):.0f}"
                      if any(r["family"] == f for r in runs) else "-" for f in FAMILIES)
    return (f"| {planner} | {setting} | {len(runs)} | {fmt(med(gaps), '.2f')} % | {percentile(gaps, 0.9):.2f} % | "
            f"{within(1):.0f} % | {within(3):.0f} % | {fams} | {fmt(ratio, '.2f')} | "
            f"{fmt(med(r['cpu_seconds'] * 1e3 for r in runs), '.0f')} | {fmt(med(r['astar_ms'] for r in runs), '.1f')} | "
            f"{fmt(med(r['found_iteration'] for r in runs if r.get('found_iteration') is not None), '.0f')} | "
            f"{distinct:.2f} |")


HEADER = ["| planner | setting | runs | median gap | 90th pct gap | within 1 % | within 3 % | within 1 %: "
          + " / ".join(FAMILIES) + " | CPU / A* (median) | CPU ms (median) | A* ms (median) | found_iteration (median) | "
          "distinct lengths a query (mean) |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]


def tests_1024(planner: str, recs: List[dict]) -> List[str]:
    """On the 1,024^2 maps: 'within 1 %' against the better one-ant figure, and the one-sided
    Wilcoxon test of per-query median gaps against the restarts at equal steps."""
    big = [r for r in recs if r["family"] == "city 1024"]
    by = lambda s: [r for r in big if r["setting"] == s]  # noqa: E731
    out = []
    # (setting, its one-ant figures, the restarts at its steps): the first pair's "one ant" is the
    # better of the two one-ant baselines, with the corridor and without.
    for setting, ones, rest in (("default", ("one ant", "one ant, no corridor"), "restarts of one ant, steps of default"),
                                ("no corridor", ("one ant, no corridor",),
                                 "restarts of one ant without corridor, steps of no corridor")):
        if not by(setting) or not by(rest):
            continue
        w = lambda rs: 100 * sum(g <= 1 for g in gaps_pct(rs)) / max(1, len(rs))  # noqa: E731
        def medians(rs):
            q: Dict[tuple, List[float]] = {}
            for r, g in zip(rs, gaps_pct(rs)):
                q.setdefault((r["map"], r["line"]), []).append(g)
            return [statistics.median(q[k]) for k in sorted(q)]
        p = wilcoxon_less(medians(by(setting)), medians(by(rest)))
        one = max((w(by(o)) for o in ones if by(o)), default=math.nan)
        out.append(f"| {planner} | {setting} | {w(by(setting)):.0f} % | {one:.0f} % | "
                   f"{w(by(setting)) - one:+.0f} | {percentile(gaps_pct(by(setting)), 0.9):.2f} % | "
                   f"{percentile(gaps_pct(by(rest)), 0.9):.2f} % | {p:.3f} |")
    return out


def table(seed: int, folder: Optional[Path] = None) -> List[str]:
    import acoga  # noqa: PLC0415
    folder = folder or RESULTS / f"seeds{seed}-{seed + 1}"
    lines = list(HEADER)
    tests = ["| planner | setting | within 1 % | one ant, within 1 % | points above | 90th pct gap | "
             "restarts' 90th pct gap | Wilcoxon p (below the restarts) |", "|---|---|---|---|---|---|---|---|"]
    for planner in acoga.ALGORITHMS:
        path = folder / f"{planner}.jsonl.gz"
        if not path.exists():
            continue
        recs = read_jsonl_gz(path)
        for setting in SETTINGS:
            runs = [r for r in recs if r["setting"] == setting]
            if runs:
                lines.append(row(planner, setting, runs))
        tests += tests_1024(planner, recs)
    return lines + ["", "On the 1,024 x 1,024 maps:", ""] + tests


def task_table(args) -> None:
    print("\n".join(table(args.seed, Path(args.out) if args.out else None)))


def main(argv: Optional[List[str]] = None) -> None:
    ap = argparse.ArgumentParser(prog="bench/run.py ablation", description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("task", choices=("run", "table"))
    ap.add_argument("--seed", type=int, default=3, help="the first of the two seeds (default 3)")
    ap.add_argument("--planners", default="", help="comma-separated planners (default: every planner)")
    ap.add_argument("--settings", default="", help="';'-separated settings (default: all of SETTINGS)")
    ap.add_argument("--maps", default="", help="comma-separated maps of QUERY_MAPS (default: all; a trial)")
    ap.add_argument("--out", default="", help="the results' folder (default: bench/results/ablation/seedsS-T)")
    args = ap.parse_args(argv)
    {"run": task_run, "table": task_table}[args.task](args)
