"""The scenario families of acoga.navigation: each a function of its map, query and seed; the
appearing obstacles out of the sensor's reach and never cutting the robot off; the stale prior's
truth the prior plus boxes, its query still connected."""

import math

import numpy as np
import pytest

import acoga
from acoga.navigation import FAMILIES, appearing_obstacles, stale_prior

from conftest import REPO

MAP = REPO / "maps" / "benchmarks" / "movingai" / "Berlin_0_256.map"


@pytest.fixture(scope="module")
def city():
    m = acoga.load_map(str(MAP))
    sc = [s for s in acoga.read_scenarios(str(MAP) + ".scen") if s.bucket == 30][0]
    return m.grid, *sc.serials(m)


def test_appearing_obstacles_stay_out_of_reach_and_never_cut_the_robot_off(city):
    grid, start, goal = city
    made = []
    for seed in range(4):
        sc = appearing_obstacles(grid, start, goal, seed=seed, sensor_radius=6)
        assert sc.prior == "map" and sc.truth == grid

        def watched(step, robot, plan, truth, source=sc.changes):
            blocked, freed = source(step, robot, plan, truth)
            assert not freed
            for x, y in blocked:
                assert math.hypot(x - robot[0], y - robot[1]) >= 6 + 2
                assert truth[grid.height - 1 - y, x] == 0
            made.extend(blocked)
            return blocked, freed

        n = acoga.navigate(grid, start, goal, sensor_radius=6, prior="map", changes=watched)
        assert n.reached  # the goal stays reachable, and D* Lite is exact
    assert len(made) >= 9  # boxes of 3 x 3 cells did appear


def test_stale_prior_adds_boxes_the_query_survives_and_is_a_function_of_its_seed(city):
    grid, start, goal = city
    a, b, c = (stale_prior(grid, start, goal, seed=s, sensor_radius=6) for s in (1, 1, 2))
    assert a.truth == b.truth and a.truth != c.truth and a.prior == grid
    prior, truth = grid.to_array(), a.truth.to_array()
    assert np.all(truth >= prior) and truth.sum() - prior.sum() >= 4 * 4
    assert math.isfinite(acoga.shortest_path(a.truth, start, goal)[0])
    n = acoga.navigate(a.truth, start, goal, sensor_radius=6, **a.navigate_kwargs())
    assert n.reached and n.travelled >= n.omniscient - 1e-9


def test_every_family_is_named_and_unknown_terrain_knows_nothing(city):
    grid, start, goal = city
    assert set(FAMILIES) == {"unknown_terrain", "appearing_obstacles", "stale_prior"}
    sc = FAMILIES["unknown_terrain"](grid, start, goal, seed=0, sensor_radius=6)
    assert sc.prior == "unknown" and sc.changes == () and sc.family == "unknown_terrain"
