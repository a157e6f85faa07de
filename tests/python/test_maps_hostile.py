"""Hostile input to the Python loaders: each malformed file gives a ValueError starting with the
file's name (and line, for text) or a FileNotFoundError, never a crash, a hang, a huge
allocation or a silently wrong grid."""

import re
import struct
import zlib
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from acoga import Grid, load_map
from acoga.cli import main

GOOD_YAML = """image: m.pgm
resolution: 0.05
origin: [-1.0, -2.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
"""


def pgm(width: int, height: int, pixels: bytes, maxval: int = 255, magic: str = "P5") -> bytes:
    return f"{magic}\n{width} {height}\n{maxval}\n".encode() + pixels


def png_chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png(width: int, height: int, rows: bytes) -> bytes:
    """An 8-bit grey PNG; ``rows`` are the filtered scanlines (a 0 byte before each)."""
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + png_chunk(b"IDAT", zlib.compress(rows))
            + png_chunk(b"IEND", b""))


@pytest.fixture
def ros_dir(tmp_path: Path) -> Path:
    (tmp_path / "m.pgm").write_bytes(pgm(3, 2, bytes([0, 205, 254, 254, 254, 0])))
    (tmp_path / "m.yaml").write_text(GOOD_YAML)
    return tmp_path


def error_of(path: Path, kind=ValueError, **options) -> str:
    with pytest.raises(kind) as e:
        Grid.from_file(path, **options)
    message = str(e.value)
    # Every message names the file it is about.
    assert str(path) in message or path.name in message, message
    return message


def test_the_good_yaml_loads(ros_dir):
    m = load_map(ros_dir / "m.yaml")
    # row 0 (top): 0 occupied, 205 unknown -> obstacle, 254 free; row 1: free free occupied
    assert m.grid.to_array().tolist() == [[1, 1, 0], [0, 0, 1]]
    assert m.info.unknown_count == 1 and m.info.origin == (-1.0, -2.0, 0.0)


# ROS yaml -------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "edit, message",
    [
        (("image: m.pgm", "image: nothere.pgm"), r"m.yaml:1: image 'nothere.pgm' not found"),
        (("resolution: 0.05", "resolution: fine"), r"m.yaml:2: resolution 'fine' is not a number"),
        (("resolution: 0.05", "resolution: -0.05"), r"m.yaml:2: resolution -0.05 must be positive"),
        (("resolution: 0.05", "resolution: 0"), r"m.yaml:2: resolution 0 must be positive"),
        (("resolution: 0.05", "resolution: .nan"), r"m.yaml:2: resolution nan is not a finite number"),
        (("resolution: 0.05", "resolution: true"), r"m.yaml:2: resolution True is not a number"),
        (("origin: [-1.0, -2.0, 0.0]", "origin: [-1.0, -2.0]"), r"m.yaml:3: origin \[-1.0, -2.0\] is not \[x, y, yaw\]"),
        (("origin: [-1.0, -2.0, 0.0]", "origin: [a, 0, 0]"), r"m.yaml:3: origin 'a' is not a number"),
        (("origin: [-1.0, -2.0, 0.0]", "origin: 5"), r"m.yaml:3: origin 5 is not \[x, y, yaw\]"),
        (("negate: 0", "negate: 2"), r"m.yaml:4: negate 2 is not 0 or 1"),
        (("negate: 0", "negate: -1"), r"m.yaml:4: negate -1 is not 0 or 1"),
        (("negate: 0", "negate: yes please"), r"m.yaml:4: negate 'yes please' is not 0 or 1"),
        (("occupied_thresh: 0.65", "occupied_thresh: 1.5"), r"m.yaml:5: occupied_thresh 1.5 is not a probability"),
        (("free_thresh: 0.196", "free_thresh: -0.1"), r"m.yaml:6: free_thresh -0.1 is not a probability"),
        (("free_thresh: 0.196", "free_thresh: 0.9"), r"m.yaml:6: free_thresh 0.9 must be below occupied_thresh 0.65"),
        (("free_thresh: 0.196", "free_thresh: 0.65\nmode: scale"), r"m.yaml:6: free_thresh 0.65 must be below"),
        (("occupied_thresh: 0.65", "occupied_thresh: '0.65'"), r"m.yaml:5: occupied_thresh '0.65' is not a number"),
        (("free_thresh: 0.196", "free_thresh: 0.196\nmode: fancy"), r"m.yaml:7: mode 'fancy' is not one of trinary, scale, raw"),
        (("negate: 0\n", ""), r"m.yaml: missing map_server field 'negate'"),
        (("image: m.pgm\n", ""), r"m.yaml: missing map_server field 'image'"),
        (("resolution: 0.05\n", ""), r"m.yaml: missing map_server field 'resolution'"),
        (("negate: 0", "negate: 0\nnegate: 1"), r"m.yaml:5: 'negate' given twice"),
        (("origin: [-1.0, -2.0, 0.0]", "origin: [-1.0, -2.0, 0.0"), r"m.yaml:\d+: invalid yaml"),
        (("image: m.pgm", "image: [m.pgm"), r"m.yaml:\d+: invalid yaml"),
        (("image: m.pgm", "image: 7"), r"m.yaml:1: image 7 is not a file name"),
    ],
)
def test_bad_yaml_fields(ros_dir, edit, message):
    old, new = edit
    (ros_dir / "m.yaml").write_text(GOOD_YAML.replace(old, new))
    kind = FileNotFoundError if "not found" in message else ValueError
    assert re.search(message, error_of(ros_dir / "m.yaml", kind)), message


@pytest.mark.parametrize(
    "text, message",
    [
        ("", r"m.yaml:1: empty yaml"),
        ("- image: m.pgm\n", r"m.yaml:1: expected a mapping of map_server fields"),
        ("just words\n", r"m.yaml:1: expected a mapping"),
        ("image: m.pgm\n\tresolution: 1\n", r"m.yaml:\d+: invalid yaml"),
    ],
)
def test_yaml_that_is_not_a_map_description(ros_dir, text, message):
    (ros_dir / "m.yaml").write_text(text)
    assert re.search(message, error_of(ros_dir / "m.yaml"))


def test_yaml_not_utf8_or_huge(ros_dir):
    (ros_dir / "m.yaml").write_bytes(b"image: \xff\xfe.pgm\n")
    assert "not UTF-8" in error_of(ros_dir / "m.yaml")
    (ros_dir / "m.yaml").write_text("# " + "x" * (1 << 20) + "\n" + GOOD_YAML)
    assert "too large for a map_server yaml" in error_of(ros_dir / "m.yaml")


def test_yaml_options_that_the_yaml_already_sets(ros_dir):
    assert "resolution comes from the yaml" in error_of(ros_dir / "m.yaml", resolution=0.1)
    assert "threshold comes from the yaml" in error_of(ros_dir / "m.yaml", threshold=0.5)
    with pytest.raises(ValueError, match="unknown cells are 'obstacle' or 'free'"):
        Grid.from_file(ros_dir / "m.yaml", unknown="maybe")


def test_yaml_pointing_at_a_broken_image(ros_dir):
    (ros_dir / "m.pgm").write_bytes(pgm(3, 2, b"\x00\x00"))
    message = error_of(ros_dir / "m.yaml")
    assert message.startswith(f"{ros_dir / 'm.yaml'}: image ")
    assert "m.pgm: truncated image: 3 x 2 pixels need 6 bytes of pixel data, the file has 2" in message


def test_absolute_image_path_and_ignored_keys(ros_dir, tmp_path):
    other = tmp_path / "sub"
    other.mkdir()
    (other / "abs.yaml").write_text(
        GOOD_YAML.replace("image: m.pgm", f"image: {ros_dir / 'm.pgm'}") + "map_type: occupancy\n"
    )
    assert Grid.from_file(other / "abs.yaml") == Grid.from_file(ros_dir / "m.yaml")


# PGM ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "data, message",
    [
        (pgm(3, 2, b"\x00" * 5), "truncated image: 3 x 2 pixels need 6 bytes of pixel data, the file has 5"),
        (pgm(3, 2, b"\x00" * 11, maxval=65535), "need 12 bytes of pixel data, the file has 11"),
        (b"P5\n3 2\n", "truncated PGM header (no maxval)"),
        (b"P5\n3", "truncated PGM header (no height)"),
        (b"P5 3 2 255", "truncated PGM header (no white space after maxval)"),
        (b"P5\n-3 2\n255\n", "PGM width '-3' is not a positive whole number"),
        (b"P5\nthree 2\n255\n", "PGM width 'three' is not a positive whole number"),
        (b"P5\n3 2.5\n255\n", "PGM height '2.5' is not a positive whole number"),
        (pgm(3, 2, b"\x00" * 6, maxval=0), "PGM maxval 0 is outside 1..65535"),
        (pgm(3, 2, b"\x00" * 6, maxval=70000), "PGM maxval 70000 is outside 1..65535"),
        (pgm(0, 2, b""), "image size must be positive, got 0 x 2"),
        (pgm(3, 2, bytes([0, 1, 2, 3, 4, 200]), maxval=100), "PGM pixel value 200 exceeds maxval 100"),
        (b"P2\n2 2\n255\n0 1 2\n", "truncated image: 2 x 2 pixels, the file has 3 values"),
        (b"P2\n2 2\n255\n0 1 2 x\n", "plain PGM pixel value 'x' is not a whole number up to 65535"),
        (b"P2\n2 2\n255\n0 1 2 -3\n", "plain PGM pixel value '-3' is not a whole number"),
        (b"P2\n2 2\n255\n0 1 2 1_0\n", "plain PGM pixel value '1_0' is not a whole number"),
        (b"P2\n2 2\n9\n0 1 2 30\n", "PGM pixel value 30 exceeds maxval 9"),
    ],
)
def test_bad_pgm(tmp_path, data, message):
    p = tmp_path / "bad.pgm"
    p.write_bytes(data)
    assert message in error_of(p)


def test_pgm_too_large_is_refused_before_allocating(tmp_path):
    p = tmp_path / "huge.pgm"
    p.write_bytes(b"P5\n100000 100000\n255\n" + b"\x00" * 16)
    assert "image of 100000 x 100000 pixels is larger than the limit of 67108864 cells" in error_of(p)
    p.write_bytes(b"P5\n999999999 999999999\n255\n")
    assert "larger than the limit" in error_of(p)
    p.write_bytes(b"P5\n9999999999 1\n255\n")
    assert "PGM width '9999999999' is not a positive whole number" in error_of(p)


def test_pgm_variants_read_alike(tmp_path):
    pixels = [0, 205, 254, 254, 254, 0]
    (tmp_path / "a.pgm").write_bytes(pgm(3, 2, bytes(pixels)))
    (tmp_path / "b.pgm").write_bytes(b"P2\n# a comment\n3 2 # another\n255\n" + " ".join(map(str, pixels)).encode())
    wide = np.array(pixels, dtype=">u2") * 257
    (tmp_path / "c.pgm").write_bytes(pgm(3, 2, wide.tobytes(), maxval=65535))
    (tmp_path / "d.pgm").write_bytes(pgm(3, 2, bytes(pixels)) + b"trailing bytes are ignored")
    grids = [Grid.from_file(tmp_path / f"{n}.pgm") for n in "abcd"]
    assert all(g == grids[0] for g in grids)
    assert grids[0].to_array().tolist() == [[1, 1, 0], [0, 0, 1]]


# PNG ------------------------------------------------------------------------------------------


def test_png_truncated_corrupt_or_huge(tmp_path):
    good = png(2, 2, b"\x00\x00\xff\x00\xff\x00")
    p = tmp_path / "m.png"
    p.write_bytes(good)
    assert Grid.from_file(p).to_array().tolist() == [[1, 0], [0, 1]]
    p.write_bytes(good[:40])
    assert "cannot read image" in error_of(p)
    p.write_bytes(good[:20])
    assert "cannot read image" in error_of(p)
    p.write_bytes(b"\x89PNG\r\n\x1a\n" + b"garbage" * 10)
    assert "cannot read image" in error_of(p)
    # A header announcing 100000 x 100000 pixels over a few bytes of data.
    p.write_bytes(png(100000, 100000, b"\x00" * 10))
    assert "image of 100000 x 100000 pixels is larger than the limit" in error_of(p)


def test_png_modes_read_as_map_server_reads_them(tmp_path):
    from PIL import Image

    grey = np.array([[0, 205, 254], [254, 254, 0]], dtype=np.uint8)
    want = [[1, 1, 0], [0, 0, 1]]
    Image.fromarray(grey).save(tmp_path / "l.png")
    Image.fromarray(np.dstack([grey] * 3)).save(tmp_path / "rgb.png")
    Image.fromarray(grey.astype(np.uint16) * 257).save(tmp_path / "i16.png")
    Image.fromarray(grey).convert("P").save(tmp_path / "p.png")
    Image.fromarray(grey).convert("1", dither=Image.Dither.NONE).save(tmp_path / "bw.png")
    for name in ("l.png", "rgb.png", "i16.png", "p.png"):
        assert Grid.from_file(tmp_path / name).to_array().tolist() == want, name
    # 1-bit: 205 and 254 become white, 0 black
    assert Grid.from_file(tmp_path / "bw.png").to_array().tolist() == [[1, 0, 0], [0, 0, 1]]
    # Trinary mode averages an opaque alpha (255) in: grey 0 + alpha 255 -> 127.5 -> unknown.
    Image.fromarray(np.dstack([grey, np.full_like(grey, 255)]), "LA").save(tmp_path / "la.png")
    m = load_map(tmp_path / "la.png", unknown="free")
    assert m.occupancy.tolist() == [[-1, 0, 0], [0, 0, -1]]


# npy ------------------------------------------------------------------------------------------


def test_npy_good_and_fortran(tmp_path):
    a = np.array([[0, 1, 0], [1, 0, 0]], dtype=np.int16)
    np.save(tmp_path / "c.npy", a)
    np.save(tmp_path / "f.npy", np.asfortranarray(a))
    np.save(tmp_path / "b.npy", a.astype(bool))
    for n in "cfb":
        m = load_map(tmp_path / f"{n}.npy", resolution=0.5)
        assert m.grid.to_array().tolist() == a.tolist() and m.info.format == "npy"
        assert m.info.resolution == 0.5


@pytest.mark.parametrize(
    "array, message",
    [
        (np.zeros(5), "a map needs a 2-D array, the file holds shape (5,)"),
        (np.zeros((2, 2, 2)), "a map needs a 2-D array"),
        (np.zeros((2, 0)), "array shape (2, 0) has no cells"),
        (np.array([["a", "b"]]), "a map needs a boolean or numeric array, the file holds <U1"),
        (np.zeros((2, 2), dtype=complex), "a map needs a boolean or numeric array"),
        (np.array([[0.0, np.nan]]), "the grid array holds NaN"),
        (np.zeros((2, 2), dtype=[("a", "i4")]), "a map needs a boolean or numeric array"),
    ],
)
def test_bad_npy(tmp_path, array, message):
    p = tmp_path / "bad.npy"
    np.save(p, array)
    assert message in error_of(p)


def test_npy_object_truncated_huge(tmp_path):
    p = tmp_path / "bad.npy"
    np.save(p, np.array([[None, 1]], dtype=object), allow_pickle=True)
    assert "boolean or numeric array, the file holds object" in error_of(p)
    np.save(p, np.zeros((20, 20)))
    p.write_bytes(p.read_bytes()[:-8])
    assert "truncated npy: shape (20, 20) of float64 needs 3200 bytes, the file has 3192" in error_of(p)
    header = "{'descr': '|u1', 'fortran_order': False, 'shape': (100000, 100000), }"
    header += " " * (-(len(header) + 11) % 64) + "\n"
    p.write_bytes(b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode())
    assert "array of 100000 x 100000 cells is larger than the limit" in error_of(p)
    p.write_bytes(b"\x93NUMPY\x01\x00\x10\x00{'descr': 'zz'}")
    assert "bad npy header" in error_of(p)


# text matrices, detection, files ----------------------------------------------------------------


@pytest.mark.parametrize(
    "text, message",
    [
        ("0 0 1\n0 1\n", "m.txt:2: row has 2 values, expected 3 (as the first row)"),
        ("0 0 1\n0 1 1 0\n", "m.txt:2: row has 4 values, expected 3"),
        ("0 0 1\n0 2 1\n", "m.txt:2: value '2' in column 2 is not 0 or 1"),
        ("0,0,1\n0,-1,1\n", "m.txt:2: value '-1' in column 2 is not 0 or 1"),
        ("0 0 1\n\n# c\n0 x 1\n", "m.txt:4: value 'x' in column 2 is not 0 or 1"),
        ("1 0\n0.5 1\n", "m.txt:2: value '0.5' in column 1 is not 0 or 1"),
    ],
)
def test_bad_text_matrix(tmp_path, text, message):
    p = tmp_path / "m.txt"
    p.write_text(text)
    assert message in error_of(p)


def test_text_matrix_commas_comments_blank_lines(tmp_path):
    p = tmp_path / "m.csv"
    p.write_text("# top row first\n0,1,0\n\n1, 0, 0\r\n")
    assert Grid.from_file(p).to_array().tolist() == [[0, 1, 0], [1, 0, 0]]


def test_unknown_missing_and_folder(tmp_path):
    with pytest.raises(FileNotFoundError, match="no such file"):
        Grid.from_file(tmp_path / "none.yaml")
    assert "is a folder" in error_of(tmp_path)
    for name, data in [("x.bin", b"\x00\x01\x02"), ("notes.md", b"# a map\n"), ("e.txt", b"")]:
        (tmp_path / name).write_bytes(data)
        assert "unknown map format" in error_of(tmp_path / name)
    (tmp_path / "opts.txt").write_text("0 1\n")
    assert "threshold and negate apply only to images" in error_of(tmp_path / "opts.txt", threshold=0.5)


# the CLI: one line, exit 2 ----------------------------------------------------------------------


@pytest.mark.parametrize(
    "files, args, message",
    [
        ({"m.yaml": GOOD_YAML.replace("m.pgm", "gone.pgm")}, ["m.yaml"], "image 'gone.pgm' not found"),
        ({"m.pgm": pgm(3, 2, b"\x00")}, ["m.pgm"], "truncated image"),
        ({"m.txt": "0 1\n1\n"}, ["m.txt"], "m.txt:2: row has 1 values"),
        ({"m.map": "type octile\nheight 2\n"}, ["m.map"], "m.map:2: missing 'width' header line"),
        ({"m.txt": "0 0\n0 0\n"}, ["m.txt", "--start-world", "5,5", "--goal", "1"],
             "--start-world (5, 5): world point (5, 5) is off the map"),
        ({"m.txt": "0 0\n0 0\n"}, ["m.txt", "--robot-radius", "-1"], "--robot-radius -1.0: must be a non-negative"),
        ({"m.txt": "0 0\n0 0\n"}, ["m.txt", "--coarsen", "0"], "coarsening factor must be a positive integer"),
        ({"m.txt": "0 0\n0 0\n"}, ["m.txt", "--origin", "1,x"], "--origin '1,x': expected X,Y or X,Y,YAW"),
        ({"m.txt": "0 0\n0 0\n"}, ["m.txt", "--resolution", "-2"], "resolution must be positive"),
    ],
)
def test_cli_errors_are_one_line_and_exit_2(tmp_path, capsys, monkeypatch, files, args, message):
    monkeypatch.chdir(tmp_path)
    for name, data in files.items():
        (tmp_path / name).write_bytes(data if isinstance(data, bytes) else data.encode())
    (tmp_path / "m.pgm").exists() or (tmp_path / "m.pgm").write_bytes(pgm(3, 2, bytes(6)))
    assert main(["plan", *args]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert err.startswith("acoga: error: ") and err.count("\n") == 1, err
    assert message in err


# random bytes never escape as anything but ValueError -------------------------------------------


PREFIXES = [b"", b"P5\n", b"P2\n", b"P5\n4 3\n255\n", b"\x89PNG\r\n\x1a\n", b"\x93NUMPY\x01\x00",
            b"0 1 0\n", GOOD_YAML.encode()[:60]]


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(prefix=st.sampled_from(PREFIXES), tail=st.binary(max_size=200), suffix=st.sampled_from([".pgm", ".png", ".npy", ".txt", ".yaml"]))
def test_random_files_give_value_errors_only(tmp_path, prefix, tail, suffix):
    p = tmp_path / f"fuzz{suffix}"
    p.write_bytes(prefix + tail)
    (tmp_path / "m.pgm").write_bytes(pgm(3, 2, bytes(6)))
    try:
        Grid.from_file(p)
    except (ValueError, FileNotFoundError) as e:
        assert str(e)


def test_deeply_nested_yaml_and_a_huge_text_row(tmp_path):
    p = tmp_path / "deep.yaml"
    p.write_text("image: " + "[" * 50000 + "\n")
    assert "deep.yaml:1: yaml nested more than 32 deep" in error_of(p)
    # Refused before PyYAML, whose scanner slows with the depth (a fuzzer's timeout, kept in
    # tests/data/fuzz/png/); 32 deep is still parsed, and refused for what it holds.
    p.write_text("origin: [0, 0, 0]\nimage: " + "[" * 32 + "]" * 32 + "\n")
    assert "nested more than" not in error_of(p)
    q = tmp_path / "wide.txt"
    q.write_bytes(b"0 " * 3_000_000 + b"\n" + b"0 1\n")  # 3 million cells on one line: cheap
    assert "wide.txt:2: row has 2 values, expected 3000000" in error_of(q)
    q.write_bytes(b"0 " * 1_000_000 + b"7\n")
    assert "wide.txt:1: value '7' in column 1000001 is not 0 or 1" in error_of(q)
