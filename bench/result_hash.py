#!/usr/bin/env python3
"""Hash-compares planner results between two builds: does a change leave every result as it was?

A record's key is what defines the run (map, scenario, start, goal, rule, algorithm, preset,
seed, every parameter); its hash covers what the run returned (status, path, length, c*, found
iteration, iterations, GA generations, ant steps, the whole history). Dates, hosts, timings,
memory and file paths are left out, so two builds on different machines compare equal when
their results are.

    # the fixed suite of cases below, run with one build, hashes written to a file
    python3 bench/result_hash.py record --bench build/cpp/bench/acoga-bench --out hashes.json
    # the same suite with another build, compared against it (exit 1 on any difference)
    python3 bench/result_hash.py compare bench/results/result_hash/result_hashes.json --bench build/cpp/bench/acoga-bench
    # a new planner or case: the file gains its keys, every key it has must keep its hash
    python3 bench/result_hash.py extend bench/results/result_hash/result_hashes.json --bench build/cpp/bench/acoga-bench
    # or any acoga-bench records, as they are (JSON Lines, .gz too)
    python3 bench/result_hash.py hash runs.jsonl > hashes.json

The suite covers the thesis's cases under two rules and both presets, the three pheromone
models, both reinforcement choices and dead-end policies, and Moving AI scenarios from 32 x 32
to 256 x 256, for all four planners; it takes about a minute on two cores.
"""
from __future__ import annotations

import argparse
import gzip
import hashlib
import json
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Iterable, Iterator, Optional, Set

REPO = Path(__file__).resolve().parent.parent
MAPS = REPO / "maps"
MOVINGAI = MAPS / "benchmarks" / "movingai"

RESULT_FIELDS = ("status", "path", "length", "optimal_length", "found_iteration", "iterations",
                 "ga_generations", "ant_steps")
# The history columns hashed after them, from the record's "history" object (records written
# before it was nested hold them as history_best, ...: those hash the same).
HISTORY_COLUMNS = ("best", "mean", "arrived")
KEY_FIELDS = ("map", "scen", "scenario_index", "start", "goal", "diagonal", "algorithm", "preset", "seed")

THESIS_CASES = [("map01", 1, 100), ("map02", 1, 100), ("map03", 1, 100), ("map04", 1, 100),
                ("map05", 6, 96), ("map05", 41, 70)]
SETTINGS = [("default", []), ("thesis", []), ("default", ["pheromone=as"]), ("default", ["pheromone=mmas"]),
            ("default", ["reinforce=best_so_far", "dead_end=drop"]), ("thesis", ["beta=2", "shortcut=on"])]


def suite() -> Iterator[list[str]]:
    """acoga-bench argument lists (without the binary and the output options)."""
    for name, start, goal in THESIS_CASES:
        for rule in ("always", "only_when_no_obstacle"):
            for preset, params in SETTINGS:
                yield (["--map", str(MAPS / f"{name}.map"), "--start", str(start), "--goal", str(goal),
                        "--diagonal", rule, "--preset", preset, "--algorithm", "all", "--runs", "10"]
                       + [a for p in params for a in ("--param", p)])
    scen = [("arena.map", "arena.map.scen", "0::4", "60"), ("den201d.map", "den201d.map.scen", "0::8", "40"),
            ("random-32-32-10.map", "random-32-32-10-random-1.scen", None, "40"),
            ("Berlin_0_256.map", "Berlin_0_256.map.scen", "10,50", "8"),
            ("64room_005.map", "64room_005.map.scen", "20,60", "2")]
    for map_name, scen_name, buckets, iterations in scen:
        select = ["--bucket", buckets, "--per-bucket", "1"] if buckets else ["--scenarios", "0:400:40"]
        for preset in ("default", "thesis"):
            yield (["--map", str(MOVINGAI / map_name), "--scen", str(MOVINGAI / scen_name), *select,
                    "--preset", preset, "--algorithm", "all", "--runs", "3", "--param", f"iterations={iterations}"])


def read_records(paths: Iterable[Path]) -> Iterator[dict]:
    for path in paths:
        opener = gzip.open if path.suffix == ".gz" else open
        with opener(path, "rt") as f:
            for n, line in enumerate(f, 1):
                if line.strip():
                    try:
                        yield json.loads(line)
                    except json.JSONDecodeError as e:
                        raise SystemExit(f"{path}:{n}: not a JSON record ({e})") from None


def key_of(rec: dict, params: Optional[Set[str]] = None) -> str:
    """What defines the run, as text; ``params`` limits the parameters named (to those a baseline
    knows: a parameter added since keeps its old behaviour at its default)."""
    parts = [f"{k}={Path(rec[k]).name if k in ('map', 'scen') and rec.get(k) else rec.get(k)}" for k in KEY_FIELDS]
    parts += [f"{k}={rec[k]}" for k in sorted(rec) if k.startswith("param_") and (params is None or k in params)]
    return " ".join(parts)


def params_of(keys: Iterable[str]) -> Set[str]:
    return {part.split("=")[0] for key in keys for part in key.split() if part.startswith("param_")}


def hash_of(rec: dict) -> str:
    history = rec.get("history") or {c: rec[f"history_{c}"] for c in HISTORY_COLUMNS if f"history_{c}" in rec}
    missing = [f for f in RESULT_FIELDS if f not in rec] + [f"history.{c}" for c in HISTORY_COLUMNS if c not in history]
    if missing:
        raise SystemExit(f"a record lacks {', '.join(missing)}: run acoga-bench with --history --path")
    blob = json.dumps([rec[f] for f in RESULT_FIELDS] + [history[c] for c in HISTORY_COLUMNS], separators=(",", ":"))
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


def hashes(records: Iterable[dict], params: Optional[Set[str]] = None) -> dict[str, str]:
    out: dict[str, str] = {}
    for rec in records:
        key = key_of(rec, params)
        if key in out:
            raise SystemExit(f"two records share the key {key!r}")
        out[key] = hash_of(rec)
    return dict(sorted(out.items()))


def run_suite(bench: Path, params: Optional[Set[str]] = None) -> dict[str, str]:
    if not bench.is_file():
        raise SystemExit(f"no acoga-bench at {bench} (build it: cmake -S . -B build/cpp && cmake --build build/cpp)")
    commands = list(suite())
    with tempfile.TemporaryDirectory() as tmp:
        files = []
        for i, args in enumerate(commands):
            out = Path(tmp) / f"{i}.jsonl"
            cmd = [str(bench), *args, "--history", "--path", "--no-progress", "--output", str(out)]
            done = subprocess.run(cmd, stderr=subprocess.PIPE, text=True)
            if done.returncode != 0:
                raise SystemExit(f"acoga-bench failed ({done.returncode}): {' '.join(cmd)}\n{done.stderr}")
            files.append(out)
            if sys.stderr.isatty():
                print(f"\r{i + 1}/{len(commands)} acoga-bench commands", end="", file=sys.stderr, flush=True)
        return hashes(read_records(files), params)


def compare(expected: dict[str, str], actual: dict[str, str]) -> int:
    only_expected = sorted(set(expected) - set(actual))
    only_actual = sorted(set(actual) - set(expected))
    changed = sorted(k for k in set(expected) & set(actual) if expected[k] != actual[k])
    for title, keys in (("missing", only_expected), ("new", only_actual), ("changed", changed)):
        for k in keys[:20]:
            print(f"{title}: {k}")
        if len(keys) > 20:
            print(f"{title}: ... {len(keys) - 20} more")
    same = len(expected) - len(only_expected) - len(changed)
    print(f"{same} of {len(expected)} results equal; {len(changed)} changed, {len(only_expected)} missing, "
          f"{len(only_actual)} new")
    return 0 if not (only_expected or only_actual or changed) else 1


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    rec = sub.add_parser("record", help="run the suite and write its hashes")
    rec.add_argument("--bench", type=Path, default=REPO / "build/cpp/bench/acoga-bench")
    rec.add_argument("--out", type=Path, required=True)
    cmp_ = sub.add_parser("compare", help="run the suite (or read records) and compare with a hash file")
    cmp_.add_argument("expected", type=Path)
    cmp_.add_argument("--bench", type=Path, default=REPO / "build/cpp/bench/acoga-bench")
    cmp_.add_argument("--records", type=Path, nargs="*", help="compare these records instead of running the suite")
    ext = sub.add_parser("extend", help="run the suite and add its new keys to a hash file whose every key is unchanged")
    ext.add_argument("file", type=Path)
    ext.add_argument("--bench", type=Path, default=REPO / "build/cpp/bench/acoga-bench")
    hsh = sub.add_parser("hash", help="hash acoga-bench records (run with --history --path)")
    hsh.add_argument("records", type=Path, nargs="+")
    a = ap.parse_args(argv)
    if a.command == "record":
        h = run_suite(a.bench)
        a.out.write_text(json.dumps(h, indent=0) + "\n")
        print(f"{len(h)} results hashed into {a.out}")
        return 0
    if a.command == "compare":
        expected = json.loads(a.expected.read_text())
        known = params_of(expected)
        actual = hashes(read_records(a.records), known) if a.records else run_suite(a.bench, known)
        return compare(expected, actual)
    if a.command == "extend":
        # Keys keep naming the parameters the file knows, so that its keys stay what they were.
        expected = json.loads(a.file.read_text())
        actual = run_suite(a.bench, params_of(expected))
        moved = [k for k in expected if actual.get(k) != expected[k]]
        if moved:
            compare(expected, actual)
            print(f"{len(moved)} of the file's results moved or went missing: nothing written")
            return 1
        a.file.write_text(json.dumps(actual, indent=0) + "\n")
        print(f"{len(expected)} results unchanged, {len(actual) - len(expected)} added to {a.file}")
        return 0
    json.dump(hashes(read_records(a.records)), sys.stdout, indent=0)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
