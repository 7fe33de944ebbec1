"""The aircraft model's curves in the formats of the thesis's Figs. 12-19 and 21 (the F-99A
model data, whose figures the thesis's text lost), drawn from an aircraft file.

One PNG (with its CSV) per figure, in the thesis's units. Fig. 20 (pitch-capture time) has
no counterpart: the simulator's pitch response follows from the g-onset limit, not from a
capture-time table.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from agility_sim.aircraft import AERO_FIELDS, Aircraft
from agility_sim.units import FT_M, LBF_N

from agility_metrics.envelope.charts import figure, save

DEG = np.pi / 180.0
#: the Machs of the per-Mach model curves (the thesis's three trajectory Machs)
MODEL_MACHS = (0.2728, 0.4, 0.8)
#: the altitude of the C_L-alpha curves of a file whose C_Lmax depends on altitude [ft]
CL_ALPHA_ALT_FT = 10000.0


def _aero(ac: Aircraft, mach) -> dict[str, np.ndarray]:
    coef, _ = ac.aero_coefficients(np.asarray(mach, dtype=float))
    return dict(zip(AERO_FIELDS, coef, strict=True))


def _line(ac, out, stem, x, ys, xlabel, ylabel, title, cols) -> Path:
    fig, (ax,) = figure(width=6.5, height=4.5)
    for label, y in ys:
        ax.plot(x, y, label=label)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(f"{title}, {ac.name}", fontsize=9)
    ax.grid(alpha=0.3)
    if len(ys) > 1:
        ax.legend(fontsize=8)
    rows = [(float(xi), *(float(y[i]) for _, y in ys)) for i, xi in enumerate(x)]
    return save(fig, out, stem, cols, rows)


def model_charts(ac: Aircraft, out: Path) -> list[Path]:
    """Figs. 12-19 and 21 of the aircraft ``ac`` into ``out``; returns the PNG paths."""
    paths = []
    machs = np.linspace(0.0, min(ac.mach_max, 2.0), 201)
    a = _aero(ac, machs)
    # Fig. 12: C_L against alpha, linear to C_Lmax, at the trajectory Machs
    alpha = np.linspace(0.0, ac.alpha_max_rad, 61)
    curves = []
    by_alt = ac.cl_max_altitude is not None
    for m in MODEL_MACHS:
        c = _aero(ac, m)
        top = float(ac.cl_max(CL_ALPHA_ALT_FT * FT_M, m)[0])
        curves.append((f"M {m:g}", np.minimum(float(c["lift_curve_slope"]) * alpha, top)))
    at = f" (C_Lmax at {CL_ALPHA_ALT_FT:,.0f} ft)" if by_alt else ""
    paths.append(_line(ac, out, "model_cl_alpha", alpha / DEG, curves, "alpha [deg]",
                       "C_L [-]", f"Trimmed C_L vs alpha{at} (Fig. 12 format)",
                       ("alpha_deg", *(f"cl_m{m:g}" for m in MODEL_MACHS))))
    # Fig. 13: drag due to lift, K C^2 (C on the file's induced-drag basis)
    cl = np.linspace(0.0, 1.8, 61)
    curves = [(f"M {m:g}", float(_aero(ac, m)["induced_drag_factor"]) * cl**2)
              for m in MODEL_MACHS]
    basis = "C_N" if ac.drag_on_normal_force else "C_L"
    paths.append(_line(ac, out, "model_drag_due_to_lift", cl, curves, f"{basis} [-]",
                       "drag due to lift C_D - C_D0 [-]",
                       f"Trimmed drag due to lift, K {basis}^2 (Fig. 13 format)",
                       ("c", *(f"cdi_m{m:g}" for m in MODEL_MACHS))))
    for stem, key, label, fig_no in (("model_cd0_mach", "cd0", "C_D0 [-]", 14),
                                     ("model_speedbrake_cd_mach", "speedbrake_cd",
                                      "speed-brake C_D [-]", 15)):
        paths.append(_line(ac, out, stem, machs, [(label, a[key])], "Mach", label,
                           f"{label.split(' [')[0]} vs Mach (Fig. {fig_no} format)",
                           ("mach", key)))
    # Fig. 16: C_Lmax against Mach (one curve per altitude of the file's table, if any)
    if by_alt:
        alts_ft = ac.cl_max_altitude.x / FT_M
        ys = [(f"{h:,.0f} ft", ac.cl_max(h * FT_M, machs)[0]) for h in alts_ft]
        cols = ("mach", *(f"cl_max_{h:.0f}ft" for h in alts_ft))
    else:
        ys, cols = [("C_Lmax [-]", a["cl_max"])], ("mach", "cl_max")
    paths.append(_line(ac, out, "model_cl_max_mach", machs, ys, "Mach", "C_Lmax [-]",
                       "C_Lmax vs Mach (Fig. 16 format)", cols))
    # Figs. 17-18: thrust against altitude at the trajectory Machs
    alt_ft = np.linspace(0.0, 50000.0, 101)
    th = {m: ac.thrust_n.fields(alt_ft * FT_M, np.full_like(alt_ft, m))[0] for m in MODEL_MACHS}
    paths.append(_line(ac, out, "model_thrust_altitude", alt_ft,
                       [(f"{lvl} M {m:g}", th[m][k] / LBF_N) for m in MODEL_MACHS
                        for k, lvl in ((2, "max A/B"), (1, "MIL"))],
                       "altitude [ft]", "thrust [lbf]", "Available thrust vs altitude "
                       "(Fig. 17 format)",
                       ("altitude_ft", *(f"{lvl}_m{m:g}_lbf" for m in MODEL_MACHS
                                         for lvl in ("max", "mil")))))
    paths.append(_line(ac, out, "model_idle_thrust_altitude", alt_ft,
                       [(f"idle M {m:g}", th[m][0] / LBF_N) for m in MODEL_MACHS],
                       "altitude [ft]", "thrust [lbf]",
                       "Flight idle thrust vs altitude (Fig. 18 format)",
                       ("altitude_ft", *(f"idle_m{m:g}_lbf" for m in MODEL_MACHS))))
    # Fig. 19: time to capture a 90-deg bank change against load factor
    tab = ac.roll_capture_time_90_s
    nz = np.linspace(float(tab.x[0]), float(tab.x[-1]), 91)
    paths.append(_line(ac, out, "model_roll_capture", nz, [("t_c90", np.interp(nz, tab.x,
                                                                            tab.y))],
                       "N_z [g]", "time to capture 90 deg bank [s]",
                       "Time to capture a 90-deg bank angle change (Fig. 19 format)",
                       ("load_factor", "capture_time_s")))
    # Fig. 21: time to change P_s states (and the spool and speed-brake times of Eq. 3)
    ones = np.ones_like(machs)
    paths.append(_line(ac, out, "model_ps_transition", machs,
                       [("P_s-state change at a point", ac.ps_transition_time_s * ones),
                        ("engine spool (idle <-> max A/B)", ac.spool_time_s * ones),
                        ("speed brake travel", ac.speedbrake_time_s * ones)],
                       "Mach", "time [s]", "Time to change P_s states (Fig. 21 format)",
                       ("mach", "ps_transition_s", "spool_s", "speedbrake_s")))
    return paths
