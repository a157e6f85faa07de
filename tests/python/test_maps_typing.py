"""The map modules are fully typed: mypy --strict passes on them (numpy and Pillow ship types;
PyYAML's import is marked untyped where it is used)."""

import subprocess
import sys
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[2] / "python" / "acoga"
MODULES = ["io/__init__.py", "io/maps.py", "io/ros.py", "io/images.py", "io/world.py", "io/configspace.py",
           "io/scenarios.py", "cli/maps.py", "_internal.py"]


def test_map_modules_pass_mypy_strict():
    r = subprocess.run(
        [sys.executable, "-m", "mypy", "--strict", "--follow-imports=silent", "--no-incremental",
         *(str(PACKAGE / m) for m in MODULES)],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stdout + r.stderr
