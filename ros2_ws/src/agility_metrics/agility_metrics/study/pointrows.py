"""The model-based thesis rows of a run, from :mod:`agility_metrics.point_metrics`.

Evaluated at the run's initial condition (the trajectory's: M 0.8, 0.4 or 0.2728 at
10,000 ft) with the run's design (weight, thrust and wing-area scales):

* metrics runs: Herbst (Tables 7-9), Eidetics TA instantaneous/sustained with the roll-
  capture table and AA at 1 g (Tables 10-12), McAtee (Tables 20-22), and Table 13's corner
  turn rate, TA at the corner and the TA maximum over a Mach sweep at the run's altitude;
* roll-rate runs of trajectory 2: Table 30's TA, 90 deg over the roll-rate limit (the
  ``rate_limit`` roll model) times the run's roll-rate scale, at the available load factor;
* power runs of trajectory 3: Table 32's AA with Eq. 3's transition time (the spool time
  x the run's scale, max with the speed-brake time).

The axial agility of the metrics runs is given both ways: ``eidetics_axial`` with the
transition time at a point (as Tables 10-12) and ``eidetics_axial_eq3`` with Eq. 3's.
"""

from __future__ import annotations

import math

import numpy as np
from agility_sim.units import FT_M, LBF_N

from agility_metrics import point_metrics as pm
from agility_metrics.point import corner

#: the axial agility's transition time as the thesis took it (point_metrics.AA_TRANSITIONS):
#: Tables 10-12 at a point (2.0 s: Table 10's 190.7 ft/s^2 is our 381 ft/s Delta P_s over
#: 2.0 s), Table 32 as Eq. 3's spool time (its 2-6 s are 4 s x (1 + d))
TABLES_10_12_TRANSITION = "point"
TABLE32_TRANSITION = "eq3"
#: Mach sweep of Table 13's TA maximum (at the run's altitude)
TA_SWEEP_MACH = np.linspace(0.30, 0.90, 601)


def _e(value, units: str, source: str, reason: str = "") -> dict:
    v = float(np.ravel(np.asarray(value, dtype=float))[0])
    ok = math.isfinite(v)
    return {"value": v if ok else None, "units": units, "valid": ok, "reason": reason,
            "source": source}


def _design(rec, aircraft) -> dict:
    p = rec.spec.params
    w_lb = float(p.get("weight_lb", 0.0))
    return {"weight_n": aircraft.weight_n if w_lb <= 0 else w_lb * LBF_N,
            "thrust_scale": float(p.get("thrust_scale", 1.0)),
            "wing_area_scale": float(p.get("wing_area_scale", 1.0))}


def point_rows(rec, aircraft) -> dict[str, dict]:
    """The point-metric rows that apply to ``rec`` (see the module docstring), SI."""
    spec = rec.spec
    # one-element arrays: the point metrics are vectorised, and shape-(1,) inputs keep every
    # table lookup on its array path
    h = np.array([spec.altitude_ft * FT_M])
    m = np.array([spec.mach])
    kw = _design(rec, aircraft)
    out: dict[str, dict] = {}
    if spec.kind == "metrics":
        d = pm.point_metrics(aircraft, h, m, **kw)
        src = "point_metrics.point_metrics"
        out["herbst_axial"] = _e(d["herbst_axial_mps3"], "m/s^3", src)
        out["herbst_turn"] = _e(d["herbst_turn_rad_s2"], "rad/s^2", src)
        out["herbst_pitch"] = _e(d["herbst_pitch_rad_s2"], "rad/s^2", src)
        out["eidetics_torsional_inst"] = _e(d["torsional_agility_rad_s2"], "rad/s^2", src)
        out["eidetics_torsional_sust"] = _e(d["torsional_agility_sustained_rad_s2"], "rad/s^2",
                                            src)
        out["eidetics_axial"] = _e(d["axial_agility_mps2"], "m/s^2",
                                   f"{src} (transition={TABLES_10_12_TRANSITION!r})")
        out["eidetics_axial_eq3"] = _e(d["axial_agility_eq3_mps2"], "m/s^2",
                                       f"{src} (transition='eq3')")
        out["mcatee_turn_rate"] = _e(d["mcatee_turn_rate_rad_s"], "rad/s", src)
        out["mcatee_bleed_rate"] = _e(d["mcatee_bleed_rate_mps2"], "m/s^2",
                                      src, "dV_CAS/dt at max g")
        out["mcatee_accel_rate"] = _e(d["mcatee_accel_1g_mps2"], "m/s^2",
                                      src, "dV_CAS/dt at 1 g")
        out["mitchell_t_roll"] = _e(d["mitchell_t_roll_s"], "s", src,
                                    "90 deg over the roll-rate limit at the available N_z")
        out.update(_table13(aircraft, h, kw))
    elif spec.trajectory == 2:
        scale = float(spec.params.get("roll_rate_scale", 1.0))
        ta = pm.torsional_agility_point(aircraft, h, m, roll_model="rate_limit",
                                        roll_rate_scale=scale, **kw)
        src = "point_metrics.torsional_agility_point(rate_limit)"
        out["eidetics_torsional"] = _e(ta.value_rad_s2, "rad/s^2", src)
        out["roll_time_90"] = _e(ta.capture_time_s, "s", src)
    elif spec.trajectory == 3 and "power_time" in {v.mode for v in spec.variations}:
        scale = float(spec.params.get("spool_time_scale", 1.0))
        aa = pm.axial_agility_point(aircraft, h, m, transition=TABLE32_TRANSITION,
                                    spool_time_scale=scale, **kw)
        src = f"point_metrics.axial_agility_point(transition={TABLE32_TRANSITION!r})"
        dps_ft_s = float(np.ravel(aa.delta_ps_mps)[0]) / FT_M
        out["eidetics_axial"] = _e(aa.value_mps2, "m/s^2", src,
                                   f"delta P_s {dps_ft_s:.1f} ft/s at 1 g")
        out["transition_time"] = _e(aa.transition_time_s, "s", src)
    return out


def _table13(aircraft, h, kw) -> dict[str, dict]:
    """Corner turn rate, TA at the corner and the TA maximum (Mach sweep), Table 13."""
    cm, _ = corner(aircraft, h, kw["weight_n"], kw["wing_area_scale"])
    cm = np.asarray(cm, dtype=float).reshape(1)
    at_c = pm.torsional_agility_point(aircraft, h, cm, **kw)
    sweep = pm.torsional_agility_point(aircraft, np.full_like(TA_SWEEP_MACH, h[0]),
                                       TA_SWEEP_MACH, **kw)
    k = int(np.nanargmax(sweep.value_rad_s2))
    src = "point_metrics.torsional_agility_point"
    return {"corner_mach": _e(cm, "-", "point.corner"),
            "classic_turn_rate_corner": _e(at_c.turn_rate_rad_s, "rad/s", src, "ITR at corner"),
            "eidetics_torsional_corner": _e(at_c.value_rad_s2, "rad/s^2", src),
            "eidetics_torsional_max": _e(sweep.value_rad_s2[k], "rad/s^2", src,
                                         "maximum over M 0.30-0.90"),
            "ta_max_mach": _e(TA_SWEEP_MACH[k], "-", src)}


def ta_maximum(aircraft, altitude_m: float, capture_times_s=None,
               **design) -> tuple[float, float, float]:
    """(Mach, TA [rad/s^2], load factor) of the TA maximum over :data:`TA_SWEEP_MACH`.

    ``capture_times_s`` replaces the values of the aircraft's roll-capture table (same load
    factors) to show how the maximum moves with the capture time near 10 g (Table 13).
    """
    sweep = pm.torsional_agility_point(aircraft, np.full_like(TA_SWEEP_MACH, altitude_m),
                                       TA_SWEEP_MACH, **design)
    ta = sweep.value_rad_s2
    if capture_times_s is not None:
        t = np.interp(sweep.load_factor, aircraft.roll_capture_time_90_s.x, capture_times_s)
        ta = sweep.turn_rate_rad_s / t
    k = int(np.nanargmax(ta))
    return float(TA_SWEEP_MACH[k]), float(ta[k]), float(sweep.load_factor[k])
