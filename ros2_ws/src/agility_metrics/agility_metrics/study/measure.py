"""The metrics of one study run, under the thesis's row keys (SI values).

Nothing is computed here that the metrics library computes: time-history metrics come from
:func:`agility_metrics.maneuver_metrics.compute_maneuver_metrics`, model-based metrics at a
condition from :mod:`agility_metrics.point_metrics` (when that module is present) and
:mod:`agility_metrics.point`. This module only chooses which result feeds which thesis row:

=========================  ===================================================  ==========
thesis row                 source                                               run
=========================  ===================================================  ==========
Kalviste DT, V/Vc, CCT     combat_cycle: dt_m_s, v_over_vc, combat_cycle_time_s  metrics
Mitchell T_steer           combat_cycle: turn_time_s (180-deg max-perf turn)    metrics
Mitchell T_roll            point metrics: 90 deg over the roll-rate limit       metrics
Dorn 1/DT, EA, A_L.A.T.    combat_cycle: inverse_dt_per_m_s, energy_agility_m_s,
                           a_lat_per_m2_s2                                      metrics
Herbst, Eidetics TA/AA,    point metrics at the trajectory's initial condition  metrics
McAtee, Table 13           with the run's design
Eidetics pitch (T29, 31)   pitch_agility_proxy_s / _5s_s and the mean pitch     trajectory
                           rates of eidetics.mean_pitch_rates (same window)
Eidetics TA (Table 30)     point metrics, roll-rate-limit model x the run's     trajectory
                           roll-rate scale (the flown reversal's TA is kept as
                           ``eidetics_torsional_flown``)
Eidetics AA (Table 32)     point metrics with the run's spool-time scale        trajectory
=========================  ===================================================  ==========
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
from agility_sim.aircraft import load_aircraft

from agility_metrics.maneuver_metrics import compute_maneuver_metrics, metric_context
from agility_metrics.metrics import eidetics
from agility_metrics.metrics.registry import thesis_keys
from agility_metrics.study import pointrows

NAN = math.nan


def _entry(value, units: str, valid: bool = True, reason: str = "", source: str = "") -> dict:
    v = float(value) if value is not None else NAN
    ok = bool(valid) and math.isfinite(v)
    return {"value": v if ok else None, "units": units, "valid": ok, "reason": reason,
            "source": source}


def _from_result(r, source: str) -> dict:
    return _entry(r.value, r.units, r.valid, r.reason, source)


#: result key -> thesis row, per maneuver (the metric registry's thesis_row column)
COMBAT_CYCLE_KEYS = thesis_keys("combat_cycle")
PITCH_KEYS = thesis_keys("vertical_loop")
#: the flown reversal's TA (Table 30 uses the point model; these are kept for reference)
SCISSORS_KEYS = thesis_keys("scissors")


def maneuver_metrics(rec, aircraft) -> dict[str, dict]:
    """The time-history metrics of a run, under thesis row keys."""
    h: Mapping[str, np.ndarray] = rec.history
    name = rec.spec.maneuver
    ctx = metric_context(aircraft, name, h, params=rec.spec.params)
    got = compute_maneuver_metrics(name, h, rec.events, ctx)
    out: dict[str, dict] = {}
    src = f"maneuver_metrics.{name}"
    keys = thesis_keys(name)
    for k, row in keys.items():
        if k in got:
            out[row] = _from_result(got[k], f"{src}:{k}")
    if name == "combat_cycle":
        out["corner_mach"] = _entry(ctx.corner_mach, "-", source="metric_context.corner_mach")
    if name in ("vertical_loop", "max_accel") and "pitch_agility_proxy_s" in got:
        out.update(_pitch_rates(h, got["pitch_agility_proxy_s"]))
    return out


def _pitch_rates(h, proxy) -> dict[str, dict]:
    """Tables 29/31's mean pitch rates over 1 s and 5 s, from the proxy's own window start."""
    t0 = proxy.window_start_s
    if not math.isfinite(t0):
        return {}
    r1, r5 = eidetics.mean_pitch_rates(h, t0, (1.0, 5.0))
    src = "metrics.eidetics.mean_pitch_rates"
    return {"pitch_rate_1s": _entry(r1, "rad/s", source=src),
            "pitch_rate_5s": _entry(r5, "rad/s", source=src)}


def point_metrics_of(rec, aircraft) -> dict[str, dict]:
    """Model-based metrics at the run's initial condition and design (point_metrics)."""
    return pointrows.point_rows(rec, aircraft)


def measure_run(rec, aircraft=None) -> dict[str, dict]:
    """Every thesis-row metric of one run (SI), each with units, validity, reason, source."""
    if aircraft is None:
        aircraft = load_aircraft(rec.aircraft)
    out: dict[str, dict] = {}
    if rec.history:
        out.update(maneuver_metrics(rec, aircraft))
    out.update(point_metrics_of(rec, aircraft))
    return out
