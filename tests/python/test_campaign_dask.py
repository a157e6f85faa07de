"""Campaigns on a real dask.distributed cluster: a LocalCluster of a scheduler and two worker
processes on loopback. The same runs as on local threads, and every run exactly once when a
worker is killed mid-campaign."""

import logging
import os
import signal
import subprocess
import sys
import time

import pytest

from acoga.experiments.campaign import load_campaign
from acoga.experiments.campaign_run import run_campaign

from campaign_util import LONG_RUNS, assert_same_runs, lines, write_campaign, written

distributed = pytest.importorskip("distributed", reason="the [dask] extra is not installed")

TEST_SECONDS = 120


@pytest.fixture(autouse=True)
def deadline():
    """A hung cluster fails the test instead of hanging the suite."""
    def expire(signum, frame):
        raise TimeoutError(f"the test took more than {TEST_SECONDS} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.alarm(TEST_SECONDS)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, previous)


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  scheduler_port=0, dashboard_address=None, silence_logs=logging.CRITICAL) as c:
        with distributed.Client(c, set_as_default=False) as client:
            client.wait_for_workers(2, timeout=60)
            yield c, client


def test_a_cluster_gives_the_same_runs_as_local_threads(tmp_path, cluster):
    c = load_campaign(write_campaign(tmp_path / "c", seeds=5, chunk=2))
    run_campaign(c, tmp_path / "local", workers=2, progress=False)
    stats = run_campaign(c, tmp_path / "dask", scheduler=cluster[0].scheduler_address, progress=False)
    assert stats.ran == c.runs and stats.where.startswith("Dask cluster tcp://127.0.0.1:")
    got, want = lines(tmp_path / "dask" / "runs.jsonl"), lines(tmp_path / "local" / "runs.jsonl")
    assert len(got) == len(want) == c.runs
    assert_same_runs(got, want)  # line by line, in key order: all fields but the timings


def test_a_killed_worker_loses_no_run_and_duplicates_none(tmp_path, cluster):
    local_cluster, client = cluster
    # Tasks of ~0.1 s (40 ants, 60 whole iterations, 5 seeds): several are always running when the
    # worker dies (the defaults' 20 ants and stall limit would finish them too soon).
    c = load_campaign(write_campaign(tmp_path / "c", seeds=10, chunk=5, params=LONG_RUNS.format(60)))
    run_campaign(c, tmp_path / "local", workers=2, progress=False)
    pids = client.run(os.getpid)
    killed = []

    def kill_a_busy_worker(done, total):
        if killed:
            return
        busy = [(w, {str(k) for k in keys}) for w, keys in client.processing().items() if keys and w in pids]
        if busy:
            os.kill(pids[busy[0][0]], signal.SIGKILL)  # no goodbye to the scheduler: a lost machine
            killed.append(busy[0])

    stats = run_campaign(c, tmp_path / "dask", scheduler=local_cluster.scheduler_address, progress=False,
                         on_chunk=kill_a_busy_worker)
    assert killed, "no worker was killed"
    assert stats.ran == c.runs
    assert_same_runs(lines(tmp_path / "dask" / "runs.jsonl"), lines(tmp_path / "local" / "runs.jsonl"))
    # The scheduler saw the worker go and took back the tasks it was running (its transition log:
    # key, from, to, ...), which then ran again elsewhere (or on the worker its nanny restarted).
    victim, running = killed[0]
    assert victim not in client.scheduler_info()["workers"]
    taken_back = client.run_on_scheduler(lambda dask_scheduler: {
        str(e[0]) for e in dask_scheduler.transition_log if e[1] == "processing" and e[2] == "released"})
    assert running & taken_back, "the killed worker was running none of the campaign's tasks"


def test_an_interrupted_cluster_campaign_resumes_exactly_once(tmp_path, cluster):
    """Ctrl-C stops `acoga campaign --scheduler` mid-way; the same command finishes it."""
    toml = write_campaign(tmp_path / "c", seeds=12, chunk=2, params=LONG_RUNS.format(50))
    c = load_campaign(toml)
    run_campaign(c, tmp_path / "local", workers=2, progress=False)
    out = tmp_path / "dask"
    command = [sys.executable, "-m", "acoga", "campaign", str(toml), "--out", str(out), "--no-plots",
               "--no-progress", "--scheduler", cluster[0].scheduler_address]
    p = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        while written(out / "runs.jsonl") < 40:
            assert p.poll() is None, "the campaign ended before it could be interrupted"
            time.sleep(0.01)
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=60)
    finally:
        p.kill()
    assert p.returncode == 130 and "the same command resumes" in err, err
    assert 40 <= written(out / "runs.jsonl") < c.runs
    done = subprocess.run(command, capture_output=True, text=True, timeout=90)
    assert done.returncode == 0, done.stderr
    assert_same_runs(lines(out / "runs.jsonl"), lines(tmp_path / "local" / "runs.jsonl"))
