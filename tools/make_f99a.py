"""Reconstruct the F-99A aircraft file from the thesis's tables (writes f99a.yaml).

The thesis (Fox 1991) gives the F-99A's configuration (Table 1) but its model curves
(Figs. 12-21) are missing. This script pins the curves to the thesis's own numbers:

* n_max = 10 g and C_Lmax = 1.6 from the corner (M 0.6395, 26.65 deg/s, Table 13) and the
  turn rates of Tables 20-22 (docs/f99a.md);
* max-A/B thrust and the induced-drag factor K at M 0.2728, 0.4 and 0.8 (10,000 ft) by
  solving, with the simulator's own force model, McAtee's 1-g acceleration and max-g bleed
  rate of Tables 20-22 (two equations, two unknowns per Mach, C_D0 fixed);
* idle thrust and the speed-brake drag coefficient at the same three Machs from the
  Eidetics axial agility of Tables 10-12: with both P_s states at the same (h, M, N_z = 1),
  AA = V [(T_max - T_idle) cos(alpha) + q S C_D,SB] / (W dt). The T/W sweep (W fixed,
  thrust scaled) separates the thrust part (its slope) from the speed-brake part, and
  dt = 2.0 s is the P_s-state change time (the thesis's Fig. 21): Table 32's
  Delta P_s = 586.4 ft/s is 2.00 x Table 11's AA of 293.29 ft/s^2 (docs/metrics.md §3.2);
* everything else (altitude lapse, transonic/supersonic shape, MIL, fuel flow) is a
  typical-fighter assumption, marked [R] in the note.

Run: ``tools/env.sh python tools/make_f99a.py`` (prints the fit, writes the YAML).
"""

from __future__ import annotations

import pathlib
import sys

import numpy as np
from scipy.optimize import least_squares

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "ros2_ws/src/agility_sim"))
sys.path.insert(0, str(ROOT / "ros2_ws/src/agility_metrics"))

from agility_metrics.point import level_forces, load_factor_available  # noqa: E402
from agility_metrics.point_metrics import axial_agility_point  # noqa: E402
from agility_sim.aircraft import parse_aircraft  # noqa: E402
from agility_sim.atmosphere import atmosphere  # noqa: E402
from agility_sim.units import FT_M, KT_MPS, LBF_N  # noqa: E402

OUT = ROOT / "ros2_ws/src/agility_sim/agility_sim/aircraft/f99a.yaml"
H_CAL_FT = 10000.0
# (Mach, 1-g acceleration [KCAS/s], max-g bleed [KCAS/s]) from Tables 20-22.
TARGETS = [(0.2728, 19.59, 14.09), (0.4, 20.91, 1.186), (0.8, 21.69, -19.87)]
T_SL_LBF = 33200.0
# (Mach, AA at T/W -10 %, 0, +10 % with W fixed [ft/s^2]) from Tables 10-12.
AA_TARGETS = [(0.2728, 173.126, 190.716, 208.167), (0.4, 266.550, 293.292, 319.877),
              (0.8, 557.639, 605.419, 653.147)]
PS_TRANSITION_S = 2.0  # [D] Fig. 21 time to change P_s states: 586.4 / 293.29 (Tables 32, 11)

AERO_MACH = [0.0, 0.2728, 0.4, 0.6, 0.8, 0.9, 1.0, 1.1, 1.2, 1.6, 2.0, 2.5]
ALPHA_MAX_DEG = 30.0  # [R] typical fighter; C_Lmax is reached there at low speed
CLMAX_LOW = 1.6
#: lift-curve slope [1/rad]: C_Lmax at alpha_max at low speed (so T sin(alpha) at C_Lmax is
#: the ~0.7 g the thesis's trajectory turns need, docs/f99a.md); flat in Mach up to
#: M 1.1, as the thesis's one linear C_L-alpha relation (Fig. 12), falling supersonic [R]
CLA_SHAPE = [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.9, 0.75, 0.65, 0.575]
CLA = [round(CLMAX_LOW / np.radians(ALPHA_MAX_DEG) * f, 4) for f in CLA_SHAPE]
CLMAX = [1.6, 1.6, 1.6, 1.6, 1.6, 1.45, 1.3, 1.2, 1.1, 1.0, 0.95, 0.9]
CD0 = [0.020, 0.020, 0.020, 0.020, 0.020, 0.022, 0.038, 0.045, 0.045, 0.042, 0.040, 0.038]
SB_CD = [0.060, 0.060, 0.060, 0.060, 0.060, 0.060, 0.055, 0.050, 0.045, 0.040, 0.035, 0.030]
PROP_ALT_FT = [0.0, 5000.0, 10000.0, 15000.0, 20000.0, 30000.0, 36089.0, 45000.0, 60000.0]
PROP_MACH = [0.0, 0.2728, 0.4, 0.6, 0.8, 1.0, 1.2, 1.6, 2.0, 2.5]
RAM = [1.00, 1.00, 1.02, 1.08, 1.16, 1.28, 1.40, 1.60, 1.75, 1.80]  # [R] max-A/B ram shape
MIL_FRACTION = 0.62  # [R] MIL / max A/B
IDLE_FRACTION = 0.04  # [R] idle / max A/B


def sigma(h_ft: float) -> float:
    return float(atmosphere(h_ft * FT_M).density_kgpm3 / 1.225)


INDUCED_DRAG_BASIS = "normal_force"  # see docs/f99a.md and agility_sim.aerodynamics


def build(k_cal: list[float], ram_cal: list[float], idle_cal: list[float] | None = None,
          sb_cal: list[float] | None = None) -> dict:
    """The aircraft mapping for given K and max-A/B ram factors at the calibration Machs,
    and (optionally) idle thrust at 10,000 ft [lbf] and speed-brake C_D there."""
    k_of = dict(zip([0.2728, 0.4, 0.8], k_cal, strict=True))
    k = [k_of[0.2728], k_of[0.2728], k_of[0.4], 0.5 * (k_of[0.4] + k_of[0.8]), k_of[0.8],
         1.1 * k_of[0.8], 1.3 * k_of[0.8], 1.5 * k_of[0.8], 1.6 * k_of[0.8], 1.9 * k_of[0.8],
         2.2 * k_of[0.8], 2.5 * k_of[0.8]]
    ram = list(RAM)
    for m, r in zip([0.2728, 0.4, 0.8], ram_cal, strict=True):
        ram[PROP_MACH.index(m)] = r
    ram[PROP_MACH.index(0.6)] = 0.5 * (ram[2] + ram[4])
    lapse = [sigma(h) ** 0.75 for h in PROP_ALT_FT]
    tmax = [[T_SL_LBF * s * r for r in ram] for s in lapse]
    tmil = [[MIL_FRACTION * t for t in row] for row in tmax]
    if idle_cal is None:
        tidle = [[IDLE_FRACTION * T_SL_LBF * s for _ in ram] for s in lapse]
    else:  # idle at 10,000 ft against Mach, lapsed like max A/B; beyond M 0.8 ramped by RAM
        i0, i1, i2 = idle_cal
        idle_m = [i0, i0, i1, 0.5 * (i1 + i2), i2] + [i2 * r / ram[4] for r in ram[5:]]
        s10 = sigma(H_CAL_FT) ** 0.75
        tidle = [[x * s / s10 for x in idle_m] for s in lapse]
    sb = list(SB_CD)
    if sb_cal is not None:
        s0, s1, s2 = sb_cal
        sb = [s0, s0, s1, 0.5 * (s1 + s2), s2] + [s2 * c / SB_CD[4] for c in SB_CD[5:]]
    return {
        "name": "F-99A",
        "description": "Fox (1991) AFIT/GAE/ENY/91S-3 hypothetical fighter, reconstructed; "
                       "see docs/f99a.md for what pins each value.",
        "configuration": {
            "wing_area": {"value": 300.0, "units": "ft2"},
            "weight": {"value": 20000.0, "units": "lbf"},
            "engines": 1,
            "load_factor_max": 10.0,
            "load_factor_min": -3.0,
            "mach_max": 2.5,
            "alpha_max": {"value": ALPHA_MAX_DEG, "units": "deg"},
        },
        "aerodynamics": {
            "induced_drag_basis": INDUCED_DRAG_BASIS,
            "mach": AERO_MACH,
            "lift_curve_slope": {"units": "per_rad", "values": CLA},
            "cl_max": {"units": "-", "values": CLMAX},
            "cd0": {"units": "-", "values": CD0},
            "induced_drag_factor": {"units": "-", "values": [float(x) for x in k]},
            "speedbrake_cd": {"units": "-", "values": sb},
        },
        "propulsion": {
            "altitude": {"units": "ft", "values": PROP_ALT_FT},
            "mach": PROP_MACH,
            "thrust_max": {"units": "lbf", "values": tmax},
            "thrust_mil": {"units": "lbf", "values": tmil},
            "thrust_idle": {"units": "lbf", "values": tidle},
            "tsfc_max": {"value": 2.0, "units": "per_h"},
            "tsfc_mil": {"value": 0.85, "units": "per_h"},
        },
        "controls": {
            "roll_rate_max": {"units": "deg_s", "load_factor": [-3.0, 10.0],
                              "mach": [0.0, 2.5], "values": [[80.0, 80.0], [80.0, 80.0]]},
            "roll_capture_time_90": {"units": "s",
                                     "load_factor": [1.0, 1.82, 3.92, 8.68, 10.0],
                                     "values": [3.55, 3.84, 4.59, 6.35, 6.80]},
            "g_onset_max": {"value": 10.0, "units": "g_s"},
            "spool_time": {"value": 4.0, "units": "s"},
            "speedbrake_time": {"value": 1.0, "units": "s"},
            # Fig. 21, the point AA's P_s-state change time (the simulator's engine spools
            # at spool_time both ways; read by agility_metrics.point_metrics)
            "ps_transition_time": {"value": PS_TRANSITION_S, "units": "s"},
        },
    }


def _rounded(node):
    """Plain Python floats with 6 significant digits, for a readable file."""
    if isinstance(node, dict):
        return {key: _rounded(v) for key, v in node.items()}
    if isinstance(node, list):
        return [_rounded(v) for v in node]
    if isinstance(node, float):
        return float(f"{node:.6g}")
    return node


def cas_rates(ac, mach: float, n: float) -> float:
    """Level-flight dV_CAS/dt [KCAS/s] at max A/B and load factor n, 10,000 ft (the point
    model of agility_metrics.point, which the McAtee metrics use)."""
    lf = level_forces(ac, H_CAL_FT * FT_M, mach, n)
    return float(lf.cas_per_tas * lf.acceleration_mps2 / KT_MPS)


def max_load_factor(ac, mach: float) -> float:
    return float(load_factor_available(ac, H_CAL_FT * FT_M, mach)[0])


def axial_split(data: dict, i: int, mach: float, aa_lo: float, aa_0: float, aa_hi: float):
    """(idle thrust [lbf], speed-brake C_D) at 10,000 ft at calibration Mach ``i`` that give
    Tables 10-12's AA and its T/W slope (thrust scaled, idle included): both P_s states at
    N_z = 1 differ by the thrust and the speed brake, so the slope is the thrust part and
    the rest the speed brake. Solved on the point model itself."""
    aero, prop = data["aerodynamics"], data["propulsion"]
    idle_row = prop["thrust_idle"]["values"][PROP_ALT_FT.index(H_CAL_FT)]
    m_prop = PROP_MACH.index(mach)
    m_aero = AERO_MACH.index(mach)

    def aa(x, scale):
        idle, cd = x
        trial = {**data, "aerodynamics": {**aero, "speedbrake_cd": {
            "units": "-", "values": [cd if j == m_aero else c
                                     for j, c in enumerate(aero["speedbrake_cd"]["values"])]}}}
        rows = [[idle * r[m_prop] / idle_row[m_prop] if j == m_prop else t
                 for j, t in enumerate(r)] for r in prop["thrust_idle"]["values"]]
        trial["propulsion"] = {**prop, "thrust_idle": {"units": "lbf", "values": rows}}
        ac = parse_aircraft(trial, "<fit>")
        return float(axial_agility_point(ac, H_CAL_FT * FT_M, mach,
                                         thrust_scale=scale).value_mps2) / FT_M

    def resid(x):
        return [aa(x, 1.0) - aa_0, (aa(x, 1.1) - aa(x, 0.9)) - (aa_hi - aa_lo)]

    sol = least_squares(resid, [1500.0, 0.06], bounds=([0.0, 0.0], [2e4, 2.0]),
                        xtol=1e-12, ftol=1e-12)
    return float(sol.x[0]), float(sol.x[1])


def main() -> int:
    k = [0.16, 0.20, 0.24]
    ram = [1.0, 1.02, 1.16]
    for _ in range(3):  # Machs couple only weakly (through the 0.6 interpolation): iterate
        for i, (m, a1g, bleed) in enumerate(TARGETS):
            def resid(x, i=i, m=m, a1g=a1g, bleed=bleed):
                kk, rr = list(k), list(ram)
                kk[i], rr[i] = x
                ac = parse_aircraft(build(kk, rr), "<fit>")
                return [cas_rates(ac, m, 1.0) - a1g,
                        cas_rates(ac, m, max_load_factor(ac, m)) - bleed]

            sol = least_squares(resid, [k[i], ram[i]], bounds=([0.01, 0.3], [1.0, 3.0]),
                                xtol=1e-14, ftol=1e-14)
            k[i], ram[i] = sol.x
    split = [axial_split(build(k, ram), i, *row) for i, row in enumerate(AA_TARGETS)]
    data = _rounded(build(k, ram, [x[0] for x in split], [x[1] for x in split]))
    ac = parse_aircraft(data, "<fit>")
    for m, a1g, bleed in TARGETS:
        t = ac.thrust_n(H_CAL_FT * FT_M, m)[0][2] / LBF_N
        print(f"M {m}: T_maxAB={float(t):.0f} lbf "
              f"1g={cas_rates(ac, m, 1.0):.3f} (target {a1g}) "
              f"maxg={cas_rates(ac, m, max_load_factor(ac, m)):.3f} (target {bleed})")
    for (m, *_), (idle, cd) in zip(AA_TARGETS, split, strict=True):
        print(f"M {m}: idle (10,000 ft) {idle:.0f} lbf, speed-brake C_D {cd:.4f}")
    import yaml

    header = ("# F-99A, reconstructed from Fox (1991). Generated by tools/make_f99a.py; "
              "see docs/f99a.md.\n# Units are explicit on every quantity and converted to SI on "
              "load.\n")
    OUT.write_text(header + yaml.safe_dump(data, sort_keys=False, default_flow_style=None,
                                           width=99))
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
