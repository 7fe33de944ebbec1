"""``agility compare``: several aircraft's agility charts overlaid, metrics side by side."""

from __future__ import annotations

import math
import sys

from agility_sim.errors import InputRangeError

from agility_graph.cli.common import get_aircraft


def register(sub) -> None:
    p = sub.add_parser("compare", help="overlay the agility charts of several aircraft",
                       description="The E-M doghouse (ITR, STR), Kalviste DT of the combat "
                                   "cycle, Eidetics TA, Herbst turn agility and McAtee's 1-g "
                                   "acceleration of several aircraft against Mach on one sheet "
                                   "(compare.png, numbers in compare.csv), and a table of the "
                                   "point metrics side by side (compare_table.md/.csv).")
    p.add_argument("aircraft", nargs="+", metavar="AIRCRAFT",
                   help="bundled aircraft names (f99a, f16, f15, t38, f4n, a4) or YAML paths")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory")
    p.add_argument("--alt-ft", type=float, default=10000.0,
                   help="altitude of the charts [ft] (default 10000)")
    p.add_argument("--mach", type=float, default=0.6,
                   help="Mach number of the side-by-side table (default 0.6)")
    p.add_argument("--no-trajectories", action="store_true",
                   help="skip the flown (Kalviste DT) panel")
    p.set_defaults(func=run)


def run(args) -> int:
    from agility_metrics.compare import compare

    if not (math.isfinite(args.alt_ft) and 0.0 <= args.alt_ft <= 60000.0):
        raise InputRangeError("--alt-ft", args.alt_ft, "0..60000 ft")
    if not (math.isfinite(args.mach) and 0.05 <= args.mach <= 3.0):
        raise InputRangeError("--mach", args.mach, "0.05..3")
    acs = [get_aircraft(a) for a in args.aircraft]
    for path in compare(acs, args.out, args.alt_ft, table_mach=args.mach,
                        trajectories=not args.no_trajectories):
        sys.stdout.write(f"{path}\n")
    return 0
