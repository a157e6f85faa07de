"""Small campaigns for the campaign tests, the comparison of their records, and a campaign
held mid-way for a test to interrupt or kill."""

import json
import os
import re
import signal
import subprocess
import threading
from pathlib import Path

from acoga.experiments.campaign_run import TEST_HOLD_AFTER
from acoga.planning import untimed

from conftest import HANG_SECONDS, REPO

MAPS = REPO / "maps"
# Moving AI coordinates (y from the top) on map01: (0, 9) is serial 1, (9, 0) serial 100.
SCEN = "version 1\n0\tmap01.map\t10\t10\t0\t9\t9\t0\t14.48528137\n1\tmap01.map\t10\t10\t0\t0\t9\t9\t14.48528137\n"


def write_campaign(directory: Path, seeds: int = 6, chunk: int = 2, params: str = "ants = 10\niterations = 15\n"
                   "population = 10\ngenerations = 4\n", settings: str = "[grid]\nbeta = [3, 5]\n",
                   name: str = "small") -> Path:
    """Two inline cases and a two-line .scen selection, all four algorithms, a [grid] of two
    settings: 3 x 4 x 2 x seeds runs."""
    directory.mkdir(parents=True, exist_ok=True)
    (directory / "map01.map").write_text((MAPS / "map01.map").read_text())
    (directory / "tiny.map.scen").write_text(SCEN)
    path = directory / f"{name}.toml"
    path.write_text(f"""
name = "{name}"
algorithms = ["ga", "aca", "ga-aca", "aca-ga"]
seeds = {seeds}
chunk = {chunk}

[params]
{params}
{settings}
[[case]]
id = "map02"
map = "{MAPS / 'map02.map'}"
start = 1
goal = 100
rule = "always"

[[case]]
id = "map05"
map = "{MAPS / 'map05.map'}"
start = [0, 4]
goal = [9, 6]
rule = "always"

[[scen]]
id = "tiny"
scen = "tiny.map.scen"
""")
    return path


def lines(path: Path) -> list:
    return [json.loads(s) for s in path.read_text().splitlines()] if path.exists() else []


def written(path: Path) -> int:
    """Lines in a file being written, a partial last one included (not parsed: it may be cut)."""
    return len(path.read_bytes().splitlines()) if path.exists() else 0


def key(r: dict) -> tuple:
    return (r["case"], r["algorithm"], r["setting"], r["seed"])


def by_key(records: list) -> dict:
    """Records by run key, without the fields that may differ between two runs (the timings);
    a key found twice is a failure."""
    out = {}
    for r in records:
        k = key(r)
        assert k not in out, f"run {k} is in the file twice"
        out[k] = untimed(r)
    return out


def assert_same_runs(got: list, want: list) -> None:
    g, w = by_key(got), by_key(want)
    assert sorted(g) == sorted(w), "not the same runs"
    for k in w:  # every field: lengths, paths, found_iteration, the whole history
        assert g[k] == w[k], f"run {k} differs"


def _start_interruptible(command: list, **kwargs) -> subprocess.Popen:
    """Popen, with SIGINT acted on in the child even when this process ignores it. A suite started
    in the background (``cmd &`` in a script, nohup) inherits SIGINT ignored, every process it
    starts would too, and Python then never raises KeyboardInterrupt: a test's Ctrl-C would do
    nothing. A handled signal is reset to the default in a child by exec; an ignored one stays
    ignored, so it is handled here for the moment of the start."""
    if signal.getsignal(signal.SIGINT) is not signal.SIG_IGN:
        return subprocess.Popen(command, **kwargs)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        return subprocess.Popen(command, **kwargs)
    finally:
        signal.signal(signal.SIGINT, signal.SIG_IGN)


HOLD_LINE = re.compile(r"acoga: test hold: (\d+) runs in ")


class HeldCampaign:
    """``acoga campaign`` (``command``) started with campaign_run's test hook: once its file holds
    ``after`` runs it says so and takes no more results until signalled. The constructor returns
    when it is holding, with ``runs`` the runs then in the file; ``stop`` signals it. So a test
    interrupts or kills a campaign provably mid-way, on a fast machine or a loaded one.
    A process that never gets there (or hangs) is killed after HANG_SECONDS."""

    def __init__(self, command: list, after: int) -> None:
        self.p = _start_interruptible(command, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                      stderr=subprocess.PIPE, text=True,
                                      env={**os.environ, TEST_HOLD_AFTER: str(after)})
        self.hung = False
        self.watchdog = threading.Timer(HANG_SECONDS, self._kill_hung)
        self.watchdog.start()
        self.err = ""
        try:
            for line in self.p.stderr:  # blocks until the campaign writes: no polling, no timing
                self.err += line
                m = HOLD_LINE.match(line)
                if m:
                    self.runs = int(m.group(1))
                    return
            self.p.wait()
            raise AssertionError(f"the campaign ended (status {self.p.returncode}) before it held at {after} runs"
                                 + self._hung_text() + f":\n{self.err}")
        except BaseException:
            self.close()
            raise

    def _kill_hung(self) -> None:
        self.hung = True
        self.p.kill()

    def _hung_text(self) -> str:
        return f" (killed: still running after {HANG_SECONDS} s)" if self.hung else ""

    def stop(self, sig: int) -> tuple:
        """Send ``sig``; wait for the process to end: (its exit status, its whole stderr)."""
        self.p.send_signal(sig)
        self.err += self.p.stderr.read()
        self.p.wait()
        assert not self.hung, f"the campaign did not stop after signal {sig}" + self._hung_text() + f":\n{self.err}"
        return self.p.returncode, self.err

    def close(self) -> None:
        self.watchdog.cancel()
        if self.p.poll() is None:
            self.p.kill()
            self.p.wait()
        self.p.stderr.close()

    def __enter__(self) -> "HeldCampaign":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
