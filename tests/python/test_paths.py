import math
import tomllib

import numpy as np
import pytest

import acoga
from acoga import Grid, check_path, erase_loops, path_length, read_scenarios, shortest_path

from conftest import MOVINGAI


def test_rules_and_default():
    assert acoga.DIAGONAL_RULES == (
        "always",
        "if_at_most_one_obstacle",
        "only_when_no_obstacle",
        "never",
    )
    assert acoga.DEFAULT_DIAGONAL_RULE == "only_when_no_obstacle"


def test_corner_rules_change_the_optimum():
    # From (1,0) to (1,2) around an obstacle at (1,1), with (0,0) blocked too.
    g = Grid.from_array([[0, 0, 0], [0, 1, 0], [1, 0, 0]])
    s, t = g.serial(1, 0), g.serial(1, 2)
    assert shortest_path(g, s, t, "always")[0] == pytest.approx(2 * math.sqrt(2))
    assert shortest_path(g, s, t, "if_at_most_one_obstacle")[0] == pytest.approx(2 * math.sqrt(2))
    length, path = shortest_path(g, s, t, "only_when_no_obstacle")
    assert length == pytest.approx(4.0)
    assert path == [2, 3, 6, 9, 8]
    assert shortest_path(g, s, t, "never")[0] == pytest.approx(4.0)
    assert shortest_path(g, s, t)[0] == pytest.approx(4.0)  # the default rule


def test_unreachable_goal_is_inf_and_empty():
    g = Grid.from_array([[0, 1, 0], [0, 1, 0]])
    assert shortest_path(g, 1, 3) == (math.inf, [])


def test_start_or_goal_off_map_or_on_obstacle():
    g = Grid.from_array([[0, 0], [1, 0]])
    with pytest.raises(ValueError, match="start 1 .* is an obstacle"):
        shortest_path(g, 1, 4)
    with pytest.raises(ValueError, match="goal 5 is off the map"):
        shortest_path(g, 2, 5)
    with pytest.raises(ValueError, match="start 0 is off the map"):
        shortest_path(g, 0, 2)
    with pytest.raises(ValueError, match="unknown diagonal rule"):
        shortest_path(g, 2, 4, "sideways")


def test_check_path_and_length():
    g = Grid.from_array(np.zeros((10, 10)))
    ok, why = check_path(g, 1, 100, list(range(1, 101, 11)), "always")
    assert ok and why == ""
    ok, why = check_path(g, 1, 100, [1, 12, 100], "always")
    assert not ok and "not a legal move" in why
    ok, why = check_path(g, 1, 100, [1, 0, 100])
    assert not ok and "off the map" in why
    assert not check_path(g, 1, 100, [])[0]
    # thesis 4.3.2: crossing two 15.0711 paths at 45 gives 14.4853
    assert path_length(g, [1, 2, 3, 14, 25, 35, 45, 56, 66, 77, 88, 99, 100]) == pytest.approx(
        14.4853, abs=1e-4
    )
    with pytest.raises(ValueError):
        path_length(g, [1, 101])


def test_erase_loops():
    assert erase_loops([1, 2, 3, 4, 2, 5, 3, 6]) == [1, 2, 5, 3, 6]
    assert erase_loops([]) == []


@pytest.mark.parametrize(
    "name, stride",
    [("arena.map", 1), ("den312d.map", 1), ("lak507d.map", 1), ("rmtst01.map", 1), ("Paris_1_256.map", 25)],
)
def test_astar_reproduces_movingai_optima(name, stride):
    g = Grid.from_file(MOVINGAI / name)
    scen = read_scenarios(MOVINGAI / (name + ".scen"))
    for s in scen[::stride]:
        a, b = s.start_serial(g), s.goal_serial(g)
        length, path = shortest_path(g, a, b, "only_when_no_obstacle")
        if s.marked_unreachable:
            assert (length, path) == (math.inf, [])
            continue
        assert length == pytest.approx(s.optimal_length, abs=1e-3), s
        assert check_path(g, a, b, path, "only_when_no_obstacle") == (True, "")
        assert path_length(g, path) == pytest.approx(length, abs=1e-9)


def test_scenario_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        read_scenarios(tmp_path / "none.scen")
    p = tmp_path / "bad.scen"
    p.write_text("version 1\n0\tm.map\t3\t2\t0\t0\t9\t1\t2.0\n")
    with pytest.raises(ValueError, match=r"bad.scen:2: x coordinate outside the map width 3"):
        read_scenarios(p)


def test_thesis_maps_match_thesis_toml(repo):
    cases = tomllib.loads((repo / "maps" / "thesis.toml").read_text())["case"]
    assert len(cases) == 6
    for case in cases:
        g = Grid.from_file(repo / "maps" / case["map"])
        assert (g.width, g.height) == (10, 10)
        assert g.obstacle_count == case["obstacles"]
        length, path = shortest_path(g, case["start"], case["goal"], case["rule"])
        assert length == pytest.approx(case["optimal_length"], abs=1e-4), case["id"]
        assert check_path(g, case["start"], case["goal"], path, case["rule"])[0]
        strict = shortest_path(g, case["start"], case["goal"], "only_when_no_obstacle")[0]
        assert strict == pytest.approx(case["optimal_length_only_when_no_obstacle"], abs=1e-4)
    counts = {c["id"]: c["obstacles"] for c in cases}
    assert counts["map03"] == 20 and counts["map04"] == 40
