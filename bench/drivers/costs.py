"""What the core costs: instructions per ant step, an iteration against a run's setup, one case
a map from 10 x 10 to 512 x 512, threads, and Python against the CLI. Raw results under
bench/results/<protocol>/; the tables bench/docs_numbers.py writes into the docs are this
module's ``*_table`` functions of them.

    python3 bench/run.py costs TASK... [options]     (from the repository root; ``all``: every task)

Tasks:
  steps     instructions per ant step: valgrind --tool=callgrind on ACA, map04 1 -> 100,
            counted in the construction (the ants' steps) and in the whole run (the planner's run_algorithm); where
            the run's go, by source file (a -g build, build/prof)
  iteration-cost  one short query on open maps from 16 x 16 to 1024 x 1024: an iteration's cost
            against the per-run setup
  scaling   one case a map, thesis maps to 512 x 512: time per iteration, ant steps per CPU
            second, peak memory (--threads 2: two runs in flight), arrival rate, gap; A* beside it
  threads   throughput of acoga-bench --threads 1 against 2, and of acoga.plan_many workers 1
            against 2 (wall clock, repeated, with the load average at the time)
  python    acoga.plan against acoga-bench on the same runs

It needs acoga-bench built, valgrind for ``steps``, and the acoga package importable (run it
with the Python that has acoga installed). Results carry the git commit of the build; commit first.
"""

from __future__ import annotations

import json
import os
import re
import statistics
import sys
import time
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

from .common import (BENCH, REPO, RESULTS, bench, fmt, load, map_size, mean, med, movingai, optimal, planners_in,
                     read_json, read_jsonl_gz, rel, run, scenarios, thesis_cases, run_tasks, task_parser, write_json,
                     write_jsonl_gz)

PROF = REPO / "build" / "prof"
# Moving AI maps of the scaling table and the quality study, smallest first: (map, scen)
MOVINGAI = [("random-32-32-10", "random-32-32-10-random-1.scen"), ("arena", "arena.map.scen"),
            ("Berlin_0_256", "Berlin_0_256.map.scen"), ("64room_005", "64room_005.map.scen"),
            ("maze512-8-4", "maze512-8-4.map.scen"), ("random512-40-5", "random512-40-5.map.scen")]
# 256 x 256 and 512 x 512 (64room_005 is 512 x 512: 64 rooms): runs of seconds to a minute each
LARGE = ("Berlin_0_256", "64room_005", "maze512-8-4", "random512-40-5")
# The whole run: the planner's own function of the registry's table (one a planner, called through
# it, so never inlined), without the problem's setup and the reference A*.
RUN_FN = "*acoga::detail::run_algorithm<*"
STEP_CASES = [("default", "always"), ("thesis", "always"), ("default", "only_when_no_obstacle")]


# ---------------------------------------------------------------------------------------------
def task_steps(args) -> None:
    """Two counts a case: the construction alone (Colony::walk: the ants' steps with the
    rule, the tabu test and the local update), which is what an ant step costs, and the whole
    run (the planner's run_algorithm: also the per-path work after each construction: writing paths out, the
    shortcut, the global update, the history)."""
    out = {"cases": []}
    for preset, rule in STEP_CASES:
        row = {"preset": preset, "diagonal": rule}
        for part, fn in (("construction", "*acoga::ops::Colony::walk<*"), ("run", RUN_FN)):
            cmd = ["valgrind", "--tool=callgrind", f"--toggle-collect={fn}", "--callgrind-out-file=/dev/null", BENCH,
                   "--map", "maps/map04.map", "--start", "1", "--goal", "100", "--diagonal", rule, "--preset", preset,
                   "--algorithm", "aca", "--runs", "3", "--threads", "1", "--no-progress"]
            r = run(cmd)
            collected = int(re.search(r"Collected : ([\d,]+)", r.stderr).group(1).replace(",", ""))
            if collected == 0:  # the function was inlined or renamed: no count is not a count of 0
                sys.exit(f"costs steps: callgrind collected nothing in {fn} (is it still a function of its own?)")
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
    cg = PROF / "callgrind.map04.out"
    r = run(["valgrind", "--tool=callgrind", f"--toggle-collect={RUN_FN}", f"--callgrind-out-file={cg}",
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
    write_json(RESULTS / "steps" / "steps.json", out)


# ---------------------------------------------------------------------------------------------
def scaling_cases() -> List[Tuple[str, List[str]]]:
    cases = [(c.id, ["--map", rel(c.map), "--start", str(c.start), "--goal", str(c.goal), "--diagonal", c.diagonal])
             for c in thesis_cases()]
    for name, scen in MOVINGAI:  # the file's last (longest) scenario
        n = len(scenarios(movingai(scen)))
        cases.append((name, ["--map", movingai(name + ".map"), "--scen", movingai(scen), "--scenarios", f"{n - 1}:{n}"]))
    return cases


def task_scaling(args) -> None:
    import acoga  # noqa: PLC0415  (every planner the core has)
    records = []
    for name, case in scaling_cases():
        runs = str(args.large_runs) if name in LARGE else "20"
        for alg in [*acoga.ALGORITHMS, "astar"]:
            recs = bench(*case, "--algorithm", alg, "--runs", runs if alg != "astar" else "5", "--threads", "2")
            for r in recs:
                r["case_name"] = name
            records += recs
            print(f"    {name} {alg}: peak {recs[-1]['peak_rss_mb']:.1f} MB, load {load():.1f}")
    write_jsonl_gz(RESULTS / "scaling" / "runs.jsonl.gz", records)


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
            recs = bench("--map", str(path), "--start", "3,3", "--goal", "13,13", "--algorithm", "aca", "--runs",
                            "10", "--threads", "1", "--param", f"iterations={its}", "--param", "stall=0")
            row[f"cpu_{its}"] = med(r["cpu_seconds"] for r in recs)
            row[f"steps_{its}"] = med(r["ant_steps"] for r in recs)
            row["peak_rss_mb"] = recs[-1]["peak_rss_mb"]
        row["iteration_ms"] = (row["cpu_1001"] - row["cpu_1"]) / 1000 * 1e3
        row["setup_ms"] = row["cpu_1"] * 1e3 - row["iteration_ms"]
        row["steps_per_iteration"] = (row["steps_1001"] - row["steps_1"]) / 1000
        out.append(row)
        print(f"    {n} x {n}: {row['iteration_ms']:.3f} ms an iteration, setup {row['setup_ms']:.2f} ms")
    write_json(RESULTS / "iteration_cost" / "iteration_cost.json", out)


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
    write_json(RESULTS / "threads" / "threads.json", {"cpus": os.cpu_count(), "cases": out})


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
            cli = bench("--map", mapfile, "--start", str(start), "--goal", str(goal), "--diagonal", rule,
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
    write_json(RESULTS / "python" / "python.json", out)


# ---------------------------------------------------------------------------------------------
# The tables of the results, as bench/docs_numbers.py writes them into the docs.
def steps_table() -> List[str]:
    s = read_json(RESULTS / "steps" / "steps.json")
    out = ["| preset | diagonal rule | ant steps | construction: instructions | per step | whole run: instructions | per step |",
           "|---|---|---|---|---|---|---|"]
    for c in s["cases"]:
        out.append(f"| {c['preset']} | {c['diagonal']} | {c['ant_steps']:,} | {c['construction_instructions']:,} | "
                   f"{c['construction_per_step']:.1f} | {c['run_instructions']:,} | {c['run_per_step']:.1f} |")
    out += ["", "The whole run by source file (default preset, rule always; a -g build, inlined code counted where it "
                "is written):", "", "| file | per step |", "|---|---|"]
    out += [f"| {k} | {v:.1f} |" for k, v in s["breakdown_per_step"].items()]
    return out


def iteration_cost_table() -> List[str]:
    out = ["| map | ms an iteration | ant steps an iteration | setup ms a run | peak MB |", "|---|---|---|---|---|"]
    for r in read_json(RESULTS / "iteration_cost" / "iteration_cost.json"):
        out.append(f"| {r['size']} x {r['size']} | {r['iteration_ms']:.3f} | {r['steps_per_iteration']:.0f} | "
                   f"{r['setup_ms']:.2f} | {r['peak_rss_mb']:.1f} |")
    return out


def scaling_table() -> List[str]:
    recs = read_jsonl_gz(RESULTS / "scaling" / "runs.jsonl.gz")
    out = ["| case | map | c* | planner | runs | ms / iteration | ant steps / iteration | ant steps / s | peak MB | "
           "arrived | optimal | mean gap | A* ms | ms a run |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name in dict.fromkeys(r["case_name"] for r in recs):
        rs = [r for r in recs if r["case_name"] == name]
        astar = [r for r in rs if r["algorithm"] == "astar"]
        w, h = map_size(rs[0]["map"])
        for alg in planners_in(rs):
            a = [r for r in rs if r["algorithm"] == alg]
            out.append(
                f"| {name} | {w}x{h} | {a[0]['optimal_length']:.1f} | {alg} | {len(a)} | "
                f"{fmt(med(r['cpu_seconds'] / max(1, r['iterations']) * 1e3 for r in a), '.3g')} | "
                f"{fmt(med(r['ant_steps'] / max(1, r['iterations']) if r['ant_steps'] else None for r in a), '.3g')} | "
                f"{fmt(med(r['ant_steps'] / r['cpu_seconds'] if r['ant_steps'] else None for r in a), '.3g')} | "
                f"{max(r['peak_rss_mb'] for r in a):.1f} | {fmt(mean(r['arrival_rate'] for r in a) * 100, '.0f')}% | "
                f"{100 * sum(optimal(r) for r in a) / len(a):.0f}% | {fmt(mean(r['gap'] for r in a) * 100, '.1f')}% | "
                f"{fmt(med(r['cpu_seconds'] for r in astar) * 1e3, '.3g')} | "
                f"{fmt(med(r['cpu_seconds'] for r in a) * 1e3, '.3g')} |")
    return out


def threads_table() -> List[str]:
    out = ["| what | 1 thread s | 2 threads s | speed-up | load average during |", "|---|---|---|---|---|"]
    for c in read_json(RESULTS / "threads" / "threads.json")["cases"]:
        out.append(f"| {c['what']} | {med(c['seconds_1']):.3f} | {med(c['seconds_2']):.3f} | {c['speedup']:.2f} | "
                   f"{min(c['load']):.1f} to {max(c['load']):.1f} |")
    return out


def python_table() -> List[str]:
    out = ["| case | runs a round | rounds | Python CPU ms | CLI CPU ms | Python wall ms | CLI wall ms | "
           "Python costs more by | range over the rounds | paired, same call |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in read_json(RESULTS / "python" / "python.json"):
        lo, hi = r["overhead_cpu_range"]
        out.append(f"| {r['case']} | {r['runs']} | {len(r['rounds'])} | {r['python_cpu_ms']:.3f} | {r['cli_cpu_ms']:.3f} | "
                   f"{r['python_wall_ms']:.3f} | {r['cli_wall_ms']:.3f} | {100 * r['overhead_cpu']:.1f}% | "
                   f"{100 * lo:.1f}% to {100 * hi:.1f}% | {100 * r['paired_overhead']:.2f}% |")
    return out


TASKS = {"steps": task_steps, "iteration-cost": task_iteration_cost, "scaling": task_scaling, "threads": task_threads,
         "python": task_python}


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = task_parser("costs", __doc__, TASKS)
    ap.add_argument("--repeats", type=int, default=5, help="threads, python: repetitions of each timing (default 5)")
    ap.add_argument("--large-runs", type=int, default=4, help="scaling: runs on the large maps (default 4)")
    ap.add_argument("--rebuild-prof", action="store_true", help="steps: reconfigure build/prof")
    return run_tasks(TASKS, ap.parse_args(argv))
