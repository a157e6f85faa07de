"""An append-only JSON Lines file of run records that survives its writer being killed.

Only one process writes it (the campaign's client), under an exclusive lock. Each batch of
records goes out as whole lines in one write, then flush and fsync: a kill can only leave a
partial last line, never a partial line before a whole one. On opening, a last line without
its newline is such a remnant and is cut off (its runs were not finished, so they run again);
every whole line before it is a finished run and is kept.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, Callable, Dict, Generic, Hashable, Iterable, List, Mapping, Optional, TypeVar

from ..errors import Error, FileFormatError

try:
    import fcntl
except ImportError:  # pragma: no cover - not POSIX: no lock, one writer is then the user's care
    fcntl = None  # type: ignore[assignment]


K = TypeVar("K", bound=Hashable)


class RunLog(Generic[K]):
    """``runs.jsonl`` opened for resuming: ``records`` holds the finished runs read back;
    ``append`` adds more. ``key`` names a run; a key found twice is an error. ``keep`` says what
    of each finished record to hold in ``records`` (default: all of it)."""

    def __init__(self, path: Path, key: Callable[[Mapping[str, Any]], K],
                 keep: Optional[Callable[[Dict[str, Any]], Dict[str, Any]]] = None) -> None:
        self.path = Path(path)
        self._key = key
        self._keep = keep
        self._f = open(self.path, "a+b")
        try:
            if fcntl is not None:
                try:
                    fcntl.flock(self._f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
                except BlockingIOError:
                    raise Error(f"{self.path} is being written by another acoga process") from None
            self.dropped_tail = 0  # bytes of a partial last line cut off
            self.records = self._recover()
        except BaseException:
            self._f.close()
            raise
        self.keys = {self._key(r) for r in self.records}

    def _recover(self) -> List[Dict[str, Any]]:
        self._f.seek(0)
        data = self._f.read()
        end = data.rfind(b"\n") + 1
        if end < len(data):
            self._f.truncate(end)
            self._sync()
            self.dropped_tail = len(data) - end
        records: List[Dict[str, Any]] = []
        seen: Dict[K, int] = {}
        for n, line in enumerate(data[:end].splitlines(), 1):
            if not line.strip():
                continue
            try:
                r = json.loads(line)
                k = self._key(r)
            except (json.JSONDecodeError, UnicodeDecodeError) as e:
                raise FileFormatError(f"{self.path}:{n}: not a JSON record ({e})") from None
            except KeyError as e:
                raise FileFormatError(f"{self.path}:{n}: not a run record of a campaign (no {e})") from None
            except (TypeError, ValueError) as e:
                raise FileFormatError(f"{self.path}:{n}: not a run record of a campaign ({e})") from None
            if k in seen:
                raise FileFormatError(f"{self.path}:{n}: the run of line {seen[k]} again")
            seen[k] = n
            records.append(self._keep(r) if self._keep else r)
        return records

    def append(self, records: Iterable[Mapping[str, Any]]) -> List[Mapping[str, Any]]:
        """Write the records not already in the file; returns those written. A record whose key
        is already here (a task that Dask ran twice, say) is not written again."""
        new = []
        for r in records:
            k = self._key(r)
            if k not in self.keys:
                self.keys.add(k)
                new.append(r)
        if new:
            self._f.write("".join(json.dumps(r, allow_nan=False) + "\n" for r in new).encode())
            self._sync()
        return new

    def _sync(self) -> None:
        self._f.flush()
        os.fsync(self._f.fileno())

    def close(self) -> None:
        self._f.close()  # closing releases the lock

    def __enter__(self) -> "RunLog[K]":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
