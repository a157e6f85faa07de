"""Every real map in maps/benchmarks loads through Grid.from_file, with the size, obstacle
share and known cells its source gives, and A* and ACA-GA plan a path on each."""

import math
from pathlib import Path

import numpy as np
import pytest

import acoga
from acoga import Grid, check_path, load_map, read_scenarios, shortest_path

from conftest import BENCHMARKS

BENCH = BENCHMARKS
ROS = BENCH / "ros"
MOVINGAI = BENCH / "movingai"
SMALL = BENCH / "small"

# Files in benchmarks/ that are maps (the rest are scenarios, sources and notes).
MAP_FILES = sorted(
    [*MOVINGAI.glob("*.map"), *ROS.glob("*/*.yaml"), *ROS.glob("*/*.pgm"), *SMALL.glob("*.txt")]
)


def test_every_benchmark_map_is_listed():
    assert len(MAP_FILES) == 16 + 4 + 5 + 3
    others = {p for p in BENCH.rglob("*") if p.is_file()} - set(MAP_FILES)
    assert {p.suffix for p in others} == {".scen", ".md", ".m", ".launch"}


def _free_far_apart(grid: Grid):
    """A free start near the map's free-cell centroid and the farthest free cell reachable
    from it (tried in order of distance): a long path on any map."""
    a = grid.to_array()[::-1]  # bottom row first: a[y, x]
    free = np.argwhere(a == 0)
    centre = free.mean(axis=0)
    y, x = free[np.argmin(((free - centre) ** 2).sum(axis=1))]
    start = grid.serial(int(x), int(y))
    far = free[np.argsort(-((free - [y, x]) ** 2).sum(axis=1))]
    for gy, gx in far[:: max(1, len(far) // 200)]:
        goal = grid.serial(int(gx), int(gy))
        length, path = shortest_path(grid, start, goal)
        if path:
            return start, goal, length, path
    pytest.fail("no reachable pair of free cells found")


@pytest.mark.parametrize("path", MAP_FILES, ids=lambda p: str(p.relative_to(BENCH)))
def test_every_map_loads_and_astar_and_aca_ga_plan_on_it(path):
    grid = Grid.from_file(path)
    assert grid.width > 0 and grid.height > 0
    assert 0 < grid.obstacle_count < grid.size
    start, goal, length, cells = _free_far_apart(grid)
    assert math.isfinite(length) and len(cells) >= 2
    assert check_path(grid, start, goal, cells) == (True, "")
    # A short colony (10 ants, 3 iterations) on the same long query: a valid path, never
    # shorter than A*'s.
    r = acoga.plan(grid, start, goal, "aca-ga", seed=0, ants=10, iterations=3)
    assert r.status == "solved" and r.optimal_length == pytest.approx(length)
    assert check_path(grid, start, goal, r.path) == (True, "")
    assert r.length >= length - 1e-9


# Moving AI: the last (hardest) scenario of each map's own .scen file -------------------------


@pytest.mark.parametrize("path", sorted(MOVINGAI.glob("*.map")), ids=lambda p: p.name)
def test_movingai_last_scenario_optimum(path):
    scen_path = path.with_name(path.name + ".scen")
    if not scen_path.exists():
        scen_path = path.with_name(path.stem + "-random-1.scen")
    grid = Grid.from_file(path)
    s = read_scenarios(scen_path)[-1]
    length, _ = shortest_path(grid, s.start_serial(grid), s.goal_serial(grid))
    assert length == pytest.approx(s.optimal_length, abs=1e-3 * max(1.0, s.optimal_length / 100))
    assert load_map(path).info.format == "movingai"


# The MATLAB ant-colony maps: optima stated in SOURCES.md ---------------------------------------


@pytest.mark.parametrize(
    "name, obstacles, always, strict",
    [
        ("aco20_classic_112obst.txt", 112, 14 + 12 * math.sqrt(2), 22 + 8 * math.sqrt(2)),
        ("aco20_winsleo_51obst.txt", 51, 6 + 16 * math.sqrt(2), 10 + 14 * math.sqrt(2)),
        ("aco20_weilei001_118obst.txt", 118, 16 + 13 * math.sqrt(2), 28 + 7 * math.sqrt(2)),
    ],
)
def test_small_aco_maps(name, obstacles, always, strict):
    m = load_map(SMALL / name)
    g = m.grid
    assert (g.width, g.height, g.obstacle_count, m.info.format) == (20, 20, obstacles, "text")
    # MATLAB S=1 is row 1 col 1 (the top-left), E=400 the bottom-right.
    s, t = g.serial(0, 19), g.serial(19, 0)
    assert shortest_path(g, s, t, "always")[0] == pytest.approx(always, abs=1e-6)
    assert shortest_path(g, s, t, "only_when_no_obstacle")[0] == pytest.approx(strict, abs=1e-6)
    # Row 1 of the text is the top row of the grid.
    first = (SMALL / name).read_text().splitlines()[0].split()
    assert [int(v) for v in first] == g.to_array()[0].tolist()


# ROS map_server maps ----------------------------------------------------------------------------


def _pgm_pixels(path: Path, width: int, height: int) -> np.ndarray:
    """The raster of an 8-bit P5 file, read independently of acoga: its last W*H bytes."""
    data = path.read_bytes()
    return np.frombuffer(data[-width * height :], dtype=np.uint8).reshape(height, width)


@pytest.mark.parametrize(
    "yaml_name, size, counts",
    [
        # values in the image: 0 = occupied, 205 = unknown, 254 = free
        ("turtlebot3_navigation2/map.yaml", (384, 384), {0: 795, 205: 138722, 254: 7939}),
        ("nav2_system_tests/map_circular.yaml", (384, 384), {0: 920, 205: 138606, 254: 7930}),
    ],
)
def test_turtlebot3_world_maps(yaml_name, size, counts):
    m = load_map(ROS / yaml_name)
    g, info = m.grid, m.info
    assert (g.width, g.height) == size
    assert (info.resolution, info.origin, info.format) == (0.05, (-10.0, -10.0, 0.0), "ros")
    px = _pgm_pixels(info_image(ROS / yaml_name), *size)
    assert {int(v): int(c) for v, c in zip(*np.unique(px, return_counts=True))} == counts
    # unknown cells are obstacles by default, free on request
    assert g.obstacle_count == counts[0] + counts[205]
    assert info.unknown_count == counts[205]
    assert Grid.from_file(ROS / yaml_name, unknown="free").obstacle_count == counts[0]
    np.testing.assert_array_equal(m.occupancy, np.select([px == 0, px == 254], [100, 0], -1))
    # Known places of the TurtleBot3 world: the robot's spawn pose (-2, -0.5) and (2, 0.5) are
    # free floor; the centre pillar at (0, 0) and (-1.1, -1.1) are not; outside the walls
    # nothing is known.
    for wx, wy, free in [(-2.0, -0.5, True), (2.0, 0.5, True), (0.0, 0.0, False), (-1.1, -1.1, False),
                         (-9.9, -9.9, False)]:
        assert g.is_free(info.serial_at(wx, wy)) == free, (wx, wy)
    assert info.cell_at(-2.0, -0.5) == (160, 190)
    length, path = shortest_path(g, info.serial_at(-2.0, -0.5), info.serial_at(2.0, 0.5))
    assert 4.1 < length * info.resolution < 6.0  # metres, around the pillars


def info_image(yaml_path: Path) -> Path:
    return yaml_path.with_suffix(".pgm")


def test_ten_by_ten_cell_by_cell():
    m = load_map(ROS / "nav2_costmap_2d_test" / "TenByTen.yaml")
    # grey 255 free; 0, 26, 51 occupied (p = 1, 0.90, 0.80 > 0.65); 179 unknown (p = 0.30)
    expected = [
        "..........",
        "..........",
        ".......###",
        "....#..###",
        "....#..###",
        "??........",
        "..........",
        "...###....",
        ".......###",
        ".......###",
    ]
    code = {".": 0, "#": 100, "?": -1}
    np.testing.assert_array_equal(m.occupancy, [[code[c] for c in row] for row in expected])
    assert (m.info.resolution, m.info.origin) == (1.0, (0.0, 0.0, 0.0))
    assert m.grid.obstacle_count == 22 and m.info.unknown_count == 2
    # 20 lethal cells, as nav2_costmap_2d's static-layer tests count on this map
    assert Grid.from_file(ROS / "nav2_costmap_2d_test" / "TenByTen.yaml", unknown="free").obstacle_count == 20
    # world (0.5, 4.5) is the centre of cell (0, 4): the unknown cell at image row 5
    assert m.info.cell_at(0.5, 4.5) == (0, 4) and not m.grid.is_free(m.info.serial_at(0.5, 4.5))


def test_roomba_lse_arena():
    m = load_map(ROS / "roomba_stage" / "lse_arena.yaml")
    px = _pgm_pixels(ROS / "roomba_stage" / "lse_arena.pgm", 80, 60)
    assert (m.grid.width, m.grid.height, m.info.resolution) == (80, 60, 0.05)
    assert m.grid.obstacle_count == int((px == 0).sum()) == 345  # 239 and 255 are free
    assert m.info.unknown_count == 0
    assert not m.grid.is_free(m.info.serial_at(0.01, 0.01))  # the arena's wall
    assert m.grid.is_free(m.info.serial_at(0.5, 0.5)) and m.grid.is_free(m.info.serial_at(3.5, 2.5))


def test_willow_garage_with_map_servers_command_line_defaults():
    # No yaml: `map_server willow-full.pgm 0.1`, so trinary, 0.65 / 0.196, origin 0.
    path = ROS / "navigation_stage_willow" / "willow-full.pgm"
    m = load_map(path, resolution=0.1)
    px = _pgm_pixels(path, 584, 526)
    assert (m.grid.width, m.grid.height, m.info.format) == (584, 526, "image")
    occupied = px <= 89  # (255 - v) / 255 > 0.65
    free = px >= 206  # (255 - v) / 255 < 0.196
    assert m.grid.obstacle_count == int((~free).sum()) == 172469
    assert m.info.unknown_count == int((~free & ~occupied).sum())
    assert Grid.from_file(path, unknown="free").obstacle_count == int(occupied.sum())
    assert m.info.size_metres == pytest.approx((58.4, 52.6))
    for wx, wy, is_free in [(25.0, 20.0, True), (48.0, 40.0, True), (0.05, 0.05, False), (20.0, 13.0, False)]:
        assert m.grid.is_free(m.info.serial_at(wx, wy)) == is_free, (wx, wy)
    length, path_cells = shortest_path(m.grid, m.info.serial_at(25.0, 20.0), m.info.serial_at(48.0, 40.0))
    assert path_cells and length * 0.1 > math.hypot(23.0, 20.0)


@pytest.mark.parametrize("yaml_path", sorted(ROS.glob("*/*.yaml")), ids=lambda p: p.parent.name)
def test_an_image_alone_reads_like_its_yaml_with_default_fields(yaml_path):
    # All four yamls use map_server's default thresholds and negate 0, so the image on its own
    # gives the same grid.
    assert Grid.from_file(yaml_path.with_suffix(".pgm")) == Grid.from_file(yaml_path)


def test_png_copy_of_a_map_reads_the_same(tmp_path):
    from PIL import Image

    pgm = ROS / "turtlebot3_navigation2" / "map.pgm"
    Image.open(pgm).save(tmp_path / "map.png")
    (tmp_path / "map.yaml").write_text(
        (ROS / "turtlebot3_navigation2" / "map.yaml").read_text().replace("map.pgm", "map.png")
    )
    assert acoga.detect_format(tmp_path / "map.png") == "image"
    assert Grid.from_file(tmp_path / "map.yaml") == Grid.from_file(ROS / "turtlebot3_navigation2" / "map.yaml")
