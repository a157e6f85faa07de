"""map_server's modes on every grey value: trinary, scale, raw, negate, and the lethal cut."""

import numpy as np
import pytest

from acoga import Grid, load_map

YAML = """image: g.pgm
resolution: 0.1
origin: [0.0, 0.0, 0.0]
negate: {negate}
occupied_thresh: 0.65
free_thresh: 0.196
mode: {mode}
"""


@pytest.fixture
def gradient(tmp_path):
    """A 16 x 16 PGM holding every grey value 0..255, row 0 first."""
    values = np.arange(256, dtype=np.uint8).reshape(16, 16)
    (tmp_path / "g.pgm").write_bytes(b"P5\n16 16\n255\n" + values.tobytes())
    return tmp_path, values.astype(int)


def occupancy(tmp_path, mode, negate=0, **options):
    (tmp_path / "g.yaml").write_text(YAML.format(mode=mode, negate=negate))
    return load_map(tmp_path / "g.yaml", **options).occupancy.astype(int)


def expected_trinary(v, negate):
    p = v / 255 if negate else (255 - v) / 255
    return np.where(p > 0.65, 100, np.where(p < 0.196, 0, -1))


def test_trinary_and_negate(gradient):
    tmp_path, v = gradient
    np.testing.assert_array_equal(occupancy(tmp_path, "trinary"), expected_trinary(v, False))
    np.testing.assert_array_equal(occupancy(tmp_path, "trinary", negate=1), expected_trinary(v, True))
    # the boundaries in grey: occupied up to 89, free from 206, unknown between
    t = occupancy(tmp_path, "trinary").ravel()
    assert (t[:90] == 100).all() and (t[90:206] == -1).all() and (t[206:] == 0).all()


def test_scale(gradient):
    tmp_path, v = gradient
    p = (255 - v) / 255
    want = np.where(p > 0.65, 100, np.where(p < 0.196, 0, np.rint((p - 0.196) / (0.65 - 0.196) * 100)))
    got = occupancy(tmp_path, "scale")
    np.testing.assert_array_equal(got, want)
    assert set(np.unique(got)) >= {0, 1, 50, 99, 100}
    # A cell is an obstacle from `lethal` on (Nav2's default 100: only the occupied ones).
    (tmp_path / "g.yaml").write_text(YAML.format(mode="scale", negate=0))
    assert Grid.from_file(tmp_path / "g.yaml").obstacle_count == int((want == 100).sum())
    assert Grid.from_file(tmp_path / "g.yaml", lethal=50).obstacle_count == int((want >= 50).sum())
    with pytest.raises(ValueError, match="lethal occupancy 0 must be a whole number in 1..100"):
        Grid.from_file(tmp_path / "g.yaml", lethal=0)


def test_raw_ignores_negate(gradient):
    tmp_path, v = gradient
    want = np.where(v <= 100, v, -1)
    np.testing.assert_array_equal(occupancy(tmp_path, "raw"), want)
    np.testing.assert_array_equal(occupancy(tmp_path, "raw", negate=1), want)
    # raw values 1..99 are not lethal; unknown (101..255) follows the unknown policy
    (tmp_path / "g.yaml").write_text(YAML.format(mode="raw", negate=0))
    assert Grid.from_file(tmp_path / "g.yaml").obstacle_count == 1 + 155
    assert Grid.from_file(tmp_path / "g.yaml", unknown="free").obstacle_count == 1


def test_scale_mode_transparent_pixels_are_unknown(tmp_path):
    from PIL import Image

    rgba = np.zeros((1, 3, 4), dtype=np.uint8)
    rgba[0, :, :3] = 254  # white-ish: free
    rgba[0, :, 3] = [255, 128, 0]  # opaque, half, transparent
    Image.fromarray(rgba, "RGBA").save(tmp_path / "g.png")
    (tmp_path / "g.yaml").write_text(YAML.format(mode="scale", negate=0).replace("g.pgm", "g.png"))
    assert load_map(tmp_path / "g.yaml").occupancy.tolist() == [[0, -1, -1]]
    # trinary averages alpha in: (254 * 3 + a) / 4 -> shades 0.999, 0.87, 0.75 -> free, free, unknown
    (tmp_path / "g.yaml").write_text(YAML.format(mode="trinary", negate=0).replace("g.pgm", "g.png"))
    assert load_map(tmp_path / "g.yaml").occupancy.tolist() == [[0, 0, -1]]


def test_plain_image_threshold(gradient):
    tmp_path, v = gradient
    m = load_map(tmp_path / "g.pgm", threshold=0.5)
    np.testing.assert_array_equal(m.grid.to_array(), ((255 - v) / 255 > 0.5).astype(np.uint8))
    assert m.info.unknown_count == 0
    n = load_map(tmp_path / "g.pgm", threshold=0.5, negate=True)
    np.testing.assert_array_equal(n.grid.to_array(), (v / 255 > 0.5).astype(np.uint8))
    with pytest.raises(ValueError, match="threshold 1.5 is not a probability"):
        load_map(tmp_path / "g.pgm", threshold=1.5)
