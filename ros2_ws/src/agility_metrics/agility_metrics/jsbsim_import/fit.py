"""Turn a JSBSim survey and flown limits into an aircraft file (a YAML mapping).

Per Mach: C_L_alpha is the least-squares slope through the origin of the trimmed C_L
against alpha; C_Lmax the largest trimmed C_L at any altitude (at or below the FCS alpha
limit); the drag is tabulated against |C_L| (``drag_polar``: piecewise linear through the
trimmed points, elevator included, on a C_L grid) with the least-squares parabola
C_D0 + K C_L^2 kept beside it. Below the smallest trimmed C_L the table follows a
parabola through the lowest point (its K the smaller of the fit's and the two lowest
points'); above C_Lmax (never flown: the lift limit binds) the parabola of the upper half,
capped at the file's bound 5. A Mach with fewer than three trims is left out (the file
ends there).
"""

from __future__ import annotations

import collections
import math

import numpy as np

from agility_metrics.jsbsim_import.survey import Survey

LB_PER_N = 1 / 4.4482216152605
#: Step of the lift-coefficient axis of the tabulated polar; the axis runs from 0 to
#: CL_MARGIN past the largest C_Lmax.
CL_STEP, CL_MARGIN = 0.05, 0.3
MIN_POINTS = 3
#: The drag polar is taken from the trims at or below this altitude (where the aircraft is
#: flown most): JSBSim's drag at a lift coefficient depends on the pitch rate, which at
#: a C_L grows with the air density; higher trims only continue it past their largest C_L.
POLAR_MAX_ALT_FT = 20000.0


def _r(x, nd=5):
    """Rounded plain floats (nested lists kept) for the YAML file."""
    if isinstance(x, (list, tuple, np.ndarray)):
        return [_r(v, nd) for v in x]
    return round(float(x), nd)


def _polar_points(ps) -> tuple[np.ndarray, np.ndarray]:
    """(C_L, C_D) of one Mach, sorted: the trims at or below POLAR_MAX_ALT_FT, continued
    above their largest C_L by the higher trims, shifted to meet them there."""
    low = sorted((p.cl, p.cd) for p in ps if p.altitude_ft <= POLAR_MAX_ALT_FT)
    high = sorted((p.cl, p.cd) for p in ps if p.altitude_ft > POLAR_MAX_ALT_FT)
    if len(low) < 2:
        pts = sorted(low + high)
    else:
        top = low[-1][0]
        hx = np.array([c for c, _ in high])
        hy = np.array([d for _, d in high])
        above = hx > top
        if above.any() and (~above).any() and hx.size >= 2:
            shift = low[-1][1] - np.interp(top, hx, hy)
            pts = low + [(c, d + shift) for c, d in zip(hx[above], hy[above], strict=True)]
        else:
            pts = low + [(c, d) for c, d in zip(hx[above], hy[above], strict=True)]
    arr = np.array(pts)
    return arr[:, 0], arr[:, 1]


def fit_aero(survey: Survey) -> dict:
    """Per-Mach aerodynamic tables and the fit's residuals."""
    by = collections.defaultdict(list)
    for p in survey.points:
        by[p.mach].append(p)
    top = max(p.cl for p in survey.points) + CL_MARGIN
    cl_axis = np.round(CL_STEP * np.arange(int(math.ceil(top / CL_STEP)) + 1), 3)
    machs, cla, clmax, cd0, k, polar, resid = [], [], [], [], [], [], {}
    for m in sorted(by):
        ps = by[m]
        if len(ps) < MIN_POINTS:
            continue
        a_all = np.radians([p.alpha_deg for p in ps])
        cl_all = np.array([p.cl for p in ps])
        cl, cd = _polar_points(ps)
        top_cl = float(cl_all.max())
        A = np.c_[np.ones_like(cl), cl**2]
        (c0, kk), *_ = np.linalg.lstsq(A, cd, rcond=None)
        kk = max(kk, 1e-4)
        c0 = max(c0, 1e-4)
        upper = cl >= 0.5 * cl[-1]
        if upper.sum() >= 2:
            ku = np.polyfit(cl[upper] ** 2, cd[upper], 1)[0]
        else:
            ku = kk
        ku = max(ku, kk)
        grid = cl_axis
        # the data on the grid: piecewise linear through the altitude-averaged points
        ucl, inv = np.unique(np.round(cl, 3), return_inverse=True)
        ucd = np.bincount(inv, cd) / np.bincount(inv)
        col = np.interp(grid, ucl, ucd)
        below, above = grid < ucl[0], grid > ucl[-1]
        k_low = kk
        if ucl.size >= 2:
            k_low = min(max((ucd[1] - ucd[0]) / (ucl[1] ** 2 - ucl[0] ** 2), 0.0), kk)
        col[below] = ucd[0] - k_low * (ucl[0] ** 2 - grid[below] ** 2)
        col[above] = ucd[-1] + ku * (grid[above] ** 2 - ucl[-1] ** 2)
        col = np.clip(col, 1e-4, 5.0)
        machs.append(m)
        cla.append(float(max((cl_all @ a_all) / (a_all @ a_all), 1e-2)))
        clmax.append(top_cl)
        cd0.append(float(c0))
        k.append(float(kk))
        polar.append(col)
        par = c0 + kk * cl**2
        tab = np.interp(cl, grid, col)
        resid[m] = {"points": len(ps), "cl_range": [_r(cl[0], 4), _r(cl[-1], 4)],
                    "parabola_max_rel_error": _r(np.max(np.abs(par / cd - 1)), 4),
                    "table_max_rel_error": _r(np.max(np.abs(tab / cd - 1)), 4)}
    return {"mach": machs, "lift_curve_slope": cla, "cl_max": clmax, "cd0": cd0,
            "induced_drag_factor": k, "polar": np.array(polar).T, "residuals": resid,
            "cl_axis": cl_axis}


def aircraft_mapping(survey: Survey, limits: dict, meta: dict) -> dict:
    """The aircraft file as a mapping (units as written), provenance under ``jsbsim``."""
    aero = fit_aero(survey)
    if len(aero["mach"]) < 2:
        from agility_metrics.jsbsim_import.fdm import ImportFailure
        raise ImportFailure(f"JSBSim model {survey.model!r}: fewer than two Mach numbers "
                            "trimmed; nothing to fit")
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
            "cl_max": {"units": "-", "values": _r(aero["cl_max"], 4)},
            "cd0": {"units": "-", "values": _r(aero["cd0"], 5)},
            "induced_drag_factor": {"units": "-", "values": _r(aero["induced_drag_factor"], 5)},
            "speedbrake_cd": {"units": "-",
                              "values": _r([limits["speedbrake_cd"]] * len(mach_aero), 4)},
            "drag_polar": {"units": "-", "lift_coefficient": _r(aero["cl_axis"], 3),
                           "mach": _r(mach_aero, 3), "values": _r(aero["polar"], 5)},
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
            "fcs_pitch_law_bypassed_for_trims": bool(meta["fbw_override"]),
            "grid": {
                "trim_mach": _r(sorted({p["mach"] for p in survey.failed}
                                       | {p.mach for p in survey.points}), 3),
                "trim_altitude_ft": _r(sorted({p["altitude_ft"] for p in survey.failed}
                                              | {p.altitude_ft for p in survey.points}), 1),
                "trim_lift_factors": meta["lift_factors"],
                "trims_tried": survey.trims_tried,
                "trims_accepted": len(survey.points),
                "thrust_points": len(survey.thrust_alt_ft) * len(survey.thrust_mach) * 3,
            },
            "mil_throttle_cmd": survey.mil_throttle,
            "max_throttle_cmd": 1.0,
            "idle_thrust_negative_points_set_to_zero": negative_idle,
            "trim_residual_max": {
                "udot_ft_s2": _r(max(abs(p.udot_fps2) for p in survey.points), 6),
                "qdot_rad_s2": _r(max(abs(p.qdot_rps2) for p in survey.points), 8)},
            "fit_residuals": {str(m): v for m, v in aero["residuals"].items()},
            "limits": limits["provenance"],
            "not_trimmed": [{"mach": f["mach"], "altitude_ft": f["altitude_ft"],
                             "lift_factor": f["lift_factor"], "reason": f["reason"]}
                            for f in survey.failed],
        },
    }
