"""Run records on disk, one JSON object a line (``experiment.run_record`` says what a record
holds); ``pandas.read_json(path, lines=True)`` reads the same files."""

from __future__ import annotations

import json
from typing import Any, Dict, Iterable, List, Mapping

from .._internal import PathLike
from ..errors import FileFormatError

def write_jsonl(records: Iterable[Mapping[str, Any]], path: PathLike) -> None:
    with open(path, "w") as f:
        for r in records:
            f.write(json.dumps(r, allow_nan=False) + "\n")


def read_jsonl(path: PathLike) -> List[Dict[str, Any]]:
    """Run records from a JSON Lines file; a malformed line is an error naming file and line."""
    out = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                out.append(json.loads(line))
            except json.JSONDecodeError as e:
                raise FileFormatError(f"{path}:{n}: not a JSON record ({e.msg})") from None
    return out
