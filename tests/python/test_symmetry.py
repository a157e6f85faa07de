"""A planner's answer does not depend on which way the map faces.

Under each of the 8 symmetries of the square (start and goal carried along) every planner's
share of runs that reach c* must agree with the original map's, on the thesis's six cases and the
classic 20 x 20 map, under both presets: 7 cases x 2 presets x 4 planners x 7 symmetries = 392
two-proportion z tests on N = 200 seeds each, Holm-corrected to a family-wise level of 1 %.
Each preset runs 30 iterations of its 40 ants (or individuals); where that reaches c* too often
(or too rarely) for a proportion to tell anything, the colony is made smaller and shorter, rung
by rung, until the original's success rate lies in [15, 85] %; where no rung gets there the
lengths are compared by a Mann-Whitney rank test instead.

What it detects: at p = 0.5 and N = 200 a difference of 0.05 * z is z standard errors; Holm's
smallest threshold (1 % / 392) is z = 3.84, so a difference of 19 points is flagged when it
shows at its expected size, and one of 24 points with 80 % power. The bias this test was written
for (ties broken by direction order: map01 under the thesis preset 92 % -> 2 % when mirrored)
is over 20 standard errors. Seeds are fixed: the outcome is the same on every run.
"""

import numpy as np
import pytest

import acoga
from acoga.experiments.stats import holm, mann_whitney, two_proportion_z
from acoga.experiments.symmetry import SYMMETRIES, transformed_problem

from conftest import BENCHMARKS

N = 200
ALPHA = 0.01
# (ants or GA population, iterations): from the preset's 40 for 30 iterations down to one for one.
RUNGS = [(40, 30), (40, 10), (20, 5), (10, 3), (5, 2), (3, 1), (2, 1), (1, 1)]


def cases():
    out = [(c.id, c.grid(), c.start, c.goal, c.diagonal) for c in acoga.load_cases()]
    g = acoga.Grid.from_array(np.loadtxt(BENCHMARKS / "small" / "aco20_classic_112obst.txt"))
    out.append(("aco20_classic", g, g.serial(0, 19), g.serial(19, 0), "always"))
    return out


def rung_params(rung):
    ants, iterations = rung
    return {"ants": ants, "population": max(ants, 2), "iterations": iterations,
            "generations": min(20, iterations)}


def at_optimum(results):
    return np.array([bool(r.path) and r.length <= r.optimal_length * (1 + 1e-9) for r in results])


def lengths(results):
    return [r.length if r.path else np.inf for r in results]


def comparisons(problems, presets=("default", "thesis"), algorithms=acoga.ALGORITHMS, extra=None):
    """(label, p) for every planner, case, preset and symmetry; `extra` parameters on top of each rung's."""
    out = []
    for name, grid, start, goal, rule in problems:
        for preset in presets:
            for algorithm in algorithms:
                def runs(g, s, t, params):
                    return acoga.plan_many(g, s, t, algorithm, N, workers=2, diagonal=rule, preset=preset,
                                           **params, **(extra or {}))

                for rung in RUNGS:
                    params = rung_params(rung)
                    original = runs(grid, start, goal, params)
                    rate = at_optimum(original).mean()
                    if 0.15 <= rate <= 0.85:
                        break
                for symmetry in list(SYMMETRIES)[1:]:
                    g, s, t = transformed_problem(grid, start, goal, symmetry)
                    turned = runs(g, s, t, params)
                    assert turned[0].optimal_length == pytest.approx(original[0].optimal_length, abs=1e-9)
                    if 0.15 <= rate <= 0.85:
                        a, b = at_optimum(original), at_optimum(turned)
                        _, p = two_proportion_z(int(a.sum()), N, int(b.sum()), N)
                        detail = f"at c*: {a.mean():.0%} vs {b.mean():.0%}"
                    else:
                        _, p = mann_whitney(lengths(original), lengths(turned))
                        detail = f"median length {np.median(lengths(original)):.4f} vs {np.median(lengths(turned)):.4f}"
                    out.append((f"{name} {preset} {algorithm} {symmetry} {rung}: {detail}", p))
    return out


def rejected(results):
    return [f"{label} (p = {p:.2g})" for (label, p), r in zip(results, holm([p for _, p in results], ALPHA)) if r]


def test_no_planner_depends_on_the_maps_orientation():
    results = comparisons(cases())
    assert len(results) == 7 * 2 * len(acoga.ALGORITHMS) * 7
    assert not rejected(results), "orientation changes the results:\n" + "\n".join(rejected(results))


def test_relay_does_not_depend_on_the_maps_orientation():
    """Relay cuts a path into legs by their places along it and plans each again; by default only
    paths of more than 256 moves are relayed, none on the maps above. With legs of 6 moves every
    colony's best path on the 20 x 20 map is: 3 colonies x 7 symmetries = 21 tests, the same
    rungs and tests as above, Holm-corrected to 1 %."""
    aco20 = [c for c in cases() if c[0] == "aco20_classic"]
    results = comparisons(aco20, presets=("default",), algorithms=("aca", "aca-ga", "ga-aca"), extra={"relay": 6})
    assert len(results) == 3 * 7
    assert not rejected(results), "orientation changes relayed results:\n" + "\n".join(rejected(results))


def test_the_symmetries_carry_start_and_goal_along():
    g = acoga.Grid.from_array(np.array([[0, 0, 1], [0, 0, 0]]))  # 3 x 2, obstacle top-right
    blocked = g.size  # serial 6: (2, 1), the top-right cell
    for symmetry in SYMMETRIES:
        h, s, t = transformed_problem(g, 1, 3, symmetry)
        assert sorted((h.width, h.height)) == [2, 3] and h.obstacle_count == 1
        assert acoga.shortest_path(h, s, t)[0] == pytest.approx(acoga.shortest_path(g, 1, 3)[0])
        free = [x for x in range(1, h.size + 1) if h.is_free(x)]
        assert len(free) == 5 and s in free and t in free
    h, s, t = transformed_problem(g, 1, 3, "mirror_lr")
    assert (s, t, h.is_free(4)) == (3, 1, False)  # bottom row reversed; the obstacle now top-left
    h, s, t = transformed_problem(g, 1, blocked - 1, "rot180")
    assert (s, t) == (6, 2)
