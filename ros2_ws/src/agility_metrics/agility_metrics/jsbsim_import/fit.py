"""Turn a JSBSim survey and flown limits into an aircraft file (a YAML mapping).

Per Mach: C_L_alpha is the least-squares slope through the origin of the solved C_L
against alpha, over the pull-ups at or below their column's lift limit; the drag is
tabulated against |C_L| and altitude (``drag_polar`` with one layer per altitude of the
survey: each altitude's pull-ups, elevator included, piecewise linear on a C_L grid,
continued above its largest C_L by the higher altitudes' pull-ups shifted to meet it),
with the least-squares parabola C_D0 + K C_L^2 of the 10,000- to 20,000-ft pull-ups kept
beside it. A curve starting near C_L = 0 is continued to 0 along its first segment; above
the data the parabola of the upper half, capped at the file's bound 5. C_Lmax is a table
against altitude and Mach: the lift coefficient at each column's lift limit. A Mach with
fewer than three pull-ups is left out (the file ends there).
"""

from __future__ import annotations

import collections
import math

import numpy as np

from agility_metrics.jsbsim_import.fdm import ImportFailure
from agility_metrics.jsbsim_import.survey import Survey

LB_PER_N = 1 / 4.4482216152605
#: Step of the lift-coefficient axis of the tabulated polar; the axis runs from 0 to
#: CL_MARGIN past the largest solved C_L.
CL_STEP, CL_MARGIN = 0.025, 0.3
MIN_POINTS = 3
#: The parabola C_D0 + K C_L^2 kept beside the table is fitted to the pull-ups between
#: these altitudes [ft] (where the aircraft is flown most).
POLAR_ALT_FT = (10000.0, 20000.0)


def _r(x, nd=5):
    """Rounded plain floats (nested lists kept) for the YAML file."""
    if isinstance(x, (list, tuple, np.ndarray)):
        return [_r(v, nd) for v in x]
    return round(float(x), nd)


def _curve(ps) -> tuple[np.ndarray, np.ndarray]:
    """(C_L, C_D) of pull-ups, sorted by C_L, repeated C_L (to 4 decimals) averaged; a
    curve starting within one table step of C_L = 0 is continued to 0 along its first
    segment (so the table's first cell follows the data, not a parabola)."""
    cl = np.round([p.cl for p in ps], 4)
    cd = np.array([p.cd for p in ps])
    u, inv = np.unique(cl, return_inverse=True)
    y = np.bincount(inv, cd) / np.bincount(inv)
    if u.size >= 2 and 0.0 < u[0] < CL_STEP:
        y0 = y[0] - (y[1] - y[0]) / (u[1] - u[0]) * u[0]
        u, y = np.r_[0.0, u], np.r_[y0, y]
    return u, y


def _on_grid(x: np.ndarray, y: np.ndarray, grid: np.ndarray) -> np.ndarray:
    """y(x) piecewise linear on ``grid``, NaN outside [x[0], x[-1]]."""
    out = np.interp(grid, x, y)
    out[(grid < x[0]) | (grid > x[-1])] = np.nan
    return out


def _layer(curves: list[tuple[float, np.ndarray, np.ndarray]], i: int, grid: np.ndarray,
           k_low: float, k_up: float) -> np.ndarray:
    """The drag coefficient of altitude ``i`` of ``curves`` [(altitude, C_L, C_D) ascending
    in altitude] on the C_L ``grid``: its own curve, continued above its largest C_L by the
    higher altitudes' curves in turn (each shifted to meet it), then by the parabola of
    curvature ``k_up``; below its smallest C_L the parabola of ``k_low``."""
    _, x, y = curves[i]
    col = _on_grid(x, y, grid)
    for _, xj, yj in curves[i + 1:]:
        defined = np.flatnonzero(np.isfinite(col))
        g_top = grid[defined[-1]]
        if xj[0] <= g_top < xj[-1]:
            v = _on_grid(xj, yj, grid) + col[defined[-1]] - np.interp(g_top, xj, yj)
            above = (grid > g_top) & np.isfinite(v)
            col[above] = v[above]
    defined = np.flatnonzero(np.isfinite(col))
    first, last = defined[0], defined[-1]
    col[:first] = col[first] - k_low * (grid[first] ** 2 - grid[:first] ** 2)
    col[last + 1:] = col[last] + k_up * (grid[last + 1:] ** 2 - grid[last] ** 2)
    return np.clip(col, 1e-4, 5.0)


def fit_aero(survey: Survey) -> dict:
    """Per-Mach aerodynamic tables, the drag polar and C_Lmax against altitude and Mach,
    and the residuals."""
    by = collections.defaultdict(list)
    for p in survey.points:
        by[p.mach].append(p)
    limit = {(d["mach"], d["altitude_ft"]): d for d in survey.limits}
    alts = sorted({d["altitude_ft"] for d in survey.limits})
    top = max(p.cl for p in survey.points) + CL_MARGIN
    cl_axis = np.round(CL_STEP * np.arange(int(math.ceil(top / CL_STEP)) + 1), 3)
    machs, cla, cd0, k, polar, resid, polar_filled = [], [], [], [], [], {}, []
    for m in sorted(by):
        ps = by[m]
        if len(ps) < MIN_POINTS:
            continue
        flyable = [p for p in ps if p.cl <= limit.get((m, p.altitude_ft), {}).get(
            "cl_max", math.inf) + 1e-9]
        a_all = np.radians([p.alpha_deg for p in flyable])
        cl_all = np.array([p.cl for p in flyable])
        by_alt = collections.defaultdict(list)
        for p in ps:
            by_alt[p.altitude_ft].append(p)
        curves = [(h, *_curve(v)) for h, v in sorted(by_alt.items()) if len(v) >= 2]
        # the parabola C_D0 + K C_L^2 of the altitudes flown most (or all, if none there)
        main = [c for c in curves if POLAR_ALT_FT[0] <= c[0] <= POLAR_ALT_FT[1]] or curves
        cl = np.concatenate([x for _, x, _ in main])
        cd = np.concatenate([y for _, _, y in main])
        order = np.argsort(cl)
        cl, cd = cl[order], cd[order]
        A = np.c_[np.ones_like(cl), cl**2]
        (c0, kk), *_ = np.linalg.lstsq(A, cd, rcond=None)
        kk = max(kk, 1e-4)
        c0 = max(c0, 1e-4)
        upper = cl >= 0.5 * cl[-1]
        ku = np.polyfit(cl[upper] ** 2, cd[upper], 1)[0] if upper.sum() >= 2 else kk
        ku = max(ku, kk)
        layers = {}
        for i, (h, x, y) in enumerate(curves):
            k_low = kk
            if x.size >= 2 and x[1] > x[0]:
                k_low = min(max((y[1] - y[0]) / (x[1] ** 2 - x[0] ** 2), 0.0), kk)
            layers[h] = _layer(curves, i, cl_axis, k_low, ku)
        cols = []
        for h in alts:
            if h not in layers:
                src = min(layers, key=lambda a, h=h: abs(a - h))
                polar_filled.append({"mach": m, "altitude_ft": h, "from_altitude_ft": src})
                cols.append(layers[src])
            else:
                cols.append(layers[h])
        machs.append(m)
        cla.append(float(max((cl_all @ a_all) / (a_all @ a_all), 1e-2)))
        cd0.append(float(c0))
        k.append(float(kk))
        polar.append(cols)
        par = c0 + kk * cl**2
        errs = [np.interp(p.cl, cl_axis, layers[p.altitude_ft]) / p.cd - 1 for p in ps
                if p.altitude_ft in layers]
        resid[m] = {"points": len(ps), "cl_range": [_r(cl[0], 4), _r(cl[-1], 4)],
                    "parabola_max_rel_error": _r(np.max(np.abs(par / cd - 1)), 4),
                    "table_max_rel_error": _r(np.max(np.abs(errs)), 4)}
    clmax = np.full((len(alts), len(machs)), np.nan)
    filled = []
    for j, m in enumerate(machs):
        for i, h in enumerate(alts):
            if (m, h) in limit:
                clmax[i, j] = limit[(m, h)]["cl_max"]
        have = np.flatnonzero(np.isfinite(clmax[:, j]))
        if not have.size:
            raise ImportFailure(f"JSBSim model {survey.model!r}: no lift limit at Mach {m:g}")
        for i in np.flatnonzero(~np.isfinite(clmax[:, j])):
            src = have[np.argmin(np.abs(np.array(alts)[have] - alts[i]))]
            clmax[i, j] = clmax[src, j]
            filled.append({"mach": m, "altitude_ft": alts[i], "from_altitude_ft": alts[src]})
    # polar: (Mach, altitude, C_L) -> (altitude, C_L, Mach)
    return {"mach": machs, "lift_curve_slope": cla, "cd0": cd0, "induced_drag_factor": k,
            "polar": np.transpose(np.array(polar), (1, 2, 0)), "residuals": resid,
            "cl_axis": cl_axis, "altitude_ft": alts, "cl_max": clmax,
            "cl_max_filled": filled, "polar_filled": polar_filled}


def _limit_tables(survey: Survey, aero: dict) -> dict:
    """How each C_Lmax of the file was found, as tables against altitude and Mach: the angle
    of attack at the limit and a code for its source (the legend says which)."""
    codes = {}
    by = {(d["mach"], d["altitude_ft"]): d for d in survey.limits}
    alpha, source = [], []
    for h in aero["altitude_ft"]:
        arow, srow = [], []
        for m in aero["mach"]:
            d = by.get((m, h))
            if d is None:
                arow.append(None)
                srow.append("-")
                continue
            arow.append(_r(d["alpha_deg"], 2))
            code = codes.setdefault(d["source"], "ABCDEFGH"[len(codes)])
            srow.append(code)
        alpha.append(arow)
        source.append("".join(srow))
    return {"altitude_ft": _r(aero["altitude_ft"], 1), "mach": _r(aero["mach"], 3),
            "alpha_deg": alpha, "source": source,
            "legend": {v: k for k, v in codes.items()} | {"-": "no limit: filled"}}


def aircraft_mapping(survey: Survey, limits: dict, meta: dict) -> dict:
    """The aircraft file as a mapping (units as written), provenance under ``jsbsim``."""
    aero = fit_aero(survey)
    if len(aero["mach"]) < 2:
        raise ImportFailure(f"JSBSim model {survey.model!r}: fewer than two Mach numbers "
                            "solved; nothing to fit")
    p0 = survey.points[0]
    weight_lbf = p0.weight_lbf
    mach_aero = aero["mach"]
    thrust = {k: np.maximum(v, 0.0) for k, v in survey.thrust_lbf.items()}
    negative_idle = int(np.sum(survey.thrust_lbf["idle"] < 0))
    thrust["mil"] = np.maximum(thrust["mil"], thrust["idle"])
    thrust["max"] = np.maximum(thrust["max"], thrust["mil"])
    ff = survey.fuel_flow_pph
    tsfc_mil = float(np.median(ff["mil"] / np.maximum(survey.thrust_lbf["mil"], 1.0)))
    tsfc_max = float(np.median(ff["max"] / np.maximum(survey.thrust_lbf["max"], 1.0)))
    n_roll_axis = [limits["load_factor_min"], 1.0, limits["load_factor_max"]]
    roll = limits["roll_rate_deg_s"]  # mach -> deg/s at 1 g
    roll_m = sorted(roll)
    mach_max = float(mach_aero[-1])
    return {
        "name": meta["name"],
        "description": meta["description"],
        "configuration": {
            "wing_area": {"value": _r(p0.wing_area_ft2, 3), "units": "ft2"},
            "weight": {"value": _r(weight_lbf, 1), "units": "lbf"},
            "engines": int(meta["engines"]),
            "load_factor_max": _r(limits["load_factor_max"], 3),
            "load_factor_min": _r(limits["load_factor_min"], 3),
            "mach_max": _r(mach_max, 3),
            "alpha_max": {"value": _r(limits["alpha_max_deg"], 2), "units": "deg"},
        },
        "aerodynamics": {
            "mach": _r(mach_aero, 3),
            "lift_curve_slope": {"units": "per_rad", "values": _r(aero["lift_curve_slope"], 4)},
            "cl_max": {"units": "-",
                       "altitude": {"units": "ft", "values": _r(aero["altitude_ft"], 1)},
                       "values": _r(aero["cl_max"], 4)},
            "cd0": {"units": "-", "values": _r(aero["cd0"], 5)},
            "induced_drag_factor": {"units": "-", "values": _r(aero["induced_drag_factor"], 5)},
            "speedbrake_cd": {"units": "-",
                              "values": _r([limits["speedbrake_cd"]] * len(mach_aero), 4)},
            "drag_polar": {"units": "-", "lift_coefficient": _r(aero["cl_axis"], 3),
                           "mach": _r(mach_aero, 3),
                           "altitude": {"units": "ft", "values": _r(aero["altitude_ft"], 1)},
                           "values": _r(aero["polar"], 5)},
        },
        "propulsion": {
            "altitude": {"units": "ft", "values": _r(survey.thrust_alt_ft, 1)},
            "mach": _r(survey.thrust_mach, 3),
            "thrust_max": {"units": "lbf", "values": _r(thrust["max"], 1)},
            "thrust_mil": {"units": "lbf", "values": _r(thrust["mil"], 1)},
            "thrust_idle": {"units": "lbf", "values": _r(thrust["idle"], 1)},
            "tsfc_max": {"value": _r(tsfc_max, 4), "units": "per_h"},
            "tsfc_mil": {"value": _r(tsfc_mil, 4), "units": "per_h"},
        },
        "controls": {
            "roll_rate_max": {"units": "deg_s", "load_factor": _r(n_roll_axis, 3),
                              "mach": _r(roll_m, 3),
                              "values": [[_r(roll[m], 2) for m in roll_m]] * 3},
            "roll_capture_time_90": {"units": "s", "load_factor": _r(n_roll_axis[1:], 3),
                                     "values": [_r(limits["roll_capture_time_90_s"], 3)] * 2},
            "g_onset_max": {"value": _r(limits["g_onset_g_s"], 3), "units": "g_s"},
            "spool_time": {"value": _r(limits["spool_time_s"], 3), "units": "s"},
            "speedbrake_time": {"value": _r(limits["speedbrake_time_s"], 3), "units": "s"},
        },
        "jsbsim": {
            "version": meta["version"],
            "model": survey.model,
            "model_path": meta["model_path"],
            "tool": meta["tool"],
            "import_seconds": _r(meta["seconds"], 1),
            "fcs_pitch_law_bypassed_for_pullups": bool(meta["fbw_override"]),
            "pullup": meta["pullup"],
            "grid": {
                "trim_mach": _r(sorted({p["mach"] for p in survey.failed}
                                       | {p.mach for p in survey.points}), 3),
                "trim_altitude_ft": _r(sorted({p["altitude_ft"] for p in survey.failed}
                                              | {p.altitude_ft for p in survey.points}), 1),
                "trim_lift_factors": meta["lift_factors"],
                "trims_tried": survey.trims_tried,
                "trims_accepted": len(survey.points),
                "fcs_alpha_flights": survey.flights_flown,
                "thrust_points": len(survey.thrust_alt_ft) * len(survey.thrust_mach) * 3,
            },
            "mach_grid_end": {
                "mach": _r(survey.top_mach, 3),
                "level_flight_there": bool(survey.level_at_top),
                "note": ("the grid ends at the first Mach past 1 where no altitude of the "
                         "grid holds level flight at maximum power" if not survey.level_at_top
                         else "level flight still held at the grid's last Mach: the file's "
                              "mach_max is the grid's end, not the aircraft's")},
            "mil_throttle_cmd": survey.mil_throttle,
            "max_throttle_cmd": _r(survey.max_throttle, 4),
            "max_power": meta["max_power"],
            "idle_thrust_negative_points_set_to_zero": negative_idle,
            "trim_residual_max": {
                "normal_load_factor": _r(max(abs(p.normal_load_factor - p.target_nlf)
                                             for p in survey.points), 8),
                "qdot_rad_s2": _r(max(abs(p.qdot_rps2) for p in survey.points), 8)},
            "lift_limits": _limit_tables(survey, aero),
            "cl_max_filled": aero["cl_max_filled"],
            "drag_polar_filled": aero["polar_filled"],
            "fit_residuals": {str(m): v for m, v in aero["residuals"].items()},
            "limits": limits["provenance"],
            "not_trimmed": [{"mach": f["mach"], "altitude_ft": f["altitude_ft"],
                             "lift_factor": f["lift_factor"], "reason": f["reason"]}
                            for f in survey.failed],
        },
    }
