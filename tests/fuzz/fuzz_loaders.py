"""Coverage-guided fuzzing (atheris, libFuzzer's engine) of the Python map and campaign loaders.

One target per loader; each writes the input to a file of the name and suffix its loader
expects (the loaders take paths) and calls it. The promise checked (docs/maps.md, "Map formats",
"Campaigns"): every input loads, or raises ``ValueError`` whose message starts with the file's
name; the ROS target may also raise ``FileNotFoundError`` when the yaml names a missing image.
Any other exception, a broken invariant of what loaded, a hang (``-timeout``) or memory beyond
``-rss_limit_mb`` is a finding.

    python tests/fuzz/fuzz_loaders.py seed TARGET DIR        # the seed corpus from the repository
    python tests/fuzz/fuzz_loaders.py run TARGET [libFuzzer options] CORPUS_DIR [SEED_DIR ...]
    python tests/fuzz/fuzz_loaders.py replay TARGET FILE ... # the check alone, no atheris needed

``bench/fuzz_loaders.sh`` runs a target for a while; ``tests/python/test_fuzz_loaders.py``
replays the kept findings (``tests/data/fuzz/TARGET/``) and runs every target briefly. Fuzz a
regular install (``pip install .``): the import finder of an editable install bypasses atheris's
instrumentation of acoga itself.
"""

from __future__ import annotations

import atexit
import io
import os
import shutil
import sys
import tempfile
from pathlib import Path
from typing import Iterator, Tuple

REPO = Path(__file__).resolve().parents[2]
# The ROS target's input is the yaml, this line, then the image's bytes (the yaml may name
# any image; only `image.pgm` exists beside it).
IMAGE_SEPARATOR = b"\n#--acoga-fuzz-image--\n"
IMAGE_NAME = "image.pgm"
TARGETS = ("ros", "pgm", "png", "npy", "movingai", "text", "scen", "campaign")


class Finding(AssertionError):
    """The loader broke its promise on this input."""


# the loaders and what they must give -----------------------------------------------------------


def _expect_error(e: BaseException, path: Path, missing_image_ok: bool = False) -> None:
    if isinstance(e, FileNotFoundError):
        if missing_image_ok and "image" in str(e) and str(e).startswith(str(path)):
            return
        raise Finding(f"FileNotFoundError not allowed here: {e}") from e
    if not isinstance(e, ValueError):
        raise Finding(f"{type(e).__name__} instead of ValueError: {e}") from e
    message = str(e)
    if not message.startswith(str(path)) or len(message) <= len(str(path)) + 2:
        raise Finding(f"ValueError whose message does not start with the file's name: {message[:300]!r}") from e
    if len(message) > 2000:
        raise Finding(f"ValueError with a {len(message)}-character message") from e


def _check_loaded_map(m) -> None:
    import numpy as np
    from acoga import _core

    g = m.grid
    if not (0 < g.width and 0 < g.height and g.width * g.height <= _core.MAX_GRID_CELLS):
        raise Finding(f"loaded a {g.width} x {g.height} grid")
    if (m.info.width, m.info.height) != (g.width, g.height):
        raise Finding("MapInfo size differs from the grid's")
    a = g.to_array()
    if a.shape != (g.height, g.width) or int(a.sum()) != g.obstacle_count:
        raise Finding("the grid's array does not match it")
    if m.occupancy is not None:
        occ = m.occupancy
        if occ.shape != a.shape or occ.dtype != np.int8 or (occ.size and (occ.min() < -1 or occ.max() > 100)):
            raise Finding(f"occupancy of shape {occ.shape}, dtype {occ.dtype} outside -1..100")


def _load_map(path: Path, missing_image_ok: bool = False) -> None:
    from acoga import load_map

    try:
        m = load_map(path)
    except Finding:
        raise
    except Exception as e:
        _expect_error(e, path, missing_image_ok)
        return
    _check_loaded_map(m)


def _check_scen(path: Path) -> None:
    from acoga import read_scenarios

    try:
        scen = read_scenarios(path)
    except Exception as e:
        _expect_error(e, path)
        return
    last = 0
    for s in scen:
        if s.line <= last or not (0 <= s.start_x < s.map_width and 0 <= s.goal_y < s.map_height):
            raise Finding(f"implausible scenario {s!r}")
        if not s.optimal_length >= 0:
            raise Finding(f"scenario with optimal length {s.optimal_length!r}")
        last = s.line


def _check_campaign(path: Path) -> None:
    from acoga.experiments import campaign as campaign_module
    from acoga.experiments.campaign import load_campaign

    MAX_CAMPAIGN_RUNS = getattr(campaign_module, "MAX_CAMPAIGN_RUNS", 10**8)

    try:
        c = load_campaign(path)
    except Exception as e:
        _expect_error(e, path)
        return
    if not 0 < c.runs <= MAX_CAMPAIGN_RUNS:
        raise Finding(f"loaded a campaign of {c.runs} runs")
    if len({k for k in c.keys()}) != c.runs:
        raise Finding("two runs of the campaign share a key")


class Workspace:
    """A folder the targets write their inputs into, reused across inputs. The campaign target's
    file sits two levels down with the repository's maps beside it and at ../../maps, where the
    repository's campaign files look for them."""

    def __init__(self) -> None:
        base = Path("/dev/shm") if os.access("/dev/shm", os.W_OK) else None
        self.root = Path(tempfile.mkdtemp(prefix="acoga-fuzz-", dir=base))
        atexit.register(shutil.rmtree, self.root, True)
        self.campaign_dir = self.root / "c" / "d"
        self.campaign_dir.mkdir(parents=True)
        (self.root / "maps").symlink_to(REPO / "maps")
        for entry in (REPO / "maps").iterdir():
            (self.campaign_dir / entry.name).symlink_to(entry)

    def check(self, target: str, data: bytes) -> None:
        r = self.root
        if target == "ros":
            yaml, _, image = data.partition(IMAGE_SEPARATOR)
            (r / IMAGE_NAME).write_bytes(image)
            (r / "map.yaml").write_bytes(yaml)
            _load_map(r / "map.yaml", missing_image_ok=True)
        elif target in ("pgm", "png", "npy", "text"):
            p = r / f"map.{ {'text': 'txt'}.get(target, target) }"
            p.write_bytes(data)
            _load_map(p)
        elif target == "movingai":
            (r / "fuzz.map").write_bytes(data)
            _load_map(r / "fuzz.map")
        elif target == "scen":
            (r / "fuzz.map.scen").write_bytes(data)
            _check_scen(r / "fuzz.map.scen")
        elif target == "campaign":
            p = self.campaign_dir / "fuzz.toml"
            p.write_bytes(data)
            _check_campaign(p)
        else:
            raise SystemExit(f"unknown target {target!r} (known: {', '.join(TARGETS)})")


# seeds: the repository's real maps and campaign files ------------------------------------------


def _as_image_bytes(path: Path, fmt: str) -> bytes:
    from PIL import Image

    out = io.BytesIO()
    with Image.open(path) as im:
        im.save(out, format=fmt)
    return out.getvalue()


def seeds(target: str) -> Iterator[Tuple[str, bytes]]:
    ros = sorted((REPO / "maps" / "benchmarks" / "ros").rglob("*.yaml"))
    pgms = sorted((REPO / "maps" / "benchmarks" / "ros").rglob("*.pgm"))
    movingai = sorted((REPO / "maps").glob("*.map")) + sorted((REPO / "maps" / "benchmarks" / "movingai").glob("*.map"))
    if target == "ros":
        import yaml

        for y in ros:
            doc = yaml.safe_load(y.read_text())
            image = (y.parent / doc["image"]).read_bytes()
            text = y.read_text().replace(str(doc["image"]), IMAGE_NAME).encode()
            yield y.parent.name, text + IMAGE_SEPARATOR + image
    elif target == "pgm":
        for p in pgms:
            yield p.stem, p.read_bytes()
    elif target == "png":
        for p in pgms:
            yield p.stem, _as_image_bytes(p, "PNG")
        yield "TenByTen-ppm", _as_image_bytes(pgms[0], "PPM")
    elif target == "npy":
        import numpy as np
        from acoga import Grid

        for p in movingai[:8] + sorted((REPO / "maps" / "benchmarks" / "small").glob("*.txt")):
            out = io.BytesIO()
            np.save(out, Grid.from_file(p).to_array().astype(bool if p.suffix == ".map" else np.uint8))
            yield p.stem, out.getvalue()
    elif target == "movingai":
        for p in movingai:
            yield p.stem, p.read_bytes()
    elif target == "text":
        for p in sorted((REPO / "maps" / "benchmarks" / "small").glob("*.txt")):
            yield p.stem, p.read_bytes()
    elif target == "scen":
        for p in sorted((REPO / "maps" / "benchmarks" / "movingai").glob("*.scen")):
            yield p.name, p.read_bytes()
    elif target == "campaign":
        for p in sorted((REPO / "bench" / "campaigns").glob("*.toml")) + [REPO / "maps" / "thesis.toml"]:
            yield p.stem, p.read_bytes()
        # thesis.toml's cases carry keys that campaign files do not have: a seed without them too.
        import re

        text = (REPO / "maps" / "thesis.toml").read_text()
        kept = [line for line in text.splitlines()
                if not re.match(r"(group|table|optimal_length\w*|obstacles|traps|thesis_algorithms) =", line)]
        yield "thesis-as-campaign", ("seeds = 3\n" + "\n".join(kept) + "\n").encode()
    else:
        raise SystemExit(f"unknown target {target!r} (known: {', '.join(TARGETS)})")


def write_seeds(target: str, directory: Path) -> int:
    directory.mkdir(parents=True, exist_ok=True)
    n = 0
    for name, data in seeds(target):
        (directory / f"{target}-{name}").write_bytes(data)
        n += 1
    return n


# entry points ----------------------------------------------------------------------------------


def fuzz(target: str, argv: list) -> None:
    import atheris

    # Coverage of our loaders and of the parsers they lean on (PyYAML, Pillow, tomllib); numpy
    # and the C++ extension are not instrumented (the C++ parsers have their libFuzzer target).
    with atheris.instrument_imports(include=["acoga", "yaml", "PIL", "tomllib"]):
        import acoga  # noqa: F401
        import acoga.experiments.campaign  # noqa: F401
        import PIL.Image
        import PIL.PngImagePlugin  # noqa: F401
        import yaml  # noqa: F401

        PIL.Image.init()
    ws = Workspace()

    def one(data: bytes) -> None:
        ws.check(target, data)

    atheris.Setup([sys.argv[0]] + argv, one)
    atheris.Fuzz()


def main(argv: list) -> int:
    if len(argv) < 2 or argv[0] not in ("seed", "run", "replay"):
        print(__doc__, file=sys.stderr)
        return 2
    command, target, rest = argv[0], argv[1], argv[2:]
    if target not in TARGETS:
        print(f"unknown target {target!r} (known: {', '.join(TARGETS)})", file=sys.stderr)
        return 2
    if command == "seed":
        n = write_seeds(target, Path(rest[0]))
        print(f"{n} seeds for {target} in {rest[0]}")
        return 0
    if command == "replay":
        ws = Workspace()
        bad = 0
        for f in rest:
            try:
                ws.check(target, Path(f).read_bytes())
            except Finding as e:
                bad += 1
                print(f"{f}: {e}", file=sys.stderr)
        print(f"{len(rest) - bad} of {len(rest)} inputs kept the promise")
        return 1 if bad else 0
    fuzz(target, rest)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
