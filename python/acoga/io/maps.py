"""Reading maps of every supported format into a :class:`Grid` with its :class:`MapInfo`.

``load_map`` picks the format from the file's first bytes (its name only breaks ties among
text formats):

====================  ==================================================================
format                recognised by
====================  ==================================================================
ROS map_server        a ``.yaml`` / ``.yml`` file (see :mod:`acoga.ros`)
PGM, PNG, PBM, PPM    the image's magic bytes (``P5``/``P2``, ``\\x89PNG`` ...); read as
                      map_server reads an image without a yaml, or with ``threshold``
numpy ``.npy``        ``\\x93NUMPY``; row 0 = the top row, non-zero = obstacle
Moving AI ``.map``    the ``.map`` name, or a first line ``type ...``
text matrix           rows of 0/1 separated by spaces or commas, row 0 the top
                      (the MATLAB ant-colony maps' ``G`` matrices)
====================  ==================================================================

Errors are :class:`acoga.MissingFileError` (a ``FileNotFoundError``) for a missing file and
:class:`acoga.FileFormatError` (an :class:`acoga.Error`, a ``ValueError``) starting with the file
name (and ``:line`` for text formats) for everything malformed. Sizes are checked against
``MAX_GRID_CELLS`` before anything that large is allocated.
"""

from __future__ import annotations

import math
import os
import re
from pathlib import Path
from typing import List, NamedTuple, Optional, Sequence, Tuple

import numpy as np

from .. import _core
from .configspace import coarsen, inflate
from .._internal import PathLike, require_file, retold
from ..errors import Error, FileFormatError
from ..grid import Grid
from .images import PNG_MAGIC, Raster, read_image
from .ros import MapServerParams, blocked_of, check_unknown, occupancy, read_yaml
from .world import MapInfo, factor_doc

NPY_MAGIC = b"\x93NUMPY"
YAML_SUFFIXES = (".yaml", ".yml")
FORMATS = ("ros", "image", "npy", "movingai", "text")
MAX_TEXT_BYTES = 1 << 28  # a text matrix of MAX_GRID_CELLS cells is about this large


class LoadedMap(NamedTuple):
    """A grid with its world metadata and, for image maps, map_server's occupancy values, as
    :func:`acoga.load_map` returns it (a named tuple: ``grid, info, occupancy = m``)."""

    #: The cells, free or blocked.
    grid: Grid
    #: Size, resolution, origin and source.
    info: MapInfo
    #: The (height, width) ``int8`` occupancy grid (row 0 the top row; -1 unknown, 0 to 100)
    #: before the unknown policy and the lethal threshold made it one bit per cell, or None
    #: for formats that have only free and blocked cells, and after inflating.
    occupancy: Optional[np.ndarray] = None

    def inflated(
        self, radius_m: Optional[float] = None, *, radius_cells: Optional[float] = None
    ) -> "LoadedMap":
        """The configuration space of a round robot (see :func:`acoga.inflate`).

        Parameters
        ----------
        radius_m : float, optional
            The robot's radius in metres, converted with the map's resolution.
        radius_cells : float, optional
            Or the radius in cells; give exactly one of the two.

        Returns
        -------
        LoadedMap
            The inflated grid with the same info, and no occupancy values.

        Raises
        ------
        Error
            When neither or both radii are given, or the radius is not a finite non-negative
            number.
        """
        if radius_m is not None and radius_cells is None:
            r = self.info.cells(radius_m)
        elif radius_cells is not None and radius_m is None:
            r = radius_cells
        else:
            raise Error("give the robot radius either in metres or in cells")
        return self._replace(grid=inflate(self.grid, r), occupancy=None)

    @factor_doc
    def coarsened(self, factor: int) -> "LoadedMap":
        """The map downsampled by an integer factor (see :func:`acoga.coarsen`).

        {factor}

        Returns
        -------
        LoadedMap
            The coarse grid, its info (:meth:`MapInfo.coarsened`: same origin, cells
            ``factor`` times larger) and no occupancy values.

        {factor_errors}
        """
        return LoadedMap(coarsen(self.grid, factor), self.info.coarsened(factor), None)


# dispatch -------------------------------------------------------------------------------------


def detect_format(path: PathLike) -> str:
    """The format of a map file, from its first bytes and its name.

    Parameters
    ----------
    path : PathLike
        The map file.

    Returns
    -------
    str
        ``"ros"`` (a map_server yaml), ``"image"``, ``"npy"``, ``"movingai"`` or ``"text"``.

    Raises
    ------
    MissingFileError
        When the file does not exist (a ``FileNotFoundError``).
    FileFormatError
        When the format is none of these, naming the file.
    Error
        When the path is a folder or cannot be opened.
    """
    p = Path(path)
    require_file(p, "map file")
    with open(p, "rb") as f:
        head = f.read(512)
    if head.startswith(PNG_MAGIC) or (head[:1] == b"P" and head[1:2] in b"123456" and len(head) > 2
                                      and head[2:3] in b" \t\r\n#"):
        return "image"
    if head.startswith(NPY_MAGIC):
        return "npy"
    suffix = p.suffix.lower()
    if suffix == ".map":
        return "movingai"
    if suffix in YAML_SUFFIXES:
        return "ros"
    text = head.lstrip(b"\xef\xbb\xbf").lstrip()
    if text.startswith(b"type ") or text.startswith(b"type\t"):
        return "movingai"
    # A text matrix may open with comment lines.
    while text.startswith(b"#") and b"\n" in text:
        text = text[text.index(b"\n") + 1 :].lstrip()
    if text[:1] in (b"0", b"1"):
        return "text"
    if b"image:" in head and b"resolution:" in head:
        return "ros"
    raise FileFormatError(
        f"{p}: unknown map format {suffix!r} (supported: ROS map_server .yaml, PGM / PNG images, "
        f"numpy .npy, Moving AI .map, text matrices of 0/1)"
    )


def load_map(
    path: PathLike,
    *,
    unknown: str = "obstacle",
    threshold: Optional[float] = None,
    negate: bool = False,
    resolution: Optional[float] = None,
    origin: Optional[Sequence[float]] = None,
    lethal: int = 100,
) -> LoadedMap:
    """Read a map file of any supported format, with its place in the world.

    The format comes from the file's first bytes (:func:`detect_format`): ROS map_server
    ``.yaml`` with its image (read as ROS 2 ``nav2_map_server`` reads it), PGM / PNG and other
    images, numpy ``.npy``, Moving AI ``.map``, text matrices of 0/1 (see :doc:`maps`).

    Parameters
    ----------
    path : PathLike
        The map file.
    unknown : str, optional
        ``"obstacle"`` or ``"free"``: what the cells map_server calls unknown become (ROS maps
        and images).
    threshold : float, optional
        For an image without a yaml, a probability in [0, 1]: a pixel is an obstacle exactly
        when its occupancy ``p = 1 - shade`` (``shade`` with ``negate``) exceeds it, with no
        unknowns. By default such an image is read as map_server's old ``map_server image.pgm
        RESOLUTION`` form reads it (trinary, thresholds 0.65 / 0.196).
    negate : bool, optional
        For an image without a yaml: dark is free.
    resolution : float, optional
        Metres per cell, for files that do not state it (every format but a ROS yaml);
        default 1.
    origin : sequence of float, optional
        ``(x, y)`` or ``(x, y, yaw)`` in metres and radians of the lower-left corner, for files
        that do not state it; default (0, 0, 0).
    lethal : int, optional
        The occupancy value (1 to 100) from which a cell is an obstacle; the default 100 is
        Nav2's.

    Returns
    -------
    LoadedMap
        The grid, its :class:`MapInfo` and, for image maps, the occupancy values.

    Raises
    ------
    MissingFileError
        When the file, or the image a yaml names, does not exist (a ``FileNotFoundError``).
    FileFormatError
        When the file is malformed, of an unknown format or larger than ``MAX_GRID_CELLS``
        (checked before the cells are allocated). The message starts with the file's name
        (and ``:line`` for text formats).
    Error
        The base of both, and when an option does not apply to the file (a ``resolution``
        for a yaml, a ``threshold`` for a non-image) or is out of range, naming the file.
    """
    p = Path(path)
    require_file(p, "map file")
    check_unknown(unknown)
    fmt = detect_format(p)
    if fmt == "ros":
        for name, value in (("resolution", resolution), ("origin", origin), ("threshold", threshold)):
            if value is not None:
                raise Error(f"{p}: {name} comes from the yaml; do not pass it as well")
        if negate:
            raise Error(f"{p}: negate comes from the yaml; do not pass it as well")
        params = read_yaml(p)
        assert params.image is not None
        try:
            raster = read_image(params.image)
        except ValueError as e:
            raise retold(e, f"{p}: image {e}") from None
        return _from_image(p, raster, params, unknown, lethal, None)
    if threshold is not None or negate:
        if fmt != "image":
            raise Error(f"{p}: threshold and negate apply only to images")
    res = 1.0 if resolution is None else resolution
    org = _origin(origin)
    if fmt == "image":
        params = MapServerParams(resolution=res, origin=org, negate=bool(negate))
        params.check(f"{p}: ")
        return _from_image(p, read_image(p), params, unknown, lethal, threshold)
    if fmt == "npy":
        try:
            grid = Grid.from_array(read_npy(p))
        except ValueError as e:
            raise retold(e, e.args[0] if str(e).startswith(str(p)) else f"{p}: {e}") from None
    elif fmt == "movingai":
        grid = Grid(_core.read_map(str(p)))
    else:
        grid = Grid.from_array(read_text_matrix(p))
    try:
        info = MapInfo(grid.width, grid.height, res, org, str(p), fmt)
    except ValueError as e:
        raise retold(e, f"{p}: {e}") from None
    return LoadedMap(grid, info)


def _origin(origin: Optional[Sequence[float]]) -> Tuple[float, float, float]:
    if origin is None:
        return (0.0, 0.0, 0.0)
    try:
        values = [float(v) for v in origin]
    except (TypeError, ValueError):
        raise Error(f"origin {origin!r} must be numbers (x, y) or (x, y, yaw)") from None
    if len(values) == 2:
        values.append(0.0)
    if len(values) != 3 or not all(math.isfinite(v) for v in values):
        raise Error(f"origin {tuple(origin)!r} must be finite (x, y) or (x, y, yaw)")
    return values[0], values[1], values[2]


def _from_image(
    source: Path,
    raster: Raster,
    params: MapServerParams,
    unknown: str,
    lethal: int,
    threshold: Optional[float],
) -> LoadedMap:
    if threshold is not None:
        t = float(threshold)
        if not (math.isfinite(t) and 0.0 <= t <= 1.0):
            raise Error(f"{source}: threshold {threshold!r} is not a probability between 0 and 1")
        # One cut, no unknowns: occupied_thresh = t, and everything else free.
        params = MapServerParams(resolution=params.resolution, origin=params.origin,
                                 negate=params.negate, occupied_thresh=t, free_thresh=t)
        occ = occupancy(raster, params)
        occ[occ < 0] = 0
    else:
        occ = occupancy(raster, params)
    grid = Grid.from_array(blocked_of(occ, unknown, lethal))
    fmt = "ros" if source.suffix.lower() in YAML_SUFFIXES else "image"
    info = MapInfo(grid.width, grid.height, params.resolution, params.origin, str(source), fmt,
                   int(np.count_nonzero(occ < 0)))
    return LoadedMap(grid, info, occ)


# numpy ----------------------------------------------------------------------------------------


def read_npy(path: Path) -> np.ndarray:
    """A 2-D boolean or numeric ``.npy`` array, its header checked before its data is read:
    the shape must fit ``MAX_GRID_CELLS`` and the file must hold all of it."""
    with open(path, "rb") as f:
        try:
            version = np.lib.format.read_magic(f)
            if version == (1, 0):
                shape, fortran, dtype = np.lib.format.read_array_header_1_0(f)
            elif version in ((2, 0), (3, 0)):
                shape, fortran, dtype = np.lib.format.read_array_header_2_0(f)
            else:
                raise FileFormatError(f"npy version {version} is not supported")
        except MemoryError:
            raise
        except Exception as e:
            # numpy's header reader lets out more than ValueError: for a header that does not
            # parse it retries through tokenize, whose TokenError escapes (fuzzing found it).
            what = "" if type(e) in (ValueError, FileFormatError) else f"{type(e).__name__}: "
            raise FileFormatError(f"{path}: bad npy header: {what}{e}") from None
        offset = f.tell()
    if len(shape) != 2:
        raise FileFormatError(f"{path}: a map needs a 2-D array, the file holds shape {shape}")
    if dtype.hasobject or dtype.kind not in "biuf" or dtype.fields is not None:
        raise FileFormatError(f"{path}: a map needs a boolean or numeric array, the file holds {dtype}")
    h, w = shape
    if h <= 0 or w <= 0:
        raise FileFormatError(f"{path}: array shape {shape} has no cells")
    if h * w > _core.MAX_GRID_CELLS:
        raise FileFormatError(
            f"{path}: array of {w} x {h} cells is larger than the limit of {_core.MAX_GRID_CELLS} cells"
        )
    need = h * w * dtype.itemsize
    have = os.path.getsize(path) - offset
    if have < need:
        raise FileFormatError(f"{path}: truncated npy: shape {shape} of {dtype} needs {need} bytes, the file has {have}")
    a = np.fromfile(path, dtype=dtype, count=h * w, offset=offset)
    return a.reshape(shape, order="F" if fortran else "C")


# text matrices --------------------------------------------------------------------------------


_TEXT_ROW = re.compile(rb"[01](?:[ \t,]+[01])*")
_TEXT_TOKEN = re.compile(rb"[^ \t,]+")


def read_text_matrix(path: Path) -> np.ndarray:
    """Rows of 0 (free) and 1 (obstacle), top row first, separated by spaces, tabs or commas.
    Blank lines and lines starting with ``#`` are skipped."""
    size = os.path.getsize(path)
    if size > MAX_TEXT_BYTES:
        raise FileFormatError(f"{path}: {size} bytes is too large for a text map")
    rows: List[bytes] = []
    width = -1
    cells = 0
    with open(path, "rb") as f:
        for line_no, raw in enumerate(f, start=1):
            line = raw.strip()
            if line_no == 1:
                line = line.lstrip(b"\xef\xbb\xbf")
            if not line or line.startswith(b"#"):
                continue
            # One regular-expression pass and one translate per row: no list of a token per
            # cell, which for a hostile 100-million-cell line would take gigabytes.
            if not _TEXT_ROW.fullmatch(line):
                for col, m in enumerate(_TEXT_TOKEN.finditer(line), start=1):
                    if m.group() not in (b"0", b"1"):
                        shown = m.group()[:20].decode("latin-1")
                        raise FileFormatError(f"{path}:{line_no}: value {shown!r} in column {col} is not 0 or 1")
            row = line.translate(None, b" \t,")
            if width < 0:
                width = len(row)
            elif len(row) != width:
                raise FileFormatError(
                    f"{path}:{line_no}: row has {len(row)} values, expected {width} (as the first row)"
                )
            cells += width
            if cells > _core.MAX_GRID_CELLS:
                raise FileFormatError(f"{path}:{line_no}: more than the limit of {_core.MAX_GRID_CELLS} cells")
            rows.append(row)
    if not rows:
        raise FileFormatError(f"{path}:1: no rows of 0/1 values")
    return np.frombuffer(b"".join(rows), dtype=np.uint8).reshape(len(rows), width) - np.uint8(ord("0"))
