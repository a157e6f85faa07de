"""The package's layers hold (the import-linter contracts in pyproject.toml, run on the installed
package), every module is placed in them, and nothing below the façade imports it."""

import re
import subprocess
import sys
import tomllib

import grimp
import pytest
from importlinter.cli import lint_imports

from conftest import HANG_SECONDS, REPO

PYPROJECT = REPO / "pyproject.toml"


def contracts():
    return tomllib.loads(PYPROJECT.read_text())["tool"]["importlinter"]["contracts"]


def test_the_import_contracts_hold(capsys):
    code = lint_imports(config_filename=str(PYPROJECT), no_cache=True, no_logo=True)
    out = capsys.readouterr().out
    assert code == 0, out
    assert f"Contracts: {len(contracts())} kept, 0 broken." in out


def test_every_module_is_placed_in_a_layer():
    named = {m.strip() for c in contracts() for layer in c["layers"] for m in layer.split("|")}
    modules = grimp.build_graph("acoga").modules - {"acoga"}
    assert len(modules) > 25
    assert sorted(modules - named) == [], "modules no contract places: add them to pyproject.toml"
    assert sorted(named - modules) == [], "contracts name modules that do not exist"


def test_nothing_below_the_facade_imports_it():
    """The contracts ignore imports of the package itself, since the compiled _core reads as one
    (`from . import _core`); every other import of the façade from inside would be upwards."""
    g = grimp.build_graph("acoga")
    for importer in g.find_modules_that_directly_import("acoga"):
        for d in g.get_import_details(importer=importer, imported="acoga"):
            assert re.fullmatch(r"from \.+ import _core", d["line_contents"]), (importer, d)


def test_importing_acoga_leaves_the_matplotlib_backend_alone():
    code = ("import matplotlib; matplotlib.use('svg'); import acoga, acoga.plots, acoga.experiments.report; "
            "assert matplotlib.get_backend() == 'svg', matplotlib.get_backend()")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=HANG_SECONDS)
    assert r.returncode == 0, r.stderr


@pytest.mark.parametrize("extra", [[], ["--output-format", "json"]])
def test_the_command_line_stops_quietly_when_its_reader_goes(extra):
    p = subprocess.Popen([sys.executable, "-m", "acoga", "plan", str(REPO / "maps" / "map04.map"), "--diagonal",
                          "always", *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.close()  # before acoga writes a byte: its first write fails with EPIPE
    err = p.stderr.read().decode()
    assert p.wait(timeout=HANG_SECONDS) == 0 and err == ""
