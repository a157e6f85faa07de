"""Campaigns on a real dask.distributed cluster: a LocalCluster of a scheduler and two worker
processes on loopback. The same runs as on local threads, and every run exactly once when a
worker is killed mid-campaign or the client interrupted. What a test waits for is an event (a
task that has started, a campaign held by the test hook), never a time."""

import logging
import os
import signal
import subprocess
import sys
import threading
import time

import pytest

from acoga.experiments.campaign import load_campaign
from acoga.experiments.campaign_run import run_campaign

from campaign_util import HANG_SECONDS, HeldCampaign, assert_same_runs, lines, write_campaign, written

distributed = pytest.importorskip("distributed", reason="the [dask] extra is not installed")


@pytest.fixture(autouse=True)
def deadline():
    """A hung cluster fails the test instead of hanging the suite (a safety net: no test that
    works comes near it, however loaded the machine)."""
    def expire(signum, frame):
        raise TimeoutError(f"the test took more than {HANG_SECONDS} s: a hang")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.alarm(HANG_SECONDS)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, previous)


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  scheduler_port=0, dashboard_address=None, silence_logs=logging.CRITICAL) as c:
        with distributed.Client(c, set_as_default=False) as client:
            client.wait_for_workers(2, timeout=HANG_SECONDS)
            yield c, client


def wait_for(condition, what: str, given_up=lambda: False):
    """Poll ``condition`` until it gives something true and return that; fail if it still does
    not once ``given_up()`` is true, or after HANG_SECONDS (a hang)."""
    deadline = time.monotonic() + HANG_SECONDS
    while True:
        stop = given_up()  # before the condition: true then, a false condition is final
        got = condition()
        if got:
            return got
        assert not stop, f"gave up waiting for {what}"
        assert time.monotonic() < deadline, f"waited {HANG_SECONDS} s for {what}: a hang"
        time.sleep(0.01)


def test_a_cluster_gives_the_same_runs_as_local_threads(tmp_path, cluster):
    c = load_campaign(write_campaign(tmp_path / "c", seeds=5, chunk=2))
    run_campaign(c, tmp_path / "local", workers=2, progress=False)
    stats = run_campaign(c, tmp_path / "dask", scheduler=cluster[0].scheduler_address, progress=False)
    assert stats.ran == c.runs and stats.where.startswith("Dask cluster tcp://127.0.0.1:")
    got, want = lines(tmp_path / "dask" / "runs.jsonl"), lines(tmp_path / "local" / "runs.jsonl")
    assert len(got) == len(want) == c.runs
    assert_same_runs(got, want)  # line by line, in key order: all fields but the timings


def gate_functions():
    """Two functions to run on the workers (``client.run``): ``hold(gate)`` makes a worker's
    campaign tasks from then on touch a file ``started-PID-N`` in ``gate`` and wait until
    ``gate/open`` exists before they run; ``unhold()`` undoes it. The client sends ``run_chunk``
    by name, so a worker calls what its own module holds under that name. Made here, nested,
    so that they are sent by value: the workers need not import this test file."""

    def hold(gate: str) -> None:
        import itertools
        import os
        import time
        from pathlib import Path

        from acoga.experiments import campaign_run

        run_chunk, count = campaign_run.run_chunk, itertools.count()

        def held(*args, **kwargs):
            Path(gate, f"started-{os.getpid()}-{next(count)}").touch()
            while not Path(gate, "open").exists():
                time.sleep(0.01)
            return run_chunk(*args, **kwargs)

        held.unheld = run_chunk
        campaign_run.run_chunk = held

    def unhold() -> None:
        from acoga.experiments import campaign_run

        campaign_run.run_chunk = getattr(campaign_run.run_chunk, "unheld", campaign_run.run_chunk)

    return hold, unhold


def test_a_killed_worker_loses_no_run_and_duplicates_none(tmp_path, cluster):
    """A worker is killed while it is running a campaign task: the scheduler takes the task back
    and it runs again elsewhere; every run is in the file once. The task is provably running:
    every campaign task waits at a gate until the victim, the worker of the first task to start,
    is dead."""
    local_cluster, client = cluster
    c = load_campaign(write_campaign(tmp_path / "c", seeds=10, chunk=5))
    run_campaign(c, tmp_path / "local", workers=2, progress=False)
    pids = client.run(os.getpid)
    gate = tmp_path / "gate"
    gate.mkdir()
    hold, unhold = gate_functions()
    client.run(hold, str(gate))
    killed, errors, finished = [], [], threading.Event()

    def kill_the_first_to_start():
        try:
            first = wait_for(lambda: sorted(gate.glob("started-*")), "a campaign task to start", finished.is_set)
            pid = int(first[0].name.split("-")[1])
            victim = next(w for w, p in pids.items() if p == pid)
            # The scheduler holds the task as processing on the victim until it hears back, which
            # it never does: the task waits at the gate until the victim is dead.
            running = {str(k) for k in client.processing(workers=[victim])[victim]}
            os.kill(pid, signal.SIGKILL)  # no goodbye to the scheduler: a lost machine
            killed.append((victim, pid, running))
            # The scheduler saw the worker go and took back the tasks it was running (its
            # transition log: key, from, to, ...), to run them again elsewhere (or on the
            # worker its nanny restarts).
            wait_for(lambda: running & client.run_on_scheduler(lambda dask_scheduler: {
                str(e[0]) for e in dask_scheduler.transition_log if e[1] == "processing" and e[2] == "released"}),
                "the scheduler to take back the killed worker's tasks", finished.is_set)
        except BaseException as e:
            errors.append(e)
        finally:
            (gate / "open").touch()

    killer = threading.Thread(target=kill_the_first_to_start)
    killer.start()
    try:
        stats = run_campaign(c, tmp_path / "dask", scheduler=local_cluster.scheduler_address, progress=False)
    finally:
        finished.set()
        (gate / "open").touch()
        killer.join()
        client.run(unhold)
    if errors:
        raise errors[0]
    assert killed, "no worker was killed"
    assert stats.ran == c.runs
    assert_same_runs(lines(tmp_path / "dask" / "runs.jsonl"), lines(tmp_path / "local" / "runs.jsonl"))
    victim, pid, running = killed[0]
    assert pid not in client.run(os.getpid).values(), "the killed worker still answers"


def test_an_interrupted_cluster_campaign_resumes_exactly_once(tmp_path, cluster):
    """Ctrl-C stops `acoga campaign --scheduler` mid-way (held there by the test hook with 40
    runs in the file); the same command finishes it."""
    toml = write_campaign(tmp_path / "c", seeds=12, chunk=2)
    c = load_campaign(toml)
    run_campaign(c, tmp_path / "local", workers=2, progress=False)
    out = tmp_path / "dask"
    command = [sys.executable, "-m", "acoga", "campaign", str(toml), "--out", str(out), "--no-plots",
               "--no-progress", "--scheduler", cluster[0].scheduler_address]
    with HeldCampaign(command, after=40) as held:
        assert 40 <= held.runs < c.runs
        status, err = held.stop(signal.SIGINT)
    assert status == 130 and "the same command resumes" in err, err
    assert written(out / "runs.jsonl") == held.runs, "runs were written after the campaign was held"
    done = subprocess.run(command, capture_output=True, text=True, timeout=HANG_SECONDS)
    assert done.returncode == 0, done.stderr
    assert f"{c.runs} runs, {held.runs} done" in done.stderr, done.stderr
    assert_same_runs(lines(out / "runs.jsonl"), lines(tmp_path / "local" / "runs.jsonl"))
