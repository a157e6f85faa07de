"""The documented defaults reach the optimum where published ant-colony code does not: the
classic 20 x 20 map of the textbook MATLAB code (aco20_weilei001_118obst, top-left to
bottom-right), on which that code never found the optimum 34.3848 in our runs (see
bench/param_study.md). A change that breaks the defaults fails here."""

import numpy as np
import pytest

import acoga
from conftest import BENCHMARKS


@pytest.mark.parametrize("rule, optimum", [("always", 34.3848), ("only_when_no_obstacle", 37.8995)])
def test_defaults_reach_the_optimum_on_the_textbook_20x20_map(rule, optimum):
    g = acoga.Grid.from_array(np.loadtxt(BENCHMARKS / "small" / "aco20_weilei001_118obst.txt"))
    start, goal = g.serial(0, 19), g.serial(19, 0)
    for r in acoga.plan_many(g, start, goal, "aca-ga", [0, 1, 2, 3, 4], diagonal=rule):
        assert r.optimal_length == pytest.approx(optimum, abs=1e-4)
        assert r.length == pytest.approx(r.optimal_length, abs=1e-9), f"seed {r.seed}"
