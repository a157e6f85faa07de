"""The README's snippets run as written: a block between `<!-- snippet:NAME -->` and
`<!-- /snippet -->` holds a ```python fence, run from the repository's root, and a ```text
fence, the output it prints (seeded: the same every run)."""

import re
import subprocess
import sys

import pytest

from conftest import HANG_SECONDS, REPO

SNIPPET = re.compile(r"^<!-- snippet:(?P<name>[\w-]+) -->\n```python\n(?P<code>.*?)```\n\n```text\n(?P<out>.*?)```\n"
                     r"<!-- /snippet -->$", re.S | re.M)
README = (REPO / "README.md").read_text()


def test_the_readme_has_the_pandas_snippet():
    assert [m["name"] for m in SNIPPET.finditer(README)] == ["pandas"]
    assert README.count("<!-- snippet:") == 1  # none that the pattern misses


@pytest.mark.parametrize("m", list(SNIPPET.finditer(README)), ids=lambda m: m["name"])
def test_a_snippet_prints_what_the_readme_shows(m):
    out = subprocess.run([sys.executable, "-c", m["code"]], capture_output=True, text=True, cwd=REPO,
                         timeout=HANG_SECONDS)
    assert out.returncode == 0, out.stderr
    assert out.stdout == m["out"]
