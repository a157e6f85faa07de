"""What plan, plan_many, shortest_path and check_path take: a Grid or a LoadedMap, cells as
serials or (x, y) pairs counted from the bottom row, a Scenario's own serials; and the Status
a run ends with."""

import pickle
import re

import numpy as np
import pytest

import acoga
from acoga.planning import untimed
from conftest import MOVINGAI, REPO

MAP04 = REPO / "maps" / "map04.map"
QUICK = dict(ants=8, iterations=10, population=8, generations=4, stall=0)


@pytest.fixture(scope="module")
def loaded():
    return acoga.load_map(MAP04)


def record(r):
    """A run's record without its clock readings, which no two runs share."""
    return untimed(r.to_dict())


def same_run(a, b):
    assert record(a) == record(b)
    assert a.path == b.path and len(a.path) > 1 and a.history.iterations == b.history.iterations


def test_the_issue_s_call_plans_on_a_loaded_map_with_x_y_pairs(loaded):
    g = loaded.grid
    r = acoga.plan(acoga.load_map(MAP04), (0, 0), (9, 9), "aca", seed=3, **QUICK)
    assert r.status == "solved"
    assert (r.start, r.goal) == (1, 100) == (g.serial(0, 0), g.serial(9, 9))
    assert r.path[0] == 1 and r.path[-1] == 100
    assert acoga.check_path(g, 1, 100, r.path) == (True, "")


@pytest.mark.parametrize("algorithm", acoga.ALGORITHMS)
def test_a_loaded_map_and_its_grid_give_the_same_run(loaded, algorithm):
    same_run(acoga.plan(loaded, 1, 100, algorithm, seed=5, **QUICK),
             acoga.plan(loaded.grid, 1, 100, algorithm, seed=5, **QUICK))


def test_an_x_y_pair_and_its_serial_give_the_same_run(loaded):
    g = loaded.grid
    start, goal = (2, 1), (7, 8)
    s, t = g.serial(*start), g.serial(*goal)
    assert (s, t) == (1 * 10 + 2 + 1, 8 * 10 + 7 + 1)  # y counts rows from the bottom
    same_run(acoga.plan(g, start, goal, "ga-aca", seed=2, **QUICK), acoga.plan(g, s, t, "ga-aca", seed=2, **QUICK))
    for pair in ([2, 1], np.array([2, 1]), (np.int64(2), np.int32(1))):
        assert acoga.plan(g, pair, t, "aca", seed=2, **QUICK).start == s


def test_plan_many_takes_a_loaded_map_and_pairs(loaded):
    g = loaded.grid
    many = acoga.plan_many(loaded, (0, 0), (9, 9), "aca", [4, 9], workers=2, **QUICK)
    assert [(r.start, r.goal, r.seed) for r in many] == [(1, 100, 4), (1, 100, 9)]
    for r in many:
        same_run(r, acoga.plan(g, 1, 100, "aca", seed=r.seed, **QUICK))


def test_shortest_path_and_check_path_take_maps_and_pairs(loaded):
    g = loaded.grid
    length, path = acoga.shortest_path(g, 1, 100)
    assert acoga.shortest_path(loaded, (0, 0), (9, 9)) == (length, path)
    assert acoga.check_path(loaded, (0, 0), [9, 9], path) == (True, "")
    assert acoga.check_path(g, (0, 0), (8, 9), path)[0] is False
    assert acoga.path_length(loaded, path) == acoga.path_length(g, path) == pytest.approx(length)


def test_numpy_serials_still_work_and_results_hold_plain_serials(loaded):
    r = acoga.plan(loaded, np.int64(1), np.uint16(100), "aca", seed=1, **QUICK)
    assert (r.start, r.goal) == (1, 100) and type(r.start) is int and type(r.goal) is int
    assert acoga.shortest_path(loaded, np.int32(1), np.int64(100))[0] == acoga.shortest_path(loaded, 1, 100)[0]


@pytest.mark.parametrize("cell, message", [
    (True, "start must be a serial or an (x, y) pair, got True"),
    (np.bool_(True), "start must be a serial or an (x, y) pair"),
    (1.0, "start must be a serial or an (x, y) pair of integers, got 1.0"),
    ("1", "start must be a serial or an (x, y) pair of integers"),
    ((1, 2, 3), "start must be a serial or an (x, y) pair of integers, got (1, 2, 3)"),
    ((1.5, 2), "start's x must be an integer, got float"),
    ((1, False), "start's y must be an integer, got False"),
])
def test_a_cell_that_is_neither_a_serial_nor_a_pair_is_a_type_error_naming_it(loaded, cell, message):
    for call in (lambda: acoga.plan(loaded, cell, 100, "aca"),
                 lambda: acoga.shortest_path(loaded, cell, 100),
                 lambda: acoga.check_path(loaded, cell, 100, [1, 2])):
        with pytest.raises(acoga.ArgumentTypeError, match=re.escape(message)) as e:
            call()
        assert isinstance(e.value, TypeError) and isinstance(e.value, acoga.Error)


@pytest.mark.parametrize("what, cell", [("start", (3, 40)), ("goal", (-1, 0)), ("goal", (10, 9))])
def test_a_pair_off_the_map_is_an_error_naming_the_argument(loaded, what, cell):
    args = {"start": (0, 0), "goal": (9, 9), what: cell}
    message = f"{what} ({cell[0]}, {cell[1]}) is off the 10 x 10 map"
    with pytest.raises(acoga.Error, match=re.escape(message)):
        acoga.plan(loaded, args["start"], args["goal"], "aca")
    with pytest.raises(acoga.Error, match=r"is off the 10 x 10 map"):
        acoga.plan_many(loaded, args["start"], args["goal"], "aca", 2)


def test_a_map_that_is_neither_grid_nor_loaded_map_is_a_type_error():
    with pytest.raises(acoga.ArgumentTypeError, match="grid must be a Grid or a LoadedMap, got ndarray"):
        acoga.plan(np.zeros((4, 4)), 1, 16, "aca")
    with pytest.raises(TypeError, match="got str"):
        acoga.shortest_path(str(MAP04), 1, 100)


def test_a_scenario_gives_its_own_serials_on_its_map():
    m = acoga.load_map(MOVINGAI / "arena.map")
    scenarios = acoga.read_scenarios(MOVINGAI / "arena.map.scen")
    for sc in scenarios[:5]:
        start, goal = sc.serials(m)
        assert (start, goal) == (sc.start_serial(m.grid), sc.goal_serial(m.grid))
        # Moving AI counts y from the top, Grid.serial (and plan's pairs) from the bottom.
        assert start == m.grid.serial(sc.start_x, m.grid.height - 1 - sc.start_y)
        assert goal == m.grid.serial(sc.goal_x, m.grid.height - 1 - sc.goal_y)
        if not sc.marked_unreachable:
            assert acoga.shortest_path(m, start, goal)[0] == pytest.approx(sc.optimal_length, abs=1e-6)
    sc = scenarios[1]
    r = acoga.plan(m, *sc.serials(m), "aca", seed=1, **QUICK)
    assert (r.start, r.goal) == sc.serials(m.grid)
    with pytest.raises(acoga.Error, match="49 x 49"):
        sc.serials(acoga.load_map(MAP04))


def test_status_is_a_string_enum_of_today_s_names(loaded):
    assert [s.value for s in acoga.Status] == ["solved", "unreachable", "no_path"]
    r = acoga.plan(loaded, 1, 100, "aca", seed=1, **QUICK)
    assert isinstance(r.status, acoga.Status) and r.status is acoga.Status.SOLVED
    assert r.status == "solved" and f"{r.status}" == "solved" and str(r.status) == "solved"
    assert r.to_dict()["status"] == "solved"
    assert pickle.loads(pickle.dumps(r.status)) is acoga.Status.SOLVED
    walled = acoga.Grid.from_array([[0, 1, 0], [0, 1, 0], [0, 1, 0]])
    u = acoga.plan(walled, (0, 0), (2, 2), "aca", seed=1, **QUICK)
    assert u.status is acoga.Status.UNREACHABLE and u.status == "unreachable" and u.path == []
