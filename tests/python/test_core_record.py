"""The compiled core's run record, parameter text and pheromone view (acoga._core directly)."""
import math

import numpy as np
import pytest

from acoga import _core

QUICK = {"ants": 6, "iterations": 4, "population": 6, "generations": 3}
OPEN = "type octile\nheight 4\nwidth 5\nmap\n.....\n.....\n.....\n.....\n"


@pytest.fixture(scope="module")
def grid():
    return _core.parse_map(OPEN)


def run(grid, algorithm="ga-aca", start=1, goal=20, keep=False, **params):
    return _core.plan(grid, start, goal, algorithm, 7, "always", "default", {**QUICK, **params}, keep)


def test_record_fields_in_order(grid):
    names = [p["name"] for p in _core.param_specs()]
    assert list(run(grid).record()) == (
        ["seed", "diagonal"] + [f"param_{n}" for n in names]
        + ["status", "length", "optimal_length", "found_iteration", "iterations", "ga_generations", "ants",
           "ant_steps", "walks", "walk_steps", "walks_cut", "seconds", "cpu_seconds", "reference_seconds",
           "reference_cpu_seconds", "stopped_by"])


def test_record_values_are_the_results(grid):
    r = run(grid, pheromone="mmas")
    rec = r.record()
    assert rec["seed"] == 7 and rec["diagonal"] == "always" and rec["status"] == "solved"
    assert rec["param_ants"] == 6 and type(rec["param_ants"]) is int
    assert rec["param_beta"] == 5.0 and type(rec["param_beta"]) is float
    assert rec["param_pheromone"] == "mmas"
    assert rec["length"] == r.length and rec["optimal_length"] == r.optimal_length
    assert rec["iterations"] == len(r.history()["best"]) == QUICK["iterations"] + QUICK["generations"]
    for k in ("found_iteration", "ga_generations", "ants", "ant_steps", "walks", "walk_steps", "walks_cut", "seconds"):
        assert rec[k] == getattr(r, k), k


def test_record_has_none_for_non_finite_numbers():
    walled = _core.parse_map("type octile\nheight 1\nwidth 3\nmap\n.@.\n")
    rec = run(walled, "aca", 1, 3).record()
    assert rec["status"] == "unreachable" and rec["length"] is None and rec["optimal_length"] is None
    assert rec["iterations"] == 0
    assert all(not isinstance(v, float) or math.isfinite(v) for v in rec.values())


def test_parse_param_types_text_as_the_table_does():
    assert _core.parse_param("ants", "12") == 12 and type(_core.parse_param("ants", "12")) is int
    assert type(_core.parse_param("beta", "2")) is float
    assert _core.parse_param("q0", "0.25") == 0.25
    assert _core.parse_param("dead_end", "drop") == "drop"


@pytest.mark.parametrize("name, text, message", [
    ("betta", "1", "unknown parameter 'betta'"),
    ("rho", "1.5", "parameter 'rho' = 1.5 is out of range [0, 1]"),
    ("ants", "1e3", "parameter 'ants' must be a whole number, got '1e3'"),
    ("rho", "half", "parameter 'rho' must be a finite number, got 'half'"),
    ("dead_end", "die", "parameter 'dead_end' must be one of: drop, backtrack, share (got 'die')"),
])
def test_parse_param_errors_are_the_tables(name, text, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)").replace("[", r"\[")):
        _core.parse_param(name, text)


def test_pheromone_is_a_read_only_view_without_a_copy(grid):
    r = run(grid, "aca", keep=True)
    a, b = r.pheromone(), r.pheromone()
    assert a.shape == (20, 8) and a.dtype == np.float64 and not a.flags.writeable
    assert np.shares_memory(a, b) and a.base is r
    with pytest.raises(ValueError):
        a[0, 0] = 1.0
    assert run(grid, "aca").pheromone() is None and run(grid, "ga", keep=True).pheromone() is None
