"""acoga.Session from Python: the first plan is acoga.plan's, a replan without reuse is
acoga.plan with its stream's seed on the changed map, a carried-over path gives valid paths no
shorter than c*, every planner works, and a session is a function of its seed."""

import numpy as np
import pytest

import acoga

QUICK = dict(ants=6, population=6, iterations=8, generations=3, stall=4)


def world(seed):
    rng = np.random.default_rng(seed)
    cells = (rng.random((16, 22)) < 0.2).astype(np.uint8)
    cells[-1, 0] = cells[0, -1] = 0
    g = acoga.Grid.from_array(cells)
    blocks = [int(s) for s in rng.choice([s for s in range(2, g.size) if g.is_free(s)], 6, replace=False)]
    return g, g.serial(0, 0), g.serial(21, 15), blocks


def untimed(r):
    return acoga.planning.untimed(r.to_dict())


@pytest.mark.parametrize("algorithm", acoga.ALGORITHMS)
def test_without_reuse_a_replan_is_a_cold_plan_of_its_streams_seed(algorithm):
    g, start, goal, blocks = world(1)
    s = acoga.Session(g, algorithm, seed=12, reuse="none", **QUICK)
    assert untimed(s.plan(start, goal)) == untimed(acoga.plan(g, start, goal, algorithm, 12, **QUICK))
    s.update(blocked=blocks[:3])
    r = s.replan(start)
    cold = acoga.plan(s.grid, start, goal, algorithm, acoga.stream_seed(12, 1), **QUICK)
    assert r.seed == acoga.stream_seed(12, 1) and untimed(r) == untimed(cold)
    assert s.replans == 1


@pytest.mark.parametrize("algorithm", acoga.ALGORITHMS)
def test_a_carried_path_gives_valid_replans_no_shorter_than_c_star(algorithm):
    for seed in range(4):
        g, start, goal, blocks = world(10 + seed)
        s = acoga.Session(g, algorithm, seed=seed, reference=False, **QUICK)
        r = s.plan(start, goal)
        here = start
        for k in range(3):
            if r.status == "solved":
                here = r.path[min(2, len(r.path) - 1)]
            s.update(blocked=[b for b in blocks[2 * k:2 * k + 2] if b not in (here, goal)])
            r = s.replan(here)
            c_star, _ = acoga.shortest_path(s.grid, here, goal)
            if c_star == float("inf"):
                assert r.status == "unreachable"
                continue
            assert r.status == "solved"
            assert acoga.check_path(s.grid, here, goal, r.path) == (True, "")
            assert r.length >= c_star - 1e-9 and np.isnan(r.optimal_length)


def test_one_seed_gives_one_session():
    g, start, goal, blocks = world(3)

    def drive():
        s = acoga.Session(g, "aca", seed=4, **QUICK)
        out = [untimed(s.plan(start, goal))]
        s.update(blocked=blocks)
        out.append(untimed(s.replan(start)))
        s.update(freed=blocks[:2])
        out.append(untimed(s.replan(start)))
        return out

    assert drive() == drive()


def test_bad_calls_are_clear_errors():
    g, start, goal, blocks = world(2)
    s = acoga.Session(g, "ga")
    with pytest.raises(acoga.Error, match="replan before plan"):
        s.replan(start)
    with pytest.raises(acoga.Error, match="unknown reuse"):
        acoga.Session(g, "ga", reuse="all")
    with pytest.raises(acoga.Error, match="unknown parameter|ants"):
        acoga.Session(g, "ga", antz=3)
    with pytest.raises(acoga.Error, match="refused|A\\*"):
        acoga.Session(g, "astar")
    s.plan(start, goal)
    s.update(blocked=[goal])
    assert s.replan(start).status == "unreachable"


@pytest.mark.parametrize("rule", acoga.DIAGONAL_RULES)
def test_blocked_step_says_where_the_map_as_it_now_is_stops_a_path(rule):
    """Session.blocked_step and DStarLite.blocked_step read the map after every update, and say
    what acoga.blocked_step says of it; a path the map stops is one check_path refuses."""
    for seed in range(6):
        g, start, goal, blocks = world(seed)
        for replanner in (acoga.Session(g, "aca", rule, seed=1, **QUICK), acoga.DStarLite(g, rule)):
            path = replanner.plan(start, goal).path
            if not path:
                continue
            assert replanner.blocked_step(path) is None
            on_path = [c for c in path[1:-1] if c not in (start, goal)]
            replanner.update(blocked=on_path[len(on_path) // 2:len(on_path) // 2 + 1])
            now = replanner.grid
            i = replanner.blocked_step(path)
            assert i == acoga.blocked_step(now, path, rule) == path.index(on_path[len(on_path) // 2]) - 1
            assert not acoga.check_path(now, start, goal, path, rule)[0]
            assert acoga.check_path(now, start, path[i], path[:i + 1], rule)[0]  # open up to the step
            assert replanner.blocked_step([(0, 0)]) in (None, 0)  # (x, y) cells too


def test_blocked_step_of_a_diagonal_between_obstacles_follows_the_rule():
    g = acoga.Grid.from_array(np.array([[0, 1], [1, 0]], dtype=np.uint8))  # free (0, 1) and (1, 0)
    diagonal = [g.serial(0, 1), g.serial(1, 0)]
    expected = {"always": None, "if_at_most_one_obstacle": 0, "only_when_no_obstacle": 0, "never": 0}
    assert {rule: acoga.blocked_step(g, diagonal, rule) for rule in acoga.DIAGONAL_RULES} == expected
    assert acoga.blocked_step(g, [g.serial(0, 1), g.size + 1], "always") == 0  # off the map
