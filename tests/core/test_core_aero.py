"""The trimmed polar and its two induced-drag bases, against hand-worked numbers.

A made-up condition: q = 10,000 Pa, S = 30 m^2 (qS = 300 kN), W = 100 kN, N_z = 2,
T = 60 kN, C_L_alpha = 3 per rad, C_D0 = 0.02, K = 0.2, no speed brake:

* C_L = 2 x 100 / 300 = 0.6667, alpha = 0.2222 rad, T sin(alpha) = 13.224 kN;
* basis lift: C_D = 0.02 + 0.2 x 0.6667^2 = 0.108889, D = 32.667 kN;
* basis normal_force: C_N = (200 + 13.224) / 300 = 0.710746, C_D = 0.121032, D = 36.310 kN.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
import yaml
from agility_sim import aerodynamics
from agility_sim.aircraft import BUNDLED_DIR, load_aircraft, parse_aircraft

Q, S, W, N, T = 10_000.0, 30.0, 100_000.0, 2.0, 60_000.0
COEF = (3.0, 1.6, 0.02, 0.2, 0.06)  # C_L_alpha, C_Lmax, C_D0, K, speed-brake C_D


def test_lift_basis_by_hand():
    a = aerodynamics.trim_coefficients(COEF, False, Q, N, W, 0.0, S)
    assert a.lift_coefficient == pytest.approx(2.0 / 3.0, rel=1e-12)
    assert a.angle_of_attack_rad == pytest.approx(2.0 / 9.0, rel=1e-12)
    assert a.drag_n == pytest.approx(300_000.0 * (0.02 + 0.2 * (2.0 / 3.0) ** 2), rel=1e-12)
    assert a.drag_n == pytest.approx(32_666.7, abs=0.1)


def test_normal_force_basis_by_hand():
    a = aerodynamics.trim_coefficients(COEF, False, Q, N, W, 0.0, S, thrust_n=T)
    t_sin = T * math.sin(2.0 / 9.0)
    assert t_sin == pytest.approx(13_224.0, abs=1.0)
    c_n = (N * W + t_sin) / (Q * S)
    assert c_n == pytest.approx(0.710746, abs=1e-6)
    assert a.drag_n == pytest.approx(Q * S * (0.02 + 0.2 * c_n**2), rel=1e-12)
    assert a.drag_n == pytest.approx(36_310.0, abs=1.0)
    assert a.lift_n == pytest.approx(N * W, rel=1e-12)  # the lift itself is unchanged


def test_speedbrake_adds_its_coefficient():
    a0 = aerodynamics.trim_coefficients(COEF, False, Q, N, W, 0.0, S)
    a1 = aerodynamics.trim_coefficients(COEF, False, Q, N, W, 0.5, S)
    assert a1.drag_n - a0.drag_n == pytest.approx(Q * S * 0.06 * 0.5, rel=1e-12)


def _f99a_with_basis(basis: str):
    data = yaml.safe_load((BUNDLED_DIR / "f99a.yaml").read_text())
    data = copy.deepcopy(data)
    data["aerodynamics"]["induced_drag_basis"] = basis
    return parse_aircraft(data, f"<f99a {basis}>")


@pytest.mark.parametrize("basis", ["lift", "normal_force"])
def test_trim_normal_solves_the_normal_force(basis):
    """At a total normal load factor n, C_L_alpha alpha q S + T sin(alpha) = n W."""
    ac = _f99a_with_basis(basis)
    mach = np.array([0.3, 0.5, 0.8])
    q = np.array([8_000.0, 20_000.0, 40_000.0])
    n = np.array([1.0, 3.0, 7.0])
    a = aerodynamics.trim_normal(ac, 3000.0, q, mach, n, W, 0.0, S, T)
    cla = ac.aero_coefficients(mach)[0][0]
    alpha = a.angle_of_attack_rad
    np.testing.assert_allclose(cla * alpha * q * S + T * np.sin(alpha), n * W, rtol=1e-12)
    np.testing.assert_allclose(a.lift_n, cla * alpha * q * S, rtol=1e-12)
    k, cd0 = ac.aero_coefficients(mach)[0][3], ac.aero_coefficients(mach)[0][2]
    c = n * W / (q * S) if basis == "normal_force" else a.lift_n / (q * S)
    np.testing.assert_allclose(a.drag_n, q * S * (cd0 + k * c**2), rtol=1e-12)


def test_f99a_uses_the_normal_force_basis_and_the_default_is_lift():
    assert load_aircraft("f99a").induced_drag_basis == "normal_force"
    data = yaml.safe_load((BUNDLED_DIR / "f99a.yaml").read_text())
    del data["aerodynamics"]["induced_drag_basis"]
    assert parse_aircraft(data, "<no basis>").induced_drag_basis == "lift"


def test_the_simulator_pays_induced_drag_on_the_thrust_normal_force():
    """Same state, two bases: the drag differs by q S K (C_N^2 - C_L^2) exactly."""
    from agility_sim.sim import Simulation

    out = {}
    for basis in ("lift", "normal_force"):
        sim = Simulation(_f99a_with_basis(basis))
        state = sim.initial_state(3048.0, 0.4, load_factor=3.0)
        out[basis] = sim.outputs(state)
    o = out["normal_force"]
    qs = o.dynamic_pressure_pa * 300.0 * 0.3048**2
    k = load_aircraft("f99a").aero_coefficients(0.4)[0][3]
    c_l, c_n = o.lift_n / qs, o.normal_load_factor * o.weight_n / qs
    assert o.drag_n - out["lift"].drag_n == pytest.approx(qs * k * (c_n**2 - c_l**2),
                                                          rel=1e-9)
