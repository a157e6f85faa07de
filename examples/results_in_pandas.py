"""Load run records into a pandas DataFrame and group them.

Every ``acoga experiment``, ``acoga campaign`` and ``acoga reproduce`` writes its runs to a
``runs.jsonl`` file, one JSON record a line (the query, every parameter value, length, c*,
seconds, path, history). pandas reads it in one call; this script then adds the gap to c* and
summarises it per case, setting and algorithm (those of the columns the file has).

    python examples/results_in_pandas.py --runs runs/smoke/runs.jsonl --out /tmp/pandas
    python examples/results_in_pandas.py --out /tmp/pandas     # makes a runs.jsonl first

Without ``--runs`` it first runs ``acoga experiment`` (all four planners, 10 seeds, on the
thesis's map04) into OUT/experiment. ``--quick``: 3 seeds and a tiny colony, for tests.
Writes OUT/summary.csv. Needs pandas (``pip install pandas``).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

import pandas as pd

MAP04 = Path(__file__).resolve().parents[1] / "maps" / "map04.map"


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description="Run records in a pandas DataFrame, grouped.")
    p.add_argument("--runs", type=Path, help="a runs.jsonl (default: run a small experiment first)")
    p.add_argument("--out", type=Path, default=Path("."), help="output directory")
    p.add_argument("--quick", action="store_true", help="3 seeds and tiny planner settings, for tests")
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    runs = args.runs
    if runs is None:
        exp = args.out / "experiment"
        fast = ["--runs", "3", "--param", "ants=5", "--param", "iterations=5"] if args.quick else ["--runs", "10"]
        subprocess.run([sys.executable, "-m", "acoga", "experiment", str(MAP04), "--diagonal", "always",
                        "--out", str(exp), *fast], check=True, stdout=subprocess.DEVNULL)
        runs = exp / "runs.jsonl"

    df = pd.read_json(runs, lines=True)
    print(f"{runs}: {len(df)} runs, {len(df.columns)} columns")
    df["solved"] = df["status"] == "solved"
    df["gap_pct"] = 100 * (df["length"] - df["optimal_length"]) / df["optimal_length"]
    keys = [k for k in ("case", "setting", "algorithm") if k in df.columns]
    summary = df.groupby(keys).agg(
        runs=("seed", "size"),
        success_pct=("solved", lambda s: 100 * s.mean()),
        mean_gap_pct=("gap_pct", "mean"),
        optimal_pct=("gap_pct", lambda g: 100 * (g < 1e-9).mean()),
        median_ms=("seconds", lambda s: 1000 * s.median()),
    )
    summary.to_csv(args.out / "summary.csv")
    with pd.option_context("display.width", 160, "display.max_columns", None, "display.float_format", "{:.2f}".format):
        print(summary)
    print(f"wrote {args.out / 'summary.csv'}")


if __name__ == "__main__":
    main()
