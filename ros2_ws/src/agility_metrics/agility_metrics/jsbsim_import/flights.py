"""Limits measured by flying JSBSim (its flight control system on): step inputs from a
level 1-g state at maximum power (:meth:`Model.pullup`), as a pilot would fly them.

* pitch: full aft stick at M 0.9, 10,000 ft, 3 s: the load factor where an FCS g-limiter
  holds it (n_max) and the steepest 0.25-s rise of the load factor (g-onset); at M 0.4,
  20,000 ft, the angle of attack an FCS alpha limiter holds. Where the model has such a
  limiter, :func:`alpha_held` flies the same step at every condition of the survey.
* roll: full lateral stick at 1 g, 10,000 ft, 2.5 s: the largest roll rate, and the time
  to 90 deg of bank plus the time to reach 63 % of that rate (stopping as it started).
* engines: idle to maximum power at M 0.6, 10,000 ft: the time to 99 % of maximum N2.
* speed brake (where the model has one): the time to full travel and its drag increment.

A model whose pitch step does not settle on a load factor (no g-limiter) gets the type's
published structural limits (``PUBLISHED_LIMITS``) and says so in its provenance.
"""

from __future__ import annotations

import math

import numpy as np

from agility_metrics.jsbsim_import.fdm import Model, quiet

#: Published structural limits (n_max, n_min) of the types whose JSBSim models have no
#: g-limiter: flight-manual symmetric limits at basic weight.
PUBLISHED_LIMITS = {"f15": (7.33, -3.0), "T38": (7.33, -2.93), "F4N": (7.5, -3.0),
                    "A4": (7.0, -3.0), "f16": (9.0, -3.0)}
ROLL_MACH = (0.4, 0.6, 0.8, 0.9)
DT = 1.0 / 120.0
#: A step whose peak load factor reaches this fraction of the g-limiter's n_max is
#: g-limited (the FCS held the load factor, not the angle of attack).
G_LIMITED_FRACTION = 0.98
#: The time window of a full-aft-stick step [s] over which the angle of attack an FCS holds
#: is read (its median): after the pitch-up, before the speed has bled far.
ALPHA_WINDOW_S = (1.5, 3.0)


def _level(model: Model, mach: float, alt_ft: float, n: float = 1.0) -> bool:
    """The level state (1 g unless ``n``) at maximum power to fly from, FCS on; False if
    none."""
    model.reload()
    if model.pullup(mach, alt_ft, n=n) is None:
        return False
    model.begin_flight(fcs=True)
    return True


def _fly(model: Model, seconds: float, props: list[str]) -> np.ndarray:
    """Fly ``seconds`` and record ``props``; then a fresh instance of the model (a flight
    leaves FCS integrators, flaps and engines where the next trim must not find them)."""
    out = []
    with quiet():
        for _ in range(int(round(seconds / DT))):
            model.fdm.run()
            out.append([model.fdm[p] for p in props])
    model.reload()
    return np.asarray(out)


def pitch_step(model: Model, mach: float, alt_ft: float, seconds: float = 3.0,
               n_start: float = 1.0):
    """(time, normal load factor, alpha [deg]) of a full-aft-stick step, or None."""
    if not _level(model, mach, alt_ft, n_start):
        return None
    model.fdm["fcs/elevator-cmd-norm"] = -1.0
    d = _fly(model, seconds, ["accelerations/Nz", "aero/alpha-deg"])
    t = DT * np.arange(1, len(d) + 1)
    return t, d[:, 0], d[:, 1]


def alpha_held(model: Model, mach: float, alt_ft: float, n_max: float,
               n_start: float = 1.0, seconds: float = 3.0) -> tuple[float, bool] | None:
    """(angle of attack [deg] an FCS holds at full aft stick: the median over
    ALPHA_WINDOW_S of the step; whether the step was g-limited: its load factor reached
    G_LIMITED_FRACTION of ``n_max`` after the first 0.25 s), or None where there is no
    level state to fly from (at ``n_start``: below 1 g where the aircraft cannot hold
    level flight)."""
    step = pitch_step(model, mach, alt_ft, seconds, n_start)
    if step is None:
        return None
    t, n, a = step
    window = (t >= ALPHA_WINDOW_S[0]) & (t <= ALPHA_WINDOW_S[1])
    return float(np.median(a[window])), bool(np.max(n[t >= 0.25]) >= G_LIMITED_FRACTION
                                              * n_max)


def roll_step(model: Model, mach: float, alt_ft: float, seconds: float = 2.5):
    if not _level(model, mach, alt_ft):
        return None
    model.fdm["fcs/aileron-cmd-norm"] = 1.0
    d = _fly(model, seconds, ["velocities/p-rad_sec", "attitude/phi-deg"])
    t = DT * np.arange(1, len(d) + 1)
    p = np.degrees(np.abs(d[:, 0]))
    pmax = float(p.max())
    phi = np.abs(d[:, 1])
    t90 = float(t[np.argmax(phi >= 90.0)]) if np.any(phi >= 90.0) else math.nan
    t63 = float(t[np.argmax(p >= 0.63 * pmax)])
    return pmax, t90, t63


def spool_time(model: Model) -> float:
    """Seconds from idle to 99 % of the maximum N2 after a throttle step to maximum power
    (JSBSim's turbine applies the thrust of the afterburner at once; the core spools)."""
    model.start(0.6, 10000.0, fcs=True)
    model.steady_thrust(0.0)
    model.set_throttle(model.max_throttle)
    top = model["propulsion/engine/MaxN2"]
    d = _fly(model, 20.0, ["propulsion/engine/n2"])[:, 0]
    hit = np.nonzero(d >= 0.99 * top)[0]
    return float(DT * (hit[0] + 1)) if hit.size else 20.0


def speedbrake(model: Model) -> tuple[float, float, str]:
    """(time to full travel [s], drag coefficient increment, note)."""
    cmd, pos = "fcs/speedbrake-cmd-norm", "fcs/speedbrake-pos-norm"
    if cmd not in model.props or pos not in model.props:
        return 1.0, 0.0, "model has no speed brake: increment 0"
    if not _level(model, 0.6, 20000.0):
        return 1.0, 0.0, "no level state at M 0.6, 20,000 ft: increment 0"
    f = model.fdm
    cd0 = f["forces/fwx-aero-lbs"] / (f["aero/qbar-psf"] * f["metrics/Sw-sqft"])
    f[cmd] = 1.0
    d = _fly(model, 4.0, [pos, "forces/fwx-aero-lbs", "aero/qbar-psf"])
    full = np.nonzero(d[:, 0] >= 0.99)[0]
    if not full.size:
        return 1.0, 0.0, "speed brake never reached full travel in 4 s: increment 0"
    i = full[0]
    dcd = d[i, 1] / (d[i, 2] * f["metrics/Sw-sqft"]) - cd0
    return float(DT * (i + 1)), max(float(dcd), 0.0), \
        "flown at M 0.6, 20,000 ft from level 1-g flight (time to full travel; drag rise then)"


def measure_limits(model: Model) -> dict:
    prov = {}
    out = {}
    hi = pitch_step(model, 0.9, 10000.0)
    published = PUBLISHED_LIMITS.get(model.name)
    g_limited = False
    if hi is not None:
        t, n, _ = hi
        late = n[t >= t[-1] - 1.0]
        g_limited = late.max() < 12.0 and (late.max() - late.min()) < 0.05 * late.max()
        rise = (n[30:] - n[:-30]) / (30 * DT)
        out["g_onset_g_s"] = float(rise.max())
        prov["pitch_step"] = {"mach": 0.9, "altitude_ft": 10000.0, "seconds": 3.0,
                              "peak_load_factor": round(float(n.max()), 3),
                              "last_second_load_factor": [round(float(late.min()), 3),
                                                          round(float(late.max()), 3)]}
    else:
        out["g_onset_g_s"] = 10.0
        prov["pitch_step"] = "no level state at M 0.9, 10,000 ft: g-onset 10 g/s assumed"
    if g_limited:
        out["load_factor_max"] = float(late.mean())
        out["load_factor_min"] = published[1] if published else -3.0
        prov["load_factor_max"] = "FCS g-limiter, flown (mean of the step's last second)"
        prov["load_factor_min"] = "published limit (not flown)"
    else:
        nmax, nmin = published if published else (7.0, -3.0)
        out["load_factor_max"], out["load_factor_min"] = nmax, nmin
        prov["load_factor_max"] = ("no FCS g-limiter in the model: the type's published "
                                   "structural limit")
        prov["load_factor_min"] = "published limit"
    out["fcs_limiter"] = g_limited
    lo = pitch_step(model, 0.4, 20000.0, 4.0)
    out["alpha_limit_deg"] = None
    if lo is not None and g_limited:
        t, n, a = lo
        late = a[t >= t[-1] - 1.0]
        if late.max() - late.min() < 1.0 and late.mean() > 12.0:
            out["alpha_limit_deg"] = float(late.mean())
            prov["alpha_limit"] = {"source": "FCS alpha limiter, flown at M 0.4, 20,000 ft",
                                   "deg": round(float(late.mean()), 2)}
    roll = {}
    caps = []
    for m in ROLL_MACH:
        r = roll_step(model, m, 10000.0)
        if r is None:
            continue
        roll[m] = r[0]
        if math.isfinite(r[1]):
            caps.append(r[1] + r[2])
    if not roll:
        roll = {0.4: 90.0, 0.9: 90.0}
        prov["roll"] = "no roll step flew: 90 deg/s assumed"
    elif len(roll) == 1:
        m, v = next(iter(roll.items()))
        roll = {m: v, m + 0.1: v}
    out["roll_rate_deg_s"] = roll
    out["roll_capture_time_90_s"] = float(np.median(caps)) if caps else 2.0
    prov["roll_rate"] = ("full lateral stick at 1 g, 10,000 ft, 2.5 s, largest rate; the "
                         "same at every load factor (not flown loaded)")
    prov["roll_capture_time_90"] = "time to 90 deg bank + time to 63 % of the peak rate"
    out["spool_time_s"] = spool_time(model)
    prov["spool_time"] = ("idle to 99 % of maximum N2 after a step to maximum power, M 0.6, "
                          "10,000 ft (JSBSim's turbine model steps the thrust itself at once)")
    out["speedbrake_time_s"], out["speedbrake_cd"], prov["speedbrake"] = speedbrake(model)
    out["provenance"] = prov
    return out
