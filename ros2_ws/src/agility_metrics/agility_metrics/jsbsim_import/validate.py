"""The imported point-mass model against JSBSim's own 6-DOF model, condition by condition.

JSBSim's values come from its level pull-ups (:meth:`fdm.Model.pullup`: JSBSim's forces and
moments at the state, the FCS pitch law bypassed as in the import, maximum power), solved
again at each condition, with its own forces; they follow the point metrics' definitions
(agility_metrics.point):

* P_s = V (T cos(alpha) - D)/W at 1 g and at half the sustained load factor, and the 1-g
  acceleration g (T cos(alpha) - D)/W;
* the lift limit: the largest load factor that solves (stepped, then bisected), or where
  the model's FCS holds the angle of attack below it, the lift at the angle it holds at
  full aft stick (flown); the instantaneous load factor is min(n_max, L/W there): the lift
  alone, thrust's normal component left out, as the point metrics' n_i = min(n_max,
  C_Lmax q S / W);
* the sustained load factor: the total normal load factor (L + T_n)/W at which P_s = 0,
  bisected within [1, the instantaneous load factor], as the point metrics' n_s;
* the maximum level Mach: the largest Mach at which P_s at 1 g is not negative, bisected.

One transient is listed beside them, not a steady quantity: the peak load factor of a 4-s
full-aft-stick step flown in JSBSim with its FCS on, against the point mass's available
load factor.
"""

from __future__ import annotations

import math

import numpy as np
from agility_sim.aircraft import Aircraft
from agility_sim.units import FT_M

from agility_metrics import point
from agility_metrics.jsbsim_import import flights, survey
from agility_metrics.jsbsim_import.fdm import Model, TrimPoint

G_FT = 32.174049
MACHS = (0.4, 0.6, 0.8, 0.9)
ALTS_FT = (10000.0, 20000.0)
#: Bisections of the sustained load factor (on [1, n_i]) and of the maximum level Mach.
_BISECT = 16
MAX_MACH_RANGE = (0.6, 4.0)


def _limit(model: Model, mach: float, alt_ft: float, n_max: float,
           fcs_limiter: bool) -> TrimPoint | None:
    """The pull-up at the lift limit, found as the import finds it (survey.column)."""
    return survey.column(model, mach, alt_ft, n_max if fcs_limiter else None)[1]


def _pullup_near(model: Model, mach: float, alt_ft: float, n: float,
                 guess: TrimPoint | None) -> TrimPoint | None:
    """The pull-up at ``n``, or where ``n`` falls in a band without a steady pull-up (a
    schedule of the model that jumps), the nearest one within 0.05 g."""
    for dn in (0.0, -0.005, 0.005, -0.01, 0.01, -0.02, 0.02, -0.05, 0.05):
        p = model.pullup(mach, alt_ft, n=n + dn, guess=guess)
        if p is not None:
            return p
    return None


def jsbsim_condition(model: Model, mach: float, alt_ft: float, n_max: float,
                     fcs_limiter: bool) -> dict:
    out: dict = {"mach": mach, "altitude_ft": alt_ft}
    model.reload()
    one = model.pullup(mach, alt_ft, n=1.0)
    if one is None:
        return out
    out["ps_1g_fps"] = one.ps_fps
    out["accel_1g_fps2"] = G_FT * one.along_lbf / one.weight_lbf
    v = one.vt_fps
    top = _limit(model, mach, alt_ft, n_max, fcs_limiter)
    if top is None:
        return out
    n_i = min(n_max, top.lift_lbf / top.weight_lbf)
    out["n_instantaneous"] = n_i
    out["itr_deg_s"] = math.degrees(G_FT * math.sqrt(max(n_i**2 - 1.0, 0.0)) / v)
    # sustained: P_s = 0 on [1, n_i] (the total normal load factor)
    hi = _pullup_near(model, mach, alt_ft, n_i, top if top.target_nlf <= n_i else None)
    if n_i <= 1.0 or one.ps_fps < 0:
        ns = 1.0
    elif hi is not None and hi.ps_fps >= 0:
        ns = n_i
    else:
        lo_n, hi_n, guess = 1.0, n_i, one
        for _ in range(_BISECT):
            mid = 0.5 * (lo_n + hi_n)
            p = _pullup_near(model, mach, alt_ft, mid, guess)
            if p is not None and p.ps_fps >= 0:
                lo_n, guess = mid, p
            else:
                hi_n = mid
        ns = lo_n
    out["n_sustained"] = ns
    out["str_deg_s"] = math.degrees(G_FT * math.sqrt(max(ns**2 - 1.0, 0.0)) / v)
    half = _pullup_near(model, mach, alt_ft, max(0.5 * ns, 1.0), one)
    if half is not None:
        out["ps_half_fps"] = half.ps_fps
    # the 6-DOF transient: full aft stick from level 1 g, FCS on, maximum power
    step = flights.pitch_step(model, mach, alt_ft, 4.0)
    if step is not None:
        out["n_flown_peak"] = float(np.max(step[1][step[0] >= 0.25]))
    return out


def jsbsim_max_mach(model: Model, alt_ft: float) -> tuple[float, bool]:
    """(the largest Mach whose 1-g P_s at maximum power is not negative, bisected; whether
    it is the range's end MAX_MACH_RANGE[1], i.e. a lower bound)."""
    model.reload()

    def level(m: float) -> bool:
        p = model.pullup(m, alt_ft, n=1.0)
        return p is not None and p.ps_fps >= 0.0

    lo, hi = MAX_MACH_RANGE
    if level(hi):
        return hi, True
    for _ in range(_BISECT):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if level(mid) else (lo, mid)
    return lo, False


def point_condition(ac: Aircraft, mach: float, alt_ft: float) -> dict:
    h = alt_ft * FT_M
    pp = point.point_performance(ac, h, mach)
    ns = float(pp.load_factor_sustained)
    one = point.level_forces(ac, h, mach, 1.0)
    half = point.level_forces(ac, h, mach, max(0.5 * ns, 1.0))
    return {"mach": mach, "altitude_ft": alt_ft, "n_sustained": ns,
            "str_deg_s": math.degrees(float(pp.turn_rate_sustained_rad_s)),
            "ps_1g_fps": float(one.specific_excess_power_mps) / FT_M,
            "ps_half_fps": float(half.specific_excess_power_mps) / FT_M,
            "accel_1g_fps2": float(one.acceleration_mps2) / FT_M,
            "n_instantaneous": float(pp.load_factor_available),
            "itr_deg_s": math.degrees(float(pp.turn_rate_instantaneous_rad_s))}


def point_max_mach(ac: Aircraft, alt_ft: float, lo: float = 0.6) -> tuple[float, bool]:
    """(the point mass's largest Mach with P_s(1 g) >= 0, bisected; whether that is the
    file's mach_max, the end of its tables: the aircraft may be faster, the file cannot
    say)."""
    hi = ac.mach_max
    h = alt_ft * FT_M
    if float(point.level_forces(ac, h, hi * 0.9999, 1.0).specific_excess_power_mps) >= 0:
        return hi, True
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        ok = float(point.level_forces(ac, h, mid, 1.0).specific_excess_power_mps) >= 0
        lo, hi = (mid, hi) if ok else (lo, mid)
    return lo, False


QUANTITIES = (("n_sustained", "sustained load factor [g]"),
              ("str_deg_s", "sustained turn rate [deg/s]"),
              ("ps_1g_fps", "P_s at 1 g [ft/s]"),
              ("ps_half_fps", "P_s at half the sustained load factor [ft/s]"),
              ("accel_1g_fps2", "1-g acceleration [ft/s^2]"),
              ("n_instantaneous", "instantaneous load factor [g]"),
              ("itr_deg_s", "instantaneous turn rate [deg/s]"),
              ("n_flown_peak", "peak load factor, full aft stick flown 4 s [g] (transient)"))
#: The steady quantities (all but the flown transient).
STEADY = {k for k, _ in QUANTITIES} - {"n_flown_peak"}


def validate(model: Model, ac: Aircraft, machs=MACHS, alts=ALTS_FT,
             max_mach_alt_ft: float | None = 10000.0) -> list[dict]:
    """Rows of (aircraft, condition, quantity, JSBSim, point mass, relative error, note)."""
    fcs_limiter = bool(flights.measure_limits(model)["fcs_limiter"])
    rows = []
    for h in alts:
        for m in machs:
            j = jsbsim_condition(model, m, h, ac.load_factor_max, fcs_limiter)
            p = point_condition(ac, m, h)
            for key, label in QUANTITIES:
                jv = j.get(key)
                pv = p[key] if key != "n_flown_peak" else p["n_instantaneous"]
                err = (pv - jv) / abs(jv) if jv not in (None, 0.0) else None
                rows.append({"aircraft": ac.name, "mach": m, "altitude_ft": h,
                             "quantity": label, "jsbsim": jv, "point_mass": pv,
                             "error": err, "steady": key in STEADY})
    if max_mach_alt_ft is not None:
        jv, j_edge = jsbsim_max_mach(model, max_mach_alt_ft)
        pv, p_edge = point_max_mach(ac, max_mach_alt_ft)
        note = []
        if j_edge:
            note.append(f"JSBSim still level at M {jv:g} (the search's end)")
        if p_edge:
            note.append(f"point mass at its table's end (mach_max {pv:g})")
        rows.append({"aircraft": ac.name, "mach": None, "altitude_ft": max_mach_alt_ft,
                     "quantity": "maximum level Mach [-]", "jsbsim": jv, "point_mass": pv,
                     "error": None if note else (pv - jv) / jv, "steady": True,
                     "note": "; ".join(note)})
    return rows


def within(rows: list[dict], tol: float = 0.03) -> tuple[int, int]:
    """(steady rows within ``tol`` of JSBSim, steady rows with a JSBSim value)."""
    steady = [r for r in rows if r["steady"] and r["jsbsim"] is not None]
    return sum(r["error"] is not None and abs(r["error"]) <= tol for r in steady), len(steady)


def markdown(rows: list[dict]) -> str:
    lines = ["| aircraft | altitude [ft] | Mach | quantity | JSBSim | point mass | error |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        def f(x):
            return "—" if x is None or (isinstance(x, float) and not np.isfinite(x)) \
                else f"{x:.3f}"
        err = "—" if r["error"] is None else f"{100 * r['error']:+.1f} %"
        if r.get("note"):
            err = r["note"]
        lines.append(f"| {r['aircraft']} | {r['altitude_ft']:,.0f} | "
                     f"{'—' if r['mach'] is None else r['mach']} | {r['quantity']} | "
                     f"{f(r['jsbsim'])} | {f(r['point_mass'])} | {err} |")
    ok, n = within(rows)
    lines.append("")
    lines.append(f"Steady quantities within 3 % of JSBSim: {ok} of {n}.")
    return "\n".join(lines) + "\n"
