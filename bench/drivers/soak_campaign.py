"""A campaign on a failing Dask cluster: workers killed and restarted at random, the client
killed and resumed; at the end every run must be in runs.jsonl exactly once and equal the
same campaign run on local threads, and the memory of the client, the scheduler and a worker
that is never killed is sampled throughout.

    python3 bench/run.py soak_campaign --out DIR                # the full soak (20,000 runs)
    python3 bench/run.py soak_campaign --out DIR --seeds 50 --kill-every 0 --worker-kills-at 0.3,0.6 \\
        --client-kills-at 0.5                                   # what the test suite runs

Everything listens on 127.0.0.1 only: a `dask scheduler` and `--workers` `dask worker`
processes (no nanny: this script kills and restarts them itself, with SIGKILL, as a lost
machine), the client `acoga campaign --scheduler`, killed with SIGKILL when the file holds the
given shares of the runs and started again. Bounded: `--max-seconds` stops everything and fails.
Every process it started is killed on the way out. Exit status 0 only if the runs check out.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import signal
import socket
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List, Optional

from acoga.experiments.campaign import load_campaign
from acoga.planning import untimed

from .common import thesis_cases



def campaign_toml(seeds: int, chunk: int, iterations: int) -> str:
    # The thesis's first five cases: four maps and map05's first query.
    cases = "".join(f'\n[[case]]\nid = "{c.id}"\nmap = "{c.map}"\nstart = {c.start}\ngoal = {c.goal}\n'
                    f'rule = "{c.diagonal}"\n' for c in thesis_cases()[:5])
    return (f'name = "soak"\nseeds = {seeds}\nchunk = {chunk}\n\n[params]\nants = 10\niterations = {iterations}\n'
            f"population = 10\ngenerations = 3\n{cases}")


def rss_mb(pid: int) -> Optional[float]:
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024
    except (FileNotFoundError, ProcessLookupError):
        pass
    return None


def lines_in(path: Path) -> int:
    try:
        return path.read_bytes().count(b"\n")
    except FileNotFoundError:
        return 0


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@dataclass
class Track:
    """RSS samples of one process: (seconds since the soak began, MB)."""

    name: str
    samples: List[tuple] = field(default_factory=list)

    def summary(self) -> Dict[str, float]:
        """Start, end and max; for the client also while runs were still coming in (after the
        last one it reads the whole file back for the summary tables)."""
        mb = [m for _, m, _ in self.samples]
        running = [m for _, m, more in self.samples if more]
        return {"start_mb": mb[0], "end_mb": mb[-1], "max_mb": max(mb), "samples": len(mb),
                "seconds": self.samples[-1][0] - self.samples[0][0],
                "running_end_mb": running[-1] if running else float("nan"),
                "running_max_mb": max(running) if running else float("nan")} if mb else {}


class Soak:
    def __init__(self, args: argparse.Namespace) -> None:
        self.a = args
        self.out = Path(args.out)
        self.rng = random.Random(args.seed)
        self.procs: List[subprocess.Popen] = []
        self.tracks: Dict[str, Track] = {}
        self.t0 = time.monotonic()
        self.log = open(self.out / "soak.log", "a")
        self.events: List[str] = []

    def note(self, what: str) -> None:
        line = f"{time.monotonic() - self.t0:8.1f} s  {what}"
        self.events.append(line)
        print(line, file=sys.stderr, flush=True)

    def start(self, command: List[str], name: str, env: Optional[Dict[str, str]] = None) -> subprocess.Popen:
        p = subprocess.Popen(command, stdout=self.log, stderr=self.log, stdin=subprocess.DEVNULL,
                             start_new_session=True, env=env)
        self.procs.append(p)
        self.note(f"started {name} (pid {p.pid})")
        return p

    def kill(self, p: subprocess.Popen, name: str) -> None:
        if p.poll() is None:
            os.kill(p.pid, signal.SIGKILL)
            p.wait()
            self.note(f"killed {name} (pid {p.pid}) with SIGKILL")

    def sample(self, more: bool, **procs: subprocess.Popen) -> None:
        t = time.monotonic() - self.t0
        for name, p in procs.items():
            mb = rss_mb(p.pid)
            if mb is not None:
                self.tracks.setdefault(f"{name} pid {p.pid}", Track(name)).samples.append((t, mb, more))

    def worker(self, address: str, n: int) -> subprocess.Popen:
        return self.start([sys.executable, "-m", "dask", "worker", address, "--host", "127.0.0.1", "--nthreads", "1",
                           "--no-nanny", "--no-dashboard", "--name", f"w{n}"], f"worker w{n}")

    def run(self) -> int:
        a = self.a
        toml = self.out / "soak.toml"
        toml.write_text(campaign_toml(a.seeds, a.chunk, a.iterations))
        runs = load_campaign(toml).runs  # every planner, the cases and seeds
        ref = self.out / "local"
        if not (ref / "runs.jsonl").exists() or lines_in(ref / "runs.jsonl") != runs:
            self.note(f"reference: the {runs} runs on local threads")
            subprocess.run([sys.executable, "-m", "acoga", "campaign", str(toml), "--out", str(ref), "--no-plots",
                            "--no-progress", "--workers", "2"], check=True, stdout=self.log, stderr=self.log)
        dask_out = self.out / "dask"
        runs_file = dask_out / "runs.jsonl"
        if runs_file.exists():
            runs_file.unlink()  # a soak starts from nothing
        port = free_port()
        address = f"tcp://127.0.0.1:{port}"
        # Dask gives a task up once allowed-failures + 1 workers died while running it (3 + 1 by
        # default), taking it for the cause. Here the deaths are ours and frequent, so the first
        # full soak met it: the scheduler is told to allow many.
        scheduler = self.start([sys.executable, "-m", "dask", "scheduler", "--host", "127.0.0.1", "--port", str(port),
                                "--no-dashboard"], "scheduler",
                               env={**os.environ, "DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES": str(a.allowed_failures)})
        time.sleep(2)
        spared = self.worker(address, 0)  # never killed: its memory over the whole soak
        workers = {n: self.worker(address, n) for n in range(1, a.workers)}
        next_name = a.workers
        client_cmd = [sys.executable, "-m", "acoga", "campaign", str(toml), "--out", str(dask_out), "--no-plots",
                      "--no-progress", "--scheduler", address]
        client = self.start(client_cmd, "client 1")
        client_kills = sorted(a.client_kills_at)
        worker_kills = sorted(a.worker_kills_at)
        n_client_kills = n_worker_kills = 0
        next_timed_kill = time.monotonic() + self._interval()
        last_sample = 0.0
        result = 1
        try:
            while True:
                now = time.monotonic()
                if now - self.t0 > a.max_seconds:
                    self.note(f"gave up after {a.max_seconds} s with {lines_in(runs_file)} of {runs} runs")
                    break
                done = lines_in(runs_file)
                if now - last_sample >= a.sample_every:
                    self.sample(done < runs, client=client, scheduler=scheduler, spared_worker=spared)
                    last_sample = now
                rc = client.poll()
                if rc is not None:
                    self.note(f"client exited with status {rc} at {done} of {runs} runs")
                    if rc != 0 or done < runs:
                        self.note("the client failed: see soak.log")
                        break
                    result = self.check(ref / "runs.jsonl", runs_file, runs)
                    break
                if client_kills and done >= client_kills[0] * runs:
                    client_kills.pop(0)
                    self.kill(client, f"client {n_client_kills + 1} at {done} of {runs} runs")
                    n_client_kills += 1
                    client = self.start(client_cmd, f"client {n_client_kills + 1} (resumes)")
                    continue
                timed = a.kill_every > 0 and now >= next_timed_kill
                if (worker_kills and done >= worker_kills[0] * runs) or timed:
                    if not timed:
                        worker_kills.pop(0)
                    if workers:
                        victim = self.rng.choice(sorted(workers))
                        self.kill(workers.pop(victim), f"worker w{victim} at {done} of {runs} runs")
                        n_worker_kills += 1
                        workers[next_name] = self.worker(address, next_name)
                        next_name += 1
                    next_timed_kill = now + self._interval()
                time.sleep(0.01)
        finally:
            for p in reversed(self.procs):
                self.kill(p, f"pid {p.pid} (cleanup)") if p.poll() is None else None
        report = {"runs": runs, "written": lines_in(runs_file), "client_kills": n_client_kills,
                  "worker_kills": n_worker_kills, "seconds": round(time.monotonic() - self.t0, 1),
                  "ok": result == 0, "memory": {k: t.summary() for k, t in self.tracks.items()}}
        (self.out / "soak_report.json").write_text(json.dumps(report, indent=1))
        with open(self.out / "rss.csv", "w") as f:
            f.write("process,seconds,rss_mb\n")
            for k, t in self.tracks.items():
                f.writelines(f"{k},{s:.2f},{mb:.1f}\n" for s, mb, _ in t.samples)
        print(json.dumps(report, indent=1))
        return result

    def _interval(self) -> float:
        lo, hi = self.a.kill_every * 0.5, self.a.kill_every * 1.5
        return self.rng.uniform(lo, hi) if self.a.kill_every > 0 else float("inf")

    def check(self, want_file: Path, got_file: Path, runs: int) -> int:
        """Every run once, each equal to its local-threads twin in every field but the timings."""
        def by_key(path: Path) -> Dict[tuple, dict]:
            out: Dict[tuple, dict] = {}
            for line in path.read_text().splitlines():
                r = json.loads(line)
                k = (r["case"], r["algorithm"], r["setting"], r["seed"])
                if k in out:
                    raise SystemExit(f"run {k} is in {path} twice")
                out[k] = untimed(r)
            return out

        got, want = by_key(got_file), by_key(want_file)
        differ = [k for k in want if got.get(k) != want[k]]
        self.note(f"check: {len(got)} runs in runs.jsonl, {runs} in the campaign, "
                  f"{len(set(got) - set(want))} not in it, {len(differ)} missing or different")
        return 0 if len(got) == len(want) == runs and not differ else 1


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="folder for the campaign, its runs and the report")
    ap.add_argument("--seeds", type=int, default=1000, help="seeds per case and planner (5 cases x every planner)")
    ap.add_argument("--chunk", type=int, default=5, help="seeds per task")
    ap.add_argument("--iterations", type=int, default=20, help="iterations of each run (10 ants)")
    ap.add_argument("--workers", type=int, default=3, help="dask worker processes, one thread each")
    ap.add_argument("--kill-every", type=float, default=4.0,
                    help="kill a random worker every 0.5 to 1.5 times this many seconds (0: only --worker-kills-at)")
    ap.add_argument("--worker-kills-at", type=lambda s: [float(v) for v in s.split(",") if v], default=[],
                    help="also kill a worker when the file holds these shares of the runs")
    ap.add_argument("--client-kills-at", type=lambda s: [float(v) for v in s.split(",") if v], default=[0.3, 0.6],
                    help="kill the client when the file holds these shares of the runs (default 0.3,0.6)")
    ap.add_argument("--allowed-failures", type=int, default=50,
                    help="the scheduler's distributed.scheduler.allowed-failures (Dask's default: 3)")
    ap.add_argument("--max-seconds", type=float, default=1800, help="stop everything and fail after this long")
    ap.add_argument("--sample-every", type=float, default=1.0, help="seconds between RSS samples")
    ap.add_argument("--seed", type=int, default=1, help="of the random choice of victims and intervals")
    args = ap.parse_args(argv)
    Path(args.out).mkdir(parents=True, exist_ok=True)
    return Soak(args).run()

