"""``agility fly``: fly a maneuver, headless (core only) or through the ROS 2 node graph."""

from __future__ import annotations

import csv
import sys

import numpy as np
from agility_metrics.maneuver_metrics import (
    compute_maneuver_metrics,
    metric_context,
    metrics_to_json,
)
from agility_metrics.trajectory import trajectory_outputs
from agility_sim.errors import AgilityError, InputRangeError
from agility_sim.maneuvers import MANEUVERS, build_maneuver, fly
from agility_sim.maneuvers.library import COMMON_PARAMS, parse_value
from agility_sim.maneuvers.runner import EVENT_NAMES, FlightRun
from agility_sim.units import FT_M, deg

from agility_graph.cli.common import (
    add_aircraft_arg,
    check_altitude_ft,
    check_mach,
    display_units,
    fail,
    get_aircraft,
    print_json,
)


def _maneuver_help() -> str:
    lines = ["maneuvers and their parameters (--set name=value):"]
    for spec in MANEUVERS.values():
        params = ", ".join(f"{k}={v[0]:g}" for k, v in spec.params.items())
        lines.append(f"  {spec.name}: {spec.summary} "
                     f"[M {spec.mach:g}, {spec.altitude_ft:,.0f} ft]")
        lines.append(f"      {params}")
    common = ", ".join(f"{k}={v[0]:g}" for k, v in COMMON_PARAMS.items())
    lines.append(f"  all maneuvers: {common}")
    return "\n".join(lines)


def register(sub) -> None:
    import argparse

    p = sub.add_parser("fly", help="fly a maneuver (node graph by default, or --headless)",
                       description="Fly a maneuver of the library on an aircraft model.",
                       epilog=_maneuver_help(),
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("maneuver", help="maneuver name (see below)")
    add_aircraft_arg(p)
    p.add_argument("--alt-ft", type=float, default=None, help="initial altitude [ft]")
    p.add_argument("--mach", type=float, default=None, help="initial Mach number")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="override a maneuver parameter (repeatable)")
    p.add_argument("--dt", type=float, default=0.01, help="integration step [s] (default 0.01)")
    p.add_argument("--headless", action="store_true", help="fly with the core alone, no ROS")
    p.add_argument("--csv", metavar="FILE", help="write the time history (SI columns)")
    p.add_argument("--json", action="store_true", help="print the outcome as JSON")
    p.add_argument("--bag", metavar="DIR", help="graph mode: record to this bag directory")
    p.add_argument("--realtime", action="store_true", help="graph mode: step on the wall clock")
    p.set_defaults(func=run)


def parse_sets(items: list[str]) -> dict[str, float]:
    out: dict[str, float] = {}
    for item in items:
        if "=" not in item:
            fail(f"--set {item!r}: expected NAME=VALUE")
        name, value = item.split("=", 1)
        out[name.strip()] = parse_value(name.strip(), value)
    return out


def prepare(args):
    """Aircraft and maneuver from the arguments (validated)."""
    ac = get_aircraft(args.aircraft)
    if args.maneuver not in MANEUVERS:
        from agility_sim.errors import UnknownNameError

        raise UnknownNameError("maneuver", args.maneuver, list(MANEUVERS))
    spec = MANEUVERS[args.maneuver]
    mach = check_mach(ac, spec.mach if args.mach is None else args.mach)
    alt_ft = spec.altitude_ft if args.alt_ft is None else args.alt_ft
    check_altitude_ft(alt_ft)
    if not 1e-4 <= args.dt <= 0.1:  # also refuses NaN
        raise InputRangeError("--dt", args.dt, "0.0001..0.1 s")
    man = build_maneuver(args.maneuver, parse_sets(args.set), mach=mach, altitude_ft=alt_ft)
    return ac, man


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
    events = [{"time_s": e.time_s, "step": e.step, "phase": e.phase,
               "event": EVENT_NAMES[e.event], "reason": e.reason} for e in run.events_of(0)]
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
    factor, shown = display_units(units)
    text = "n/a" if value is None or not np.isfinite(value) else f"{value * factor:.5g} {shown}"
    note = "" if m["valid"] and not m["reason"] else f"  [{'' if m['valid'] else 'INVALID: '}" \
        f"{m['reason']}]"
    return f"  {name:<34} {text}{note}"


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


def run(args) -> int:
    ac, man = prepare(args)
    if not args.headless:
        from agility_graph.launcher import fly_graph

        return fly_graph(args, ac, man)
    run_ = fly(man, ac, dt_s=args.dt)
    history = run_.single()
    if args.csv:
        write_csv(args.csv, history)
    summary = run_summary(run_, history)
    if args.json:
        print_json(summary)
    else:
        print_summary(summary)
    return 0 if summary["completed"] else 1


__all__ = ["prepare", "run_summary", "write_csv", "sys"]
