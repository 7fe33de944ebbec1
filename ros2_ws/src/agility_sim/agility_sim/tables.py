"""Interpolated data tables with explicit handling of points outside the axes.

Piecewise-linear (1-D) and bilinear (2-D) interpolation on strictly increasing axes. A
table may stack several quantities on the same axes (leading dimension), so that one axis
search serves them all.

Points outside a table are clamped to its edge and reported in a boolean mask, so the
caller can flag them (``FLAG_TABLE_CLAMPED``); nothing is extrapolated silently. The
results equal scipy's ``make_interp_spline(k=1)`` and ``RegularGridInterpolator`` on the
clamped points (tested), computed with one binary cell search per axis and precomputed
cell slopes.

The lookups are compiled kernels over a table packed into a flat float array (``blob``)
at an offset, so that a whole aircraft model is one array for the kernels
(agility_sim.model); the classes pack their table and give the numpy interface.

* 1-D: ``[n, k, nodes (n), 1/widths (n-1), node values (k, n-1), steps (k, n-1)]``;
* 2-D: ``[nx, ny, k, x nodes, 1/x widths, y nodes, 1/y widths, (4, k, cells)]``, per
  cell (i, j) = i (ny-1) + j the value at (i, j), its steps along y and x, and the twist,
  so that the bilinear form is z00 + ty dzy + tx (dzx + ty dzxy).
* layered 2-D (one quantity z(w, x, y), bilinear in (x, y) and linear in w between
  layers): ``[nw, w nodes, 1/w widths, 2-D blob of the nw layers as its quantities]``; one
  layer (nw = 1) is a 2-D table that ignores w.
"""

from __future__ import annotations

import numpy as np

from agility_sim.jit import flat_broadcast, inline, kernel


def _pack1(x: np.ndarray, rows: np.ndarray) -> np.ndarray:
    return np.concatenate([[x.size, rows.shape[0]], x, 1.0 / np.diff(x),
                           rows[:, :-1].ravel(), np.diff(rows, axis=1).ravel()])


def _pack2(x: np.ndarray, y: np.ndarray, zk: np.ndarray) -> np.ndarray:
    z00 = zk[:, :-1, :-1]
    dzy = zk[:, :-1, 1:] - z00
    dzx = zk[:, 1:, :-1] - z00
    dzxy = zk[:, 1:, 1:] - zk[:, 1:, :-1] - dzy
    cells = np.stack([c.reshape(zk.shape[0], -1) for c in (z00, dzy, dzx, dzxy)])
    return np.concatenate([[x.size, y.size, zk.shape[0]], x, 1.0 / np.diff(x), y,
                           1.0 / np.diff(y), cells.ravel()])


@inline
def locate(b, nodes, n, x):
    """(cell index, fraction within the cell, clamped) of ``x`` on the axis of ``n`` nodes
    at ``b[nodes:]`` (1/widths following); NaN stays NaN (and counts as clamped)."""
    lo, hi = b[nodes], b[nodes + n - 1]
    xc = lo if lo > x else x
    xc = hi if hi < xc else xc
    i, j = 0, n - 2
    while i < j:  # the last cell whose lower node is <= xc
        m = (i + j + 1) // 2
        if b[nodes + m] <= xc:
            i = m
        else:
            j = m - 1
    return i, (xc - b[nodes + i]) * b[nodes + n + i], xc != x


@inline
def locate1(b, o, x):
    """(cell, fraction, clamped) of ``x`` on the 1-D table at ``b[o:]``."""
    return locate(b, o + 2, int(b[o]), x)


@inline
def value1(b, o, k, i, t):
    """Quantity ``k`` of the 1-D table at ``b[o:]`` in cell ``i`` at fraction ``t``."""
    n, nk = int(b[o]), int(b[o + 1])
    y0 = o + 2 + 2 * n - 1 + k * (n - 1) + i
    return b[y0] + t * b[y0 + nk * (n - 1)]


@inline
def locate2(b, o, x, y):
    """(cell, x fraction, y fraction, clamped) on the 2-D table at ``b[o:]``."""
    nx, ny = int(b[o]), int(b[o + 1])
    i, tx, cx = locate(b, o + 3, nx, x)
    j, ty, cy = locate(b, o + 3 + 2 * nx - 1, ny, y)
    return i * (ny - 1) + j, tx, ty, cx or cy


@inline
def value2(b, o, k, cell, tx, ty):
    """Quantity ``k`` of the 2-D table at ``b[o:]`` in ``cell`` at fractions (tx, ty)."""
    nx, ny, nk = int(b[o]), int(b[o + 1]), int(b[o + 2])
    size = nk * (nx - 1) * (ny - 1)
    z00 = o + 3 + 2 * nx - 1 + 2 * ny - 1 + k * (nx - 1) * (ny - 1) + cell
    return (((ty * b[z00 + 3 * size] + b[z00 + 2 * size]) * tx + b[z00])
            + ty * b[z00 + size])


@inline
def locate3(b, o, w, x, y):
    """(layer, w fraction, cell, x fraction, y fraction, clamped) on the layered 2-D table
    at ``b[o:]``; a single layer ignores ``w``."""
    nw = int(b[o])
    o2 = o + 2 * nw if nw > 1 else o + 1  # past [nw, w nodes, 1/w widths], or [1]
    if nw > 1:
        i, tw, cw = locate(b, o + 1, nw, w)
    else:
        i, tw, cw = 0, 0.0, False
    cell, tx, ty, cxy = locate2(b, o2, x, y)
    return i, tw, cell, tx, ty, cw or cxy


@inline
def value3(b, o, i, tw, cell, tx, ty):
    """The layered 2-D table at ``b[o:]`` in layer cell ``i`` at fraction ``tw``."""
    nw = int(b[o])
    if nw == 1:
        return value2(b, o + 1, 0, cell, tx, ty)
    o2 = o + 2 * nw
    z0 = value2(b, o2, i, cell, tx, ty)
    return z0 + tw * (value2(b, o2, i + 1, cell, tx, ty) - z0)


@kernel
def _fields1(b, x, out, clamped):
    for n in range(x.size):
        i, t, c = locate1(b, 0, x[n])
        for k in range(out.shape[0]):
            out[k, n] = value1(b, 0, k, i, t)
        clamped[n] = c


@kernel
def _fields2(b, x, y, out, clamped):
    for n in range(x.size):
        cell, tx, ty, c = locate2(b, 0, x[n], y[n])
        for k in range(out.shape[0]):
            out[k, n] = value2(b, 0, k, cell, tx, ty)
        clamped[n] = c


@kernel
def _fields3(b, w, x, y, out, clamped):
    for n in range(x.size):
        i, tw, cell, tx, ty, c = locate3(b, 0, w[n], x[n], y[n])
        out[n] = value3(b, 0, i, tw, cell, tx, ty)
        clamped[n] = c


def _unpack(out: np.ndarray, clamped: np.ndarray, shape: tuple[int, ...]):
    """Per quantity one array of ``shape`` (0-d for a scalar point) and the clamped mask."""
    return [row.reshape(shape) for row in out], clamped.reshape(shape)


class Table1D:
    """y(x), piecewise linear; ``y`` has shape (n,) or (k, n) for k stacked quantities."""

    def __init__(self, x, y) -> None:
        self.x = np.asarray(x, dtype=float)
        self.y = np.asarray(y, dtype=float)
        if self.x.size < 2:
            raise ValueError("a table needs at least two points on its axis")
        self.quantities = self.y.reshape(-1, self.x.size).shape[0]
        #: the table packed for the kernels (see the module docstring)
        self.blob = _pack1(self.x, self.y.reshape(-1, self.x.size))

    def __call__(self, x) -> tuple[np.ndarray, np.ndarray]:
        """Return (y, clamped) at ``x``; y has shape x.shape or (k, *x.shape)."""
        values, clamped = self.fields(x)
        clamped = np.asarray(clamped)
        return np.stack(values).reshape(self.y.shape[:-1] + clamped.shape), clamped

    def fields(self, x) -> tuple[list[np.ndarray], np.ndarray]:
        """([y_0, ..., y_k-1], clamped) at ``x``: one array per quantity."""
        xa = np.asarray(x, dtype=float)
        flat = np.ascontiguousarray(xa.ravel())
        out = np.empty((self.quantities, flat.size))
        clamped = np.empty(flat.size, dtype=bool)
        _fields1(self.blob, flat, out, clamped)
        return _unpack(out, clamped, xa.shape)


class Table2D:
    """z(x, y), bilinear; ``z`` has shape (nx, ny) or (k, nx, ny)."""

    def __init__(self, x, y, z) -> None:
        self.x = np.asarray(x, dtype=float)
        self.y = np.asarray(y, dtype=float)
        self.z = np.asarray(z, dtype=float)
        if self.x.size < 2 or self.y.size < 2:
            raise ValueError("a 2-D table needs at least two points on each axis")
        zk = self.z.reshape(-1, self.x.size, self.y.size)
        self.quantities = zk.shape[0]
        #: the table packed for the kernels (see the module docstring)
        self.blob = _pack2(self.x, self.y, zk)

    def __call__(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        """Return (z, clamped) at (``x``, ``y``), broadcast together."""
        values, clamped = self.fields(x, y)
        clamped = np.asarray(clamped)
        return np.stack(values).reshape(self.z.shape[:-2] + clamped.shape), clamped

    def fields(self, x, y) -> tuple[list[np.ndarray], np.ndarray]:
        """([z_0, ..., z_k-1], clamped) at (``x``, ``y``): one array per quantity."""
        shape, (fx, fy) = flat_broadcast(x, y)
        out = np.empty((self.quantities, fx.size))
        clamped = np.empty(fx.size, dtype=bool)
        _fields2(self.blob, fx, fy, out, clamped)
        return _unpack(out, clamped, shape)


class LayeredTable2D:
    """z(w, x, y): 2-D tables z(x, y) on common axes for the layers of an axis w, bilinear
    in (x, y) and linear in w between layers; ``z`` has shape (nw, nx, ny). With one layer
    (``w`` None) it is the 2-D table z(x, y) and ignores w."""

    def __init__(self, w, x, y, z) -> None:
        self.x = np.asarray(x, dtype=float)
        self.y = np.asarray(y, dtype=float)
        self.z = np.asarray(z, dtype=float).reshape(-1, self.x.size, self.y.size)
        self.w = None if w is None else np.asarray(w, dtype=float)
        nw = self.z.shape[0]
        if (self.w is None) != (nw == 1) or (self.w is not None and self.w.size != nw):
            raise ValueError("one layer without a w axis, or one layer per w node")
        if self.x.size < 2 or self.y.size < 2:
            raise ValueError("a 2-D table needs at least two points on each axis")
        head = [1.0] if self.w is None else np.concatenate([[nw], self.w, 1.0 / np.diff(self.w)])
        #: the table packed for the kernels (see the module docstring)
        self.blob = np.concatenate([head, _pack2(self.x, self.y, self.z)])

    def fields(self, w, x, y) -> tuple[list[np.ndarray], np.ndarray]:
        """([z], clamped) at (``w``, ``x``, ``y``), broadcast together."""
        shape, (fw, fx, fy) = flat_broadcast(w, x, y)
        out = np.empty(fx.size)
        clamped = np.empty(fx.size, dtype=bool)
        _fields3(self.blob, fw, fx, fy, out, clamped)
        return _unpack(out[None, :], clamped, shape)
