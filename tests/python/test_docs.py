"""The documentation builds with warnings as errors, and its API reference documents every public
name: each name of ``acoga.__all__``, the public methods, properties and fields of its classes,
the functions of ``acoga.indexes`` and ``acoga.plots``, each with a description of its own.

The build is Sphinx on ``docs/`` (nitpicky: a reference to a name the reference does not
document is a warning, so an error here), over the installed package as every test uses it.
"""

from __future__ import annotations

import dataclasses
import inspect
import pickle
import re
import subprocess
import sys
from pathlib import Path
from typing import Any, Dict, Iterator, List

import pytest
from docutils import nodes
from sphinx import addnodes

import acoga
from acoga import plots
from conftest import HANG_SECONDS

REPO = Path(__file__).resolve().parents[2]
DOCS = REPO / "docs"


@pytest.fixture(scope="module")
def build(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("docs")
    proc = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html",
         "-d", str(out / "doctrees"), str(DOCS), str(out / "html")],
        capture_output=True, text=True, timeout=HANG_SECONDS, cwd=out,
    )
    assert proc.returncode == 0, f"sphinx-build -W failed:\n{proc.stderr}{proc.stdout}"
    return out


def _entries(build: Path) -> Dict[str, str]:
    """Every object the API page documents, by its full name, with the text of its own
    description (the descriptions of the members nested in it left out)."""
    with open(build / "doctrees" / "api.doctree", "rb") as f:
        doctree = pickle.load(f)
    entries: Dict[str, str] = {}
    for desc in doctree.findall(addnodes.desc):
        content = next(c for c in desc.children if isinstance(c, addnodes.desc_content))
        text = " ".join(c.astext() for c in content.children if not isinstance(c, addnodes.desc)).strip()
        for sig in desc.children:
            if isinstance(sig, addnodes.desc_signature):
                for name in sig["ids"]:
                    entries[name] = text
    return entries


def _members(cls: type) -> Iterator[str]:
    """A class's public names: its methods, properties and attributes, and its fields."""
    fields: List[str] = list(getattr(cls, "_fields", ()))
    if dataclasses.is_dataclass(cls):
        fields += [f.name for f in dataclasses.fields(cls)]
    names = [n for n in vars(cls) if not n.startswith("_")] + fields
    yield from dict.fromkeys(names)


def _public(module: Any) -> List[str]:
    names = getattr(module, "__all__", None)
    if names is None:
        names = [n for n, v in vars(module).items() if not n.startswith("_") and inspect.isfunction(v)
                 and v.__module__ == module.__name__]
    return list(names)


def test_docs_build_with_warnings_as_errors(build: Path) -> None:
    for page in ("index", "api", "parameters", "grid", "limits"):
        assert (build / "html" / f"{page}.html").is_file(), page


def test_the_built_pages_show_their_images(build: Path) -> None:
    # Sphinx copies a page's images into _images/ when their paths (relative to docs/) resolve:
    # every <img> of the built site must point at a file there.
    html = build / "html"
    shown: Dict[str, List[str]] = {}
    for page in html.glob("*.html"):
        for src in re.findall(r'<img\b[^>]*\bsrc="([^"]+)"', page.read_text(encoding="utf-8")):
            assert (html / src).is_file(), f"{page.name} shows {src}, which the build does not hold"
            shown.setdefault(page.name, []).append(Path(src).name)
    assert {"plan_turtlebot3.png", "experiment_turtlebot3_paths.png", "animate_aca.gif"} <= set(
        shown.get("pictures.html", [])), shown


def test_every_public_name_has_a_described_entry(build: Path) -> None:
    entries = _entries(build)
    missing: List[str] = []
    expected: List[str] = []
    for name in acoga.__all__:
        obj = getattr(acoga, name)
        if inspect.ismodule(obj):
            assert (build / "html" / "api.html").read_text().count(f'id="module-acoga.{name}"'), name
            assert inspect.getdoc(obj), f"acoga.{name} has no module docstring"
            expected += [f"acoga.{name}.{member}" for member in _public(obj)]
            continue
        expected.append(f"acoga.{name}")
        if not (inspect.isclass(obj) or callable(obj)):
            # A constant's docstring is its type's (tuple's, str's): its entry must say more.
            assert type(obj).__doc__.splitlines()[0] not in entries.get(f"acoga.{name}", ""), name
        if inspect.isclass(obj):
            expected += [f"acoga.{name}.{member}" for member in _members(obj)]
    assert _public(plots), "acoga.plots has no public functions to document"
    expected += [f"acoga.plots.{name}" for name in _public(plots)]
    for full in expected:
        if not entries.get(full):
            missing.append(full)
    assert not missing, f"no entry, or an empty one, in the API reference for: {', '.join(missing)}"


def test_no_description_is_misread_as_a_type(build: Path) -> None:
    # Types come from the annotations (autodoc_typehints = "signature"), so a "Type" field in
    # an entry is napoleon reading the first line of a property's or a field's description,
    # up to a colon, as its type ("Figure units per cell: ..."): words shown as a type.
    with open(build / "doctrees" / "api.doctree", "rb") as f:
        doctree = pickle.load(f)
    misread = [field.children[1].astext() for field in doctree.findall(nodes.field)
               if field.children[0].astext().strip().lower() == "type"]
    assert not misread, f"descriptions read as types (a colon in their first line?): {misread}"


def test_the_check_sees_what_it_should(build: Path) -> None:
    # The two checks above depend on reading the doctree right: a name known to be documented
    # has its own words, and its members' words are not counted as its own.
    entries = _entries(build)
    assert "A* (octile heuristic)" in entries["acoga.shortest_path"]
    assert "ArgumentTypeError" in entries["acoga.shortest_path"]  # its Raises section
    assert "2-D boolean or numeric array" in entries["acoga.Grid.from_array"]
    assert "2-D boolean or numeric array" not in entries["acoga.Grid"]
    assert entries["acoga.Result.algorithm"] and entries["acoga.LoadedMap.occupancy"]
    assert "acoga.no_such_name" not in entries
