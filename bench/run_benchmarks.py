#!/usr/bin/env python3
"""Regenerates the measurements in bench/README.md, writing raw results under bench/results/.

    python3 bench/run_benchmarks.py TASK...        (from the repository root)

Tasks (``all`` runs them in this order):
  steps     instructions per ant step: valgrind --tool=callgrind on ACA, 40 ants, map04 1 -> 100,
            counted in the construction (the ants' steps) and in the whole run (plan_with); where
            the run's go, by source file (a -g build, build/prof)
  thesis    the thesis's six cases, default and thesis presets, every planner, 100 seeds
  iteration-cost  one short query on open maps from 16 x 16 to 1024 x 1024: an iteration's cost
            against the per-run setup
  scaling   one case a map, thesis maps to 512 x 512: time per iteration, ant steps per CPU
            second, peak memory (--threads 2: two runs in flight), arrival rate, gap; A* beside it
  threads   throughput of acoga-bench --threads 1 against 2, and of acoga.plan_many workers 1
            against 2 (wall clock, repeated, with the load average at the time)
  python    acoga.plan against acoga-bench on the same runs
  quality   the four planners on a spread of each benchmark map's buckets (default preset)
  quality-thesis  the same with the thesis preset (beta = 0, ants dropped in dead ends)
  report    the tables of bench/README.md, from the results, into bench/results/tables.md

It needs acoga-bench built (``bash tests/run_all.sh`` or ``cmake --build build/cpp``), valgrind
for ``steps``, and the acoga package importable for ``threads`` and ``python`` (run it with the
Python that has acoga installed). Results carry the git commit of the build; commit first.
"""

from __future__ import annotations

import argparse
import gzip
import json
import math
import os
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Dict, Iterable, List, Optional, Sequence, Tuple

REPO = Path(__file__).resolve().parents[1]
MOVINGAI_REL = "maps/benchmarks/movingai"  # relative to the repository, where acoga-bench runs
RESULTS = REPO / "bench" / "results"
BENCH = Path(os.environ.get("ACOGA_BENCH", REPO / "build" / "cpp" / "bench" / "acoga-bench"))
PROF = REPO / "build" / "prof"

# (name, map, start, goal) of the thesis cases, rule "always" (maps/thesis.toml)
THESIS = [("map01", "maps/map01.map", 1, 100), ("map02", "maps/map02.map", 1, 100),
          ("map03", "maps/map03.map", 1, 100), ("map04", "maps/map04.map", 1, 100),
          ("map05", "maps/map05.map", 6, 96), ("map05b", "maps/map05.map", 41, 70)]
# Moving AI maps of the scaling table and the quality study, smallest first: (map, scen)
MOVINGAI = [("random-32-32-10", "random-32-32-10-random-1.scen"), ("arena", "arena.map.scen"),
            ("Berlin_0_256", "Berlin_0_256.map.scen"), ("64room_005", "64room_005.map.scen"),
            ("maze512-8-4", "maze512-8-4.map.scen"), ("random512-40-5", "random512-40-5.map.scen")]
# 256 x 256 and 512 x 512 (64room_005 is 512 x 512: 64 rooms): runs of seconds to a minute each
LARGE = ("Berlin_0_256", "64room_005", "maze512-8-4", "random512-40-5")
PLANNERS = ["aca", "aca-ga", "ga-aca", "ga"]
STEP_CASES = [("default", "always"), ("thesis", "always"), ("default", "only_when_no_obstacle")]


def rel(p: Path) -> str:
    return os.path.relpath(p, REPO)


def movingai(name: str) -> str:
    return f"{MOVINGAI_REL}/{name}"


def run(cmd: Sequence[str], **kw) -> subprocess.CompletedProcess:
    print("  $", " ".join(str(c) for c in cmd), flush=True)
    r = subprocess.run([str(c) for c in cmd], cwd=REPO, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit(f"command failed ({r.returncode}): {r.stderr.strip()}")
    return r


def bench(*args: str) -> Tuple[List[dict], str]:
    r = run([BENCH, *args, "--no-progress"])
    return [json.loads(line) for line in r.stdout.splitlines()], r.stderr


def write_jsonl_gz(path: Path, records: Iterable[dict]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with gzip.open(path, "wt") as f:
        for r in records:
            f.write(json.dumps(r, separators=(",", ":")) + "\n")


def read_jsonl_gz(path: Path) -> List[dict]:
    with gzip.open(path, "rt") as f:
        return [json.loads(line) for line in f]


def load() -> float:
    return os.getloadavg()[0]


def scenarios(scen: str) -> List[Tuple[int, float]]:
    """(bucket, listed optimum) of every scenario, in file order."""
    out = []
    with open(REPO / movingai(scen)) as f:
        for line in f:
            fields = line.split()
            if len(fields) == 9:
                out.append((int(fields[0]), float(fields[8])))
    return out


# ---------------------------------------------------------------------------------------------
def task_steps(args) -> None:
    """Two counts a case: the construction alone (Colony::walk: the ants' steps with the
    rule, the tabu test and the local update), which is what an ant step costs, and the whole
    run (plan_with: also the per-path work after each construction: writing paths out, the
    shortcut, the global update, the history)."""
    out = {"cases": []}
    for preset, rule in STEP_CASES:
        row = {"preset": preset, "diagonal": rule}
        for part, fn in (("construction", "*acoga::ops::Colony::walk<*"), ("run", "acoga::plan_with(*")):
            cmd = ["valgrind", "--tool=callgrind", f"--toggle-collect={fn}", "--callgrind-out-file=/dev/null", BENCH,
                   "--map", "maps/map04.map", "--start", "1", "--goal", "100", "--diagonal", rule, "--preset", preset,
                   "--algorithm", "aca", "--runs", "3", "--threads", "1", "--no-progress"]
            r = run(cmd)
            collected = int(re.search(r"Collected : ([\d,]+)", r.stderr).group(1).replace(",", ""))
            row["ant_steps"] = sum(json.loads(line)["ant_steps"] for line in r.stdout.splitlines())
            row[f"{part}_instructions"] = collected
            row[f"{part}_per_step"] = collected / row["ant_steps"]
            row[f"{part}_command"] = " ".join(rel(c) if isinstance(c, Path) else c for c in cmd)
        out["cases"].append(row)
        print(f"    {preset}/{rule}: {row['construction_per_step']:.1f} instructions per ant step in the construction, "
              f"{row['run_per_step']:.1f} over the whole run")
    # Where they go: the same run on a -g build, costs by source file (inlined code included).
    if not (PROF / "bench" / "acoga-bench").exists() or args.rebuild_prof:
        run(["cmake", "-S", ".", "-B", PROF, "-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_CXX_FLAGS=-g", f"-DPython3_EXECUTABLE={sys.executable}",
             "-DBUILD_TESTING=OFF"])
    run(["cmake", "--build", PROF, "--target", "acoga-bench", "-j", "2"])
    cg = RESULTS / "callgrind.map04.out"
    RESULTS.mkdir(parents=True, exist_ok=True)
    r = run(["valgrind", "--tool=callgrind", "--toggle-collect=acoga::plan_with(*", f"--callgrind-out-file={cg}",
             PROF / "bench" / "acoga-bench", "--map", "maps/map04.map", "--start", "1", "--goal", "100",
             "--diagonal", "always", "--algorithm", "aca", "--runs", "3", "--threads", "1", "--no-progress"])
    steps = sum(json.loads(line)["ant_steps"] for line in r.stdout.splitlines())
    ann = run(["callgrind_annotate", "--inclusive=no", "--threshold=100", str(cg)]).stdout
    cg.unlink()
    by_file: Dict[str, int] = {}
    for line in ann.splitlines():
        m = re.match(r"\s*([\d,]+)\s+(?:\([^)]*\)\s+)?(\S+?\.(?:hpp|h|tcc|cpp|c)|\?\?\?):", line)
        if m:
            name = Path(m.group(2)).name
            by_file[name] = by_file.get(name, 0) + int(m.group(1).replace(",", ""))
    total = sum(by_file.values())
    out["breakdown_per_step"] = {k: v / steps for k, v in sorted(by_file.items(), key=lambda kv: -kv[1]) if v / steps >= 0.5}
    out["breakdown_total_per_step"] = total / steps
    (RESULTS / "steps" / "steps.json").write_text(json.dumps(out, indent=1) + "\n")


# ---------------------------------------------------------------------------------------------
def scaling_cases() -> List[Tuple[str, List[str]]]:
    cases = [(name, ["--map", m, "--start", str(s), "--goal", str(g), "--diagonal", "always"])
             for name, m, s, g in THESIS]
    for name, scen in MOVINGAI:  # the file's last (longest) scenario
        n = len(scenarios(scen))
        cases.append((name, ["--map", movingai(name + ".map"), "--scen", movingai(scen), "--scenarios", f"{n - 1}:{n}"]))
    return cases


def task_scaling(args) -> None:
    records = []
    for name, case in scaling_cases():
        runs = str(args.large_runs) if name in LARGE else "20"
        for alg in PLANNERS + ["astar"]:
            recs, _ = bench(*case, "--algorithm", alg, "--runs", runs if alg != "astar" else "5", "--threads", "2")
            for r in recs:
                r["case_name"] = name
            records += recs
            print(f"    {name} {alg}: peak {recs[-1]['peak_rss_mb']:.1f} MB, load {load():.1f}")
    write_jsonl_gz(RESULTS / "scaling" / "runs.jsonl.gz", records)


# ---------------------------------------------------------------------------------------------
def task_thesis(args) -> None:
    """The thesis's six cases, both presets, every planner, 100 seeds (its studies' size)."""
    records = []
    for name, m, s, g in THESIS:
        for preset in ("default", "thesis"):
            recs, _ = bench("--map", m, "--start", str(s), "--goal", str(g), "--diagonal", "always", "--algorithm",
                            "all", "--runs", "100", "--preset", preset, "--threads", "2")
            for r in recs:
                r["case_name"] = name
            records += recs
    write_jsonl_gz(RESULTS / "thesis" / "runs.jsonl.gz", records)


# ---------------------------------------------------------------------------------------------
def task_iteration_cost(args) -> None:
    """The same short query (10 cells diagonally apart) on open maps of growing size: the cost of
    an iteration must stay put, while the per-run setup (field, heuristic, move table) grows.
    An iteration's cost is the difference between runs of 1001 and 1 iterations, over 1000 (no
    stall limit, so that a run makes every iteration it is given)."""
    folder = REPO / "build" / "bench-maps"
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for n in (16, 64, 256, 512, 1024):
        path = folder / f"open{n}.map"
        if not path.exists():
            path.write_text(f"type octile\nheight {n}\nwidth {n}\nmap\n" + ("." * n + "\n") * n)
        row = {"size": n}
        for its in (1, 1001):
            recs, _ = bench("--map", str(path), "--start", "3,3", "--goal", "13,13", "--algorithm", "aca", "--runs",
                            "10", "--threads", "1", "--param", f"iterations={its}", "--param", "stall=0")
            row[f"cpu_{its}"] = med(r["cpu_seconds"] for r in recs)
            row[f"steps_{its}"] = med(r["ant_steps"] for r in recs)
            row["peak_rss_mb"] = recs[-1]["peak_rss_mb"]
        row["iteration_ms"] = (row["cpu_1001"] - row["cpu_1"]) / 1000 * 1e3
        row["setup_ms"] = row["cpu_1"] * 1e3 - row["iteration_ms"]
        row["steps_per_iteration"] = (row["steps_1001"] - row["steps_1"]) / 1000
        out.append(row)
        print(f"    {n} x {n}: {row['iteration_ms']:.3f} ms an iteration, setup {row['setup_ms']:.2f} ms")
    (RESULTS / "iteration_cost" / "iteration_cost.json").write_text(json.dumps(out, indent=1) + "\n")


# ---------------------------------------------------------------------------------------------
def wall(cmd: Sequence[str]) -> float:
    t0 = time.perf_counter()
    run(cmd)
    return time.perf_counter() - t0


def task_threads(args) -> None:
    import acoga  # noqa: PLC0415

    cases = [("map04 aca, 400 runs", ["--map", "maps/map04.map", "--start", "1", "--goal", "100", "--diagonal",
                                      "always", "--algorithm", "aca", "--runs", "400"]),
             ("Berlin_0_256 aca, bucket 46, 8 runs",
              ["--map", movingai("Berlin_0_256.map"), "--scen", movingai("Berlin_0_256.map.scen"), "--bucket", "46",
               "--per-bucket", "1", "--algorithm", "aca", "--runs", "8"])]
    out = []
    for label, case in cases:
        times: Dict[int, List[float]] = {1: [], 2: []}
        loads = []
        for _ in range(args.repeats):
            for t in (1, 2):
                loads.append(load())
                times[t].append(wall([BENCH, *case, "--threads", str(t), "--no-progress", "--output", os.devnull]))
        out.append({"what": "acoga-bench " + label, "command": " ".join(map(str, [rel(BENCH), *case])),
                    "seconds_1": times[1], "seconds_2": times[2], "load": loads,
                    "speedup": statistics.median(times[1]) / statistics.median(times[2])})
        print(f"    {label}: speed-up {out[-1]['speedup']:.2f}")
    grid = acoga.Grid.from_file(REPO / "maps" / "map04.map")
    times = {1: [], 2: []}
    loads = []
    for _ in range(args.repeats):
        for w in (1, 2):
            loads.append(load())
            t0 = time.perf_counter()
            acoga.plan_many(grid, 1, 100, "aca", 400, workers=w, diagonal="always")
            times[w].append(time.perf_counter() - t0)
    out.append({"what": "acoga.plan_many map04 aca, 400 seeds", "seconds_1": times[1], "seconds_2": times[2],
                "load": loads, "speedup": statistics.median(times[1]) / statistics.median(times[2])})
    print(f"    plan_many: speed-up {out[-1]['speedup']:.2f}")
    (RESULTS / "threads" / "threads.json").write_text(json.dumps({"cpus": os.cpu_count(), "cases": out}, indent=1) + "\n")


# ---------------------------------------------------------------------------------------------
def task_python(args) -> None:
    """acoga.plan one run at a time against acoga-bench --threads 1 on the same seeds, alternating
    for --repeats rounds. This machine's speed drifts by tens of percent from one second to the
    next, so the two are also compared within each Python call: its CPU time against the CPU time
    the C++ run measured of itself (what the CLI reports as a run's cpu_seconds), paired run by run."""
    import acoga  # noqa: PLC0415

    out = []
    for label, mapfile, start, goal, rule, runs in [("map04 1->100", "maps/map04.map", 1, 100, "always", 200),
                                                    ("arena, last scenario", movingai("arena.map"), None, None,
                                                     "only_when_no_obstacle", 40)]:
        grid = acoga.Grid.from_file(REPO / mapfile)
        if start is None:
            sc = acoga.read_scenarios(REPO / movingai("arena.map.scen"))[-1]
            start, goal = sc.start_serial(grid), sc.goal_serial(grid)
        rounds = []
        for _ in range(args.repeats):
            cli, _ = bench("--map", mapfile, "--start", str(start), "--goal", str(goal), "--diagonal", rule,
                           "--algorithm", "aca", "--runs", str(runs), "--threads", "1")
            py_wall, py_cpu, paired = [], [], []
            for s in range(runs):
                t0, c0 = time.perf_counter(), time.thread_time()
                r = acoga.plan(grid, start, goal, "aca", seed=s, diagonal=rule)
                py_cpu.append(time.thread_time() - c0)
                py_wall.append(time.perf_counter() - t0)
                paired.append(py_cpu[-1] / r.cpu_seconds - 1)
                assert r.length == cli[s]["length"], "Python and the CLI must give the same run"
            rounds.append({"python_wall_ms": statistics.median(py_wall) * 1e3,
                           "python_cpu_ms": statistics.median(py_cpu) * 1e3,
                           "cli_wall_ms": statistics.median(r["seconds"] for r in cli) * 1e3,
                           "cli_cpu_ms": statistics.median(r["cpu_seconds"] for r in cli) * 1e3,
                           "paired_overhead": statistics.median(paired)})
        row = {"case": label, "runs": runs, "rounds": rounds}
        for key in rounds[0]:
            row[key] = statistics.median(r[key] for r in rounds)
        ratios = [r["python_cpu_ms"] / r["cli_cpu_ms"] - 1 for r in rounds]
        row["overhead_cpu"] = statistics.median(ratios)
        row["overhead_cpu_range"] = [min(ratios), max(ratios)]
        row["paired_overhead"] = statistics.median(r["paired_overhead"] for r in rounds)
        out.append(row)
        print(f"    {label}: Python {row['python_cpu_ms']:.3f} ms, CLI {row['cli_cpu_ms']:.3f} ms CPU per run "
              f"(overhead {100 * row['overhead_cpu']:.1f}%, rounds {100 * min(ratios):.1f} to {100 * max(ratios):.1f}%; "
              f"paired {100 * row['paired_overhead']:.2f}%)")
    (RESULTS / "python" / "python.json").write_text(json.dumps(out, indent=1) + "\n")


# ---------------------------------------------------------------------------------------------
def spread(top: int, n: int) -> List[int]:
    """n buckets evenly spread over 0..top, both ends included."""
    return sorted({round(i * top / (n - 1)) for i in range(n)}) if n > 1 else [top]


def quality_plan(args) -> List[Tuple[str, str, List[int], int, int]]:
    """(map, scen, buckets, scenarios per bucket, runs) for each map."""
    plan = []
    for name, scen in MOVINGAI:
        top = max(b for b, _ in scenarios(scen))
        # Runs on the 512 x 512 maps take tens of seconds each (bench/README.md, scaling).
        per_bucket, runs = (2, 3) if name == "Berlin_0_256" else (1, 2) if name in LARGE else (3, 5)
        plan.append((name, scen, spread(top, args.buckets), per_bucket, runs))
    return plan


def quality(args, preset: str, folder: str) -> None:
    for name, scen, buckets, per_bucket, runs in quality_plan(args):
        path = RESULTS / folder / f"{name}.jsonl.gz"
        if path.exists() and not args.force:
            print(f"    {name}: kept {rel(path)} (--force reruns it)")
            continue
        if preset == "thesis":  # dropped ants make these runs short; one scenario a bucket, three seeds
            per_bucket, runs = 1, 3
        recs, _ = bench("--map", movingai(name + ".map"), "--scen", movingai(scen), "--bucket",
                        ",".join(map(str, buckets)), "--per-bucket", str(per_bucket), "--algorithm", "all",
                        "--runs", str(runs), "--threads", "2", "--preset", preset)
        write_jsonl_gz(path, recs)
        print(f"    {name}: {len(recs)} runs, load {load():.1f}")


def task_quality(args) -> None:
    quality(args, "default", "quality/default")


def task_quality_thesis(args) -> None:
    quality(args, "thesis", "quality/thesis")


# ---------------------------------------------------------------------------------------------
def med(xs: Iterable[float]) -> float:
    v = [x for x in xs if x is not None and not (isinstance(x, float) and math.isnan(x))]
    return statistics.median(v) if v else math.nan


def mean(xs: Iterable[float]) -> float:
    v = [x for x in xs if x is not None]
    return statistics.fmean(v) if v else math.nan


def optimal(r: dict) -> bool:
    return r["status"] == "solved" and abs(r["length"] - r["optimal_length"]) <= 1e-9 * max(1.0, r["optimal_length"])


def fmt(x: float, spec: str) -> str:
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def task_report(args) -> None:
    lines: List[str] = []
    add = lines.append
    if (RESULTS / "steps.json").exists():
        s = json.loads((RESULTS / "steps.json").read_text())
        add("### Instructions per ant step (ACA, 40 ants, map04 1 -> 100, 3 seeds)\n")
        add("| preset | diagonal rule | ant steps | construction: instructions | per step | whole run: instructions | per step |")
        add("|---|---|---|---|---|---|---|")
        for c in s["cases"]:
            add(f"| {c['preset']} | {c['diagonal']} | {c['ant_steps']:,} | {c['construction_instructions']:,} | "
                f"{c['construction_per_step']:.1f} | {c['run_instructions']:,} | {c['run_per_step']:.1f} |")
        add("\nThe whole run by source file (default preset, rule always; a -g build, inlined code counted where it is "
            "written):\n")
        add("| file | per step |\n|---|---|")
        for k, v in s["breakdown_per_step"].items():
            add(f"| {k} | {v:.1f} |")
        add("")
    if (RESULTS / "thesis.jsonl.gz").exists():
        recs = read_jsonl_gz(RESULTS / "thesis.jsonl.gz")
        add("### The thesis's cases (rule always, 100 seeds; share of runs at c*, median CPU ms a run)\n")
        add("| case | c* | preset | " + " | ".join(PLANNERS) + " |\n|---|---|---|" + "---|" * len(PLANNERS))
        for name, m, st, g in THESIS:
            for preset in ("default", "thesis"):
                rs = [r for r in recs if r["case_name"] == name and r["preset"] == preset]
                if not rs:
                    continue
                cells = []
                for a in PLANNERS:
                    ra = [r for r in rs if r["algorithm"] == a]
                    cells.append(f"{100 * sum(optimal(r) for r in ra) / len(ra):.0f}%, "
                                 f"{med(r['cpu_seconds'] for r in ra) * 1e3:.2f} ms")
                add(f"| {m.split('/')[-1][:-4]} {st}->{g} | {rs[0]['optimal_length']:.4f} | {preset} | " + " | ".join(cells) + " |")
        add("")
    if (RESULTS / "iteration_cost.json").exists():
        rows = json.loads((RESULTS / "iteration_cost.json").read_text())
        add("### One query, growing open maps (ACA, 40 ants, (3,3) -> (13,13); medians of 10 seeds)\n")
        add("| map | ms an iteration | ant steps an iteration | setup ms a run | peak MB |\n|---|---|---|---|---|")
        for r in rows:
            add(f"| {r['size']} x {r['size']} | {r['iteration_ms']:.3f} | {r['steps_per_iteration']:.0f} | "
                f"{r['setup_ms']:.2f} | {r['peak_rss_mb']:.1f} |")
        add("")
    if (RESULTS / "scaling.jsonl.gz").exists():
        recs = read_jsonl_gz(RESULTS / "scaling.jsonl.gz")
        old_path = RESULTS / "scaling-before-13.jsonl.gz"
        old = read_jsonl_gz(old_path) if old_path.exists() else []
        add("### Scaling (one case a map; --threads 2; medians of the runs)\n")
        if old:
            add(f"The last column: the same runs with the defaults before issue 13 (`{rel(old_path)}`).\n")
        add("| case | map | c* | planner | runs | ms / iteration | ant steps / iteration | ant steps / s | peak MB | "
            "arrived | optimal | mean gap | A* ms | ms a run | before: optimal, mean gap, ms a run |")
        add("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        names = list(dict.fromkeys(r["case_name"] for r in recs))
        for name in names:
            rs = [r for r in recs if r["case_name"] == name]
            astar = [r for r in rs if r["algorithm"] == "astar"]
            size = _map_size(rs[0]["map"])
            for alg in PLANNERS:
                a = [r for r in rs if r["algorithm"] == alg]
                if not a:
                    continue
                add(f"| {name} | {size[0]}x{size[1]} | {a[0]['optimal_length']:.1f} | {alg} | {len(a)} | "
                    f"{fmt(med(r['cpu_seconds'] / max(1, r['iterations']) * 1e3 for r in a), '.3g')} | "
                    f"{fmt(med(r['ant_steps'] / max(1, r['iterations']) if r['ant_steps'] else None for r in a), '.3g')} | "
                    f"{fmt(med(r['ant_steps'] / r['cpu_seconds'] if r['ant_steps'] else None for r in a), '.3g')} | "
                    f"{max(r['peak_rss_mb'] for r in a):.1f} | {fmt(mean(r['arrival_rate'] for r in a) * 100, '.0f')}% | "
                    f"{100 * sum(optimal(r) for r in a) / len(a):.0f}% | {fmt(mean(r['gap'] for r in a) * 100, '.1f')}% | "
                    f"{fmt(med(r['cpu_seconds'] for r in astar) * 1e3, '.3g')} | "
                    f"{fmt(med(r['cpu_seconds'] for r in a) * 1e3, '.3g')} | {scaling_before(old, name, alg)} |")
        add("")
    if (RESULTS / "threads.json").exists():
        t = json.loads((RESULTS / "threads.json").read_text())
        add("### Threads (wall clock, medians)\n")
        add("| what | 1 thread s | 2 threads s | speed-up | load average during |\n|---|---|---|---|---|")
        for c in t["cases"]:
            add(f"| {c['what']} | {med(c['seconds_1']):.3f} | {med(c['seconds_2']):.3f} | {c['speedup']:.2f} | "
                f"{min(c['load']):.1f} to {max(c['load']):.1f} |")
        add("")
    if (RESULTS / "python.json").exists():
        p = json.loads((RESULTS / "python.json").read_text())
        add("### acoga.plan against acoga-bench (same seeds, same runs; medians over the rounds of the medians per run)\n")
        add("| case | runs a round | rounds | Python CPU ms | CLI CPU ms | Python wall ms | CLI wall ms | Python costs more by "
            "| range over the rounds | paired, same call |")
        add("|---|---|---|---|---|---|---|---|---|---|")
        for r in p:
            lo, hi = r["overhead_cpu_range"]
            add(f"| {r['case']} | {r['runs']} | {len(r['rounds'])} | {r['python_cpu_ms']:.3f} | {r['cli_cpu_ms']:.3f} | "
                f"{r['python_wall_ms']:.3f} | {r['cli_wall_ms']:.3f} | {100 * r['overhead_cpu']:.1f}% | "
                f"{100 * lo:.1f}% to {100 * hi:.1f}% | {100 * r['paired_overhead']:.2f}% |")
        add("")
    for folder, title in (("quality", "default preset"), ("quality-thesis", "thesis preset")):
        if (RESULTS / folder).exists():
            add(f"### Quality by bucket, {title}\n")
            add("Each cell: share of runs that reached c*, mean gap to c* of the runs that found a path, "
                "and (when some found none) the share that found one.\n")
            before = RESULTS / f"{folder}-before-13"  # the default preset's runs before issue 13's defaults
            if before.exists():
                add(f"In brackets: the same scenarios and seeds with the defaults before issue 13 (`{rel(before)}`).\n")
            for name, _ in MOVINGAI:
                if (RESULTS / folder / f"{name}.jsonl.gz").exists():
                    old = before / f"{name}.jsonl.gz"
                    lines.extend(quality_table(name, read_jsonl_gz(RESULTS / folder / f"{name}.jsonl.gz"),
                                               read_jsonl_gz(old) if old.exists() else None))
    (RESULTS / "tables.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def scaling_before(old: List[dict], name: str, alg: str) -> str:
    a = [r for r in old if r["case_name"] == name and r["algorithm"] == alg]
    if not a:
        return ""
    return (f"{100 * sum(optimal(r) for r in a) / len(a):.0f}%, {fmt(mean(r['gap'] for r in a) * 100, '.1f')}%, "
            f"{fmt(med(r['cpu_seconds'] for r in a) * 1e3, '.3g')}")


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


def quality_table(name: str, recs: List[dict], before: Optional[List[dict]] = None) -> List[str]:
    out = [f"**{name}** ({len(recs)} runs; {len({r['case'] for r in recs})} scenarios)\n",
           "| bucket | c* | " + " | ".join(PLANNERS) + " | ACA walk / c* |", "|---|---|" + "---|" * len(PLANNERS) + "---|"]
    for b in sorted({r["bucket"] for r in recs}):
        rb = [r for r in recs if r["bucket"] == b]
        ob = [r for r in before or [] if r["bucket"] == b]
        cells = []
        for a in PLANNERS:
            cell = quality_cell([r for r in rb if r["algorithm"] == a])
            if ob:
                cell += f" [{quality_cell([r for r in ob if r['algorithm'] == a])}]"
            cells.append(cell)
        walk = fmt(ant_walk(rb), ".1f") + (f" [{fmt(ant_walk(ob), '.1f')}]" if ob else "")
        copt = sorted({round(r["optimal_length"], 1) for r in rb})
        out.append(f"| {b} | {copt[0]}" + (f"-{copt[-1]}" if len(copt) > 1 else "") + " | " + " | ".join(cells) +
                   f" | {walk} |")
    return out + [""]


def _map_size(mapfile: str) -> Tuple[int, int]:
    w = h = 0
    with open(REPO / mapfile) as f:
        for line in f:
            if line.startswith("width"):
                w = int(line.split()[1])
            elif line.startswith("height"):
                h = int(line.split()[1])
            elif line.strip() == "map":
                break
    return w, h


TASKS = {"steps": task_steps, "thesis": task_thesis, "iteration-cost": task_iteration_cost, "scaling": task_scaling, "threads": task_threads, "python": task_python,
         "quality": task_quality, "quality-thesis": task_quality_thesis, "report": task_report}


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("tasks", nargs="+", choices=[*TASKS, "all"])
    ap.add_argument("--repeats", type=int, default=5, help="threads, python: repetitions of each timing (default 5)")
    ap.add_argument("--large-runs", type=int, default=4, help="scaling: runs on the large maps (default 4)")
    ap.add_argument("--buckets", type=int, default=6, help="quality: buckets spread over each map (default 6)")
    ap.add_argument("--force", action="store_true", help="quality: rerun maps that have results")
    ap.add_argument("--rebuild-prof", action="store_true", help="steps: reconfigure build/prof")
    args = ap.parse_args(argv)
    if not BENCH.exists():
        sys.exit(f"acoga-bench is not built at {BENCH} (bash tests/run_all.sh builds it)")
    dirty = subprocess.run(["git", "status", "--porcelain", "cpp", "bench", ":!bench/results", ":!bench/study"], cwd=REPO, capture_output=True,
                           text=True).stdout.strip()
    if dirty and "report" not in args.tasks:
        print("warning: uncommitted changes under cpp/ or bench/; the records' git commit will not match", flush=True)
    RESULTS.mkdir(parents=True, exist_ok=True)
    for task in (list(TASKS) if "all" in args.tasks else args.tasks):
        print(f"== {task} (load average {load():.1f})", flush=True)
        TASKS[task](args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
