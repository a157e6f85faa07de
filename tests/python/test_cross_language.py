"""The same seed gives the same run from the C++ CLI (acoga-bench) and from Python."""

import csv
import json
import os
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

import acoga
from conftest import HANG_SECONDS, MOVINGAI, REPO

BENCH = Path(os.environ.get("ACOGA_BENCH", REPO / "build" / "cpp" / "bench" / "acoga-bench"))


def _bench(*args: str) -> subprocess.CompletedProcess:
    if not BENCH.exists():
        pytest.skip(f"acoga-bench is not built at {BENCH} (tests/run_all.sh builds it)")
    return subprocess.run([str(BENCH), *args], capture_output=True, text=True, timeout=HANG_SECONDS)


@pytest.mark.parametrize("algorithm", acoga.ALGORITHMS)
def test_cli_and_python_agree_run_for_run(algorithm):
    args = ["--map", str(REPO / "maps" / "map03.map"), "--start", "1", "--goal", "100", "--diagonal", "always",
            "--algorithm", algorithm, "--runs", "4", "--seed", "10", "--threads", "2", "--history",
            "--param", "iterations=20", "--param", "beta=2.5", "--no-progress"]
    out = _bench(*args)
    assert out.returncode == 0, out.stderr
    records = [json.loads(line) for line in out.stdout.splitlines()]
    assert [r["seed"] for r in records] == [10, 11, 12, 13]
    grid = acoga.Grid.from_file(REPO / "maps" / "map03.map")
    for rec in records:
        r = acoga.plan(grid, 1, 100, algorithm, seed=rec["seed"], diagonal="always", iterations=20, beta=2.5)
        assert rec["length"] == r.length  # numbers are written with 17 digits: bit-identical
        assert rec["found_iteration"] == r.found_iteration
        assert rec["valid"] is True and rec["status"] == "solved"
        np.testing.assert_array_equal(rec["history"]["best"], r.history["best"])
        mean = np.array([np.nan if v is None else v for v in rec["history"]["mean"]], dtype=float)
        np.testing.assert_array_equal(mean, r.history["mean"])
        assert rec["history"]["arrived"] == r.history["arrived"].tolist()
        assert rec["param_beta"] == 2.5 and rec["param_iterations"] == 20


def _bench_only_fields():
    """The fields docs/api.md lists as acoga-bench's alone, from its table."""
    text = (REPO / "docs" / "api.md").read_text()
    table = text[text.index("<!-- acoga-bench-only fields"):].split("\n\n")[0]
    return {name for row in table.splitlines()[3:] for name in re.findall(r"`(\w+)`", row.split("|")[1])}


def test_cli_record_and_to_dict_are_one_schema(tmp_path):
    """acoga-bench's record and Result.to_dict of the same run: the same keys for the same fields,
    equal values but for the timing, and the fields only acoga-bench writes are the docs' table."""
    args = ["--map", str(REPO / "maps" / "map03.map"), "--start", "1", "--goal", "100", "--diagonal", "always",
            "--algorithm", "ga-aca", "--runs", "1", "--seed", "5", "--history", "--path", "--no-progress",
            "--param", "iterations=12", "--param", "generations=5"]
    out = _bench(*args)
    assert out.returncode == 0, out.stderr
    (bench,) = [json.loads(line) for line in out.stdout.splitlines()]
    grid = acoga.Grid.from_file(REPO / "maps" / "map03.map")
    r = acoga.plan(grid, 1, 100, "ga-aca", seed=5, diagonal="always", iterations=12, generations=5)
    record = r.to_dict()
    assert set(record) <= set(bench)
    assert set(bench) - set(record) == _bench_only_fields()
    timing = {"seconds", "cpu_seconds", "reference_seconds", "reference_cpu_seconds"}
    assert {k: bench[k] for k in set(record) - timing} == {k: record[k] for k in set(record) - timing}
    assert list(bench["history"]) == [c["name"] for c in acoga._core.history_columns()]
    assert all(bench[k] >= 0 and record[k] >= 0 for k in timing)
    assert bench["gap"] == r.gap and bench["arrival_rate"] == pytest.approx(acoga.indexes.arrival_share(record))
    csv_path = tmp_path / "run.csv"
    assert _bench(*args, "--format", "csv", "--output", str(csv_path)).returncode == 0
    with open(csv_path, newline="") as f:
        (row,) = list(csv.DictReader(f))
    history = [f"history.{c}" for c in bench["history"]]
    assert [k for k in row if k.startswith("history")] == history
    assert [int(v) for v in row["history.phase"].split()] == bench["history"]["phase"]


def test_cli_bad_input_is_one_line_and_exit_2(tmp_path):
    bad_map = tmp_path / "bad.map"
    bad_map.write_text("type octile\nheight 2\nwidth 2\nmap\n..\n.x\n")
    arena = MOVINGAI / "arena.map"
    scen = MOVINGAI / "arena.map.scen"
    map01 = str(REPO / "maps" / "map01.map")
    cases = [
        ["--map", str(tmp_path / "none.map"), "--start", "1", "--goal", "2"],
        ["--map", str(bad_map), "--start", "1", "--goal", "2"],
        ["--map", map01, "--start", "1", "--goal", "100", "--algorithm", "pso"],
        ["--map", map01, "--start", "1", "--goal", "100", "--param", "betta=1"],
        ["--map", map01, "--start", "1", "--goal", "100", "--param", "rho=2"],
        ["--map", map01, "--start", "1", "--goal", "100", "--param", "ants=x"],
        ["--map", map01, "--start", "1", "--goal", "100", "--runs", "0"],
        ["--map", map01, "--start", "1", "--goal", "100", "--diagonal", "sometimes"],
        ["--map", map01, "--start", "0", "--goal", "100"],
        ["--map", map01, "--start", "1", "--goal", "9,10"],
        ["--map", map01, "--scen", str(tmp_path / "none.scen")],
        ["--map", str(arena), "--scen", str(scen), "--scenarios", "100:500"],
        ["--map", str(arena), "--scen", str(scen), "--bucket", "999"],
        ["--map", map01, "--scen", str(scen)],  # a scenario file for another map
        ["--map", map01, "--start", "1", "--goal", "100", "--output", str(tmp_path / "no" / "dir.jsonl")],
        ["--map", map01],
        ["--bogus"],
    ]
    for args in cases:
        out = _bench(*args)
        assert out.returncode == 2, (args, out.stdout, out.stderr)
        assert out.stdout == ""
        lines = out.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("acoga-bench: error: "), out.stderr


def test_cli_records_in_jsonl_and_csv_have_the_same_columns(tmp_path):
    common = ["--map", str(MOVINGAI / "arena.map"), "--scen", str(MOVINGAI / "arena.map.scen"),
              "--scenarios", "0:130:40", "--algorithm", "aca,astar", "--runs", "2",
              "--param", "iterations=5", "--no-progress"]
    out = _bench(*common)
    assert out.returncode == 0, out.stderr
    records = [json.loads(line) for line in out.stdout.splitlines()]
    assert len(records) == 4 * 2 * 2
    for r in records:
        assert r["valid"] is True and r["version"] == acoga.__version__
        assert r["optimal_length"] == pytest.approx(r["listed_optimal_length"], abs=1e-3)
        assert r["gap"] >= 0
        assert r["ant_steps"] > 0 if r["algorithm"] == "aca" else r["ant_steps"] == 0
    assert "peak resident memory" in out.stderr and "planner" in out.stderr
    csv_path = tmp_path / "runs.csv"
    out = _bench(*common, "--format", "csv", "--output", str(csv_path))
    assert out.returncode == 0 and out.stdout == "", out.stderr
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == list(records[0])
    assert [float(r["length"]) for r in rows] == [r["length"] for r in records]
