"""The equations of motion against analytic cases.

* A steady level turn turns at g sqrt(n_N^2 - 1)/V on a circle of radius
  V^2/(g sqrt(n_N^2 - 1)), where n_N = (L + T sin(alpha))/W is the normal_load_factor
  output (the N_z = L/W of ``load_factor`` leaves the thrust out; see aerodynamics.py).
* Along real maneuvers, dh_e/dt = P_s = V (T cos(alpha) - D)/W.
* A straight-and-level trim (Simulation.trim_level) holds V, h and gamma.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from agility_sim.aircraft import load_aircraft
from agility_sim.maneuvers import build_maneuver, fly
from agility_sim.sim import Simulation
from agility_sim.state import make_commands
from agility_sim.units import G0_MPS2 as G

ALT_M = 3048.0


@pytest.fixture(scope="module")
def f99a():
    return load_aircraft("f99a")


@pytest.fixture(scope="module")
def no_fuel(f99a):
    """The F-99A with no fuel flow, so a trimmed state is an exact equilibrium."""
    return dataclasses.replace(f99a, tsfc_max_per_s=0.0, tsfc_mil_per_s=0.0)


def _sustaining_throttle(sim, state):
    """The power level with P_s = 0 at the state's N_z (bisection; test-side)."""
    lo, hi = 0.0, 1.0
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        ps = sim.outputs(state._replace(throttle=np.asarray(mid))).specific_excess_power_mps
        lo, hi = (lo, mid) if ps > 0 else (mid, hi)
    return 0.5 * (lo + hi)


@pytest.mark.parametrize("mach, n_z", [(0.5, 3.0), (0.8, 5.0), (0.35, 1.5)])
def test_steady_level_turn_rate_and_radius(no_fuel, mach, n_z):
    sim = Simulation(no_fuel)
    state = sim.initial_state(ALT_M, mach, load_factor=n_z)
    state = state._replace(throttle=np.asarray(_sustaining_throttle(sim, state)))
    n_n = float(sim.outputs(state).normal_load_factor)
    assert n_n > n_z  # thrust at alpha adds to the normal force
    state = state._replace(bank_angle_rad=np.asarray(math.acos(1.0 / n_n)))
    v = float(state.true_airspeed_mps)
    rate = G * math.sqrt(n_n**2 - 1.0) / v
    radius = v**2 / (G * math.sqrt(n_n**2 - 1.0))
    cmd = make_commands(roll_value=float(state.bank_angle_rad), normal_value=n_z,
                        power_value=float(state.throttle))
    steps = 1000
    for _ in range(steps):
        state = sim.step(state, cmd)
    t = steps * sim.dt_s
    assert float(state.time_s) == pytest.approx(t, rel=1e-12)
    assert float(state.true_airspeed_mps) == pytest.approx(v, abs=1e-6)
    assert float(state.altitude_m) == pytest.approx(ALT_M, abs=1e-6)
    assert float(state.flight_path_angle_rad) == pytest.approx(0.0, abs=1e-9)
    assert float(state.heading_rad) == pytest.approx(rate * t, rel=1e-9)
    # on the circle: chord from the start = 2 R sin(psi/2)
    chord = math.hypot(float(state.north_m), float(state.east_m))
    assert chord == pytest.approx(2.0 * radius * math.sin(rate * t / 2.0), rel=1e-8)
    out = sim.outputs(state)
    assert float(out.normal_load_factor) == pytest.approx(n_n, rel=1e-9)
    assert float(out.load_factor) == pytest.approx(n_z, rel=1e-12)


def _trapezoid_check(h, n_max, rel=2e-4, abs_=5e-3):
    t = h["time_s"]
    he = h["specific_energy_m"]
    ps = h["specific_excess_power_mps"]
    assert np.all(np.diff(t) > 0)
    # dh_e/dt over each step against the mean P_s at its ends (the inputs are linear
    # within a step and kink only at step boundaries, so this is the consistent pairing)
    dhe = np.diff(he) / np.diff(t)
    err = np.abs(dhe - 0.5 * (ps[1:] + ps[:-1]))
    scale = np.max(np.abs(ps))
    # Where a limit starts or stops binding inside a step (the lift limit taking over from
    # n_max, say) P_s kinks within the step, and the trapezoid is only first-order there.
    n, avail = h["load_factor"], h["load_factor_available"]
    at_n_max = np.isclose(h["normal_load_factor"], n_max, rtol=1e-5, atol=0)
    regime = np.where(np.isclose(n, avail, rtol=1e-12, atol=0),
                      np.where(at_n_max, 1, 2), 0)  # free, at n_max, at the lift limit
    smooth = regime[1:] == regime[:-1]
    assert smooth.mean() > 0.99
    assert np.max(err[smooth]) <= rel * scale + abs_
    assert np.max(err) <= 2e-3 * scale
    # and in total: h_e(end) - h_e(0) = integral of P_s dt
    total = np.sum(0.5 * (ps[1:] + ps[:-1]) * np.diff(t))
    assert he[-1] - he[0] == pytest.approx(total, rel=1e-4, abs=0.05)
    # central differences away from input kinks agree as well
    central = (he[2:] - he[:-2]) / (t[2:] - t[:-2])
    assert np.median(np.abs(central - ps[1:-1])) <= 1e-4 * scale


@pytest.mark.parametrize("name", ["vertical_loop", "max_accel", "combat_cycle",
                                  "power_transition"])
@pytest.mark.slow
def test_energy_rate_equals_specific_excess_power(f99a, name):
    run = fly(build_maneuver(name), f99a)
    assert run.completed
    h = run.single()
    assert np.ptp(h["specific_excess_power_mps"]) > 50.0  # a maneuver, not a steady state
    _trapezoid_check(h, f99a.load_factor_max)


# Trimmable conditions: with the F-99A's idle thrust (fitted to Tables 10-12) its idle P_s
# at 1 g is positive between about M 0.3 and 0.9 at 10,000 ft, so level flight there needs
# the speed brake; these four need a power level between idle and max A/B.
TRIM_ALT_M = np.array([3048.0, 3048.0, 9000.0, 9000.0])
TRIM_MACHS = np.array([1.0, 1.5, 0.45, 2.0])


@pytest.mark.slow
def test_trim_level_is_an_equilibrium(no_fuel):
    """Trimmed at four conditions (one batch): T cos(alpha) = D, L + T sin(alpha) = W; then
    30 s with commands that hold the inputs keep V, h and gamma."""
    sim = Simulation(no_fuel)
    state = sim.trim_level(sim.initial_state(TRIM_ALT_M, TRIM_MACHS))
    out = sim.outputs(state)
    w, alpha = out.weight_n, out.angle_of_attack_rad
    np.testing.assert_allclose(out.thrust_n * np.cos(alpha) - out.drag_n, 0.0, atol=1e-6 * w[0])
    np.testing.assert_allclose(out.lift_n + out.thrust_n * np.sin(alpha), w, rtol=1e-9)
    assert np.all((out.throttle > 0.0) & (out.throttle < 1.0))
    v0 = state.true_airspeed_mps.copy()
    cmd = sim.hold_commands(state)
    for _ in range(3000):  # 30 s
        state = sim.step(state, cmd)
    np.testing.assert_allclose(state.time_s, 30.0, rtol=1e-12)
    np.testing.assert_allclose(state.true_airspeed_mps, v0, rtol=0, atol=1e-6)
    np.testing.assert_allclose(state.altitude_m, TRIM_ALT_M, rtol=0, atol=1e-6)
    np.testing.assert_allclose(state.flight_path_angle_rad, 0.0, rtol=0, atol=1e-9)
    assert np.all(state.heading_rad == 0.0) and np.all(state.east_m == 0.0)
    np.testing.assert_allclose(state.north_m, 30.0 * v0, rtol=1e-9)


@pytest.mark.slow
def test_trim_level_holds_while_burning_fuel(f99a):
    """With fuel flow the aircraft gets lighter; with N_z held it drifts only slowly."""
    sim = Simulation(f99a)
    state = sim.trim_level(sim.initial_state(TRIM_ALT_M, TRIM_MACHS))
    assert np.all((state.throttle > 0.0) & (state.throttle < 1.0))
    v0, w0 = state.true_airspeed_mps.copy(), state.weight_n.copy()
    cmd = sim.hold_commands(state)
    dv = dh = dg = 0.0
    for _ in range(1000):  # 10 s
        state = sim.step(state, cmd)
        dv = max(dv, float(np.max(np.abs(state.true_airspeed_mps - v0))))
        dh = max(dh, float(np.max(np.abs(state.altitude_m - TRIM_ALT_M))))
        dg = max(dg, float(np.max(np.abs(state.flight_path_angle_rad))))
    assert np.all(state.weight_n < w0)
    assert dv < 0.05 and dh < 0.05 and dg < 5e-5
