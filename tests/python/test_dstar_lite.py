"""acoga.DStarLite from Python: exact after every change (against acoga.shortest_path on the
changed map), cells as serials or (x, y), clear errors, records pandas takes."""

import numpy as np
import pandas as pd
import pytest

import acoga


def random_grid(rng: np.random.Generator, w: int, h: int, density: float) -> acoga.Grid:
    return acoga.Grid.from_array((rng.random((h, w)) < density).astype(np.uint8))


@pytest.mark.parametrize("diagonal", acoga.DIAGONAL_RULES)
def test_replans_equal_a_star_on_the_changed_map(diagonal):
    rng = np.random.default_rng(20261223)
    checked = 0
    for _ in range(25):
        grid = random_grid(rng, 20, 14, 0.25)
        free = [s for s in range(1, grid.size + 1) if grid.is_free(s)]
        start, goal = (int(x) for x in rng.choice(free, 2, replace=False))
        d = acoga.DStarLite(grid, diagonal=diagonal)
        r = d.plan(start, goal)
        cells = grid.to_array().copy()  # row 0 the top
        for _step in range(5):
            toggled = [int(s) for s in rng.integers(1, grid.size + 1, 4) if s not in (start, goal)]
            toggled = list(dict.fromkeys(toggled))
            blocked = [s for s in toggled if d.grid.is_free(s)]
            freed = [s for s in toggled if not d.grid.is_free(s)]
            d.update(blocked=blocked, freed=freed)
            for s in toggled:
                x, y = grid.xy(s)
                cells[grid.height - 1 - y, x] ^= 1
            truth = acoga.Grid.from_array(cells)
            assert d.grid == truth
            if r.status == "solved" and len(r.path) > 2 and truth.is_free(r.path[1]):
                start = r.path[1]
            r = d.replan(start)
            length, _ = acoga.shortest_path(truth, start, goal, diagonal)
            if length == float("inf"):
                assert r.status == "unreachable" and r.path == []
            else:
                assert r.status == "solved"
                assert r.length == pytest.approx(length, abs=1e-9)
                assert acoga.check_path(truth, start, goal, r.path, diagonal) == (True, "")
            checked += 1
    assert checked == 125


def test_cells_as_pairs_and_what_a_result_holds():
    grid = acoga.Grid.from_array(np.zeros((5, 6), np.uint8))
    d = acoga.DStarLite(grid, diagonal="never")
    assert d.goal is None and d.diagonal == "never"
    r = d.plan((0, 0), (5, 4))
    assert (r.algorithm, r.status, r.length, r.gap) == ("dstar-lite", "solved", 9.0, 0.0)
    assert d.goal == grid.serial(5, 4)
    d.update(blocked=[(1, 0), (0, 1)])
    assert d.replan((0, 0)).status == "unreachable"
    d.update(freed=np.array([[1, 0]]))
    r = d.replan((0, 0))
    assert r.length == 9.0 and r.path[1] == grid.serial(1, 0)
    assert d.expansions > 0
    frame = pd.DataFrame([r.to_dict(history=False)])
    assert frame.loc[0, "algorithm"] == "dstar-lite" and frame.loc[0, "length"] == 9.0


def test_bad_calls_are_clear_errors_and_change_nothing():
    grid = acoga.Grid.from_array([[0, 0, 0], [0, 1, 0], [0, 0, 0]])
    d = acoga.DStarLite(grid)
    with pytest.raises(acoga.Error, match="replan before plan"):
        d.replan(1)
    with pytest.raises(acoga.Error, match="is an obstacle"):
        d.plan(1, (1, 1))
    with pytest.raises(acoga.Error, match="both blocked and freed"):
        d.update(blocked=[2], freed=[2])
    with pytest.raises(acoga.Error, match="off the map"):
        d.update(blocked=[10])
    with pytest.raises(acoga.ArgumentTypeError, match="list of cells"):
        d.update(blocked=3)
    with pytest.raises(acoga.Error, match="diagonal rule"):
        acoga.DStarLite(grid, diagonal="sometimes")
    assert d.grid == grid
