"""The limits docs/limits.md states, and the clear error past each: the largest map, the most
ants, iterations, population, generations and seeds, a plan_many call's runs, a campaign's runs,
and a run that would not fit in the machine's memory."""

import numpy as np
import pytest

import acoga
from acoga import _core
from acoga.planning import MAX_PLAN_MANY_RUNS


@pytest.fixture(scope="module")
def grid():
    from conftest import REPO

    return acoga.Grid.from_file(REPO / "maps" / "map01.map")


def test_the_largest_map_is_accepted_and_one_cell_more_is_refused():
    assert _core.MAX_GRID_CELLS == 2**26 == 8192 * 8192
    assert acoga.Grid.from_array(np.zeros((8192, 8192), dtype=bool)).size == 2**26
    with pytest.raises(ValueError, match="grid of 67108865 x 1 cells is larger than the limit of 67108864 cells"):
        acoga.Grid.from_array(np.zeros((1, 2**26 + 1), dtype=bool))
    with pytest.raises(ValueError, match="grid of 8193 x 8192 cells is larger than the limit"):
        acoga.Grid.from_array(np.zeros((8192, 8193), dtype=bool))


@pytest.mark.parametrize("name,low,high", [("ants", 1, 1_000_000), ("iterations", 1, 10_000_000),
                                           ("population", 2, 1_000_000), ("generations", 0, 10_000_000)])
def test_counts_past_their_range_name_the_parameter_and_the_range(grid, name, low, high):
    for value in (low - 1, high + 1):
        with pytest.raises(ValueError, match=rf"parameter '{name}' = {value} is out of range \[{low}, "):
            acoga.plan(grid, 1, 100, "aca", **{name: value})
    # the bounds themselves are accepted by the parameter table
    assert acoga.resolve_params("default", **{name: high})[name] == high


def test_seeds_outside_64_bits_are_refused(grid):
    assert acoga.plan(grid, 1, 100, "aca", seed=2**64 - 1, iterations=1, ants=1).seed == 2**64 - 1
    for seed in (-1, 2**64):
        with pytest.raises(ValueError, match=r"is outside \[0, 2\*\*64\)"):
            acoga.plan(grid, 1, 100, "aca", seed=seed)
        with pytest.raises(ValueError, match=r"is outside \[0, 2\*\*64\)"):
            acoga.plan_many(grid, 1, 100, "aca", seeds=[seed])


@pytest.mark.parametrize("seeds", [-1, MAX_PLAN_MANY_RUNS + 1, 2**64, 10**12])
def test_a_plan_many_count_past_the_limit_is_refused_before_the_seeds_are_listed(grid, seeds):
    with pytest.raises(ValueError, match=f"a count of runs from 0 to {MAX_PLAN_MANY_RUNS}"):
        acoga.plan_many(grid, 1, 100, "aca", seeds=seeds)


def test_a_run_too_large_for_the_machine_is_refused_before_it_starts():
    # A million ants' tabu bits on a 4096 x 4096 map: about 2 TB.
    big = acoga.Grid.from_array(np.zeros((4096, 4096), dtype=bool))
    with pytest.raises(ValueError, match=r"this would need about [0-9.]+ GB for 1 run at once on a 4096 x 4096 map "
                                         r"with 1000000 ants \(or individuals\); the machine has"):
        acoga.plan(big, 1, big.size, "aca", ants=1_000_000)
    with pytest.raises(ValueError, match="for 2 runs at once"):
        acoga.plan_many(big, 1, big.size, "aca", seeds=4, workers=2, ants=1_000_000)
