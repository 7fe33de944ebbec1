"""``agility envelope``: the thesis's agility charts for an aircraft (PNG + CSV each)."""

from __future__ import annotations

import sys

from agility_metrics.grids import DEFAULT_ALT_FT, DEFAULT_MACH

from agility_graph.cli.common import add_aircraft_arg, check_output_path, get_aircraft


def register(sub) -> None:
    p = sub.add_parser("envelope", help="draw the agility charts (Herbst, Eidetics, Kalviste, "
                                        "McAtee) over an altitude-Mach grid",
                       description="Draw the thesis's chart formats (Figs. 36-49) for an "
                                   "aircraft: Herbst agility vs Mach, torsional and axial "
                                   "agility maps, the Kalviste DT/V-Vc/CCT maps (one batched "
                                   "flight over the grid), McAtee's 1-g acceleration map and "
                                   "doghouse. Each chart is a PNG with its numbers in a CSV.")
    add_aircraft_arg(p)
    p.add_argument("--out", required=True, metavar="DIR", help="output directory")
    p.add_argument("--alt-ft", type=float, nargs="+", default=list(DEFAULT_ALT_FT),
                   metavar="FT", help="grid altitudes [ft] (default 0 to 40,000 by 5,000)")
    p.add_argument("--mach", type=float, nargs="+", default=list(DEFAULT_MACH),
                   metavar="M", help="grid Mach numbers (default 0.2 to 0.9 by 0.05)")
    p.add_argument("--ref-alt-ft", type=float, default=10000.0,
                   help="altitude of the charts against Mach [ft] (default 10000)")
    p.add_argument("--no-trajectories", action="store_true",
                   help="skip the flown (Kalviste) charts")
    p.add_argument("--controls", choices=("aircraft", "thesis"), default="aircraft",
                   help="fly the Kalviste turns at the aircraft's roll and g-onset limits "
                        "(default) or without control-rate limits, as the thesis did")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def run(args) -> int:
    from agility_metrics.envelope import make_envelope

    ac = get_aircraft(args.aircraft)
    check_output_path(args.out, "--out", [args.aircraft])
    paths = make_envelope(ac, args.out, args.alt_ft, args.mach, args.ref_alt_ft,
                          trajectories=not args.no_trajectories, progress=not args.quiet,
                          controls=args.controls)
    for p in paths:
        sys.stdout.write(f"{p}\n")
    return 0
