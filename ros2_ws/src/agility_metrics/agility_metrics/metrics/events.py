"""Event detection on time histories: threshold crossings and captures held for a time.

Pure numpy. Times are interpolated linearly between samples where the definition allows
it (crossings); captures are reported at the first sample of the held window.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping

import numpy as np

NAN = math.nan


def first_index(cond, start: int = 0) -> int:
    """Index of the first True at or after ``start``, or -1."""
    c = np.asarray(cond, dtype=bool)[start:]
    if not np.any(c):
        return -1
    return int(np.argmax(c)) + start


def crossing_time(t, y, level: float, start: int = 0) -> tuple[float, int]:
    """First time at or after index ``start`` where ``y`` reaches ``level`` from below.

    Interpolated linearly between the bracketing samples. Returns (time, index of the
    first sample at or above the level), or (nan, -1) if it never gets there.
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    k = first_index(y >= level, start)
    if k < 0:
        return NAN, -1
    if k == 0 or k == start or y[k - 1] >= level:
        return float(t[k]), k
    f = (level - y[k - 1]) / (y[k] - y[k - 1])
    return float(t[k - 1] + f * (t[k] - t[k - 1])), k


def held_from(t, cond, hold_s: float, start: int = 0) -> int:
    """First index k >= ``start`` from which ``cond`` stays True for at least ``hold_s``.

    Each sample stands for the interval that ends at it, so a run of samples k..j holds
    for t[j] - t[k-1] (m samples of step dt hold for m dt, as a hold timer counts). The
    window must be observed in full (it may end at the last sample). -1 if none.
    """
    t = np.asarray(t, dtype=float)
    c = np.asarray(cond, dtype=bool)
    n = t.size
    k = start
    while k < n:
        k = first_index(c, k)
        if k < 0:
            return -1
        stop = first_index(~c, k)
        last = (n - 1) if stop < 0 else stop - 1
        if t[last] - t[max(k - 1, 0)] >= hold_s - 1e-9:
            return k
        if stop < 0:
            return -1
        k = stop
    return -1


def interp_at(t, y, when: float) -> float:
    """``y`` at time ``when`` (linear interpolation; nan outside the record)."""
    t = np.asarray(t, dtype=float)
    if not math.isfinite(when) or when < t[0] - 1e-12 or when > t[-1] + 1e-12:
        return NAN
    return float(np.interp(when, t, np.asarray(y, dtype=float)))


def mean_over(t, y, t0: float, t1: float) -> float:
    """Time-mean of ``y`` over [t0, t1] (trapezoidal, interpolated ends); nan if empty."""
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    if not (math.isfinite(t0) and math.isfinite(t1)) or t1 <= t0:
        return NAN
    if t0 < t[0] - 1e-9 or t1 > t[-1] + 1e-9:
        return NAN
    inside = (t > t0) & (t < t1)
    tt = np.concatenate(([t0], t[inside], [t1]))
    yy = np.concatenate(([np.interp(t0, t, y)], y[inside], [np.interp(t1, t, y)]))
    return float(np.trapezoid(yy, tt) / (t1 - t0))


def event_times(events: Iterable[Mapping] | None, event: str,
                phase: str | None = None) -> list[float]:
    """Times of the maneuver-script events of a kind (and phase), in order."""
    out = []
    for e in events or ():
        if e.get("event") == event and (phase is None or e.get("phase") == phase):
            out.append(float(e["time_s"]))
    return out
