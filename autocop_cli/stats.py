"""Means and 95% confidence intervals: Student's t, and for counts an interval that cannot go
below zero (no scipy).

For an integer number of degrees of freedom ν the t distribution has a closed form: with
θ = atan(t / √ν), P(|T| ≤ t) is a finite trigonometric sum (Abramowitz & Stegun 26.7.3–4). The
quantile is found by bisection on it, which is exact to the precision of a float.

A count (crashes in a run) is summarized by ``summarize_counts``: the exact (Garwood) Poisson
interval of the total over the runs, divided by the number of runs — it is never below zero, and
a total of 0 still has an upper bound (3.69 over the runs) — widened where needed to hold the t
interval cut at zero, which covers counts more dispersed than Poisson's (ticks in the wrong lane
come in stretches). The Poisson bounds solve P(X ≥ S; λ) = 2.5 % and P(X ≤ S; λ) = 2.5 % by
bisection on the Poisson distribution function, summed in log space with numpy (Wilson–Hilferty's
χ² quantiles above 1000 events).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import lru_cache


def t_two_sided(t: float, dof: int) -> float:
    """P(|T| <= t) for Student's t with ``dof`` degrees of freedom (t >= 0)."""
    theta = math.atan(t / math.sqrt(dof))
    cos2 = math.cos(theta) ** 2
    if dof % 2 == 1:
        term, total = 1.0, 1.0 if dof > 1 else 0.0
        for k in range(2, dof - 1, 2):  # 1 + 2/3 c² + (2·4)/(3·5) c⁴ + …
            term *= cos2 * k / (k + 1)
            total += term
        return (2 / math.pi) * (theta + math.sin(theta) * math.cos(theta) * total)
    term, total = 1.0, 1.0
    for k in range(1, dof - 2, 2):  # 1 + 1/2 c² + (1·3)/(2·4) c⁴ + …
        term *= cos2 * k / (k + 1)
        total += term
    return math.sin(theta) * total


@lru_cache(maxsize=None)
def t_quantile(confidence: float, dof: int) -> float:
    """The t with P(|T| <= t) = ``confidence`` (2.262 for 95% and 9 degrees of freedom)."""
    if dof < 1:
        raise ValueError("a t quantile needs at least one degree of freedom")
    lo, hi = 0.0, 1.0
    while t_two_sided(hi, dof) < confidence:
        hi *= 2
    for _ in range(200):
        mid = (lo + hi) / 2
        if t_two_sided(mid, dof) < confidence:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-12 * hi:
            break
    return (lo + hi) / 2


@dataclass(frozen=True)
class Summary:
    mean: float
    low: float
    high: float
    values: tuple[float, ...]

    def document(self) -> dict:
        return {"mean": _round(self.mean), "ci95": [_round(self.low), _round(self.high)], "values": [_round(v) for v in self.values]}


def summarize(values: Sequence[float], confidence: float = 0.95) -> Summary:
    """Mean and the ``confidence`` interval of the mean (t distribution, n - 1 dof); n >= 2."""
    n = len(values)
    if n < 2:
        raise ValueError("a confidence interval needs at least two values")
    mean = math.fsum(values) / n
    variance = math.fsum((v - mean) ** 2 for v in values) / (n - 1)
    half = t_quantile(confidence, n - 1) * math.sqrt(variance / n)
    return Summary(mean, mean - half, mean + half, tuple(float(v) for v in values))


EXACT_POISSON_UP_TO = 1000  # larger totals: Wilson–Hilferty's χ² quantiles (relative error < 1e-5)


def poisson_interval(total: int, confidence: float = 0.95) -> tuple[float, float]:
    """The exact (Garwood) two-sided ``confidence`` interval of a Poisson mean from one observed
    ``total``: χ²(α/2; 2S)/2 and χ²(1 − α/2; 2S + 2)/2, by bisection on the Poisson distribution
    function up to 1000 events, from Wilson–Hilferty's χ² quantiles above (ticks in the wrong
    lane run to thousands)."""
    tail = (1.0 - confidence) / 2
    if total > EXACT_POISSON_UP_TO:
        z = _normal_quantile(1.0 - tail)
        return _chi2_quantile(-z, 2 * total) / 2, _chi2_quantile(z, 2 * total + 2) / 2
    low = 0.0 if total == 0 else _solve(lambda mean: 1.0 - _poisson_cdf(total - 1, mean) - tail, total)
    high = _solve(lambda mean: tail - _poisson_cdf(total, mean), total)
    return low, high


def _chi2_quantile(z: float, dof: int) -> float:
    """Wilson–Hilferty: the χ² quantile of ``dof`` degrees of freedom at the normal quantile ``z``."""
    h = 2.0 / (9.0 * dof)
    return dof * (1.0 - h + z * math.sqrt(h)) ** 3


@lru_cache(maxsize=None)
def _normal_quantile(p: float) -> float:
    lo, hi = -10.0, 10.0
    for _ in range(200):
        mid = (lo + hi) / 2
        if 0.5 * (1.0 + math.erf(mid / math.sqrt(2.0))) < p:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


def _poisson_cdf(k: int, mean: float) -> float:
    """P(X <= k) for X ~ Poisson(mean)."""
    if mean <= 0.0:
        return 1.0
    import numpy

    j = numpy.arange(k + 1, dtype=float)
    log_factorial = numpy.concatenate(([0.0], numpy.cumsum(numpy.log(j[1:]))))
    logs = -mean + j * math.log(mean) - log_factorial
    top = float(logs.max())
    return min(1.0, math.exp(top) * float(numpy.exp(logs - top).sum()))


def _solve(increasing: Callable[[float], float], total: int) -> float:
    """The root of a function increasing in the Poisson mean, by bisection."""
    lo, hi = 0.0, total + 10.0 * math.sqrt(total + 1) + 10.0
    for _ in range(200):
        mid = (lo + hi) / 2
        if increasing(mid) < 0:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-12 * max(hi, 1e-300):
            break
    return (lo + hi) / 2


def summarize_counts(counts: Sequence[float], exposures: Sequence[float] | None = None, scale: float = 1.0,
                     confidence: float = 0.95) -> Summary:
    """A count per run (``exposures`` None), or a rate ``scale × count / exposure`` per run (crashes
    per 1000 ticks: scale 1000, exposure the run's ticks, pooled over the runs): the mean and an
    interval that cannot go below zero (module docstring). ``values`` are the per-run figures."""
    n = len(counts)
    total = round(math.fsum(counts))
    if exposures is None:
        per_run = [float(c) for c in counts]
        factor = 1.0 / n
    else:
        per_run = [scale * c / e for c, e in zip(counts, exposures)]
        factor = scale / math.fsum(exposures)
    low, high = poisson_interval(total, confidence)
    spread = summarize(per_run, confidence)
    mean = total * factor
    return Summary(mean, max(0.0, min(low * factor, spread.low)), max(high * factor, spread.high), tuple(per_run))


def _round(value: float) -> float | int | None:
    """Plain numbers in output files: integers stay integers, others get 6 significant digits,
    an undefined value (no episode ended, say) is null."""
    if not math.isfinite(value):
        return None
    if float(value).is_integer():
        return int(value)
    return float(f"{value:.6g}")
