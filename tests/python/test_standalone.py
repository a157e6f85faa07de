"""The repository stands alone: nothing it tracks reads material from beside the clone.

CI runs with the project's shared folder next to the clone, so a new reference to it would pass
there and fail for everyone who clones the repository alone; only this test catches it. The
benchmark maps the code uses are under maps/benchmarks/, each listed in its SOURCES.md.
"""

import gzip
import hashlib
import re
import subprocess
from pathlib import Path

import pytest

from conftest import BENCHMARKS, REPO

# "../shared", or a path built from the parent folder and "shared" (Python and CMake spellings).
OUTSIDE = re.compile(r"\.\./shared\b|parents?\b[^\n]{0,20}[\"']shared[\"']|SOURCE_DIR\}/\.\./")


def tracked_files():
    try:
        out = subprocess.run(["git", "ls-files", "-z"], cwd=REPO, capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    return [REPO / p for p in out.decode().split("\0") if p]


def text_of(path: Path) -> str:
    raw = path.read_bytes()
    if path.suffix == ".gz":
        raw = gzip.decompress(raw)
    return raw.decode("utf-8", errors="replace")


def test_no_tracked_file_refers_outside_the_repository():
    offenders = []
    for path in tracked_files():
        if path == Path(__file__).resolve():
            continue  # its examples of what to catch
        for n, line in enumerate(text_of(path).splitlines(), 1):
            if OUTSIDE.search(line):
                offenders.append(f"{path.relative_to(REPO)}:{n}: {line.strip()[:120]}")
    assert not offenders, "files that read from beside the clone:\n" + "\n".join(offenders)


def test_the_pattern_catches_the_usual_spellings():
    for bad in ['MAP = "../shared/benchmarks/x.map"', 'REPO.parent / "shared" / "benchmarks"',
                "Path(__file__).parents[3] / 'shared'", 'X="${PROJECT_SOURCE_DIR}/../shared"']:
        assert OUTSIDE.search(bad), bad
    assert not OUTSIDE.search("ops::shared_cells(a, b)")


def git_blob(data: bytes) -> str:
    return hashlib.sha1(b"blob %d\0" % len(data) + data).hexdigest()


def test_every_benchmark_file_is_the_one_its_sources_note_names():
    """SOURCES.md gives each copied file's git blob hash in the repository it came from."""
    rows = re.findall(r"^\| ([\w./-]+) \| (\d+) \| ([0-9a-f]{8}) \|", (BENCHMARKS / "SOURCES.md").read_text(), re.M)
    assert len(rows) >= 35
    for name, size, blob in rows:
        # names are relative to their section's folder (movingai/, ros/, small/)
        matches = [p for p in BENCHMARKS.rglob(Path(name).name) if p.relative_to(BENCHMARKS).parts[1:] == Path(name).parts]
        assert len(matches) == 1, name
        data = matches[0].read_bytes()
        assert len(data) == int(size) and git_blob(data).startswith(blob), name
