"""Snapshots of a run (``plan(snapshot_every=N)``) and their animation (``acoga.animate``,
``acoga animate``): which rows they hold, that they change nothing the run computes, the frames
and size of the file, and clear errors."""

import runpy
import shutil
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

import acoga
from acoga.animation import MIN_DPI, _Frames, gif_frames, snapshot_stride, thin
from acoga.planning import untimed
from conftest import HANG_SECONDS, REPO

MAP04 = REPO / "maps" / "map04.map"
QUICK = dict(ants=5, iterations=6, population=6, generations=3, stall=0)


@pytest.fixture(scope="module")
def grid():
    return acoga.Grid.from_file(MAP04)


def acoga_cli(*args):
    return subprocess.run([sys.executable, "-m", "acoga", *args], capture_output=True, text=True, timeout=HANG_SECONDS)


def run_record(r):
    return untimed(r.to_dict())


# --- snapshots ------------------------------------------------------------------------------

def test_snapshots_every_n_rows_and_at_each_phase_end(grid):
    r = acoga.plan(grid, 1, 100, "aca", 3, "always", snapshot_every=4, **QUICK)
    assert [s.iteration for s in r.snapshots] == [4, 6]
    hybrid = acoga.plan(grid, 1, 100, "ga-aca", 3, "always", snapshot_every=2, **QUICK)
    # GA rows 1-3, colony rows 4-9: row 3 ends the GA phase.
    assert [s.iteration for s in hybrid.snapshots] == [2, 3, 4, 6, 8, 9]
    assert [s.phase_name for s in hybrid.snapshots] == ["ga", "ga", "aca", "aca", "aca", "aca"]
    assert acoga.plan(grid, 1, 100, "aca", 3, "always", **QUICK).snapshots == ()


def test_colony_snapshots_hold_one_float_a_cell_and_the_paths(grid):
    r = acoga.plan(grid, 1, 100, "aca-ga", 5, "always", snapshot_every=1, keep_pheromone=True, **QUICK)
    assert len(r.snapshots) == r.history.iterations == QUICK["iterations"]
    for s in r.snapshots:
        assert s.population is None and s.pheromone.shape == (grid.size,) and s.pheromone.dtype == np.float32
        assert not s.pheromone.flags.writeable
        assert acoga.path_length(grid, list(s.best)) == pytest.approx(r.history["best"][s.iteration - 1])
    last = r.snapshots[-1]
    np.testing.assert_array_equal(last.pheromone, r.pheromone.max(axis=1).astype(np.float32))
    assert list(last.best) == r.path


def test_ga_snapshots_hold_the_population(grid):
    r = acoga.plan(grid, 1, 100, "ga", 2, "always", snapshot_every=1, **QUICK)
    for s in r.snapshots:
        assert s.pheromone is None and len(s.population) == QUICK["population"]
        assert all(acoga.check_path(grid, 1, 100, list(p), "always")[0] for p in s.population)
        shortest = min(acoga.path_length(grid, list(p)) for p in s.population)
        assert acoga.path_length(grid, list(s.iteration_best)) == pytest.approx(shortest)


@pytest.mark.parametrize("algorithm", acoga.ALGORITHMS)
def test_snapshots_change_nothing_the_run_computes(grid, algorithm):
    plain = acoga.plan(grid, 1, 100, algorithm, 9, "always", keep_pheromone=True, **QUICK)
    shot = acoga.plan(grid, 1, 100, algorithm, 9, "always", keep_pheromone=True, snapshot_every=1, **QUICK)
    assert shot.snapshots
    assert run_record(plain) == run_record(shot)
    if plain.pheromone is not None:
        np.testing.assert_array_equal(plain.pheromone, shot.pheromone)


def test_snapshots_over_their_byte_limit_are_refused(grid):
    with pytest.raises(ValueError, match=r"snapshots every 1 rows would need about .* over their limit"):
        acoga.plan(grid, 1, 100, "aca", 0, "always", snapshot_every=1, snapshot_max_bytes=500, **QUICK)
    with pytest.raises(ValueError, match="snapshot_every -1"):
        acoga.plan(grid, 1, 100, "aca", 0, "always", snapshot_every=-1, **QUICK)


# --- the animation --------------------------------------------------------------------------

def test_stride_and_thinning():
    assert snapshot_stride(100, 1, 11) == 10 and snapshot_stride(5, 1, 60) == 1
    assert thin(12, 5) == [0, 3, 6, 9, 11] and thin(3, 5) == [0, 1, 2]
    for count in range(1, 80):
        for most in range(2, 12):
            kept = thin(count, most)
            assert len(kept) <= most and kept[-1] == count - 1 and kept == sorted(set(kept))


def test_animate_writes_one_frame_a_snapshot(grid, tmp_path):
    params = {**QUICK, "iterations": 12}
    written, run = acoga.animate(grid, 1, 100, tmp_path / "a.gif", "aca", 1, "always", max_frames=5, **params)
    # every = ceil(12 / (5 - 1)) = 3: rows 3, 6, 9, 12.
    assert [s.iteration for s in run.snapshots] == [3, 6, 9, 12]
    assert written.frames == 4 and written.iterations == (3, 6, 9, 12)
    assert gif_frames(written.file) == 4 and written.bytes == written.file.stat().st_size
    with Image.open(written.file) as im:
        im.seek(3)
        assert im.size[0] > 100


def test_a_long_run_is_thinned_to_max_frames(grid, tmp_path):
    params = {**QUICK, "iterations": 12}
    written, run = acoga.animate(grid, 1, 100, tmp_path / "a.gif", "aca", 1, "always", every=1, max_frames=5,
                                 **params)
    assert len(run.snapshots) == 12
    assert written.iterations == (1, 4, 7, 10, 12) and gif_frames(written.file) == 5


def test_the_file_is_kept_under_max_bytes(grid, tmp_path):
    free, _ = acoga.animate(grid, 1, 100, tmp_path / "big.gif", "aca", 1, "always", every=1, **QUICK)
    limit = free.bytes * 0.6
    small, _ = acoga.animate(grid, 1, 100, tmp_path / "small.gif", "aca", 1, "always", every=1,
                             max_bytes=limit, **QUICK)
    assert small.bytes <= limit and small.file.stat().st_size <= limit
    assert small.dpi < free.dpi or small.frames < free.frames
    assert gif_frames(small.file) == small.frames
    with pytest.raises(ValueError, match=f"even 2 frames at {MIN_DPI:g} dpi .* raise the size limit"):
        acoga.animate(grid, 1, 100, tmp_path / "tiny.gif", "aca", 1, "always", every=3, max_bytes=300, **QUICK)
    assert not (tmp_path / "tiny.gif").exists()


def test_ga_frames_draw_the_population(grid):
    r = acoga.plan(grid, 1, 100, "ga-aca", 4, "always", snapshot_every=1, **QUICK)
    ga = next(s for s in r.snapshots if s.phase_name == "ga")
    colony = next(s for s in r.snapshots if s.phase_name == "aca")
    frames = _Frames(r, grid, r.snapshots, None)
    frames.draw(ga)
    assert len(frames.population.get_segments()) == QUICK["population"]
    assert "GA, 6 individuals" in frames.title.get_text()
    with_population = np.asarray(frames.image(ga, 60))
    frames.draw(colony)
    assert len(frames.population.get_segments()) == 0
    assert "colony" in frames.title.get_text()
    without = ga.__class__(**{**ga.__dict__, "population": ()})
    assert not np.array_equal(with_population, np.asarray(frames.image(without, 60)))


def test_bad_options_are_clear_errors(grid, tmp_path, monkeypatch):
    with pytest.raises(ValueError, match="written as .gif or .mp4"):
        acoga.animate(grid, 1, 100, tmp_path / "a.png", **QUICK)
    with pytest.raises(ValueError, match="the directory .* does not exist"):
        acoga.animate(grid, 1, 100, tmp_path / "no" / "a.gif", **QUICK)
    with pytest.raises(ValueError, match="max_frames 1"):
        acoga.animate(grid, 1, 100, tmp_path / "a.gif", max_frames=1, **QUICK)
    with pytest.raises(ValueError, match="fps must be a positive number"):
        acoga.animate(grid, 1, 100, tmp_path / "a.gif", fps=0, **QUICK)
    with pytest.raises(ValueError, match="every 0"):
        acoga.animate(grid, 1, 100, tmp_path / "a.gif", every=0, **QUICK)
    monkeypatch.setattr("shutil.which", lambda name: None)
    with pytest.raises(ValueError, match="MP4 needs ffmpeg"):
        acoga.animate(grid, 1, 100, tmp_path / "a.mp4", **QUICK)
    walled = acoga.Grid.from_array(np.array([[0, 1, 0]] * 3, dtype=np.uint8))
    with pytest.raises(ValueError, match="unreachable from the start, so nothing ran"):
        acoga.animate(walled, 1, 9, tmp_path / "a.gif", **QUICK)
    plain = acoga.plan(grid, 1, 100, "aca", 0, "always", **QUICK)
    with pytest.raises(ValueError, match="no snapshots.*snapshot_every"):
        acoga.write_animation(plain, grid, tmp_path / "a.gif")


# --- the command line -----------------------------------------------------------------------

def test_cli_animate_writes_the_gif(tmp_path):
    out = tmp_path / "run.gif"
    res = acoga_cli("animate", str(MAP04), "--diagonal", "always", "--goal", "9,9", "--out", str(out),
                    "--max-frames", "4", "--param", "ants=5", "--param", "iterations=9")
    assert res.returncode == 0, res.stderr
    # every = ceil(9 / 3) = 3: rows 3, 6, 9.
    assert gif_frames(out) == 3
    assert f"wrote {out}: 3 frames (iterations 3 to 9 of 9)" in res.stdout


def test_cli_animate_errors_are_one_line(tmp_path):
    for args, message in (
        (["--out", str(tmp_path / "a.png")], "written as .gif or .mp4"),
        (["--out", str(tmp_path / "a.gif"), "--every", "0"], "--every 0"),
        (["--out", str(tmp_path / "a.gif"), "--max-frames", "1"], "max_frames 1"),
        (["--out", str(tmp_path / "a.gif"), "--param", "ants=0"], "ants"),
        (["--out", str(tmp_path / "a.gif"), "--start", "99,99"], "--start"),
        (["--out", str(tmp_path / "a.mp4")], "MP4 needs ffmpeg") if shutil.which("ffmpeg") is None else
        (["--out", str(tmp_path / "a.gif"), "--fps", "0"], "fps"),
        (["--out", str(tmp_path / "a.gif"), "--max-kb", "0.1", "--param", "ants=5", "--param", "iterations=4"],
         "raise the size limit"),
    ):
        res = acoga_cli("animate", str(MAP04), *args)
        assert res.returncode == 2, (args, res.stderr)
        assert res.stderr.startswith("acoga: error:") and message in res.stderr and "Traceback" not in res.stderr


def test_cli_help_lists_animate_and_its_options():
    top = acoga_cli("--help")
    assert "animate" in top.stdout
    own = acoga_cli("animate", "--help")
    assert own.returncode == 0
    for option in ("--out", "--algorithm", "--seed", "--every", "--max-frames", "--max-kb", "--fps", "--param",
                   "--start", "--goal", "--start-world", "--goal-world"):
        assert option in own.stdout, option


# --- the figure in the docs -----------------------------------------------------------------

def test_docs_figure_script_writes_a_small_gif(tmp_path, monkeypatch):
    out = tmp_path / "animate_aca.gif"
    monkeypatch.setattr(sys, "argv", ["animation.py", str(out)])
    runpy.run_path(str(REPO / "docs" / "figures" / "animation.py"), run_name="__main__")
    assert 2 <= gif_frames(out) and out.stat().st_size < 300_000
