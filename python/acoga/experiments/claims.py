"""The thesis's conclusions (its chapter 5.4), each judged from our runs with a 95 % bootstrap
interval over seeds rather than by comparing two numbers: *confirmed* when the interval lies on
the claimed side, *contradicted* when it lies on the other, *inconclusive* when it holds no
difference's sign (or the difference is exactly nothing, as when every run is optimal)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict, List, Mapping, Sequence, Tuple

import numpy as np

from ..planning import relative_gap
from . import indexes
from .stats import bootstrap_interval

CONFIRMED, CONTRADICTED, INCONCLUSIVE = "confirmed", "contradicted", "inconclusive"
LEVEL = 0.95
RESAMPLES = 2000


@dataclass(frozen=True)
class Claim:
    """``finds``: each of ``left`` reaches c* in some runs, and (when given) none of ``right``
    ever does; ``lower``: the worst of ``left`` has a lower ``measure`` (``E_R`` or ``E_T``) than
    the best of ``right``."""

    case: str
    text: str
    kind: str
    left: Tuple[str, ...]
    right: Tuple[str, ...] = ()
    measure: str = ""


def _group(case: str, name: str, timing: bool) -> List[Claim]:
    out = [Claim(case, f"{name}: GA-ACA and ACA-GA both find the optimum", "finds", ("ga-aca", "aca-ga")),
           Claim(case, f"{name}: ACA-GA is more robust than GA-ACA (lower E_R)", "lower", ("aca-ga",), ("ga-aca",), "E_R")]
    if timing:
        out.append(Claim(case, f"{name}: ACA-GA converges faster than GA-ACA (lower E_T)", "lower", ("aca-ga",),
                         ("ga-aca",), "E_T"))
    return out


CLAIMS: Tuple[Claim, ...] = (
    Claim("map01", "Group 1 (map01): ACA, GA-ACA and ACA-GA find the optimum (E_O = 0) and the GA does not",
          "finds", ("aca", "ga-aca", "aca-ga"), ("ga",)),
    Claim("map01", "Group 1: ACA-GA has the lowest timing index (E_T)", "lower", ("aca-ga",), ("ga", "aca", "ga-aca"), "E_T"),
    Claim("map01", "Group 1: the hybrids are more robust (lower E_R) than GA and ACA", "lower", ("ga-aca", "aca-ga"),
          ("ga", "aca"), "E_R"),
    *_group("map02", "Group 2 (map02, one trap)", True),
    *_group("map03", "Group 3 (map03, one deep trap)", True),
    *_group("map04", "Group 3 (map04, two deep traps)", True),
    *_group("map05_6_96", "Group 4 (map05, 6 -> 96)", False),
    *_group("map05_41_70", "Group 4 (map05, 41 -> 70)", False),
)


@dataclass(frozen=True)
class Runs:
    """One algorithm's runs on one case, as the measures the verdicts resample."""

    optimum: float
    gap: np.ndarray           # (length - c*) / c* per run; NaN without a path
    at_optimum: np.ndarray    # 1 where the run reached c*
    stable: np.ndarray        # colony iteration at which it stabilised (I_max when it did not)
    iterations: np.ndarray    # colony iterations
    seconds: np.ndarray       # CPU seconds per iteration

    @classmethod
    def of(cls, records: Sequence[Mapping[str, Any]]) -> "Runs":
        optimum = float(records[0]["optimal_length"])
        m = [indexes.run_measures(r, optimum) for r in records]
        gap = np.array([relative_gap(x["length"], optimum) for x in m])
        gap[np.isinf(gap)] = math.nan  # no path: out of the resampled gaps
        return cls(optimum, gap, np.array([x["found_run"] is not None for x in m], dtype=float),
                   np.array([x["stable_colony"] if x["stable_colony"] is not None else x["iterations_colony"]
                             for x in m], dtype=float),
                   np.array([x["iterations_colony"] for x in m], dtype=float),
                   np.array([x["seconds_per_iteration"] for x in m], dtype=float))

    def samples(self, measure: str) -> List[np.ndarray]:
        return [self.gap] if measure == "E_R" else [self.stable, self.iterations, self.seconds]


def _measure(measure: str, *arrays: np.ndarray) -> np.ndarray:
    """E_R or E_T, in percent, of each row of resampled runs."""
    if measure == "E_R":
        with np.errstate(invalid="ignore"):
            return 100 * np.nanmean(arrays[0], axis=-1)
    stable, iterations, seconds = arrays
    return 100 * np.median(stable, axis=-1) * np.nanmean(seconds, axis=-1) / np.mean(iterations, axis=-1)


@dataclass(frozen=True)
class Verdict:
    claim: Claim
    verdict: str
    detail: str


def judge(claim: Claim, runs: Mapping[str, Runs], seed: int = 0) -> Verdict:
    """The verdict on one claim from each algorithm's runs on its case."""
    if claim.kind == "finds":
        parts = []
        for a in claim.left:
            lo, hi = bootstrap_interval([runs[a].at_optimum], lambda x: x.mean(axis=-1), LEVEL, RESAMPLES, seed)
            parts.append((a, 100 * runs[a].at_optimum.mean(), CONFIRMED if lo > 0 else CONTRADICTED if hi == 0 else INCONCLUSIVE))
        for a in claim.right:  # these must never reach c*
            lo, hi = bootstrap_interval([runs[a].at_optimum], lambda x: x.mean(axis=-1), LEVEL, RESAMPLES, seed)
            parts.append((a, 100 * runs[a].at_optimum.mean(), CONFIRMED if hi == 0 else CONTRADICTED if lo > 0 else INCONCLUSIVE))
        verdicts = {v for _, _, v in parts}
        verdict = CONTRADICTED if CONTRADICTED in verdicts else CONFIRMED if verdicts == {CONFIRMED} else INCONCLUSIVE
        return Verdict(claim, verdict, "at c*: " + ", ".join(f"{a.upper()} {p:.0f} %" for a, p, _ in parts))
    algorithms = claim.left + claim.right
    k = len(claim.left)
    samples = [s for a in algorithms for s in runs[a].samples(claim.measure)]
    per = len(runs[algorithms[0]].samples(claim.measure))

    def difference(*arrays: np.ndarray) -> np.ndarray:
        values = [_measure(claim.measure, *arrays[i * per:(i + 1) * per]) for i in range(len(algorithms))]
        return np.max(values[:k], axis=0) - np.min(values[k:], axis=0)

    point = float(difference(*[s[None, :] for s in samples])[0])
    lo, hi = bootstrap_interval(samples, difference, LEVEL, RESAMPLES, seed)
    if math.isnan(lo):
        verdict = INCONCLUSIVE
    elif hi < 0:
        verdict = CONFIRMED
    elif lo > 0:
        verdict = CONTRADICTED
    else:
        verdict = INCONCLUSIVE
    values = ", ".join(f"{a.upper()} {float(_measure(claim.measure, *[s[None, :] for s in runs[a].samples(claim.measure)])[0]):.4g}"
                       for a in algorithms)
    side = "max of the first" if k > 1 else algorithms[0].upper()
    other = "min of the others" if len(claim.right) > 1 else claim.right[0].upper()
    return Verdict(claim, verdict, f"{claim.measure} %: {values}; {side} − {other} = {point:.3g}, "
                                   f"95 % interval [{lo:.3g}, {hi:.3g}]")


def judge_all(records: Sequence[Mapping[str, Any]]) -> List[Verdict]:
    """Every claim whose case and algorithms the records hold (one preset's runs)."""
    by: Dict[Tuple[str, str], List[Mapping[str, Any]]] = {}
    for r in records:
        by.setdefault((r["case"], r["algorithm"]), []).append(r)
    out = []
    for claim in CLAIMS:
        if all((claim.case, a) in by for a in claim.left + claim.right):
            out.append(judge(claim, {a: Runs.of(by[(claim.case, a)]) for a in claim.left + claim.right}))
    return out
