"""Small campaigns for the campaign tests, and the comparison of their records."""

import json
from pathlib import Path

from conftest import REPO

MAPS = REPO / "maps"
# Moving AI coordinates (y from the top) on map01: (0, 9) is serial 1, (9, 0) serial 100.
SCEN = "version 1\n0\tmap01.map\t10\t10\t0\t9\t9\t0\t14.48528137\n1\tmap01.map\t10\t10\t0\t0\t9\t9\t14.48528137\n"


# Params for runs that take a while (about 0.1 s a chunk of 5 seeds): 40 ants and every one of
# `{}` iterations (no stall limit), for the tests that kill or interrupt a campaign mid-way.
LONG_RUNS = "ants = 40\nstall = 0\niterations = {}\n"


def write_campaign(directory: Path, seeds: int = 6, chunk: int = 2, params: str = "ants = 10\niterations = 15\n"
                   "population = 10\ngenerations = 4\n", settings: str = "[grid]\nbeta = [3, 5]\n",
                   name: str = "small") -> Path:
    """Two inline cases and a two-line .scen selection, all four algorithms, a [grid] of two
    settings: 3 x 4 x 2 x seeds runs."""
    directory.mkdir(parents=True, exist_ok=True)
    (directory / "map01.map").write_text((MAPS / "map01.map").read_text())
    (directory / "tiny.map.scen").write_text(SCEN)
    path = directory / f"{name}.toml"
    path.write_text(f"""
name = "{name}"
algorithms = ["ga", "aca", "ga-aca", "aca-ga"]
seeds = {seeds}
chunk = {chunk}

[params]
{params}
{settings}
[[case]]
id = "map02"
map = "{MAPS / 'map02.map'}"
start = 1
goal = 100
rule = "always"

[[case]]
id = "map05"
map = "{MAPS / 'map05.map'}"
start = [0, 4]
goal = [9, 6]
rule = "always"

[[scen]]
id = "tiny"
scen = "tiny.map.scen"
""")
    return path


def lines(path: Path) -> list:
    return [json.loads(s) for s in path.read_text().splitlines()] if path.exists() else []


def written(path: Path) -> int:
    """Lines in a file being written, a partial last one included (not parsed: it may be cut)."""
    return len(path.read_bytes().splitlines()) if path.exists() else 0


def key(r: dict) -> tuple:
    return (r["case"], r["algorithm"], r["setting"], r["seed"])


def by_key(records: list) -> dict:
    """Records by run key, without the fields that may differ between two runs (the timings);
    a key found twice is a failure."""
    out = {}
    for r in records:
        k = key(r)
        assert k not in out, f"run {k} is in the file twice"
        out[k] = {f: v for f, v in r.items() if f not in ("seconds", "cpu_seconds")}
    return out


def assert_same_runs(got: list, want: list) -> None:
    g, w = by_key(got), by_key(want)
    assert sorted(g) == sorted(w), "not the same runs"
    for k in w:  # every field: lengths, paths, found_iteration, the whole history
        assert g[k] == w[k], f"run {k} differs"
