"""Path figures hold to the checklist a roboticist reads them by: axes in metres exactly when the
map has a place in the world, limits the known cells' extent plus the stated margin, unknown
cells in a colour of their own, the optimum's path drawn, and a legend with both lengths and
the gap. Every expectation is computed here from the occupancy, the MapInfo and A*, not read
back from acoga.plots."""

import math

import matplotlib
import numpy as np
import pytest

from acoga import Grid, LoadedMap, MapInfo, check_path, load_map, path_length, plan, shortest_path
from acoga.cli.main import main as acoga_main
from acoga.plots import MARGIN_CELLS, MARGIN_FRACTION, plot_path, plot_paths_grid
import acoga.plots.paths as plot_paths_module

from conftest import BENCHMARKS, REPO

TB3 = BENCHMARKS / "ros" / "turtlebot3_navigation2" / "map.yaml"
FAST = dict(ants=5, iterations=5)


def expected_limits(occupancy, width, height, resolution, origin):
    """The known cells' bounding box (rows top first in the occupancy) widened by the margin,
    clipped to the map, in world coordinates (yaw 0)."""
    known = np.ones((height, width), bool) if occupancy is None else np.asarray(occupancy) >= 0
    rows = np.flatnonzero(known.any(axis=1))
    cols = np.flatnonzero(known.any(axis=0))
    x0, x1 = cols.min(), cols.max() + 1
    y0, y1 = height - 1 - rows.max(), height - rows.min()
    m = max(MARGIN_CELLS, MARGIN_FRACTION * max(x1 - x0, y1 - y0))
    x0, x1 = max(0, x0 - m), min(width, x1 + m)
    y0, y1 = max(0, y0 - m), min(height, y1 + m)
    ox, oy = origin[0], origin[1]
    return (ox + x0 * resolution, ox + x1 * resolution), (oy + y0 * resolution, oy + y1 * resolution)


def centres(path, width, resolution, origin):
    return np.array([[origin[0] + ((s - 1) % width + 0.5) * resolution,
                      origin[1] + ((s - 1) // width + 0.5) * resolution] for s in path])


def check_checklist(ax, grid, path, diagonal, *, world, resolution=1.0, origin=(0.0, 0.0), occupancy=None):
    """The checklist for one axes showing ``path`` on ``grid``."""
    unit = "m" if world else "cells"
    assert (ax.get_xlabel(), ax.get_ylabel()) == (f"x ({unit})", f"y ({unit})")

    # Limits: the known extent plus the margin, in world coordinates.
    want_x, want_y = expected_limits(occupancy, grid.width, grid.height, resolution, origin)
    assert ax.get_xlim() == pytest.approx(want_x) and ax.get_ylim() == pytest.approx(want_y)

    # The map image covers the grid in world coordinates; its colours tell the classes apart.
    (image,) = ax.images
    assert image.get_extent() == pytest.approx(
        [origin[0], origin[0] + grid.width * resolution, origin[1], origin[1] + grid.height * resolution])
    rgb = np.asarray(image.get_array())
    assert rgb.shape[:2] == (grid.height, grid.width)
    blocked = grid.to_array().astype(bool)
    unknown = np.zeros_like(blocked) if occupancy is None else np.asarray(occupancy) < 0
    free_colour = rgb[~blocked & ~unknown][0]
    obstacle_colour = rgb[blocked & ~unknown][0]
    assert np.all(rgb[~blocked & ~unknown] == free_colour) and np.all(rgb[blocked & ~unknown] == obstacle_colour)
    assert not np.array_equal(free_colour, obstacle_colour)
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    if unknown.any():
        unknown_colour = rgb[unknown][0]
        assert np.all(rgb[unknown] == unknown_colour)
        assert not np.array_equal(unknown_colour, free_colour) and not np.array_equal(unknown_colour, obstacle_colour)
        assert "unknown" in texts
    else:
        assert "unknown" not in texts
    assert {"free", "obstacle"} <= set(texts)

    # The optimum's path (A* under the same rule) is drawn, and the planner's.
    c_star, best = shortest_path(grid, path[0], path[-1], diagonal)
    lines = {line.get_label().split(":")[0]: line for line in ax.get_lines()}
    np.testing.assert_allclose(lines["optimum (A*)"].get_xydata(), centres(best, grid.width, resolution, origin))
    length = path_length(grid, path)
    planner = [line for line in ax.get_lines() if f"{length * resolution:.{3 if world else 4}f}" in line.get_label()
               and not line.get_label().startswith("optimum")]
    assert len(planner) == 1
    np.testing.assert_allclose(planner[0].get_xydata(), centres(path, grid.width, resolution, origin))

    # The legend: both lengths in the unit and the gap.
    digits = 3 if world else 4
    gap = 100 * (length - c_star) / c_star
    assert any(f"{length * resolution:.{digits}f} {unit}" in t and f"gap {gap:.2f} %" in t for t in texts), texts
    assert any(t.startswith("optimum (A*)") and f"{c_star * resolution:.{digits}f} {unit}" in t for t in texts), texts
    return gap


def tb3_query(m):
    return m.info.serial_at(-2.0, -0.5), m.info.serial_at(1.5, 1.5)


def test_turtlebot3_map_is_drawn_in_metres_cropped_to_its_known_part():
    m = load_map(TB3)
    assert m.info.unknown_count > 0
    start, goal = tb3_query(m)
    r = plan(m.grid, start, goal, "aca", seed=1, **FAST)
    assert r.path
    fig = plot_path(m, r.path, diagonal="only_when_no_obstacle", label="ACA")
    ax = fig.axes[0]
    check_checklist(ax, m.grid, r.path, "only_when_no_obstacle", world=True, resolution=0.05,
                    origin=(-10.0, -10.0), occupancy=m.occupancy)
    # The 384 x 384 image is 19.2 m wide; the known arena is about 5.6 m of it.
    assert ax.get_xlim()[1] - ax.get_xlim()[0] < 7.0
    matplotlib.pyplot.close(fig)


def test_inflated_map_keeps_the_files_unknowns_when_given_its_occupancy():
    raw = load_map(TB3)
    m = raw.inflated(0.1)
    assert m.occupancy is None
    start, goal = tb3_query(m)
    length, path = shortest_path(m.grid, start, goal, "only_when_no_obstacle")
    fig = plot_path(m, path, occupancy=raw.occupancy, diagonal="only_when_no_obstacle")
    gap = check_checklist(fig.axes[0], m.grid, path, "only_when_no_obstacle", world=True, resolution=0.05,
                          origin=(-10.0, -10.0), occupancy=raw.occupancy)
    assert gap == 0.0
    matplotlib.pyplot.close(fig)


def in_memory_map():
    """30 x 20 cells of 0.1 m, origin (-1.5, 2): the 6 left columns and 4 top rows unknown, a
    wall at x = 15 from y = 6 to 15."""
    occ = np.zeros((20, 30), dtype=np.int8)
    occ[:, :6] = -1
    occ[:4, :] = -1
    occ[4:14, 15] = 100
    grid = Grid.from_array(occ != 0)
    info = MapInfo(30, 20, resolution=0.1, origin=(-1.5, 2.0, 0.0))
    return grid, info, occ


def test_in_memory_map_with_a_resolution_and_a_known_detour():
    grid, info, occ = in_memory_map()
    start, goal = grid.serial(8, 1), grid.serial(25, 14)
    # Right along row 1, then up column 25: longer than A*'s diagonal-first path.
    path = [grid.serial(x, 1) for x in range(8, 26)] + [grid.serial(25, y) for y in range(2, 15)]
    assert check_path(grid, start, goal, path, "only_when_no_obstacle") == (True, "")
    fig = plot_path(grid, path, info=info, occupancy=occ, diagonal="only_when_no_obstacle", label="L-shape")
    gap = check_checklist(fig.axes[0], grid, path, "only_when_no_obstacle", world=True, resolution=0.1,
                          origin=(-1.5, 2.0), occupancy=occ)
    assert gap > 10
    # The same map as a LoadedMap draws the same figure.
    fig2 = plot_path(LoadedMap(grid, info, occ), path, diagonal="only_when_no_obstacle", label="L-shape")
    assert fig2.axes[0].get_xlim() == fig.axes[0].get_xlim()
    matplotlib.pyplot.close("all")


def test_a_map_without_a_resolution_keeps_cell_axes_and_gets_the_optimum():
    m = load_map(REPO / "maps" / "map01.map")
    r = plan(m.grid, 1, 100, "ga", seed=2, diagonal="always", **FAST)
    fig = plot_path(m, r.path, diagonal="always", label="GA")
    check_checklist(fig.axes[0], m.grid, r.path, "always", world=False)
    assert fig.axes[0].get_xlim() == (0.0, 10.0)
    matplotlib.pyplot.close(fig)


def test_a_moving_ai_map_with_a_resolution_given_is_in_metres():
    m = load_map(BENCHMARKS / "movingai" / "random-32-32-10.map", resolution=0.25, origin=(1.0, -2.0))
    length, path = shortest_path(m.grid, m.grid.serial(11, 25), m.grid.serial(7, 13), "only_when_no_obstacle")
    fig = plot_path(m, path, diagonal="only_when_no_obstacle")
    check_checklist(fig.axes[0], m.grid, path, "only_when_no_obstacle", world=True, resolution=0.25, origin=(1.0, -2.0))
    matplotlib.pyplot.close(fig)


def test_a_rotated_map_draws_the_path_where_map_info_puts_it():
    grid, _, occ = in_memory_map()
    info = MapInfo(30, 20, resolution=0.1, origin=(0.0, 0.0, math.pi / 6))
    length, path = shortest_path(grid, grid.serial(8, 1), grid.serial(25, 14), "only_when_no_obstacle")
    fig = plot_path(grid, path, info=info, occupancy=occ, diagonal="only_when_no_obstacle")
    ax = fig.axes[0]
    np.testing.assert_allclose(ax.get_lines()[0].get_xydata(), info.path_to_world(path))
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    for x, y in info.path_to_world(path):
        assert x0 <= x <= x1 and y0 <= y <= y1
    matplotlib.pyplot.close(fig)


def test_paths_grid_gives_every_panel_the_checklist():
    grid, info, occ = in_memory_map()
    start, goal = grid.serial(8, 1), grid.serial(25, 14)
    paths = {a: plan(grid, start, goal, a, seed=3, diagonal="only_when_no_obstacle", **FAST).path for a in ("aca", "ga")}
    fig = plot_paths_grid(LoadedMap(grid, info, occ), paths, diagonal="only_when_no_obstacle")
    assert len(fig.axes) == 2
    for ax, path in zip(fig.axes, paths.values()):
        check_checklist(ax, grid, path, "only_when_no_obstacle", world=True, resolution=0.1, origin=(-1.5, 2.0),
                        occupancy=occ)
    matplotlib.pyplot.close(fig)


def test_sizes_that_disagree_are_refused():
    grid, info, occ = in_memory_map()
    with pytest.raises(ValueError, match="occupancy has shape"):
        plot_path(grid, [], info=info, occupancy=occ[:, :5])
    with pytest.raises(ValueError, match="map info is for 10 x 20 cells"):
        plot_path(grid, [], info=MapInfo(10, 20))
    with pytest.raises(TypeError, match="Grid or a LoadedMap"):
        plot_path(occ, [])


def coarse_unknowns(occupancy, f):
    """A coarse cell is unknown when all the fine cells it covers are (off the map counts)."""
    h, w = occupancy.shape
    hc, wc = -(-h // f), -(-w // f)
    out = np.zeros((hc, wc), dtype=np.int8)
    for yc in range(hc):  # yc counts rows from the bottom
        for xc in range(wc):
            fine = [occupancy[h - 1 - y, x] if y < h and x < w else -1
                    for y in range(yc * f, yc * f + f) for x in range(xc * f, xc * f + f)]
            out[hc - 1 - yc, xc] = -1 if all(v < 0 for v in fine) else 0
    return out


@pytest.mark.parametrize("radius, coarsen", [(None, None), ("0.1", None), ("0.1", "5")])
def test_acoga_plan_plot_draws_the_turtlebot3_query_in_metres(tmp_path, monkeypatch, capsys, radius, coarsen):
    figures = []
    real_save = plot_paths_module.save
    monkeypatch.setattr(plot_paths_module, "save", lambda fig, file: figures.append(fig) or real_save(fig, file))
    out = tmp_path / "out.png"
    argv = ["plan", str(TB3), "--start-world", "-2,-0.5", "--goal-world", "1.5,1.5", "--plot", str(out),
            "--json", "--param", "ants=5", "--param", "iterations=5"]
    if radius:
        argv += ["--robot-radius", radius]
    if coarsen:
        argv += ["--coarsen", coarsen]
    assert acoga_main(argv) == 0
    import json

    record = json.loads(capsys.readouterr().out)
    assert out.read_bytes()[:4] == b"\x89PNG" and out.stat().st_size < 150_000
    (fig,) = figures
    raw = load_map(TB3)
    m = raw if radius is None else raw.inflated(float(radius))
    occupancy = raw.occupancy
    if coarsen:
        m = m.coarsened(int(coarsen))
        occupancy = coarse_unknowns(raw.occupancy, int(coarsen))
    gap = check_checklist(fig.axes[0], m.grid, record["path"], record["diagonal"], world=True,
                          resolution=m.info.resolution, origin=(-10.0, -10.0), occupancy=occupancy)
    assert gap == pytest.approx(100 * (record["length"] - record["optimal_length"]) / record["optimal_length"])


def test_acoga_plan_plot_into_a_missing_folder_is_one_line(tmp_path, capsys):
    assert acoga_main(["plan", str(REPO / "maps" / "map01.map"), "--plot", str(tmp_path / "no" / "p.png")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("acoga: error: ") and err.count("\n") == 1 and "no/p.png" in err


def test_acoga_experiment_draws_every_planners_best_path_in_metres(tmp_path, monkeypatch, capsys):
    figures = []
    real_save = plot_paths_module.save
    monkeypatch.setattr(plot_paths_module, "save", lambda fig, file: figures.append(fig) or real_save(fig, file))
    m = load_map(TB3)
    start, goal = tb3_query(m)
    assert acoga_main(["experiment", str(TB3), "--start", str(start), "--goal", str(goal), "--algorithms", "aca,ga",
                       "--runs", "2", "--param", "ants=5", "--param", "iterations=5",
                       "--diagonal", "only_when_no_obstacle", "--out", str(tmp_path)]) == 0
    import json

    records = [json.loads(line) for line in (tmp_path / "runs.jsonl").read_text().splitlines()]
    (fig,) = figures
    assert [ax.get_title() for ax in fig.axes] == ["ACA", "GA"]
    for ax, algorithm in zip(fig.axes, ("aca", "ga")):
        best = min((r for r in records if r["algorithm"] == algorithm), key=lambda r: (r["length"], r["seed"]))
        check_checklist(ax, m.grid, best["path"], "only_when_no_obstacle", world=True, resolution=0.05,
                        origin=(-10.0, -10.0), occupancy=m.occupancy)
