"""A flight's outcome as the command line gives it: the JSON summary (SI, unit-suffixed
keys), the printed summary (display units), and the history CSV (SI columns)."""

from __future__ import annotations

import csv

import numpy as np
from agility_metrics.display import label, metric_factor
from agility_metrics.maneuver_metrics import (
    compute_maneuver_metrics,
    metric_context,
    metrics_to_json,
)
from agility_metrics.trajectory import trajectory_outputs
from agility_sim.errors import AgilityError
from agility_sim.events import event_dicts
from agility_sim.maneuvers.runner import FlightRun
from agility_sim.units import FT_M, deg


def write_csv(path: str, history: dict[str, np.ndarray]) -> None:
    try:
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            cols = list(history)
            w.writerow(cols)
            for row in zip(*(history[c] for c in cols), strict=True):
                w.writerow([repr(float(x)) for x in row])
    except OSError as exc:
        raise AgilityError(f"--csv {path}: cannot write: {exc.strerror}") from None


def run_summary(run: FlightRun, history: dict[str, np.ndarray]) -> dict:
    """The JSON outcome of a flight (SI, unit-suffixed keys)."""
    man = run.maneuver
    events = event_dicts(run.events_of(0))
    return {
        "maneuver": man.name,
        "aircraft": run.aircraft.name,
        "initial": {"mach": man.mach, "altitude_m": man.altitude_ft * FT_M},
        "params": man.params,
        "dt_s": run.dt_s,
        "completed": bool(run.completed),
        "end_reason": run.reason[0],
        "events": events,
        "trajectory": trajectory_outputs(history),
        "metrics": flight_metrics(run, history, events),
    }


def flight_metrics(run: FlightRun, history: dict[str, np.ndarray], events: list[dict]) -> dict:
    """The maneuver's metrics as {name: {value, valid, reason, units, window, condition}}."""
    ctx = metric_context(run.aircraft, run.maneuver.name, history, run.maneuver.params)
    return metrics_to_json(compute_maneuver_metrics(run.maneuver.name, history, events, ctx))


def _metric_text(name: str, m: dict) -> str:
    """One metric for the human-readable summary, in the thesis's units."""
    value, units = m["value"], m["units"]
    factor, shown = metric_factor(name, units)
    text = "n/a" if value is None or not np.isfinite(value) else f"{value * factor:.5g} {shown}"
    note = "" if m["valid"] and not m["reason"] else f"  [{'' if m['valid'] else 'INVALID: '}" \
        f"{m['reason']}]"
    return f"  {label(name):<34} {text}{note}"


def print_summary(summary: dict) -> None:
    t = summary["trajectory"]
    status = "completed" if summary["completed"] else "ABORTED"
    print(f"{summary['maneuver']} on {summary['aircraft']}: {status} ({summary['end_reason']})")
    for e in summary["events"]:
        print(f"  t={e['time_s']:7.2f} s  {e['event']:<8} {e['phase']:<18} {e['reason']}")
    print(f"  time {t['time_s']:.2f} s, final M {t['mach']:.4f}, altitude "
          f"{t['altitude_m'] / FT_M:,.0f} ft, gamma {deg(t['flight_path_angle_rad']):.1f} deg")
    print(f"  down-range {t['downrange_m'] / FT_M:,.1f} ft, radial distance "
          f"{t['radial_distance_m'] / FT_M:,.1f} ft, energy ratio {t['energy_ratio']:.4f}")
    if summary.get("metrics"):
        print("  metrics:")
        for name, m in summary["metrics"].items():
            print(_metric_text(name, m))
