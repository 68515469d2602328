"""Means and 95% confidence intervals with Student's t distribution (no scipy).

For an integer number of degrees of freedom ν the t distribution has a closed form: with
θ = atan(t / √ν), P(|T| ≤ t) is a finite trigonometric sum (Abramowitz & Stegun 26.7.3–4). The
quantile is found by bisection on it, which is exact to the precision of a float.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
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


def _round(value: float) -> float | int | None:
    """Plain numbers in output files: integers stay integers, others get 6 significant digits,
    an undefined value (no episode ended, say) is null."""
    if not math.isfinite(value):
        return None
    if float(value).is_integer():
        return int(value)
    return float(f"{value:.6g}")
