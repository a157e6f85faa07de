"""The thesis's performance indexes (its section 4.4) and what it leaves out, computed from run
records: the flat dicts that ``acoga experiment`` writes one per line (see
``acoga.experiments.experiment.run_record``). Everything here reads only those records, so a
table can be recomputed from a JSON Lines file alone.

Definitions, with c* the exact optimum (A*) and lengths the runs' best lengths:

- best ``E_O = (c_b - c*) / c*`` with c_b the shortest of the runs' lengths;
- robustness ``E_R = (c_a - c*) / c*`` with c_a their mean;
- time ``E_T = I_a * T0 / I_max``: I_a the median iteration at which the runs stabilised, T0 the
  mean CPU seconds per iteration (wall seconds for records without CPU time), I_max the
  iterations run (all three as the thesis names them; E_T is in seconds);
- the iteration at which the optimum was found (runs that never found it are left out and
  counted in the success rate), the iteration at which the run stabilised, and the iteration at
  which it converged to c*, each as median and quartiles.

Iterations are counted over the colony, as the thesis's figures count them (1 to 100 for every
planner): GA-ACA's GA generations come before its colony and are left out, with the whole run's
counts given beside (``*_run``). For the GA, ACA and ACA-GA the two are the same.

The thesis defines convergence only as "the iteration when the mean path length tends to be
stable". Here the iteration means are first smoothed by a trailing moving average over ``window``
iterations (default 10; fewer at the start), since a colony's mean keeps a few per cent of noise
from its exploring ants; a run has *stabilised* at iteration I_a when, from I_a to the last
iteration, the smoothed mean stays within ``tol`` (relative; default 5 %) of its final value.
That says the mean stopped moving, not where it stopped: a run has *converged to c** at the first
iteration from which the smoothed mean stays within ``tol`` of c* itself, or never. An average
over iterations in which no path arrived (mean NaN) is never within a band, and a run whose last
``window`` iterations hold such an iteration has not stabilised (``None``); E_T then takes
I_a = I_max."""

from __future__ import annotations

import math
import statistics
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence

import numpy as np

from .. import _core
from .._internal import floats, shared_doc
from ..errors import Error
from ..planning import relative_gap

__all__ = [
    "CONVERGENCE_TOL", "CONVERGENCE_WINDOW", "OPTIMUM_TOL",
    "summarize", "run_measures", "timing_index", "convergence_iteration", "optimum_found_iteration",
    "optimum_convergence_iteration", "colony_start", "smoothed", "arrival_share",
]

#: The band, relative, within which a smoothed mean has stabilised (5 %).
CONVERGENCE_TOL = 0.05
#: Iterations of the trailing moving average that smooths the iteration means.
CONVERGENCE_WINDOW = 10
#: The relative distance within which a length has reached c* (floating-point noise).
OPTIMUM_TOL = 1e-9


def smoothed(values: Sequence[float], window: int) -> np.ndarray:
    """A trailing moving average.

    Parameters
    ----------
    values : sequence of float
        The series (iteration means, in cells); NaN for a missing value.
    window : int
        Values averaged, at least 1 (fewer at the start).

    Returns
    -------
    numpy.ndarray
        Element i is the mean of ``values[max(0, i - window + 1)]`` to ``values[i]``, NaN when
        any of those is NaN.
    """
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
    """The iteration at which a run stabilised: from it on, the smoothed mean length stays
    within ``tol`` of its final value (see the module's docstring).

    Parameters
    ----------
    mean : sequence of float
        The run's iteration-mean lengths (the history's ``mean``; NaN when none arrived).
    tol : float, optional
        The band, relative to the final smoothed value, at least 0.
    window : int, optional
        Iterations of the trailing moving average, at least 1.

    Returns
    -------
    int or None
        The 1-based iteration, or None when the run has not stabilised (its last smoothed
        value is NaN).

    Raises
    ------
    Error
        When ``tol`` is negative or NaN, or ``window`` is below 1.
    """
    if not tol >= 0 or window < 1:
        raise Error(f"convergence needs tol >= 0 and window >= 1, got tol={tol}, window={window}")
    s = smoothed(mean, window)
    if s.size == 0 or np.isnan(s[-1]):
        return None
    inside = np.abs(s - s[-1]) <= tol * abs(s[-1])  # NaN compares False: never inside
    outside = np.flatnonzero(~inside)
    return int(outside[-1]) + 2 if outside.size else 1


def optimum_found_iteration(best: Sequence[float], optimum: float) -> Optional[int]:
    """The iteration at which the best-so-far length first reached c*.

    Parameters
    ----------
    best : sequence of float
        The best-so-far lengths, one an iteration (the history's ``best``).
    optimum : float
        c*, in cells.

    Returns
    -------
    int or None
        The 1-based iteration, or None when c* was never reached (within ``OPTIMUM_TOL``).
    """
    b = np.asarray(best, dtype=float)
    hit = np.flatnonzero(b <= optimum * (1 + OPTIMUM_TOL))
    return int(hit[0]) + 1 if hit.size else None


def optimum_convergence_iteration(mean: Sequence[float], optimum: float, tol: float = CONVERGENCE_TOL,
                                  window: int = CONVERGENCE_WINDOW) -> Optional[int]:
    """The iteration at which the colony converged to c*: from it on, the smoothed mean length
    stays within ``tol`` of c* itself (not of its own final value), so the colony did not
    merely stop moving.

    Parameters
    ----------
    mean : sequence of float
        The run's iteration-mean lengths (NaN when none arrived).
    optimum : float
        c*, in cells.
    tol : float, optional
        The band, relative to c*.
    window : int, optional
        Iterations of the trailing moving average, at least 1.

    Returns
    -------
    int or None
        The 1-based iteration, or None when the smoothed mean does not end within the band.
    """
    s = smoothed(mean, window)
    inside = np.abs(s - optimum) <= tol * optimum  # NaN compares False
    if s.size == 0 or not inside[-1]:
        return None
    outside = np.flatnonzero(~inside)
    return int(outside[-1]) + 2 if outside.size else 1


def colony_start(record: Mapping[str, Any]) -> int:
    """The first history row of the colony.

    GA-ACA's GA generations come first (phase 0, as many as ``ga_generations``); the GA's own
    run is all GA, and counts whole.

    Parameters
    ----------
    record : mapping
        A run record (:meth:`acoga.Result.to_dict`) with its history.

    Returns
    -------
    int
        The 0-based row: ``ga_generations`` for a run with a colony phase, else 0.

    Raises
    ------
    KeyError
        When the record has no history.
    """
    phases = record["history"].get("phase")
    if phases and 1 in phases:
        return int(record.get("ga_generations") or 0)
    return 0


# The convergence parameters of the measures of runs, as ``{tol_window}`` in their docstrings.
_measures_doc = shared_doc({"tol_window": """
    tol : float, optional
        The convergence band, relative.
    window : int, optional
        Iterations of the trailing moving average."""})


@_measures_doc
def run_measures(record: Mapping[str, Any], optimum: float, tol: float = CONVERGENCE_TOL,
                 window: int = CONVERGENCE_WINDOW) -> Dict[str, Any]:
    """What the indexes take from one run.

    Iteration counts come twice: over the colony phase (``*_colony``: GA-ACA's ACA iterations,
    numbered from 1 as in the thesis's figures; the whole run for the others) and over the whole
    run (``*_run``). The colony found c* at the first of its iterations whose best path so far,
    counting the colony's own paths only, reached it.

    Parameters
    ----------
    record : mapping
        A run record (:meth:`acoga.Result.to_dict`) with its history.
    optimum : float
        c*, in cells.
    {tol_window}

    Returns
    -------
    dict
        ``length`` (cells; inf without a path), ``found_colony``, ``found_run``,
        ``stable_colony``, ``stable_run``, ``at_optimum_colony`` (1-based iterations or None),
        ``iterations_colony``, ``iterations_run`` and ``seconds_per_iteration`` (CPU seconds
        where the record has them, else wall).

    Raises
    ------
    KeyError
        When the record lacks a field the measures need (``history``, ``seconds``).
    """
    h = record["history"]
    start = colony_start(record)
    best, mean = floats(h["best"]), floats(h["mean"])
    # Records without the iteration-best column (older ones) count the best so far.
    own = floats(h["iteration_best"])[start:] if "iteration_best" in h else best[start:]
    colony_best = list(np.fmin.accumulate(np.asarray(own, dtype=float))) if own else []
    cpu = record.get("cpu_seconds")
    seconds = float(cpu) if cpu is not None and math.isfinite(float(cpu)) else float(record["seconds"])
    return {
        "length": float(record["length"]) if record.get("length") is not None else math.inf,
        "found_colony": optimum_found_iteration(colony_best, optimum),
        "found_run": optimum_found_iteration(best, optimum),
        "stable_colony": convergence_iteration(mean[start:], tol, window),
        "stable_run": convergence_iteration(mean, tol, window),
        "at_optimum_colony": optimum_convergence_iteration(mean[start:], optimum, tol, window),
        "iterations_colony": len(best) - start,
        "iterations_run": len(best),
        "seconds_per_iteration": seconds / len(best) if best else math.nan,
    }


def timing_index(stable: Sequence[Optional[int]], iterations: Sequence[int], seconds_per_iteration: Sequence[float]) -> float:
    """The thesis's time index, E_T = I_a T0 / I_max.

    Parameters
    ----------
    stable : sequence of int or None
        Each run's iteration of stabilising (None: it did not, and counts its iterations).
    iterations : sequence of int
        Each run's iterations.
    seconds_per_iteration : sequence of float
        Each run's CPU seconds per iteration.

    Returns
    -------
    float
        E_T in seconds: I_a the median iteration at which the runs stabilised, T0 the mean
        seconds per iteration, I_max the mean iterations; NaN without iterations.
    """
    i_max = float(np.mean(iterations)) if len(iterations) else 0.0
    if not i_max:
        return math.nan
    i_a = float(np.median([s if s is not None else n for s, n in zip(stable, iterations)]))
    return i_a * float(np.nanmean(seconds_per_iteration)) / i_max


def arrival_share(record: Mapping[str, Any]) -> Optional[float]:
    """The mean share of a run's walkers that arrived, per history row: a colony row's over the
    run's ``ants``, a GA row's (``phase`` 0; without that column, the first ``ga_generations``
    rows) over the ``param_population`` individuals, so that GA-ACA's GA generations do not count
    40 of 20; ``None`` for a run without rows or walkers."""
    h = record["history"]
    arrived = list(h["arrived"])
    ga_rows = int(record.get("ga_generations") or 0)
    phases = list(h.get("phase") or [0] * ga_rows + [1] * (len(arrived) - ga_rows))
    population = record.get("param_population") or record["ants"]
    rate = _core.arrival_rate(arrived, phases, int(population), int(record["ants"]))  # acoga-bench's arrival_rate
    return None if math.isnan(rate) else rate


def _quartiles(values: List[float]) -> Dict[str, Optional[float]]:
    if not values:
        return {"median": None, "q1": None, "q3": None}
    q1, med, q3 = np.percentile(values, [25, 50, 75])
    return {"median": float(med), "q1": float(q1), "q3": float(q3)}


def _pct(x: float) -> float:
    return 100.0 * x


@_measures_doc
def summarize(records: Iterable[Mapping[str, Any]], tol: float = CONVERGENCE_TOL,
              window: int = CONVERGENCE_WINDOW) -> Dict[str, Any]:
    """The indexes of one case and algorithm from its runs' records.

    Runs with no path count in ``runs`` and against ``success_rate``; the length statistics are
    over the runs that found a path. Iteration counts are over the colony phase (see
    :func:`run_measures`), with the whole run's beside them (``*_run``); E_T takes CPU time
    where the records have it.

    Parameters
    ----------
    records : iterable of mapping
        The runs' records (:meth:`acoga.Result.to_dict`), all of the same case; c* is the
        first one's ``optimal_length``.
    {tol_window}

    Returns
    -------
    dict
        ``runs``; lengths in cells: ``optimal_length``, ``best_length``, ``mean_length``,
        ``worst_length``, ``std_length``; in percent: ``best_pct`` (E_O), ``robustness_pct``
        (E_R), ``timing_pct`` (E_T, seconds times 100), ``success_rate`` (runs that reached
        c*), ``solved_rate`` (runs with a path), ``arrival_rate``, ``converged_rate``,
        ``converged_to_optimum_rate``; ``seconds_per_iteration``; the iterations
        ``optimum_found_iteration``, ``convergence_iteration``,
        ``optimum_convergence_iteration`` (and ``*_run`` for the first two) each as a dict of
        ``median``, ``q1``, ``q3`` (None without runs to count); ``iterations`` and
        ``iterations_run`` (means).

    Raises
    ------
    Error
        When there are no records.
    KeyError
        When a record lacks a field the indexes need.
    """
    recs = list(records)
    if not recs:
        raise Error("no runs to summarize")
    optimum = float(recs[0]["optimal_length"])
    m = [run_measures(r, optimum, tol, window) for r in recs]
    lengths = [x["length"] for x in m if math.isfinite(x["length"])]
    arrival = [a for a in map(arrival_share, recs) if a is not None]
    c_b = min(lengths) if lengths else math.inf
    c_a = statistics.mean(lengths) if lengths else math.inf

    def hits(key: str) -> List[float]:
        return [float(x[key]) for x in m if x[key] is not None]

    t = timing_index([x["stable_colony"] for x in m], [x["iterations_colony"] for x in m],
                     [x["seconds_per_iteration"] for x in m])
    return {
        "runs": len(recs),
        "optimal_length": optimum,
        "best_length": c_b,
        "mean_length": c_a,
        "worst_length": max(lengths) if lengths else math.inf,
        "std_length": statistics.pstdev(lengths) if len(lengths) > 1 else 0.0,
        "best_pct": _pct(relative_gap(c_b, optimum)) if lengths else math.inf,
        "robustness_pct": _pct(relative_gap(c_a, optimum)) if lengths else math.inf,
        "timing_pct": _pct(t),
        "seconds_per_iteration": float(np.nanmean([x["seconds_per_iteration"] for x in m])),
        "success_rate": _pct(len(hits("found_run")) / len(recs)),
        "solved_rate": _pct(len(lengths) / len(recs)),
        "arrival_rate": _pct(statistics.mean(arrival)) if arrival else math.nan,
        "optimum_found_iteration": _quartiles(hits("found_colony")),
        "optimum_found_iteration_run": _quartiles(hits("found_run")),
        "convergence_iteration": _quartiles(hits("stable_colony")),
        "convergence_iteration_run": _quartiles(hits("stable_run")),
        "converged_rate": _pct(len(hits("stable_colony")) / len(recs)),
        "optimum_convergence_iteration": _quartiles(hits("at_optimum_colony")),
        "converged_to_optimum_rate": _pct(len(hits("at_optimum_colony")) / len(recs)),
        "iterations": float(np.mean([x["iterations_colony"] for x in m])),
        "iterations_run": float(np.mean([x["iterations_run"] for x in m])),
    }
