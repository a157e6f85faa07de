"""The query a subcommand plans and how the command line guides: --scen on plan, experiment and
animate, the y convention on a failed x,y query, metres in plan's text, --snap, "did you mean",
`preset` as the option it is, `astar` refused alike by the CLI and the API, one default
planner, and nothing left behind by a failed experiment."""

import json
import re

import pytest

import acoga
from acoga.cli import main
from acoga.planners import DEFAULT_ALGORITHM
from conftest import BENCHMARKS, MOVINGAI, REPO

ARENA = MOVINGAI / "arena.map"
ARENA_SCEN = MOVINGAI / "arena.map.scen"
CIRCULAR = BENCHMARKS / "ros" / "nav2_system_tests" / "map_circular.yaml"
MAP04 = REPO / "maps" / "map04.map"
QUICK = ("--param", "iterations=10", "--param", "ants=10")


def cli(capsys, *args):
    code = main([str(a) for a in args])
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture(scope="module")
def scenario():
    """A long reachable query of arena.map's own file, so that a wrong reading of y shows."""
    return max((s for s in acoga.read_scenarios(ARENA_SCEN) if not s.marked_unreachable),
               key=lambda s: s.optimal_length)


def scen_args(sc):
    return ("--scen", ARENA_SCEN, "--scen-line", sc.line)


def test_plan_scen_plans_the_line_and_reaches_its_optimum(capsys, scenario):
    code, out, err = cli(capsys, "plan", ARENA, *scen_args(scenario), *QUICK, "--json")
    assert code == 0, err
    rec = json.loads(out)
    assert (rec["start"], rec["goal"]) == scenario.serials(acoga.load_map(ARENA))
    assert rec["optimal_length"] == pytest.approx(scenario.optimal_length, abs=1e-6)
    assert rec["length"] >= rec["optimal_length"] - 1e-9 and rec["valid"]
    assert rec["scenario"] == {"line": scenario.line, "optimal_length": scenario.optimal_length}
    _, text, _ = cli(capsys, "plan", ARENA, *scen_args(scenario), "--shortest-path")
    assert f"line {scenario.line}: Moving AI's optimum {scenario.optimal_length:.4f} cells" in text
    assert f"length {scenario.optimal_length:.4f}, " in text


def test_experiment_scen_runs_the_line(capsys, tmp_path, scenario):
    code, out, err = cli(capsys, "experiment", ARENA, *scen_args(scenario), "--algorithms", "aca", "--runs", "2",
                         *QUICK, "--workers", "1", "--out", tmp_path)
    assert code == 0, err
    records = [json.loads(line) for line in (tmp_path / "runs.jsonl").read_text().splitlines()]
    serials = scenario.serials(acoga.load_map(ARENA))
    assert len(records) == 2
    for r in records:
        assert (r["start"], r["goal"]) == serials
        assert r["optimal_length"] == pytest.approx(scenario.optimal_length, abs=1e-6)


def test_animate_scen_runs_the_line(capsys, tmp_path, scenario):
    code, out, err = cli(capsys, "animate", ARENA, *scen_args(scenario), "--algorithm", "aca", *QUICK,
                         "--max-frames", "3", "--dpi", "40", "--out", tmp_path / "a.gif")
    assert code == 0, err
    optimum = float(re.search(r"optimum (\d+\.\d+)", out.splitlines()[-1]).group(1))
    assert optimum == pytest.approx(scenario.optimal_length, abs=1e-4)
    assert (tmp_path / "a.gif").read_bytes()[:3] == b"GIF"


def test_python_plan_takes_a_scenario_and_world_points(scenario):
    m = acoga.load_map(ARENA)
    r = acoga.plan(m, scenario, algorithm="aca", ants=10, iterations=10)
    assert (r.start, r.goal) == scenario.serials(m)
    assert r.optimal_length == pytest.approx(scenario.optimal_length, abs=1e-6)
    with pytest.raises(acoga.Error, match="a Scenario gives both the start and the goal"):
        acoga.plan(m, scenario, 5)
    ros = acoga.load_map(CIRCULAR)
    w = acoga.plan(ros, start_world=(-2, -0.5), goal_world=(1.8, 0.6), ants=10, iterations=5)
    assert (w.start, w.goal) == (ros.info.serial_at(-2, -0.5), ros.info.serial_at(1.8, 0.6))
    with pytest.raises(acoga.Error, match="start_world is a point in metres: it needs a map with a place"):
        acoga.plan(m.grid, start_world=(1, 1), goal=5)
    with pytest.raises(acoga.Error, match="give start or start_world, not both"):
        acoga.plan(ros, 1, start_world=(-2, -0.5), goal_world=(1.8, 0.6))


def test_a_failed_xy_query_names_the_y_convention(capsys):
    # A .scen line's own numbers typed as x,y: its rows count from the top, so the cell named
    # is another, here a wall.
    m = acoga.load_map(ARENA)
    sc = next(s for s in acoga.read_scenarios(ARENA_SCEN) if not m.grid.is_free(m.grid.serial(s.start_x, s.start_y)))
    code, out, err = cli(capsys, "plan", ARENA, "--start", f"{sc.start_x},{sc.start_y}",
                         "--goal", f"{sc.goal_x},{sc.goal_y}", "--shortest-path")
    assert code == 2 and out == ""
    assert "is an obstacle (x, y count y from the bottom row (y = 0)" in err and "--scen FILE --scen-line N" in err
    code, out, err = cli(capsys, "plan", ARENA, "--scen", ARENA_SCEN, "--scen-line", sc.line, "--shortest-path")
    assert code == 0, err


def test_the_api_says_how_y_counts_for_a_pair_only():
    g = acoga.Grid.from_file(MAP04)
    with pytest.raises(acoga.Error, match=re.escape("(3, 400) is off the 10 x 10 map (x, y count y from the bottom")):
        acoga.plan(g, (3, 400), 100)
    with pytest.raises(acoga.Error) as e:
        acoga.plan(g, 400, 100)
    assert "y from the bottom" not in str(e.value)


def test_unreachable_xy_query_says_how_y_counts(capsys, tmp_path):
    m = tmp_path / "cut.map"
    m.write_text("type octile\nheight 1\nwidth 3\nmap\n.@.\n")
    code, out, _ = cli(capsys, "plan", m, "--start", "0,0", "--goal", "2,0")
    assert code == 1 and "no path: unreachable (x, y count y from the bottom row" in out
    code, out, _ = cli(capsys, "plan", m, "--start", "1", "--goal", "3")
    assert code == 1 and out.splitlines()[-1] == "no path: unreachable"


def test_maps_other_than_the_thesis_s_ask_for_a_start_and_a_goal(capsys):
    code, _, err = cli(capsys, "plan", CIRCULAR)
    assert code == 2 and "is not one of the thesis's maps" in err and "give a start" in err
    code, _, err = cli(capsys, "experiment", CIRCULAR, "--start-world=-2,-0.5", "--out", "/nonexistent/x")
    assert code == 2 and "give a goal" in err
    code, out, _ = cli(capsys, "plan", MAP04, "--shortest-path")  # a thesis map: corner to corner
    assert code == 0 and ", 1 -> 100" in out


def test_plan_text_on_a_ros_map_is_in_metres(capsys):
    code, out, err = cli(capsys, "plan", CIRCULAR, "--start-world=-2,-0.5", "--goal-world=1.8,0.6",
                         "--robot-radius", "0.2", *QUICK)
    assert code == 0, err
    m = acoga.load_map(CIRCULAR).inflated(0.2)
    rec = json.loads(cli(capsys, "plan", CIRCULAR, "--start-world=-2,-0.5", "--goal-world=1.8,0.6",
                         "--robot-radius", "0.2", *QUICK, "--json")[1])
    length = re.search(r"^length (\S+) m \((\S+) cells; optimum (\S+) m, gap", out, re.M)
    assert length, out
    assert float(length.group(1)) == pytest.approx(rec["length_m"], abs=1e-4)
    assert float(length.group(2)) == pytest.approx(rec["length"], abs=1e-4)
    assert float(length.group(3)) == pytest.approx(rec["optimal_length"] * 0.05, abs=1e-4)
    path = next(line for line in out.splitlines() if line.startswith("path (m) ")).split()[2:]
    assert [[float(v) for v in p.split(",")] for p in path] == rec["path_world"]
    assert m.info.resolution == 0.05 and "cells of 0.05 m" in out


def test_experiment_takes_the_map_options(capsys, tmp_path):
    code, out, err = cli(capsys, "experiment", CIRCULAR, "--start-world=-2,-0.5", "--goal-world=1.8,0.6",
                         "--robot-radius", "0.2", "--algorithms", "aca", "--runs", "2", *QUICK, "--workers", "1",
                         "--out", tmp_path)
    assert code == 0, err
    inflated = acoga.load_map(CIRCULAR).inflated(0.2)
    r = json.loads((tmp_path / "runs.jsonl").read_text().splitlines()[0])
    assert r["start"] == inflated.info.serial_at(-2, -0.5)
    assert r["optimal_length"] == pytest.approx(acoga.shortest_path(inflated, r["start"], r["goal"])[0])
    plain = acoga.shortest_path(acoga.load_map(CIRCULAR), r["start"], r["goal"])[0]
    assert r["optimal_length"] > plain  # planned on the inflated map, not the file's


def test_snap_moves_a_blocked_end_and_says_so(capsys):
    blocked_world = "--start-world=0,0"  # the centre of map_circular.yaml: an obstacle
    code, _, err = cli(capsys, "plan", CIRCULAR, blocked_world, "--goal-world=1.8,0.6", "--shortest-path")
    assert code == 2 and "which is blocked" in err and "--snap M moves it" in err
    code, out, err = cli(capsys, "plan", CIRCULAR, blocked_world, "--goal-world=1.8,0.6", "--shortest-path",
                         "--snap", "1")
    assert code == 0, err
    line = next(l for l in out.splitlines() if l.startswith("snapped start: "))
    rec = json.loads(cli(capsys, "plan", CIRCULAR, blocked_world, "--goal-world=1.8,0.6", "--shortest-path",
                         "--snap", "1", "--json")[1])
    (snap,) = rec["snapped"]
    m = acoga.load_map(CIRCULAR)
    assert snap["endpoint"] == "start" and snap["requested"] == m.info.serial_at(0, 0) and rec["start"] == snap["serial"]
    assert m.grid.is_free(snap["serial"]) and 0 < snap["distance"] <= 1
    # the nearest: no free cell's centre is closer to the point asked for
    free = [s for s in range(1, m.grid.size + 1) if m.grid.is_free(s)]
    nearest = min(free, key=lambda s: (((m.info.serial_centre(s)[0]) ** 2 + m.info.serial_centre(s)[1] ** 2), s))
    assert snap["serial"] == nearest
    assert f"(serial {snap['serial']}) instead, {snap['distance']:.4g} m away (--snap 1)" in line
    code, _, err = cli(capsys, "plan", CIRCULAR, blocked_world, "--goal-world=1.8,0.6", "--snap", "0.01")
    assert code == 2 and "no free cell lies within 0.01 metres of it" in err
    # the Python API reports it on the Result; a free end is never moved
    r = acoga.plan(m, start_world=(0, 0), goal_world=(1.8, 0.6), snap=1.0, ants=10, iterations=5)
    assert [s.to_dict() for s in r.snapped] == rec["snapped"]
    assert acoga.plan(m, start_world=(-2, -0.5), goal_world=(1.8, 0.6), snap=1.0, ants=5, iterations=2).snapped == ()


def test_snap_on_a_grid_counts_cells():
    g = acoga.Grid.from_file(MAP04)
    blocked = next(s for s in range(1, 101) if not g.is_free(s))
    with pytest.raises(acoga.Error, match=r"is an obstacle; snap=M moves it to the nearest free cell within M cells"):
        acoga.plan(g, blocked, 100)
    r = acoga.plan(g, blocked, 100, snap=1, ants=5, iterations=2)
    (s,) = r.snapped
    assert (s.endpoint, s.requested) == ("start", blocked) and s.distance == 1.0 and g.is_free(s.serial)
    assert r.start == s.serial and r.path[0] == s.serial
    with pytest.raises(acoga.Error, match="must be 0 .off. or more"):
        acoga.plan(g, 1, 100, snap=-1)


@pytest.mark.parametrize("args, message", [
    (["plan", MAP04, "--param", "preset=thesis"],
     "'preset' is not a parameter but the values the parameters start from"),
    (["plan", MAP04, "--param", "betta=3"], "unknown parameter 'betta': did you mean 'beta'?"),
    (["plan", MAP04, "--algorithm", "acaga"], "unknown algorithm 'acaga': did you mean 'aca-ga' or 'aca'?"),
    (["experiment", MAP04, "--algorithms", "aca,gaa", "--out", "/nonexistent/x"],
     "unknown algorithm 'gaa': did you mean 'ga'"),
    (["reproduce", "--out", "/nonexistent/x", "--presets", "thesiss"], "unknown preset 'thesiss': did you mean 'thesis'?"),
])
def test_the_cli_suggests_the_name_meant(capsys, args, message):
    code, _, err = cli(capsys, *args)
    assert code == 2 and err.startswith("acoga: error: ") and message in err and err.count("\n") == 1


def test_the_cli_suggests_the_subcommand_and_choice_meant(capsys):
    with pytest.raises(SystemExit) as e:
        main(["plna", str(MAP04)])
    assert e.value.code == 2
    assert "unknown command 'plna': did you mean 'plan'?" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["plan", str(MAP04), "--diagonal", "alway"])
    assert "unknown choice 'alway': did you mean 'always'?" in capsys.readouterr().err


def test_the_api_suggests_the_name_meant():
    g = acoga.Grid.from_file(MAP04)
    for kwargs, message in [(dict(betta=3), "unknown parameter 'betta': did you mean 'beta'?"),
                            (dict(algorithm="aca_ga"), "unknown algorithm 'aca_ga': did you mean 'aca-ga'"),
                            (dict(preset="thesiss"), "unknown preset 'thesiss': did you mean 'thesis'?")]:
        with pytest.raises(acoga.Error, match=re.escape(message)):
            acoga.plan(g, 1, 100, **kwargs)
    with pytest.raises(acoga.Error, match="'preset' is not a parameter"):
        acoga.parse_param("preset", "thesis")
    with pytest.raises(acoga.Error, match=re.escape("unknown parameter 'ant': did you mean 'ants'")):
        acoga.resolve_params(ant=3)


def test_astar_is_refused_alike_and_each_names_a_star_s_call(capsys):
    g = acoga.Grid.from_file(MAP04)
    with pytest.raises(acoga.Error) as e:
        acoga.plan(g, 1, 100, "astar")
    with pytest.raises(acoga.Error) as many:
        acoga.plan_many(g, 1, 100, "astar", 2)
    code, _, err = cli(capsys, "plan", MAP04, "--algorithm", "astar")
    assert code == 2 and err == f"acoga: error: {e.value}\n" and str(many.value) == str(e.value)
    assert "acoga.shortest_path" in str(e.value) and "--shortest-path" in str(e.value)
    code, out, _ = cli(capsys, "plan", MAP04, "--shortest-path", "--json")
    assert code == 0 and json.loads(out)["length"] == acoga.shortest_path(g, 1, 100)[0]


def test_one_default_planner(capsys, tmp_path):
    g = acoga.Grid.from_file(MAP04)
    assert acoga.plan(g, 1, 100, ants=5, iterations=2).algorithm == DEFAULT_ALGORITHM
    code, out, _ = cli(capsys, "plan", MAP04, *QUICK, "--json")
    assert json.loads(out)["algorithm"] == DEFAULT_ALGORITHM
    code, out, err = cli(capsys, "animate", MAP04, *QUICK, "--max-frames", "2", "--dpi", "40", "--out",
                         tmp_path / "a.gif")
    assert code == 0, err
    assert f"; {DEFAULT_ALGORITHM}, seed 0," in out


def test_a_failed_experiment_leaves_nothing_behind(capsys, tmp_path, monkeypatch):
    out = tmp_path / "new" / "exp"
    code, _, _ = cli(capsys, "experiment", MAP04, "--algorithms", "aca", "--param", "betta=1", "--out", out)
    assert code == 2 and not (tmp_path / "new").exists()
    # a failure after files were written: they go, and the folders made for them
    import acoga.plots

    def broken(*args, **kwargs):
        raise acoga.Error("the figure failed")

    monkeypatch.setattr(acoga.plots, "plot_distribution", broken)
    code, _, err = cli(capsys, "experiment", MAP04, "--algorithms", "aca", "--runs", "2", *QUICK, "--workers", "1",
                       "--out", out)
    assert code == 2 and "the figure failed" in err and not (tmp_path / "new").exists()
    # a folder that was there keeps what it held, and only that
    out.mkdir(parents=True)
    (out / "notes.txt").write_text("mine")
    code, _, _ = cli(capsys, "experiment", MAP04, "--algorithms", "aca", "--runs", "2", *QUICK, "--workers", "1",
                     "--out", out)
    assert code == 2 and [p.name for p in out.iterdir()] == ["notes.txt"]
