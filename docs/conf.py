"""Sphinx configuration: the guide's pages (MyST Markdown) and the API reference (autodoc over
the installed package, numpy-style docstrings through napoleon).

Built in the test suite (tests/python/test_docs.py) with ``-W --keep-going``, and nitpicky: a
reference to an unknown name, an undocumented parameter type or a malformed docstring fails it.
"""

from __future__ import annotations

import sys

import acoga

# The API reference documents the indexes as the package exposes them, ``acoga.indexes`` (the
# module acoga.experiments.indexes). autodoc reads the ``#:`` comments of a module's constants
# from its source, found by the module's name: let that name find it.
sys.modules.setdefault("acoga.indexes", acoga.indexes)

project = "acoga"
author = "the acoga authors"
copyright = "the acoga authors, MIT licence"
release = acoga.__version__
version = release

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
]

source_suffix = {".md": "markdown"}
root_doc = "index"
# docs/figures/ holds the scripts that draw docs/images/; they are not pages.
exclude_patterns = ["_build", "figures"]

myst_enable_extensions = ["colon_fence"]
myst_heading_anchors = 3

# Every cross-reference must resolve: a name the reference does not document is an error.
nitpicky = True
# Types from outside the package, named in signatures and docstrings; the build is offline, so
# there is no intersphinx inventory for them.
_EXTERNAL = [
    "np.ndarray", "numpy.ndarray", "np.float64", "np.int64", "np.uint8", "np.int8",
    "npt.ArrayLike", "numpy.typing.ArrayLike", "numpy.typing.NDArray", "npt.NDArray", "ArrayLike",
    "os.PathLike", "pathlib.Path", "Path",
    "matplotlib.figure.Figure", "Figure", "matplotlib.axes.Axes", "matplotlib.patches.Patch",
    "collections.abc.Mapping", "collections.abc.Iterable", "collections.abc.Iterator",
    "collections.abc.Sequence",
    "typing.Any", "typing.Optional", "typing.Union", "typing.Tuple", "typing.List", "typing.Dict",
    "typing.Mapping", "typing.Sequence", "typing.Iterable", "typing.Iterator", "typing.Callable",
    "typing.NamedTuple", "array_like",
]
_BUILTIN = ["int", "float", "str", "bool", "bytes", "None", "list", "dict", "tuple", "object",
            "callable", "optional", "iterable", "sequence", "mapping"]
nitpick_ignore = [(role, name) for name in _EXTERNAL + _BUILTIN
                  for role in ("py:class", "py:obj", "py:data")]

autodoc_member_order = "bysource"
autodoc_typehints = "signature"
# Defaults as the source writes them (THESIS_CASES, not the install's absolute path).
autodoc_preserve_defaults = True
autodoc_default_options = {"members": True, "undoc-members": False}

napoleon_google_docstring = False
napoleon_numpy_docstring = True
napoleon_use_rtype = False
napoleon_preprocess_types = True

html_theme = "alabaster"
html_title = f"acoga {release}"


def _drop_type_docstring(app: object, what: str, name: str, obj: object, options: object,
                         lines: list[str]) -> None:
    """A constant (a tuple of names, the version string) has no docstring of its own, and
    autodoc would show its type's (``str``'s, ``tuple``'s) instead: drop that, so that the
    entry says only what api.md writes for it."""
    if what not in ("data", "attribute") or callable(obj):
        return
    own = type(obj).__doc__
    if isinstance(own, str) and own and " ".join("\n".join(lines).split()).startswith(" ".join(own.split()[:6])):
        lines.clear()


def setup(app: object) -> None:
    app.connect("autodoc-process-docstring", _drop_type_docstring)  # type: ignore[attr-defined]
