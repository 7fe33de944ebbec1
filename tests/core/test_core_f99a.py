"""The F-99A hits the thesis's targets at 10,000 ft and 20,000 lb (docs/f99a.md).

Targets (Fox 1991): instantaneous turn rates 9.546 / 16.20 / 21.325 deg/s at M 0.2728 /
0.4 / 0.8 (Tables 20-22) within 1 %; the corner at M 0.6395 with 26.65 deg/s (Table 13)
within 1 %; McAtee's 1-g acceleration 19.59 / 20.91 / 21.69 KCAS/s and max-g bleed rate
14.09 / 1.186 / -19.87 KCAS/s within max(5 %, 0.5 KCAS/s). Checked through the library
(agility_metrics.point) and through the command line (``./agility point --json``).
"""

from __future__ import annotations

import json
import math
import pathlib
import subprocess

import numpy as np
import pytest
from agility_metrics.point import point_performance
from agility_sim.aircraft import load_aircraft
from agility_sim.units import DEG_RAD as DEG
from agility_sim.units import FT_M as FT
from agility_sim.units import G0_MPS2
from agility_sim.units import KT_MPS as KT

AGILITY = pathlib.Path(__file__).resolve().parents[2] / "agility"
ALT_M = 10000.0 * FT

# Mach: (ITR deg/s, 1-g acceleration KCAS/s, max-g bleed KCAS/s, n available,
#        (dV_CAS/dV_TAS)_h from docs/metrics.md §6)
TARGETS = {
    0.2728: (9.546, 19.59, 14.09, 1.821, 0.8667),
    0.4: (16.20, 20.91, 1.186, 3.917, 0.8746),
    0.8: (21.325, 21.69, -19.87, 10.0, 0.9118),
}
CORNER_MACH, CORNER_RATE_DEG_S = 0.6395, 26.65


def _mcatee_tol(target_kcas_s):
    return max(0.05 * abs(target_kcas_s), 0.5)


@pytest.fixture(scope="module")
def f99a():
    return load_aircraft("f99a")


def test_configuration(f99a):
    """Table 1: S 300 ft^2, W 20,000 lb, W/S 66.7, T/W 1.66 at sea level, M 2.5 limit."""
    assert f99a.wing_area_m2 == pytest.approx(300.0 * FT**2, rel=1e-12)
    assert f99a.weight_n == pytest.approx(20000.0 * 4.4482216152605, rel=1e-12)
    assert f99a.load_factor_max == 10.0 and f99a.mach_max == 2.5
    pp = point_performance(f99a, 0.0, 0.05)
    assert pp.wing_loading_pa / 47.880259 == pytest.approx(66.67, abs=0.01)
    t_static = f99a.thrust_n(0.0, 0.0)[0][2]
    assert t_static / f99a.weight_n == pytest.approx(1.66, abs=1e-4)


@pytest.mark.parametrize("mach", sorted(TARGETS))
def test_targets_library(f99a, mach):
    itr, accel, bleed, n_avail, _ = TARGETS[mach]
    pp = point_performance(f99a, ALT_M, mach)
    assert pp.turn_rate_instantaneous_rad_s / DEG == pytest.approx(itr, rel=0.01)
    assert pp.load_factor_available == pytest.approx(n_avail, rel=0.01)
    assert pp.cas_rate_1g_mps2 / KT == pytest.approx(accel, abs=_mcatee_tol(accel))
    assert pp.cas_rate_max_g_mps2 / KT == pytest.approx(bleed, abs=_mcatee_tol(bleed))
    # the turn rate is the level-turn one, g sqrt(n^2 - 1)/V, at the available N_z = L/W
    v = mach * 1077.4 * FT
    n = pp.load_factor_available
    assert pp.turn_rate_instantaneous_rad_s == pytest.approx(
        G0_MPS2 * math.sqrt(n * n - 1.0) / v, rel=2e-4)


def test_targets_library_vectorised(f99a):
    machs = np.array(sorted(TARGETS))
    pp = point_performance(f99a, np.full(3, ALT_M), machs)
    for i, m in enumerate(machs):
        one = point_performance(f99a, ALT_M, float(m))
        for field in pp._fields:
            assert np.broadcast_to(getattr(pp, field), machs.shape)[i] == pytest.approx(
                float(getattr(one, field)), rel=1e-12), field


def test_corner(f99a):
    pp = point_performance(f99a, ALT_M, CORNER_MACH)
    assert pp.corner_mach == pytest.approx(CORNER_MACH, rel=0.01)
    assert pp.corner_speed_mps == pytest.approx(689.0 * FT, rel=0.01)
    at_corner = point_performance(f99a, ALT_M, float(pp.corner_mach))
    assert at_corner.turn_rate_instantaneous_rad_s / DEG == pytest.approx(CORNER_RATE_DEG_S,
                                                                          rel=0.01)
    assert at_corner.load_factor_available == pytest.approx(10.0, rel=1e-9)
    # the corner is where the instantaneous turn rate peaks (MITR) over a Mach sweep
    machs = np.linspace(0.3, 1.2, 901)
    sweep = point_performance(f99a, np.full(machs.shape, ALT_M), machs)
    best = int(np.argmax(sweep.turn_rate_instantaneous_rad_s))
    assert machs[best] == pytest.approx(CORNER_MACH, abs=0.002)
    assert sweep.turn_rate_instantaneous_rad_s[best] / DEG == pytest.approx(CORNER_RATE_DEG_S,
                                                                           rel=0.01)


def _point_json(mach, alt_ft=10000.0):
    proc = subprocess.run([str(AGILITY), "point", "--aircraft", "f99a", "--alt-ft", str(alt_ft),
                           "--mach", str(mach), "--json"], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


CLI_KEYS = ("corner_mach", "load_factor_available", "turn_rate_instantaneous_rad_s",
            "turn_rate_sustained_rad_s", "specific_excess_power_mps", "cas_rate_1g_mps2",
            "cas_rate_max_g_mps2")


@pytest.mark.slow
@pytest.mark.parametrize("mach", sorted(TARGETS))
def test_targets_cli(mach):
    itr, accel, bleed, _, dcas_dtas = TARGETS[mach]
    d = _point_json(mach)
    for key in CLI_KEYS:
        assert isinstance(d[key], float), key
    assert d["turn_rate_instantaneous_rad_s"] / DEG == pytest.approx(itr, rel=0.01)
    assert d["cas_rate_1g_mps2"] / KT == pytest.approx(accel, abs=_mcatee_tol(accel))
    assert d["cas_rate_max_g_mps2"] / KT == pytest.approx(bleed, abs=_mcatee_tol(bleed))
    assert d["corner_mach"] == pytest.approx(CORNER_MACH, rel=0.01)
    assert d["turn_rate_sustained_rad_s"] <= d["turn_rate_instantaneous_rad_s"] + 1e-12
    # P_s (1 g) = V dV/dt / g, with dV/dt from the CAS rate and docs/metrics.md §6's dV_CAS/dV
    v = mach * 1077.4 * FT
    dv_dt = d["cas_rate_1g_mps2"] / dcas_dtas
    assert d["specific_excess_power_mps"] == pytest.approx(v * dv_dt / G0_MPS2, rel=1e-3)


@pytest.mark.slow
def test_corner_cli():
    d = _point_json(CORNER_MACH)
    assert d["corner_mach"] == pytest.approx(CORNER_MACH, rel=0.01)
    assert d["load_factor_available"] == pytest.approx(10.0, rel=0.01)
    assert d["turn_rate_instantaneous_rad_s"] / DEG == pytest.approx(CORNER_RATE_DEG_S, rel=0.01)
