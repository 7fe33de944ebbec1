"""Point performance of an aircraft model at a flight condition (level flight).

Uses the agility_sim model (tables, trimmed aerodynamics, thrust). Load factors here are
the total normal load factor n = (L + T sin(alpha))/W, which is what turns a level flight
path (turn rate g sqrt(n^2 - 1)/V exactly). The available one is the energy-maneuverability
n_i = min(n_max, C_Lmax q S / W) of the thesis's point metrics: it leaves out what the
thrust's normal component could add at C_Lmax (the simulator's maximum-g turns include it;
see agility_sim.aerodynamics). Everything is vectorised over (altitude, Mach) arrays.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from agility_sim import aerodynamics, propulsion
from agility_sim.aircraft import Aircraft
from agility_sim.atmosphere import atmosphere, calibrated_airspeed

from agility_metrics.metrics import em, mcatee

_BISECTIONS = 50


class LevelForces(NamedTuple):
    """Level flight at (h, M, N_z, power): speeds, forces and rates (SI)."""

    true_airspeed_mps: np.ndarray
    dynamic_pressure_pa: np.ndarray
    thrust_n: np.ndarray
    drag_n: np.ndarray
    alpha_rad: np.ndarray
    acceleration_mps2: np.ndarray  #: dV/dt = g (T cos(alpha) - D) / W
    specific_excess_power_mps: np.ndarray
    cas_per_tas: np.ndarray  #: (dV_CAS/dV)_h [-]


def level_forces(ac: Aircraft, altitude_m, mach, load_factor, throttle=1.0, speedbrake=0.0,
                 weight_n=None, thrust_scale=1.0, wing_area_scale=1.0) -> LevelForces:
    """Forces and accelerations of a level (gamma = 0) flight condition."""
    w = ac.weight_n if weight_n is None else weight_n
    s = ac.wing_area_m2 * wing_area_scale
    atm = atmosphere(altitude_m)
    v = np.asarray(mach, float) * atm.speed_of_sound_mps
    q = 0.5 * atm.density_kgpm3 * v**2
    t, _, _ = propulsion.thrust(ac, altitude_m, mach, throttle, thrust_scale)
    aero = aerodynamics.trim_normal(ac, altitude_m, q, mach, load_factor, w, speedbrake, s, t)
    along = t * np.cos(aero.angle_of_attack_rad)
    accel = em.G0_MPS2 * (along - aero.drag_n) / w
    dv = 0.01
    a = atm.speed_of_sound_mps
    dcas = (calibrated_airspeed((v + dv) / a, atm.pressure_pa)
            - calibrated_airspeed((v - dv) / a, atm.pressure_pa)) / (2 * dv)
    return LevelForces(v, q, t, aero.drag_n, aero.angle_of_attack_rad, accel,
                       em.specific_excess_power_mps(v, along, aero.drag_n, w), dcas)


def load_factor_available(ac: Aircraft, altitude_m, mach, weight_n=None, wing_area_scale=1.0,
                          cl_max_scale=1.0, n_max_scale=1.0):
    """min(n_max, C_Lmax q S / W) and whether it is lift-limited (C_Lmax and n_max times
    their per-point scales)."""
    w = ac.weight_n if weight_n is None else weight_n
    atm = atmosphere(altitude_m)
    q = 0.5 * atm.density_kgpm3 * (np.asarray(mach, float) * atm.speed_of_sound_mps) ** 2
    n_hi, _, lift = aerodynamics.load_factor_limits(ac, altitude_m, q, mach, w,
                                                    ac.wing_area_m2 * wing_area_scale,
                                                    cl_max_scale, n_max_scale)
    return n_hi, lift


def sustained_load_factor(ac: Aircraft, altitude_m, mach, throttle=1.0, cl_max_scale=1.0,
                          n_max_scale=1.0, **kw):
    """n_s with P_s(n_s) = 0 in level flight, capped at the available n (1.0 if P_s(1) < 0)."""
    n_hi, _ = load_factor_available(ac, altitude_m, mach, kw.get("weight_n"),
                                    kw.get("wing_area_scale", 1.0), cl_max_scale, n_max_scale)
    lo = np.ones(np.broadcast(np.asarray(altitude_m), np.asarray(mach)).shape)
    hi = np.broadcast_to(n_hi, lo.shape).astype(float)
    ps_hi = level_forces(ac, altitude_m, mach, hi, throttle, **kw).specific_excess_power_mps
    capped = ps_hi >= 0
    for _ in range(_BISECTIONS):
        mid = 0.5 * (lo + hi)
        ps = level_forces(ac, altitude_m, mach, mid, throttle, **kw).specific_excess_power_mps
        lo = np.where(ps >= 0, mid, lo)
        hi = np.where(ps >= 0, hi, mid)
    return np.where(capped, n_hi, lo)


def corner(ac: Aircraft, altitude_m, weight_n=None, wing_area_scale=1.0, cl_max_scale=1.0,
           n_max_scale=1.0):
    """(corner Mach, corner speed [m/s]): where C_Lmax q S / W = n_max (fixed point in M)."""
    w = ac.weight_n if weight_n is None else weight_n
    atm = atmosphere(altitude_m)
    s = ac.wing_area_m2 * wing_area_scale
    n_max = ac.load_factor_max * np.asarray(n_max_scale, dtype=float)
    cl_scale = np.asarray(cl_max_scale, dtype=float)
    mach = np.full(np.broadcast_shapes(np.shape(altitude_m), np.shape(w), np.shape(s),
                                       n_max.shape, cl_scale.shape), 0.6)
    for _ in range(30):
        clmax = ac.cl_max(altitude_m, mach)[0] * cl_scale
        v = em.corner_speed_mps(n_max, w, atm.density_kgpm3, s, clmax)
        mach = v / atm.speed_of_sound_mps
    return mach, v


class PointPerformance(NamedTuple):
    """Point performance at (h, M), max power unless stated (SI, unit-suffixed)."""

    corner_mach: np.ndarray
    corner_speed_mps: np.ndarray
    load_factor_available: np.ndarray
    load_factor_sustained: np.ndarray
    turn_rate_instantaneous_rad_s: np.ndarray
    turn_rate_sustained_rad_s: np.ndarray
    turn_radius_instantaneous_m: np.ndarray
    specific_excess_power_mps: np.ndarray  #: at 1 g, max power
    cas_rate_1g_mps2: np.ndarray  #: McAtee 1-g acceleration, dV_CAS/dt
    cas_rate_max_g_mps2: np.ndarray  #: McAtee max-g bleed rate, dV_CAS/dt
    thrust_to_weight: np.ndarray  #: max A/B thrust at the condition / weight
    wing_loading_pa: np.ndarray
    true_airspeed_mps: np.ndarray


def point_performance(ac: Aircraft, altitude_m, mach, cl_max_scale=1.0, n_max_scale=1.0,
                      **kw) -> PointPerformance:
    """All point-performance numbers at (altitude_m, mach), vectorised (``kw``: those of
    :func:`level_forces`; C_Lmax and n_max times their per-point scales)."""
    w = ac.weight_n if kw.get("weight_n") is None else kw["weight_n"]  # float or per point
    lim = {"cl_max_scale": cl_max_scale, "n_max_scale": n_max_scale}
    n_hi, _ = load_factor_available(ac, altitude_m, mach, kw.get("weight_n"),
                                    kw.get("wing_area_scale", 1.0), **lim)
    one = level_forces(ac, altitude_m, mach, 1.0, **kw)
    top = level_forces(ac, altitude_m, mach, n_hi, **kw)
    n_s = sustained_load_factor(ac, altitude_m, mach, **lim, **kw)
    cm, cv = corner(ac, altitude_m, kw.get("weight_n"), kw.get("wing_area_scale", 1.0), **lim)
    v = one.true_airspeed_mps
    return PointPerformance(
        corner_mach=cm, corner_speed_mps=cv, load_factor_available=n_hi,
        load_factor_sustained=n_s,
        turn_rate_instantaneous_rad_s=em.turn_rate_rad_s(n_hi, v),
        turn_rate_sustained_rad_s=em.turn_rate_rad_s(n_s, v),
        turn_radius_instantaneous_m=em.turn_radius_m(n_hi, v),
        specific_excess_power_mps=one.specific_excess_power_mps,
        cas_rate_1g_mps2=mcatee.cas_rate(one.acceleration_mps2, one.cas_per_tas),
        cas_rate_max_g_mps2=mcatee.cas_rate(top.acceleration_mps2, top.cas_per_tas),
        thrust_to_weight=one.thrust_n / w,
        wing_loading_pa=em.wing_loading_pa(w, ac.wing_area_m2 * kw.get("wing_area_scale", 1.0)),
        true_airspeed_mps=v,
    )
