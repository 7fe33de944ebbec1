"""Least-squares slopes through the origin, as the thesis fits its parametric results.

For a variation x_i (% change of the design parameter or control rate) and a response
y_i = 100 (v_i / v_0 - 1) (% change from the baseline value v_0), the thesis fits
y = a x through the origin [T Ch. III, docs/metrics.md §8]:

    a = 1/2 (x^T x)^-1 (x^T y + y^T x) = x.y / x.x

The goodness of fit is reported beside each slope because the thesis's V-shaped responses
(e.g. Table 23's distances) give a ~ 0 despite a strong effect. R^2 is the uncentred one of
a no-intercept model, 1 - SS_res / sum(y^2) (the convention of R's ``lm(y ~ 0 + x)``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

#: |slope| below this counts as zero when signs are compared [R]
ZERO_SLOPE = 0.02


class Fit(NamedTuple):
    """A slope through the origin: % change in the response per 1 % change in x."""

    slope: float
    r2: float  #: uncentred R^2 (nan when every y is 0)
    residuals: tuple[float, ...]  #: y_i - a x_i, in the order of the points used
    x: tuple[float, ...]  #: the % changes used (points with a value)
    y: tuple[float, ...]  #: the % responses used
    n: int

    @property
    def valid(self) -> bool:
        return self.n >= 2 and math.isfinite(self.slope)

    @property
    def rms_residual(self) -> float:
        return float(np.sqrt(np.mean(np.square(self.residuals)))) if self.residuals else math.nan


def _finite(v) -> bool:
    return v is not None and math.isfinite(float(v))


def percent_change(values: Sequence[float | None], baseline: float | None) -> list[float | None]:
    """100 (v / v0 - 1) for each value; None where a value or the baseline is missing/zero."""
    if not _finite(baseline) or float(baseline) == 0.0:
        return [None] * len(values)
    b = float(baseline)
    return [100.0 * (float(v) / b - 1.0) if _finite(v) else None for v in values]


def fit_origin(x: Sequence[float], y: Sequence[float | None]) -> Fit:
    """The slope a = x.y / x.x through the origin over the points where y has a value."""
    pts = [(float(a), float(b)) for a, b in zip(x, y, strict=True) if _finite(b)]
    if not pts:
        return Fit(math.nan, math.nan, (), (), (), 0)
    xs = np.array([p[0] for p in pts])
    ys = np.array([p[1] for p in pts])
    xx = float(xs @ xs)
    if xx == 0.0:
        return Fit(math.nan, math.nan, (), tuple(xs), tuple(ys), len(pts))
    a = float(xs @ ys) / xx
    res = ys - a * xs
    yy = float(ys @ ys)
    r2 = 1.0 - float(res @ res) / yy if yy > 0.0 else math.nan
    return Fit(a, r2, tuple(float(r) for r in res), tuple(xs), tuple(ys), len(pts))


def fit_series(levels_pct: Sequence[float], values: Sequence[float | None]) -> Fit:
    """Fit a printed row: the value at level 0 is the baseline (it fits as (0, 0))."""
    levels = [float(v) for v in levels_pct]
    if 0.0 not in levels:
        raise ValueError("a series needs its baseline (level 0)")
    base = values[levels.index(0.0)]
    return fit_origin(levels, percent_change(values, base))


def slope_sign(a: float | None, zero: float = ZERO_SLOPE) -> int | None:
    """-1, 0 or +1 with a dead band |a| < ``zero``; None when there is no slope."""
    if not _finite(a):
        return None
    a = float(a)
    return 0 if abs(a) < zero else (1 if a > 0 else -1)


def signs_agree(ours: float | None, thesis: float | None, zero: float = ZERO_SLOPE) -> bool | None:
    """Whether two slopes have the same sign (both within the dead band counts as agreeing)."""
    s1, s2 = slope_sign(ours, zero), slope_sign(thesis, zero)
    if s1 is None or s2 is None:
        return None
    return s1 == s2
