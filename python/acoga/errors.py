"""The package's error classes: every error it raises for bad input is an :class:`Error`.

``Error`` is a ``ValueError``, so ``except ValueError`` keeps catching what it caught before
there was a class of the package's own. Where a built-in exception says more, a class derives
from both: a missing file is a :class:`MissingFileError` and a ``FileNotFoundError``, an
argument of the wrong type an :class:`ArgumentTypeError` and a ``TypeError``.

The C++ core raises the first three (``cpp/bindings/module.cpp`` makes them from its
``InvalidArgument``, ``ParseError`` and ``FileNotFound``); Python code raises the same classes.
"""

from __future__ import annotations

from ._core import Error, FileFormatError, MissingFileError


class ArgumentTypeError(Error, TypeError):
    """An argument of the wrong type: a float or a bool where a cell, a seed or a count is
    asked for, a map that is neither a Grid nor a LoadedMap. A ``TypeError`` too."""


Error.__doc__ = """The base of every error the package raises for bad input: a bad map or
    scenario file, a parameter unknown or out of its range, an unknown planner or rule, a start
    or goal off the map or on an obstacle. A ``ValueError``; the message names the problem."""
FileFormatError.__doc__ = """A malformed file: a map, a scenario file, a map_server yaml or
    its image, a TOML file. The message starts with the file's name, and ``:line`` for text."""
MissingFileError.__doc__ = """A file that does not exist (a map, the image a yaml names, a
    scenario file). A ``FileNotFoundError`` too."""

def _reduce(self: BaseException) -> tuple:
    return type(self), self.args


# The classes are the package's public names (acoga.Error, ...): tracebacks name them so, and
# a pickled error (a campaign's worker sends them back) finds its class there. They pickle as
# their class and arguments: without a __reduce__ of their own, tblib (which Dask installs
# into pickle) takes a class with two built-in bases for one whose __init__ it cannot call,
# and fails to rebuild MissingFileError.
for _cls in (Error, FileFormatError, MissingFileError, ArgumentTypeError):
    _cls.__module__ = "acoga"
    _cls.__reduce__ = _reduce  # type: ignore[method-assign,assignment]

__all__ = ["ArgumentTypeError", "Error", "FileFormatError", "MissingFileError"]
