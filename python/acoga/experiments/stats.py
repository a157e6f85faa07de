"""The few tests acoga's conclusions rest on, in plain numpy: a two-proportion z test, the
Mann-Whitney rank test (normal approximation with the tie correction), Holm's correction for
many comparisons, and bootstrap intervals over seeds. Fixed seeds make every result repeatable."""

from __future__ import annotations

import math
from typing import Callable, List, Sequence, Tuple, Union

import numpy as np

Values = Union[Sequence[float], np.ndarray]


def normal_two_sided_p(z: float) -> float:
    return math.erfc(abs(z) / math.sqrt(2))


def two_proportion_z(successes_a: int, n_a: int, successes_b: int, n_b: int) -> Tuple[float, float]:
    """(z, two-sided p) for equal success rates, with the pooled standard error; p = 1 when
    both samples are all successes or all failures (no evidence of a difference)."""
    p = (successes_a + successes_b) / (n_a + n_b)
    se = math.sqrt(p * (1 - p) * (1 / n_a + 1 / n_b))
    if se == 0:
        return 0.0, 1.0
    z = (successes_a / n_a - successes_b / n_b) / se
    return z, normal_two_sided_p(z)


def mann_whitney(a: Values, b: Values) -> Tuple[float, float]:
    """(z, two-sided p) of the Mann-Whitney U test that ``a`` and ``b`` come from one
    distribution; infinite values (no path) rank last, ties take their mean rank."""
    x, y = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    n1, n2 = len(x), len(y)
    both = np.concatenate([x, y])
    order = np.argsort(both, kind="mergesort")
    ranks = np.empty(len(both))
    sorted_vals = both[order]
    i = 0
    tie_term = 0.0
    while i < len(both):
        j = i
        while j + 1 < len(both) and sorted_vals[j + 1] == sorted_vals[i]:
            j += 1
        ranks[order[i:j + 1]] = (i + j) / 2 + 1
        t = j - i + 1
        tie_term += t ** 3 - t
        i = j + 1
    u = ranks[:n1].sum() - n1 * (n1 + 1) / 2
    n = n1 + n2
    var = n1 * n2 / 12 * ((n + 1) - tie_term / (n * (n - 1)))
    if var <= 0:
        return 0.0, 1.0
    z = (u - n1 * n2 / 2) / math.sqrt(var)
    return z, normal_two_sided_p(z)


def holm(p_values: Sequence[float], alpha: float) -> List[bool]:
    """Which hypotheses Holm's step-down procedure rejects at family-wise level ``alpha``."""
    m = len(p_values)
    reject = [False] * m
    for k, i in enumerate(sorted(range(m), key=lambda i: p_values[i])):
        if p_values[i] > alpha / (m - k):
            break
        reject[i] = True
    return reject


def bootstrap_interval(samples: Sequence[Values], statistic: Callable[..., np.ndarray],
                       level: float = 0.95, resamples: int = 2000, seed: int = 0) -> Tuple[float, float]:
    """A percentile bootstrap interval: each sample (one value per run, over seeds) is resampled
    with replacement on its own, ``resamples`` times from a fixed seed, and
    ``statistic(*resampled)`` gets one (resamples x n) array per sample and returns one value per
    resample (NaN values are left out of the interval)."""
    rng = np.random.default_rng(seed)
    arrays = [np.asarray(s, dtype=float) for s in samples]
    values = np.asarray(statistic(*(a[rng.integers(0, len(a), (resamples, len(a)))] for a in arrays)), dtype=float)
    values = values[~np.isnan(values)]
    if values.size == 0:
        return math.nan, math.nan
    lo, hi = np.quantile(values, [(1 - level) / 2, (1 + level) / 2])
    return float(lo), float(hi)
