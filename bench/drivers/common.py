"""What every driver shares: where the repository, the results and acoga-bench are, running
acoga-bench and reading its records, and the few statistics the tables take of them."""

from __future__ import annotations

import gzip
import json
import math
import os
import statistics
import subprocess
import sys
from functools import lru_cache
from pathlib import Path
from typing import Iterable, List, Sequence, Tuple

REPO = Path(__file__).resolve().parents[2]
RESULTS = REPO / "bench" / "results"
BENCH = Path(os.environ.get("ACOGA_BENCH", REPO / "build" / "cpp" / "bench" / "acoga-bench"))
MOVINGAI = "maps/benchmarks/movingai"  # relative to the repository, where acoga-bench runs
THESIS_CASES = REPO / "maps" / "thesis.toml"


def rel(p: Path) -> str:
    return os.path.relpath(p, REPO)


def movingai(name: str) -> str:
    return f"{MOVINGAI}/{name}"


def run(cmd: Sequence[object], echo: bool = True) -> subprocess.CompletedProcess:
    """Runs a command in the repository; a failure ends the driver with its stderr."""
    if echo:
        print("  $", " ".join(rel(c) if isinstance(c, Path) else str(c) for c in cmd), flush=True)
    r = subprocess.run([str(c) for c in cmd], cwd=REPO, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"command failed ({r.returncode}): {r.stderr.strip()}")
    return r


def bench(*args: object, echo: bool = True) -> List[dict]:
    """The records of one acoga-bench invocation (JSON Lines on its stdout)."""
    if not BENCH.exists():
        sys.exit(f"acoga-bench is not built at {BENCH} (cmake --build build/cpp --target acoga-bench)")
    r = run([BENCH, *args, "--no-progress"], echo=echo)
    return [json.loads(line) for line in r.stdout.splitlines()]


def write_jsonl_gz(path: Path, records: Iterable[dict]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with gzip.open(path, "wt") as f:
        for r in records:
            f.write(json.dumps(r, separators=(",", ":")) + "\n")


def read_jsonl_gz(path: Path) -> List[dict]:
    with gzip.open(path, "rt") as f:
        return [json.loads(line) for line in f]


def warn_if_dirty() -> None:
    """Records carry the build's commit: a change not committed would not be in it."""
    dirty = subprocess.run(["git", "status", "--porcelain", "cpp", "bench", ":!bench/results"], cwd=REPO,
                           capture_output=True, text=True).stdout.strip()
    if dirty:
        print("warning: uncommitted changes under cpp/ or bench/; the records' git commit will not match", flush=True)


def thesis_cases():
    """The thesis's cases, from maps/thesis.toml (acoga's reader of it)."""
    import acoga  # noqa: PLC0415  (the drivers that only read results do without it)
    return acoga.load_cases(THESIS_CASES)


def scenarios(scen: str):
    """A Moving AI scenario file's scenarios (acoga's reader), ``scen`` relative to the repository."""
    import acoga  # noqa: PLC0415
    return acoga.read_scenarios(REPO / scen)


@lru_cache(maxsize=None)
def map_size(mapfile: str) -> Tuple[int, int]:
    """(width, height) of a map named as a record names it (relative to the repository)."""
    import acoga  # noqa: PLC0415
    grid = acoga.load_map(str(REPO / mapfile)).grid
    return grid.width, grid.height


def load() -> float:
    return os.getloadavg()[0]


def med(xs: Iterable[float]) -> float:
    v = [x for x in xs if x is not None and not (isinstance(x, float) and math.isnan(x))]
    return statistics.median(v) if v else math.nan


def percentile(xs: Iterable[float], q: float) -> float:
    """The q-th quantile by the nearest-rank rule (the smallest value with a share q at or below it)."""
    v = sorted(xs)
    return v[min(len(v) - 1, math.ceil(q * len(v)) - 1)] if v else math.nan


def mean(xs: Iterable[float]) -> float:
    v = [x for x in xs if x is not None]
    return statistics.fmean(v) if v else math.nan


def optimal(r: dict) -> bool:
    return r["status"] == "solved" and abs(r["length"] - r["optimal_length"]) <= 1e-9 * max(1.0, r["optimal_length"])


def fmt(x: float, spec: str) -> str:
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def planners_in(records: Iterable[dict]) -> List[str]:
    """The planners the records hold (A*, the reference, left out), in the order first met: a
    table has a row or a column for each, whatever planners the protocol ran."""
    return [a for a in dict.fromkeys(r["algorithm"] for r in records) if a != "astar"]


def write_json(path: Path, obj) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(obj, indent=1) + "\n")


def read_json(path: Path):
    return json.loads(path.read_text())


def task_parser(prog: str, doc: str, tasks: Iterable[str]):
    """The command line of a driver of named tasks (``all``: every one, in order)."""
    import argparse  # noqa: PLC0415
    ap = argparse.ArgumentParser(prog=f"bench/run.py {prog}", description=doc,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("tasks", nargs="+", choices=[*tasks, "all"])
    return ap


def run_tasks(tasks: dict, args) -> int:
    warn_if_dirty()
    for task in (list(tasks) if "all" in args.tasks else args.tasks):
        print(f"== {task} (load average {load():.1f})", flush=True)
        tasks[task](args)
    return 0
