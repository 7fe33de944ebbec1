"""The imported point-mass model against JSBSim's own trimmed 6-DOF model, condition by
condition.

JSBSim's values come from its trims (the FCS pitch law bypassed, as in the import), with
its own forces: the sustained load factor is the largest total normal load factor
(L + T sin alpha)/W at which a wings-level pull-up trims with the throttle within
[0, 1] (bisected); P_s = V (T_max cos(alpha) - D)/W at the trimmed state with every engine
run to steady state at maximum power; the 1-g acceleration is g (T_max cos(alpha) - D)/W;
the instantaneous turn's load factor the largest that trims (descending where the engines
cannot hold it), capped at n_max; the maximum level Mach the largest Mach whose 1-g trim
holds at maximum power. One transient is listed beside them, not a steady quantity: the
peak load factor of a 4-s full-aft-stick step flown in JSBSim with its FCS on, against
the point mass's available load factor. The point-mass values are the workbench's own
(agility_metrics.point).
"""

from __future__ import annotations

import math

import numpy as np
from agility_sim.aircraft import Aircraft
from agility_sim.units import FT_M

from agility_metrics import point
from agility_metrics.jsbsim_import.fdm import Model, TrimPoint
from agility_metrics.jsbsim_import.flights import pitch_step
from agility_metrics.jsbsim_import.survey import _descent_for

G_FT = 32.174049
MACHS = (0.4, 0.6, 0.8, 0.9)
ALTS_FT = (10000.0, 20000.0)
_BISECT = 10


def _trim_total(model: Model, mach: float, alt_ft: float, n_total: float,
                gamma_deg: float = 0.0) -> TrimPoint | None:
    """A pull-up trim whose (L + T sin alpha)/W is ``n_total`` (lift target iterated)."""
    target = n_total
    p = None
    for _ in range(3):
        p = model.trim(mach, alt_ft, target, gamma_deg)
        if p is None:
            return None
        target += n_total - p.normal_load_factor
    return p


def _ps(model: Model, p: TrimPoint) -> tuple[float, float]:
    """(P_s [ft/s], dV/dt [ft/s^2]) at maximum power at the trimmed state ``p``."""
    t_max = model.steady_thrust(1.0)
    along = t_max * math.cos(math.radians(p.alpha_deg)) - p.drag_lbf
    return p.vt_fps * along / p.weight_lbf, G_FT * along / p.weight_lbf


def jsbsim_condition(model: Model, mach: float, alt_ft: float, n_max: float) -> dict:
    out: dict = {"mach": mach, "altitude_ft": alt_ft}
    model.reload()
    one = model.trim(mach, alt_ft, 1.0)
    if one is None:
        return out
    out["ps_1g_fps"], out["accel_1g_fps2"] = _ps(model, one)
    v = one.vt_fps
    # sustained: bisect the total load factor between a trim that holds and one that fails
    lo, hi = 1.0, None
    n = 2.0
    while hi is None and n <= n_max + 1.0:
        p = _trim_total(model, mach, alt_ft, n)
        if p is None or p.throttle_cmd > 1.0:
            hi = n
        else:
            lo = n
            n += 1.0
    if hi is None:
        out["n_sustained"] = min(lo, n_max)
    else:
        for _ in range(_BISECT):
            mid = 0.5 * (lo + hi)
            p = _trim_total(model, mach, alt_ft, mid)
            lo, hi = (mid, hi) if p is not None else (lo, mid)
        out["n_sustained"] = min(lo, n_max)
    ns = out["n_sustained"]
    out["str_deg_s"] = math.degrees(G_FT * math.sqrt(max(ns**2 - 1, 0.0)) / v)
    if 0.5 * ns <= 1.0:  # the point mass holds 1 g there too
        out["ps_half_fps"] = out["ps_1g_fps"]
    else:
        half = _trim_total(model, mach, alt_ft, 0.5 * ns)
        if half is not None:
            out["ps_half_fps"] = _ps(model, half)[0]
    # instantaneous: the largest that trims (descending if need be), capped at n_max:
    # stepped up by 0.5, then bisected between the last trim and the first failure
    done = [one]

    def trims(n: float) -> TrimPoint | None:
        p = model.trim(mach, alt_ft, n)
        if p is None and len(done) >= 2:
            g = _descent_for(model, done[-2:], n, mach, alt_ft)
            p = model.trim(mach, alt_ft, n, g) if g is not None and g < 0 else None
        if p is not None:
            done.append(p)
        return p

    good, bad = 1.0, None
    n = 1.5
    while bad is None and good < n_max:
        if trims(min(n, n_max)) is None:
            bad = min(n, n_max)
        else:
            good = min(n, n_max)
            n += 0.5
    if bad is not None:
        for _ in range(6):
            mid = 0.5 * (good + bad)
            good, bad = (mid, bad) if trims(mid) is not None else (good, mid)
    n_i = max(max(p.normal_load_factor for p in done if p.target_nlf <= good + 1e-9), ns)
    out["n_instantaneous"] = min(n_i, n_max)
    # the 6-DOF transient: full aft stick from the 1-g trim, FCS on, maximum power
    step = pitch_step(model, mach, alt_ft, 4.0)
    if step is not None:
        out["n_flown_peak"] = float(np.max(step[1]))
    out["itr_deg_s"] = math.degrees(G_FT * math.sqrt(max(out["n_instantaneous"] ** 2 - 1, 0))
                                    / v)
    return out


def jsbsim_max_mach(model: Model, alt_ft: float, lo: float = 0.6, hi: float = 2.2) -> float:
    if model.trim(hi, alt_ft, 1.0) is not None:
        return hi
    for _ in range(_BISECT):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if model.trim(mid, alt_ft, 1.0) is not None else (lo, mid)
    return lo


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


def point_max_mach(ac: Aircraft, alt_ft: float, lo: float = 0.6) -> float:
    hi = ac.mach_max
    h = alt_ft * FT_M
    if float(point.level_forces(ac, h, hi * 0.9999, 1.0).specific_excess_power_mps) >= 0:
        return hi
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        ok = float(point.level_forces(ac, h, mid, 1.0).specific_excess_power_mps) >= 0
        lo, hi = (mid, hi) if ok else (lo, mid)
    return lo


QUANTITIES = (("n_sustained", "sustained load factor [g]"),
              ("str_deg_s", "sustained turn rate [deg/s]"),
              ("ps_1g_fps", "P_s at 1 g [ft/s]"),
              ("ps_half_fps", "P_s at half the sustained load factor [ft/s]"),
              ("accel_1g_fps2", "1-g acceleration [ft/s^2]"),
              ("n_instantaneous", "instantaneous load factor [g]"),
              ("itr_deg_s", "instantaneous turn rate [deg/s]"),
              ("n_flown_peak", "peak load factor, full aft stick flown 4 s [g] (transient)"))


def validate(model: Model, ac: Aircraft, machs=MACHS, alts=ALTS_FT,
             max_mach_alt_ft: float | None = 10000.0) -> list[dict]:
    """Rows of (aircraft, condition, quantity, JSBSim, point mass, relative error)."""
    rows = []
    for h in alts:
        for m in machs:
            j = jsbsim_condition(model, m, h, ac.load_factor_max)
            p = point_condition(ac, m, h)
            for key, label in QUANTITIES:
                jv = j.get(key)
                pv = p[key] if key != "n_flown_peak" else p["n_instantaneous"]
                err = (pv - jv) / abs(jv) if jv not in (None, 0.0) else None
                rows.append({"aircraft": ac.name, "mach": m, "altitude_ft": h,
                             "quantity": label, "jsbsim": jv, "point_mass": pv,
                             "error": err})
    if max_mach_alt_ft is not None:
        jv = jsbsim_max_mach(model, max_mach_alt_ft)
        pv = point_max_mach(ac, max_mach_alt_ft)
        rows.append({"aircraft": ac.name, "mach": None, "altitude_ft": max_mach_alt_ft,
                     "quantity": "maximum level Mach [-]", "jsbsim": jv, "point_mass": pv,
                     "error": (pv - jv) / jv})
    return rows


def markdown(rows: list[dict]) -> str:
    lines = ["| aircraft | altitude [ft] | Mach | quantity | JSBSim | point mass | error |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        def f(x):
            return "—" if x is None or (isinstance(x, float) and not np.isfinite(x)) \
                else f"{x:.3f}"
        err = "—" if r["error"] is None else f"{100 * r['error']:+.1f} %"
        lines.append(f"| {r['aircraft']} | {r['altitude_ft']:,.0f} | "
                     f"{'—' if r['mach'] is None else r['mach']} | {r['quantity']} | "
                     f"{f(r['jsbsim'])} | {f(r['point_mass'])} | {err} |")
    return "\n".join(lines) + "\n"
