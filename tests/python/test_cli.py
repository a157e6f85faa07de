"""The acoga command line: exit codes, one-line errors, and the files each command writes."""

import json
import subprocess
import sys

import pytest

from acoga import ALGORITHMS
from conftest import HANG_SECONDS, REPO

MAP01 = str(REPO / "maps" / "map01.map")


def acoga(*args, timeout=HANG_SECONDS):
    return subprocess.run([sys.executable, "-m", "acoga", *args], capture_output=True, text=True, timeout=timeout)


def test_plan_prints_the_path_and_draws_it(tmp_path):
    out = acoga("plan", MAP01, "--diagonal", "always", "--plot", str(tmp_path / "p.png"))
    assert out.returncode == 0, out.stderr
    assert "length 13.8995 (optimum 13.8995" in out.stdout
    assert (tmp_path / "p.png").read_bytes()[:4] == b"\x89PNG"


def test_plan_draws_small_maps_as_text_and_says_so_for_large_ones(tmp_path):
    import numpy as np

    from acoga.cli.main import ASCII_MAP_MAX

    small = acoga("plan", MAP01, "--diagonal", "always")
    lines = small.stdout.splitlines()
    assert small.returncode == 0 and len(lines) == 4 + 10  # map, planner, length, path, then the 10 rows
    assert lines[-1].startswith("S") and lines[4].endswith("G")
    big = tmp_path / "big.npy"
    np.save(big, np.zeros((20, ASCII_MAP_MAX + 1), dtype=np.uint8))
    out = acoga("plan", str(big), "--shortest-path", "--start", "1", "--goal", "2")
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines()[-1] == (f"(the {ASCII_MAP_MAX + 1} x 20 map is too large to draw as text; "
                                           "--plot FILE draws it)")


def test_plan_json_for_every_algorithm_and_a_star():
    for choice in [("--shortest-path",)] + [("--algorithm", a, "--param", "iterations=10") for a in ALGORITHMS]:
        out = acoga("plan", MAP01, *choice, "--json", "--seed", "3")
        assert out.returncode == 0, out.stderr
        rec = json.loads(out.stdout)
        assert rec["valid"] is True and rec["path"][0] == 1 and rec["path"][-1] == 100


def test_experiment_writes_runs_tables_and_plots(tmp_path):
    out = acoga("experiment", MAP01, "--start", "1", "--goal", "100", "--algorithms", "aca,aca-ga", "--runs", "4",
                "--diagonal", "always", "--param", "iterations=15", "--out", str(tmp_path))
    assert out.returncode == 0, out.stderr
    lines = (tmp_path / "runs.jsonl").read_text().splitlines()
    assert len(lines) == 8 and json.loads(lines[0])["param_iterations"] == 15
    for name in ("indexes.csv", "indexes.md", "evolution.png", "lengths.png", "paths.png"):
        assert (tmp_path / name).stat().st_size > 0
    assert "| map01 | ACA |" in out.stdout


@pytest.mark.parametrize(
    "args, message",
    [
        (["plan", "missing.map"], "no such file"),
        (["plan", MAP01, "--param", "betta=1"], "unknown parameter 'betta'"),
        (["plan", MAP01, "--param", "rho=2"], "parameter 'rho' = 2 is out of range"),
        (["plan", MAP01, "--param", "ants=many"], "parameter 'ants' must be a whole number, got 'many'"),
        (["plan", MAP01, "--start", "0"], "start 0 is off the map"),
        (["plan", MAP01, "--start", "3,x"], "expected a serial or x,y"),
        (["plan", MAP01, "--start", "3,400"], "(3, 400) is off the"),
        (["plan", str(REPO / "tests" / "python" / "conftest.py")], "unknown map format"),
        (["experiment", MAP01, "--out", "/tmp/x", "--algorithms", "pso"], "unknown algorithm 'pso'"),
        (["reproduce", "--out", "/tmp/x", "--presets", "fast"], "unknown preset 'fast'"),
        (["reproduce", "--out", "/tmp/x", "--runs", "0"], "--runs must be at least 1"),
    ],
)
def test_bad_input_is_one_line_with_exit_2(args, message):
    out = acoga(*args)
    assert out.returncode == 2
    assert out.stderr.count("\n") == 1 and out.stderr.startswith("acoga: error: ") and message in out.stderr
    assert "Traceback" not in out.stderr


def test_usage_errors_exit_2_and_help_helps():
    assert acoga().returncode == 2
    assert acoga("plan").returncode == 2
    for cmd in ("plan", "experiment", "reproduce", "params"):
        out = acoga(cmd, "--help")
        assert out.returncode == 0 and "usage: acoga" in out.stdout
    assert "--param NAME=VALUE" in acoga("plan", "--help").stdout
    assert "beta" in acoga("params").stdout


def test_unreachable_goal_is_exit_1(tmp_path):
    m = tmp_path / "cut.map"
    m.write_text("type octile\nheight 1\nwidth 3\nmap\n.@.\n")
    out = acoga("plan", str(m), "--start", "1", "--goal", "3")
    assert out.returncode == 1 and "no path: unreachable" in out.stdout


def test_docs_parameter_table_is_the_module_s() -> None:
    # docs/parameters.md's table is `acoga params --markdown`: a parameter added in C++ must show
    # up there.
    from acoga.cli.main import params_markdown

    page = (REPO / "docs" / "parameters.md").read_text()
    assert params_markdown() in page, "regenerate docs/parameters.md's table with `acoga params --markdown`"
