"""Solve JSBSim's level pull-ups over Mach x altitude x load factor and run its engines over
Mach x altitude x power: the data an aircraft file is fitted to.

Each (Mach, altitude) column climbs the load factors until the model stops solving, and
the lift limit is bisected between the last solution and the first failure; where the
model's FCS holds the angle of attack (:func:`flights.alpha_held`) the lift limit is the
lift at that angle instead. The Mach grid runs until no altitude of the grid can hold level
flight at maximum power (that Mach is the grid's last). Every condition without a
solution is kept in the survey (``failed``) with its reason; nothing is filled in.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from agility_metrics.jsbsim_import import flights
from agility_metrics.jsbsim_import.fdm import Model, TrimPoint

#: Default grids. Mach and altitude of the pull-ups (the polar is fitted against Mach,
#: C_Lmax against altitude and Mach), load factors, and the thrust grid.
AERO_MACH = (0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.3, 1.4,
             1.5, 1.6, 1.7, 1.8, 1.9, 2.0, 2.1, 2.2, 2.3, 2.4, 2.5, 2.6, 2.7, 2.8, 2.9, 3.0,
             3.2, 3.4, 3.6, 3.8, 4.0)
AERO_ALT_FT = (0.0, 10000.0, 20000.0, 35000.0, 50000.0)
#: The pull-ups of a column step the lift coefficient by this (the load factors follow from
#: the condition's q S / W), up to the lift limit or N_CAP [g].
COLUMN_CL_STEP, N_CAP = 0.025, 12.0
THRUST_ALT_FT = (0.0, 5000.0, 10000.0, 15000.0, 20000.0, 25000.0, 30000.0, 35000.0, 40000.0,
                 45000.0, 50000.0)
THRUST_MACH = (0.0, 0.2, 0.4, 0.6, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8,
               1.9, 2.0, 2.1, 2.2, 2.3, 2.4, 2.5, 2.6, 2.7, 2.8, 2.9, 3.0, 3.2, 3.4, 3.6, 3.8,
               4.0)
#: The lift limit is bisected to this load factor [-].
LIMIT_TOL = 0.005
#: A column ends after this many load factors in a row without a solution (fewer may be a
#: band of load factors without a steady pull-up where a schedule of the model jumps).
MAX_GAP = 4
#: The grid's Mach runs on past this one until no altitude holds level flight.
MIN_TOP_MACH = 1.0


@dataclass
class Survey:
    """Pull-ups, lift limits, failures and engine tables of one model (JSBSim units)."""

    model: str
    points: list[TrimPoint] = field(default_factory=list)
    #: per (Mach, altitude): the lift limit and how it was found
    limits: list[dict] = field(default_factory=list)
    failed: list[dict] = field(default_factory=list)
    thrust_alt_ft: tuple = THRUST_ALT_FT
    thrust_mach: tuple = THRUST_MACH
    thrust_lbf: dict = field(default_factory=dict)  #: power -> (alt, mach) array
    fuel_flow_pph: dict = field(default_factory=dict)  #: power -> (alt, mach) array
    mil_throttle: float = 0.5
    max_throttle: float = 1.0
    trims_tried: int = 0
    flights_flown: int = 0
    #: the last Mach of the grid and whether some altitude still held level flight there
    top_mach: float = 0.0
    level_at_top: bool = False
    seconds: float = 0.0


def mil_throttle(model: Model) -> float:
    """The throttle command of maximum dry power: below the afterburner's first light.

    The afterburner shows as the jump in fuel flow per thrust; the search runs on the
    model's own throttle law up to its maximum-power command (fly-by-wire models map the
    command to a power lever)."""
    model.start(0.6, 10000.0)
    cmds = np.round(np.arange(0.30, model.max_throttle + 1e-4, 0.01), 4)
    sfc = []
    for c in cmds:
        t = model.steady_thrust(float(c))
        model.fdm.run()
        ff = sum(model[f"propulsion/engine[{i}]/fuel-flow-rate-pps"]
                 for i in range(model.engines))
        sfc.append(ff / t if t > 0 else 0.0)
    sfc = np.asarray(sfc)
    jumps = np.nonzero(sfc[1:] > 1.3 * sfc[:-1])[0]
    return float(cmds[jumps[0]]) if jumps.size else float(cmds[-1])


def engine_tables(model: Model, survey: Survey) -> None:
    """Steady-state thrust and fuel flow at idle, MIL and max power over the thrust grid."""
    survey.mil_throttle = mil = mil_throttle(model)
    survey.max_throttle = model.max_throttle
    powers = {"idle": 0.0, "mil": mil, "max": model.max_throttle}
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


def lift_limit(model: Model, mach: float, alt_ft: float, good: TrimPoint, bad_n: float,
               survey: Survey | None = None) -> TrimPoint:
    """The last pull-up below the lift limit, bisected between ``good`` (solved) and the
    load factor ``bad_n`` (no solution) to LIMIT_TOL."""
    lo, hi = good, bad_n
    while hi - lo.target_nlf > LIMIT_TOL:
        mid = 0.5 * (lo.target_nlf + hi)
        if survey is not None:
            survey.trims_tried += 1
        p = model.pullup(mach, alt_ft, n=mid, guess=lo)
        if p is None:
            hi = mid
        else:
            lo = p
    return lo


def _held_alpha(model: Model, mach: float, alt_ft: float,
                n_max: float) -> tuple[float, bool] | None:
    """The FCS's full-aft-stick angle of attack (flights.alpha_held), flown from level 1 g,
    or from a lower load factor where 1 g cannot be held."""
    for n in (1.0, 0.5, 0.25):
        held = flights.alpha_held(model, mach, alt_ft, n_max, n)
        if held is not None:
            return held
    return None


def column(model: Model, mach: float, alt_ft: float, fcs_n_max: float | None = None,
           survey: Survey | None = None) -> tuple[list[TrimPoint], TrimPoint | None, dict]:
    """The pull-ups of one (Mach, altitude) and its lift limit: (pull-ups, the pull-up at
    the limit (None: none solved), how the limit was found).

    The load factors step the lift coefficient by COLUMN_CL_STEP (from a fifth of it, with
    1 g among them), up to MAX_GAP failures in a row after a solution (the last solution
    and the failure after it are bisected to LIMIT_TOL: the elevator at its stop or the
    lift peak), or to N_CAP. With ``fcs_n_max`` (the model's FCS holds the
    angle of attack), the step flown first at this condition sets the limit: the pull-up
    at the angle it held when that is below the airframe's limit (the column stops one
    step past that angle)."""
    held = None
    if fcs_n_max is not None:
        held = _held_alpha(model, mach, alt_ft, fcs_n_max)
        if survey is not None:
            survey.flights_flown += 1
    probe = model._evaluate(mach, alt_ft, 1.0, 2.0, 0.0, model.max_throttle)
    qsw = probe.qbar_psf * probe.wing_area_ft2 / probe.weight_lbf  # load factor per C_L
    cls = [0.2 * COLUMN_CL_STEP, 0.5 * COLUMN_CL_STEP,
           *(COLUMN_CL_STEP * k for k in range(1, int(N_CAP / (qsw * COLUMN_CL_STEP)) + 1))]
    factors = sorted({*(qsw * c for c in cls if qsw * c <= N_CAP), 1.0})
    done: list[TrimPoint] = []
    missed: list[float] = []
    gap: list[float] = []  # failures since the last solution
    bad = None
    for n in factors:
        if survey is not None:
            survey.trims_tried += 1
        p = model.pullup(mach, alt_ft, n=n, guess=done[-1] if done else None)
        if p is None:
            gap.append(n)
            if done and len(gap) >= MAX_GAP:
                bad = gap[0]
                break
            continue
        missed.extend(gap)  # below the first solution, or a band without one (a schedule
        gap = []            # of the model's FCS that jumps: the F-16's leading-edge flap)
        done.append(p)
        if held is not None and p.alpha_deg > held[0]:
            break
    if gap and done and bad is None:
        bad = gap[0]
    info: dict = {"missed": missed}
    if not done:
        return done, None, info
    top = done[-1]
    if bad is not None:
        top = lift_limit(model, mach, alt_ft, done[-1], bad, survey)
        if top is not done[-1]:
            done.append(top)
        info["source"] = (f"largest load factor solved (bisected to {LIMIT_TOL:g}): the "
                          "elevator at its stop or the lift peak")
    elif held is None or top.alpha_deg <= held[0]:
        info["source"] = (f"lift limit above {N_CAP:g} g (not reached; the largest load "
                          "factor solved)")
    if held is not None and held[0] < top.alpha_deg:
        p = model.pullup(mach, alt_ft, alpha_deg=held[0], guess=top)
        if p is not None:
            top = p
            info["source"] = ("FCS at full aft stick, g-limited: the lift at the angle of "
                              "attack it held (a lower bound of the lift limit; n_max "
                              "binds)" if held[1] else "FCS alpha limiter at full aft "
                              "stick, flown")
            info["fcs_alpha_deg"] = held[0]
    return done, top, info


def aero_trims(model: Model, survey: Survey, machs=AERO_MACH, alts=AERO_ALT_FT,
               fcs_n_max: float | None = None) -> None:
    """The column (:func:`column`) of each (Mach, altitude), until the first Mach past
    MIN_TOP_MACH at which no altitude holds level flight at maximum power."""
    for m in machs:
        level_somewhere = False
        for h in alts:
            done, top, info = column(model, m, h, fcs_n_max, survey)
            survey.failed.extend({"mach": m, "altitude_ft": h, "lift_factor": _r3(n),
                                  "reason": "no steady pull-up (below the column's first "
                                            "solution, or a band where a schedule jumps)"}
                                 for n in info["missed"] if done)
            if top is None:
                survey.failed.append({"mach": m, "altitude_ft": h, "lift_factor": None,
                                      "reason": "no solution at any load factor"})
                continue
            one = next((p for p in done if p.target_nlf == 1.0), None)
            level_somewhere |= one is not None and one.ps_fps >= 0.0
            survey.points.extend(done)
            survey.limits.append({"mach": m, "altitude_ft": h, "cl_max": top.cl,
                                  "alpha_deg": top.alpha_deg,
                                  "normal_load_factor": top.normal_load_factor,
                                  "lift_load_factor": top.lift_lbf / top.weight_lbf,
                                  "source": info["source"]})
        survey.top_mach, survey.level_at_top = m, level_somewhere
        if m >= MIN_TOP_MACH and not level_somewhere:
            break


def _r3(x: float) -> float:
    return round(float(x), 3)


def run_survey(model: Model, fcs_n_max: float | None = None, **grid) -> Survey:
    """The aerodynamic pull-ups (which set the Mach grid's end), then the engine tables over
    the thrust Machs up to the first at or past it."""
    t0 = time.perf_counter()
    s = Survey(model.name)
    aero_trims(model, s, fcs_n_max=fcs_n_max, **grid)
    machs = [m for m in s.thrust_mach if m < s.top_mach]
    machs.append(next((m for m in s.thrust_mach if m >= s.top_mach), s.top_mach))
    s.thrust_mach = tuple(machs)
    engine_tables(model, s)
    s.seconds = time.perf_counter() - t0
    return s
