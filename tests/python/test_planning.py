import math

import numpy as np
import pytest

import acoga
from acoga import Grid, check_path, plan, plan_many, shortest_path

QUICK = dict(ants=10, iterations=15, population=10, generations=5, stall=0)  # every iteration runs


@pytest.fixture(scope="module")
def map04(request):
    from conftest import REPO

    return Grid.from_file(REPO / "maps" / "map04.map")


def test_surface():
    assert acoga.ALGORITHMS == tuple(p.name for p in acoga.PLANNERS) == tuple(acoga._core.ALGORITHMS)
    assert acoga.THESIS_ALGORITHMS == ("ga", "aca", "ga-aca", "aca-ga")
    assert acoga.PRESETS == tuple(p.name for p in acoga.presets()) == ("default", "thesis", "plain")
    names = [p.name for p in acoga.parameters()]
    for n in ["ants", "iterations", "alpha", "beta", "rho", "q0", "C", "Q", "tau0", "tau_min",
              "tau_max", "crossover_rate", "mutation_rate", "population", "generations", "dead_end"]:
        assert n in names
    thesis = acoga.resolve_params("thesis")
    assert (thesis["ants"], thesis["iterations"], thesis["alpha"], thesis["beta"], thesis["rho"]) == (
        40, 100, 1.0, 0.0, 0.5)
    assert acoga.resolve_params(beta=7)["beta"] == 7.0


@pytest.mark.parametrize("algorithm", acoga.ALGORITHMS)
def test_plan_returns_a_valid_result_with_history(map04, algorithm):
    r = plan(map04, 1, 100, algorithm, seed=1, diagonal="always", **QUICK)
    assert r.status == "solved"
    assert r.path[0] == 1 and r.path[-1] == 100
    assert check_path(map04, 1, 100, r.path, "always") == (True, "")
    assert r.optimal_length == pytest.approx(shortest_path(map04, 1, 100, "always")[0])
    assert r.length >= r.optimal_length - 1e-9
    assert r.diagonal == "always" and r.algorithm == algorithm and r.seed == 1
    assert r.params["ants"] == 10
    h = r.history
    rows = 20 if algorithm == "ga-aca" else 15
    assert set(h) == set(acoga.HISTORY_COLUMNS)
    for name in h:
        assert isinstance(h[name], np.ndarray) and len(h[name]) == rows
    assert not h["best"].flags.writeable
    assert h["best"][r.found_iteration - 1] == r.length
    assert np.all(np.diff(h["best"]) <= 0)
    assert r.seconds > 0
    if algorithm == "ga-aca":
        assert list(h["phase"]) == [0] * 5 + [1] * 15
        assert r.ga_generations == 5


def test_same_seed_same_history_everywhere(map04):
    for algorithm in acoga.ALGORITHMS:
        single = [plan(map04, 1, 100, algorithm, seed=s, diagonal="always", **QUICK) for s in range(4)]
        for workers in (1, 2, 3):
            many = plan_many(map04, 1, 100, algorithm, range(4), workers=workers, diagonal="always", **QUICK)
            for a, b in zip(single, many):
                assert a.path == b.path and a.length == b.length
                for col in set(acoga.HISTORY_COLUMNS) - set(acoga.TIMING_COLUMNS):
                    np.testing.assert_array_equal(a.history[col], b.history[col])
        assert single[0].history["mean"].tolist() != single[1].history["mean"].tolist()


def test_unreachable_goal_is_a_status_not_an_error():
    g = Grid.from_array([[0, 1, 0], [0, 1, 0]])
    for algorithm in acoga.ALGORITHMS:
        r = plan(g, 1, 3, algorithm, **QUICK)
        assert r.status == "unreachable"
        assert r.path == [] and math.isinf(r.length) and math.isinf(r.optimal_length)
        assert r.history.iterations == 0


def test_start_equals_goal():
    g = Grid.from_array(np.zeros((3, 3)))
    r = plan(g, 5, 5, "aca")
    assert (r.status, r.path, r.length) == ("solved", [5], 0.0)


@pytest.mark.parametrize(
    "kwargs, error, message",
    [
        (dict(algorithm="pso"), ValueError, "unknown algorithm 'pso'"),
        (dict(ants=0), ValueError, "parameter 'ants' = 0 is out of range"),
        (dict(iterations=0), ValueError, "parameter 'iterations' = 0"),
        (dict(beta=float("nan")), ValueError, "parameter 'beta' must be a finite number"),
        (dict(rho=float("inf")), ValueError, "parameter 'rho' must be a finite number"),
        (dict(rho=2.0), ValueError, "parameter 'rho' = 2 is out of range"),
        (dict(ants=2.5), ValueError, "parameter 'ants' must be a whole number"),
        (dict(ants=True), ValueError, "must not be a bool"),
        (dict(dead_end="die"), ValueError, "must be one of: drop, backtrack"),
        (dict(betta=1), ValueError, "unknown parameter 'betta'"),
        (dict(preset="fast"), ValueError, "unknown preset 'fast'"),
        (dict(diagonal="sometimes"), ValueError, "unknown diagonal rule"),
        (dict(start=0), ValueError, "start 0 is off the map"),
        (dict(goal=101), ValueError, "goal 101 is off the map"),
        (dict(seed=-1), ValueError, "seed -1"),
        (dict(seed=1.5), TypeError, "seed must be an integer"),
        (dict(ants=10**30), ValueError, "parameter 'ants' is out of range"),
    ],
)
def test_bad_requests_give_clear_errors(map04, kwargs, error, message):
    args = dict(grid=map04, start=1, goal=100, algorithm="aca")
    args.update(kwargs)
    with pytest.raises(error, match=message):
        plan(**args)


def test_start_on_an_obstacle(map04):
    blocked = next(s for s in range(1, 101) if not map04.is_free(s))
    with pytest.raises(ValueError, match="is an obstacle"):
        plan(map04, blocked, 100, "aca")
    with pytest.raises(ValueError, match="is an obstacle"):
        plan_many(map04, 1, blocked, "aca", 3)


def test_plan_many_arguments(map04):
    assert [r.seed for r in plan_many(map04, 1, 100, "aca", [7, 3], **QUICK)] == [7, 3]
    with pytest.raises(ValueError, match="workers must be at least 1"):
        plan_many(map04, 1, 100, "aca", 2, workers=0)


def test_pheromone_is_kept_on_request(map04):
    r = plan(map04, 1, 100, "aca", diagonal="always", keep_pheromone=True, **QUICK)
    tau = r.pheromone
    assert tau.shape == (100, 8) and np.all(tau > 0) and not tau.flags.writeable
    assert plan(map04, 1, 100, "aca", **QUICK).pheromone is None
    assert plan(map04, 1, 100, "ga", keep_pheromone=True, **QUICK).pheromone is None


def test_result_records_load_into_tables(map04):
    rs = plan_many(map04, 1, 100, "aca-ga", 3, diagonal="always", **QUICK)
    rec = rs[0].to_dict()
    assert rec["algorithm"] == "aca-ga" and rec["param_beta"] == 5.0 and rec["diagonal"] == "always"
    assert rs[0].gap >= 0
    table = {k: np.array([r.to_dict()[k] for r in rs]) for k in ("seed", "length")}
    assert table["seed"].tolist() == [0, 1, 2]


def test_thesis_cases_best_of_colonies_reaches_optimum(repo):
    """Thesis best-performance index E_O = 0 on every case over 100 seeds (thesis preset)."""
    import tomllib

    cases = tomllib.loads((repo / "maps" / "thesis.toml").read_text())["case"]
    for case in cases:
        g = Grid.from_file(repo / "maps" / case["map"])
        best = min(
            r.length
            for algorithm in ("aca", "ga-aca", "aca-ga")
            for r in plan_many(g, case["start"], case["goal"], algorithm, 100, diagonal=case["rule"], preset="thesis")
        )
        assert best == pytest.approx(case["optimal_length"], abs=1e-4), case["id"]
