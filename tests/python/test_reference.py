"""The reference A* is optional and timed apart: reference=False in every entry point."""
import math

import pytest

import acoga
from acoga import Grid, plan, plan_many
from acoga.experiments.campaign import load_campaign
from acoga.experiments.campaign_run import run_chunk
from acoga.experiments.experiment import Case, run_experiment

from campaign_util import write_campaign

QUICK = dict(ants=6, iterations=6, population=6, generations=3, stall=0)


def unknown(value):
    """NaN, as a record has it: a float, or None where the record writes JSON."""
    return value is None or math.isnan(value)


@pytest.fixture(scope="module")
def map03():
    from conftest import REPO

    return Grid.from_file(REPO / "maps" / "map03.map")


@pytest.fixture(scope="module")
def walled():
    # A wall down the middle: the right half cannot be reached from the left.
    return Grid.from_array([[0, 0, 1, 0, 0]] * 4)


def test_without_a_reference_the_run_is_the_same_and_c_star_is_nan(map03):
    for algorithm in acoga.ALGORITHMS:
        on = plan(map03, 1, 100, algorithm, seed=3, diagonal="always", **QUICK)
        off = plan(map03, 1, 100, algorithm, seed=3, diagonal="always", reference=False, **QUICK)
        assert list(on.path) == list(off.path) and on.length == off.length, algorithm
        assert list(on.history["best"]) == list(off.history["best"])
        assert math.isfinite(on.optimal_length) and math.isfinite(on.gap)
        assert math.isnan(off.optimal_length) and math.isnan(off.gap)
        assert on.reference_seconds >= 0 and off.reference_seconds == off.reference_cpu_seconds == 0
        assert off.to_dict()["reference_seconds"] == 0


def test_without_a_reference_an_unreachable_goal_is_still_told(walled):
    start, goal = walled.serial(0, 0), walled.serial(4, 3)
    for algorithm in acoga.ALGORITHMS:
        r = plan(walled, start, goal, algorithm, reference=False, **QUICK)
        assert r.status == acoga.Status.UNREACHABLE and list(r.path) == []
        assert math.isnan(r.optimal_length)
    many = plan_many(walled, start, goal, "aca", 3, workers=2, reference=False, **QUICK)
    assert [r.status for r in many] == ["unreachable"] * 3
    # ... and a reachable goal on the same grid plans (the labels are the grid's, kept).
    assert plan(walled, start, walled.serial(1, 3), "aca", reference=False, **QUICK).status == "solved"


def test_plan_many_without_a_reference_is_plan_seed_by_seed(map03):
    many = plan_many(map03, 1, 100, "aca-ga", [4, 5, 6], workers=2, diagonal="always", reference=False, **QUICK)
    for seed, r in zip([4, 5, 6], many):
        one = plan(map03, 1, 100, "aca-ga", seed=seed, diagonal="always", reference=False, **QUICK)
        assert list(r.path) == list(one.path) and math.isnan(r.optimal_length)
    with_ref = plan_many(map03, 1, 100, "aca-ga", [4, 5, 6], workers=2, diagonal="always", **QUICK)
    # One A* for the call: each run gives the same reference time.
    assert len({r.reference_seconds for r in with_ref}) == 1


def test_experiment_and_campaign_take_reference(tmp_path, map03):
    from conftest import REPO

    case = Case("map03", REPO / "maps" / "map03.map", 1, 100, "always")
    exp = run_experiment(case, ["aca"], runs=2, progress=False, reference=False, **QUICK)
    assert exp.records and all(unknown(r["optimal_length"]) for r in exp.records)
    p = write_campaign(tmp_path, seeds=2)
    assert load_campaign(p).reference is True
    p.write_text(p.read_text().replace("chunk = 2", "chunk = 2\nreference = false"))
    c = load_campaign(p)
    records = run_chunk(c.grids[c.cases[0].id], c.tasks(set())[0], c.name)
    assert records and all(unknown(r["optimal_length"]) for r in records)
    p.write_text(p.read_text().replace("reference = false", "reference = 1"))
    with pytest.raises(acoga.Error, match=r"reference: expected true"):
        load_campaign(p)


def test_the_cli_plans_without_a_reference():
    import subprocess
    import sys

    from conftest import HANG_SECONDS, REPO

    out = subprocess.run([sys.executable, "-m", "acoga", "plan", str(REPO / "maps" / "map03.map"), "--diagonal",
                          "always", "--no-reference", "--param", "iterations=5"],
                         capture_output=True, text=True, timeout=HANG_SECONDS)
    assert out.returncode == 0, out.stderr
    assert "no reference A* (--no-reference): no optimum or gap" in out.stdout
