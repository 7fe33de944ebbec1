"""Time derivatives of sampled channels: central (offline), causal (live) and smoothed.

All functions are pure numpy and deterministic: the same float64 input arrays give
bit-identical output, whatever the source (headless run, live node, bag reduction).
"""

from __future__ import annotations

import numpy as np


def central(t, y) -> np.ndarray:
    """dy/dt by second-order differences (central inside, one-sided at the ends)."""
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    if t.size < 2:
        return np.zeros_like(y)
    if t.size == 2:
        d = (y[1] - y[0]) / (t[1] - t[0])
        return np.full_like(y, d)
    return np.gradient(y, t, edge_order=2)


def causal(t, y) -> np.ndarray:
    """dy/dt from the present and the two previous samples only (three-point backward).

    Sample k uses samples k-2, k-1, k, so a live node that holds the last three samples
    gets exactly the value the offline series has at k. Sample 1 uses a two-point
    difference; sample 0 is 0 (nothing before it).
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    out = np.zeros_like(y)
    if t.size < 2:
        return out
    out[1] = (y[1] - y[0]) / (t[1] - t[0])  # out[0] stays 0: nothing before it
    if t.size > 2:
        out[2:] = _backward3(t[:-2], t[1:-1], t[2:], y[:-2], y[1:-1], y[2:])
    return out


def _backward3(t0, t1, t2, y0, y1, y2):
    """Derivative at t2 of the parabola through three samples (any spacing)."""
    h1 = t2 - t1
    h2 = t1 - t0
    s = h1 + h2
    return (y2 * (2.0 * h1 + h2) / (h1 * s) - y1 * s / (h1 * h2) + y0 * h1 / (h2 * s))


def smoothed(t, y, window: int = 0) -> np.ndarray:
    """dy/dt with Savitzky-Golay smoothing (quadratic fit over ``window`` samples, odd).

    ``window`` < 5 means no smoothing (:func:`central`). Needs uniform sampling; on a
    non-uniform time base it falls back to :func:`central`.
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    w = int(window) | 1
    if window < 5 or t.size < w or not is_uniform(t):
        return central(t, y)
    from scipy.signal import savgol_filter

    return savgol_filter(y, w, 2, deriv=1, delta=float(t[1] - t[0]), mode="interp")


def is_uniform(t, rel: float = 1e-6) -> bool:
    """Whether the samples are equally spaced (to ``rel`` of the step)."""
    t = np.asarray(t, dtype=float)
    if t.size < 3:
        return True
    d = np.diff(t)
    return bool(np.all(np.abs(d - d[0]) <= rel * abs(d[0])))
