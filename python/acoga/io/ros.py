"""ROS map_server maps: the ``.yaml`` description and the occupancy its image means.

The yaml (ROS 1 ``map_server`` and ROS 2 ``nav2_map_server`` read the same fields):

- ``image``: the image file, relative to the yaml's folder unless absolute (required);
- ``resolution``: metres per pixel (required);
- ``origin``: ``[x, y, yaw]`` of the lower-left pixel's lower-left corner (required);
- ``negate``: 0 / 1 (or false / true): swap white and black (required);
- ``occupied_thresh``, ``free_thresh``: occupancy probabilities (required);
- ``mode``: ``trinary`` (default), ``scale`` or ``raw``.

Other keys (``map_type`` ...) are ignored, as map_server ignores them. A pixel's *shade* is the
mean of its channels over the largest sample value (so 0..1, 1 = white); in trinary mode an
alpha channel is averaged in with the colours, as both map_servers do. Its occupancy
probability is ``p = 1 - shade`` (``p = shade`` with negate). Then, as nav2_map_server does:

- trinary: occupied (100) if ``p > occupied_thresh``, free (0) if ``p < free_thresh``,
  otherwise unknown (-1);
- scale: unknown if the pixel is not opaque; otherwise 100 / 0 as in trinary, and in between
  ``rint(100 * (p - free_thresh) / (occupied_thresh - free_thresh))``;
- raw: the value ``round(255 * shade)`` (negate does not apply) when it is within 0..100,
  otherwise unknown.

That is an occupancy grid with values -1 (unknown) and 0..100. A planning grid needs one bit
per cell: a cell is an obstacle when its value is at least ``lethal`` (default 100, the Nav2
static layer's ``lethal_cost_threshold``), and an unknown cell is an obstacle unless the caller
asks for ``unknown="free"`` (the static layer's ``track_unknown_space: false``).

A PGM or PNG without a yaml is read as map_server reads an image given on its command line
(``map_server map.pgm 0.1``, its old form): trinary, negate 0, occupied_thresh 0.65,
free_thresh 0.196, origin 0, and the resolution the caller gives (default 1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, Optional, Tuple

import numpy as np

from .._internal import path_kind, retold, shown
from ..errors import Error, FileFormatError, MissingFileError
from .images import Raster

MODES = ("trinary", "scale", "raw")
UNKNOWN_POLICIES = ("obstacle", "free")
MAX_YAML_BYTES = 1 << 20  # map yamls are a few hundred bytes; refuse to parse a huge file
# Flow collections nested deeper than this are refused before PyYAML sees them: a map_server
# yaml nests two deep (origin: [x, y, yaw]), and PyYAML's scanner slows with the depth
# (a few thousand "[" took 0.65 s, and ten times that under a fuzzer's instrumentation).
MAX_YAML_NESTING = 32

OCCUPIED, FREE, UNKNOWN = 100, 0, -1


@dataclass(frozen=True)
class MapServerParams:
    """The fields of a map_server yaml (defaults: the old command-line form's)."""

    image: Optional[Path] = None
    resolution: float = 1.0
    origin: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    negate: bool = False
    occupied_thresh: float = 0.65
    free_thresh: float = 0.196
    mode: str = "trinary"

    def check(self, where: str) -> None:
        """Refuse thresholds that no pixel could meet sensibly; ``where`` prefixes the message."""
        if self.mode not in MODES:
            raise Error(f"{where}mode {self.mode!r} is not one of {', '.join(MODES)}")
        for name in ("occupied_thresh", "free_thresh"):
            v = getattr(self, name)
            if not (math.isfinite(v) and 0.0 <= v <= 1.0):
                raise Error(f"{where}{name} {v!r} is not a probability between 0 and 1")
        if self.free_thresh > self.occupied_thresh or (
            self.mode == "scale" and self.free_thresh == self.occupied_thresh
        ):
            raise Error(
                f"{where}free_thresh {self.free_thresh} must be below occupied_thresh "
                f"{self.occupied_thresh}"
            )
        if not (math.isfinite(self.resolution) and self.resolution > 0):
            raise Error(f"{where}resolution {self.resolution!r} must be a positive number")


# the yaml -------------------------------------------------------------------------------------


def _yaml_lines(text: str, path: Path) -> Dict[str, int]:
    """Line (1-based) of each top-level key, refusing a key given twice (PyYAML keeps the last
    one silently, which would hide a typo'd edit)."""
    import yaml  # type: ignore[import-untyped]

    node = yaml.compose(text, Loader=yaml.SafeLoader)
    if node is None:
        raise FileFormatError(f"{path}:1: empty yaml (expected map_server fields: image, resolution, ...)")
    if not isinstance(node, yaml.MappingNode):
        raise FileFormatError(f"{path}:{node.start_mark.line + 1}: expected a mapping of map_server fields")
    lines: Dict[str, int] = {}
    for key, _value in node.value:
        if not isinstance(key, yaml.ScalarNode):  # "? [a, b] : 1": no field is named by a list
            raise FileFormatError(f"{path}:{key.start_mark.line + 1}: a field name must be plain text")
        k = str(key.value)
        if k in lines:
            raise FileFormatError(f"{path}:{key.start_mark.line + 1}: {shown(k)} given twice")
        lines[k] = key.start_mark.line + 1
    return lines


def _check_nesting(text: str, path: Path) -> None:
    """Refuses "[" / "{" nested past MAX_YAML_NESTING, counting brackets inside quotes too (a
    map_server yaml has none there), by one pass over the text."""
    depth = 0
    for i, ch in enumerate(text):
        if ch in "[{":
            depth += 1
            if depth > MAX_YAML_NESTING:
                line = text.count("\n", 0, i) + 1
                raise FileFormatError(f"{path}:{line}: yaml nested more than {MAX_YAML_NESTING} deep: "
                                 "not a map_server description")
        elif ch in "]}" and depth > 0:
            depth -= 1


def read_yaml(path: Path) -> MapServerParams:
    """Parse and check a map_server yaml. Errors are ``FileFormatError("file:line: ...")``; a
    missing image is a ``MissingFileError`` naming the yaml and the image."""
    import yaml

    size = path.stat().st_size
    if size > MAX_YAML_BYTES:
        raise FileFormatError(f"{path}: {size} bytes is too large for a map_server yaml")
    try:
        text = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError as e:
        raise FileFormatError(f"{path}: not UTF-8 text ({e.reason} at byte {e.start})") from None
    _check_nesting(text, path)
    try:
        lines = _yaml_lines(text, path)
        doc: Any = yaml.safe_load(text)
    except RecursionError:
        # PyYAML composes nested collections recursively: "[[[[..." a few thousand deep.
        raise FileFormatError(f"{path}: yaml nested too deeply for a map_server description") from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        line = f"{mark.line + 1}:" if mark is not None else ""
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise FileFormatError(f"{path}:{line} invalid yaml: {problem}") from None

    def where(key: str) -> str:
        return f"{path}:{lines.get(key, 1)}: "

    def need(key: str) -> Any:
        if key not in doc:
            raise FileFormatError(f"{path}: missing map_server field {key!r}")
        return doc[key]

    def number(key: str, value: Any) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise FileFormatError(f"{where(key)}{key} {shown(value)} is not a number")
        v = float(value)
        if not math.isfinite(v):
            raise FileFormatError(f"{where(key)}{key} {shown(value)} is not a finite number")
        return v

    image = need("image")
    if not isinstance(image, str) or not image.strip():
        raise FileFormatError(f"{where('image')}image {shown(image)} is not a file name")
    resolution = number("resolution", need("resolution"))
    if resolution <= 0:
        raise FileFormatError(f"{where('resolution')}resolution {resolution:g} must be positive (metres per pixel)")
    origin_value = need("origin")
    if not isinstance(origin_value, list) or len(origin_value) != 3:
        raise FileFormatError(f"{where('origin')}origin {shown(origin_value)} is not [x, y, yaw]")
    ox, oy, yaw = (number("origin", v) for v in origin_value)
    negate_value = need("negate")
    if negate_value not in (0, 1) or isinstance(negate_value, float):
        raise FileFormatError(f"{where('negate')}negate {shown(negate_value)} is not 0 or 1")
    mode = doc.get("mode", "trinary")
    if not isinstance(mode, str) or mode not in MODES:
        raise FileFormatError(f"{where('mode')}mode {shown(mode)} is not one of {', '.join(MODES)}")
    thresholds = {}
    for key in ("occupied_thresh", "free_thresh"):
        v = number(key, need(key))
        if not 0.0 <= v <= 1.0:
            raise FileFormatError(f"{where(key)}{key} {v!r} is not a probability between 0 and 1")
        thresholds[key] = v
    params = MapServerParams(
        image=_image_path(path, image, where("image")),
        resolution=resolution,
        origin=(ox, oy, yaw),
        negate=bool(negate_value),
        mode=mode,
        **thresholds,
    )
    try:  # what is left: free_thresh below occupied_thresh
        params.check(where("free_thresh"))
    except Error as e:
        raise FileFormatError(str(e)) from None
    return params


def _image_path(yaml_path: Path, image: str, where: str) -> Path:
    p = Path(image)
    if not p.is_absolute():
        p = yaml_path.parent / p
    try:
        kind = path_kind(p)
    except ValueError as e:
        raise retold(e, f"{where}image {e}") from None
    if kind != "file":
        raise MissingFileError(f"{where}image {shown(image)} not found (looked for {p})")
    return p


# pixels to occupancy --------------------------------------------------------------------------


def occupancy(raster: Raster, params: MapServerParams) -> np.ndarray:
    """The occupancy grid map_server would publish for this image: an (H, W) int8 array, row 0
    the top row, values -1 (unknown) and 0..100."""
    samples = raster.samples
    channels = samples.shape[2]
    colour = channels - 1 if raster.has_alpha else channels
    # Trinary mode averages alpha in with the colours (both map_servers keep that old quirk).
    averaged = channels if params.mode == "trinary" else colour
    total = samples[:, :, :averaged].sum(axis=2, dtype=np.int64)
    # The value depends only on the channel sum: compute it once per possible sum (a table of
    # at most 4 * 65535 + 1 entries) instead of once per pixel.
    sums = np.arange(averaged * raster.maxval + 1, dtype=np.float64)
    shade = sums / averaged / raster.maxval
    table = _occupancy_of_shade(shade, params)
    occ: np.ndarray = table[total]
    if params.mode == "scale" and raster.has_alpha:
        occ[samples[:, :, -1] != raster.maxval] = UNKNOWN
    return occ


def _occupancy_of_shade(shade: np.ndarray, params: MapServerParams) -> np.ndarray:
    out = np.full(shade.shape, UNKNOWN, dtype=np.int8)
    if params.mode == "raw":
        v = np.round(shade * 255.0)
        ok = (v >= 0) & (v <= 100)
        out[ok] = v[ok].astype(np.int8)
        return out
    p = shade if params.negate else 1.0 - shade
    occupied = params.occupied_thresh < p
    free = ~occupied & (p < params.free_thresh)
    out[occupied] = OCCUPIED
    out[free] = FREE
    if params.mode == "scale":
        between = ~occupied & ~free
        ratio = (p[between] - params.free_thresh) / (params.occupied_thresh - params.free_thresh)
        out[between] = np.rint(ratio * 100.0).astype(np.int8)
    return out


def blocked_of(occ: np.ndarray, unknown: str = "obstacle", lethal: int = OCCUPIED) -> np.ndarray:
    """One bit per cell from an occupancy grid: ``value >= lethal`` is an obstacle, and an
    unknown cell (-1) is an obstacle unless ``unknown == "free"``."""
    check_unknown(unknown)
    if isinstance(lethal, bool) or not isinstance(lethal, int) or not 1 <= lethal <= 100:
        raise Error(f"lethal occupancy {lethal!r} must be a whole number in 1..100")
    blocked: np.ndarray = np.asarray(occ >= lethal)
    if unknown == "obstacle":
        blocked |= occ < 0
    return blocked


def check_unknown(unknown: str) -> None:
    if unknown not in UNKNOWN_POLICIES:
        raise Error(f"unknown={unknown!r}: unknown cells are 'obstacle' or 'free'")
