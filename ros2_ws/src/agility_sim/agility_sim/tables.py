"""Interpolated data tables with explicit handling of points outside the axes.

Piecewise-linear (1-D) and bilinear (2-D) interpolation on strictly increasing axes. A
table may stack several quantities on the same axes (leading dimension), so that one axis
search serves them all: the hot path of a batch of thousands of aircraft.

Points outside a table are clamped to its edge and reported in a boolean mask, so the
caller can flag them (``FLAG_TABLE_CLAMPED``); nothing is extrapolated silently. The
results equal scipy's ``make_interp_spline(k=1)`` and ``RegularGridInterpolator`` on the
clamped points (tested), computed with one searchsorted per axis.
"""

from __future__ import annotations

import numpy as np


def _locate(axis: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cell index, fraction within the cell, and clamped mask of ``x`` on ``axis``."""
    xc = np.clip(x, axis[0], axis[-1])
    i = np.clip(np.searchsorted(axis, xc, side="right") - 1, 0, axis.size - 2)
    t = (xc - axis[i]) / (axis[i + 1] - axis[i])
    return i, t, xc != x


class Table1D:
    """y(x), piecewise linear; ``y`` has shape (n,) or (k, n) for k stacked quantities."""

    def __init__(self, x, y) -> None:
        self.x = np.asarray(x, dtype=float)
        self.y = np.asarray(y, dtype=float)
        if self.x.size < 2:
            raise ValueError("a table needs at least two points on its axis")

    def __call__(self, x) -> tuple[np.ndarray, np.ndarray]:
        """Return (y, clamped) at ``x``; y has shape x.shape or (k, *x.shape)."""
        xa = np.asarray(x, dtype=float)
        i, t, clamped = _locate(self.x, xa)
        y0 = self.y[..., i]
        return y0 + t * (self.y[..., i + 1] - y0), clamped


class Table2D:
    """z(x, y), bilinear; ``z`` has shape (nx, ny) or (k, nx, ny)."""

    def __init__(self, x, y, z) -> None:
        self.x = np.asarray(x, dtype=float)
        self.y = np.asarray(y, dtype=float)
        self.z = np.asarray(z, dtype=float)
        if self.x.size < 2 or self.y.size < 2:
            raise ValueError("a 2-D table needs at least two points on each axis")

    def __call__(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        """Return (z, clamped) at (``x``, ``y``), broadcast together."""
        xa, ya = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        i, tx, cx = _locate(self.x, xa)
        j, ty, cy = _locate(self.y, ya)
        z = self.z
        z00, z01 = z[..., i, j], z[..., i, j + 1]
        z10, z11 = z[..., i + 1, j], z[..., i + 1, j + 1]
        lo = z00 + ty * (z01 - z00)
        hi = z10 + ty * (z11 - z10)
        return lo + tx * (hi - lo), cx | cy
