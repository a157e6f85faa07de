"""Private helpers that several parts of the package share: argument checks, JSON's missing
numbers, docstring parts, TOML files and progress bars. Nothing here is public API."""

from __future__ import annotations

import difflib
import errno
import math
import operator
import os
import re
import reprlib
import stat
import textwrap
import tomllib
from pathlib import Path
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, TypeVar, Union

from .errors import ArgumentTypeError, Error, FileFormatError, MissingFileError

PathLike = Union[str, "os.PathLike[str]"]


def as_int(value: Any, what: str) -> int:
    """An integer argument (numpy integers too, never a float or a bool's cousin str)."""
    try:
        return operator.index(value)
    except TypeError:
        raise ArgumentTypeError(f"{what} must be an integer, got {type(value).__name__}") from None


def as_name(value: Any, what: str) -> str:
    """A name argument (an algorithm, a rule, a preset); whether it is known is the core's to
    say, with the names it knows."""
    if not isinstance(value, str):
        raise ArgumentTypeError(f"{what} must be a str, got {type(value).__name__}")
    return value


def unknown_name(what: str, name: str, known: Sequence[str]) -> str:
    """The message for a name that is none of ``known`` (a planner, a parameter, a preset, a
    subcommand): the closest known names first, as "did you mean", then all of them. The one
    wording of the Python API and the command line."""
    close = difflib.get_close_matches(name, list(known), n=3, cutoff=0.6)
    hint = f": did you mean {' or '.join(repr(c) for c in close)}?" if close else ""
    return f"unknown {what} {name!r}{hint} (known: {', '.join(known)})"


def retold(e: ValueError, message: str) -> Error:
    """An error told again with where it happened (a file's name in front): one of the
    package's keeps its class; any other ValueError, from a library reading a file, becomes a
    FileFormatError."""
    return (type(e) if isinstance(e, Error) else FileFormatError)(message)


def check_factor(factor: object) -> int:
    """A coarsening factor: a positive integer."""
    if isinstance(factor, bool):
        raise Error(f"coarsening factor must be a positive integer, got {factor!r}")
    try:
        f = operator.index(factor)  # type: ignore[arg-type]
    except TypeError:
        raise Error(f"coarsening factor must be a positive integer, got {factor!r}") from None
    if f < 1:
        raise Error(f"coarsening factor must be a positive integer, got {f}")
    return f


def finite_number(value: object, what: str) -> float:
    """A finite real argument; a bool, a string, NaN or infinity is an error naming ``what``."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise Error(f"{what} must be a number, got {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise Error(f"{what} must be finite, got {value!r}")
    return v


def finite_or_none(x: float) -> Optional[float]:
    """JSON has no NaN or infinity: they are written as null."""
    return x if math.isfinite(x) else None


def floats(values: Sequence[Optional[float]]) -> List[float]:
    """JSON writes NaN as null; read it back as NaN."""
    return [math.nan if v is None else float(v) for v in values]


_Documented = TypeVar("_Documented")
_PART = re.compile(r"^(\s*)\{(\w+)\}$")


def shared_doc(parts: Mapping[str, str]) -> Callable[[_Documented], _Documented]:
    """A decorator that puts shared docstring text in place: a docstring line that is only
    ``{name}`` becomes ``parts[name]``, indented as that line. For the parameters and returns
    that several functions describe alike, written once; Sphinx reads the filled docstring."""

    def fill(obj: _Documented) -> _Documented:
        lines = []
        for line in (obj.__doc__ or "").splitlines():
            m = _PART.match(line)
            if m is None:
                lines.append(line)
                continue
            if m.group(2) not in parts:
                raise KeyError(f"{getattr(obj, '__qualname__', obj)}: no docstring part {m.group(2)!r}")
            part = textwrap.dedent(parts[m.group(2)]).strip("\n")
            lines += [m.group(1) + text if text else text for text in part.splitlines()]
        obj.__doc__ = "\n".join(lines)
        return obj

    return fill


def path_kind(path: Path) -> str:
    """``"file"``, ``"dir"``, ``"other"`` (a device, a pipe ...) or ``"missing"``. A name the
    system refuses outright (longer than NAME_MAX, say: fuzzing found it) is an Error
    naming it, not an OSError from deep inside a loader; a NUL byte reads as missing."""
    try:
        mode = path.stat().st_mode
    except ValueError:  # an embedded NUL byte: no file can have that name
        return "missing"
    except OSError as e:
        if e.errno in (errno.ENOENT, errno.ENOTDIR):
            return "missing"
        raise Error(f"{path}: cannot open: {e.strerror or e}") from None
    return "file" if stat.S_ISREG(mode) else "dir" if stat.S_ISDIR(mode) else "other"


def require_file(path: Path, what: str) -> None:
    """A missing file is a MissingFileError, a folder an Error naming ``what`` was expected."""
    kind = path_kind(path)
    if kind == "missing":
        raise MissingFileError(f"no such file: {path}")
    if kind == "dir":
        raise Error(f"{path}: is a folder, not a {what}")


_SHOWN = reprlib.Repr()
_SHOWN.maxstring = _SHOWN.maxother = 80
_SHOWN.maxlevel = 2
_SHOWN.maxlist = _SHOWN.maxtuple = _SHOWN.maxdict = _SHOWN.maxset = 4


def shown(value: Any) -> str:
    """A value's repr for an error message, bounded: a yaml of aliases (a billion laughs) can
    hold a list whose full repr is gigabytes, which fuzzing found ``{value!r}`` spelling out."""
    return _SHOWN.repr(value)


def read_toml(path: PathLike) -> Dict[str, Any]:
    """A TOML file as a dict; a missing file or a syntax error is an error naming the file."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except FileNotFoundError:
        raise MissingFileError(f"no such file: {p}") from None
    try:
        # TOML is UTF-8 whatever the locale says.
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        line = data[: e.start].count(b"\n") + 1
        raise FileFormatError(f"{p}:{line}: not UTF-8 text ({e.reason} at byte {e.start})") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise FileFormatError(f"{p}: {e}") from None


class _NoBar:
    def update(self, n: int) -> None:
        pass

    def set_postfix_str(self, text: str, refresh: bool = True) -> None:
        pass

    def close(self) -> None:
        pass


def progress_bar(total: Optional[int], label: str, enabled: bool, unit: str = "run") -> Any:
    """A tqdm bar on stderr (or one that shows nothing) counting runs, or other units; with no
    total, a counter."""
    if not enabled:
        return _NoBar()
    from tqdm import tqdm

    # mininterval and delay keep short experiments quiet: the bar appears after a moment.
    return tqdm(total=total, desc=label, unit=unit, delay=1.0, mininterval=0.5, leave=False)


def lazy_submodules(package: str, path: Sequence[str]) -> Tuple[Callable[[str], Any], Callable[[], List[str]]]:
    """A package's module ``__getattr__`` and ``__dir__`` (PEP 562) that import a submodule the
    first time it is read as an attribute: ``import acoga; acoga.plots.plot_path`` works, and
    ``import acoga`` loads no matplotlib until a figure is asked for. The names are the package's
    own modules, found on disk, so none is listed by hand; private ones (``_core``,
    ``__main__``) are left out."""
    import importlib
    import pkgutil

    names = frozenset(m.name for m in pkgutil.iter_modules(path) if not m.name.startswith("_"))

    def __getattr__(name: str) -> Any:
        if name in names:
            return importlib.import_module(f"{package}.{name}")
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__() -> List[str]:
        import sys

        return sorted(set(vars(sys.modules[package])) | names)

    return __getattr__, __dir__
