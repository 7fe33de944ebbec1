"""The atmosphere against hand-copied US Standard Atmosphere 1976 table values, and the
calibrated airspeed against its definition and docs/metrics.md §0.

The 1976 values (geometric altitude) are the printed table's: T to 0.001 K, p and rho to
five significant digits, a to 0.01 m/s. The 10,000 ft values are docs/metrics.md §0's, in
English units, converted here with their own factors (not the code's).
"""

from __future__ import annotations

import numpy as np
import pytest
from agility_sim.atmosphere import atmosphere, calibrated_airspeed, cas_to_mach
from agility_sim.errors import InputRangeError
from agility_sim.units import KT_MPS as KT

# altitude [m]: (T [K], p [Pa], rho [kg/m^3], a [m/s]); US Standard Atmosphere 1976.
TABLE_1976 = {
    0.0: (288.150, 101325.0, 1.2250, 340.29),
    1000.0: (281.651, 89876.0, 1.1117, 336.43),
    5000.0: (255.676, 54048.0, 0.73643, 320.55),
    11000.0: (216.774, 22699.0, 0.36480, 295.15),
    15000.0: (216.650, 12111.0, 0.19476, 295.07),
    20000.0: (216.650, 5529.3, 0.088910, 295.07),
}

# 10,000 ft, docs/metrics.md §0: T 268.34 K, p 1455.3 lb/ft^2, rho 0.0017553 slug/ft^3,
# a 1077.4 ft/s. Conversions: 1 lbf/ft^2 = 47.880259 Pa, 1 slug/ft^3 = 515.37882 kg/m^3.
# These four digits are those of *geopotential* 10,000 ft (geometric 3049.46 m,
# r0 = 6,356,766 m); at geometric 3048 m, where the core flies "10,000 ft", p and rho are
# 2.2e-4 and 1.1e-4 higher (1455.6 lb/ft^2, 0.0017555 slug/ft^3), T 268.35 K.
ALT_10K_M = 3048.0
ALT_10K_GEOPOTENTIAL_M = 3048.0 * 6356766.0 / (6356766.0 - 3048.0)
T_10K, P_10K = 268.34, 1455.3 * 47.880259
RHO_10K, A_10K = 0.0017553 * 515.37882, 1077.4 * 0.3048



def _check(atm, t, p, rho, a, rel=1e-4):
    assert atm.temperature_k == pytest.approx(t, abs=0.005)
    assert atm.pressure_pa == pytest.approx(p, rel=rel)
    assert atm.density_kgpm3 == pytest.approx(rho, rel=rel)
    assert atm.speed_of_sound_mps == pytest.approx(a, abs=0.006)


@pytest.mark.parametrize("h", sorted(TABLE_1976))
def test_table_values_scalar(h):
    t, p, rho, a = TABLE_1976[h]
    atm = atmosphere(h)
    assert np.ndim(atm.temperature_k) == 0
    _check(atm, t, p, rho, a)


def test_table_values_array():
    hs = np.array(sorted(TABLE_1976))
    atm = atmosphere(hs)
    assert atm.pressure_pa.shape == hs.shape
    for i, h in enumerate(hs):
        t, p, rho, a = TABLE_1976[h]
        _check(type(atm)(*(f[i] for f in atm)), t, p, rho, a)
    grid = atmosphere(hs.reshape(2, 3))
    assert grid.density_kgpm3.shape == (2, 3)
    np.testing.assert_array_equal(grid.density_kgpm3.ravel(), atm.density_kgpm3)


def test_10000_ft_metrics_values():
    atm = atmosphere(ALT_10K_GEOPOTENTIAL_M)
    assert atm.temperature_k == pytest.approx(T_10K, abs=0.005)
    assert atm.pressure_pa == pytest.approx(P_10K, rel=5e-5)
    assert atm.density_kgpm3 == pytest.approx(RHO_10K, rel=5e-5)
    assert atm.speed_of_sound_mps == pytest.approx(A_10K, abs=0.05 * 0.3048)
    # geometric 10,000 ft: the same to within the 4.8-ft basis difference
    geo = atmosphere(ALT_10K_M)
    assert geo.temperature_k == pytest.approx(268.3475, abs=0.001)
    assert geo.pressure_pa == pytest.approx(1455.6 * 47.880259, rel=5e-5)
    assert geo.density_kgpm3 == pytest.approx(0.0017555 * 515.37882, rel=5e-5)
    assert geo.speed_of_sound_mps == pytest.approx(A_10K, abs=0.05 * 0.3048)


def test_gas_law_and_density_gradient():
    """p = rho R T, a = sqrt(1.4 R T) and d(rho)/dh against a central difference."""
    h = np.arange(500.0, 25000.0, 1000.0)  # clear of the lapse-rate breaks (11.02, 20.06 km)
    atm = atmosphere(h)
    np.testing.assert_allclose(atm.pressure_pa, atm.density_kgpm3 * 287.05287 * atm.temperature_k,
                               rtol=1e-6)
    np.testing.assert_allclose(atm.speed_of_sound_mps,
                               np.sqrt(1.4 * 287.05287 * atm.temperature_k), rtol=1e-6)
    dh = 50.0
    fd = (atmosphere(h + dh).density_kgpm3 - atmosphere(h - dh).density_kgpm3) / (2 * dh)
    np.testing.assert_allclose(atm.density_gradient_kgpm4, fd, rtol=2e-3)


def test_out_of_range_is_clamped_or_refused():
    assert atmosphere(40000.0).pressure_pa == atmosphere(30000.0).pressure_pa
    with pytest.raises(InputRangeError, match="altitude_m"):
        atmosphere(40000.0, check=True)
    with pytest.raises(InputRangeError, match="altitude_m"):
        atmosphere(np.array([0.0, -5000.0]), check=True)


@pytest.mark.parametrize("mach", [0.1, 0.3, 0.6, 0.9, 0.99, 1.2, 1.5, 2.0, 2.5])
def test_cas_equals_tas_at_sea_level(mach):
    """By definition CAS = TAS at sea-level standard conditions, sub- and supersonic."""
    atm = atmosphere(0.0)
    tas = mach * atm.speed_of_sound_mps
    assert calibrated_airspeed(mach, atm.pressure_pa) == pytest.approx(tas, rel=1e-6)


@pytest.mark.parametrize("mach, kcas", [(0.2728, 150.1), (0.4, 220.8), (0.8, 448.6)])
def test_cas_at_10000_ft(mach, kcas):
    """docs/metrics.md §0: M 0.2728 = 150.1 KCAS, 0.4 = 220.8 KCAS, 0.8 = 448.6 KCAS."""
    p = atmosphere(ALT_10K_M).pressure_pa
    assert calibrated_airspeed(mach, p) / KT == pytest.approx(kcas, abs=0.06)


def test_cas_array_and_monotonic():
    p = atmosphere(ALT_10K_M).pressure_pa
    m = np.linspace(0.05, 2.5, 200)
    cas = calibrated_airspeed(m, p)
    assert cas.shape == m.shape
    assert np.all(np.diff(cas) > 0)
    # continuous through M = 1 and through CAS = a0 (about M 1.2 at 10,000 ft)
    assert np.max(np.diff(cas)) < 3.0 * np.median(np.diff(cas))


def test_cas_to_mach_round_trip():
    p = atmosphere(np.array([0.0, 3048.0, 9000.0])).pressure_pa
    m = np.array([0.2, 0.5, 0.9])
    np.testing.assert_allclose(cas_to_mach(calibrated_airspeed(m, p), p), m, rtol=1e-12)
