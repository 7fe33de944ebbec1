"""Interpolated data tables (scipy) with explicit handling of points outside the axes.

Points outside a table are clamped to its edge and reported in a boolean mask, so the
caller can flag them (``FLAG_TABLE_CLAMPED``); nothing is extrapolated silently.
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import RegularGridInterpolator, make_interp_spline


class Table1D:
    """Piecewise-linear y(x) on a strictly increasing axis."""

    def __init__(self, x, y) -> None:
        self.x = np.asarray(x, dtype=float)
        self.y = np.asarray(y, dtype=float)
        if self.x.size == 1:
            self._spline = None
        else:
            self._spline = make_interp_spline(self.x, self.y, k=1)

    def __call__(self, x) -> tuple[np.ndarray, np.ndarray]:
        """Return (y, clamped) at ``x``; ``clamped`` is True where x was outside the axis."""
        xa = np.asarray(x, dtype=float)
        if self._spline is None:
            return np.full(xa.shape, self.y[0]), np.zeros(xa.shape, dtype=bool)
        xc = np.clip(xa, self.x[0], self.x[-1])
        return self._spline(xc), xc != xa


class Table2D:
    """Bilinear z(x, y) on two strictly increasing axes; ``z[i, j]`` is at (x[i], y[j])."""

    def __init__(self, x, y, z) -> None:
        self.x = np.asarray(x, dtype=float)
        self.y = np.asarray(y, dtype=float)
        self.z = np.asarray(z, dtype=float)
        self._interp = RegularGridInterpolator((self.x, self.y), self.z, method="linear")

    def __call__(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        """Return (z, clamped) at (``x``, ``y``), broadcast together."""
        xa, ya = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        xc = np.clip(xa, self.x[0], self.x[-1])
        yc = np.clip(ya, self.y[0], self.y[-1])
        pts = np.stack([xc.ravel(), yc.ravel()], axis=-1)
        z = self._interp(pts).reshape(xa.shape)
        return z, (xc != xa) | (yc != ya)
