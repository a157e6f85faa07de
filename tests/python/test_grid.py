import pickle

import numpy as np
import pytest

import acoga
from acoga import Grid


def test_numbering_follows_the_thesis():
    g = Grid.from_array(np.zeros((10, 10)))
    assert g.serial(0, 0) == 1  # bottom-left
    assert g.serial(9, 0) == 10
    assert g.serial(0, 1) == 11
    assert g.serial(9, 9) == 100
    for s in range(1, 101):
        x, y = g.xy(s)
        # thesis eq. (1): x = mod(s - 1, 10) + 0.5, y = int((s - 1) / 10) + 0.5
        assert g.centre(s) == ((s - 1) % 10 + 0.5, (s - 1) // 10 + 0.5)
        assert g.serial(x, y) == s


def test_from_array_row_zero_is_the_top_row():
    a = np.zeros((3, 4), dtype=bool)
    a[0, 0] = True  # top-left
    a[2, 3] = True  # bottom-right
    g = Grid.from_array(a)
    assert (g.width, g.height, g.obstacle_count) == (4, 3, 2)
    assert not g.is_free(g.serial(0, 2))
    assert not g.is_free(g.serial(3, 0))
    assert g.is_free(1)
    np.testing.assert_array_equal(g.to_array(), a.astype(np.uint8))


def test_to_array_is_a_read_only_view():
    g = Grid.from_array(np.eye(5))
    a = g.to_array()
    assert not a.flags.writeable
    assert a.base is not None
    with pytest.raises(ValueError):
        a[0, 0] = 0


def test_non_zero_is_obstacle_for_any_numeric_dtype():
    a = np.array([[0.0, 0.5], [-1.0, 0.0]])
    assert Grid.from_array(a).obstacle_count == 2
    assert Grid.from_array(a.T.copy(order="F")).obstacle_count == 2
    assert Grid.from_array(np.array([[0, 255]], dtype=np.uint8)).obstacle_count == 1


@pytest.mark.parametrize(
    "bad, message",
    [
        (np.zeros(5), "2-D"),
        (np.zeros((2, 2, 2)), "2-D"),
        (np.array([["a", "b"]]), "dtype"),
        (np.array([[0.0, np.nan]]), "NaN"),
        (np.zeros((0, 3)), "positive"),
    ],
)
def test_from_array_rejects_bad_arrays(bad, message):
    with pytest.raises(ValueError, match=message):
        Grid.from_array(bad)


def test_serial_errors():
    g = Grid.from_array(np.zeros((2, 3)))
    with pytest.raises(ValueError, match="off the map"):
        g.xy(7)
    with pytest.raises(ValueError, match="off the map"):
        g.is_free(0)
    with pytest.raises(ValueError, match="off the 3 x 2 map"):
        g.serial(3, 0)
    with pytest.raises(TypeError):
        g.xy(1.5)


def test_file_round_trip_and_pickle(tmp_path, repo):
    g = Grid.from_file(repo / "maps" / "map01.map")
    out = tmp_path / "copy.map"
    g.save(out)
    assert Grid.from_file(out) == g
    assert pickle.loads(pickle.dumps(g)) == g
    assert "width=10" in repr(g)


def test_bad_files_give_clear_errors(tmp_path):
    with pytest.raises(FileNotFoundError, match="no such file"):
        Grid.from_file(tmp_path / "missing.map")
    p = tmp_path / "short.map"
    p.write_text("type octile\nheight 2\nwidth 3\nmap\n...\n..\n")
    with pytest.raises(ValueError, match=r"short.map:6: map row 2 has 2 cells, expected width 3"):
        Grid.from_file(p)
    p.write_text("type octile\nheigth 2\n")
    with pytest.raises(ValueError, match=r"short.map:2: unexpected header line"):
        Grid.from_file(p)
    q = tmp_path / "map.xyz"
    q.write_text("")
    with pytest.raises(ValueError, match="unknown map format"):
        Grid.from_file(q)


def test_neighbors_follow_the_rule():
    # 3 x 3, obstacle in the centre: from the bottom-left only orthogonal moves pass its corner.
    g = Grid.from_array([[0, 0, 0], [0, 1, 0], [0, 0, 0]])
    assert sorted(g.neighbors(1, "always")) == [2, 4]  # 5 is the obstacle
    assert sorted(g.neighbors(2, "always")) == [1, 3, 4, 6]
    assert sorted(g.neighbors(2, "only_when_no_obstacle")) == [1, 3]
    assert sorted(g.neighbors(2, "if_at_most_one_obstacle")) == [1, 3, 4, 6]
    with pytest.raises(ValueError, match="unknown diagonal rule"):
        g.neighbors(2, "sometimes")


def test_distance_matrix_is_limited():
    g = Grid.from_array(np.zeros((10, 10)))
    d = g.distance_matrix()
    assert d.shape == (100, 100)
    assert d[0, 99] == pytest.approx(9 * 2**0.5)
    with pytest.raises(ValueError, match="limited to 10000 cells"):
        Grid.from_array(np.zeros((101, 100))).distance_matrix()


def test_version():
    assert acoga.__version__.count(".") == 2
