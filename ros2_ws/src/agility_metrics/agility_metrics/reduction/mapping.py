"""Each detected test point to the metric functions, and the data flags onto the metrics.

The metrics themselves come from :func:`agility_metrics.maneuver_metrics.
compute_maneuver_metrics`, the one implementation that the headless run and the live
nodes call too. Reduction supplies what a maneuver script would otherwise know, found in
the data: the window, a START event at the detected start (a combat cycle's roll-in), a
phase hint where the metric searches (the roll of a loaded roll, the pull of a pitch
capture), and the test-card targets, taken as the captured change rounded to 5 deg.

Data flags then invalidate the metrics they touch: a data gap inside a metric's window,
or a sample rate below ``min_rate_hz`` (docs/metrics.md §0: >= 20 Hz).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
from agility_sim.channels import TIME
from agility_sim.units import DEG_RAD as DEG

from agility_metrics.maneuver_metrics import (
    MetricResult,
    compute_maneuver_metrics,
    metric_context,
)
from agility_metrics.metrics import events as ev
from agility_metrics.metrics import mcatee
from agility_metrics.metrics.result import result
from agility_metrics.reduction.detect import TestPoint

TARGET_STEP_RAD = 5.0 * DEG
#: the first phase name of each maneuver in the library (for the START event)
FIRST_PHASE = {"combat_cycle": "turn", "loaded_roll": "stabilize", "power_transition": "dwell_max",
               "pitch_capture": "trim", "vertical_loop": "pull", "scissors": "turn_1",
               "max_accel": "unload_accelerate", "level_turn": "turn"}


def _round_target(x: float) -> float:
    return round(abs(x) / TARGET_STEP_RAD) * TARGET_STEP_RAD * (1.0 if x >= 0 else -1.0)


def detected_events(tp: TestPoint) -> list[dict]:
    """Maneuver events as a script would give them, from what detection found."""
    t0, t1 = tp.core
    ev = [{"time_s": t0, "phase": FIRST_PHASE.get(tp.maneuver, ""), "event": "START",
           "reason": "detected from the data"}]
    if tp.maneuver == "loaded_roll" and "roll_start_s" in tp.info:
        hint = max(t0, tp.info["roll_start_s"] - 0.3)
        ev.append({"time_s": hint, "phase": "roll", "event": "PHASE", "reason": "detected roll"})
    if tp.maneuver == "pitch_capture" and "pull_start_s" in tp.info:
        ev.append({"time_s": tp.info["pull_start_s"], "phase": "capture", "event": "PHASE",
                   "reason": "detected pull"})
    ev.append({"time_s": t1, "phase": "", "event": "END", "reason": "detected from the data"})
    return ev


def context_overrides(tp: TestPoint, smoothing_window: int) -> dict[str, float]:
    """Context fields that the data determine: targets and the derivative smoother."""
    out: dict[str, float] = {"smoothing_window": smoothing_window}
    if tp.maneuver == "pitch_capture" and "pitch_change_rad" in tp.info:
        out["pitch_change_rad"] = _round_target(tp.info["pitch_change_rad"])
    if tp.maneuver == "loaded_roll" and "roll_angle_rad" in tp.info:
        out["roll_angle_rad"] = abs(_round_target(tp.info["roll_angle_rad"]))
    return out


def slice_history(h: Mapping[str, np.ndarray], i0: int, i1: int) -> dict[str, np.ndarray]:
    """The test point's part of a segment (copies)."""
    return {k: np.array(v[i0:i1]) for k, v in h.items()}


def compute(tp: TestPoint, h: Mapping[str, np.ndarray], aircraft,
            smoothing_window: int = 0) -> dict[str, MetricResult]:
    """Every metric the library gives for the test point's maneuver."""
    part = slice_history(h, tp.i0, tp.i1)
    if part[TIME].size < 2:
        return {}
    ctx = metric_context(aircraft, tp.maneuver, part, None,
                         **context_overrides(tp, smoothing_window))
    out = compute_maneuver_metrics(tp.maneuver, part, detected_events(tp), ctx)
    if tp.maneuver == "level_turn":
        out = {**level_turn_metrics(tp, part), **out}
    return out


def level_turn_metrics(tp: TestPoint, h: Mapping[str, np.ndarray]) -> dict[str, MetricResult]:
    """A steady level turn's measured turn rate and McAtee bleed rate (dV_CAS/dt at its N_z).

    :mod:`maneuver_metrics` has no level-turn entry (the library flies level turns only as
    set-up); these come from the metrics package's own functions, over the steady part.
    """
    t0, t1 = tp.core
    t = np.asarray(h[TIME], dtype=float)
    cond = {"window_start_s": t0, "window_end_s": t1,
            "mach": ev.interp_at(t, h["mach"], t0),
            "altitude_m": ev.interp_at(t, h["altitude_m"], t0),
            "load_factor": ev.mean_over(t, h["load_factor"], t0, t1)}
    psi = np.asarray(h["heading_rad"], dtype=float)
    rate = abs(ev.interp_at(t, psi, t1) - ev.interp_at(t, psi, t0)) / (t1 - t0)
    why = "" if not tp.flags else "; ".join(tp.flags)
    ok = not tp.flags
    bleed = mcatee.cas_rate_from_history(h, t0, t1)
    return {
        "turn_rate_rad_s": result("turn_rate_rad_s", rate, "rad/s",
                                  why or "mean heading rate over the steady turn", ok, **cond),
        "mcatee_bleed_rate_mps2": result("mcatee_bleed_rate_mps2", bleed, "m/s^2",
                                         why or "mean dV_CAS/dt over the steady turn at its N_z",
                                         ok, **cond),
    }


def compute_safe(tp: TestPoint, h: Mapping[str, np.ndarray], aircraft,
                 smoothing_window: int = 0) -> tuple[dict[str, MetricResult], list[str]]:
    """:func:`compute`, with a missing channel or a failure turned into a flag."""
    try:
        return compute(tp, h, aircraft, smoothing_window), []
    except KeyError as exc:
        return {}, [f"metrics not computed: channel {exc.args[0]!r} unavailable"]
    except Exception as exc:  # noqa: BLE001 - one test point never sinks the reduction
        return {}, [f"metrics not computed: {type(exc).__name__}: {exc}"]


def _overlaps(a0: float, a1: float, b0: float, b1: float) -> bool:
    return a0 < b1 and b0 < a1


def apply_data_flags(metrics: dict[str, MetricResult], tp: TestPoint,
                     gaps: list[tuple[float, float]], rate_hz: float, slow: list[str],
                     min_rate_hz: float) -> tuple[dict[str, MetricResult], list[str]]:
    """Invalidate metrics touched by data gaps or a low sample rate; return test-point flags."""
    flags: list[str] = []
    inside = [(a, b) for a, b in gaps if _overlaps(a, b, tp.start_s, tp.end_s)]
    for a, b in inside:
        flags.append(f"data gap {a:.2f}-{b:.2f} s ({b - a:.2f} s) in the test point")
    low = rate_hz < min_rate_hz
    if low:
        flags.append(f"sample rate too low: {rate_hz:.1f} Hz < {min_rate_hz:g} Hz")
    if slow:
        flags.append(f"channels sampled below {min_rate_hz:g} Hz: {', '.join(slow)}")
    out = {}
    for name, m in metrics.items():
        why = []
        w0 = m.window_start_s if math.isfinite(m.window_start_s) else tp.start_s
        w1 = m.window_end_s if math.isfinite(m.window_end_s) else tp.end_s
        for a, b in inside:
            if _overlaps(a, b, w0 - 1e-9, w1 + 1e-9) or w0 == w1 and a <= w0 <= b:
                why.append(f"data gap {a:.2f}-{b:.2f} s")
        if low or slow:
            why.append("sample rate too low")
        if why and m.valid:
            reason = "; ".join(why) + f" (value would be {m.value:.6g} {m.units})"
            m = m._replace(valid=False, reason=reason, value=math.nan)
        elif why:
            m = m._replace(reason=f"{m.reason}; {'; '.join(why)}" if m.reason else "; ".join(why))
        out[name] = m
    return out, flags
