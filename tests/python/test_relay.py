"""Relay (ops/relay.hpp) shortens the colonies' paths where their windows cannot: on the random map.

random512-40-5 (512 x 512, 40 % blocked at random), the first scenario of bucket 300 (c* 1200),
20 seeds, ACA under the defaults with relay (legs of 256 moves) and without (relay = 0), seed for
seed. A one-sided sign test at the 0.1 % level over the seeds where the two differ: with 20 of
them, relay must be the shorter on at least 18 (P(X >= 18 | p = 1/2) = 2.0e-4; 17 would be
1.3e-3). On this query relay was the shorter on 20 of 20 seeds when the test was written, so noise
does not fail it; a relay that changed nothing would tie everywhere and fail by far.
"""

import math

import acoga

from conftest import MOVINGAI

SEEDS = 20
RULE = "only_when_no_obstacle"


def sign_test_p(wins, trials):
    """One-sided: P(X >= wins) for X ~ Binomial(trials, 1/2)."""
    return sum(math.comb(trials, k) for k in range(wins, trials + 1)) / 2**trials


def test_the_sign_tests_threshold():
    assert sign_test_p(18, 20) < 1e-3 < sign_test_p(17, 20)


def test_relay_shortens_the_colonies_paths_on_the_random_maps_long_queries():
    grid = acoga.Grid.from_file(MOVINGAI / "random512-40-5.map")
    scenario = next(s for s in acoga.read_scenarios(MOVINGAI / "random512-40-5.map.scen") if s.bucket == 300)
    start, goal = scenario.start_serial(grid), scenario.goal_serial(grid)
    on = acoga.plan_many(grid, start, goal, "aca", seeds=SEEDS, workers=2, diagonal=RULE)
    off = acoga.plan_many(grid, start, goal, "aca", seeds=SEEDS, workers=2, diagonal=RULE, relay=0)
    for r in on + off:
        assert r.status == "solved"
        assert acoga.check_path(grid, start, goal, r.path, RULE) == (True, "")
        assert r.length >= scenario.optimal_length - 1e-6
    wins = sum(a.length < b.length - 1e-9 for a, b in zip(on, off))
    losses = sum(a.length > b.length + 1e-9 for a, b in zip(on, off))
    assert sign_test_p(wins, wins + losses) < 1e-3, f"relay shorter on {wins}, longer on {losses} of {SEEDS} seeds"
