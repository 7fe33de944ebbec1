"""``agility reduce``: bags or CSV time histories in, test points, metrics and flags out."""

from __future__ import annotations

import argparse
import math
import sys

from agility_metrics.display import display, label

from agility_graph.cli.common import check_output_path, fail, print_json

EPILOG = """examples:
  agility reduce bags/reference/run                      # a bag of this project
  agility reduce run.csv --report out/reduction          # ./agility fly --csv output
  agility reduce legacy.csv --channels MAP.yaml --json   # a foreign CSV through a map
  agility reduce foreign_bag/ --channels MAP.yaml        # a foreign rosbag2/MCAP bag

Channel maps: see agility_metrics/reduction/channel_map.py and reduction/examples/.
Exit codes: 0 reduced (flags and invalid metrics are part of the result), 2 nothing readable
or bad arguments."""


def register(sub) -> None:
    p = sub.add_parser("reduce", help="reduce bags or CSV time histories into test points",
                       description="Find the test points in recorded data (no maneuver events "
                                   "needed), compute every metric that applies with its "
                                   "validity and reason, and write a report.",
                       epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("inputs", nargs="+", metavar="BAG_OR_CSV",
                   help="rosbag2 directories, .mcap/.db3 files or CSV files")
    p.add_argument("--channels", metavar="MAP.yaml",
                   help="channel map for foreign topics/columns and their units")
    p.add_argument("--aircraft", help="aircraft model (bundled name or YAML path; default: the "
                                      "map's, the bag's recorded one, else f99a)")
    p.add_argument("--report", metavar="DIR", help="write index.html, CSV and JSON tables here")
    p.add_argument("--no-plots", action="store_true", help="report without PNG plots")
    p.add_argument("--json", action="store_true", help="print the reduction as JSON (SI)")
    p.add_argument("--smooth", choices=("auto", "on", "off"), default="auto",
                   help="smoothing of noisy channels (default auto: only if the record is noisy)")
    p.add_argument("--smooth-window", type=float, default=0.5, metavar="S",
                   help="Savitzky-Golay window [s] (default 0.5)")
    p.add_argument("--min-rate", type=float, default=19.5, metavar="HZ",
                   help="lowest acceptable sample rate [Hz] (default 19.5: 20 Hz, with jitter)")
    p.set_defaults(func=run)


def _options(args):
    from agility_metrics.reduction import ReduceOptions, load_channel_map
    from agility_metrics.reduction.derive import Conditioning

    if not (math.isfinite(args.smooth_window) and 0.05 <= args.smooth_window <= 10.0):
        fail(f"--smooth-window {args.smooth_window}: allowed 0.05..10 s")
    if not (math.isfinite(args.min_rate) and 0.0 <= args.min_rate <= 10000.0):
        fail(f"--min-rate {args.min_rate}: allowed 0..10000 Hz")
    if args.report:
        check_output_path(args.report, "--report",
                          [*args.inputs, args.channels, args.aircraft])
    cmap = load_channel_map(args.channels) if args.channels else None
    cond = Conditioning(smooth=args.smooth, smooth_window_s=args.smooth_window)
    return ReduceOptions(channel_map=cmap, aircraft=args.aircraft, conditioning=cond,
                         min_rate_hz=args.min_rate, keep_history=bool(args.report))


def print_text(red) -> None:
    for inp in red.inputs:
        if inp.error:
            print(f"{inp.path}: NOT REDUCED: {inp.error}")
            continue
        q = inp.quality
        print(f"{inp.path}: {inp.kind}, map '{inp.map_name}', aircraft {inp.aircraft}, "
              f"{q.rate_hz:.1f} Hz, {len(inp.segments)} record(s), "
              f"{len(inp.test_points)} test point(s)")
        for issue in inp.issues:
            print(f"  ! {issue}")
        for tp in inp.test_points:
            p = tp.point
            print(f"  {tp.id} {p.maneuver}  {p.start_s:.2f}-{p.end_s:.2f} s  "
                  f"M {p.info.get('mach', math.nan):.3f}")
            for f in tp.flags:
                print(f"      flag: {f}")
            for c in tp.crosscheck:
                print(f"      events: {c}")
            for m in tp.metrics.values():
                dv, du = display(m.name, m.value, m.units)
                state = "valid" if m.valid else "INVALID"
                live = tp.live.get(m.name)
                extra = f"  [live: {live['agreement']}]" if live else ""
                val = f"{dv:.5g} {du}" if math.isfinite(dv) else "-"
                why = f"  ({m.reason})" if m.reason else ""
                print(f"      {label(m.name):34s} {val:>22s}  {state}{why}{extra}")


def run(args) -> int:
    from agility_metrics.reduction import reduce_inputs
    from agility_metrics.reduction.tables import reduction_dict

    options = _options(args)
    red = reduce_inputs(args.inputs, options)
    for inp in red.inputs:
        if inp.error:
            sys.stderr.write(f"agility reduce: warning: {inp.error}\n")
    if args.report:
        from agility_metrics.reduction.report import write_report

        index = write_report(red, args.report, plots=not args.no_plots)
        if not args.json:
            print(f"report: {index}")
    if args.json:
        print_json(reduction_dict(red))
    else:
        print_text(red)
    return 0
