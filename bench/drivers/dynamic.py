#!/usr/bin/env python3
"""Maps that change: a robot driving by `acoga.navigate` on the scenario families
(acoga.navigation.families: unknown terrain, obstacles appearing ahead, a stale prior), every
planner with reuse none and path, the colony planners also keep and local, beside D* Lite and
A* from scratch at each replan. Default preset, rule only_when_no_obstacle, sensor radius
SENSOR cells, one thread a drive; results in bench/results/dynamic/NAME.jsonl.gz (one drive a
line, the trail left out).

Maps: MAPS below, six Moving AI maps and two ROS maps of 256 x 256 and more; queries (queries()):
on a Moving AI map its scenario file's bucket at half its largest, on a ROS map the large-maps
protocol's committed queries; the first --scenarios of them (default 10). Each family draws its
changes from the query's index as seed. A planner's session runs the reference A* at each plan
(timed apart) for its replans' gaps on the belief. The committed records leave out unknown
terrain on random512-40-5 and maze512-32-9 (thousands of replans a drive: about half an hour of
CPU a scenario on 2 cores) and run three scenarios of the other families on maze512-32-9; they
come from

    python3 bench/run.py dynamic run --maps Berlin_0_256,Boston_0_256,Paris_1_256,64room_005 \
        --families appearing_obstacles,stale_prior
    python3 bench/run.py dynamic run --maps maze512-32-9 --families appearing_obstacles,stale_prior --scenarios 3
    python3 bench/run.py dynamic run --maps Berlin_0_256,Boston_0_256,Paris_1_256,64room_005 --families unknown_terrain
    python3 bench/run.py dynamic run --replanners dstar-lite,astar --maps Berlin_0_256,Boston_0_256,Paris_1_256,64room_005 \
        --families appearing_obstacles,stale_prior    # the exact replanners again, counting expansions
    python3 bench/run.py dynamic run --maps willow-full,turtlebot3
    python3 bench/run.py dynamic run --maps random512-40-5 --families appearing_obstacles,stale_prior --skip-recorded
                                          # its first five scenarios from an earlier run with --scenarios 5

    python3 bench/run.py dynamic run [--maps NAME,...] [--scenarios N] [--families ...] [--replanners ...] [--skip-recorded] [--jobs 2]
    python3 bench/run.py dynamic table      # per family and replanner; per reuse; per map; D* Lite against A*
    python3 bench/run.py dynamic figure     # bench/results/dynamic/dynamic.png and docs/images/dynamic.png
    python3 bench/run.py dynamic update_cost [--maps ...] [--replans N]   # what an update adds to the next replan
"""
from __future__ import annotations

import argparse
import json
import math
import os
import platform
import statistics
import subprocess
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Callable, Dict, List, Optional, Sequence, Tuple

from .common import REPO, RESULTS as ALL_RESULTS, percentile, read_jsonl_gz as read, scenarios, write_jsonl_gz as write
from .large_maps import ROS_MAPS, ROS_QUERIES

RESULTS = ALL_RESULTS / "dynamic"
DOCS_FIGURE = REPO / "docs" / "images" / "dynamic.png"
MAPS = ["Berlin_0_256", "Boston_0_256", "Paris_1_256", "64room_005", "willow-full", "turtlebot3", "maze512-32-9",
        "random512-40-5"]
SENSOR = 8.0
RULE = "only_when_no_obstacle"
COLONY_REUSES = ("none", "path", "keep", "local")
OTHER_REUSES = ("none", "path")


def replanners() -> List[Tuple[str, Optional[str]]]:
    """(algorithm, reuse) of every drive a scenario gets: the exact two, then the planners."""
    import acoga

    out: List[Tuple[str, Optional[str]]] = [("dstar-lite", None), ("astar", None)]
    for p in acoga.PLANNERS:
        out += [(p.name, r) for r in (COLONY_REUSES if p.pheromone else OTHER_REUSES)]
    return out


def map_file(name: str) -> Path:
    """A map of the protocol by name: a Moving AI map, or one of large_maps's ROS maps."""
    return REPO / (ROS_MAPS[name] if name in ROS_MAPS else f"maps/benchmarks/movingai/{name}.map")


def queries(name: str, n: int) -> List[Tuple[int, int, int, Optional[int]]]:
    """(index, start, goal, bucket) of the map's first n queries: on a Moving AI map, the
    scenarios of the bucket at half its scenario file's largest; on a ROS map, the committed
    queries of the large-maps protocol (bench/results/large_maps/ros_queries.json: 20 random pairs
    from the top quarter by c*, seeded), which have no bucket."""
    import acoga

    if name in ROS_MAPS:
        picked = json.loads(ROS_QUERIES.read_text())["queries"][name][:n]
        return [(i, q["start"], q["goal"], None) for i, q in enumerate(picked)]
    all_ = scenarios(f"maps/benchmarks/movingai/{name}.map.scen")
    middle = max(s.bucket for s in all_) // 2
    m = acoga.load_map(str(map_file(name)))
    return [(i, *s.serials(m), s.bucket) for i, s in enumerate(all_) if s.bucket == middle][:n]


def drive_scenario(name: str, query: Tuple[int, int, int, Optional[int]], family: str,
                   only: Sequence[str] = ()) -> List[dict]:
    """Every replanner's drive of one scenario: the map's query (one of queries()) under `family`. A
    planner's session runs the reference A* at each plan for its gap on the belief (timed apart)."""
    import acoga
    from acoga.navigation import FAMILIES

    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=REPO, capture_output=True, text=True).stdout.strip()

    m = acoga.load_map(str(map_file(name)))
    out = []
    index, start, goal, bucket = query
    scenario = FAMILIES[family](m.grid, start, goal, seed=index, sensor_radius=SENSOR)
    for algorithm, reuse in replanners():
        if only and label({"algorithm": algorithm, "reuse": reuse}) not in only:
            continue
        extra = {} if reuse is None else {"reuse": reuse, "seed": index, "reference": True}
        t0 = time.perf_counter()
        n_ = acoga.navigate(scenario.truth, start, goal, sensor_radius=SENSOR, algorithm=algorithm,
                            diagonal=RULE, **scenario.navigate_kwargs(), **extra)
        rec = n_.to_dict()
        for k in ("trail", "trail_xy", "trail_world"):
            rec.pop(k, None)
        rec.update(map=name, family=family, scenario=index, bucket=bucket, wall_seconds=time.perf_counter() - t0,
                   replan_cpu=n_.replan_cpu_seconds, version=acoga.__version__, host=platform.node(),
                   git_commit=commit, date=time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()))
        out.append(rec)
        print(f"    {name} {family} #{index} {algorithm}{'/' + reuse if reuse else ''}: {rec['status']}, "
              f"travelled {rec['travelled']:.1f}, {rec['replans']} replans, {rec['wall_seconds']:.1f} s", flush=True)
    return out


def task_run(args) -> None:
    """Each map's drives, a scenario and family a task (the jobs' loads even out), written to the
    map's file when all of its tasks are done, in place of the records of the same drives (the
    map's other records kept); with --skip-recorded, a scenario and family already on record is
    not driven again."""
    names = args.maps.split(",") if args.maps else MAPS
    families = args.families.split(",")
    only = tuple(args.replanners.split(",")) if args.replanners else ()

    def redone(r: dict, tasks: set) -> bool:
        return (r["scenario"], r["family"]) in tasks and (not only or label(r) in only)

    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        futures = {}
        for name in names:
            path = RESULTS / f"{name}.jsonl.gz"
            old = read(path) if path.exists() else []
            recorded = {(r["scenario"], r["family"]) for r in old} if args.skip_recorded else set()
            tasks = [(q, f) for q in queries(name, args.scenarios) for f in families if (q[0], f) not in recorded]
            futures[name] = (old, {(q[0], f) for q, f in tasks},
                             [pool.submit(drive_scenario, name, q, f, only) for q, f in tasks])
        for name, (old, tasks, fs) in futures.items():
            kept = [r for r in old if not redone(r, tasks)]
            write(RESULTS / f"{name}.jsonl.gz", kept + [r for f in fs for r in f.result()])
            print(f"  {name}: {len(fs)} scenarios and families driven", flush=True)


def records() -> List[dict]:
    return [r for p in sorted(RESULTS.glob("*.jsonl.gz")) for r in read(p)]


def label(r: dict) -> str:
    return r["algorithm"] + (f" ({r['reuse']})" if r.get("reuse") else "")


def _median(xs: List[float]) -> float:
    return statistics.median(xs) if xs else math.nan


def scenario_key(r: dict) -> tuple:
    return r["map"], r["family"], r["scenario"]


def references(recs: List[dict]) -> Tuple[Dict[tuple, dict], Dict[tuple, dict], Dict[tuple, dict]]:
    """Each scenario's D* Lite and repeated-A* drives, and each scenario and planner's cold one
    (reuse none, keyed scenario_key + (algorithm,)): what the tables compare a drive with."""
    dstar = {scenario_key(r): r for r in recs if r["algorithm"] == "dstar-lite"}
    astar = {scenario_key(r): r for r in recs if r["algorithm"] == "astar"}
    cold = {cold_key(r): r for r in recs if r.get("reuse") == "none"}
    return dstar, astar, cold


def cold_key(r: dict) -> tuple:
    return scenario_key(r) + (r["algorithm"],)


def travelled_ratios(rs: List[dict], dstar: Dict[tuple, dict]) -> List[float]:
    """Travelled over D* Lite's on the same scenario, sorted, for the drives both reached."""
    return sorted(r["travelled"] / dstar[scenario_key(r)]["travelled"] for r in rs
                  if r["reached"] and dstar.get(scenario_key(r), {}).get("reached")
                  and dstar[scenario_key(r)]["travelled"] > 0)


def replan_cpu_ratios(rs: List[dict], other: Dict[tuple, dict], key: Callable[[dict], tuple]) -> List[float]:
    """Each drive's median replan CPU over that of the drive `other[key(r)]`, where both replanned."""
    return [r["replan_cpu_median"] / other[key(r)]["replan_cpu_median"] for r in rs
            if r["replan_cpu_median"] and other.get(key(r), {}).get("replan_cpu_median")]


def table_rows(recs: List[dict]) -> List[str]:
    """Per family and replanner: drives, reached, travelled over D* Lite's on the same scenario
    (median, 90th percentile), replans; each replan's gap to c* on the belief it planned on
    (median and share within 3 %, over every replan of the rows' drives); CPU per replan over the
    same planner's with reuse none (the cold plan) and over repeated A*'s (medians of the
    scenarios' median replans); the largest single replan in ms."""
    dstar, astar, cold = references(recs)
    out = ["| family | replanner | drives | reached | travelled / D* Lite's, median | 90th pct | replans, median | "
           "replan's gap on the belief, median | replans within 3 % | CPU a replan / cold's | CPU a replan / A*'s | "
           "largest replan, ms |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    order: List[str] = []
    for r in recs:
        if label(r) not in order:
            order.append(label(r))

    for family in sorted({r["family"] for r in recs}):
        for name in order:
            rs = [r for r in recs if r["family"] == family and label(r) == name]
            if not rs:
                continue
            ratios = travelled_ratios(rs, dstar)
            gaps = [g for r in rs for g in r.get("replan_gaps") or ()]
            exact = rs[0].get("reuse") is None
            largest = max((r["replan_cpu_max"] or 0) for r in rs) * 1e3
            gap_cells = ("– | –" if exact or not gaps else
                         f"{100 * _median(gaps):.2f} % | {100 * sum(g <= 0.03 for g in gaps) / len(gaps):.1f} %")
            to_cold = "–" if exact else f"{_median(replan_cpu_ratios(rs, cold, cold_key)):.3g}"
            out.append(f"| {family} | {name} | {len(rs)} | {100 * sum(r['reached'] for r in rs) / len(rs):.0f} % | "
                       f"{_median(ratios):.3f} | {percentile(ratios, 0.9):.3f} | {_median([r['replans'] for r in rs]):.0f} | {gap_cells} | "
                       f"{to_cold} | {_median(replan_cpu_ratios(rs, astar, scenario_key)):.3g} | {largest:.1f} |")
    return out


def reuse_rows(recs: List[dict]) -> List[str]:
    """Per reuse, over every planner's drives of every family: what issue 25's targets read.
    Travelled over D* Lite's (median, 90th percentile); each replan's gap to c* on its belief
    (median, share within 1 % and 3 %, over every replan); CPU a replan over the cold plan's
    (reuse none, the same planner and scenario) and over repeated A*'s (medians of the drives'
    median replans)."""
    dstar, astar, cold = references(recs)
    out = ["| reuse | drives | reached | travelled / D* Lite's, median | 90th pct | replan's gap on the belief, median | "
           "within 1 % | within 3 % | CPU a replan / cold's | CPU a replan / A*'s |", "|---|---|---|---|---|---|---|---|---|---|"]
    for reuse in ("none", "path", "keep", "local"):
        rs = [r for r in recs if r.get("reuse") == reuse]
        if not rs:
            continue
        ratios = travelled_ratios(rs, dstar)
        gaps = [g for r in rs for g in r.get("replan_gaps") or ()]
        to_cold, to_astar = replan_cpu_ratios(rs, cold, cold_key), replan_cpu_ratios(rs, astar, scenario_key)
        share = (lambda t: f"{100 * sum(g <= t for g in gaps) / len(gaps):.1f} %") if gaps else (lambda t: "–")
        out.append(f"| {reuse} | {len(rs)} | {100 * sum(r['reached'] for r in rs) / len(rs):.0f} % | "
                   f"{_median(ratios):.3f} | {percentile(ratios, 0.9):.3f} | "
                   f"{100 * _median(gaps):.2f} % | {share(0.01)} | {share(0.03)} | {_median(to_cold):.3g} | "
                   f"{_median(to_astar):.3g} |")
    return out


def map_rows(recs: List[dict]) -> List[str]:
    """Per map, the planners' drives with reuse path over every family: scenarios, travelled over
    D* Lite's, CPU a replan over the cold plan's and over repeated A*'s (medians of the drives'
    median replans), as reuse_rows reads them."""
    dstar, astar, cold = references(recs)
    out = ["| map | scenarios | drives (path) | travelled / D* Lite's, median | CPU a replan / cold's | "
           "CPU a replan / A*'s |", "|---|---|---|---|---|---|"]
    for name in [m for m in MAPS if any(r["map"] == m for r in recs)]:
        rs = [r for r in recs if r["map"] == name and r.get("reuse") == "path"]
        out.append(f"| {name} | {len({scenario_key(r) for r in recs if r['map'] == name})} | {len(rs)} | "
                   f"{_median(travelled_ratios(rs, dstar)):.3f} | {_median(replan_cpu_ratios(rs, cold, cold_key)):.3g} | "
                   f"{_median(replan_cpu_ratios(rs, astar, scenario_key)):.3g} |")
    return out


def exact_rows(recs: List[dict]) -> List[str]:
    """Per family: D* Lite's replans against repeated A*'s on the same scenarios, both counted by
    navigate alike: expansions a replan and CPU a replan (medians over scenarios of the drives'
    medians), and the scenarios each reached the goal in."""
    _, astar, _ = references(recs)
    out = ["| family | scenarios | D* Lite reached | A* reached | expansions a replan, D* Lite / A* | "
           "CPU a replan, D* Lite / A* |", "|---|---|---|---|---|---|"]
    for family in sorted({r["family"] for r in recs}):
        rs = [r for r in recs if r["family"] == family and r["algorithm"] == "dstar-lite"]
        pairs = [(r, astar[scenario_key(r)]) for r in rs if scenario_key(r) in astar]
        expanded = [d["replan_expansions_median"] / a["replan_expansions_median"] for d, a in pairs
                    if d.get("replan_expansions_median") is not None and a.get("replan_expansions_median")]
        cpu = [d["replan_cpu_median"] / a["replan_cpu_median"] for d, a in pairs
               if d["replan_cpu_median"] and a["replan_cpu_median"]]
        out.append(f"| {family} | {len(pairs)} | {sum(d['reached'] for d, _ in pairs)} | {sum(a['reached'] for _, a in pairs)} | "
                   f"{_median(expanded):.3g} | {_median(cpu):.3g} |")
    return out


def task_table(_args) -> None:
    recs = records()
    print("\n".join(table_rows(recs) + [""] + reuse_rows(recs) + [""] + map_rows(recs) + [""] + exact_rows(recs)))


def task_update_cost(args) -> None:
    """What an update costs the next replan: a session's warm replans (reuse path) right after
    a one-cell update (--replans far cells, each blocked, then freed again) against replans with
    no update between them, on each map's first query, beside A* from scratch on the same map
    (timed on a grid that has its move table). Whatever of the grid's derived data an update
    drops (before 635d755 the move table too; now the connectivity labels, which a replan with
    a carried path does not need), the next replan rebuilds inside its CPU."""
    import acoga

    print("| map | planner | replans | CPU a replan after an update, median ms | without one | difference | "
          "A* from scratch, ms |", "|---|---|---|---|---|---|---|", sep="\n")
    for name in args.maps.split(",") if args.maps else MAPS:
        grid = acoga.load_map(str(map_file(name))).grid
        _, start, goal, _ = queries(name, 1)[0]
        far = [c for c in range(1, grid.size + 1, 97) if grid.is_free(c) and c not in (start, goal)][:args.replans]
        astar = []
        for _ in range(args.replans):
            t0 = time.thread_time()
            acoga._core.astar(grid._core, start, goal, RULE)
            astar.append(time.thread_time() - t0)
        for p in acoga.PLANNERS:
            s = acoga.Session(grid, p.name, RULE, seed=0, reuse="path")
            s.plan(start, goal)
            after, without = [], []
            for c in far:  # a blocked far cell leaves the path as it was: only the update differs
                for change in ({"blocked": [c]}, {"freed": [c]}):
                    s.update(**change)
                    after.append(s.replan(start).cpu_seconds)
                    without.append(s.replan(start).cpu_seconds)
            a, w = statistics.median(after), statistics.median(without)
            print(f"| {name} | {p.name} | {len(after) + len(without)} | {1e3 * a:.2f} | {1e3 * w:.2f} | "
                  f"{1e3 * (a - w):+.2f} | {1e3 * statistics.median(astar):.2f} |", flush=True)


def task_figure(_args) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    recs = records()
    dstar, astar, _ = references(recs)
    names = []
    for r in recs:
        if label(r) not in names and r["algorithm"] not in ("dstar-lite",):
            names.append(label(r))
    fig, axes = plt.subplots(1, 2, figsize=(13, 0.35 * len(names) + 1.8), sharey=True)
    drives = [[r for r in recs if label(r) == n] for n in names]
    travelled = [travelled_ratios(rs, dstar) for rs in drives]
    cpu = [replan_cpu_ratios(rs, astar, scenario_key) for rs in drives]
    for ax, data, title, log in ((axes[0], travelled, "travelled / D* Lite's", False),
                                 (axes[1], cpu, "CPU a replan / repeated A*'s (median a drive)", True)):
        ax.boxplot([d if d else [math.nan] for d in data], vert=False, showfliers=False)
        ax.set_yticks(range(1, len(names) + 1), names)
        ax.set_title(title)
        ax.axvline(1, color="grey", lw=0.8)
        if log:
            ax.set_xscale("log")
    fig.suptitle(f"Maps that change: every family, {len({scenario_key(r) for r in recs})} scenarios, sensor radius {SENSOR:g}")
    fig.tight_layout()
    RESULTS.mkdir(parents=True, exist_ok=True)
    for out in (RESULTS / "dynamic.png", DOCS_FIGURE):  # the docs' own copy: Sphinx takes images under docs/
        fig.savefig(out, dpi=110)
        print(f"wrote {os.path.relpath(out, REPO)}")


def main(argv: Optional[Sequence[str]] = None) -> int:
    from acoga.navigation import FAMILIES

    ap = argparse.ArgumentParser(prog="bench/run.py dynamic", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("task", choices=("run", "table", "figure", "update_cost"))
    ap.add_argument("--maps", default="", help="only these maps (comma-separated names)")
    ap.add_argument("--scenarios", type=int, default=10, help="scenarios a map and family (default 10)")
    ap.add_argument("--families", default=",".join(FAMILIES), help="comma-separated families (default: all)")
    ap.add_argument("--jobs", type=int, default=2, help="scenarios driven at once (default 2)")
    ap.add_argument("--replanners", default="",
                    help="only these replanners, as the table labels them (dstar-lite, astar, 'aca (path)', ...), "
                         "their records replacing those of the same drives")
    ap.add_argument("--replans", type=int, default=20,
                    help="update_cost: far cells a planner, each blocked then freed, each update followed by a "
                         "replan and a replan with no update (default 20)")
    ap.add_argument("--skip-recorded", action="store_true",
                    help="run: leave out each scenario and family the map's records already hold")
    args = ap.parse_args(argv)
    {"run": task_run, "table": task_table, "figure": task_figure, "update_cost": task_update_cost}[args.task](args)
    return 0
