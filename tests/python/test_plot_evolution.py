"""plot_evolution over runs that stop at different iterations, and with planners that never
arrived."""

import math

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from acoga.plots import plot_evolution  # noqa: E402


def run(best, mean=None):
    finite = [b for b in best if b is not None]
    return {"length": finite[-1] if finite else None, "history": {"best": best, "mean": mean or best}}


def notes(fig):
    return [t.get_text() for t in fig.texts if t.get_text()]  # the empty suptitle aside


def lines(ax):
    return {line.get_label(): np.asarray(line.get_ydata(), dtype=float) for line in ax.get_lines()}


def test_each_run_s_last_best_is_carried_to_the_longest_history():
    # Three runs stopped after 2, 3 and 5 iterations (stall): the best-so-far panel runs to 5,
    # each stopped run holding its last best; the mean panel counts a run only while it ran.
    recs = {"aca": [run([20.0, 14.0]), run([18.0, 16.0, 12.0]), run([30.0, 25.0, 20.0, 15.0, 10.0])]}
    fig = plot_evolution(recs, optimum=10.0)
    best, mean = lines(fig.axes[0])["ACA"], lines(fig.axes[1])["ACA"]
    assert len(best) == len(mean) == 5
    assert best.tolist() == [20.0, 16.0, 14.0, 14.0, 12.0]  # medians of (20,18,30) ... (14,12,10)
    assert mean[3:].tolist() == [15.0, 10.0]                 # only the run still going
    assert notes(fig) == []


def test_planners_that_never_arrived_are_named_not_dropped():
    recs = {"ga": [run([12.0, 11.0])], "aca": [run([None, None]), run([None])], "aca-ga": [run([None, None])]}
    fig = plot_evolution(recs)
    assert set(lines(fig.axes[0])) == {"GA"}
    assert notes(fig) == ["never arrived: ACA, ACA-GA"]
    assert [t.get_text() for t in fig.axes[0].get_legend().get_texts()] == ["GA"]


def test_a_run_that_arrives_late_counts_from_its_first_path():
    recs = {"sa": [run([None, None, 9.0]), run([8.0, 8.0, 8.0])]}
    best = lines(plot_evolution(recs).axes[0])["SA"]
    assert best[:2].tolist() == [8.0, 8.0] and best[2] == pytest.approx(8.5) and not math.isnan(best[2])
