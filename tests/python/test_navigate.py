"""acoga.navigate and `acoga navigate`: a robot that learns its map as it drives. With the map
known it drives c*; on an unknown map it arrives by legal moves, never shorter than c*; a door
that closes ahead makes it replan; bad input is a clear error, from Python and the command line."""

import json
import math
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

import acoga
from acoga.navigation import Change, navigate, read_changes

from conftest import HANG_SECONDS

REPLANNERS = ("dstar-lite", "astar")


def random_grid(rng, w, h, density):
    cells = (rng.random((h, w)) < density).astype(np.uint8)
    cells[-1, 0] = cells[0, -1] = 0  # (0, 0) and (w - 1, h - 1) free
    return acoga.Grid.from_array(cells)


def legal_moves(grid, trail, diagonal):
    return all(acoga.check_path(grid, a, b, [a, b], diagonal) == (True, "") for a, b in zip(trail, trail[1:]))


@pytest.mark.parametrize("algorithm", REPLANNERS)
def test_a_known_map_is_driven_at_c_star_without_a_replan(algorithm):
    rng = np.random.default_rng(3)
    for _ in range(10):
        g = random_grid(rng, 30, 20, 0.25)
        start, goal = g.serial(0, 0), g.serial(29, 19)
        c_star, _ = acoga.shortest_path(g, start, goal)
        n = navigate(g, start, goal, sensor_radius=3, algorithm=algorithm, prior="map")
        if math.isinf(c_star):
            assert n.status == "unreachable" and n.steps == 0
            continue
        assert n.reached and n.replans == 0
        assert n.travelled == pytest.approx(c_star, abs=1e-9) and n.omniscient == pytest.approx(c_star)
        assert n.trail[0] == start and n.trail[-1] == goal and legal_moves(g, n.trail, n.diagonal)


@pytest.mark.parametrize("algorithm", REPLANNERS)
@pytest.mark.parametrize("diagonal", acoga.DIAGONAL_RULES)
def test_an_unknown_map_is_learnt_and_driven_by_legal_moves(algorithm, diagonal):
    rng = np.random.default_rng(11)
    reached = 0
    for _ in range(8):
        g = random_grid(rng, 25, 25, 0.3)
        start, goal = g.serial(0, 0), g.serial(24, 24)
        n = navigate(g, start, goal, sensor_radius=2.5, algorithm=algorithm, diagonal=diagonal)
        c_star, _ = acoga.shortest_path(g, start, goal, diagonal)
        assert n.status == ("unreachable" if math.isinf(c_star) else "reached")
        assert legal_moves(g, n.trail, diagonal)
        if n.reached:
            reached += 1
            assert n.travelled >= c_star - 1e-9 and n.replans >= 1
            assert len(n.replan_cpu_seconds) == n.replans
    assert reached >= 2


@pytest.mark.parametrize("algorithm", REPLANNERS)
def test_a_door_that_closes_ahead_sends_the_robot_round_the_other_way(algorithm):
    # The top row runs straight from start to goal; a longer way goes down and back up. A door
    # in the top row shuts when the robot has made 3 moves towards it.
    rows = ["...........",
            ".#########.",
            ".#########.",
            ".#########.",
            "...........",
            "###########"]
    g = acoga.Grid.from_array([[1 if c == "#" else 0 for c in r] for r in rows])
    start, goal, door = g.serial(0, 5), g.serial(10, 5), (5, 5)
    open_run = navigate(g, start, goal, sensor_radius=2, algorithm=algorithm, prior="map")
    assert g.serial(*door) in open_run.trail and open_run.travelled == 10
    n = navigate(g, start, goal, sensor_radius=2, algorithm=algorithm, prior="map",
                 changes=[Change(3, blocked=(door,))])
    assert n.reached and n.replans == 1 and g.serial(*door) not in n.trail
    shut = acoga.Grid.from_array(np.where(np.arange(11)[None, :] == 5, 1, 0) * (np.arange(6)[:, None] == 0)
                                 | g.to_array())
    assert n.omniscient == pytest.approx(acoga.shortest_path(shut, start, goal)[0])
    assert n.travelled == pytest.approx(n.omniscient + 6)  # three cells towards the door and back
    assert legal_moves(shut, n.trail, n.diagonal)


@pytest.mark.parametrize("algorithm", acoga.ALGORITHMS)
@pytest.mark.parametrize("reuse", acoga.REUSES)
def test_every_planner_drives_an_unknown_map_by_legal_moves(algorithm, reuse):
    rng = np.random.default_rng(21)
    reached = 0
    for k in range(3):
        g = random_grid(rng, 20, 20, 0.25)
        start, goal = g.serial(0, 0), g.serial(19, 19)
        n = navigate(g, start, goal, sensor_radius=3, algorithm=algorithm, reuse=reuse, seed=k,
                     ants=6, population=6, iterations=6, generations=2, stall=3)
        c_star, _ = acoga.shortest_path(g, start, goal)
        assert legal_moves(g, n.trail, n.diagonal)
        assert (n.reuse, n.seed) == (reuse, k)
        if math.isinf(c_star):
            assert n.status == "unreachable"
            continue
        if n.reached:
            reached += 1
            assert n.travelled >= c_star - 1e-9 and n.ant_steps > 0
    assert reached >= 1


@pytest.mark.parametrize("algorithm", ["aca", "ga"])
def test_the_reference_measures_each_replan_and_changes_nothing_else(algorithm):
    """reference=True gives each replan's gap to c* on the belief it planned on (never below
    0: a planner's path is no shorter than A*'s), and the same drive, replan for replan."""
    rng = np.random.default_rng(5)
    measured = 0
    for k in range(3):
        g = random_grid(rng, 24, 18, 0.2)
        start, goal = g.serial(0, 0), g.serial(23, 17)
        kw = dict(sensor_radius=3, algorithm=algorithm, seed=k, ants=6, population=6, iterations=6, generations=2,
                  stall=3)
        plain, measured_drive = navigate(g, start, goal, **kw), navigate(g, start, goal, reference=True, **kw)
        assert plain.trail == measured_drive.trail and plain.replans == measured_drive.replans
        assert plain.replan_gaps == [] and plain.to_dict()["replan_gap_median"] is None
        solved = measured_drive.replan_gaps
        assert len(solved) <= measured_drive.replans and all(gap >= -1e-12 for gap in solved)
        if measured_drive.replans and measured_drive.reached:
            assert len(solved) == measured_drive.replans  # every replan of a drive that arrived found a path
            assert measured_drive.to_dict()["replan_gap_max"] == max(solved)
            measured += 1
    assert measured >= 1
    with pytest.raises(acoga.Error, match="exact"):
        navigate(g, start, goal, sensor_radius=3, algorithm="astar", reference=True)


def test_progress_counts_the_steps_and_replans_and_changes_nothing(monkeypatch):
    """progress=True feeds a bar (tqdm on stderr) a step at a time and the replans as they come;
    the drive is the same as without it."""
    import acoga.navigation.drive as drive

    seen = {"steps": 0, "postfix": [], "closed": 0, "enabled": []}

    class Bar:
        def update(self, n):
            seen["steps"] += n

        def set_postfix_str(self, text, refresh=True):
            seen["postfix"].append(text)

        def close(self):
            seen["closed"] += 1

    def bar(total, label, enabled, unit="run"):
        seen["enabled"].append(enabled)
        return Bar()

    monkeypatch.setattr(drive, "progress_bar", bar)
    g = random_grid(np.random.default_rng(9), 20, 14, 0.25)
    kw = dict(sensor_radius=3, algorithm="aca", seed=1, ants=6, iterations=6, stall=3)
    shown, quiet = navigate(g, g.serial(0, 0), g.serial(19, 13), progress=True, **kw), \
        navigate(g, g.serial(0, 0), g.serial(19, 13), **kw)
    assert shown.trail == quiet.trail and shown.replans == quiet.replans
    assert seen["enabled"] == [True, False] and seen["closed"] == 2
    assert seen["steps"] == shown.steps + quiet.steps and shown.replans >= 1
    assert seen["postfix"][:shown.replans] == [f"{k} replans" for k in range(1, shown.replans + 1)]


def test_the_exact_replanners_count_their_expansions_alike():
    """Both exact replanners report the cells they expanded, plan by plan; on unknown maps D* Lite
    repairs its search with fewer of them a replan than A* from scratch needs (every drive here)."""
    rng = np.random.default_rng(8)
    for _ in range(4):
        g = random_grid(rng, 40, 30, 0.2)
        start, goal = g.serial(0, 0), g.serial(39, 29)
        if math.isinf(acoga.shortest_path(g, start, goal)[0]):
            continue
        drives = {a: navigate(g, start, goal, sensor_radius=3, algorithm=a) for a in REPLANNERS}
        for n in drives.values():
            assert len(n.replan_expansions) == n.replans and n.expansions >= sum(n.replan_expansions) > 0
        record = {a: n.to_dict()["replan_expansions_median"] for a, n in drives.items()}
        assert record["dstar-lite"] < record["astar"]
    session = navigate(g, start, goal, sensor_radius=3, algorithm="ga", population=6, generations=3)
    assert session.expansions is None and session.replan_expansions == []


def test_a_walled_off_goal_is_unreachable_and_the_record_loads_into_pandas():
    g = acoga.Grid.from_array([[0, 0, 1, 0], [0, 0, 1, 0], [0, 0, 1, 0]])
    n = navigate(g, (0, 0), (3, 0), sensor_radius=1.5)
    assert n.status == "unreachable" and not n.reached and math.isinf(n.omniscient)
    frame = pd.DataFrame([n.to_dict(), navigate(g, (0, 0), (1, 2), sensor_radius=1.5).to_dict()])
    assert list(frame["status"]) == ["unreachable", "reached"] and frame["omniscient"].isna().tolist() == [True, False]


def test_bad_input_is_a_clear_error(tmp_path):
    g = acoga.Grid.from_array(np.zeros((4, 4), np.uint8))
    with pytest.raises(acoga.Error, match="at least 1.5"):
        navigate(g, 1, 16, sensor_radius=1)
    with pytest.raises(acoga.Error, match="unknown replanner"):
        navigate(g, 1, 16, sensor_radius=2, algorithm="dijkstra")
    with pytest.raises(acoga.Error, match="exact and takes no parameters"):
        navigate(g, 1, 16, sensor_radius=2, algorithm="astar", ants=3)
    with pytest.raises(acoga.Error, match="where the robot is"):
        navigate(g, 1, 16, sensor_radius=2, changes=[Change(0, blocked=(1,))])
    with pytest.raises(acoga.Error, match="same size"):
        navigate(g, 1, 16, sensor_radius=2, prior=acoga.Grid.from_array(np.zeros((3, 4), np.uint8)))
    bad = tmp_path / "changes.csv"
    bad.write_text("step,x,y,change\n3,1,1,block\n4,1,x,free\n")
    with pytest.raises(acoga.FileFormatError, match=r"changes.csv:3: step, x and y must be whole numbers"):
        read_changes(bad)
    bad.write_text("step,x,y,change\n3,1,1,open\n")
    with pytest.raises(acoga.FileFormatError, match=r"changes.csv:2: change must be block or free"):
        read_changes(bad)
    bad.write_text("x,y\n")
    with pytest.raises(acoga.FileFormatError, match=r"changes.csv:1: .*header"):
        read_changes(bad)


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "acoga", "navigate", *map(str, args)], capture_output=True,
                          text=True, timeout=HANG_SECONDS)


def test_the_command_line_drives_and_prints_one_json_object(tmp_path):
    m = tmp_path / "m.txt"
    m.write_text("\n".join(" ".join(r) for r in ["0000000", "0111110", "0000000"]) + "\n")
    changes = tmp_path / "c.csv"
    changes.write_text("step,x,y,change\n0,3,0,block\n")
    r = run_cli(m, "--start", "0,1", "--goal", "6,1", "--sensor-radius", "2", "--changes", changes, "--json")
    assert r.returncode == 0, r.stderr
    rec = json.loads(r.stdout)
    assert rec["reached"] and rec["status"] == "reached" and rec["map"] == str(m)
    assert rec["trail_xy"][0] == [0, 1] and rec["trail_xy"][-1] == [6, 1] and [3, 0] not in rec["trail_xy"]
    text = run_cli(m, "--start", "0,1", "--goal", "6,1", "--sensor-radius", "2", "--algorithm", "astar")
    assert text.returncode == 0 and "reached the goal" in text.stdout and "omniscient c*" in text.stdout
    aca = run_cli(m, "--start", "0,1", "--goal", "6,1", "--sensor-radius", "2", "--algorithm", "aca", "--reuse",
                  "none", "--seed", "3", "--param", "ants=5", "--json", "--no-progress")
    assert aca.returncode == 0, aca.stderr
    assert json.loads(aca.stdout)["reuse"] == "none" and json.loads(aca.stdout)["seed"] == 3
    exact = run_cli(m, "--start", "0,1", "--goal", "6,1", "--sensor-radius", "2", "--param", "ants=5")
    assert exact.returncode == 2 and "is exact" in exact.stderr
    bad = run_cli(m, "--start", "0,1", "--goal", "6,1", "--sensor-radius", "1")
    assert bad.returncode == 2 and "at least 1.5" in bad.stderr and "Traceback" not in bad.stderr


def test_a_recorded_drive_draws_as_a_gif(tmp_path):
    from PIL import Image

    from acoga.navigation import write_gif

    rng = np.random.default_rng(5)
    g = random_grid(rng, 30, 20, 0.2)
    n = navigate(g, (0, 0), (29, 19), sensor_radius=3, record=True)
    assert n.log is not None and len(n.log.sensed) >= n.steps - 1 and 0 in n.log.plans
    assert "log" not in n.to_dict()
    frames = write_gif(n, tmp_path / "d.gif", max_frames=10)
    with Image.open(tmp_path / "d.gif") as im:
        assert im.n_frames == frames and 2 <= frames <= 11
    with pytest.raises(acoga.Error, match="not recorded"):
        write_gif(navigate(g, (0, 0), (29, 19), sensor_radius=3), tmp_path / "e.gif")
    m = tmp_path / "m.txt"
    m.write_text("\n".join(" ".join(r) for r in ["0000000", "0111110", "0000000"]) + "\n")
    r = run_cli(m, "--start", "0,1", "--goal", "6,1", "--sensor-radius", "2", "--gif", tmp_path / "cli.gif")
    assert r.returncode == 0 and (tmp_path / "cli.gif").exists() and "frames" in r.stderr
    bad = run_cli(m, "--start", "0,1", "--goal", "6,1", "--sensor-radius", "2", "--gif", tmp_path / "cli.png")
    assert bad.returncode == 2 and "must end in .gif" in bad.stderr
