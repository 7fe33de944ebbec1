"""``agility fly``: fly a maneuver, headless (core only) or through the ROS 2 node graph."""

from __future__ import annotations

from agility_sim.errors import InputRangeError, UnknownNameError
from agility_sim.maneuvers import MANEUVERS, build_maneuver, fly
from agility_sim.maneuvers.library import COMMON_PARAMS, parse_value

from agility_graph.cli.common import (
    add_aircraft_arg,
    add_domain_arg,
    check_altitude_ft,
    check_mach,
    check_output_path,
    fail,
    get_aircraft,
    print_json,
)
from agility_graph.cli.summary import print_summary, run_summary, write_csv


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
    add_domain_arg(p)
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
        raise UnknownNameError("maneuver", args.maneuver, list(MANEUVERS))
    spec = MANEUVERS[args.maneuver]
    mach = check_mach(ac, spec.mach if args.mach is None else args.mach)
    alt_ft = spec.altitude_ft if args.alt_ft is None else args.alt_ft
    check_altitude_ft(alt_ft)
    if not 1e-4 <= args.dt <= 0.1:  # also refuses NaN
        raise InputRangeError("--dt", args.dt, "0.0001..0.1 s")
    man = build_maneuver(args.maneuver, parse_sets(args.set), mach=mach, altitude_ft=alt_ft)
    inputs = [args.aircraft]
    if args.csv:
        check_output_path(args.csv, "--csv", inputs)
    if getattr(args, "bag", None) and not args.headless:
        check_output_path(args.bag, "--bag", inputs)
    return ac, man


def run(args) -> int:
    ac, man = prepare(args)
    if not args.headless:
        from agility_graph.cli.graph_runs import fly_graph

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

