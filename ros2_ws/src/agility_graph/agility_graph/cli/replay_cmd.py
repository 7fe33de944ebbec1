"""``agility replay BAG``: replay a recorded run through the player and the metric nodes,
and print the recomputed metrics (the same ``metrics`` object as ``fly --json``)."""

from __future__ import annotations

import math
import sys
from pathlib import Path

from agility_graph.cli.common import add_domain_arg, fail, graph_domain, print_json
from agility_graph.cli.summary import print_summary


def register(sub) -> None:
    p = sub.add_parser("replay", help="replay a bag through the node graph; recompute metrics",
                       description="Replay a rosbag2 bag of a graph run on the same topics "
                                   "(player node) and recompute its metrics live with the "
                                   "metric nodes.")
    p.add_argument("bag", help="bag directory (metadata.yaml + .mcap) or .mcap file")
    p.add_argument("--rate", type=float, default=0.0,
                   help="timing: 1 = as recorded, 2 = twice as fast, 0 = as fast as the "
                        "subscribers take it (default 0)")
    p.add_argument("--recover", action="store_true",
                   help="read a truncated bag (recorder killed) up to its last complete chunk")
    p.add_argument("--json", action="store_true", help="print the outcome as JSON")
    add_domain_arg(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from agility_metrics.bag import open_bag

    from agility_graph.cli.graph_runs import (
        exit_code,
        print_metrics_line,
        run_graph,
        run_summaries,
    )
    from agility_graph.launcher import replay, replayable

    domain = graph_domain(args)
    if not (math.isfinite(args.rate) and 0.0 <= args.rate <= 1000.0):
        fail(f"--rate={args.rate!r} is out of range; allowed: 0 (as fast as possible) .. 1000")
    bag = Path(args.bag)
    b = open_bag(bag, recover=args.recover)  # BagError: one line, exit 2
    info = b.run_info()
    if not info or "maneuvers" not in info:
        fail(f"{bag}: no run description (/agility/run_info): not a bag of an agility run")
    n = replayable(b)
    if not n:
        fail(f"{bag}: no complete maneuver in the bag" if not b.recovered else
             f"{bag}: no state recorded before the cut ({b.cut})")
    if b.recovered:  # say where the data ends and what was skipped
        where = "; ".join(x for x in (b.cut and f"cut: {b.cut}",
                                      b.damaged and f"damaged, skipped: {'; '.join(b.damaged)}")
                          if x)
        sys.stderr.write(f"agility: recovered {bag}: {where}; replaying what was recorded\n")
    if not args.json:
        print(f"replaying {bag} ({n} maneuver(s), rate {args.rate:g}"
              f"{', recovered' if b.recovered else ''})", flush=True)

    result = run_graph(lambda: replay(bag, rate=args.rate, recover=args.recover,
                                      quiet=bool(args.json),
                                      on_metrics=None if args.json else print_metrics_line,
                                      domain_id=domain))
    if result.interrupted:
        return exit_code(result)
    summaries = run_summaries(b, result)
    summaries = [s for s in summaries if s["maneuver_index"] in result.arrays]
    if args.json:
        print_json(summaries[0] if len(summaries) == 1 else {"maneuvers": summaries})
    else:
        for s in summaries:
            print_summary(s)
    return 0 if result.ok else 1
