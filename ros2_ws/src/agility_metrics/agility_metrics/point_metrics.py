"""Model-based agility metrics at a flight condition (uses the agility_sim aircraft model).

The thesis evaluated most metrics on the model rather than on trajectories; these are
those evaluations, vectorised over (altitude, Mach) arrays. Load factors are the normal
load factor n = (L + T sin(alpha))/W of agility_metrics.point and turn rates
g sqrt(n^2 - 1)/V; the available n is the thesis's n_i = min(n_max, C_Lmax q S / W).

* Herbst (eqs. 11-13) at a constant-maneuver condition: a coordinated level turn (axial,
  turn) or a wings-level pull through gamma = 0 (pitch) at load factor n, N_z held, fixed
  power, at constant weight (the thesis's Mach sweeps hold W fixed; ``fuel_flow=True``
  lets W fall at the model's fuel flow). The force rates are central differences of the
  model along the path (V moving at V'), fed to the same pure equations as the
  time-history version. With N_z held, psi'' = -psi' V'/V and gamma'' = -gamma' V'/V
  exactly (docs/metrics.md §2); V'' = (d(T cos a - D)/dV)_n V' (g/W) carries the Mach slopes of
  the thrust and drag tables.
* Eidetics torsional agility TA = psi'/dt_c90 with one of two explicit roll models:
  ``"capture_table"`` (the aircraft's roll-capture-time table, the thesis's Fig. 19; it
  reproduces Tables 10-13) or ``"rate_limit"`` (90 deg over the roll-rate limit, no roll
  acceleration; it reproduces Table 30). Instantaneous: at the available n and ITR;
  sustained: at the sustained n and STR.
* Eidetics axial agility AA = (Ps(max A/B, brake in) - Ps(idle, brake out))/dt at the same
  (h, M, N_z), with one of two named transition times (:data:`AA_TRANSITIONS`):
  ``"point"``, the aircraft file's ``controls.ps_transition_time`` at a point (the
  thesis's Fig. 21 model input; 2.0 s for the F-99A: what its Tables 10-12 used), or
  ``"eq3"``, Eq. 3's larger of the engine spool and speed-brake times (4 s: what its
  Table 32 used, 2-6 s over the power-rate variation). Both are the larger of their time
  and the speed-brake time.
* McAtee: ITR, max-g bleed rate and 1-g acceleration in KCAS/s.
* Mitchell's T_roll, the least time to bank 90 deg about the velocity vector: 90 deg over
  the roll-rate limit at the available load factor (the ``rate_limit`` roll model, no roll
  acceleration). His T_steer, the least time for a 180-deg level turn, needs a flight: it
  is the combat cycle's ``turn_time_s`` (agility_metrics.maneuver_metrics).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from agility_sim import propulsion
from agility_sim.aircraft import Aircraft
from agility_sim.atmosphere import atmosphere
from agility_sim.errors import UnknownNameError
from agility_sim.units import DEG_RAD as DEG
from agility_sim.units import G0_MPS2

from agility_metrics.metrics import eidetics, em, herbst
from agility_metrics.point import (
    level_forces,
    load_factor_available,
    point_performance,
    sustained_load_factor,
)

ROLL_MODELS = ("capture_table", "rate_limit")
#: the transition times of the axial agility: at a point (Tables 10-12) or Eq. 3 (Table 32)
AA_TRANSITIONS = ("point", "eq3")
_DT_S = 1e-3  #: time step of the central differences along the constant-maneuver path


class HerbstPoint(NamedTuple):
    """Herbst agility at a constant-maneuver condition (SI)."""

    axial_mps3: np.ndarray  #: V'' in the level turn
    turn_rad_s2: np.ndarray  #: psi'' in the level turn
    pitch_rad_s2: np.ndarray  #: gamma'' in the wings-level pull through gamma = 0
    load_factor: np.ndarray
    v_dot_mps2: np.ndarray
    turn_rate_rad_s: np.ndarray
    pitch_rate_rad_s: np.ndarray


def _level(ac, h, v, a, n, throttle, w, thrust_scale, wing_area_scale):
    """(T cos a - D [N], fuel weight flow [N/s], dV/dt) of level flight at speed v."""
    mach = v / a
    lf = level_forces(ac, h, mach, n, throttle, weight_n=w, thrust_scale=thrust_scale,
                      wing_area_scale=wing_area_scale)
    _, fuel, _ = propulsion.thrust(ac, h, mach, throttle, thrust_scale)
    return lf.thrust_n * np.cos(lf.alpha_rad) - lf.drag_n, fuel, lf.acceleration_mps2


def herbst_point(ac: Aircraft, altitude_m, mach, load_factor=None, throttle=1.0,
                 weight_n=None, thrust_scale=1.0, wing_area_scale=1.0,
                 fuel_flow: bool = False, cl_max_scale=1.0, n_max_scale=1.0) -> HerbstPoint:
    """Herbst axial/turn/pitch agility at (h, M) and load factor n (default: available)."""
    h = np.asarray(altitude_m, dtype=float)
    m = np.asarray(mach, dtype=float)
    w0 = ac.weight_n if weight_n is None else weight_n
    n_av, _ = load_factor_available(ac, h, m, w0, wing_area_scale, cl_max_scale, n_max_scale)
    n = n_av if load_factor is None else np.minimum(load_factor, n_av)
    n = np.asarray(n, dtype=float)
    a = atmosphere(h).speed_of_sound_mps
    v = m * a
    args = (throttle, w0, thrust_scale, wing_area_scale)
    _, fuel, v_dot = _level(ac, h, v, a, n, *args)
    w_dot = -fuel if fuel_flow else np.zeros(np.shape(fuel))
    d = _DT_S
    fx_p, _, _ = _level(ac, h, v + v_dot * d, a, n, throttle, w0 + w_dot * d, thrust_scale,
                        wing_area_scale)
    fx_m, _, _ = _level(ac, h, v - v_dot * d, a, n, throttle, w0 - w_dot * d, thrust_scale,
                        wing_area_scale)
    fx_dot = (fx_p - fx_m) / (2.0 * d)
    w = np.broadcast_to(np.asarray(w0, dtype=float), np.shape(v))
    zero = np.zeros(np.shape(v))
    axial = herbst.herbst_axial(w, fx_dot, w_dot, v_dot, zero, zero)
    normal = n * w
    normal_dot = n * w_dot  # N_z held while the weight drops
    bank = np.arccos(np.clip(1.0 / np.maximum(n, 1.0), -1.0, 1.0))
    psi_dot = em.turn_rate_rad_s(n, v)
    turn = herbst.herbst_turn(v, w, normal, normal_dot, bank, zero, w_dot, v_dot, zero, zero,
                              psi_dot)
    gamma_dot = G0_MPS2 * (n - 1.0) / v
    pitch = herbst.herbst_pitch(v, w, normal, normal_dot, zero, zero, w_dot, v_dot, zero,
                                gamma_dot)
    return HerbstPoint(axial, turn, pitch, n, v_dot, psi_dot, gamma_dot)


# ---- torsional agility ------------------------------------------------------------------
def roll_capture_time_s(ac: Aircraft, load_factor, mach, model: str = "capture_table",
                        roll_angle_rad: float = 90.0 * DEG, roll_rate_scale=1.0):
    """Time to roll ``roll_angle_rad`` about V and stop, at load factor n [s].

    ``capture_table``: the aircraft's 90-deg roll-capture table (Fig. 19), scaled by the
    roll angle over 90 deg; ``rate_limit``: roll angle over the roll-rate limit p(n, M).
    Both divide by ``roll_rate_scale``.
    """
    if model == "capture_table":
        t90, _ = ac.roll_capture_time_90_s(load_factor)
        t = t90 * (roll_angle_rad / (90.0 * DEG))
    elif model == "rate_limit":
        p, _ = ac.roll_rate_max_rad_s(load_factor, mach)
        t = roll_angle_rad / p
    else:
        raise UnknownNameError("roll model", model, list(ROLL_MODELS))
    return np.asarray(t, dtype=float) / roll_rate_scale


class TorsionalAgility(NamedTuple):
    """TA and its parts (SI)."""

    value_rad_s2: np.ndarray
    turn_rate_rad_s: np.ndarray
    capture_time_s: np.ndarray
    load_factor: np.ndarray


def torsional_agility_point(ac: Aircraft, altitude_m, mach, sustained: bool = False,
                            load_factor=None, roll_model: str = "capture_table",
                            weight_n=None, thrust_scale=1.0, wing_area_scale=1.0,
                            roll_rate_scale=1.0, cl_max_scale=1.0,
                            n_max_scale=1.0) -> TorsionalAgility:
    """Eidetics TA at (h, M): instantaneous (available n, ITR) or sustained (n_s, STR).

    With ``load_factor`` the turn is at that n (capped at the available one) instead.
    """
    h = np.asarray(altitude_m, dtype=float)
    m = np.asarray(mach, dtype=float)
    lim = {"cl_max_scale": cl_max_scale, "n_max_scale": n_max_scale}
    n_av, _ = load_factor_available(ac, h, m, weight_n, wing_area_scale, **lim)
    if load_factor is not None:
        n = np.minimum(np.asarray(load_factor, dtype=float), n_av)
    elif sustained:
        n = sustained_load_factor(ac, h, m, weight_n=weight_n, thrust_scale=thrust_scale,
                                  wing_area_scale=wing_area_scale, **lim)
    else:
        n = n_av
    v = m * atmosphere(h).speed_of_sound_mps
    rate = em.turn_rate_rad_s(n, v)
    t = roll_capture_time_s(ac, n, m, roll_model, roll_rate_scale=roll_rate_scale)
    return TorsionalAgility(eidetics.torsional_agility(rate, t), rate, t, np.asarray(n))


# ---- axial agility ----------------------------------------------------------------------
def ps_transition_time_s(ac: Aircraft) -> float:
    """Time to change P_s states, max A/B to idle (the thesis's Fig. 21) [s].

    The aircraft file's optional ``controls.ps_transition_time``; without it, the spool
    time. (The simulator's engine spools at ``spool_time`` both ways; this time is the
    model input of the point AA, as the thesis's Tables 10-12 used it.)
    """
    return float(ac.ps_transition_time_s)


class AxialAgility(NamedTuple):
    """AA and its parts (SI)."""

    value_mps2: np.ndarray
    delta_ps_mps: np.ndarray
    ps_max_mps: np.ndarray
    ps_min_mps: np.ndarray
    transition_time_s: np.ndarray


def aa_transition_time_s(ac: Aircraft, transition: str = "point", scale=1.0) -> np.ndarray:
    """The axial agility's transition time [s] for a named choice of :data:`AA_TRANSITIONS`:
    max(``time`` x ``scale``, speed-brake time), ``time`` the P_s-state change time at a
    point (``"point"``) or the engine spool time (``"eq3"``, the thesis's Eq. 3)."""
    if transition == "point":
        base = ps_transition_time_s(ac)
    elif transition == "eq3":
        base = float(ac.spool_time_s)
    else:
        raise UnknownNameError("axial-agility transition", transition, list(AA_TRANSITIONS))
    return eidetics.transition_time(base * np.asarray(scale, dtype=float), ac.speedbrake_time_s)


def axial_agility_point(ac: Aircraft, altitude_m, mach, load_factor=1.0,
                        transition_time_s=None, weight_n=None, thrust_scale=1.0,
                        wing_area_scale=1.0, spool_time_scale=1.0,
                        transition: str = "point") -> AxialAgility:
    """Eidetics AA at (h, M, N_z): both P_s states at the same condition.

    P_s,max: max A/B, speed brake in; P_s,min: idle, speed brake out. dt: the given
    transition time, or :func:`aa_transition_time_s` of the named ``transition`` with
    ``spool_time_scale``.
    """
    kw = {"weight_n": weight_n, "thrust_scale": thrust_scale, "wing_area_scale": wing_area_scale}
    hi = level_forces(ac, altitude_m, mach, load_factor, 1.0, 0.0, **kw)
    lo = level_forces(ac, altitude_m, mach, load_factor, 0.0, 1.0, **kw)
    if transition_time_s is None:
        transition_time_s = aa_transition_time_s(ac, transition, spool_time_scale)
    dt = np.asarray(transition_time_s, dtype=float)
    ps_max, ps_min, dt = np.broadcast_arrays(hi.specific_excess_power_mps,
                                             lo.specific_excess_power_mps, dt)
    return AxialAgility(eidetics.axial_agility(ps_max, ps_min, dt), ps_max - ps_min, ps_max,
                        ps_min, dt)


# ---- everything at a point --------------------------------------------------------------
def point_metrics(ac: Aircraft, altitude_m, mach, weight_n=None, thrust_scale=1.0,
                  wing_area_scale=1.0, cl_max_scale=1.0, n_max_scale=1.0,
                  roll_rate_limit_scale=1.0) -> dict[str, np.ndarray]:
    """The model-based metrics of ``agility point`` (unit-suffixed keys; SI except the
    McAtee rates, which are in KCAS/s as their names say). The scales may be per point:
    C_Lmax and n_max as the core's Design; ``roll_rate_limit_scale`` scales the roll-rate
    limit, so the ``rate_limit`` roll model's times (not the roll-capture table's)."""
    kw = {"weight_n": weight_n, "thrust_scale": thrust_scale, "wing_area_scale": wing_area_scale}
    lim = {"cl_max_scale": cl_max_scale, "n_max_scale": n_max_scale}
    hb = herbst_point(ac, altitude_m, mach, **kw, **lim)
    ta = torsional_agility_point(ac, altitude_m, mach, **kw, **lim)
    ts = torsional_agility_point(ac, altitude_m, mach, sustained=True, **kw, **lim)
    tr = torsional_agility_point(ac, altitude_m, mach, roll_model="rate_limit",
                                 roll_rate_scale=roll_rate_limit_scale, **kw, **lim)
    aa = axial_agility_point(ac, altitude_m, mach, **kw)
    aa3 = axial_agility_point(ac, altitude_m, mach, transition="eq3", **kw)
    pp = point_performance(ac, altitude_m, mach, **lim, **{k: v for k, v in kw.items()
                                                            if v is not None})
    return {
        "herbst_axial_mps3": hb.axial_mps3,
        "herbst_turn_rad_s2": hb.turn_rad_s2,
        "herbst_pitch_rad_s2": hb.pitch_rad_s2,
        "torsional_agility_rad_s2": ta.value_rad_s2,
        "torsional_agility_sustained_rad_s2": ts.value_rad_s2,
        "torsional_agility_rate_limit_rad_s2": tr.value_rad_s2,
        "roll_capture_time_s": ta.capture_time_s,
        "roll_capture_time_sustained_s": ts.capture_time_s,
        "mitchell_t_roll_s": tr.capture_time_s,
        "axial_agility_mps2": aa.value_mps2,
        "axial_agility_delta_ps_mps": aa.delta_ps_mps,
        "axial_agility_transition_time_s": aa.transition_time_s,
        "axial_agility_eq3_mps2": aa3.value_mps2,
        "axial_agility_eq3_transition_time_s": aa3.transition_time_s,
        "mcatee_turn_rate_rad_s": pp.turn_rate_instantaneous_rad_s,
        "mcatee_bleed_rate_mps2": pp.cas_rate_max_g_mps2,
        "mcatee_accel_1g_mps2": pp.cas_rate_1g_mps2,
    }
