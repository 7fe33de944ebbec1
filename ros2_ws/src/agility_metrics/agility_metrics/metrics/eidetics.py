"""Eidetics (Skow) small-amplitude metrics: torsional, axial and pitch agility.

docs/metrics.md §3. The formulas (any shape) and their measurement on time histories with
configurable start/stop triggers and capture tolerances. Pure numpy, SI.

    TA = psi' / dt_c90          [rad/s^2]  turn rate over the loaded 90-deg roll-and-stop time
    AA = (Ps_max - Ps_min)/dt   [m/s^2]    dt = max(spool time, speed-brake time)
    PA = dt_capture_theta       [s]        pitch command to capture-and-hold of an attitude
    PA proxy = 30 deg / |mean pitch rate over the first 1 s (or 5 s)|
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import NamedTuple

import numpy as np
from agility_sim.units import DEG_RAD as DEG
from agility_sim.units import G0_MPS2

from agility_metrics.metrics import derivatives
from agility_metrics.metrics import events as ev

NAN = math.nan


# ---- formulas --------------------------------------------------------------------------
def torsional_agility(turn_rate_rad_s, capture_time_s):
    """TA = psi' / dt_c90 [rad/s^2]."""
    return np.asarray(turn_rate_rad_s, dtype=float) / np.asarray(capture_time_s, dtype=float)


def transition_time(spool_time_s, speedbrake_time_s):
    """The P_s transition time: the larger of spool and speed-brake times [s]."""
    return np.maximum(spool_time_s, speedbrake_time_s)


def axial_agility(ps_max_mps, ps_min_mps, transition_time_s):
    """AA = (Ps_max - Ps_min) / dt_trans [m/s^2]."""
    return (np.asarray(ps_max_mps, dtype=float) - np.asarray(ps_min_mps, dtype=float)) \
        / np.asarray(transition_time_s, dtype=float)


def pitch_agility_proxy(mean_pitch_rate_rad_s, angle_rad: float = 30.0 * DEG):
    """The thesis's PA proxy: ``angle_rad`` / |mean pitch rate| [s] (Tables 29, 31)."""
    return angle_rad / np.abs(np.asarray(mean_pitch_rate_rad_s, dtype=float))


# ---- torsional agility from a loaded roll ----------------------------------------------
class LoadedRoll(NamedTuple):
    """A detected loaded roll (SI); ``reason`` empty when valid."""

    torsional_agility_rad_s2: float
    capture_time_s: float
    turn_rate_rad_s: float
    start_s: float
    capture_s: float
    target_bank_rad: float
    load_factor: float  #: N_z at the roll start
    load_factor_excursion: float  #: largest |N_z - N_z(start)| during the roll
    reason: str


def loaded_roll(h: Mapping[str, np.ndarray], roll_angle_rad: float = 90.0 * DEG,
                start_rate_rad_s: float = 5.0 * DEG, tolerance_rad: float = 5.0 * DEG,
                still_rate_rad_s: float = 5.0 * DEG, hold_s: float = 0.5,
                load_factor_tolerance: float = 0.5, turn_rate_window_s: float = 0.5,
                search_from_s: float = -math.inf) -> LoadedRoll:
    """TA from a time history with a loaded roll of ``roll_angle_rad`` (docs/metrics.md §3.1).

    Start: |p| first exceeds ``start_rate_rad_s`` (interpolated), searching from
    ``search_from_s``. Target bank: the bank at the start plus the roll angle in the
    direction of the roll. Stop: the first instant after which |phi - target| <= tolerance
    and |p| <= ``still_rate_rad_s`` hold for ``hold_s``. psi' is the mean heading rate over
    ``turn_rate_window_s`` before the start. Invalid if N_z leaves +-tolerance of its start
    value during the roll, or if the roll is not captured.
    """
    t = np.asarray(h["time_s"], dtype=float)
    phi = np.asarray(h["bank_angle_rad"], dtype=float)
    p = roll_rate(h)
    nz = np.asarray(h["load_factor"], dtype=float)
    first = ev.first_index(t >= search_from_s)
    t_start, k0 = ev.crossing_time(t, np.abs(p), start_rate_rad_s, max(first, 1))
    nan = (NAN,) * 8
    if k0 < 0:
        return LoadedRoll(*nan, "no roll found (|p| never exceeded the start threshold)")
    sign = 1.0 if p[k0] > 0 else -1.0
    phi0 = float(np.interp(t_start, t, phi))
    target = phi0 + sign * roll_angle_rad
    ok = (np.abs(phi - target) <= tolerance_rad) & (np.abs(p) <= still_rate_rad_s)
    kc = ev.held_from(t, ok, hold_s, k0)
    nz0 = float(np.interp(t_start, t, nz))
    psi = np.asarray(h["heading_rad"], dtype=float)
    t_a = t_start - turn_rate_window_s
    if t_a < t[0]:
        turn_rate = NAN
    else:
        turn_rate = abs(float(np.interp(t_start, t, psi) - np.interp(t_a, t, psi))
                        / turn_rate_window_s)
    if kc < 0:
        return LoadedRoll(NAN, NAN, turn_rate, t_start, NAN, target, nz0, NAN,
                          "bank not captured and held")
    t_cap = float(t[kc])
    during = (t >= t_start) & (t <= t_cap)
    excursion = float(np.max(np.abs(nz[during] - nz0))) if np.any(during) else 0.0
    dt_c = t_cap - t_start
    reason = ""
    if excursion > load_factor_tolerance:
        reason = f"load factor not held (left +-{load_factor_tolerance:g} g of N_z at start)"
    if not math.isfinite(turn_rate):
        reason = "no stabilized turn before the roll"
    ta = turn_rate / dt_c if not reason else NAN
    return LoadedRoll(ta, dt_c, turn_rate, t_start, t_cap, target, nz0, excursion, reason)


def roll_rate(h: Mapping[str, np.ndarray]) -> np.ndarray:
    """Roll rate about the velocity vector [rad/s]: the channel, or d(phi)/dt."""
    if "roll_rate_rad_s" in h:
        return np.asarray(h["roll_rate_rad_s"], dtype=float)
    return derivatives.central(h["time_s"], h["bank_angle_rad"])


class Reversal(NamedTuple):
    """A roll reversal (scissors): its mean roll rate and the implied 90-deg time."""

    roll_time_90_s: float
    roll_rate_rad_s: float
    bank_change_rad: float
    turn_rate_rad_s: float
    start_s: float
    end_s: float
    reason: str


def first_reversal(h: Mapping[str, np.ndarray], start_rate_rad_s: float = 5.0 * DEG,
                   turn_rate_window_s: float = 0.5) -> Reversal:
    """The first roll reversal: start/stop where |p| crosses the threshold.

    The time to roll 90 deg is 90 deg over the mean roll rate of the reversal (the
    thesis's Table 30 definition, no roll acceleration).
    """
    t = np.asarray(h["time_s"], dtype=float)
    p = roll_rate(h)
    phi = np.asarray(h["bank_angle_rad"], dtype=float)
    t0, k0 = ev.crossing_time(t, np.abs(p), start_rate_rad_s, 1)
    if k0 < 0:
        return Reversal(NAN, NAN, NAN, NAN, NAN, NAN, "no roll reversal found")
    k1 = ev.first_index(np.abs(p) < start_rate_rad_s, k0)
    if k1 < 0:
        return Reversal(NAN, NAN, NAN, NAN, t0, NAN, "roll reversal not completed")
    t1 = float(t[k1 - 1])
    dphi = abs(float(phi[k1 - 1]) - float(np.interp(t0, t, phi)))
    rate = dphi / (t1 - t0) if t1 > t0 else NAN
    psi = np.asarray(h["heading_rad"], dtype=float)
    ta = t0 - turn_rate_window_s
    turn = (abs(float(np.interp(t0, t, psi) - np.interp(ta, t, psi))) / turn_rate_window_s
            if ta >= t[0] else NAN)
    return Reversal(90.0 * DEG / rate, rate, dphi, turn, t0, t1, "")


# ---- axial agility from a power transition ---------------------------------------------
class PowerTransition(NamedTuple):
    """One power transition (SI); ``reason`` empty when valid."""

    axial_agility_mps2: float
    delta_ps_mps: float  #: P_s after minus before (negative for a power loss)
    transition_time_s: float  #: max(spool time, speed-brake time)
    spool_time_s: float
    speedbrake_time_s: float
    start_s: float
    end_s: float
    mach: float  #: the common Mach both P_s values are corrected to
    reason: str


def specific_excess_power(h: Mapping[str, np.ndarray], smoothing_window: int = 0) -> np.ndarray:
    """P_s = h' + V V'/g from the kinematics [m/s] (what a flight test measures)."""
    t = np.asarray(h["time_s"], dtype=float)
    v = np.asarray(h["true_airspeed_mps"], dtype=float)
    dh = derivatives.smoothed(t, h["altitude_m"], smoothing_window)
    dv = derivatives.smoothed(t, v, smoothing_window)
    return dh + v * dv / G0_MPS2


def power_transitions(h: Mapping[str, np.ndarray], throttle_step: float = 0.02,
                      settle_fraction: float = 0.05, average_s: float = 1.0,
                      smoothing_window: int = 0) -> list[PowerTransition]:
    """Every power-lever transition in the record, each with its AA.

    Start: the power level leaves its value by more than ``throttle_step`` (of the
    idle-to-max range). Spool time: start to the first instant the thrust is within
    ``settle_fraction`` of the step from its new steady value (the thrust at the end of
    the following dwell). Speed-brake time: start to full travel. P_s before and after
    are ``average_s`` means either side (before the start, after the transition),
    corrected to the Mach at the start with a straight-line fit of P_s against Mach in
    each window. Invalid when a dwell is too short or the spool does not settle.
    """
    t = np.asarray(h["time_s"], dtype=float)
    thr = np.asarray(h["throttle"], dtype=float)
    thrust = np.asarray(h["thrust_n"], dtype=float)
    sb = np.asarray(h.get("speedbrake", np.zeros_like(t)), dtype=float)
    mach = np.asarray(h["mach"], dtype=float)
    ps = specific_excess_power(h, smoothing_window)
    out: list[PowerTransition] = []
    k = 0
    while True:
        ref = thr[k]
        k0 = ev.first_index(np.abs(thr - ref) > throttle_step, k + 1)
        if k0 < 0:
            break
        # the commanded move starts at the last sample still at the reference level
        ks = k0 - 1
        while ks > k and abs(thr[ks] - thr[ks - 1]) > 1e-12:
            ks -= 1
        t0 = float(t[ks])
        # the lever settles where it stops moving; the next transition starts after that
        moving = np.abs(np.diff(thr)) > 1e-12
        stop = ev.first_index(~moving, k0)
        k_lever = (t.size - 1) if stop < 0 else stop
        nxt = ev.first_index(np.abs(thr - thr[k_lever]) > throttle_step, k_lever)
        k_dwell_end = (t.size - 1) if nxt < 0 else nxt - 1
        while k_dwell_end > k_lever and abs(thr[k_dwell_end] - thr[k_dwell_end - 1]) > 1e-12:
            k_dwell_end -= 1
        out.append(_one_transition(t, thrust, sb, mach, ps, k, ks, k_lever, k_dwell_end, t0,
                                   settle_fraction, average_s))
        k = k_lever
    return out


def _one_transition(t, thrust, sb, mach, ps, k_prev, ks, k_lever, k_end, t0, settle, avg_s):
    nanrow = dict(axial_agility_mps2=NAN, delta_ps_mps=NAN, transition_time_s=NAN,
                  spool_time_s=NAN, speedbrake_time_s=NAN, start_s=t0, end_s=NAN,
                  mach=float(mach[ks]))
    t_old = float(thrust[ks])
    t_new = float(thrust[k_end])
    step = t_new - t_old
    within = np.abs(thrust - t_new) <= settle * abs(step)
    kspool = ev.first_index(within, ks)
    if abs(step) <= 0 or kspool < 0:
        return PowerTransition(**nanrow, reason="spool not complete")
    spool = float(t[kspool]) - t0
    sb_old, sb_new = float(sb[ks]), float(sb[k_end])
    if abs(sb_new - sb_old) > 1e-9:
        ksb = ev.first_index(np.abs(sb - sb_new) <= 1e-3 * abs(sb_new - sb_old), ks)
        sb_time = float(t[ksb]) - t0 if ksb >= 0 else NAN
    else:
        sb_time = 0.0
    dt_trans = max(spool, sb_time) if math.isfinite(sb_time) else NAN
    nanrow.update(spool_time_s=spool, speedbrake_time_s=sb_time, transition_time_s=dt_trans)
    t_after = max(t0 + dt_trans, float(t[k_lever])) if math.isfinite(dt_trans) else NAN
    if t0 - avg_s < float(t[k_prev]) - 1e-9:
        return PowerTransition(**nanrow, reason="dwell before the transition shorter than "
                                                "the averaging window")
    if not math.isfinite(t_after) or t_after + avg_s > t[k_end] + 1e-9:
        return PowerTransition(**nanrow, reason="dwell after the transition too short (spool "
                                                "or speed brake not complete before the next "
                                                "one)")
    m_ref = float(mach[ks])
    before = _ps_at_mach(t, ps, mach, (t0 - avg_s, t0), (float(t[k_prev]), t0), m_ref)
    after = _ps_at_mach(t, ps, mach, (t_after, t_after + avg_s), (t_after, float(t[k_end])),
                        m_ref)
    dps = after - before
    return PowerTransition(abs(dps) / dt_trans, dps, dt_trans, spool, sb_time, t0, t_after,
                           m_ref, "")


def _ps_at_mach(t, ps, mach, window, dwell, m_ref) -> float:
    """Mean P_s over ``window``, moved to ``m_ref`` along the P_s(M) slope of ``dwell``."""
    w = (t >= window[0] - 1e-9) & (t <= window[1] + 1e-9)
    d = (t >= dwell[0] - 1e-9) & (t <= dwell[1] + 1e-9)
    mean_ps, mean_m = float(np.mean(ps[w])), float(np.mean(mach[w]))
    if np.count_nonzero(d) < 3 or np.ptp(mach[d]) < 1e-4:
        return mean_ps
    slope = float(np.polyfit(mach[d], ps[d], 1)[0])
    return mean_ps + slope * (m_ref - mean_m)


# ---- pitch agility from a pitch capture -------------------------------------------------
class PitchCapture(NamedTuple):
    """A pitch-attitude capture (SI); ``reason`` empty when valid."""

    pitch_agility_s: float
    overshoot_rad: float  #: largest excursion past the target, in the direction of the change
    proxy_1s_s: float  #: 30 deg / |mean pitch rate over the first 1 s|
    proxy_5s_s: float
    mean_rate_1s_rad_s: float
    mean_rate_5s_rad_s: float
    start_s: float
    capture_s: float
    target_rad: float
    reason: str


def pitch_attitude(h: Mapping[str, np.ndarray]) -> np.ndarray:
    """Pitch attitude continued past +-90 deg [rad]: gamma + alpha cos(phi).

    Equals the theta channel in wings-level flight below 90 deg and keeps going through
    the vertical in a loop, where theta = arcsin(...) would fold back.
    """
    if not all(k in h for k in ("flight_path_angle_rad", "angle_of_attack_rad")):
        return np.asarray(h["pitch_angle_rad"], dtype=float)
    phi = np.asarray(h.get("bank_angle_rad", 0.0), dtype=float)
    return (np.asarray(h["flight_path_angle_rad"], dtype=float)
            + np.asarray(h["angle_of_attack_rad"], dtype=float) * np.cos(phi))


def pitch_rate(h: Mapping[str, np.ndarray]) -> np.ndarray:
    """d(theta)/dt [rad/s], theta from :func:`pitch_attitude`."""
    return derivatives.central(h["time_s"], pitch_attitude(h))


def mean_pitch_rates(h: Mapping[str, np.ndarray], start_s: float,
                     windows_s=(1.0, 5.0)) -> list[float]:
    """Mean d(theta)/dt over each window from ``start_s`` [rad/s] (nan past the record)."""
    t = np.asarray(h["time_s"], dtype=float)
    th = pitch_attitude(h)
    out = []
    for w in windows_s:
        if start_s + w > t[-1] + 1e-9:
            out.append(NAN)
        else:
            out.append((float(np.interp(start_s + w, t, th)) - float(np.interp(start_s, t, th)))
                       / w)
    return out


def pitch_start(h: Mapping[str, np.ndarray], start_rate_rad_s: float = 2.0 * DEG,
                search_from_s: float = -math.inf, direction: float = 1.0) -> float:
    """The first time the pitch rate departs from trim by the threshold, in ``direction``.

    The search starts one sample before ``search_from_s`` (an event hint: the command acts
    from the next step) or at the record start. A transient against the commanded
    direction at the start of the search (e.g. an untrimmed initial condition) is skipped.
    q_trim is the rate where the search settles (0 if the record starts already pitching).
    """
    t = np.asarray(h["time_s"], dtype=float)
    q = pitch_rate(h)
    sign = 1.0 if direction >= 0 else -1.0
    k = max(ev.first_index(t >= search_from_s) - 1, 0)
    k_from = ev.first_index(sign * q > -start_rate_rad_s, k)
    if k_from < 0:
        return NAN
    q_trim = float(q[k_from]) if abs(q[k_from]) <= start_rate_rad_s else 0.0
    when, _ = ev.crossing_time(t, sign * (q - q_trim), start_rate_rad_s, k_from)
    return when


def pitch_capture(h: Mapping[str, np.ndarray], pitch_change_rad: float = 30.0 * DEG,
                  start_rate_rad_s: float = 2.0 * DEG, tolerance_min_rad: float = 1.0 * DEG,
                  tolerance_fraction: float = 0.05, still_rate_rad_s: float = 2.0 * DEG,
                  hold_s: float = 1.0, proxy_angle_rad: float = 30.0 * DEG,
                  search_from_s: float = -math.inf,
                  reference_time_s: float = -math.inf) -> PitchCapture:
    """PA from a time history (docs/metrics.md §3.3) and the thesis's proxy.

    Start: q departs from q_trim by ``start_rate_rad_s`` toward the change (see
    :func:`pitch_start`). Target: the reference attitude plus the change, the reference
    being theta at ``reference_time_s`` (default: the first sample, the maneuver's trim).
    Stop: theta within max(1 deg, 5 % of the change) of the target and |q| < 2 deg/s,
    held for ``hold_s``; PA is stop minus start.
    """
    t = np.asarray(h["time_s"], dtype=float)
    th = pitch_attitude(h)
    q = pitch_rate(h)
    t0 = pitch_start(h, start_rate_rad_s, search_from_s, pitch_change_rad)
    t_ref = min(max(reference_time_s, float(t[0])), float(t[-1]))
    target = ev.interp_at(t, th, t_ref) + pitch_change_rad
    r1, r5 = mean_pitch_rates(h, t0) if math.isfinite(t0) else (NAN, NAN)
    p1 = float(pitch_agility_proxy(r1, proxy_angle_rad)) if math.isfinite(r1) else NAN
    p5 = float(pitch_agility_proxy(r5, proxy_angle_rad)) if math.isfinite(r5) else NAN
    if not math.isfinite(t0):
        return PitchCapture(NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN, target, "no pitch input found")
    k0 = int(np.searchsorted(t, t0))
    tol = max(tolerance_min_rad, tolerance_fraction * abs(pitch_change_rad))
    ok = (np.abs(th - target) <= tol) & (np.abs(q) < still_rate_rad_s)
    kc = ev.held_from(t, ok, hold_s, k0)
    sign = 1.0 if pitch_change_rad >= 0 else -1.0
    over = max(0.0, float(np.max(sign * (th[k0:] - target)))) if k0 < t.size else NAN
    if kc < 0:
        return PitchCapture(NAN, over, p1, p5, r1, r5, t0, NAN, target,
                            "attitude not captured and held")
    return PitchCapture(float(t[kc]) - t0, over, p1, p5, r1, r5, t0, float(t[kc]), target, "")
