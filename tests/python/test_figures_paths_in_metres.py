"""docs/figures/paths_in_metres.py, which draws the docs' path figures, runs (fast) and writes
them; the committed images exist and stay small."""

import re
import subprocess
import sys

from conftest import HANG_SECONDS, REPO

SCRIPT = REPO / "docs" / "figures" / "paths_in_metres.py"
IMAGES = ("plan_turtlebot3.png", "experiment_turtlebot3_paths.png")
MAX_BYTES = 150_000


def test_the_script_writes_the_figures(tmp_path):
    out = subprocess.run([sys.executable, str(SCRIPT), "--out", str(tmp_path), "--quick"],
                         capture_output=True, text=True, timeout=HANG_SECONDS)
    assert out.returncode == 0, out.stderr
    length, optimum = map(float, re.search(r"ACA-GA ([\d.]+) m, optimum ([\d.]+) m", out.stdout).groups())
    assert length >= optimum > 3.5  # the arena query: a little over 4 m
    for name in IMAGES:
        data = (tmp_path / name).read_bytes()
        assert data[:4] == b"\x89PNG" and len(data) < MAX_BYTES, name


def test_the_committed_figures_are_there_and_small():
    for name in IMAGES:
        data = (REPO / "docs" / "images" / name).read_bytes()
        assert data[:4] == b"\x89PNG" and len(data) < MAX_BYTES, name
