"""The performance indexes on hand-made histories with known answers."""

import math
from pathlib import Path

import numpy as np
import pytest

from acoga.experiments.indexes import arrival_share, convergence_iteration, optimum_found_iteration, smoothed, summarize

NAN = float("nan")


def test_smoothed_is_a_trailing_moving_average_that_respects_gaps():
    np.testing.assert_allclose(smoothed([2, 4, 6, 8], 2), [2, 3, 5, 7])
    s = smoothed([1, NAN, 3, 5, 7], 2)
    assert math.isnan(s[1]) and math.isnan(s[2])
    np.testing.assert_allclose(s[[0, 3, 4]], [1, 4, 6])


def test_convergence_of_a_step_down():
    # 20 for ten iterations, then 10 for ever: with window 1 the band starts at iteration 11.
    mean = [20.0] * 10 + [10.0] * 30
    assert convergence_iteration(mean, tol=0.05, window=1) == 11
    # With window 5 the average is within 5 % of 10 once the last 20 has left the window.
    assert convergence_iteration(mean, tol=0.05, window=5) == 15
    # Flat from the start: converged at iteration 1.
    assert convergence_iteration([7.0] * 12) == 1


def test_noise_inside_the_band_still_converges_and_a_late_jump_resets_it():
    rng = np.random.default_rng(0)
    noisy = list(30 - 15 * (1 - np.exp(-np.arange(60) / 5)) + rng.normal(0, 0.2, 60))
    c = convergence_iteration(noisy, tol=0.05, window=5)
    assert c is not None and 10 < c < 30
    jumped = [10.0] * 50 + [20.0] * 3 + [10.0] * 20
    assert convergence_iteration(jumped, tol=0.05, window=1) == 54


def test_iterations_without_arrivals():
    assert convergence_iteration([NAN] * 10) is None
    assert convergence_iteration([10.0] * 20 + [NAN], window=3) is None
    assert convergence_iteration([NAN, NAN] + [10.0] * 20, window=3) == 5
    assert convergence_iteration([]) is None
    with pytest.raises(ValueError):
        convergence_iteration([1.0], tol=-1)


def test_optimum_found_iteration():
    assert optimum_found_iteration([math.inf, 16.0, 14.4853, 14.4853], 14.4853) == 3
    assert optimum_found_iteration([16.0, 15.0], 14.4853) is None
    assert optimum_found_iteration([14.48528137423857 * (1 + 1e-12)], 14.48528137423857) == 1


def _record(best, mean, length, seconds=1.0, ants=10, arrived=None):
    n = len(best)
    return {"optimal_length": 10.0, "length": length, "seconds": seconds, "ants": ants,
            "history": {"best": best, "mean": mean, "arrived": arrived if arrived is not None else [ants] * n}}


def test_summarize_on_known_runs_including_one_that_never_reaches_the_optimum():
    runs = [
        _record([12.0, 10.0, 10.0, 10.0], [14.0, 10.0, 10.0, 10.0], 10.0, seconds=2.0),   # found at 2
        _record([11.0, 11.0, 10.0, 10.0], [13.0, 12.0, 10.0, 10.0], 10.0, seconds=4.0),   # found at 3
        _record([None, 12.0, 12.0, 12.0], [None, 12.0, 12.0, 12.0], 12.0, seconds=2.0, arrived=[0, 10, 10, 10]),
    ]
    s = summarize(runs, tol=0.0, window=1)
    assert s["runs"] == 3
    assert s["best_length"] == 10.0 and s["worst_length"] == 12.0
    assert s["best_pct"] == pytest.approx(0.0)                        # E_O: c_b = c*
    assert s["robustness_pct"] == pytest.approx(100 * (32 / 3 - 10) / 10)  # E_R: c_a = 32/3
    assert s["success_rate"] == pytest.approx(200 / 3)
    assert s["optimum_found_iteration"]["median"] == 2.5
    # Convergence (window 1, tol 0): iterations 2, 3 and 2; E_T = median(I_a) T0 / I_max.
    assert s["convergence_iteration"]["median"] == 2.0
    t0 = (2 / 4 + 4 / 4 + 2 / 4) / 3
    assert s["seconds_per_iteration"] == pytest.approx(t0)
    assert s["timing_pct"] == pytest.approx(100 * 2.0 * t0 / 4)
    assert s["arrival_rate"] == pytest.approx(100 * (1 + 1 + 0.75) / 3)
    assert s["std_length"] == pytest.approx(np.std([10, 10, 12]))


def test_summarize_when_no_run_finds_a_path():
    runs = [_record([None, None], [None, None], None, arrived=[0, 0]) for _ in range(2)]
    s = summarize(runs)
    assert s["success_rate"] == 0 and s["solved_rate"] == 0
    assert math.isinf(s["best_pct"]) and math.isinf(s["robustness_pct"])
    assert s["optimum_found_iteration"]["median"] is None
    assert s["convergence_iteration"]["median"] is None
    assert s["timing_pct"] == pytest.approx(100 * 2 * 1.0 / 2 / 2)  # I_a = I_max when not converged
    with pytest.raises(ValueError):
        summarize([])


def test_ga_aca_counts_over_its_colony_with_the_whole_run_beside():
    # 3 GA generations, then 4 colony iterations: the colony itself reaches c* = 10 at its 2nd.
    rec = {"optimal_length": 10.0, "length": 10.0, "seconds": 1.0, "cpu_seconds": 0.7, "ants": 10,
           "ga_generations": 3,
           "history": {"best": [12.0, 11.0, 11.0, 11.0, 10.0, 10.0, 10.0],
                       "iteration_best": [12.0, 11.0, 11.0, 12.0, 10.0, 11.0, 10.0],
                       "mean": [14.0, 13.0, 12.0, 12.0, 10.0, 10.0, 10.0],
                       "arrived": [10] * 7, "phase": [0, 0, 0, 1, 1, 1, 1]}}
    s = summarize([rec], window=1)
    assert s["optimum_found_iteration"]["median"] == 2 and s["optimum_found_iteration_run"]["median"] == 5
    assert s["convergence_iteration"]["median"] == 2 and s["convergence_iteration_run"]["median"] == 5
    assert s["iterations"] == 4 and s["iterations_run"] == 7
    assert s["optimum_convergence_iteration"]["median"] == 2 and s["converged_to_optimum_rate"] == 100
    # E_T = I_a T0 / I_max over the colony, T0 from CPU time: 2 * (0.7 / 7) / 4.
    assert s["timing_pct"] == pytest.approx(100 * 2 * 0.1 / 4)


def test_a_run_that_stabilises_away_from_the_optimum_never_converges_to_it():
    rec = {"optimal_length": 10.0, "length": 10.0, "seconds": 1.0, "ants": 10, "ga_generations": 0,
           "history": {"best": [10.0] * 6, "iteration_best": [10.0] * 6, "mean": [20.0, 13.0, 13.0, 13.0, 13.0, 13.0],
                       "arrived": [10] * 6, "phase": [1] * 6}}
    s = summarize([rec], window=1)
    assert s["convergence_iteration"]["median"] == 2  # the mean stopped moving at 13 ...
    assert s["optimum_convergence_iteration"]["median"] is None and s["converged_to_optimum_rate"] == 0  # ... not at 10


def test_arrival_share_counts_each_phase_over_its_own_walkers():
    """GA-ACA's GA rows arrive with the population (40), its colony rows with the ants (20): each
    row is a share of its own phase's walkers, never 40 of 20."""
    import acoga

    grid = acoga.Grid.from_file(str(Path(__file__).resolve().parents[2] / "maps" / "map04.map"))
    record = acoga.plan(grid, 1, 100, "ga-aca", seed=0, diagonal="always", ants=20, population=40).to_dict()
    h = record["history"]
    assert 0 in h["phase"] and 1 in h["phase"]  # both phases ran
    expected = np.mean([a / (40 if ph == 0 else 20) for a, ph in zip(h["arrived"], h["phase"])])
    assert arrival_share(record) == pytest.approx(expected)
    assert 0 < arrival_share(record) <= 1
    assert summarize([record])["arrival_rate"] <= 100
    # Without the phase column, the first ga_generations rows are the GA's.
    old = {**record, "history": {k: v for k, v in h.items() if k != "phase"}}
    assert arrival_share(old) == pytest.approx(expected)
