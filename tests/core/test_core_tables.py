"""The fast tables against scipy: make_interp_spline(k=1) and RegularGridInterpolator.

Random axes (strictly increasing, uneven), random values, random points inside and outside
the axes. Outside points must equal scipy on the clamped point and be flagged.
"""

from __future__ import annotations

import numpy as np
import pytest
from agility_sim.tables import Table1D, Table2D
from scipy.interpolate import RegularGridInterpolator, make_interp_spline

RNG = np.random.default_rng(19910901)


def _axis(n, lo, hi):
    x = np.sort(RNG.uniform(lo, hi, n))
    return np.unique(x)


@pytest.mark.parametrize("n", [2, 3, 12])
def test_table1d_equals_scipy_linear_spline(n):
    x = _axis(n, 0.0, 2.5)
    y = RNG.normal(size=x.size)
    spline = make_interp_spline(x, y, k=1)
    pts = RNG.uniform(x[0], x[-1], 2000)
    pts[:3] = x[0], x[-1], x[x.size // 2]  # the nodes themselves
    got, clamped = Table1D(x, y)(pts)
    np.testing.assert_allclose(got, spline(pts), rtol=0, atol=1e-12)
    assert not np.any(clamped)


def test_table1d_clamps_and_flags():
    x = _axis(8, 0.0, 2.5)
    y = RNG.normal(size=x.size)
    spline = make_interp_spline(x, y, k=1)
    pts = RNG.uniform(x[0] - 1.0, x[-1] + 1.0, 2000)
    got, clamped = Table1D(x, y)(pts)
    outside = (pts < x[0]) | (pts > x[-1])
    assert outside.any() and (~outside).any()
    np.testing.assert_array_equal(clamped, outside)
    np.testing.assert_allclose(got, spline(np.clip(pts, x[0], x[-1])), rtol=0, atol=1e-12)
    assert np.all(got[pts < x[0]] == y[0]) and np.all(got[pts > x[-1]] == y[-1])


def test_table1d_stacked_and_shapes():
    x = _axis(10, 0.0, 2.5)
    ys = RNG.normal(size=(5, x.size))
    pts = RNG.uniform(-0.5, 3.0, (4, 7))
    got, clamped = Table1D(x, ys)(pts)
    assert got.shape == (5, 4, 7) and clamped.shape == (4, 7)
    for k in range(5):
        ref = make_interp_spline(x, ys[k], k=1)(np.clip(pts, x[0], x[-1]))
        np.testing.assert_allclose(got[k], ref, rtol=0, atol=1e-12)
    scalar, flag = Table1D(x, ys)(1.0)
    assert scalar.shape == (5,) and np.ndim(flag) == 0


@pytest.mark.parametrize("shape", [(2, 2), (3, 7), (9, 10)])
def test_table2d_equals_scipy_regular_grid(shape):
    x = _axis(shape[0], -100.0, 20000.0)
    y = _axis(shape[1], 0.0, 2.5)
    z = RNG.normal(size=(x.size, y.size))
    rgi = RegularGridInterpolator((x, y), z, method="linear")
    px = RNG.uniform(x[0], x[-1], 3000)
    py = RNG.uniform(y[0], y[-1], 3000)
    got, clamped = Table2D(x, y, z)(px, py)
    np.testing.assert_allclose(got, rgi(np.column_stack([px, py])), rtol=0, atol=1e-12)
    assert not np.any(clamped)


def test_table2d_clamps_and_flags_each_axis():
    x = _axis(9, 0.0, 18000.0)
    y = _axis(10, 0.0, 2.5)
    zs = RNG.normal(size=(3, x.size, y.size))
    px = RNG.uniform(x[0] - 3000.0, x[-1] + 3000.0, 4000)
    py = RNG.uniform(y[0] - 0.5, y[-1] + 0.5, 4000)
    got, clamped = Table2D(x, y, zs)(px, py)
    outside = (px < x[0]) | (px > x[-1]) | (py < y[0]) | (py > y[-1])
    assert outside.sum() > 100 and (~outside).sum() > 100
    np.testing.assert_array_equal(clamped, outside)
    pc = np.column_stack([np.clip(px, x[0], x[-1]), np.clip(py, y[0], y[-1])])
    for k in range(3):
        ref = RegularGridInterpolator((x, y), zs[k], method="linear")(pc)
        np.testing.assert_allclose(got[k], ref, rtol=0, atol=1e-12)


def test_table2d_broadcasts_scalar_and_array():
    x, y = _axis(4, 0.0, 10.0), _axis(5, 0.0, 2.0)
    z = RNG.normal(size=(x.size, y.size))
    tab = Table2D(x, y, z)
    py = np.linspace(y[0], y[-1], 11)
    got, _ = tab(5.0, py)
    ref = RegularGridInterpolator((x, y), z)(np.column_stack([np.full(11, 5.0), py]))
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12)


def test_tables_need_two_points():
    with pytest.raises(ValueError):
        Table1D([0.0], [1.0])
    with pytest.raises(ValueError):
        Table2D([0.0], [0.0, 1.0], [[1.0, 2.0]])


def test_single_quantity_tables_scalar_and_array():
    """A table of one quantity returns x's shape: () for a scalar (the F-99A's roll-capture
    and roll-rate tables are of this kind)."""
    one = Table1D([0.0, 1.0, 3.0], [0.0, 2.0, 3.0])
    y, c = one(0.5)
    assert np.shape(y) == () and float(y) == pytest.approx(1.0, rel=1e-15) and not c
    y, c = one(np.array([0.5, 2.0, 4.0]))
    np.testing.assert_allclose(y, [1.0, 2.5, 3.0], rtol=1e-15)
    np.testing.assert_array_equal(c, [False, False, True])
    flat = Table2D([0.0, 1.0], [0.0, 1.0], [[0.0, 1.0], [2.0, 3.0]])
    z, c = flat(0.5, 0.5)
    assert np.shape(z) == () and float(z) == pytest.approx(1.5, rel=1e-15) and not c
    z, _ = flat(np.array([[0.5], [1.0]]), np.array([0.25, 0.75]))
    assert z.shape == (2, 2)
    np.testing.assert_allclose(z, [[1.25, 1.75], [2.25, 2.75]], rtol=1e-15)


@pytest.mark.parametrize("nodes", [2, 3, 12, 40])
def test_cell_search_same_for_any_batch_size(nodes):
    """The cells, fractions and values are identical for a point looked up alone, in a
    small batch or in a large one, nodes and clamped points too."""
    x = _axis(nodes, -1.0, 4.0)
    assert x.size == nodes
    y = RNG.normal(size=(3, x.size))
    pts = RNG.uniform(x[0] - 0.5, x[-1] + 0.5, 4097)
    pts[:nodes] = x
    table = Table1D(x, y)
    whole, c_whole = table(pts)
    parts = [table(chunk) for chunk in np.array_split(pts, 8)]
    np.testing.assert_array_equal(whole, np.concatenate([p[0] for p in parts], axis=1))
    np.testing.assert_array_equal(c_whole, np.concatenate([p[1] for p in parts]))
    one = np.array([[table(float(p))[0][k] for p in pts[:200]] for k in range(3)])
    np.testing.assert_array_equal(whole[:, :200], one)
