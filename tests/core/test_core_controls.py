"""Pilot-input limits: roll rate, g onset, the available load factor, spool and speed brake.

The F-99A's limits (aircraft file, Fox 1991 baselines): roll rate 80 deg/s, g onset
10 g/s, n_max 10 g (n_min -3 g), C_Lmax 1.6 below M 0.8, spool idle <-> max A/B 4 s,
speed-brake travel 1 s. Expected times are worked out here from those numbers.
"""

from __future__ import annotations

import numpy as np
import pytest
from agility_sim.aircraft import load_aircraft
from agility_sim.maneuvers import build_maneuver, fly
from agility_sim.sim import Simulation
from agility_sim.state import (
    FLAG_G_LIMITED,
    FLAG_G_ONSET_LIMITED,
    FLAG_LIFT_LIMITED,
    FLAG_ROLL_RATE_LIMITED,
    NORMAL_G_ONSET,
    POWER_RATE,
    ROLL_RATE,
    Design,
    make_commands,
)
from agility_sim.units import DEG_RAD as DEG

ALT_M = 3048.0
DT = 0.01


@pytest.fixture(scope="module")
def f99a():
    return load_aircraft("f99a")


def _fly(sim, state, cmd, steps):
    states = [state]
    for _ in range(steps):
        state = sim.step(state, cmd)
        states.append(state)
    return states


def _series(states, field):
    return np.array([np.asarray(getattr(s, field), dtype=float) for s in states])


def test_roll_rate_limit_bank_command(f99a):
    """A 90 deg bank command from wings level: 80 deg/s, so 90/80 = 1.125 s."""
    sim = Simulation(f99a)
    state = sim.initial_state(ALT_M, 0.6)
    states = _fly(sim, state, make_commands(roll_value=90 * DEG, normal_value=1.0), 130)
    bank = _series(states, "bank_angle_rad")
    t = _series(states, "time_s")
    assert np.max(np.abs(np.diff(bank))) <= 80 * DEG * DT * (1 + 1e-12)
    # 1.12 s into the roll: 89.6 deg; the step that would pass 90 deg stops at 90 deg
    k = int(np.argmax(bank >= 90 * DEG - 1e-12))
    assert t[k] == pytest.approx(1.13, abs=1e-9)
    assert bank[k - 1] == pytest.approx(80 * DEG * 1.12, rel=1e-12)
    assert bank[k] == pytest.approx(90 * DEG, rel=1e-12)
    assert np.all(bank[k:] == bank[k])
    assert t[k - 1] < 90.0 / 80.0 <= t[k]
    p = _series(states, "roll_rate_rad_s")
    np.testing.assert_allclose(p[1:k], 80 * DEG, rtol=1e-9)
    flags = _series(states, "flags").astype(int)
    assert np.all(flags[1:k] & FLAG_ROLL_RATE_LIMITED)
    assert not np.any(flags[k + 1:] & FLAG_ROLL_RATE_LIMITED)


def test_roll_rate_command_and_scale(f99a):
    sim = Simulation(f99a)
    state = sim.initial_state(ALT_M, 0.6)
    fast = _fly(sim, state, make_commands(roll_mode=ROLL_RATE, roll_value=200 * DEG), 50)
    assert _series(fast, "bank_angle_rad")[-1] == pytest.approx(0.5 * 80 * DEG, rel=1e-9)
    assert int(fast[-1].flags) & FLAG_ROLL_RATE_LIMITED
    slow = _fly(sim, state, make_commands(roll_mode=ROLL_RATE, roll_value=30 * DEG), 50)
    assert _series(slow, "bank_angle_rad")[-1] == pytest.approx(0.5 * 30 * DEG, rel=1e-9)
    assert not int(slow[-1].flags) & FLAG_ROLL_RATE_LIMITED
    half = Simulation(f99a, Design(roll_rate_scale=0.5))
    states = _fly(half, state, make_commands(roll_value=90 * DEG), 230)
    bank = _series(states, "bank_angle_rad")
    assert np.max(np.diff(bank)) <= 40 * DEG * DT * (1 + 1e-12)
    assert _series(states, "time_s")[int(np.argmax(bank >= 90 * DEG - 1e-12))] == pytest.approx(
        2.25, abs=1e-9)


def test_g_onset_limit(f99a):
    """The 10 g/s limit is on the normal load factor (L + T sin(alpha))/W, the g the pilot
    feels: N_z = L/W moves at 10 / (1 + T cos(alpha) / (C_L_alpha q S)) g/s, i.e. the
    normal load factor at 10 g/s to within the step's linearisation."""
    sim = Simulation(f99a)
    state = sim.initial_state(ALT_M, 0.8)
    up = _fly(sim, state, make_commands(normal_value=9.0), 100)
    n = _series(up, "load_factor")
    outs = [sim.outputs(s) for s in up]
    # independent: C_L_alpha q S = L / alpha, from the outputs at each step's start
    lift = np.array([float(o.lift_n) for o in outs])
    alpha = np.array([float(o.angle_of_attack_rad) for o in outs])
    thrust = np.array([float(o.thrust_n) for o in outs])
    per_nz = 1.0 + thrust * np.cos(alpha) * alpha / lift
    onset = np.diff(n) < 9.0 - n[:-1] - 1e-9  # steps that did not reach the command
    assert onset[:70].all()
    np.testing.assert_allclose(np.diff(n)[onset], 10.0 * DT / per_nz[:-1][onset], rtol=1e-9)
    n_normal = np.array([float(o.normal_load_factor) for o in outs])
    np.testing.assert_allclose(np.diff(n_normal)[onset], 10.0 * DT, rtol=5e-3)
    assert n[-1] == 9.0 and np.all(n <= 9.0)
    assert int(up[40].flags) & FLAG_G_ONSET_LIMITED
    assert not int(up[-1].flags) & FLAG_G_ONSET_LIMITED
    down = _fly(sim, up[-1], make_commands(normal_value=-2.0), 150)
    n = _series(down, "load_factor")
    assert np.max(np.abs(np.diff(n))) <= 10.0 * DT * (1 + 1e-12)
    n_normal = np.array([float(sim.outputs(s).normal_load_factor) for s in down])
    assert np.max(np.abs(np.diff(n_normal))) <= 10.0 * DT * (1 + 5e-3)
    k = int(np.argmax(n <= -2.0 + 1e-12))
    assert 110 < k < 125 and n[k] == pytest.approx(-2.0, rel=1e-12)
    # a g-onset command at 5 g/s, and one at 20 g/s limited to 10 g/s (normal load factor)
    def normal_after(s, cmd, steps):
        return float(s.outputs(_fly(s, state, cmd, steps)[-1]).normal_load_factor)

    n0 = float(sim.outputs(state).normal_load_factor)
    cmd5 = make_commands(normal_mode=NORMAL_G_ONSET, normal_value=5.0)
    assert normal_after(sim, cmd5, 50) - n0 == pytest.approx(5.0 * 0.5, rel=5e-3)
    cmd20 = make_commands(normal_mode=NORMAL_G_ONSET, normal_value=20.0)
    assert normal_after(sim, cmd20, 50) - n0 == pytest.approx(10.0 * 0.5, rel=5e-3)
    slow = Simulation(f99a, Design(g_onset_scale=0.5))
    assert normal_after(slow, make_commands(normal_value=9.0), 80) - n0 == pytest.approx(
        5.0 * 0.8, rel=5e-3)


def test_load_factor_limits_structural_and_lift(f99a):
    sim = Simulation(f99a)
    fast = sim.initial_state(ALT_M, 0.8)  # above the corner: n_max binds
    # n_max and n_min hold the *normal* load factor (L + T sin(alpha))/W
    states = _fly(sim, fast, make_commands(normal_value=20.0), 120)
    n_normal = np.array([float(sim.outputs(s).normal_load_factor) for s in states])
    assert np.max(n_normal) == pytest.approx(10.0, abs=1e-5)
    assert np.max(_series(states, "load_factor")) < 9.8  # thrust supplies the rest
    assert int(sim.step(fast._replace(load_factor=np.asarray(10.0)),
                        make_commands(normal_value=20.0)).flags) & FLAG_G_LIMITED
    states = _fly(sim, fast, make_commands(normal_value=-20.0), 120)
    n_normal = np.array([float(sim.outputs(s).normal_load_factor) for s in states])
    # (pushing, the limit is taken from the step's start: it lags the speed by a step)
    assert np.min(n_normal) == pytest.approx(-3.0, abs=2e-4)
    assert np.min(n_normal) >= -3.0 - 1e-9
    slow = sim.initial_state(ALT_M, 0.4)  # below the corner: C_Lmax q S / W binds
    states = _fly(sim, slow, make_commands(normal_value=20.0), 60)
    out = [sim.outputs(s) for s in states]
    q = np.array([float(o.dynamic_pressure_pa) for o in out])
    w = np.array([float(o.weight_n) for o in out])  # fuel burns: the lift limit rises a little
    lift_limit = 1.6 * q * f99a.wing_area_m2 / w
    n = _series(states, "load_factor")
    assert np.all(n <= lift_limit * (1 + 1e-12))
    assert n[-1] == pytest.approx(lift_limit[-1], rel=1e-12) and n[-1] < 5.0  # not n_max
    assert int(states[-1].flags) & FLAG_LIFT_LIMITED
    cl = np.array([float(o.lift_n) for o in out]) / (q * f99a.wing_area_m2)
    assert np.max(cl) <= 1.6 * (1 + 1e-12)


MANEUVER_MACHS = np.array([0.3, 0.55, 0.8])


@pytest.mark.parametrize("name", ["combat_cycle", "vertical_loop", "scissors", "loaded_roll",
                                  "pitch_capture"])
@pytest.mark.slow
def test_load_factor_never_exceeds_available(f99a, name):
    """Along every recorded step, N_z = L/W <= C_Lmax q S / W (C_L <= C_Lmax(M)) and the
    normal load factor (L + T sin(alpha))/W within [n_min, n_max]: also while the speed
    bleeds at the lift limit. The available N_z output is the smaller of the lift limit and
    the N_z at which the normal load factor is n_max (checked by substitution)."""
    run = fly(build_maneuver(name, {"max_time_s": 10.0}), f99a, mach=MANEUVER_MACHS,
              altitude_ft=np.full(MANEUVER_MACHS.size, 10000.0))
    for i in range(MANEUVER_MACHS.size):
        h = run.single(i)
        n, q, mach = h["load_factor"], h["dynamic_pressure_pa"], h["mach"]
        cl_max = f99a.aero(mach)[0][1]
        lift_limit = cl_max * q * f99a.wing_area_m2 / h["weight_n"]
        avail = h["load_factor_available"]
        # at the available N_z, either C_L = C_Lmax or the normal load factor is n_max
        cla_qs = f99a.aero(mach)[0][0] * q * f99a.wing_area_m2
        normal_at = avail + h["thrust_n"] * np.sin(avail * h["weight_n"] / cla_qs) / h[
            "weight_n"]
        at_lift = np.isclose(avail, lift_limit, rtol=1e-12)
        at_struct = np.isclose(normal_at, f99a.load_factor_max, rtol=1e-5)  # see lift_for_normal
        assert np.all(at_lift | at_struct) and np.all(avail <= lift_limit * (1 + 1e-12))
        assert np.all(normal_at <= f99a.load_factor_max * (1 + 1e-9))
        available = avail
        assert np.all(n <= available * (1 + 1e-12))
        assert np.all(h["normal_load_factor"] <= f99a.load_factor_max * (1 + 1e-9))
        assert np.all(h["normal_load_factor"] >= f99a.load_factor_min * (1 + 1e-9))
        assert np.all(n >= -lift_limit * (1 + 1e-12))
        assert np.all(h["lift_n"] / (q * f99a.wing_area_m2) <= cl_max * (1 + 1e-12))
        if name in ("combat_cycle", "vertical_loop", "scissors"):
            # the limit was flown (while accelerating, "max available" is commanded from
            # the previous step's available load factor, which lags by one step)
            assert np.any(n >= available * (1 - 1e-2))


def test_spool_time(f99a):
    """Idle -> max A/B in the spool time (4 s), linearly; MIL (0.5) at 2 s."""
    sim = Simulation(f99a)
    state = sim.initial_state(ALT_M, 0.5, throttle=0.0)
    states = _fly(sim, state, make_commands(power_value=1.0), 420)
    thr = _series(states, "throttle")
    np.testing.assert_allclose(thr[:401], np.arange(401) / 400.0, rtol=1e-12, atol=1e-12)
    assert np.all(thr[401:] == 1.0) and thr[399] < 1.0 - 1e-3  # 4 s, to rounding
    out = sim.outputs(states[200])
    mil = f99a.thrust_n(float(out.altitude_m), float(out.mach))[0][1]
    assert float(out.thrust_n) == pytest.approx(float(mil), rel=1e-9)
    back = _series(_fly(sim, states[-1], make_commands(power_value=0.0), 410), "throttle")
    assert back[400] == pytest.approx(0.0, abs=1e-12) and back[399] > 1e-3
    quick = Simulation(f99a, Design(spool_time_scale=0.5))
    thr = _series(_fly(quick, state, make_commands(power_value=1.0), 210), "throttle")
    assert thr[200] == pytest.approx(1.0, rel=1e-12) and thr[199] < 1.0 - 1e-3
    # a power-rate command: 0.1 per second
    rate = _fly(sim, state, make_commands(power_mode=POWER_RATE, power_value=0.1), 100)
    assert float(rate[-1].throttle) == pytest.approx(0.1, rel=1e-12)


def test_speedbrake_travel(f99a):
    """Stowed -> full in the travel time; full brake adds q S dC_D,SB(M) of drag."""
    travel = f99a.speedbrake_time_s
    steps = round(travel / DT)
    sim = Simulation(f99a)
    state = sim.initial_state(ALT_M, 0.5)
    states = _fly(sim, state, make_commands(speedbrake=1.0), steps + 10)
    sb = _series(states, "speedbrake")
    np.testing.assert_allclose(sb[:steps + 1], np.arange(steps + 1) / steps, rtol=1e-12,
                               atol=1e-12)
    assert np.all(sb[steps + 1:] == 1.0) and sb[steps - 1] < 1.0 - 1e-3
    o_in = sim.outputs(state)
    o_out = sim.outputs(state._replace(speedbrake=np.asarray(1.0)))
    cd_sb = float(f99a.aero(0.5)[0][4])
    assert 0.0 < cd_sb < 0.2
    assert float(o_out.drag_n - o_in.drag_n) == pytest.approx(
        float(o_in.dynamic_pressure_pa) * f99a.wing_area_m2 * cd_sb, rel=1e-12)
    back = _series(_fly(sim, states[-1], make_commands(speedbrake=0.0), steps + 5), "speedbrake")
    assert back[steps] == pytest.approx(0.0, abs=1e-12) and back[steps - 1] > 1e-3
