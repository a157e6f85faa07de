"""The colony at work, as a GIF (or an MP4 where ffmpeg is installed): one frame per snapshot of
a run (``plan(snapshot_every=N)``), each the pheromone field (log colour scale, obstacles grey),
the iteration's best path and the best so far, with the iteration and the lengths written on
it; GA rows show the population's paths instead of a field.

The file stays small for long runs: the run snapshots every ``every`` rows, chosen so that at
most ``max_frames`` frames come out, and a file over ``max_bytes`` is drawn again at a lower
resolution, then with fewer frames, until it fits (or the call says it cannot).

Drawing goes through matplotlib's Agg canvas directly, never ``pyplot``, so no backend is
picked and nothing is left open; matplotlib and Pillow are imported when a file is drawn, so
that ``import acoga`` does not pay for them."""

from __future__ import annotations

import math
import os
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, List, Optional, Sequence, Tuple, Union

import numpy as np

from ._internal import PathLike, as_int
from .errors import Error, MissingFileError
from .grid import Grid
from .io.maps import LoadedMap
from .paths import DEFAULT_DIAGONAL_RULE
from .planners import planner
from .planning import DEFAULT_SNAPSHOT_MAX_BYTES, ParamValue, Result, Snapshot, plan, resolve_params

if TYPE_CHECKING:
    from PIL import Image

DEFAULT_MAX_FRAMES = 60
DEFAULT_MAX_BYTES = 2_000_000
DEFAULT_FPS = 5.0
DEFAULT_DPI = 80.0
# Below this a frame's text is no longer legible: the size limit takes frames away instead.
MIN_DPI = 40.0
FORMATS = (".gif", ".mp4")


@dataclass(frozen=True)
class Animation:
    """What :func:`acoga.animate` or :func:`acoga.write_animation` wrote: the file, its frames,
    the resolution they were drawn at and the file's size."""

    #: The file written (.gif or .mp4).
    file: Path
    #: How many frames it holds.
    frames: int
    #: The 1-based history row each frame shows, in order (as :attr:`Snapshot.iteration`).
    iterations: Tuple[int, ...]
    #: The resolution the frames were drawn at, in dots per inch (lower than asked when the
    #: size limit made it so).
    dpi: float
    #: The file's size, in bytes.
    bytes: int


def snapshot_stride(rows: int, phases: int, max_frames: int) -> int:
    """The snapshot interval N that gives at most ``max_frames`` frames over ``rows`` history
    rows in ``phases`` phases (each phase adds its last row). ``max_frames`` must exceed
    ``phases``."""
    if max_frames <= phases:
        raise Error(f"max_frames {max_frames}: must be more than {phases} (each phase's last row is a frame)")
    return max(1, math.ceil(rows / (max_frames - phases)))


def thin(count: int, max_frames: int) -> List[int]:
    """Indices of at most ``max_frames`` of ``count`` frames, evenly strided, the last kept."""
    if max_frames < 2:
        raise Error(f"max_frames {max_frames}: an animation needs at least 2")
    if count <= max_frames:
        return list(range(count))
    step = math.ceil(count / (max_frames - 1))
    kept = list(range(0, count, step))
    if kept[-1] != count - 1:
        kept.append(count - 1)
    return kept


def _check_file(file: PathLike) -> Path:
    out = Path(file)
    suffix = out.suffix.lower()
    if suffix not in FORMATS:
        raise Error(f"{out}: an animation is written as .gif or .mp4, not {suffix or 'a name without a suffix'!r}")
    if not out.parent.is_dir():
        raise MissingFileError(f"{out}: the directory {out.parent} does not exist")
    if suffix == ".mp4" and shutil.which("ffmpeg") is None:
        raise Error(f"{out}: writing MP4 needs ffmpeg, which is not on PATH; write a .gif instead "
                    "(or install ffmpeg)")
    return out


def _positive(value: float, what: str) -> float:
    v = float(value)
    if not (math.isfinite(v) and v > 0):
        raise Error(f"{what} must be a positive number, got {value!r}")
    return v


class _Frames:
    """One figure whose artists each frame updates: the field, the population, two paths, text."""

    def __init__(self, result: Result, grid: Grid, shown: Sequence[Snapshot], resolution: Optional[float]) -> None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.collections import LineCollection
        from matplotlib.colors import ListedColormap
        from matplotlib.figure import Figure

        from .plots.mapview import MapView

        self.result, self.grid, self.resolution = result, grid, resolution
        self.centres = MapView(grid).points  # drawn in cells: a cell's centre is (x + 0.5, y + 0.5)
        self.blocked = grid.to_array().astype(bool)
        self.rows = result.history.iterations
        fields = [s.pheromone[~self.blocked[::-1].reshape(-1)] for s in shown if s.pheromone is not None]
        values = np.concatenate(fields) if fields else np.array([1.0])
        lo, hi = float(np.log10(values.min())), float(np.log10(values.max()))
        w, h = grid.width, grid.height
        # The map's longer side 4.4 inches, whatever its shape; room beside it for the colour bar
        # and above and below for the text and the legend, which need 4.6 inches across.
        self.fig = Figure(figsize=(max(4.6, 1.2 + 4.4 * min(1.0, w / h)), 0.9 + max(2.0, 4.4 * min(1.0, h / w))),
                          layout="constrained")
        FigureCanvasAgg(self.fig)
        ax = self.fig.add_subplot()
        extent = (0, w, 0, h)
        ax.imshow(np.where(self.blocked, 1.0, np.nan), cmap=ListedColormap(["0.55"]), extent=extent,
                  interpolation="nearest")
        self.field = ax.imshow(np.ma.masked_all((h, w)), cmap="viridis", vmin=lo, vmax=max(hi, lo + 1e-9),
                               extent=extent, interpolation="nearest")
        self.fig.colorbar(self.field, ax=ax, label="log10 largest outgoing pheromone", shrink=0.9)
        ga = any(s.pheromone is None for s in shown)
        self.population = LineCollection([], colors="tab:green", linewidths=0.8, alpha=0.35,
                                         label="GA population" if ga else "_population")
        ax.add_collection(self.population)
        # The iteration's best is drawn over the best so far, dashed: where they agree both show.
        (self.best,) = ax.plot([], [], color="tab:red", linewidth=2.6, label="best so far")
        (self.iteration_best,) = ax.plot([], [], color="magenta", linewidth=1.3, linestyle=(0, (3, 2)),
                                         label="iteration best")
        for serial, mark, colour in ((result.start, "s", "tab:green"), (result.goal, "*", "tab:red")):
            x, y = self.centres([serial])[0]
            ax.plot([x], [y], marker=mark, markersize=9, color=colour, markeredgecolor="black")
        ax.legend(loc="upper left", bbox_to_anchor=(0, -0.005), ncol=3, fontsize=7, frameon=False)
        ax.set_xlim(0, w)
        ax.set_ylim(0, h)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        self.title = ax.set_title("", fontsize=8.5)

    def _length(self, value: float) -> str:
        if not math.isfinite(value):
            return "none"
        if self.resolution is not None and self.resolution != 1:
            return f"{value * self.resolution:.2f} m"
        return f"{value:.2f}"

    def draw(self, s: Snapshot) -> None:
        grid, ga = self.grid, s.pheromone is None
        if ga:
            self.field.set_data(np.ma.masked_all((grid.height, grid.width)))
            self.population.set_segments([self.centres(p) for p in (s.population or ())])
        else:
            level = np.log10(np.asarray(s.pheromone, dtype=float)).reshape(grid.height, grid.width)[::-1]
            self.field.set_data(np.ma.masked_array(level, mask=self.blocked))
            self.population.set_segments([])
        for line, path in ((self.iteration_best, s.iteration_best), (self.best, s.best)):
            xy = self.centres(path)
            line.set_data(xy[:, 0], xy[:, 1])
        h = self.result.history
        row = s.iteration - 1
        phase = f"GA, {len(s.population or ())} individuals" if ga else "colony"
        self.title.set_text(
            f"{self.result.algorithm.upper()} iteration {s.iteration}/{self.rows} ({phase})\n"
            f"iteration best {self._length(float(h['iteration_best'][row]))}, "
            f"best so far {self._length(float(h['best'][row]))}"
        )

    def image(self, s: Snapshot, dpi: float) -> "Image.Image":
        from PIL import Image

        self.draw(s)
        self.fig.set_dpi(dpi)
        canvas = self.fig.canvas
        canvas.draw()
        rgba = np.asarray(canvas.buffer_rgba())  # type: ignore[attr-defined]
        return Image.fromarray(rgba[..., :3].copy())


def _write(frames: _Frames, shown: Sequence[Snapshot], file: Path, fps: float, dpi: float) -> int:
    """Draws ``shown`` into ``file`` at ``dpi``; returns the file's bytes."""
    if file.suffix.lower() == ".mp4":
        from matplotlib.animation import FFMpegWriter

        writer = FFMpegWriter(fps=max(1, round(fps)))  # ffmpeg's rate is whole frames a second
        with writer.saving(frames.fig, str(file), dpi):
            for s in shown:
                frames.draw(s)
                writer.grab_frame()
    else:
        from PIL import Image

        images = [frames.image(s, dpi).quantize(colors=96, method=Image.Quantize.MEDIANCUT) for s in shown]
        images[0].save(file, save_all=True, append_images=images[1:], duration=max(1, round(1000 / fps)),
                       loop=0, optimize=True)
    return file.stat().st_size


def write_animation(
    result: Result,
    grid: Union[Grid, LoadedMap],
    file: PathLike,
    *,
    max_frames: int = DEFAULT_MAX_FRAMES,
    max_bytes: float = DEFAULT_MAX_BYTES,
    fps: float = DEFAULT_FPS,
    dpi: float = DEFAULT_DPI,
) -> Animation:
    """Write the snapshots of a run as an animation, one frame a snapshot.

    Each frame shows the pheromone field (each cell's largest outgoing pheromone, log colour
    scale, obstacles grey), the row's best path (dashed) and the best so far, with the
    iteration and both lengths in its title; a GA row shows the population's paths instead of
    a field. The file is kept under ``max_bytes``: one over it is drawn again at a lower
    resolution (down to ``MIN_DPI``, 40 dpi), then with half the frames, until it fits.

    Parameters
    ----------
    result : Result
        A run planned with ``snapshot_every`` > 0 (:func:`acoga.plan`), on ``grid``.
    grid : Grid or LoadedMap
        The run's map. With a :class:`~acoga.LoadedMap` whose resolution is not 1 the lengths
        are written in metres, otherwise in cells.
    file : PathLike
        The file to write: ``.gif``, or ``.mp4`` where ffmpeg is on ``PATH``. Its directory
        must exist; an existing file is replaced.
    max_frames : int, optional
        At most this many frames (2 or more; 60 by default): an even stride over the
        snapshots, the last kept.
    max_bytes : float, optional
        The file's size limit, in bytes (2 MB by default).
    fps : float, optional
        Frames a second (5 by default; MP4 rounds it to a whole number).
    dpi : float, optional
        The resolution to draw at first, in dots per inch (80 by default).

    Returns
    -------
    Animation
        What was written: the file, its frames and the rows they show, the dpi, the bytes.

    Raises
    ------
    MissingFileError
        When the file's directory does not exist (a ``FileNotFoundError``).
    Error
        When the result has no snapshots (planned without ``snapshot_every``, or unreachable),
        the snapshots are of another map's size, the file's suffix is neither ``.gif`` nor
        ``.mp4``, ``.mp4`` is asked without ffmpeg, an option is out of range, or even two
        frames at ``MIN_DPI`` exceed ``max_bytes`` (the file is then removed).
    ArgumentTypeError
        When ``max_frames`` is not an integer (a ``TypeError``).
    """
    out = _check_file(file)
    loaded = grid if isinstance(grid, LoadedMap) else None
    g = loaded.grid if loaded is not None else grid
    assert isinstance(g, Grid)
    max_frames = as_int(max_frames, "max_frames")
    limit, fps, dpi = _positive(max_bytes, "max_bytes"), _positive(fps, "fps"), _positive(dpi, "dpi")
    snaps = result.snapshots
    if not snaps:
        why = ("the goal is unreachable from the start, so nothing ran" if result.status == "unreachable"
               else "plan it with snapshot_every=N")
        raise Error(f"the result has no snapshots to animate ({why})")
    first = snaps[0].pheromone if snaps[0].pheromone is not None else None
    if first is not None and first.shape != (g.size,):
        raise Error(f"the snapshots hold {first.shape[0]} cells, the map {g.size}: not the run's map")
    shown = [snaps[i] for i in thin(len(snaps), max_frames)]
    frames = _Frames(result, g, shown, loaded.info.resolution if loaded is not None else None)
    try:
        while True:
            size = _write(frames, shown, out, fps, dpi)
            if size <= limit:
                return Animation(out, len(shown), tuple(s.iteration for s in shown), dpi, size)
            if dpi > MIN_DPI:
                dpi = max(MIN_DPI, dpi * 0.75)
            elif len(shown) > 2:
                shown = [shown[i] for i in thin(len(shown), max(2, len(shown) // 2))]
            else:
                out.unlink(missing_ok=True)
                raise Error(f"{out}: even 2 frames at {MIN_DPI:g} dpi take {size} bytes, over max_bytes "
                            f"{limit:g}: raise the size limit (max_bytes; --max-kb on the command line)")
    finally:
        frames.fig.clear()


def animate(
    source: Union[Grid, LoadedMap],
    start: int,
    goal: int,
    file: PathLike,
    algorithm: str = "aca",
    seed: int = 0,
    diagonal: str = DEFAULT_DIAGONAL_RULE,
    *,
    preset: str = "default",
    every: Optional[int] = None,
    max_frames: int = DEFAULT_MAX_FRAMES,
    max_bytes: float = DEFAULT_MAX_BYTES,
    fps: float = DEFAULT_FPS,
    dpi: float = DEFAULT_DPI,
    snapshot_max_bytes: float = DEFAULT_SNAPSHOT_MAX_BYTES,
    **params: ParamValue,
) -> Tuple[Animation, Result]:
    """Plan one run with snapshots and write it as an animation (``acoga animate``).

    The run is :func:`acoga.plan`'s, with ``params`` over ``preset`` and the same seed giving
    the same result: the snapshots are a recording, not a parameter. The file is then written
    by :func:`write_animation`. The file's name and the options are checked before the run.

    Parameters
    ----------
    source : Grid or LoadedMap
        The map (a loaded map with a resolution writes its lengths in metres).
    start : int
        The start cell's serial.
    goal : int
        The goal cell's serial.
    file : PathLike
        The file to write, ``.gif`` or ``.mp4`` (ffmpeg); its directory must exist.
    algorithm : str, optional
        One of :data:`acoga.ALGORITHMS`.
    seed : int, optional
        The run's seed, 0 to 2^64 - 1.
    diagonal : str, optional
        The diagonal rule, one of :data:`acoga.DIAGONAL_RULES`.
    preset : str, optional
        A preset of :data:`acoga.PRESETS` (:func:`acoga.presets` says what each sets).
    every : int, optional
        The snapshot interval, in history rows (1 or more). By default the smallest that gives
        at most ``max_frames`` frames over the run's iterations (and GA-ACA's generations),
        each phase's last row included.
    max_frames : int, optional
        At most this many frames (60 by default; more than the run's phases, and 2 or more).
    max_bytes : float, optional
        The file's size limit, in bytes (2 MB by default; see :func:`write_animation`).
    fps : float, optional
        Frames a second (5 by default).
    dpi : float, optional
        The resolution to draw at first, in dots per inch (80 by default).
    snapshot_max_bytes : float, optional
        The limit on the snapshots held in memory during the run, in bytes (256 MB by
        default, :data:`acoga.DEFAULT_SNAPSHOT_MAX_BYTES`; ``plan``'s).
    **params : int, float or str
        Planner parameters by name (``iterations=40``, ``ants=5``); see
        :func:`acoga.parameters`.

    Returns
    -------
    written : Animation
        What was written.
    run : Result
        The run, with its snapshots.

    Raises
    ------
    MissingFileError
        When the file's directory does not exist (a ``FileNotFoundError``).
    Error
        For a bad file name or option (as :func:`write_animation`), an ``every`` below 1, an
        unknown algorithm, rule, preset or parameter, a value out of its range, a start or goal
        off the map or blocked, an unreachable goal (nothing to animate), or snapshots whose
        estimate exceeds ``snapshot_max_bytes``.
    ArgumentTypeError
        When start, goal, seed, every or max_frames is not an integer (a ``TypeError``).
    """
    out = _check_file(file)  # before the run: a bad name should not cost one
    grid = source.grid if isinstance(source, LoadedMap) else source
    max_frames = as_int(max_frames, "max_frames")
    thin(1, max_frames)  # checks it
    for value, what in ((max_bytes, "max_bytes"), (fps, "fps"), (dpi, "dpi")):
        _positive(value, what)
    resolved = resolve_params(preset, **params)
    spec = planner(algorithm)
    if every is None:
        every = snapshot_stride(spec.rows(resolved), len(spec.phases), max_frames)
    elif as_int(every, "every") < 1:
        raise Error(f"every {every}: the snapshot interval must be 1 or more rows")
    result = plan(grid, start, goal, algorithm, seed, diagonal, preset=preset, snapshot_every=every,
                  snapshot_max_bytes=snapshot_max_bytes, **params)  # type: ignore[arg-type]
    written = write_animation(result, source, out, max_frames=max_frames, max_bytes=max_bytes, fps=fps, dpi=dpi)
    return written, result


def gif_frames(file: PathLike) -> int:
    """Frames in a GIF file, as Pillow reads them (for checks and tests)."""
    from PIL import Image

    with Image.open(os.fspath(file)) as im:
        return int(getattr(im, "n_frames", 1))

