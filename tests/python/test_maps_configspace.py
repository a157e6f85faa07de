"""Configuration space (inflation by a robot's radius) and coarsening."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from acoga import Grid, coarsen, inflate, load_map, shortest_path

from conftest import BENCHMARKS

TB3 = BENCHMARKS / "ros" / "turtlebot3_navigation2" / "map.yaml"


def brute_inflate(a: np.ndarray, r: float, outside_blocked: bool = True) -> np.ndarray:
    """Reference: a cell is blocked when the disc of radius r at its centre overlaps an obstacle
    cell's square (cells off the map within reach count as obstacles)."""
    h, w = a.shape
    reach = int(math.ceil(r)) + 1
    out = a.astype(bool).copy()
    for y in range(h):
        for x in range(w):
            for dy in range(-reach, reach + 1):
                for dx in range(-reach, reach + 1):
                    yy, xx = y + dy, x + dx
                    inside = 0 <= yy < h and 0 <= xx < w
                    if not (a[yy, xx] if inside else outside_blocked):
                        continue
                    ex, ey = max(abs(dx) - 0.5, 0.0), max(abs(dy) - 0.5, 0.0)
                    if ex * ex + ey * ey < r * r:
                        out[y, x] = True
    return out


def test_radius_in_cells_small_cases():
    a = np.zeros((7, 7), dtype=np.uint8)
    a[3, 3] = 1
    g = Grid.from_array(a)
    assert inflate(g, 0) == g
    assert inflate(g, 0.5) == g  # a robot as wide as a cell fits in one
    assert inflate(g, 0.51, outside="free").obstacle_count == 5  # the 4 side neighbours
    assert inflate(g, 1.0, outside="free").obstacle_count == 9  # the 3 x 3 block
    assert inflate(g, 1.0).obstacle_count == 9 + 24  # and the map's border ring
    assert inflate(g, 1e9).obstacle_count == 49  # huge radii are clamped, not allocated
    np.testing.assert_array_equal(inflate(g, 2.2, outside="free").to_array(), brute_inflate(a, 2.2, False))


@settings(max_examples=60, deadline=None)
@given(
    a=st.integers(1, 9).flatmap(
        lambda h: st.integers(1, 9).flatmap(
            lambda w: st.lists(st.lists(st.integers(0, 1), min_size=w, max_size=w), min_size=h, max_size=h)
        )
    ),
    r=st.floats(0, 4.5),
    outside=st.sampled_from(["obstacle", "free"]),
)
def test_inflate_matches_the_definition(a, r, outside):
    arr = np.array(a, dtype=np.uint8)
    got = inflate(Grid.from_array(arr), r, outside=outside).to_array()
    np.testing.assert_array_equal(got, brute_inflate(arr, r, outside == "obstacle"))


def _clearance(point, blocked_squares):
    """Distance from a point to the nearest obstacle square (centres at integers)."""
    px, py = point
    best = math.inf
    for ox, oy in blocked_squares:
        ex, ey = max(abs(px - ox) - 0.5, 0.0), max(abs(py - oy) - 0.5, 0.0)
        best = min(best, math.hypot(ex, ey))
    return best


def _paths_on_inflated_random_maps(seed, r):
    rng = np.random.default_rng(seed)
    a = (rng.random((16, 16)) < 0.05).astype(np.uint8)
    g = inflate(Grid.from_array(a), r, outside="free")
    free = [s for s in range(1, g.size + 1) if g.is_free(s)]
    squares = [(x, 15 - y) for y, x in np.argwhere(a == 1)]  # (x, y) with y up
    paths = []
    for _ in range(8 if len(free) >= 2 else 0):
        s, t = rng.choice(free, 2, replace=False)
        _, path = shortest_path(g, int(s), int(t), "only_when_no_obstacle")
        if len(path) > 1:
            paths.append([g.xy(c) for c in path])
    return squares, paths


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), r=st.floats(0.3, 2.5))
def test_a_point_path_on_the_inflated_grid_is_safe_for_the_robot(seed, r):
    squares, paths = _paths_on_inflated_random_maps(seed, r)
    for cells in paths:
        for (x0, y0), (x1, y1) in zip(cells, cells[1:]):
            for k in range(11):  # points along the step
                f = k / 10
                assert _clearance((x0 + f * (x1 - x0), y0 + f * (y1 - y0)), squares) >= r - 1e-9


def test_diagonal_steps_are_safe_exactly_when_corners_are_not_cut():
    # One obstacle square at the centre of a 13 x 13 map: every diagonal step between two cells
    # left free by inflate stays clear of it when the two cells beside the step are free too,
    # for every radius tried. Obstacles are a union of squares and the inflated grid the union
    # of their blocked sets, so this covers any map. Cutting corners (rule "always") does not
    # keep that promise.
    a = np.zeros((13, 13), dtype=np.uint8)
    a[6, 6] = 1
    cut_corner_hits = 0
    for r in np.arange(0.05, 4.0, 0.05):
        g = inflate(Grid.from_array(a), float(r), outside="free")
        blocked = g.to_array()[::-1].astype(bool)  # [y, x], y up

        def free(x, y):
            return 0 <= x < 13 and 0 <= y < 13 and not blocked[y, x]

        for x in range(12):
            for y in range(13):
                for dy in (1, -1):
                    if not (free(x, y) and free(x + 1, y + dy)):
                        continue
                    low = min(_clearance((x + f, y + f * dy), [(6, 6)]) for f in np.linspace(0, 1, 41))
                    if free(x + 1, y) and free(x, y + dy):
                        assert low >= r - 1e-9, (r, x, y, dy)
                    elif low < r - 1e-9:
                        cut_corner_hits += 1
    assert cut_corner_hits > 0


def test_the_safety_check_sees_real_paths():
    found = [len(_paths_on_inflated_random_maps(seed, 1.3)[1]) for seed in range(10)]
    assert sum(found) >= 40


def test_inflating_a_real_map_in_metres():
    m = load_map(TB3)
    for radius_m in (0.0, 0.05, 0.105, 0.3):
        inflated = m.inflated(radius_m)
        assert inflated.info == m.info
        fine = m.grid.to_array()
        got = inflated.grid.to_array()
        assert np.all(got >= fine)
        if radius_m == 0.105:  # 2.1 cells: compare a window with the definition
            window = fine[150:230, 150:250]
            ref = brute_inflate(window, 2.1)[5:-5, 5:-5]
            np.testing.assert_array_equal(got[155:225, 155:245], ref)
    assert m.inflated(radius_cells=1).grid == inflate(m.grid, 1)
    with pytest.raises(ValueError, match="either in metres or in cells"):
        m.inflated()
    with pytest.raises(ValueError, match="non-negative"):
        inflate(m.grid, -1)
    with pytest.raises(ValueError, match="number of cells"):
        inflate(m.grid, "1")  # type: ignore[arg-type]


def test_coarsen_any_fine_obstacle_blocks():
    a = np.zeros((4, 6), dtype=np.uint8)
    a[0, 5] = 1  # top-right
    a[3, 0] = 1  # bottom-left
    c = coarsen(Grid.from_array(a), 2)
    assert c.to_array().tolist() == [[0, 0, 1], [1, 0, 0]]
    assert coarsen(Grid.from_array(a), 1) == Grid.from_array(a)
    # 5 x 3 by 2: the top coarse row and the right column reach past the map, so are blocked
    b = np.zeros((3, 5), dtype=np.uint8)
    assert coarsen(Grid.from_array(b), 2).to_array().tolist() == [[1, 1, 1], [0, 0, 1]]
    for bad in (0, -2, 1.5, True):
        with pytest.raises(ValueError, match="coarsening factor must be a positive integer"):
            coarsen(Grid.from_array(b), bad)


def test_coarsening_a_real_map_keeps_world_points():
    m = load_map(TB3)
    c = m.coarsened(4)
    assert (c.grid.width, c.grid.height, c.info.resolution) == (96, 96, 0.2)
    for wx, wy in [(-2.0, -0.5), (2.0, 0.5)]:
        assert c.grid.is_free(c.info.serial_at(wx, wy))
    length, path = shortest_path(c.grid, c.info.serial_at(-2.0, -0.5), c.info.serial_at(2.0, 0.5))
    assert path and 4.0 < length * c.info.resolution < 6.5
    # a coarse cell is free only if all its fine cells are
    fine = m.grid.to_array()[::-1]
    coarse = c.grid.to_array()[::-1]
    for y in range(0, 96, 7):
        for x in range(0, 96, 5):
            assert coarse[y, x] == fine[4 * y : 4 * y + 4, 4 * x : 4 * x + 4].any()
