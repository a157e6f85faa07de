#!/usr/bin/env python3
"""Writes the Python side of a run's record from its one declaration in C++
(cpp/include/acoga/record.hpp, as ``acoga._core.record_fields()`` hands it over): the
``RunResult`` properties of python/acoga/_core.pyi and the ``Result`` properties of
python/acoga/planning.py, each between its BEGIN and END lines. Committed code rather than
properties made at import, so that mypy and Sphinx read them as they read any other.

    python3 tools/gen_record.py          # rewrite both blocks (after a field changes in C++)
    python3 tools/gen_record.py --check  # exit 1 when a committed block is not the table's

tests/python/test_record_schema.py fails when they differ. Run it with the interpreter that has
the built package installed.
"""
from __future__ import annotations

import argparse
import sys
import textwrap
from pathlib import Path
from typing import Callable, Dict, List, Sequence

REPO = Path(__file__).resolve().parent.parent
BEGIN = "    # BEGIN record fields: tools/gen_record.py writes these lines from _core.record_fields()\n"
END = "    # END record fields\n"
Field = Dict[str, str]


def stub_block(fields: Sequence[Field]) -> str:
    """The stub's read-only properties, one a field."""
    return "".join(f"    @property\n    def {f['name']}(self) -> {f['type']}: ...\n" for f in fields)


def _docstring(doc: str) -> str:
    if doc.endswith('"'):
        raise ValueError(f"a field's doc may not end with a quote (it closes the docstring): {doc!r}")
    lines = textwrap.wrap('"""' + doc + '"""', width=100 - 8)
    return "".join(f"        {line}\n" for line in lines)


# Fields whose Result property wraps the compiled run's value in a class of planning.py (a
# subclass of the field's type, equal to the value).
WRAPPED = {"status": "Status"}


def result_block(fields: Sequence[Field]) -> str:
    """Result's properties, one a field: the compiled run's value, the table's doc."""
    def getter(f: Field) -> str:
        wrap = WRAPPED.get(f["name"])
        return f"{wrap}(self._core.{f['name']})" if wrap else f"self._core.{f['name']}"
    return "".join(f"    @property\n    def {f['name']}(self) -> {WRAPPED.get(f['name'], f['type'])}:\n"
                   f"{_docstring(f['doc'])}        return {getter(f)}\n\n" for f in fields)


TARGETS: Dict[Path, Callable[[Sequence[Field]], str]] = {
    REPO / "python" / "acoga" / "_core.pyi": stub_block,
    REPO / "python" / "acoga" / "planning.py": result_block,
}


def block_of(text: str, path: Path) -> str:
    """The lines between BEGIN and END."""
    if text.count(BEGIN) != 1 or text.count(END) != 1:
        raise SystemExit(f"{path}: needs one line each of {BEGIN.strip()!r} and {END.strip()!r}")
    return text[text.index(BEGIN) + len(BEGIN):text.index(END)]


def with_block(text: str, path: Path, block: str) -> str:
    old = block_of(text, path)
    head = text.index(BEGIN) + len(BEGIN)
    return text[:head] + block + text[head + len(old):]


def stale(fields: Sequence[Field]) -> List[Path]:
    """The targets whose committed block is not what the table gives."""
    return [p for p, render in TARGETS.items() if block_of(p.read_text(), p) != render(fields)]


def main(argv: List[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true", help="only say whether the blocks are the table's")
    a = ap.parse_args(argv)
    from acoga import _core

    fields = list(_core.record_fields())
    if a.check:
        bad = stale(fields)
        for p in bad:
            print(f"{p.relative_to(REPO)}: its record fields are not _core's; run tools/gen_record.py")
        return 1 if bad else 0
    for p, render in TARGETS.items():
        p.write_text(with_block(p.read_text(), p, render(fields)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
