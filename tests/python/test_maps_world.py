"""World coordinates (ROS convention) and the `acoga plan` options that use them."""

import csv
import io
import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from acoga import Grid, MapInfo, load_map
from acoga.cli import main

from conftest import BENCHMARKS

TB3 = BENCHMARKS / "ros" / "turtlebot3_navigation2" / "map.yaml"


def test_cell_centres_follow_ros():
    info = MapInfo(4, 3, resolution=0.5, origin=(-1.0, 2.0, 0.0))
    assert info.cell_centre(0, 0) == (-0.75, 2.25)  # the bottom-left cell
    assert info.cell_centre(3, 2) == (0.75, 3.25)  # the top-right cell
    assert info.cell_at(-1.0, 2.0) == (0, 0)  # the origin is the lower-left corner
    assert info.cell_at(-0.51, 2.49) == (0, 0)
    assert info.cell_at(-0.5, 2.5) == (1, 1)  # a border belongs to the upper / right cell
    assert info.serial_at(0.99, 3.49) == 12
    assert info.serial_centre(1) == (-0.75, 2.25)
    assert info.path_to_world([1, 2, 6]) == [(-0.75, 2.25), (-0.25, 2.25), (-0.25, 2.75)]
    assert info.size_metres == (2.0, 1.5)
    assert info.cells(1.25) == 2.5


def test_defaults_are_the_thesis_coordinates():
    g = Grid.from_array(np.zeros((10, 10)))
    info = MapInfo(10, 10)
    for s in (1, 10, 11, 55, 100):
        assert info.serial_centre(s) == g.centre(s)
        assert info.serial_at(*g.centre(s)) == s


def test_off_the_map_and_bad_values():
    info = MapInfo(4, 3, resolution=0.5, origin=(-1.0, 2.0, 0.0))
    for wx, wy in [(-1.01, 2.1), (1.0, 2.1), (0.0, 3.5), (0.0, 1.99)]:
        with pytest.raises(ValueError, match=r"is off the map, which covers x -1\.\.1, y 2\.\.3\.5"):
            info.cell_at(wx, wy)
    with pytest.raises(ValueError, match="finite"):
        info.cell_at(math.nan, 0.0)
    with pytest.raises(ValueError, match="off the 4 x 3 map"):
        info.cell_centre(4, 0)
    with pytest.raises(ValueError, match="serials run from 1 to 12"):
        info.serial_centre(13)
    for kwargs, message in [
        ({"resolution": 0.0}, "resolution must be positive"),
        ({"resolution": -1.0}, "resolution must be positive"),
        ({"resolution": math.inf}, "resolution must be finite"),
        ({"origin": (0.0, math.nan, 0.0)}, "origin must be finite"),
        ({"origin": (0.0, 0.0)}, r"origin must be \(x, y, yaw\)"),
        ({"width": 0}, "width must be a positive integer"),
    ]:
        args = {"width": 4, "height": 3, **kwargs}
        with pytest.raises(ValueError, match=message):
            MapInfo(**args)


def test_yaw_rotates_about_the_origin():
    info = MapInfo(2, 1, resolution=1.0, origin=(10.0, 0.0, math.pi / 2))
    x, y = info.cell_centre(1, 0)  # local (1.5, 0.5) turned a quarter counter-clockwise
    assert (x, y) == pytest.approx((9.5, 1.5))
    assert info.cell_at(9.5, 1.5) == (1, 0)
    with pytest.raises(ValueError, match="before its yaw"):
        info.cell_at(11.0, 0.5)


@settings(max_examples=200, deadline=None)
@given(
    w=st.integers(1, 50),
    h=st.integers(1, 50),
    res=st.floats(1e-3, 100),
    ox=st.floats(-1e4, 1e4),
    oy=st.floats(-1e4, 1e4),
    yaw=st.floats(-4, 4),
    data=st.data(),
)
def test_cell_centre_round_trips(w, h, res, ox, oy, yaw, data):
    info = MapInfo(w, h, res, (ox, oy, yaw))
    x, y = data.draw(st.integers(0, w - 1)), data.draw(st.integers(0, h - 1))
    assert info.cell_at(*info.cell_centre(x, y)) == (x, y)


def test_coarsened_info():
    info = MapInfo(10, 7, resolution=0.05, origin=(-1.0, -2.0, 0.0), unknown_count=3)
    c = info.coarsened(4)
    assert (c.width, c.height, c.resolution, c.origin) == (3, 2, 0.2, (-1.0, -2.0, 0.0))
    # the fine cell (5, 6) lies in the coarse cell (1, 1), whatever the world point inside it
    assert c.cell_at(*info.cell_centre(5, 6)) == (1, 1)


def test_loaded_maps_carry_their_place(tmp_path):
    np.save(tmp_path / "a.npy", np.zeros((3, 4)))
    m = load_map(tmp_path / "a.npy", resolution=0.25, origin=(1, 2))
    assert (m.info.resolution, m.info.origin, m.info.source) == (0.25, (1.0, 2.0, 0.0), str(tmp_path / "a.npy"))
    with pytest.raises(ValueError, match="origin"):
        load_map(tmp_path / "a.npy", origin=(1, 2, 3, 4))
    assert load_map(TB3).info.origin == (-10.0, -10.0, 0.0)


# the CLI ------------------------------------------------------------------------------------------


def run(capsys, *args):
    code = main(["plan", *map(str, args)])
    out, err = capsys.readouterr()
    return code, out, err


def test_plan_from_pose_to_pose_as_csv(capsys):
    code, out, err = run(capsys, TB3, "--start-world", "-2.0,-0.5", "--goal-world", "2.0,0.5", "--output-format", "csv")
    assert (code, err) == (0, "")
    rows = list(csv.DictReader(io.StringIO(out)))
    assert rows[0] == {"serial": "73121", "x": "-1.975", "y": "-0.475"}  # centre of cell (160, 190)
    assert (float(rows[-1]["x"]), float(rows[-1]["y"])) == (2.025, 0.525)
    m = load_map(TB3)
    for r in rows:  # every row is the centre of its serial's cell, on free floor
        assert m.info.serial_at(float(r["x"]), float(r["y"])) == int(r["serial"])
        assert m.grid.is_free(int(r["serial"]))


def test_plan_as_json_with_radius_and_coarsening(capsys):
    code, out, _ = run(capsys, TB3, "--start-world", "-2,-0.5", "--goal-world", "2,0.5", "--output-format", "json",
                       "--robot-radius", "0.15", "--coarsen", "2")
    rec = json.loads(out)
    assert code == 0 and rec["valid"]
    assert (rec["resolution"], rec["origin"], rec["width"], rec["height"]) == (0.1, [-10.0, -10.0, 0.0], 192, 192)
    assert rec["start_world"] == [-1.95, -0.45] and rec["goal_world"] == [2.05, 0.55]
    assert rec["path_world"][0] == rec["start_world"] and rec["path_world"][-1] == rec["goal_world"]
    assert len(rec["path_world"]) == len(rec["path"])
    assert rec["length_m"] == pytest.approx(rec["length"] * 0.1)
    # the same plan without the robot's radius is shorter or equal
    _, out2, _ = run(capsys, TB3, "--start-world", "-2,-0.5", "--goal-world", "2,0.5", "--json", "--coarsen", "2")
    assert json.loads(out2)["length"] <= rec["length"]


def test_plan_world_options_on_a_plain_map(tmp_path, capsys):
    p = tmp_path / "m.txt"
    p.write_text("0 0 0\n0 1 0\n0 0 0\n")
    code, out, _ = run(capsys, p, "--resolution", "2", "--origin", "-3,-3", "--start-world", "-2,-2",
                       "--goal-world", "2,2", "--output-format", "csv", "--diagonal", "never",
                       "--shortest-path")
    assert code == 0
    assert out.splitlines() == ["serial,x,y", "1,-2.0,-2.0", "2,0.0,-2.0", "3,2.0,-2.0", "6,2.0,0.0", "9,2.0,2.0"]
    # no path: exit 1, a message on stderr
    p.write_text("0 1 0\n0 1 0\n0 1 0\n")
    code, out, err = run(capsys, p, "--start-world", "0.5,0.5", "--goal-world", "2.5,2.5", "--output-format", "csv")
    assert (code, out) == (1, "") and "no path" in err


def test_plan_world_endpoint_errors(capsys):
    code, _, err = run(capsys, TB3, "--start-world", "0,0", "--goal-world", "2,0.5")
    assert code == 2 and "--start-world (0, 0) lies in cell (200, 200), which is blocked" in err
    code, _, err = run(capsys, TB3, "--start-world", "-2,-0.5", "--goal-world", "20,0")
    assert code == 2 and "--goal-world (20, 0): world point (20, 0) is off the map" in err
    code, _, err = run(capsys, TB3, "--start-world", "-2,-0.5", "--start", "1")
    assert code == 2 and "give --start or --start-world, not both" in err
    # free with unknown=obstacle at 0.05 m, but within a 0.3 m robot of the pillar at (-1.1, -1.1)
    code, _, err = run(capsys, TB3, "--start-world", "-1.1,-0.75", "--goal-world", "2,0.5", "--robot-radius", "0.3")
    assert code == 2 and "blocked" in err


def test_json_output_keeps_its_old_fields(capsys, repo):
    code, out, _ = run(capsys, repo / "maps" / "map01.map", "--json", "--diagonal", "always")
    rec = json.loads(out)
    assert code == 0
    assert {"map", "algorithm", "diagonal", "start", "goal", "length", "path", "valid"} <= rec.keys()
    assert rec["path_world"][0] == [0.5, 0.5]  # serial 1's centre: the thesis's coordinates
