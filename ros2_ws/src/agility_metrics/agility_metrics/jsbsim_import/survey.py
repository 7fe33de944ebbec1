"""Trim a JSBSim model over Mach x altitude x load factor and run its engines over
Mach x altitude x power: the data an aircraft file is fitted to.

Every condition that does not trim is kept in the survey (``failed``) with its reason and
left out of the fit; nothing is filled in.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from agility_metrics.jsbsim_import.fdm import Model, TrimPoint

#: Default grids. Mach and altitude of the aerodynamic trims (the fit is against Mach only;
#: several altitudes spread the lift coefficients), lift/weight steps, and the thrust grid.
AERO_MACH = (0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 1.0, 1.1, 1.2, 1.4, 1.6, 1.8)
AERO_ALT_FT = (10000.0, 20000.0, 35000.0)
LIFT_FACTORS = (1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0)
THRUST_ALT_FT = (0.0, 5000.0, 10000.0, 15000.0, 20000.0, 25000.0, 30000.0, 35000.0, 40000.0,
                 45000.0, 50000.0)
THRUST_MACH = (0.0, 0.2, 0.4, 0.6, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4, 1.6, 1.8, 2.0)
#: Residual bound of an accepted trim: |udot| [ft/s^2] and |qdot| [rad/s^2].
UDOT_TOL, QDOT_TOL = 0.05, 0.005


@dataclass
class Survey:
    """Trim points, failures and engine tables of one model (JSBSim units)."""

    model: str
    points: list[TrimPoint] = field(default_factory=list)
    failed: list[dict] = field(default_factory=list)
    thrust_alt_ft: tuple = THRUST_ALT_FT
    thrust_mach: tuple = THRUST_MACH
    thrust_lbf: dict = field(default_factory=dict)  #: power -> (alt, mach) array
    fuel_flow_pph: dict = field(default_factory=dict)  #: power -> (alt, mach) array
    mil_throttle: float = 0.5
    trims_tried: int = 0
    seconds: float = 0.0


def mil_throttle(model: Model) -> float:
    """The throttle command of maximum dry power: below the afterburner's first light.

    The afterburner shows as the jump in fuel flow per thrust; the search runs on the
    model's own throttle law (fly-by-wire models map the command to a power lever)."""
    model.start(0.6, 10000.0)
    cmds = np.round(np.arange(0.30, 1.0001, 0.01), 4)
    sfc = []
    for c in cmds:
        t = model.steady_thrust(float(c))
        model.fdm.run()
        ff = sum(model[f"propulsion/engine[{i}]/fuel-flow-rate-pps"]
                 for i in range(model.engines))
        sfc.append(ff / t if t > 0 else 0.0)
    sfc = np.asarray(sfc)
    jumps = np.nonzero(sfc[1:] > 1.3 * sfc[:-1])[0]
    return float(cmds[jumps[0]]) if jumps.size else 1.0


def engine_tables(model: Model, survey: Survey) -> None:
    """Steady-state thrust and fuel flow at idle, MIL and max power over the thrust grid."""
    survey.mil_throttle = mil = mil_throttle(model)
    powers = {"idle": 0.0, "mil": mil, "max": 1.0}
    shape = (len(survey.thrust_alt_ft), len(survey.thrust_mach))
    for k in powers:
        survey.thrust_lbf[k] = np.zeros(shape)
        survey.fuel_flow_pph[k] = np.zeros(shape)
    for i, h in enumerate(survey.thrust_alt_ft):
        for j, m in enumerate(survey.thrust_mach):
            model.start(max(m, 0.01), h)
            for k, c in powers.items():
                t = model.steady_thrust(c)
                model.fdm.run()
                ff = sum(model[f"propulsion/engine[{e}]/fuel-flow-rate-pps"]
                         for e in range(model.engines))
                survey.thrust_lbf[k][i, j] = t
                survey.fuel_flow_pph[k][i, j] = ff * 3600.0


def _accepted(p: TrimPoint) -> bool:
    return abs(p.udot_fps2) <= UDOT_TOL and abs(p.qdot_rps2) <= QDOT_TOL and p.lift_lbf > 0


def _descent_for(model: Model, last: list[TrimPoint], nlf: float, mach: float,
                 alt_ft: float) -> float | None:
    """A flight-path angle [deg] at which gravity pays the drag the engines cannot: from
    the drag extrapolated in C_L^2 through the last two trims and half the power range."""
    if len(last) < 2:
        return None
    a, b = last[-2], last[-1]
    if b.cl == a.cl:
        return None
    cl = nlf * b.weight_lbf / (b.qbar_psf * b.wing_area_ft2)
    slope = (b.cd - a.cd) / (b.cl**2 - a.cl**2)
    drag = (b.cd + slope * (cl**2 - b.cl**2)) * b.qbar_psf * b.wing_area_ft2
    model.start(mach, alt_ft)
    t_mid = 0.5 * (model.steady_thrust(0.0) + model.steady_thrust(1.0))
    s = (t_mid - drag) / b.weight_lbf
    return math.degrees(math.asin(max(min(s, 0.0), -0.95)))


def aero_trims(model: Model, survey: Survey, machs=AERO_MACH, alts=AERO_ALT_FT,
               factors=LIFT_FACTORS, alpha_max_deg: float = 90.0) -> None:
    """Pull-up trims (lift/weight held, wings level) up the load-factor steps of each
    (Mach, altitude) until the model stops trimming or passes ``alpha_max_deg``; a trim the
    engines cannot hold is retried descending (the aerodynamics do not depend on it)."""
    for m in machs:
        for h in alts:
            model.reload()  # each column from the same fresh model
            done: list[TrimPoint] = []
            for n in factors:
                survey.trims_tried += 1
                p = model.trim(m, h, n)
                if p is not None and not _accepted(p):
                    p = None
                why = "did not trim"
                if p is None:
                    g = _descent_for(model, done, n, m, h) if done else -20.0
                    if g is not None and g < 0:
                        survey.trims_tried += 1
                        p = model.trim(m, h, n, g)
                        if p is not None and not _accepted(p):
                            p = None
                        why = f"did not trim (also tried descending at {g:.1f} deg)"
                if p is None:
                    survey.failed.append({"mach": m, "altitude_ft": h, "lift_factor": n,
                                          "reason": why})
                    break
                if p.alpha_deg > alpha_max_deg:
                    survey.failed.append({"mach": m, "altitude_ft": h, "lift_factor": n,
                                          "reason": f"alpha {p.alpha_deg:.1f} deg beyond the "
                                                    f"limit {alpha_max_deg:.1f} deg"})
                    break
                done.append(p)
                survey.points.append(p)


def run_survey(model: Model, alpha_max_deg: float = 90.0, **grid) -> Survey:
    t0 = time.perf_counter()
    s = Survey(model.name)
    engine_tables(model, s)
    aero_trims(model, s, alpha_max_deg=alpha_max_deg, **grid)
    s.seconds = time.perf_counter() - t0
    return s
