"""Pure metric functions (agility_metrics.metrics) against hand-worked cases.

No simulator: every time history here is synthetic, built from closed-form motion, and
every expected value is worked out independently of the code under test (by hand, by a
closed form or by a different numerical route).
"""

from __future__ import annotations

import ast
import math
import pathlib

import numpy as np
import pytest
from agility_metrics.metrics import derivatives, dorn, eidetics, herbst, kalviste, mcatee
from agility_metrics.metrics import events as ev
from agility_metrics.metrics.result import MetricResult
from agility_sim.units import DEG_RAD as DEG
from agility_sim.units import FT_M as FT
from agility_sim.units import G0_MPS2 as G
from agility_sim.units import KT_MPS as KT

PKG = pathlib.Path(__file__).resolve().parents[2] / "ros2_ws/src/agility_metrics/agility_metrics"


def test_metric_core_imports_neither_ros_nor_the_simulator():
    """The metric functions need no simulator: of the core they read only its units."""
    for path in (PKG / "metrics").glob("*.py"):
        tree = ast.parse(path.read_text())
        names = [a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names]
        names += [n.module or "" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)]
        for name in names:
            if name == "agility_sim.units":
                continue
            assert not name.startswith(("rclpy", "agility_sim", "agility_msgs")), (path, name)


# ---- derivatives and events --------------------------------------------------------------
def test_derivatives_exact_on_parabolas():
    t = np.cumsum(np.r_[0.0, np.full(40, 0.01), np.full(40, 0.03)])  # uneven spacing too
    y = 3.0 - 2.0 * t + 5.0 * t**2
    exact = -2.0 + 10.0 * t
    assert derivatives.central(t, y) == pytest.approx(exact, abs=1e-9)
    c = derivatives.causal(t, y)
    assert c[2:] == pytest.approx(exact[2:], abs=1e-9)
    assert c[0] == 0.0 and c[1] == pytest.approx((y[1] - y[0]) / (t[1] - t[0]))
    tu = np.arange(0.0, 2.0, 0.01)
    yu = np.sin(3.0 * tu)
    # quadratic fit over +-0.04 s: the derivative's bias is about 27 x 0.0016 / 10
    assert derivatives.smoothed(tu, yu, 9)[5:-5] == pytest.approx(3.0 * np.cos(3.0 * tu[5:-5]),
                                                                 abs=6e-3)


def test_crossing_and_hold():
    t = np.arange(0.0, 1.0001, 0.1)
    y = 10.0 * t  # reaches 3.5 at t = 0.35
    when, k = ev.crossing_time(t, y, 3.5)
    assert when == pytest.approx(0.35) and k == 4
    assert ev.crossing_time(t, y, 20.0) == (pytest.approx(math.nan, nan_ok=True), -1)
    cond = np.array([0, 1, 1, 0, 1, 1, 1, 1, 1, 0, 0], dtype=bool)
    # samples 4..8 stand for (0.3, 0.8]: 0.5 s held
    assert ev.held_from(t, cond, 0.5) == 4
    assert ev.held_from(t, cond, 0.6) == -1
    assert ev.mean_over(t, y, 0.2, 0.6) == pytest.approx(4.0)


# ---- Herbst -------------------------------------------------------------------------------
def _synthetic_flight(n_samples: int = 4001, dt: float = 0.0025):
    """A 3-D point-mass flight integrated from smooth force histories (independent RK4)."""
    t = np.arange(n_samples) * dt
    w = 90000.0 - 3.0 * t  # weight falling 3 N/s
    thrust = 60000.0 + 8000.0 * np.sin(0.7 * t)
    drag = 30000.0 + 5000.0 * t
    alpha = 0.08 + 0.03 * np.sin(1.1 * t)
    nn = 2.0 + 1.5 * np.sin(0.5 * t)  # total normal force / W
    bank = 0.4 + 0.3 * t - 0.05 * t**2

    def f(k_t, x):
        v, gam, psi = x
        i = np.interp(k_t, t, np.arange(t.size))
        lo = int(min(i, t.size - 2))
        fr = i - lo

        def at(a):
            return a[lo] + fr * (a[lo + 1] - a[lo])

        a_, th, d_, n_, ph, ww = at(alpha), at(thrust), at(drag), at(nn), at(bank), at(w)
        return np.array([G * (th * math.cos(a_) - d_) / ww - G * math.sin(gam),
                         G * (n_ * math.cos(ph) - math.cos(gam)) / v,
                         G * n_ * math.sin(ph) / (v * math.cos(gam))])

    x = np.zeros((t.size, 3))
    x[0] = (200.0, 0.05, 0.0)
    for k in range(t.size - 1):
        k1 = f(t[k], x[k])
        k2 = f(t[k] + dt / 2, x[k] + dt / 2 * k1)
        k3 = f(t[k] + dt / 2, x[k] + dt / 2 * k2)
        k4 = f(t[k] + dt, x[k] + dt * k3)
        x[k + 1] = x[k] + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return {"time_s": t, "true_airspeed_mps": x[:, 0], "flight_path_angle_rad": x[:, 1],
            "heading_rad": x[:, 2], "bank_angle_rad": bank, "normal_load_factor": nn,
            "weight_n": w, "weight_rate_n_s": np.full_like(t, -3.0), "thrust_n": thrust,
            "drag_n": drag, "angle_of_attack_rad": alpha}


def test_herbst_series_equals_second_derivatives_of_the_kinematics():
    """Eqs. 11-13 from once-differentiated forces = V, gamma, psi differentiated twice."""
    h = _synthetic_flight()
    s = herbst.herbst_series(h)
    t = h["time_s"]
    sl = slice(20, -20)
    for series, chan in ((s.axial_mps3, "true_airspeed_mps"),
                         (s.pitch_rad_s2, "flight_path_angle_rad"),
                         (s.turn_rad_s2, "heading_rad")):
        twice = np.gradient(np.gradient(h[chan], t), t)
        scale = np.max(np.abs(twice[sl]))
        assert np.max(np.abs(series[sl] - twice[sl])) <= 2e-3 * scale, chan


def test_herbst_level_turn_closed_form():
    """N_z held in a level turn: psi'' = -psi' V'/V and gamma'' = -gamma' V'/V (METRICS §2)."""
    v, n, w, v_dot = 90.0, 1.82, 88964.0, 8.364
    psi_dot = G * math.sqrt(n * n - 1.0) / v
    bank = math.acos(1.0 / n)
    w_dot = -4.2
    turn = herbst.herbst_turn(v, w, n * w, n * w_dot, bank, 0.0, w_dot, v_dot, 0.0, 0.0, psi_dot)
    assert turn == pytest.approx(-psi_dot * v_dot / v, rel=1e-12)
    gd = G * (n - 1.0) / v
    pitch = herbst.herbst_pitch(v, w, n * w, n * w_dot, 0.0, 0.0, w_dot, v_dot, 0.0, gd)
    assert pitch == pytest.approx(-gd * v_dot / v, rel=1e-12)
    # docs/metrics.md §2, M 0.2728: 27.44 ft/s^2 and 9.546 deg/s give -0.891 deg/s^2
    v_ft = 293.9 * FT
    assert -9.546 * DEG * 27.44 * FT / v_ft / DEG == pytest.approx(-0.8906, rel=2e-3)
    # axial: no force change, level, no fuel -> V'' = 0; fuel only -> -(W'/W) V'
    assert herbst.herbst_axial(w, 0.0, 0.0, v_dot, 0.0, 0.0) == 0.0
    assert herbst.herbst_axial(w, 0.0, w_dot, v_dot, 0.0, 0.0) == pytest.approx(-w_dot / w
                                                                               * v_dot)


def test_herbst_at_is_the_causal_series_bit_for_bit():
    h = _synthetic_flight(400)
    s = herbst.herbst_series(h, causal=True)
    for k in (0, 1, 2, 3, 57, 200, 399):
        assert herbst.herbst_at(h, k) == (s.axial_mps3[k], s.turn_rad_s2[k], s.pitch_rad_s2[k])
        rebuilt = {key: np.array([float(x) for x in val[:k + 1]]) for key, val in h.items()}
        assert herbst.herbst_at(rebuilt, k) == herbst.herbst_at(h, k)


# ---- Kalviste, Dorn -----------------------------------------------------------------------
def _circle(v=150.0, omega=0.2, dt=0.01, t_end=20.0):
    t = np.arange(0.0, t_end + dt / 2, dt)
    psi = omega * t
    r = v / omega
    return t, r * np.sin(psi), r * (1.0 - np.cos(psi)), psi


def test_dt_of_a_circular_turn():
    """Constant-rate circle: T = pi/omega, D = 2R, DT = 2 pi R / omega (hand-worked)."""
    t, north, east, psi = _circle()
    pas = kalviste.point_and_shoot(t, north, east, psi)
    assert pas.time_s == pytest.approx(math.pi / 0.2, abs=1e-9)
    assert pas.diameter_m == pytest.approx(2 * 750.0, rel=1e-6)
    assert pas.dt_m_s == pytest.approx(2 * math.pi * 750.0 / 0.2, rel=1e-6)
    assert math.isnan(kalviste.point_and_shoot(t, north, east, psi, 2 * math.pi + 5).dt_m_s)
    # docs/metrics.md §4.1: DT/T = 28,001/11.5 = 2,435 ft
    assert 28001.0 / 11.5 == pytest.approx(2435.0, abs=1.0)


def test_v_over_vc_and_the_two_turn_criterion():
    t, _, _, psi = _circle(omega=0.1, t_end=40.0)
    v = 250.0 - 4.0 * t  # decelerating; V_c = 200 -> below after 12.5 s (71.6 deg)
    re = kalviste.relative_energy(t, v, psi, 200.0)
    assert re.at_end == pytest.approx((250.0 - 4.0 * math.pi / 0.1) / 200.0, rel=1e-6)
    assert re.at_half == pytest.approx((250.0 - 4.0 * math.pi / 0.2) / 200.0, rel=1e-6)
    assert not re.two_turn_pass
    assert re.heading_below_rad == pytest.approx(1.2515, abs=2e-3)
    assert kalviste.relative_energy(t, v + 200.0, psi, 200.0).two_turn_pass
    # Table 14: 0.3423/0.6395
    assert 0.3423 / 0.6395 == pytest.approx(0.5353, abs=1e-4)


def test_combat_cycle_time_hand_worked():
    """Turn 10 s, unload 1 s, accelerate back linearly: CCT by hand."""
    dt = 0.01
    t = np.arange(0.0, 30.0, dt)
    psi = np.minimum(t, 10.0) * math.pi / 10.0
    nz = np.where(t < 10.0, 4.0, np.maximum(4.0 - 3.0 * (t - 10.0), 1.0))
    bank = np.where(t < 10.0, 1.3, np.maximum(1.3 - 1.3 * (t - 10.0), 0.0))
    v = np.where(t < 10.5, 200.0 - 6.0 * np.minimum(t, 10.5), 137.0 + 5.0 * (t - 10.5))
    h = {"time_s": t, "true_airspeed_mps": v, "heading_rad": psi, "load_factor": nz,
         "bank_angle_rad": bank}
    cc = kalviste.combat_cycle_time(h, speed_tolerance_mps=KT)
    assert cc.turn_s == pytest.approx(10.0, abs=1e-9)
    # N_z <= 1.1 from 29/30 s after the turn, |phi| <= 5 deg from 0.933 s: first sample 0.97
    assert cc.unload_s == pytest.approx(0.97, abs=1e-9)
    assert cc.time_s == pytest.approx(10.5 + (63.0 - KT) / 5.0, abs=1e-6)
    assert cc.reason == ""


def test_energy_agility_hand_worked_and_a_lat_exact():
    t = np.linspace(0.0, 20.0, 2001)
    he0 = 4000.0
    # lose 100 m linearly over 10 s (the task), then regain it linearly by t = 20 s
    he = np.where(t <= 10.0, he0 - 10.0 * t, he0 - 100.0 + 10.0 * (t - 10.0))
    ea = dorn.energy_agility(t, he, 10.0, tolerance_m=0.0)
    assert ea.value_m_s == pytest.approx(0.5 * 100.0 * 20.0, rel=1e-9)  # triangle area
    assert ea.end_time_s == pytest.approx(20.0) and ea.recovered
    gained = dorn.energy_agility(t, he0 + 5.0 * t, 10.0)
    assert gained.value_m_s == pytest.approx(-0.5 * 50.0 * 10.0, rel=1e-9)
    assert gained.end_time_s == 10.0  # energy already back at task completion
    dt_m_s = 2600.0 * FT * 11.5
    al = dorn.a_lat(dt_m_s, ea.value_m_s)
    assert al.value == (1.0 / dt_m_s) / ea.value_m_s and al.reason == ""
    neg = dorn.a_lat(dt_m_s, gained.value_m_s)
    assert neg.value < 0 and "negative" in neg.reason
    assert math.isnan(dorn.a_lat(dt_m_s, 0.0).value)
    # Table 17: 3.571e-5 / -5134.4 = -6.955e-9 (ft units)
    assert (3.571e-5 / -5134.4) == pytest.approx(-6.955e-9, rel=1e-3)


# ---- Eidetics, McAtee ----------------------------------------------------------------------
def test_eidetics_formulas_against_the_thesis_tables():
    # Table 30: 16.2 deg/s over 90/80 s = 14.4 deg/s^2, and the roll-rate variations
    for scale, t90, ta in ((0.5, 2.25, 7.2), (0.75, 1.5, 10.8), (1.0, 1.125, 14.4),
                           (1.25, 0.9, 18.0), (1.5, 0.75, 21.6)):
        time = 90.0 / (80.0 * scale)
        assert time == pytest.approx(t90, abs=5e-4)
        assert round(float(eidetics.torsional_agility(16.2 * DEG, time)) / DEG, 1) == ta
    # Table 32: Delta P_s = 586.4 ft/s over 2..6 s
    for dt, aa in ((2, 293.20), (3, 195.47), (4, 146.60), (5, 117.28), (6, 97.73)):
        value = float(eidetics.axial_agility(586.4 * FT, 0.0, dt)) / FT
        assert round(value, 2) == pytest.approx(aa, abs=0.006)
    assert float(eidetics.transition_time(4.0, 1.0)) == 4.0
    # Tables 29, 31: 30 deg over the mean pitch rate
    for rate, pa in ((29.5, 1.017), (26.4, 1.136), (-20.7, 1.449), (-8.42, 3.563)):
        assert float(eidetics.pitch_agility_proxy(rate * DEG)) == pytest.approx(pa, abs=6e-4)


def test_mcatee_cas_rate_hand_worked():
    """docs/metrics.md §6: 27.44 ft/s^2 TAS with dV_CAS/dV 0.8667 is 14.09 KCAS/s."""
    rate = mcatee.cas_rate(27.44 * FT, 0.8667)
    assert float(rate) / KT == pytest.approx(14.09, abs=0.01)
    assert float(mcatee.turn_rate_rad_s(1.82, 293.9 * FT)) / DEG == pytest.approx(9.55, abs=0.02)
    assert float(mcatee.acceleration_from_ps(349.0 * FT, 293.9 * FT)) / FT == pytest.approx(
        38.2, abs=0.1)


def test_loaded_roll_detection_synthetic():
    """Roll at 80 deg/s from +60 to -30 deg, hold: dt_c90 = 1.125 s, TA = psi'/dt."""
    dt = 0.005
    t = np.arange(0.0, 5.0, dt)
    t_a = 2.0
    bank = np.clip(60.0 - 80.0 * (t - t_a), -30.0, 60.0) * DEG
    p = np.gradient(bank, t)
    psi = 0.28 * t
    h = {"time_s": t, "bank_angle_rad": bank, "roll_rate_rad_s": p, "heading_rad": psi,
         "load_factor": np.full_like(t, 3.9)}
    lr = eidetics.loaded_roll(h)
    assert lr.start_s == pytest.approx(t_a, abs=dt)
    assert lr.capture_time_s == pytest.approx(1.125, abs=2 * dt)
    assert lr.turn_rate_rad_s == pytest.approx(0.28, rel=1e-9)
    assert lr.torsional_agility_rad_s2 == pytest.approx(0.28 / lr.capture_time_s, rel=1e-12)
    h["load_factor"] = np.where(t > 2.5, 3.0, 3.9)  # N_z drops 0.9 g in the roll
    assert "load factor" in eidetics.loaded_roll(h).reason


def test_power_transition_detection_synthetic():
    """Lever 1 -> 0 over 4 s at t = 3 s; P_s 150 m/s before, -20 after: AA = 170/4."""
    dt = 0.01
    t = np.arange(0.0, 14.0, dt)
    thr = np.clip(1.0 - (t - 3.0) / 4.0, 0.0, 1.0)
    thrust = 1000.0 + 100000.0 * thr
    ps = -20.0 + 170.0 * thr
    # kinematics consistent with P_s: level, V' = g P_s / V
    v = np.empty_like(t)
    v[0] = 150.0
    for k in range(t.size - 1):
        v[k + 1] = v[k] + dt * G * ps[k] / v[k]
    h = {"time_s": t, "throttle": thr, "thrust_n": thrust, "speedbrake": np.zeros_like(t),
         "mach": v / 328.0, "true_airspeed_mps": v, "altitude_m": np.full_like(t, 3048.0)}
    (tr,) = eidetics.power_transitions(h)
    assert tr.start_s == pytest.approx(3.0, abs=dt)
    assert tr.spool_time_s == pytest.approx(3.8, abs=2 * dt)  # within 5 % of the step
    assert tr.delta_ps_mps == pytest.approx(-170.0, rel=0.02)
    assert tr.axial_agility_mps2 == pytest.approx(170.0 / tr.transition_time_s, rel=0.02)


def test_pitch_capture_detection_synthetic():
    dt = 0.01
    t = np.arange(0.0, 6.0, dt)
    theta = np.where(t < 1.0, 0.05, 0.05 + 30.0 * DEG * (1 - np.exp(-(t - 1.0) / 0.4)))
    h = {"time_s": t, "pitch_angle_rad": theta}
    pc = eidetics.pitch_capture(h)
    assert pc.start_s == pytest.approx(1.0, abs=2 * dt)
    # within 1.5 deg (5 % of 30) and |q| < 2 deg/s: 1.5 = 30 e^-x and 75 e^-x < 2 -> x = 3.63
    assert pc.pitch_agility_s == pytest.approx(0.4 * math.log(75.0 / 2.0), abs=3 * dt)
    assert pc.overshoot_rad == 0.0
    assert pc.mean_rate_1s_rad_s == pytest.approx(30.0 * DEG * (1 - math.exp(-2.5)), rel=0.02)


def test_metric_result_shape():
    assert MetricResult._fields == ("name", "value", "units", "valid", "reason",
                                    "window_start_s", "window_end_s", "mach", "altitude_m",
                                    "load_factor")
