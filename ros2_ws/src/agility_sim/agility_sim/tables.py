"""Interpolated data tables with explicit handling of points outside the axes.

Piecewise-linear (1-D) and bilinear (2-D) interpolation on strictly increasing axes. A
table may stack several quantities on the same axes (leading dimension), so that one axis
search serves them all: the hot path of a batch of thousands of aircraft.

Points outside a table are clamped to its edge and reported in a boolean mask, so the
caller can flag them (``FLAG_TABLE_CLAMPED``); nothing is extrapolated silently. The
results equal scipy's ``make_interp_spline(k=1)`` and ``RegularGridInterpolator`` on the
clamped points (tested), computed with one cell search per axis and precomputed cell
slopes (the hot path of a batch).
"""

from __future__ import annotations

import bisect

import numpy as np

#: Batches larger than _SEARCH_MAX on axes up to _SHORT_AXIS points are searched by
#: comparisons against every inner node (faster there than a binary search); the rest by
#: ``np.searchsorted``. Both give the same cell (NaN: either, its fraction is NaN).
_SHORT_AXIS = 16
_SEARCH_MAX = 2048


class _Axis:
    """A strictly increasing axis prepared for fast cell location."""

    def __init__(self, x: np.ndarray) -> None:
        self.x = x
        self.lo, self.hi = float(x[0]), float(x[-1])
        self.inner = np.ascontiguousarray(x[1:-1])
        self.inner_col = self.inner.reshape(-1, 1)
        self.inv_width = 1.0 / np.diff(x)
        self.last_cell = x.size - 2
        self._nodes = [float(v) for v in x]
        self._inv_width = [float(v) for v in self.inv_width]

    def locate(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Cell index, fraction within the cell, and clamped mask of ``x``."""
        if x.ndim == 0:  # one aircraft: plain floats, the same IEEE arithmetic, far faster
            xf = float(x)
            xc = min(max(xf, self.lo), self.hi)  # NaN stays NaN (and counts as clamped)
            i = max(min(bisect.bisect_right(self._nodes, xc) - 1, self.last_cell), 0)
            return i, (xc - self._nodes[i]) * self._inv_width[i], xc != xf
        xc = np.minimum(np.maximum(x, self.lo), self.hi)  # np.clip's values, two ufunc calls
        # the cell: the number of inner nodes <= x (x is within the axis now)
        if xc.size > _SEARCH_MAX and self.x.size <= _SHORT_AXIS:
            below = (xc.reshape(1, -1) >= self.inner_col).view(np.uint8)
            i = below.sum(axis=0, dtype=np.uint8).astype(np.intp).reshape(xc.shape)
        else:
            i = np.searchsorted(self.inner, xc, side="right")
        t = (xc - self.x.take(i)) * self.inv_width.take(i)
        return i, t, xc != x


def _locate(axis: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cell index, fraction within the cell, and clamped mask of ``x`` on ``axis``."""
    return _Axis(axis).locate(np.asarray(x, dtype=float))


class Table1D:
    """y(x), piecewise linear; ``y`` has shape (n,) or (k, n) for k stacked quantities."""

    def __init__(self, x, y) -> None:
        self.x = np.asarray(x, dtype=float)
        self.y = np.asarray(y, dtype=float)
        if self.x.size < 2:
            raise ValueError("a table needs at least two points on its axis")
        self._axis = _Axis(self.x)
        rows = self.y.reshape(-1, self.x.size)
        # per quantity: the node values and the steps to the next node, stacked so that one
        # take per array serves every quantity
        self._y0 = np.ascontiguousarray(rows[:, :-1])
        self._dy = np.ascontiguousarray(np.diff(rows, axis=1))
        self._rows_scalar = [(list(y0), list(dy))
                             for y0, dy in zip(self._y0, self._dy, strict=True)]

    def __call__(self, x) -> tuple[np.ndarray, np.ndarray]:
        """Return (y, clamped) at ``x``; y has shape x.shape or (k, *x.shape)."""
        values, clamped = self.fields(x)
        clamped = np.asarray(clamped)
        return np.stack(values).reshape(self.y.shape[:-1] + clamped.shape), clamped

    def fields(self, x) -> tuple[list[np.ndarray], np.ndarray]:
        """([y_0, ..., y_k-1], clamped) at ``x``: one array per quantity (the hot path)."""
        xa = np.asarray(x, dtype=float)
        i, t, clamped = self._axis.locate(xa)
        if xa.ndim == 0:
            return [y0[i] + t * dy[i] for y0, dy in self._rows_scalar], clamped
        return list(self._y0.take(i, axis=1) + t * self._dy.take(i, axis=1)), clamped


class Table2D:
    """z(x, y), bilinear; ``z`` has shape (nx, ny) or (k, nx, ny)."""

    def __init__(self, x, y, z) -> None:
        self.x = np.asarray(x, dtype=float)
        self.y = np.asarray(y, dtype=float)
        self.z = np.asarray(z, dtype=float)
        if self.x.size < 2 or self.y.size < 2:
            raise ValueError("a 2-D table needs at least two points on each axis")
        self._ax, self._ay = _Axis(self.x), _Axis(self.y)
        # Per quantity and cell (i, j), flattened as i*(ny-1) + j: the value at (i, j), its
        # steps along y and along x, and the twist, so that the bilinear form is
        # z00 + ty dzy + tx (dzx + ty dzxy).
        self._ncell_y = self.y.size - 1
        zk = self.z.reshape(-1, self.x.size, self.y.size)
        z00 = zk[:, :-1, :-1]
        dzy = zk[:, :-1, 1:] - z00
        dzx = zk[:, 1:, :-1] - z00
        dzxy = zk[:, 1:, 1:] - zk[:, 1:, :-1] - dzy
        # (4, quantities, cells): one take serves every quantity and coefficient
        self._cells = np.ascontiguousarray(
            np.stack([c.reshape(zk.shape[0], -1) for c in (z00, dzy, dzx, dzxy)]))
        self._cells_scalar = [tuple(list(self._cells[c, k]) for c in range(4))
                              for k in range(zk.shape[0])]

    def __call__(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        """Return (z, clamped) at (``x``, ``y``), broadcast together."""
        values, clamped = self.fields(x, y)
        clamped = np.asarray(clamped)
        return np.stack(values).reshape(self.z.shape[:-2] + clamped.shape), clamped

    def fields(self, x, y) -> tuple[list[np.ndarray], np.ndarray]:
        """([z_0, ..., z_k-1], clamped) at (``x``, ``y``): one array per quantity."""
        xa, ya = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        if xa.shape != ya.shape:
            xa, ya = np.broadcast_arrays(xa, ya)
        i, tx, cx = self._ax.locate(xa)
        j, ty, cy = self._ay.locate(ya)
        cell = i * self._ncell_y + j
        if xa.ndim == 0:
            # the same operations in the same order as the array path below
            return [((ty * dzxy[cell] + dzx[cell]) * tx + z00[cell]) + ty * dzy[cell]
                    for z00, dzy, dzx, dzxy in self._cells_scalar], cx | cy
        z00, dzy, dzx, dzxy = self._cells.take(cell, axis=2)  # each (quantities, *shape)
        z = ty * dzxy
        z += dzx
        z *= tx
        z += z00
        z += ty * dzy
        return list(z), cx | cy
