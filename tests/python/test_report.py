import csv
import json
import struct
import zlib

import matplotlib.image
import numpy as np
import pytest

from acoga.experiments.experiment import THESIS_CASES
from acoga.experiments.records import read_jsonl
from acoga.experiments.indexes import summarize
from acoga.experiments.report import read_thesis_tables, reproduce


def check_png(path):
    """A real PNG: signature, a sane IHDR, every chunk's CRC, and pixels that are not one colour."""
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos = 8
    chunks = []
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        assert zlib.crc32(kind + body) == crc, (path, kind)
        chunks.append(kind)
        pos += 12 + length
    assert chunks[0] == b"IHDR" and chunks[-1] == b"IEND"
    w, h = struct.unpack(">II", data[16:24])
    assert w > 200 and h > 150
    pixels = matplotlib.image.imread(path)
    assert pixels.std() > 0.05, f"{path} looks blank"


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduce")
    # Two of the thesis's cases, three runs each, both presets: small, but every step of the real thing.
    text = THESIS_CASES.read_text()
    blocks = text.split("[[case]]")
    small = out / "cases.toml"
    small.write_text("[[case]]".join([blocks[0], blocks[1], blocks[5]]).replace('map = "', f'map = "{THESIS_CASES.parent}/'))
    return reproduce(out, presets=("thesis", "default"), runs=3, progress=False, cases_file=small, robustness_runs=3)


def test_report_has_every_table_and_figure(report):
    text = report.read_text()
    assert "### Table 2: map01" in text and "### Table 6: map05_6_96" in text
    assert "## Preset `thesis`" in text and "## Preset `default`" in text
    assert "The thesis's conclusions against these runs" in text
    assert "**confirmed**" in text or "**inconclusive**" in text or "**contradicted**" in text
    assert "95 % interval" in text and "converged to c* at" in text
    # Which conclusions survive: the original, 7 more orientations and 6 readings, a row per claim
    # of the two cases (map01: 3, map05 6 -> 96: 2).
    table = [line for line in text.split("## Which conclusions survive")[1].splitlines() if line.startswith("| Group")]
    assert len(table) == 5 and all(line.count("|") == 1 + 1 + 14 + 1 for line in table)
    assert (report.parent / "robustness.csv").read_text().count("\n") == 1 + 5
    figures = [line.split("](")[1].rstrip(")") for line in text.splitlines() if line.startswith("![")]
    assert len(figures) == 2 * 2 * 4
    for name in figures:
        check_png(report.parent / name)


def test_report_tables_are_computed_from_the_json_lines(report):
    runs = read_jsonl(report.parent / "runs_thesis.jsonl")
    assert len(runs) == 2 * 4 * 3
    aca_map01 = [r for r in runs if r["case"] == "map01" and r["algorithm"] == "aca"]
    # Recompute two indexes by hand from the records and find them in the CSV.
    lengths = [r["length"] for r in aca_map01]
    c_star = aca_map01[0]["optimal_length"]
    robustness = 100 * (np.mean(lengths) - c_star) / c_star
    with open(report.parent / "indexes_thesis.csv") as f:
        row = next(r for r in csv.DictReader(f) if r["case"] == "map01" and r["algorithm"] == "aca")
    assert float(row["robustness_pct"]) == pytest.approx(robustness)
    assert float(row["best_length"]) == min(lengths)
    assert float(row["timing_pct"]) == pytest.approx(summarize(aca_map01)["timing_pct"])
    # And the Markdown report shows that row's value beside the thesis's.
    thesis = read_thesis_tables()[("map01", 1, 100, "aca")]
    assert f"| ACA | yes | {thesis['optimal_length']} / {min(lengths):.4f} |" in report.read_text()
    assert f"{thesis['robustness_pct']} / {robustness:.2f}" in report.read_text()


def test_thesis_tables_are_read():
    t = read_thesis_tables()
    assert t[("map01", 1, 100, "ga")]["best_pct"] == "4.21"
    assert len(t) == 14
