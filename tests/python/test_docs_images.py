"""The pictures the front page and the docs pages show are in the repository where they point.

README.md is read on GitHub, where an image's relative path is taken from the repository's root
(the README's directory); a docs page is read both on GitHub and built by Sphinx, and both take
its images' paths from the page's own directory, ``docs/`` (so ``images/x.png``, never
``docs/images/x.png``). A moved, renamed or untracked image fails here; the Sphinx build
(tests/python/test_docs.py) checks the built pages' images as well.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path
from typing import List

import pytest

REPO = Path(__file__).resolve().parents[2]
README = REPO / "README.md"
PAGES = sorted((REPO / "docs").glob("*.md"))
IMAGE_SUFFIXES = (".png", ".gif", ".jpg", ".jpeg", ".svg", ".webp")

FENCE = re.compile(r"^(`{3,}|~{3,})\s*(\S*)\s*(.*)$")
INLINE_CODE = re.compile(r"(`+)(?:(?!\1).)+?\1", re.S)
MD_IMAGE = re.compile(r"!\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
MD_LINK = re.compile(r"(?<!!)\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HTML_IMG = re.compile(r"<img\b[^>]*\bsrc\s*=\s*[\"']([^\"']+)[\"']", re.I)


def shown_images(text: str) -> List[str]:
    """The targets of the images a Markdown (MyST) text shows, and of its links to image files:
    ``![alt](path)``, ``<img src=...>``, ``[text](x.png)`` and MyST ``{image}`` / ``{figure}``
    directives, in order; code blocks and inline code (commands that write images) left out."""
    prose: List[str] = []
    found: List[str] = []
    fence = ""
    for line in text.splitlines():
        m = FENCE.match(line.strip())
        if fence:
            if m and line.strip().startswith(fence) and not m.group(2):
                fence = ""
            continue
        if m:
            fence = m.group(1)
            if m.group(2) in ("{image}", "{figure}") and m.group(3):
                found.append(m.group(3))
            continue
        prose.append(line)
    body = INLINE_CODE.sub("", "\n".join(prose))
    found += MD_IMAGE.findall(body) + HTML_IMG.findall(body)
    found += [t for t in MD_LINK.findall(body) if t.split("#")[0].lower().endswith(IMAGE_SUFFIXES)]
    return found


def problems(page: Path, root: Path) -> List[str]:
    """What is wrong with the images a page shows: a target that is not a relative path to a
    file inside ``root`` (URLs are not this repository's to check)."""
    bad = []
    for target in shown_images(page.read_text(encoding="utf-8")):
        if re.match(r"^[a-z][a-z0-9+.-]*://", target, re.I):
            continue
        where = f"{page.relative_to(root)}: {target}"
        if target.startswith("/"):
            bad.append(f"{where} is absolute (GitHub and Sphinx both need a path relative to the page)")
            continue
        path = (page.parent / target.split("#")[0]).resolve()
        if root.resolve() not in path.parents:
            bad.append(f"{where} points outside the repository")
        elif not path.is_file():
            bad.append(f"{where} does not exist (relative to {page.parent.relative_to(root) or '.'}/)")
    return bad


def test_the_readme_shows_the_gif_and_the_metres_figure() -> None:
    shown = shown_images(README.read_text(encoding="utf-8"))
    assert "docs/images/animate_aca.gif" in shown, shown
    assert "docs/images/plan_turtlebot3.png" in shown, shown
    # "One small GIF": the front page stays light to load.
    assert sum(t.lower().endswith(".gif") for t in shown) == 1, shown
    assert (REPO / "docs/images/animate_aca.gif").stat().st_size < 300_000


def test_a_docs_page_shows_the_metres_figures_and_the_gif() -> None:
    shown = {t for page in PAGES for t in shown_images(page.read_text(encoding="utf-8"))}
    for image in ("images/plan_turtlebot3.png", "images/experiment_turtlebot3_paths.png",
                  "images/animate_aca.gif"):
        assert image in shown, f"no docs page shows {image}"


def test_every_image_shown_is_in_the_repository() -> None:
    bad = [p for page in [README, *PAGES] for p in problems(page, REPO)]
    assert not bad, "\n".join(bad)


def test_every_image_shown_is_committed() -> None:
    # On disk is not enough for GitHub: an image left out of the commit shows as a broken link.
    proc = subprocess.run(["git", "-C", str(REPO), "ls-files", "-z"], capture_output=True, text=True)
    if proc.returncode != 0:
        pytest.skip("not a git checkout")
    tracked = set(proc.stdout.split("\0"))
    untracked = []
    for page in [README, *PAGES]:
        for target in shown_images(page.read_text(encoding="utf-8")):
            path = (page.parent / target.split("#")[0]).resolve()
            if REPO.resolve() in path.parents and path.relative_to(REPO.resolve()).as_posix() not in tracked:
                untracked.append(f"{page.relative_to(REPO)}: {target}")
    assert not untracked, f"shown but not in git: {untracked}"


def test_the_check_sees_what_it_should(tmp_path: Path) -> None:
    (tmp_path / "docs" / "images").mkdir(parents=True)
    (tmp_path / "docs" / "images" / "here.png").write_bytes(b"png")
    page = tmp_path / "docs" / "page.md"
    page.write_text(
        "![ok](images/here.png) and ![moved](images/gone.png)\n"
        "![from the root](docs/images/here.png), `--plot out.png` and <img src=\"/abs.gif\">\n"
        "[a link to a picture](../../escape.svg), [a page](other.md), ![web](https://x.org/a.png)\n"
        "```bash\nacoga plan MAP --plot ![not](shown.png)\n```\n"
        "```{figure} images/fig.png\n:alt: a figure\n```\n",
        encoding="utf-8",
    )
    assert shown_images(page.read_text()) == [
        "images/fig.png", "images/here.png", "images/gone.png", "docs/images/here.png",
        "https://x.org/a.png", "/abs.gif", "../../escape.svg"]
    bad = problems(page, tmp_path)
    assert len(bad) == 5, bad
    assert any("images/gone.png does not exist" in b for b in bad)
    assert any("docs/images/here.png does not exist (relative to docs/)" in b for b in bad)
    assert any("/abs.gif is absolute" in b for b in bad)
    assert any("../../escape.svg points outside" in b for b in bad)
    assert any("images/fig.png does not exist" in b for b in bad)
