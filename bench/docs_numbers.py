#!/usr/bin/env python3
"""The numbers of the docs, from the committed results: every table between
``<!-- numbers:NAME [ARG] -->`` and ``<!-- /numbers -->`` in README.md, bench/*.md and docs/*.md
is generated here from bench/results/, so no number there is copied by hand.

    python3 bench/docs_numbers.py write     # rewrite every block from the results
    python3 bench/docs_numbers.py check     # exit 1, naming the blocks, when one disagrees
    python3 bench/docs_numbers.py list      # the generators and where each is used

A rerun protocol changes its results; ``write`` then carries them into the docs, and
tests/python/test_docs_numbers.py fails until it has. Needs the acoga package (map sizes).
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path
from typing import Callable, Dict, Iterator, List, Tuple

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the drivers package beside this file
from drivers import ablation, anytime, corridor, costs, dynamic, large_maps, param_study, quality, query_setup  # noqa: E402
from drivers.common import REPO, RESULTS  # noqa: E402

# A marker is a line of its own (the prose that names one does not start a block).
BLOCK = re.compile(r"^(<!-- numbers:(?P<name>[\w-]+)(?: (?P<arg>[^>]*?))? -->\n)(?P<body>.*?)^(<!-- /numbers -->)$",
                   re.S | re.M)
START = re.compile(r"^<!-- numbers:", re.M)


def _large_maps(table: Callable) -> Callable[[str], List[str]]:
    """A large-map table of the default settings' records, or of a named option's folder."""
    return lambda setting="": table(large_maps.runs_by_map(RESULTS / "large_maps" / setting))


# name -> (what it is, generator of the block's lines from the marker's argument)
GENERATORS: Dict[str, Tuple[str, Callable[..., List[str]]]] = {
    "large_maps_summary": ("large maps, per planner, maps of 256 x 256 and more [ARG: a setting's folder]",
                           _large_maps(large_maps.summary_table)),
    "large_maps_report": ("large maps, per map and planner [ARG: a setting's folder]", _large_maps(large_maps.report_table)),
    "large_maps_targets": ("large maps: issue 24's quality targets per planner [ARG: a setting's folder]",
                           _large_maps(large_maps.targets_table)),
    "large_maps_walks": ("large maps: the colonies' construction walks over c* and the share cut [ARG: a setting's folder]",
                         _large_maps(large_maps.walks_table)),
    "large_maps_buckets": ("large maps, buckets meeting the targets per planner", _large_maps(large_maps.buckets_table)),
    "large_maps_beside": ("large maps: a setting's folder (ARG) beside the default's records of the same runs",
                          lambda setting: large_maps.beside_table(large_maps.runs_by_map(RESULTS / "large_maps" / setting),
                                                                  large_maps.runs_by_map(RESULTS / "large_maps"), setting)),
    "dynamic": ("maps that change: per family and replanner, against D* Lite and repeated A*",
                lambda: dynamic.table_rows(dynamic.records())),
    "dynamic_reuse": ("maps that change: per reuse, the planners' drives against D* Lite, the cold plan and A*",
                      lambda: dynamic.reuse_rows(dynamic.records())),
    "dynamic_maps": ("maps that change: per map, the planners' drives with reuse path against D* Lite, the cold plan and A*",
                     lambda: dynamic.map_rows(dynamic.records())),
    "dynamic_exact": ("maps that change: D* Lite's replans against repeated A*'s, expansions and CPU",
                      lambda: dynamic.exact_rows(dynamic.records())),
    "thesis": ("the thesis's cases: share at c* and median CPU ms, per planner", lambda: quality.thesis_table()),
    "thesis_shares": ("the thesis's cases: share at c* per planner", lambda: quality.thesis_shares_table()),
    "quality": ("quality by bucket, a table a map; ARG: the preset", lambda preset: quality.quality_tables(preset)),
    "steps": ("instructions per ant step", lambda: costs.steps_table()),
    "iteration_cost": ("an iteration against a run's setup on open maps", lambda: costs.iteration_cost_table()),
    "scaling": ("one case a map, every planner and A*", lambda: costs.scaling_table()),
    "threads": ("1 thread against 2", lambda: costs.threads_table()),
    "python": ("acoga.plan against acoga-bench", lambda: costs.python_table()),
    "anytime": ("the anytime view's medians per planner; ARG: the map family", lambda family: anytime.summary_table(family)),
    "query_setup": ("a query's setup on the 1,024² maps: adjacent cells", lambda: query_setup.table()),
    "corridor": ("the corridor phase on the 1,024² city maps; ARG: the seeds' folder (seeds0-1, seeds3-5)",
                 lambda name: corridor.table(name)),
    "corridor_build": ("the corridor's abstraction: first query's CPU and peak memory", lambda: corridor.build_table()),
    "ablation": ("what does the work on large maps, every planner; ARG: the first of the two seeds (3)",
                 lambda seed: ablation.table(int(seed))),
    "study": ("the parameter study's final tables; ARG: tuning or held_out [and a setting's folder]",
              lambda *arg: param_study.final_table(RESULTS / "study" / (arg[1] if len(arg) > 1 else ""), arg[0])),
}


def doc_files() -> List[Path]:
    return [REPO / "README.md", *sorted((REPO / "bench").glob("*.md")), *sorted((REPO / "docs").glob("*.md"))]


def blocks(text: str, where: str) -> Iterator[re.Match]:
    found = list(BLOCK.finditer(text))
    if len(found) != len(START.findall(text)):
        raise SystemExit(f"{where}: a '<!-- numbers:' marker without its '<!-- /numbers -->'")
    for m in found:
        if m["name"] not in GENERATORS:
            raise SystemExit(f"{where}: unknown numbers block {m['name']!r} (known: {', '.join(GENERATORS)})")
        yield m


def generated(m: re.Match) -> str:
    args = m["arg"].split() if m["arg"] else []
    return "\n".join(GENERATORS[m["name"]][1](*args)) + "\n"


def render(text: str, where: str) -> Tuple[str, List[str]]:
    """The text with every block generated anew, and the blocks that changed."""
    out, changed, last = [], [], 0
    for m in blocks(text, where):
        body = generated(m)
        if body != m["body"]:
            changed.append(f"{where}: numbers:{m['name']}" + (f" {m['arg']}" if m["arg"] else ""))
        out += [text[last:m.start("body")], body]
        last = m.end("body")
    return "".join(out) + text[last:], changed


def main(argv: List[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("command", choices=("write", "check", "list"))
    command = ap.parse_args(argv).command
    if command == "list":
        names = {p: {m["name"] for m in blocks(p.read_text(), str(p))} for p in doc_files()}
        for name, (what, _) in GENERATORS.items():
            used = [f"{p.relative_to(REPO)}" for p in doc_files() if name in names[p]]
            print(f"{name}: {what}; in {', '.join(used) or 'no doc'}")
        return 0
    stale = []
    for path in doc_files():
        text = path.read_text()
        new, changed = render(text, str(path.relative_to(REPO)))
        stale += changed
        if command == "write" and new != text:
            path.write_text(new)
    for s in stale:
        print(("rewrote " if command == "write" else "differs from the results: ") + s)
    if command == "check" and stale:
        print("run: python3 bench/docs_numbers.py write", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
