"""The numbers of the docs are the committed results': every numbers block of README.md,
bench/*.md and docs/*.md equals what bench/docs_numbers.py generates from bench/results/, and a
block that disagrees (a rerun not written, a number edited by hand) is found."""

import importlib
import subprocess
import sys

import pytest

from conftest import REPO

sys.path.insert(0, str(REPO / "bench"))  # docs_numbers and its drivers package, as bench/run.py finds them
docs_numbers = importlib.import_module("docs_numbers")
large_maps = importlib.import_module("drivers.large_maps")
common = importlib.import_module("drivers.common")


def test_every_numbers_block_matches_the_committed_results():
    done = subprocess.run([sys.executable, str(REPO / "bench" / "docs_numbers.py"), "check"], cwd=REPO,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr


def test_the_docs_have_the_generated_tables():
    used = {m["name"] for p in docs_numbers.doc_files() for m in docs_numbers.blocks(p.read_text(), str(p))}
    assert used == set(docs_numbers.GENERATORS)


def test_a_number_edited_by_hand_is_found():
    text = (REPO / "bench" / "README.md").read_text()
    block = next(docs_numbers.blocks(text, "README"))
    body = block["body"]
    digit = next(i for i, ch in enumerate(body) if ch.isdigit() and i > body.index("\n"))  # in a row, not the header
    edited = text[:block.start("body") + digit] + str((int(body[digit]) + 1) % 10) + text[block.start("body") + digit + 1:]
    rendered, changed = docs_numbers.render(edited, "README")
    assert changed == [f"README: numbers:{block['name']}" + (f" {block['arg']}" if block["arg"] else "")]
    assert rendered == text


@pytest.mark.parametrize("text", ["<!-- numbers:steps -->\n| x |\n", "<!-- numbers:no_such_table -->\n<!-- /numbers -->\n"])
def test_a_broken_or_unknown_block_is_an_error(text):
    with pytest.raises(SystemExit, match="doc.md: "):
        docs_numbers.render(text, "doc.md")


def test_the_large_map_table_has_a_row_for_each_planner_in_the_records():
    recs = common.read_jsonl_gz(REPO / "bench" / "results" / "large_maps" / "Berlin_0_256.jsonl.gz")
    renamed = [dict(r, algorithm="made-up") for r in recs if r["algorithm"] == "aca"]  # a planner no list names
    astar = [r for r in recs if r["algorithm"] == "astar"]
    rows = large_maps.summary_table({"Berlin_0_256": recs + renamed})
    planners = [line.split("|")[1].strip() for line in rows[2:] if line.startswith("| ")]
    assert planners == [*dict.fromkeys(r["algorithm"] for r in recs if r["algorithm"] != "astar"), "made-up"]
    assert large_maps.summary_table({"Berlin_0_256": renamed + astar})[2].startswith("| made-up | ")
