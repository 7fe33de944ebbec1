"""``agility aircraft``: list the aircraft, import a JSBSim model as an aircraft file."""

from __future__ import annotations

import sys

from agility_sim.aircraft import BUNDLED_DIR, load_aircraft
from agility_sim.errors import InputRangeError

from agility_graph.cli.common import print_json


def register(sub) -> None:
    p = sub.add_parser("aircraft", help="list aircraft; import JSBSim models as aircraft files",
                       description="Aircraft files: the bundled ones (--aircraft NAME) and the "
                                   "JSBSim models that can be imported as point-mass files by "
                                   "solving and flying JSBSim itself.")
    s = p.add_subparsers(dest="aircraft_command", metavar="ACTION")
    lp = s.add_parser("list", help="bundled aircraft and importable JSBSim models",
                      description="List the bundled aircraft files and the JSBSim models of "
                                  "the installed jsbsim wheel that import-jsbsim accepts.")
    lp.set_defaults(func=run_list)
    ip = s.add_parser("import-jsbsim", help="solve and fly a JSBSim model into an aircraft file",
                      description="Solve JSBSim's steady pull-ups over Mach x altitude x load "
                                  "factor to each condition's lift limit, run its engines over "
                                  "Mach x altitude at idle, MIL and maximum power (afterburner "
                                  "where the model has one), fly step inputs for its limits, "
                                  "and write the point-mass aircraft file with its provenance "
                                  "(JSBSim version, grid, residuals, how each lift limit was "
                                  "found, every condition without a steady pull-up).")
    ip.add_argument("model", help="JSBSim model name (f16, f15, t38, F4N, A4, ...) or a path "
                                  "to a JSBSim aircraft directory or XML file")
    ip.add_argument("--out", required=True, metavar="FILE", help="aircraft YAML to write")
    ip.add_argument("--quiet", action="store_true", help="no progress lines")
    ip.set_defaults(func=run_import)
    vp = s.add_parser("validate-jsbsim",
                      help="compare an imported aircraft with the JSBSim model it came from",
                      description="Solve the JSBSim model an aircraft file was imported from "
                                  "and compare its sustained and instantaneous turns, P_s at "
                                  "1 g and at half the sustained load factor, 1-g acceleration "
                                  "and maximum level Mach with the file's point-mass values.")
    vp.add_argument("aircraft", help="bundled aircraft (f16, f15, t38, f4n, a4) or an imported "
                                     "YAML file")
    vp.add_argument("--mach", type=float, nargs="+", default=[0.4, 0.6, 0.8, 0.9],
                    metavar="M", help="Mach numbers (default 0.4 0.6 0.8 0.9)")
    vp.add_argument("--alt-ft", type=float, nargs="+", default=[10000.0, 20000.0],
                    metavar="FT", help="altitudes [ft] (default 10000 20000)")
    vp.add_argument("--max-mach-alt-ft", type=float, default=10000.0,
                    help="altitude of the maximum level Mach [ft] (default 10000; "
                         "negative: skip)")
    vp.add_argument("--json", action="store_true", help="print the rows as JSON")
    vp.set_defaults(func=run_validate)
    p.set_defaults(func=lambda args: (p.print_help(), 0)[1])


def run_list(args) -> int:
    rows = []
    for path in sorted(BUNDLED_DIR.glob("*.yaml")):
        ac = load_aircraft(path.stem)
        rows.append((path.stem, ac.name, "bundled"))
    try:
        from agility_metrics.jsbsim_import.fdm import importable_models
        models = importable_models()
    except ImportError:
        models = []
    bundled = {r[0] for r in rows}
    for m in models:
        if m.lower() not in bundled:
            rows.append((m, "JSBSim model", "importable: aircraft import-jsbsim " + m))
    width = max(len(r[0]) for r in rows)
    for name, title, what in rows:
        sys.stdout.write(f"{name:<{width}}  {title:<28}  {what}\n")
    return 0


def run_import(args) -> int:
    from agility_metrics.jsbsim_import.build import import_model, write_aircraft

    say = None if args.quiet else (lambda msg: sys.stderr.write(msg + "\n"))
    mapping, summary = import_model(args.model, say)
    path = write_aircraft(mapping, args.out)
    sys.stdout.write(f"{path}: {summary['model']} imported in {summary['seconds']:.1f} s; "
                     f"grid {summary['trims_tried']} pull-ups tried, "
                     f"{summary['trims_accepted']} solved, {summary['not_trimmed']} "
                     f"conditions without one (listed in the file); {summary['thrust_points']} "
                     f"engine points; {summary['machs']} Mach numbers fitted\n")
    return 0


def run_validate(args) -> int:
    import math

    import yaml
    from agility_metrics.jsbsim_import.fdm import ImportFailure, Model
    from agility_metrics.jsbsim_import.validate import markdown, validate

    ac = load_aircraft(args.aircraft)
    prov = (yaml.safe_load(ac.text) or {}).get("jsbsim") if ac.text else None
    if not isinstance(prov, dict) or "model" not in prov:
        raise ImportFailure(f"{ac.source}: no 'jsbsim' provenance section; only imported "
                            "aircraft can be validated against JSBSim")
    for m in args.mach:
        if not (math.isfinite(m) and 0.1 <= m < ac.mach_max):
            raise InputRangeError("--mach", m, f"0.1..{ac.mach_max:g}")
    for h in args.alt_ft:
        if not (math.isfinite(h) and 0.0 <= h <= 50000.0):
            raise InputRangeError("--alt-ft", h, "0..50000 ft")
    model = Model(prov.get("model_path") if not str(prov.get("model_path", "")).startswith(
        "jsbsim/") else prov["model"])
    rows = validate(model, ac, tuple(args.mach), tuple(args.alt_ft),
                    args.max_mach_alt_ft if args.max_mach_alt_ft >= 0 else None)
    if args.json:
        print_json(rows)
    else:
        sys.stdout.write(markdown(rows))
    return 0
