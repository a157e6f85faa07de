"""Peak memory of one run against the map's size: acoga-bench (one thread, one run) on open maps
of growing size and on the Moving AI 256 x 256 and 512 x 512 maps, every planner; a
least-squares line through the open maps gives the bytes a run needs per cell.

    python3 bench/run.py memory_by_map_size [--bench build/cpp/bench/acoga-bench] [--sizes 256,512,...]

Prints a markdown table (docs/limits.md). `peak_rss_mb` is the process's VmHWM, so each
measurement is a process of its own; the query is short ((3, 3) to (13, 13)), so the ants'
walks stay short and what grows is the per-cell state: the grid, the move table, the distances
to the goal, the pheromone field, the A* arrays and the ants' tabu bits.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import tempfile
from pathlib import Path
from typing import List, Optional

from .common import BENCH, REPO, map_size, rel

MOVINGAI = [("Berlin_0_256", 0), ("maze512-8-4", 0), ("random512-40-5", 0)]


def open_map(path: Path, n: int) -> None:
    row = "." * n + "\n"
    path.write_text(f"type octile\nheight {n}\nwidth {n}\nmap\n" + row * n)


def peak(bench: str, args: list) -> dict:
    out = subprocess.run([bench, *args, "--runs", "1", "--threads", "1", "--no-progress",
                          "--param", "iterations=3", "--param", "generations=1"],
                         capture_output=True, text=True, check=True).stdout
    return json.loads(out.splitlines()[-1])


def main(argv: Optional[List[str]] = None) -> None:
    import acoga  # noqa: PLC0415  (every planner the core has)
    ap = argparse.ArgumentParser(prog="bench/run.py memory_by_map_size")
    ap.add_argument("--bench", default=str(BENCH))
    ap.add_argument("--sizes", default="64,256,512,1024,2048,4096")
    ap.add_argument("--algorithms", default=",".join(acoga.ALGORITHMS))
    a = ap.parse_args(argv)
    sizes = [int(s) for s in a.sizes.split(",")]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            m = Path(tmp) / f"open{n}.map"
            open_map(m, n)
            for alg in a.algorithms.split(","):
                r = peak(a.bench, ["--map", str(m), "--start", "3,3", "--goal", "13,13", "--algorithm", alg])
                rows.append((f"open {n} x {n}", n * n, alg, r["peak_rss_mb"]))
            m.unlink()
    for name, _ in MOVINGAI:
        m = REPO / "maps" / "benchmarks" / "movingai" / f"{name}.map"
        w, h = map_size(rel(m))
        for alg in a.algorithms.split(","):
            # The file's first scenario: a short one, so the walk is small beside the map.
            r = peak(a.bench, ["--map", str(m), "--scen", str(m) + ".scen", "--scenarios", "0:1", "--algorithm", alg])
            rows.append((name, w * h, alg, r["peak_rss_mb"]))
    print("| map | cells | planner | peak RSS MB |\n|---|---|---|---|")
    for name, cells, alg, mb in rows:
        print(f"| {name} | {cells:,} | {alg} | {mb:.1f} |")
    for alg in a.algorithms.split(","):
        pts = [(c, mb) for name, c, al, mb in rows if al == alg and name.startswith("open")]
        mx = sum(c for c, _ in pts) / len(pts)
        my = sum(mb for _, mb in pts) / len(pts)
        slope = sum((c - mx) * (mb - my) for c, mb in pts) / sum((c - mx) ** 2 for c, _ in pts)
        print(f"\n{alg}: {slope * 2**20:.1f} bytes per cell + {my - slope * mx:.1f} MB (least squares over the open maps)",
              end="")
    print()

