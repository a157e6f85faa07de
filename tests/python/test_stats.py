"""The statistics the symmetry test and the report's verdicts rest on, against values worked by hand."""

import math

import numpy as np
import pytest

from acoga.experiments.claims import CONFIRMED, CONTRADICTED, INCONCLUSIVE, Claim, Runs, judge
from acoga.experiments.stats import bootstrap_interval, holm, mann_whitney, two_proportion_z


def test_two_proportion_z():
    z, p = two_proportion_z(92, 100, 2, 100)  # the direction bias on map01: 92 % against 2 %
    assert z == pytest.approx(0.90 / math.sqrt(0.47 * 0.53 * 0.02)) and p < 1e-30
    assert two_proportion_z(50, 100, 50, 100) == (0.0, 1.0)
    assert two_proportion_z(100, 100, 100, 100) == (0.0, 1.0)  # no variance: no evidence


def test_mann_whitney_with_and_without_ties():
    z, p = mann_whitney([1, 2, 3], [4, 5, 6])  # U = 0, mean 4.5, variance 9 * 7 / 12
    assert z == pytest.approx(-4.5 / math.sqrt(5.25)) and p == pytest.approx(0.0495, abs=1e-4)
    assert mann_whitney([1, 1, 1], [1, 1, 1]) == (0.0, 1.0)
    z, _ = mann_whitney([1, 2, math.inf], [1, 2, 2])  # no path ranks last
    assert z > 0


def test_holm_steps_down_and_stops():
    assert holm([0.01, 0.04, 0.03], 0.05) == [True, False, False]
    assert holm([0.01, 0.02, 0.03], 0.06) == [True, True, True]


def test_bootstrap_interval_of_a_share_holds_it():
    lo, hi = bootstrap_interval([[0] * 50 + [1] * 50], lambda x: x.mean(axis=-1))
    assert 0.38 < lo < 0.45 and 0.55 < hi < 0.62
    assert bootstrap_interval([[1] * 20], lambda x: x.mean(axis=-1)) == (1.0, 1.0)


def runs(gaps, at_optimum, stable=None, seconds=1e-3):
    n = len(gaps)
    return Runs(10.0, np.asarray(gaps, dtype=float), np.asarray(at_optimum, dtype=float),
                np.asarray(stable if stable is not None else [50] * n, dtype=float), np.full(n, 100.0),
                np.full(n, seconds))


def test_judge_gives_all_three_verdicts():
    lower = Claim("map", "A is more robust than B", "lower", ("a",), ("b",), "E_R")
    rng = np.random.default_rng(0)
    good, bad = rng.uniform(0, 0.02, 100), rng.uniform(0.05, 0.08, 100)
    assert judge(lower, {"a": runs(good, good == 0), "b": runs(bad, bad == 0)}).verdict == CONFIRMED
    assert judge(lower, {"a": runs(bad, bad == 0), "b": runs(good, good == 0)}).verdict == CONTRADICTED
    same = rng.uniform(0, 0.05, 100)
    assert judge(lower, {"a": runs(same, same == 0), "b": runs(same[::-1], same == 0)}).verdict == INCONCLUSIVE
    zeros = np.zeros(100)
    assert judge(lower, {"a": runs(zeros, zeros + 1), "b": runs(zeros, zeros + 1)}).verdict == INCONCLUSIVE  # a tie
    finds = Claim("map", "A finds c* and B does not", "finds", ("a",), ("b",))
    some = (np.arange(100) < 30).astype(float)
    assert judge(finds, {"a": runs(zeros, some), "b": runs(zeros + 0.1, zeros)}).verdict == CONFIRMED
    assert judge(finds, {"a": runs(zeros, some), "b": runs(zeros, some)}).verdict == CONTRADICTED
    assert judge(finds, {"a": runs(zeros + 0.1, zeros), "b": runs(zeros + 0.1, zeros)}).verdict == CONTRADICTED
