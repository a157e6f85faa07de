#!/usr/bin/env python3
"""What a query costs before it searches, on the 1,024 x 1,024 city maps: `shortest_path` and
`plan` (ACA, reference on and off) between two adjacent free cells, where the search itself is a
few cells, so what is left is the setup. The first query on a fresh grid pays the grid's move
table (and, without a reference, its connectivity labels); the queries after it reuse them.
Timed in this process with time.perf_counter (the whole Python call) and the record's
cpu_seconds; medians over the repeats; results in bench/results/query_setup/setup.json.

    python3 bench/run.py query_setup run [--repeats N]
    python3 bench/run.py query_setup report
"""
from __future__ import annotations

import argparse
import json
import platform
import statistics
import time
from typing import Callable, Dict, List

from .common import REPO, RESULTS

OUT = RESULTS / "query_setup" / "setup.json"
MAPS = ["Berlin_0_1024", "Boston_0_1024", "Paris_1_1024"]


def _adjacent_pair(grid) -> tuple:
    """The first free cell (in serial order) with a free right-hand neighbour."""
    a = grid.to_array()[::-1]  # a[y, x], y = 0 the bottom row
    for y in range(grid.height):
        for x in range(grid.width - 1):
            if a[y, x] == 0 and a[y, x + 1] == 0:
                return grid.serial(x, y), grid.serial(x + 1, y)
    raise SystemExit("no two adjacent free cells")


def _ms(call: Callable[[], object]) -> float:
    t0 = time.perf_counter()
    call()
    return (time.perf_counter() - t0) * 1e3


def measure(name: str, repeats: int) -> Dict[str, object]:
    import acoga

    path = REPO / "maps" / "benchmarks" / "movingai" / f"{name}.map"
    out: Dict[str, object] = {"map": name}
    grid = acoga.Grid.from_file(path)
    s, t = _adjacent_pair(grid)
    out["first_shortest_path_ms"] = _ms(lambda: acoga.shortest_path(grid, s, t))
    out["shortest_path_ms"] = statistics.median(_ms(lambda: acoga.shortest_path(grid, s, t)) for _ in range(repeats))
    for reference in (True, False):
        fresh = acoga.Grid.from_file(path)  # its own move table and labels: the first query pays them
        key = "reference" if reference else "no_reference"
        runs: List[acoga.Result] = []
        first_ms = _ms(lambda: runs.append(acoga.plan(fresh, s, t, "aca", reference=reference)))
        out[f"first_plan_{key}_ms"] = first_ms
        out[f"first_plan_{key}_cpu_ms"] = runs[0].cpu_seconds * 1e3
        calls, cpus = [], []
        for _ in range(repeats):
            runs.clear()
            calls.append(_ms(lambda: runs.append(acoga.plan(fresh, s, t, "aca", reference=reference))))
            cpus.append(runs[0].cpu_seconds * 1e3)
        out[f"plan_{key}_ms"] = statistics.median(calls)
        out[f"plan_{key}_cpu_ms"] = statistics.median(cpus)
    return out


def run(repeats: int) -> None:
    import acoga

    rows = [measure(name, repeats) for name in MAPS]
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps({"version": acoga.__version__, "host": platform.node(), "cpu": platform.processor(),
                               "repeats": repeats, "rows": rows}, indent=1) + "\n")
    print(f"wrote {OUT.relative_to(REPO)}")
    report()


def table() -> List[str]:
    """The committed results as a Markdown table (bench/docs_numbers.py writes it into the docs)."""
    doc = json.loads(OUT.read_text())
    cols = [("first_shortest_path_ms", "first shortest_path"), ("shortest_path_ms", "shortest_path"),
            ("first_plan_reference_ms", "first plan"), ("plan_reference_ms", "plan"),
            ("plan_reference_cpu_ms", "plan's cpu_seconds"), ("first_plan_no_reference_ms", "first plan, no reference"),
            ("plan_no_reference_ms", "plan, no reference"), ("plan_no_reference_cpu_ms", "its cpu_seconds")]
    lines = ["| map (ms) | " + " | ".join(label for _, label in cols) + " |", "|---|" + "---:|" * len(cols)]
    lines += [f"| {r['map']} | " + " | ".join(f"{r[c]:.2f}" for c, _ in cols) + " |" for r in doc["rows"]]
    lines.append(f"\nacoga {doc['version']} on {doc['host']}; medians of {doc['repeats']} calls after the first on a "
                 "grid; \"first\" is the first call on a freshly loaded grid, which builds its move table (and, "
                 "without a reference, its connectivity labels).")
    return lines


def report() -> None:
    print("\n".join(table()))


def main(argv: List[str]) -> int:
    ap = argparse.ArgumentParser(prog="bench/run.py query_setup", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="task", required=True)
    r = sub.add_parser("run", help="measure, write the results, print the table")
    r.add_argument("--repeats", type=int, default=21)
    sub.add_parser("report", help="print the table of the committed results")
    a = ap.parse_args(argv)
    if a.task == "run":
        run(a.repeats)
    else:
        report()
    return 0
