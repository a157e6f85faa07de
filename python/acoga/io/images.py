"""Map images: PGM read here (it is simple, and map_server maps are mostly PGM), PNG and the other
netpbm kinds through Pillow.

A reader returns a :class:`Raster`: the samples as an (H, W, C) integer array, row 0 the top
row as in the file, with C = 1 (grey), 2 (grey + alpha), 3 (RGB) or 4 (RGBA), and the largest
sample value. Every size is checked against ``MAX_GRID_CELLS`` before pixels are allocated,
and a file with fewer pixel bytes than its header promises is refused as truncated.
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple, Tuple

import numpy as np

from .. import _core
from ..errors import Error, FileFormatError

if TYPE_CHECKING:
    from PIL.Image import Image as PILImage

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
_PNM_WHITESPACE = b" \t\n\r\v\f"
_HASH = ord("#")


class Raster(NamedTuple):
    samples: np.ndarray  # (H, W, C) uint8 or uint16, row 0 = top
    maxval: int  # the value of a white sample (255 for 8 bits)
    has_alpha: bool

    @property
    def height(self) -> int:
        return int(self.samples.shape[0])

    @property
    def width(self) -> int:
        return int(self.samples.shape[1])


class _OurError(FileFormatError):
    """A message of ours, naming the file: read_with_pillow passes it on as it is, while it
    wraps every other error from inside Pillow."""


def check_image_size(path: Path, width: int, height: int) -> None:
    """Refuse an image whose pixels could not become a grid, before reading them."""
    if width <= 0 or height <= 0:
        raise _OurError(f"{path}: image size must be positive, got {width} x {height}")
    if width * height > _core.MAX_GRID_CELLS:
        raise _OurError(
            f"{path}: image of {width} x {height} pixels is larger than the limit of "
            f"{_core.MAX_GRID_CELLS} cells"
        )


# PGM ------------------------------------------------------------------------------------------


def _pnm_header(data: bytes, path: Path) -> Tuple[bytes, int, int, int, int]:
    """Magic, width, height, maxval and the offset of the raster. Comments (``#`` to the end
    of the line) may stand between header fields, as netpbm allows."""
    magic = data[:2]
    pos = 2
    fields: list[int] = []
    while len(fields) < 3:
        while pos < len(data):  # white space and comments
            if data[pos] == _HASH:
                end = data.find(b"\n", pos)
                pos = len(data) if end < 0 else end + 1
            elif data[pos] in _PNM_WHITESPACE:
                pos += 1
            else:
                break
        start = pos
        while pos < len(data) and data[pos] not in _PNM_WHITESPACE and data[pos] != _HASH:
            pos += 1
        token = data[start:pos]
        name = ("width", "height", "maxval")[len(fields)]
        if not token:
            raise FileFormatError(f"{path}: truncated PGM header (no {name})")
        if not token.isdigit() or len(token) > 9:
            raise FileFormatError(
                f"{path}: PGM {name} {token[:20].decode('latin-1')!r} is not a positive whole number"
            )
        fields.append(int(token))
    width, height, maxval = fields
    if not 1 <= maxval <= 65535:
        raise FileFormatError(f"{path}: PGM maxval {maxval} is outside 1..65535")
    # Exactly one white-space byte ends the header of a binary PGM; the raster follows.
    if pos >= len(data) or data[pos] not in _PNM_WHITESPACE:
        raise FileFormatError(f"{path}: truncated PGM header (no white space after maxval)")
    return magic, width, height, maxval, pos + 1


def read_pgm(path: Path) -> Raster:
    """A binary (P5) or plain-text (P2) PGM image, 8 or 16 bits (16 bits are big-endian)."""
    data = path.read_bytes()
    magic, width, height, maxval, offset = _pnm_header(data, path)
    check_image_size(path, width, height)
    dtype = np.dtype(np.uint8) if maxval < 256 else np.dtype(">u2")
    count = width * height
    if magic == b"P5":
        need = count * dtype.itemsize
        have = len(data) - offset
        if have < need:
            raise FileFormatError(
                f"{path}: truncated image: {width} x {height} pixels need {need} bytes of pixel "
                f"data, the file has {have}"
            )
        # Bytes after the raster are ignored, as map_server's image loaders do.
        samples = np.frombuffer(data, dtype=dtype, count=count, offset=offset)
    elif magic == b"P2":
        tokens = data[offset:].split()[:count]
        if len(tokens) < count:
            raise FileFormatError(
                f"{path}: truncated image: {width} x {height} pixels, the file has {len(tokens)} values"
            )
        bad = next((t for t in tokens if not t.isdigit() or len(t) > 5), None)
        if bad is not None:
            shown = bad[:20].decode("latin-1")
            raise FileFormatError(f"{path}: plain PGM pixel value {shown!r} is not a whole number up to 65535")
        samples = np.array([int(t) for t in tokens], dtype=np.int64)
    else:
        raise FileFormatError(f"{path}: not a PGM image (magic {magic!r}, expected b'P5' or b'P2')")
    if int(samples.max()) > maxval:
        raise FileFormatError(f"{path}: PGM pixel value {int(samples.max())} exceeds maxval {maxval}")
    out = samples.astype(np.uint8 if maxval < 256 else np.uint16).reshape(height, width, 1)
    return Raster(out, maxval, False)


# Pillow -------------------------------------------------------------------------------------


def read_with_pillow(path: Path) -> Raster:
    """PNG (and the other netpbm kinds) through Pillow, converted to grey, grey + alpha, RGB
    or RGBA samples. A palette image becomes RGB (RGBA when it has a transparent entry)."""
    try:
        from PIL import Image
    except ImportError as e:  # pragma: no cover - Pillow is a dependency
        raise Error(f"{path}: reading this image needs Pillow ({e})") from None
    # A short file is an error, not a grey bottom half, as long as nobody has set Pillow's
    # global ImageFile.LOAD_TRUNCATED_IMAGES (we leave the caller's Pillow settings alone).
    _check_png_header(path)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            with Image.open(path) as im:
                # Image.open reads only the header: check the size before decoding.
                check_image_size(path, im.width, im.height)
                im.load()
                return _raster_of(im, path)
    except _OurError:
        raise
    except MemoryError:
        raise
    except Exception as e:
        # Pillow reports a truncated or corrupt file as OSError ("image file is truncated",
        # "broken data stream", ...), a bad header as SyntaxError or UnidentifiedImageError,
        # and its plugins let ValueError, TypeError, struct.error ... out of their parsers
        # (fuzzing found a netpbm header's "invalid literal for int()").
        raise FileFormatError(f"{path}: cannot read image: {type(e).__name__}: {e}") from None



def _check_png_header(path: Path) -> None:
    """The size in a PNG's IHDR checked against our limit, before Pillow (whose own bomb check
    has a larger limit and another message) sees the file."""
    with open(path, "rb") as f:
        head = f.read(24)
    if head.startswith(PNG_MAGIC) and len(head) == 24 and head[12:16] == b"IHDR":
        check_image_size(path, int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big"))


def _raster_of(im: "PILImage", path: Path) -> Raster:
    mode = im.mode
    if mode == "P" or mode == "PA":
        im = im.convert("RGBA" if (mode == "PA" or "transparency" in im.info) else "RGB")
    elif mode == "1":
        im = im.convert("L")
    elif mode in ("CMYK", "YCbCr", "LAB", "HSV"):
        im = im.convert("RGB")
    elif mode == "La":
        im = im.convert("LA")
    elif mode == "RGBa":
        im = im.convert("RGBA")
    mode = im.mode
    if mode in ("L", "LA", "RGB", "RGBA"):
        a = np.asarray(im, dtype=np.uint8)
        if a.ndim == 2:
            a = a[:, :, None]
        return Raster(np.ascontiguousarray(a), 255, mode in ("LA", "RGBA"))
    if mode.startswith("I;16") or mode == "I":
        # 16-bit grey (Pillow opens 16-bit PNGs as "I;16" or "I").
        a = np.asarray(im).astype(np.int64)
        if a.size and (a.min() < 0 or a.max() > 65535):
            raise _OurError(f"{path}: grey values outside 0..65535 in a {mode} image")
        return Raster(a.astype(np.uint16)[:, :, None], 65535, False)
    raise _OurError(f"{path}: image mode {mode!r} is not supported (grey, RGB, with or without alpha)")


def read_image(path: Path) -> Raster:
    """PGM by our reader, everything else Pillow knows by Pillow; the format comes from the
    file's first bytes, not its name."""
    with open(path, "rb") as f:
        head = f.read(2)
    if head in (b"P5", b"P2"):
        return read_pgm(path)
    return read_with_pillow(path)
