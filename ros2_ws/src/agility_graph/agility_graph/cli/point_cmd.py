"""``agility point``: point performance of an aircraft at a flight condition."""

from __future__ import annotations

import numpy as np
from agility_metrics.point import point_performance
from agility_metrics.point_metrics import point_metrics
from agility_sim.units import FT_M, KT_MPS, LBF_N, PSF_PA, deg

from agility_graph.cli.common import (
    add_aircraft_arg,
    check_altitude_ft,
    check_mach,
    get_aircraft,
    print_json,
)


def register(sub) -> None:
    p = sub.add_parser("point", help="point performance at a flight condition",
                       description="Point performance (level flight, max A/B) at an altitude and "
                                   "Mach: corner, available and sustained load factor, turn "
                                   "rates, P_s and McAtee's CAS rates; and the model-based "
                                   "agility metrics there (Herbst, Eidetics TA and AA, McAtee).")
    add_aircraft_arg(p)
    p.add_argument("--alt-ft", type=float, default=10000.0, help="altitude [ft] (default 10000)")
    p.add_argument("--mach", type=float, default=0.4, help="Mach number (default 0.4)")
    p.add_argument("--json", action="store_true", help="print one JSON object with SI values")
    p.set_defaults(func=run)


def point_dict(ac, altitude_m: float, mach: float) -> dict[str, float]:
    """The point-performance numbers as a flat dict of SI, unit-suffixed keys."""
    pp = point_performance(ac, altitude_m, mach)
    out = {k: float(np.asarray(v)) for k, v in pp._asdict().items()}
    out.update({k: float(np.asarray(v)) for k, v in point_metrics(ac, altitude_m, mach).items()})
    out.update(aircraft=ac.name, altitude_m=altitude_m, mach=mach)
    return out


def run(args) -> int:
    ac = get_aircraft(args.aircraft)
    h = check_altitude_ft(args.alt_ft)
    m = check_mach(ac, args.mach)
    d = point_dict(ac, h, m)
    if args.json:
        print_json(d)
        return 0
    kcas = 1.0 / KT_MPS
    rows = [
        ("condition", f"{args.alt_ft:,.0f} ft, M {m:.4f}, {ac.name}, "
                      f"W {ac.weight_n / LBF_N:,.0f} lb"),
        ("corner Mach / speed", f"{d['corner_mach']:.4f} / "
                                f"{d['corner_speed_mps'] / FT_M:.1f} ft/s"),
        ("load factor available", f"{d['load_factor_available']:.3f} g"),
        ("load factor sustained", f"{d['load_factor_sustained']:.3f} g"),
        ("turn rate ITR / STR", f"{deg(d['turn_rate_instantaneous_rad_s']):.3f} / "
                                f"{deg(d['turn_rate_sustained_rad_s']):.3f} deg/s"),
        ("turn radius (ITR)", f"{d['turn_radius_instantaneous_m'] / FT_M:,.0f} ft"),
        ("P_s (1 g, max A/B)", f"{d['specific_excess_power_mps'] / FT_M:.1f} ft/s"),
        ("1-g acceleration", f"{d['cas_rate_1g_mps2'] * kcas:.3f} KCAS/s"),
        ("max-g bleed rate", f"{d['cas_rate_max_g_mps2'] * kcas:.3f} KCAS/s"),
        ("T/W (max A/B here)", f"{d['thrust_to_weight']:.3f}"),
        ("W/S", f"{d['wing_loading_pa'] / PSF_PA:.1f} lb/ft^2"),
        ("Herbst axial / turn / pitch", f"{d['herbst_axial_mps3'] / FT_M:.4f} ft/s^3 / "
                                        f"{deg(d['herbst_turn_rad_s2']):.4f} / "
                                        f"{deg(d['herbst_pitch_rad_s2']):.4f} deg/s^2"),
        ("torsional agility inst / sust", f"{deg(d['torsional_agility_rad_s2']):.3f} / "
                                          f"{deg(d['torsional_agility_sustained_rad_s2']):.3f} "
                                          f"deg/s^2 (roll capture {d['roll_capture_time_s']:.2f} "
                                          f"/ {d['roll_capture_time_sustained_s']:.2f} s)"),
        ("torsional agility (90/p_max)",
         f"{deg(d['torsional_agility_rate_limit_rad_s2']):.2f} deg/s^2"),
        ("axial agility", f"{d['axial_agility_mps2'] / FT_M:.1f} ft/s^2 (Delta P_s "
                          f"{d['axial_agility_delta_ps_mps'] / FT_M:.1f} ft/s over "
                          f"{d['axial_agility_transition_time_s']:.2f} s at a point)"),
        ("axial agility (Eq. 3 time)", f"{d['axial_agility_eq3_mps2'] / FT_M:.1f} ft/s^2 (over "
                                       f"{d['axial_agility_eq3_transition_time_s']:.2f} s, "
                                       "max of spool and speed brake)"),
        ("Mitchell T_roll", f"{d['mitchell_t_roll_s']:.3f} s (90 deg over the roll-rate limit)"),
    ]
    width = max(len(r[0]) for r in rows)
    for k, v in rows:
        print(f"{k:<{width}}  {v}")
    return 0
