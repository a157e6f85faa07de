"""Running a campaign: its tasks on local threads (the default) or on a Dask cluster; each
finished chunk is appended to ``DIR/runs.jsonl`` by this process alone (``runlog``), so a
campaign stopped in any way resumes with the same call. Dask is imported only when asked for.

For tests only: ``ACOGA_TEST_HOLD_AFTER=N`` in the environment makes a campaign whose file holds
N runs or more (counted after each chunk written) say so on stderr (``acoga: test hold: M runs in
FILE``) and then take no more results, waiting until it is signalled. The suite interrupts and
kills campaigns there, provably mid-way whatever the machine's speed
(tests/python/campaign_util.py). Unset (the default), it does nothing.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Sequence

from .._core import __version__
from .._internal import progress_bar
from ..errors import Error
from ..grid import Grid
from ..planning import Result, plan_many
from .campaign import Campaign, Task, check_records, run_key
from .experiment import run_record
from .runlog import RunLog

RUNS = "runs.jsonl"
Consume = Callable[[List[Dict[str, Any]]], None]
TEST_HOLD_AFTER = "ACOGA_TEST_HOLD_AFTER"  # for tests only: see the module's docstring


@dataclass(frozen=True)
class RunStats:
    """What one call of ``run_campaign`` did."""

    total: int        # runs in the campaign
    done_before: int  # already in runs.jsonl when it started
    ran: int          # written by this call
    seconds: float
    where: str

    @property
    def rate(self) -> float:
        return self.ran / self.seconds if self.seconds > 0 else 0.0


def campaign_record(campaign: str, task: Task, result: Result) -> Dict[str, Any]:
    """``experiment.run_record`` with the campaign's name and the setting's name after the
    preset: the key fields (case, algorithm, setting, seed) are all in every record."""
    out: Dict[str, Any] = {"campaign": campaign}
    for k, v in run_record(task.case, result, task.setting.preset).items():
        out[k] = v
        if k == "preset":
            out["setting"] = task.setting.name
    return out


def _without_bulk(record: Dict[str, Any]) -> Dict[str, Any]:
    """What resuming needs of a finished run: all but its path and history, which are most of
    its size (the soak test, bench/soak_campaign.py, saw a resumed client hold 20 kB a run)."""
    return {k: v for k, v in record.items() if k not in ("path", "history")}


def run_chunk(grid: Grid, task: Task, campaign: str) -> List[Dict[str, Any]]:
    """One task, wherever it runs: the records of its seeds. One C++ thread per task: the
    thread pool or the Dask worker's threads are the parallelism."""
    s = task.setting
    results = plan_many(grid, task.case.start, task.case.goal, task.algorithm, list(task.seeds), workers=1,
                        diagonal=task.case.diagonal, preset=s.preset, reference=task.reference,
                        **s.params)  # type: ignore[arg-type]
    return [campaign_record(campaign, task, r) for r in results]


def run_campaign(campaign: Campaign, out: Path, scheduler: Optional[str] = None, workers: Optional[int] = None,
                 progress: bool = True, on_chunk: Optional[Callable[[int, int], None]] = None) -> RunStats:
    """Run what ``out/runs.jsonl`` does not hold yet: on ``workers`` local threads (default
    every core) or, given a ``scheduler`` address, on that Dask cluster. ``on_chunk(done,
    total)`` is called after each chunk is on disk."""
    if scheduler:
        _dask()  # fail before touching DIR
    hold = _test_hold()
    out.mkdir(parents=True, exist_ok=True)
    threads = workers or os.cpu_count() or 1
    where = f"Dask cluster {scheduler}" if scheduler else f"{threads} local thread{'s' * (threads > 1)}"
    with RunLog(out / RUNS, run_key, keep=_without_bulk) as log:
        if log.dropped_tail:
            print(f"acoga: {log.path}: dropped a partial last line ({log.dropped_tail} bytes) left by a "
                  "killed writer; its runs run again", file=sys.stderr)
        check_records(campaign, log.records, str(log.path))
        log.records = []  # checked: from here on only their keys are needed
        done_before = len(log.keys)
        tasks = campaign.tasks(set(log.keys))
        todo = sum(len(t.seeds) for t in tasks)
        print(f"acoga: campaign {campaign.name!r}: {campaign.runs} runs, {done_before} done, {todo} to run "
              f"in {len(tasks)} tasks on {where}", file=sys.stderr)
        bar = progress_bar(todo, campaign.name, enabled=progress and todo > 0)
        ran = 0

        def consume(records: List[Dict[str, Any]]) -> None:
            nonlocal ran
            new = log.append(records)  # a chunk Dask delivered twice writes nothing the second time
            ran += len(new)
            bar.update(len(new))
            if on_chunk is not None:
                on_chunk(len(log.keys), campaign.runs)
            if hold is not None:
                hold(len(log.keys), log.path)

        t0 = time.perf_counter()
        try:
            if tasks and scheduler:
                _run_dask(campaign, tasks, scheduler, consume)
            elif tasks:
                _run_local(campaign, tasks, threads, consume)
        except KeyboardInterrupt:
            bar.close()
            print(f"acoga: {len(log.keys)} of {campaign.runs} runs are in {log.path}; the same command resumes",
                  file=sys.stderr)
            raise
        finally:
            bar.close()
        return RunStats(campaign.runs, done_before, ran, time.perf_counter() - t0, where)


def _test_hold() -> Optional[Callable[[int, Path], None]]:
    """The test hook of the module's docstring, or None when ACOGA_TEST_HOLD_AFTER is unset."""
    after = os.environ.get(TEST_HOLD_AFTER)
    if not after:
        return None
    try:
        n = int(after)
    except ValueError:
        raise Error(f"{TEST_HOLD_AFTER}={after!r}: expected a number of runs") from None

    def hold(done: int, path: Path) -> None:
        if done < n:
            return
        print(f"acoga: test hold: {done} runs in {path}; waiting for a signal", file=sys.stderr, flush=True)
        while True:  # short sleeps, not one blocking call: a signal is acted on whichever thread got it
            time.sleep(0.01)

    return hold


def _run_local(campaign: Campaign, tasks: Sequence[Task], threads: int, consume: Consume) -> None:
    with concurrent.futures.ThreadPoolExecutor(max_workers=threads, thread_name_prefix="acoga") as pool:
        futures = [pool.submit(run_chunk, campaign.grids[t.case.id], t, campaign.name) for t in tasks]
        try:
            for f in concurrent.futures.as_completed(futures):
                consume(f.result())
        finally:
            for f in futures:  # after an error or Ctrl-C, start nothing more
                f.cancel()


def _grid(grid: Grid) -> Grid:
    return grid


def worker_version() -> str:
    return __version__


def _dask() -> Any:
    """dask.distributed, imported only for a cluster: a single machine needs no Dask."""
    try:
        import distributed
        import distributed.scheduler
    except ImportError:
        raise Error("--scheduler needs dask.distributed: pip install 'acoga[dask]'") from None
    return distributed


def _run_dask(campaign: Campaign, tasks: Sequence[Task], address: str, consume: Consume) -> None:
    distributed = _dask()
    Client, as_completed, KilledWorker = distributed.Client, distributed.as_completed, distributed.scheduler.KilledWorker
    with Client(address, timeout="30s", set_as_default=False) as client:
        _check_workers(client, address)
        # Each map goes to the cluster once, as a task of its own rather than scattered data:
        # the scheduler can recompute a task whose result was on a lost worker, not scattered data.
        # Workers then need no shared file system, only acoga.
        grids: Dict[int, Any] = {}
        for g in campaign.grids.values():
            if id(g) not in grids:
                grids[id(g)] = client.submit(_grid, g, pure=False)
        futures = [client.submit(run_chunk, grids[id(campaign.grids[t.case.id])], t, campaign.name, pure=False)
                   for t in tasks]
        pending = as_completed(futures, with_results=True, loop=client.loop)
        del futures  # as_completed holds each future until it is done; then its result can go
        try:
            for _future, outcome in pending:
                consume(task_records(outcome, address, KilledWorker))
        except KilledWorker as e:  # as_completed raises an erred task's error (the soak met this one)
            raise RuntimeError(_killed_worker_message(e)) from None
        finally:
            client.cancel(list(pending.futures) + list(grids.values()))


def _killed_worker_message(error: object) -> str:
    why = " ".join(str(error).split())
    return (f"a task was running on each of the workers that died under it, and the scheduler gave it up ({why}); "
            "the runs written so far are kept: the same command resumes (where workers die this often for "
            "reasons of their own, raise the scheduler's distributed.scheduler.allowed-failures)")


def task_records(outcome: Any, address: str, killed_worker: type) -> List[Dict[str, Any]]:
    """The records of a finished task, from what ``as_completed(with_results=True)`` gave. Judged
    by the outcome, not by ``future.status``: a worker lost after its result was gathered sends
    the future back to pending, though the result in hand is good (the soak test,
    bench/soak_campaign.py, found campaigns stopped that way as "lost the cluster")."""
    if isinstance(outcome, list):
        return outcome
    # An erred task comes as (type, exception, traceback); a cancelled one (the scheduler is
    # gone) as its CancelledError.
    error = outcome[1] if isinstance(outcome, tuple) and len(outcome) == 3 else outcome
    if isinstance(error, killed_worker):
        raise RuntimeError(_killed_worker_message(error))
    if isinstance(error, BaseException) and not isinstance(error, (asyncio.CancelledError,
                                                                   concurrent.futures.CancelledError)):
        raise error
    why = " ".join(str(error).split())  # one line: Dask's message has several
    raise RuntimeError(f"lost the Dask cluster {address} ({type(error).__name__}: {why}); "
                       "the runs written so far are kept: the same command resumes")


def _check_workers(client: Any, address: str) -> None:
    """Every worker must run the same acoga as this client, or the runs would differ."""
    try:
        versions = client.run(worker_version)
    except Exception as e:  # a worker that cannot import acoga fails to unpickle the call
        raise Error(f"the workers of {address} cannot run acoga ({type(e).__name__}: {e}); "
                    "install it in their environment") from None
    wrong = {w: v for w, v in versions.items() if v != __version__}
    if wrong:
        w, v = next(iter(wrong.items()))
        raise Error(f"worker {w} runs acoga {v}, this client {__version__}: results would differ")
    if not versions:
        print(f"acoga: no workers at {address} yet; the tasks wait for them", file=sys.stderr)
