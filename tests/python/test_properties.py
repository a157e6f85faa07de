"""Property tests on random maps: whatever a planner returns is a valid path under the rule it
ran with, never shorter than the A* optimum; an unreachable goal ends cleanly; nothing hangs."""

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import acoga
from acoga import Grid, check_path, plan, shortest_path


@st.composite
def problems(draw):
    w = draw(st.integers(2, 12))
    h = draw(st.integers(2, 12))
    density = draw(st.sampled_from([0.0, 0.1, 0.25, 0.4, 0.55]))
    seed = draw(st.integers(0, 2**32 - 1))
    blocked = np.random.default_rng(seed).random((h, w)) < density
    free = np.flatnonzero(~blocked[::-1].ravel()) + 1  # serials of free cells
    if len(free) == 0:
        blocked[-1, 0] = False
        free = np.array([1])
    start = int(draw(st.sampled_from(free.tolist())))
    goal = int(draw(st.sampled_from(free.tolist())))
    rule = draw(st.sampled_from(acoga.DIAGONAL_RULES))
    return Grid.from_array(blocked), start, goal, rule


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(problem=problems(), algorithm=st.sampled_from(acoga.ALGORITHMS), seed=st.integers(0, 2**64 - 1),
       dead_end=st.sampled_from(["drop", "backtrack"]), pheromone=st.sampled_from(["acs", "as", "mmas"]),
       relay=st.sampled_from([0, 2, 4]))
def test_every_returned_path_is_valid_and_no_shorter_than_astar(problem, algorithm, seed, dead_end, pheromone, relay):
    grid, start, goal, rule = problem
    optimum, _ = shortest_path(grid, start, goal, rule)
    r = plan(grid, start, goal, algorithm, seed=seed, diagonal=rule, ants=8, iterations=8, population=8,
             generations=3, dead_end=dead_end, pheromone=pheromone, relay=relay, relay_ants=3)
    if math.isinf(optimum):
        assert r.status == "unreachable" and r.path == [] and math.isinf(r.length)
        return
    assert r.optimal_length == optimum
    if r.status == "no_path":
        assert r.path == [] and dead_end == "drop" and algorithm in ("aca", "aca-ga", "ga-aca")
        return
    assert r.status == "solved"
    assert check_path(grid, start, goal, r.path, rule) == (True, "")
    assert r.length >= optimum - 1e-9
    assert r.length == acoga.path_length(grid, r.path)
