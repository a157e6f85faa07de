"""A short soak of a campaign on a failing Dask cluster (bench/drivers/soak_campaign.py, whose full run
is in docs/campaigns.md): 250 runs a planner on a scheduler and 3 worker processes on 127.0.0.1, two
workers killed with SIGKILL and replaced, the client killed once and resumed; every run must be
in runs.jsonl once and equal its local-threads twin. The kills come at fixed shares of the runs
written, so what is asserted does not depend on the machine's speed. Also the reading of a task's
outcome that the soak found wrong."""

import asyncio
import re
import importlib
import json
import sys

import pytest

import acoga
from acoga.experiments.campaign_run import task_records

from campaign_util import assert_same_runs, lines
from conftest import HANG_SECONDS, REPO

distributed = pytest.importorskip("distributed", reason="the [dask] extra is not installed")


def test_a_gathered_result_is_kept_whatever_the_future_says_now():
    records = [{"seed": 1}]
    assert task_records(records, "tcp://127.0.0.1:1", distributed.scheduler.KilledWorker) is records


def test_a_cancelled_task_means_the_cluster_is_lost():
    with pytest.raises(RuntimeError, match="lost the Dask cluster tcp://127.0.0.1:1 .*the same command resumes"):
        task_records(asyncio.CancelledError("gone"), "tcp://127.0.0.1:1", distributed.scheduler.KilledWorker)


def test_a_task_that_killed_its_workers_and_an_error_in_a_task():
    class Killed(Exception):  # stands for distributed's KilledWorker, which needs a scheduler's state
        pass

    with pytest.raises(RuntimeError, match="the scheduler gave it up .*the same command resumes"):
        task_records((Killed, Killed("run_chunk-1"), None), "a", Killed)
    with pytest.raises(ZeroDivisionError):
        task_records((ZeroDivisionError, ZeroDivisionError("x"), None), "a", Killed)


def test_a_short_soak_loses_no_run_and_writes_none_twice(tmp_path):
    sys.path.insert(0, str(REPO / "bench"))  # the drivers package, as bench/run.py finds it
    try:
        soak = importlib.import_module("drivers.soak_campaign")
    finally:
        sys.path.remove(str(REPO / "bench"))
    status = soak.main(["--out", str(tmp_path), "--seeds", "50", "--workers", "3", "--kill-every", "0",
                        "--worker-kills-at", "0.3,0.6", "--client-kills-at", "0.5",
                        "--max-seconds", str(HANG_SECONDS)])  # a hang guard only
    report = json.loads((tmp_path / "soak_report.json").read_text())
    log = (tmp_path / "soak.log").read_text()
    assert status == 0, f"{json.dumps(report)}\n{log[-3000:]}"
    runs = 250 * len(acoga.ALGORITHMS)  # 50 seeds x 5 cases, every planner
    assert (report["runs"], report["written"], report["client_kills"], report["worker_kills"]) == (runs, runs, 1, 2)
    # Checked here too, not only by the script.
    assert_same_runs(lines(tmp_path / "dask" / "runs.jsonl"), lines(tmp_path / "local" / "runs.jsonl"))
    resumed = re.findall(rf"acoga: campaign 'soak': {runs} runs, ([1-9][0-9]*) done", log)
    assert resumed, "the second client did not resume from the runs written"
