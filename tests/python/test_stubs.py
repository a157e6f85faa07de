import subprocess
import sys
from pathlib import Path

ALLOWLIST = Path(__file__).with_name("stubtest_allowlist.txt")


def test_core_stubs_match_the_module():
    """The hand-written acoga/_core.pyi must describe the compiled module."""
    r = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "acoga._core", "--allowlist", str(ALLOWLIST)],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stdout + r.stderr


def test_package_type_checks():
    """The public Python API is typed; mypy checks it against the stubs of _core."""
    package = Path(__file__).resolve().parents[2] / "python" / "acoga"
    r = subprocess.run([sys.executable, "-m", "mypy", str(package)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
