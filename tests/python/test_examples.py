"""Every script in examples/ runs with its --quick settings and does what its docstring says;
a new example without a check here fails the suite, so none can rot unseen."""

import csv
import json
import re
import subprocess
import sys

import pytest

import acoga
from acoga import load_map, shortest_path

from conftest import BENCHMARKS, HANG_SECONDS, REPO

EXAMPLES = REPO / "examples"
TB3 = BENCHMARKS / "ros" / "turtlebot3_navigation2" / "map.yaml"


def run(name, tmp_path, *extra):
    out = subprocess.run([sys.executable, str(EXAMPLES / name), "--out", str(tmp_path / "out"), "--quick", *extra],
                         capture_output=True, text=True, timeout=HANG_SECONDS, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    return out.stdout, tmp_path / "out"


def is_png(path):
    return path.read_bytes()[:4] == b"\x89PNG"


def check_plan_ros_in_metres(tmp_path):
    stdout, out = run("plan_ros_in_metres.py", tmp_path)
    length, optimum, gap = map(float, re.search(r"length ([\d.]+) m, optimum ([\d.]+) m, gap ([\d.]+) %", stdout).groups())
    m = load_map(TB3).inflated(0.105)
    c_star, _ = shortest_path(m.grid, m.info.serial_at(-2, -0.5), m.info.serial_at(1.5, 1.5), "only_when_no_obstacle")
    assert optimum == pytest.approx(c_star * 0.05, abs=1e-3)
    assert length >= optimum and gap == pytest.approx(100 * (length - optimum) / optimum, abs=0.02)
    with open(out / "path.csv") as f:
        points = [(float(r["x"]), float(r["y"])) for r in csv.DictReader(f)]
    # The path's ends are the centres of the cells holding the world points asked for.
    assert abs(points[0][0] + 2) <= 0.05 and abs(points[0][1] + 0.5) <= 0.05
    assert abs(points[-1][0] - 1.5) <= 0.05 and abs(points[-1][1] - 1.5) <= 0.05
    assert is_png(out / "plan.png")


def check_compare_planners_on_scenarios(tmp_path):
    stdout, out = run("compare_planners_on_scenarios.py", tmp_path)
    with open(out / "gaps.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 4 * len(acoga.ALGORITHMS) and {r["algorithm"] for r in rows} == set(acoga.ALGORITHMS)
    for r in rows:
        assert float(r["c_star"]) > 0 and float(r["gap_pct"]) >= -1e-6
        assert float(r["length"]) == pytest.approx(float(r["c_star"]) * (1 + float(r["gap_pct"]) / 100))
    names = "|".join(re.escape(a) for a in acoga.ALGORITHMS)
    table = re.findall(rf"^({names}) +(\d+)/(\d+) +([\d.-]+) +([\d.-]+)$", stdout, re.M)
    assert len(table) == len(acoga.ALGORITHMS)
    for algorithm, solved, total, mean, worst in table:
        gaps = [float(r["gap_pct"]) for r in rows if r["algorithm"] == algorithm]
        assert (int(solved), int(total)) == (4, 4)
        assert float(mean) == pytest.approx(sum(gaps) / 4, abs=0.01) and float(worst) == pytest.approx(max(gaps), abs=0.01)
    assert is_png(out / "gap_vs_cstar.png")


def check_small_campaign(tmp_path):
    stdout, out = run("small_campaign.py", tmp_path)
    lines = (out / "run" / "runs.jsonl").read_text().splitlines()
    # 4 cases (2 maps, 2 scenarios) x every planner x 2 settings x 2 seeds.
    runs = 4 * len(acoga.ALGORITHMS) * 2 * 2
    assert len(lines) == runs and all(json.loads(line)["campaign"] == "small" for line in lines)
    assert "# Campaign `small`" in stdout and f"Runs in `runs.jsonl`: {runs} of {runs}." in stdout
    assert (out / "run" / "indexes.csv").stat().st_size > 0


def check_results_in_pandas(tmp_path):
    stdout, out = run("results_in_pandas.py", tmp_path)
    runs = out / "experiment" / "runs.jsonl"
    records = [json.loads(line) for line in runs.read_text().splitlines()]
    assert f"{runs}: {len(records)} runs" in stdout
    with open(out / "summary.csv") as f:
        rows = list(csv.DictReader(f))
    assert sorted(r["algorithm"] for r in rows) == sorted(acoga.ALGORITHMS)
    for r in rows:
        mine = [x for x in records if x["algorithm"] == r["algorithm"]]
        gaps = [100 * (x["length"] - x["optimal_length"]) / x["optimal_length"] for x in mine]
        assert int(r["runs"]) == len(mine) == 3 and float(r["success_pct"]) == 100
        assert float(r["mean_gap_pct"]) == pytest.approx(sum(gaps) / 3, abs=1e-9)
    # And on a file given with --runs: the same summary.
    again, _ = run("results_in_pandas.py", tmp_path / "again", "--runs", str(runs))
    assert (tmp_path / "again" / "out" / "summary.csv").read_text() == (out / "summary.csv").read_text()


def check_first_hour(tmp_path):
    stdout, out = run("first_hour.py", tmp_path)
    with open(out / "runs.csv") as f:
        rows = list(csv.DictReader(f))
    # Every planner, 3 seeds (--quick), under the plain preset, on the ROS map in metres.
    assert sorted((r["algorithm"], int(r["seed"])) for r in rows) == sorted(
        (a, s) for a in acoga.ALGORITHMS for s in range(3))
    assert {r["param_relay"] for r in rows} == {"0"} and {r["param_shortcut"] for r in rows} == {"off"}
    m = load_map(BENCHMARKS / "ros" / "nav2_system_tests" / "map_circular.yaml").inflated(0.2)
    c_star, _ = shortest_path(m.grid, m.info.serial_at(-2, -0.5), m.info.serial_at(1.8, 0.6), "only_when_no_obstacle")
    assert [float(r["optimal_length"]) for r in rows] == pytest.approx([c_star] * len(rows))
    assert f"c* {c_star * m.info.resolution:.3f} m" in stdout
    with open(out / "summary.csv") as f:
        summary = {r["algorithm"]: r for r in csv.DictReader(f)}
    assert list(summary) == list(acoga.ALGORITHMS)
    for a, s in summary.items():
        mine = [r for r in rows if r["algorithm"] == a]
        arrived = [r for r in mine if r["status"] == "solved"]
        assert float(s["arrived_pct"]) == pytest.approx(100 * len(arrived) / 3)
        assert float(s["mean_length_m"]) == pytest.approx(
            sum(float(r["length"]) for r in arrived) / len(arrived) * m.info.resolution)
    assert is_png(out / "convergence.png") and is_png(out / "paths.png")


def check_drive_a_changing_map(tmp_path):
    stdout, out = run("drive_a_changing_map.py", tmp_path)
    with open(out / "drives.csv") as f:
        rows = list(csv.DictReader(f))
    # Two families, each driven by D* Lite, A* and the planner with reuse none and path.
    assert [(r["family"], r["replanner"]) for r in rows] == [
        (f, d) for f in ("unknown_terrain", "appearing_obstacles")
        for d in ("dstar-lite", "astar", "aca-ga (none)", "aca-ga (path)")]
    m = load_map(BENCHMARKS / "ros" / "nav2_system_tests" / "map_circular.yaml").inflated(0.2)
    start, goal = m.info.serial_at(-2, -0.5), m.info.serial_at(1.8, 0.6)
    c_star, _ = shortest_path(m.grid, start, goal, "only_when_no_obstacle")
    for r in rows:
        assert r["reached"] == "True" and (int(r["start"]), int(r["goal"])) == (start, goal)
        # Nobody drives shorter than c* on the map known from the start (the boxes only add to it).
        assert float(r["travelled"]) >= c_star - 1e-9
        assert float(r["travelled_m"]) == pytest.approx(float(r["travelled"]) * 0.05)
        if r["reuse"]:
            assert float(r["replan_gap_median"] or 0) >= 0
        shown = re.search(rf"^{r['family']} +{re.escape(r['replanner'])} +yes +([\d.]+) +([\d.]+) +(\d+)", stdout, re.M)
        assert shown and float(shown[1]) == pytest.approx(float(r["travelled_m"]), abs=0.005)
        assert int(shown[3]) == int(r["replans"])
    assert (out / "drive.gif").read_bytes()[:6] == b"GIF89a"


CHECKS = {
    "drive_a_changing_map.py": check_drive_a_changing_map,
    "first_hour.py": check_first_hour,
    "plan_ros_in_metres.py": check_plan_ros_in_metres,
    "compare_planners_on_scenarios.py": check_compare_planners_on_scenarios,
    "small_campaign.py": check_small_campaign,
    "results_in_pandas.py": check_results_in_pandas,
}


def test_every_example_has_a_check():
    assert sorted(p.name for p in EXAMPLES.glob("*.py")) == sorted(CHECKS)


def test_every_example_says_what_it_shows_and_how_to_run_it():
    import ast

    for p in EXAMPLES.glob("*.py"):
        doc = ast.get_docstring(ast.parse(p.read_text()))
        assert doc and f"python examples/{p.name}" in doc and "--quick" in doc, p.name


@pytest.mark.parametrize("name", sorted(CHECKS))
def test_example_runs(name, tmp_path):
    (tmp_path / "again").mkdir()
    CHECKS[name](tmp_path)
