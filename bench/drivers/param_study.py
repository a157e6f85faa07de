#!/usr/bin/env python3
"""The parameter study behind acoga's defaults (issue: defaults that beat the published code).

Tuning set: the three classic 20 x 20 maps of public ant-colony path-planning code
(maps/benchmarks/small/, top-left to bottom-right) under the rules `always` (theirs) and
`only_when_no_obstacle`. Held out: 20 x 20 maps this script generates (blocks and U-shaped
traps, seeded), the thesis's maps, and the Moving AI map random-32-32-10.

    python3 bench/run.py param_study sweep  --out bench/results/study     # one-at-a-time sweeps around the defaults
    python3 bench/run.py param_study final  --out bench/results/study     # the defaults and the thesis preset, 100 seeds
    python3 bench/run.py param_study final  --out bench/results/study/pheromone=mmas --param pheromone=mmas   # a named option

Each writes CSV rows (one per map, rule, algorithm and setting) and prints a summary; the
write-up is bench/param_study.md.
"""

from __future__ import annotations

import argparse
import csv
import time
from pathlib import Path
from typing import Dict, Iterable, List, Optional, Sequence, Tuple

import numpy as np

import acoga


from .common import REPO

BENCHMARKS = REPO / "maps" / "benchmarks"
CLASSIC = ["aco20_classic_112obst", "aco20_winsleo_51obst", "aco20_weilei001_118obst"]
RULES = ["always", "only_when_no_obstacle"]
COLONIES = [p.name for p in acoga.PLANNERS if p.pheromone]  # the colony sweeps' planners
GA_PLANNERS = [p.name for p in acoga.PLANNERS if p.population and not p.pheromone]  # the GA sweeps'

Case = Tuple[str, acoga.Grid, int, int, str]


def classic_cases() -> List[Case]:
    out = []
    for name in CLASSIC:
        g = acoga.Grid.from_array(np.loadtxt(BENCHMARKS / "small" / f"{name}.txt"))
        for rule in RULES:
            out.append((name, g, g.serial(0, 19), g.serial(19, 0), rule))
    return out


def generated_map(seed: int, size: int = 20) -> np.ndarray:
    """Rectangular blocks and U-shaped traps opening toward the top-left start, kept off the
    start and goal corners; regenerated until the goal is reachable under both rules."""
    rng = np.random.default_rng(seed)
    while True:
        a = np.zeros((size, size), dtype=np.uint8)
        for _ in range(rng.integers(4, 8)):
            h, w = rng.integers(1, 5), rng.integers(1, 5)
            r, c = rng.integers(0, size - h), rng.integers(0, size - w)
            a[r:r + h, c:c + w] = 1
        for _ in range(rng.integers(1, 4)):  # a U opening up-left: walls right and below
            d = rng.integers(3, 6)
            r, c = rng.integers(1, size - d - 1), rng.integers(1, size - d - 1)
            a[r:r + d, c + d - 1] = 1
            a[r + d - 1, c:c + d] = 1
        a[:3, :3] = 0
        a[-3:, -3:] = 0
        g = acoga.Grid.from_array(a)
        if all(np.isfinite(acoga.shortest_path(g, g.serial(0, size - 1), g.serial(size - 1, 0), r)[0]) for r in RULES):
            return a


def held_out_cases() -> List[Case]:
    out = []
    for seed in range(6):
        g = acoga.Grid.from_array(generated_map(1000 + seed))
        for rule in RULES:
            out.append((f"generated{seed}", g, g.serial(0, 19), g.serial(19, 0), rule))
    for case in acoga.load_cases():
        out.append((case.id, case.grid(), case.start, case.goal, "always"))
    g = acoga.Grid.from_file(BENCHMARKS / "movingai" / "random-32-32-10.map")
    scen = acoga.read_scenarios(BENCHMARKS / "movingai" / "random-32-32-10-random-1.scen")
    longest = sorted(scen, key=lambda s: -s.optimal_length)[:3]
    for i, s in enumerate(longest):
        out.append((f"random-32-32-10#{s.line}", g, s.start_serial(g), s.goal_serial(g), "only_when_no_obstacle"))
    return out


def evaluate(cases: Sequence[Case], algorithms: Sequence[str], runs: int, preset: str = "default",
             **params: acoga.planning.ParamValue) -> List[Dict[str, object]]:
    rows = []
    for name, g, s, t, rule in cases:
        for algorithm in algorithms:
            rs = acoga.plan_many(g, s, t, algorithm, runs, diagonal=rule, preset=preset, **params)
            rows.append({
                "map": name, "rule": rule, "algorithm": algorithm, "runs": runs,
                "success_rate": 100 * float(np.mean([r.gap < 1e-9 for r in rs])),
                "mean_gap_pct": 100 * float(np.mean([r.gap for r in rs])),
                "arrival_rate": 100 * float(np.mean([acoga.indexes.arrival_share(r.to_dict()) for r in rs])),
                "mean_ms": 1000 * float(np.mean([r.seconds for r in rs])),
            })
    return rows


SWEEPS: Dict[str, Iterable[object]] = {
    "beta": [0, 1, 2, 3, 5, 7, 9],
    "q0": [0.0, 0.3, 0.5, 0.7, 0.9],
    "rho": [0.1, 0.3, 0.5, 0.7, 0.9],
    "global_rate": [0.1, 0.5, 1.0],
    "dead_end": ["drop", "backtrack"],
    "ants": [10, 20, 40, 80],
    "reinforce": ["iteration_best", "best_so_far"],
    "shortcut": ["off", "on"],
    "pheromone": ["acs", "as", "mmas"],
}
GA_SWEEPS: Dict[str, Iterable[object]] = {
    "mutation_rate": [0.1, 0.2, 0.5, 0.8],
    "crossover_rate": [0.5, 0.8, 1.0],
    "population": [20, 40, 80],
    "elitism": [0, 1, 4],
}


def write_rows(rows: List[Dict[str, object]], path: Path) -> None:
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def sweep(out: Path, runs: int) -> None:
    cases = classic_cases()
    rows: List[Dict[str, object]] = []
    for sweeps, algorithms in ((SWEEPS, COLONIES), (GA_SWEEPS, GA_PLANNERS)):
        for param, values in sweeps.items():
            for value in values:
                t0 = time.perf_counter()
                got = evaluate(cases, algorithms, runs, **{param: value})
                for r in got:
                    rows.append({"parameter": param, "value": value, **r})
                rate = np.mean([r["success_rate"] for r in got])
                gap = np.mean([r["mean_gap_pct"] for r in got])
                print(f"{param:>14} = {value!s:<15} success {rate:5.1f}%  mean gap {gap:5.2f}%  "
                      f"({time.perf_counter() - t0:.0f} s)", flush=True)
    write_rows(rows, out / "sweeps.csv")


def final(out: Path, runs: int, params: Dict[str, acoga.planning.ParamValue]) -> None:
    """The defaults and the thesis preset; with params, the defaults with those changed alone."""
    rows: List[Dict[str, object]] = []
    for label, cases in (("tuning", classic_cases()), ("held_out", held_out_cases())):
        for preset in ("default",) if params else ("default", "thesis"):
            got = evaluate(cases, acoga.ALGORITHMS, runs, preset=preset, **params)
            for r in got:
                rows.append({"set": label, "preset": preset, **r})
            for r in got:
                print(f"{label:8} {preset:7} {r['map']:28} {r['rule'][:6]:6} {r['algorithm']:6} "
                      f"success {r['success_rate']:5.1f}%  gap {r['mean_gap_pct']:5.2f}%", flush=True)
    write_rows(rows, out / "final.csv")


def final_table(out: Path, label: str) -> List[str]:
    """The Markdown table of final.csv's ``tuning`` or ``held_out`` set: per map, rule and preset,
    each algorithm's success rate and mean gap (a column per algorithm the rows hold)."""
    with open(out / "final.csv", newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["set"] == label]
    cells = {(r["map"], r["rule"], r["preset"], r["algorithm"]):
             f"{float(r['success_rate']):.0f}% / {float(r['mean_gap_pct']):.2f}%" for r in rows}
    algorithms = list(dict.fromkeys(r["algorithm"] for r in rows))
    lines = ["| map | rule | preset | " + " | ".join(f"{a.upper()} success / gap" if i == 0 else a.upper()
                                                  for i, a in enumerate(algorithms)) + " |",
             "|---|---|---|" + "---|" * len(algorithms)]
    keys = dict.fromkeys((r["preset"], r["map"], r["rule"]) for r in rows)
    for preset, name, rule in sorted(keys, key=lambda k: (k[0] != "default",)):
        lines.append(f"| {name} | {rule} | {preset} | "
                     + " | ".join(cells.get((name, rule, preset, a), "-") for a in algorithms) + " |")
    return lines


def tables(out: Path) -> None:
    """The Markdown tables of bench/param_study.md's "Tuning set" and "Held-out set" from final.csv."""
    for label, title in (("tuning", "Tuning set"), ("held_out", "Held-out set")):
        print(f"### {title}\n\n" + "\n".join(final_table(out, label)) + "\n")


def main(argv: Optional[List[str]] = None) -> int:
    p = argparse.ArgumentParser(prog="bench/run.py param_study", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["sweep", "final", "tables"])
    p.add_argument("--out", type=Path, default=REPO / "bench" / "results" / "study")
    p.add_argument("--runs", type=int, default=None, help="seeds per setting (sweep 20, final 100)")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="final: the defaults with this changed (repeatable), e.g. --param pheromone=mmas --out bench/results/study/pheromone=mmas")
    a = p.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    if a.what == "sweep":
        sweep(a.out, a.runs or 20)
    elif a.what == "final":
        params = {k: acoga.parse_param(k, v) for k, v in (o.split("=", 1) for o in a.param)}
        final(a.out, a.runs or 100, params)
    else:
        tables(a.out)
    return 0

