"""What `pip install .` gives: the subpackages as attributes of `acoga` without matplotlib
loaded at `import acoga`, and acoga-bench beside the `acoga` script."""

import importlib.metadata
import os
import subprocess
import sys

from conftest import HANG_SECONDS, REPO


def python(code):
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=HANG_SECONDS,
                         cwd=REPO.parent)
    assert out.returncode == 0, out.stderr
    return out.stdout


def test_subpackages_load_on_first_use_and_matplotlib_only_with_the_plots():
    out = python(
        "import sys, acoga\n"
        "print('before', 'matplotlib' in sys.modules, 'acoga.plots' in sys.modules)\n"
        "acoga.plots.plot_path, acoga.experiments.report.reproduce, acoga.cli.main\n"
        "print('after', 'matplotlib' in sys.modules, sorted({'plots', 'cli', 'io'} - set(dir(acoga))))\n"
        "try:\n"
        "    acoga.nothing_here\n"
        "except AttributeError as e:\n"
        "    print('missing', e)\n")
    assert "before False False" in out and "after True []" in out
    assert "missing module 'acoga' has no attribute 'nothing_here'" in out
    assert "_core" not in out and "__main__" not in out


def test_acoga_bench_is_installed_with_the_package():
    # The installed distribution's own file list (RECORD), as pip wrote it: acoga-bench among
    # its scripts, beside the `acoga` console script, and it runs.
    dist = importlib.metadata.distribution("acoga")
    files = {f.name: f for f in dist.files or () if f.name in ("acoga", "acoga-bench") and "bin" in f.parts}
    assert set(files) == {"acoga", "acoga-bench"}, "reinstall acoga: pip install ."
    bench = dist.locate_file(files["acoga-bench"])
    assert bench.parent == dist.locate_file(files["acoga"]).parent and os.access(bench, os.X_OK)
    out = subprocess.run([str(bench), "--help"], capture_output=True, text=True, timeout=HANG_SECONDS)
    assert out.returncode == 0 and "usage: acoga-bench" in out.stdout and "plain" in out.stdout
