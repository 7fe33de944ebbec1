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

#: Axes up to this many points are searched by comparisons (faster than a binary search
#: for a batch); longer ones by ``np.searchsorted``. Both give the same cell.
_SHORT_AXIS = 16


class _Axis:
    """A strictly increasing axis prepared for fast cell location."""

    def __init__(self, x: np.ndarray) -> None:
        self.x = x
        self.lo, self.hi = float(x[0]), float(x[-1])
        self.inner = x[1:-1].reshape(-1, 1)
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
        xc = np.clip(x, self.lo, self.hi)
        if self.x.size <= _SHORT_AXIS:
            # number of inner nodes <= x, i.e. searchsorted(side="right") - 1, clipped
            below = (xc.reshape(1, -1) >= self.inner).view(np.uint8)
            i = below.sum(axis=0, dtype=np.uint8).astype(np.intp).reshape(xc.shape)
        else:
            i = np.minimum(np.searchsorted(self.x, xc, side="right") - 1, self.last_cell)
            i = np.maximum(i, 0)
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
        # per quantity: the node values and the steps to the next node (contiguous rows)
        self._rows = [(np.ascontiguousarray(r[:-1]), np.diff(r)) for r in rows]
        self._rows_scalar = [(list(y0), list(dy)) for y0, dy in self._rows]  # np.float64s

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
        return [y0.take(i) + t * dy.take(i) for y0, dy in self._rows], clamped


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
        self._cells = []
        for zk in self.z.reshape(-1, self.x.size, self.y.size):
            z00 = zk[:-1, :-1]
            dzy = zk[:-1, 1:] - z00
            dzx = zk[1:, :-1] - z00
            dzxy = zk[1:, 1:] - zk[1:, :-1] - dzy
            self._cells.append(tuple(np.ascontiguousarray(c).ravel()
                                     for c in (z00, dzy, dzx, dzxy)))
        self._cells_scalar = [tuple(list(c) for c in cells) for cells in self._cells]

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
        out = []
        for z00, dzy, dzx, dzxy in self._cells:
            z = ty * dzxy.take(cell)
            z += dzx.take(cell)
            z *= tx
            z += z00.take(cell)
            z += ty * dzy.take(cell)
            out.append(z)
        return out, cx | cy
