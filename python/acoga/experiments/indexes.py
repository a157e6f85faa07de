"""The thesis's performance indexes (its section 4.4) and what it leaves out, computed from run
records: the flat dicts that ``acoga experiment`` writes one per line (see
``acoga.experiment.run_record``). Everything here reads only those records, so a table can be
recomputed from a JSON Lines file alone.

Definitions, with c* the exact optimum (A*) and lengths the runs' best lengths:

- best ``E_O = (c_b - c*) / c*`` with c_b the shortest of the runs' lengths;
- robustness ``E_R = (c_a - c*) / c*`` with c_a their mean;
- time ``E_T = I_a * T0 / I_max``: I_a the median convergence iteration, T0 the mean seconds per
  iteration, I_max the iterations run (all three as the thesis names them; E_T is in seconds);
- the iteration at which the optimum was found (runs that never found it are left out and
  counted in the success rate) and the convergence iteration, each as median and quartiles.

The thesis defines convergence only as "the iteration when the mean path length tends to be
stable". Here the iteration means are first smoothed by a trailing moving average over ``window``
iterations (default 10; fewer at the start), since a colony's mean keeps a few per cent of noise
from its exploring ants; a run has converged at iteration I_a when, from I_a to the last
iteration, the smoothed mean stays within ``tol`` (relative; default 5 %) of its final value.
An average over iterations in which no path arrived (mean NaN) is never within the band, and a
run whose last ``window`` iterations hold such an iteration has not converged (``None``); E_T
then takes I_a = I_max.
"""

from __future__ import annotations

import math
import statistics
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence

import numpy as np

from .._internal import floats

CONVERGENCE_TOL = 0.05
CONVERGENCE_WINDOW = 10
OPTIMUM_TOL = 1e-9  # relative: a length this close to c* has reached it


def smoothed(values: Sequence[float], window: int) -> np.ndarray:
    """Trailing moving average: element i is the mean of values[max(0, i - window + 1) .. i],
    NaN when any of those is NaN."""
    v = np.asarray(values, dtype=float)
    missing = np.isnan(v)
    c = np.concatenate([[0.0], np.cumsum(np.where(missing, 0.0, v))])
    m = np.concatenate([[0], np.cumsum(missing)])
    i = np.arange(1, v.size + 1)
    lo = np.maximum(0, i - window)
    out = (c[i] - c[lo]) / (i - lo)
    out[(m[i] - m[lo]) > 0] = np.nan
    return out


def convergence_iteration(
    mean: Sequence[float], tol: float = CONVERGENCE_TOL, window: int = CONVERGENCE_WINDOW
) -> Optional[int]:
    """The 1-based iteration from which the smoothed mean length stays within ``tol`` of its
    final value, or None when the run has not converged (see the module's docstring)."""
    if not tol >= 0 or window < 1:
        raise ValueError(f"convergence needs tol >= 0 and window >= 1, got tol={tol}, window={window}")
    s = smoothed(mean, window)
    if s.size == 0 or np.isnan(s[-1]):
        return None
    inside = np.abs(s - s[-1]) <= tol * abs(s[-1])  # NaN compares False: never inside
    outside = np.flatnonzero(~inside)
    return int(outside[-1]) + 2 if outside.size else 1


def optimum_found_iteration(best: Sequence[float], optimum: float) -> Optional[int]:
    """The 1-based iteration at which the best-so-far length first reached c*, or None."""
    b = np.asarray(best, dtype=float)
    hit = np.flatnonzero(b <= optimum * (1 + OPTIMUM_TOL))
    return int(hit[0]) + 1 if hit.size else None


def _quartiles(values: List[float]) -> Dict[str, Optional[float]]:
    if not values:
        return {"median": None, "q1": None, "q3": None}
    q1, med, q3 = np.percentile(values, [25, 50, 75])
    return {"median": float(med), "q1": float(q1), "q3": float(q3)}


def _pct(x: float) -> float:
    return 100.0 * x


def summarize(records: Iterable[Mapping[str, Any]], tol: float = CONVERGENCE_TOL,
              window: int = CONVERGENCE_WINDOW) -> Dict[str, Any]:
    """The indexes of one case and algorithm from its runs' records (all from the same case).

    Percentages are in percent. Runs with no path count in ``runs`` and against
    ``success_rate``; the length statistics are over the runs that found a path."""
    recs = list(records)
    if not recs:
        raise ValueError("no runs to summarize")
    optimum = float(recs[0]["optimal_length"])
    lengths = [float(r["length"]) for r in recs if r.get("length") is not None]
    found = [optimum_found_iteration(floats(r["history"]["best"]), optimum) for r in recs]
    conv = [convergence_iteration(floats(r["history"]["mean"]), tol, window) for r in recs]
    i_max = statistics.mean(len(r["history"]["best"]) for r in recs)
    per_iteration = [r["seconds"] / len(r["history"]["best"]) for r in recs if r["history"]["best"]]
    t0 = statistics.mean(per_iteration) if per_iteration else math.nan
    conv_or_max = [c if c is not None else len(r["history"]["best"]) for c, r in zip(conv, recs)]
    i_a = float(np.median(conv_or_max))
    arrival = [statistics.mean(r["history"]["arrived"]) / r["ants"] for r in recs if r["history"]["arrived"] and r["ants"]]
    c_b = min(lengths) if lengths else math.inf
    c_a = statistics.mean(lengths) if lengths else math.inf
    found_hits = [f for f in found if f is not None]
    conv_hits = [c for c in conv if c is not None]
    return {
        "runs": len(recs),
        "optimal_length": optimum,
        "best_length": c_b,
        "mean_length": c_a,
        "worst_length": max(lengths) if lengths else math.inf,
        "std_length": statistics.pstdev(lengths) if len(lengths) > 1 else 0.0,
        "best_pct": _pct((c_b - optimum) / optimum) if lengths else math.inf,
        "robustness_pct": _pct((c_a - optimum) / optimum) if lengths else math.inf,
        "timing_pct": _pct(i_a * t0 / i_max) if i_max else math.nan,
        "seconds_per_iteration": t0,
        "success_rate": _pct(len(found_hits) / len(recs)),
        "solved_rate": _pct(len(lengths) / len(recs)),
        "arrival_rate": _pct(statistics.mean(arrival)) if arrival else math.nan,
        "optimum_found_iteration": _quartiles([float(f) for f in found_hits]),
        "convergence_iteration": _quartiles([float(c) for c in conv_hits]),
        "converged_rate": _pct(len(conv_hits) / len(recs)),
        "iterations": i_max,
    }
