"""Kalviste/Tamrat large-amplitude metrics: DT, V/V_c with the two-turn criterion, CCT.

docs/metrics.md §4. From a time history of a maximum-performance level turn (and the unload
and acceleration that follow, for CCT). Pure numpy, SI.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import NamedTuple

import numpy as np
from agility_sim.units import KT_MPS

from agility_metrics.metrics import events as ev

NAN = math.nan


class HeadingChange(NamedTuple):
    """When the heading first changed by the required amount (interpolated)."""

    time_s: float
    index: int  #: first sample at or past the change (-1 if never)


def heading_change(t, heading_rad, change_rad: float, start: int = 0) -> HeadingChange:
    """First time |psi - psi(start)| >= ``change_rad`` (heading unwrapped)."""
    psi = np.abs(np.asarray(heading_rad, dtype=float) - float(heading_rad[start]))
    when, k = ev.crossing_time(t, psi, change_rad, start)
    return HeadingChange(when, k)


class PointAndShoot(NamedTuple):
    """DT = D x T and its parts (SI)."""

    dt_m_s: float
    diameter_m: float  #: straight-line horizontal distance start -> end of the heading change
    time_s: float  #: time from the start (roll-in command) to the heading change


def point_and_shoot(t, north_m, east_m, heading_rad, change_rad: float = math.pi,
                    start: int = 0) -> PointAndShoot:
    """DT for a heading change of ``change_rad`` (default 180 deg) from sample ``start``.

    T is the time to the first |psi - psi0| >= change (interpolated); D is the horizontal
    distance from the start point to the position at that moment. nan if not reached.
    """
    t = np.asarray(t, dtype=float)
    hc = heading_change(t, heading_rad, change_rad, start)
    if hc.index < 0:
        return PointAndShoot(NAN, NAN, NAN)
    n = ev.interp_at(t, north_m, hc.time_s) - float(north_m[start])
    e = ev.interp_at(t, east_m, hc.time_s) - float(east_m[start])
    d = math.hypot(n, e)
    tt = hc.time_s - float(t[start])
    return PointAndShoot(d * tt, d, tt)


def radial_point_and_shoot(t, north_m, east_m, start: int = 0, end: int = -1) -> PointAndShoot:
    """The thesis's extension of DT to any maneuver: radial distance start -> end x time."""
    d = math.hypot(float(north_m[end]) - float(north_m[start]),
                   float(east_m[end]) - float(east_m[start]))
    tt = float(t[end]) - float(t[start])
    return PointAndShoot(d * tt, d, tt)


class RelativeEnergy(NamedTuple):
    """V/V_c through the turn (docs/metrics.md §4.2)."""

    at_end: float  #: V/V_c at the full heading change (180 deg by default)
    at_half: float  #: V/V_c at half of it (90 deg)
    heading_below_rad: float  #: heading change when V first fell below V_c (0: started below)
    two_turn_pass: bool  #: V >= V_c through the full heading change


def relative_energy(t, true_airspeed_mps, heading_rad, corner_speed_mps: float,
                    change_rad: float = math.pi, start: int = 0) -> RelativeEnergy:
    """V/V_c at the heading change and half of it, and the two-turn criterion."""
    t = np.asarray(t, dtype=float)
    v = np.asarray(true_airspeed_mps, dtype=float)
    end = heading_change(t, heading_rad, change_rad, start)
    half = heading_change(t, heading_rad, 0.5 * change_rad, start)
    r_end = ev.interp_at(t, v, end.time_s) / corner_speed_mps
    r_half = ev.interp_at(t, v, half.time_s) / corner_speed_mps
    psi = np.abs(np.asarray(heading_rad, dtype=float) - float(heading_rad[start]))
    stop = end.index if end.index >= 0 else t.size - 1
    below = ev.first_index(v[start:stop + 1] < corner_speed_mps)
    heading_below = NAN if below < 0 else float(psi[start + below])
    return RelativeEnergy(r_end, r_half, heading_below, bool(end.index >= 0 and below < 0))


def v_over_vc_curve(true_airspeed_mps, heading_rad, corner_speed_mps: float,
                    change_rad: float = math.pi, start: int = 0):
    """(heading change [rad], V/V_c) through the turn, for the Fig. 6 format."""
    psi = np.abs(np.asarray(heading_rad, dtype=float) - float(heading_rad[start]))[start:]
    v = np.asarray(true_airspeed_mps, dtype=float)[start:]
    k = ev.first_index(psi >= change_rad)
    stop = psi.size if k < 0 else k + 1
    return psi[:stop], v[:stop] / corner_speed_mps


class CombatCycle(NamedTuple):
    """CCT and its three parts (s); ``reason`` is empty when complete."""

    time_s: float
    turn_s: float
    unload_s: float
    accelerate_s: float
    end_time_s: float
    reason: str


def combat_cycle_time(h: Mapping[str, np.ndarray], change_rad: float = math.pi,
                      unload_load_factor: float = 1.1, unload_bank_rad: float = math.radians(5),
                      speed_tolerance_mps: float = KT_MPS,
                      start: int = 0) -> CombatCycle:
    """CCT = t_turn + t_unload + t_accel (docs/metrics.md §4.3).

    Turn as in DT; the unload is complete at the first sample after it with N_z <= 1.1
    and |phi| <= 5 deg; the acceleration when V >= V0 - 1 kt (interpolated), or at once
    if V is already there when the unload completes.
    """
    t = np.asarray(h["time_s"], dtype=float)
    v = np.asarray(h["true_airspeed_mps"], dtype=float)
    hc = heading_change(t, h["heading_rad"], change_rad, start)
    t0 = float(t[start])
    if hc.index < 0:
        return CombatCycle(NAN, NAN, NAN, NAN, NAN, "heading change not reached")
    unloaded = ((np.asarray(h["load_factor"]) <= unload_load_factor)
                & (np.abs(np.asarray(h["bank_angle_rad"])) <= unload_bank_rad))
    ku = ev.first_index(unloaded, hc.index)
    if ku < 0:
        return CombatCycle(NAN, hc.time_s - t0, NAN, NAN, NAN, "unload not completed")
    t_unload = float(t[ku])
    target = float(v[start]) - speed_tolerance_mps
    if v[ku] >= target:
        t_end = t_unload
    else:
        t_end, ka = ev.crossing_time(t, v, target, ku)
        if ka < 0:
            return CombatCycle(NAN, hc.time_s - t0, t_unload - hc.time_s, NAN, NAN,
                               "entry speed not regained")
    return CombatCycle(t_end - t0, hc.time_s - t0, t_unload - hc.time_s, t_end - t_unload,
                       t_end, "")


def altitude_excursion_m(h: Mapping[str, np.ndarray], start: int = 0, end: int = -1) -> float:
    """Largest |h - h0| over [start, end] [m]."""
    alt = np.asarray(h["altitude_m"], dtype=float)
    stop = alt.size if end == -1 else end + 1
    return float(np.max(np.abs(alt[start:stop] - alt[start])))
