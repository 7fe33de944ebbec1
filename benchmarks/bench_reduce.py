"""Benchmark: data-reduction throughput against rosbags reading the same bag (not a test).

Measures, in one run, on one bag (the whole F-99A card - combat cycle, loaded roll, power
transition, pitch capture, vertical loop, scissors, max accel, level turn - recorded as the
graph records it, repeated ``--repeat`` times):

* rosbags: ``AnyReader`` opening the bag, iterating every message and deserialising it
  (``reader.deserialize``), in messages/s - the reference rate;
* ``./agility reduce`` without a report: read, decode, clean, segment, condition, detect
  every test point, compute every metric and cross-check against the events and live
  metrics, in messages/s of the same bag;
* for information: the same with the HTML/PNG/CSV/JSON report, and the reduction's own raw
  MCAP scan and columnar decode rates.

Goal: reduce at >= 50 % of the rosbags rate. Timings are the best of a few repeats; other
load on the machine lowers every number.

Run: ``tools/env.sh python benchmarks/bench_reduce.py [--repeat N] [--quick]``.
"""

from __future__ import annotations

import argparse
import platform
import sys
import tempfile
import time
from pathlib import Path

GOAL = 0.5
CARD = ("combat_cycle", "loaded_roll", "power_transition", "pitch_capture", "vertical_loop",
        "scissors", "max_accel", "level_turn")


def _best(func, repeats: int) -> float:
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - t0)
    return best


def make_bag(path: Path, repeat: int) -> tuple[Path, int]:
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
    from support import synth  # the test fixtures' synthetic bags

    runs = [(n, *synth.flight(n)) for n in CARD] * repeat
    msgs = synth.project_messages(runs)
    synth.write_messages(path, msgs, chunk_bytes=64 * 1024)
    return path, len(msgs)


def rosbags_read(path: Path) -> int:
    from rosbags.highlevel import AnyReader

    n = 0
    with AnyReader([path]) as reader:
        for conn, _, raw in reader.messages():
            reader.deserialize(raw, conn.msgtype)
            n += 1
    return n


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3, help="card repetitions in the bag")
    ap.add_argument("--runs", type=int, default=3, help="timing repeats (best is kept)")
    ap.add_argument("--quick", action="store_true", help="one card, one timing run")
    args = ap.parse_args(argv)
    if args.quick:
        args.repeat, args.runs = 1, 1

    from agility_metrics.bag.columns import decode_columns
    from agility_metrics.bag.storage import read_bag
    from agility_metrics.bag.topics import STATE
    from agility_metrics.reduction import ReduceOptions, reduce_inputs
    from agility_metrics.reduction.report import write_report
    from agility_sim.channels import CHANNELS

    print(f"bench_reduce: {platform.processor() or platform.machine()}, "
          f"Python {sys.version.split()[0]}")
    with tempfile.TemporaryDirectory() as d:
        bag, n = make_bag(Path(d) / "card", args.repeat)
        size = sum(f.stat().st_size for f in bag.iterdir())
        print(f"bag: {len(CARD) * args.repeat} maneuvers, {n} messages, {size / 1e6:.1f} MB")
        assert rosbags_read(bag) == n

        t_ros = _best(lambda: rosbags_read(bag), args.runs)
        opts = ReduceOptions(keep_history=False)
        red = reduce_inputs([bag], opts)
        tps = len(red.inputs[0].test_points)
        t_red = _best(lambda: reduce_inputs([bag], opts), args.runs)
        out = Path(d) / "report"
        t_rep = _best(lambda: write_report(reduce_inputs([bag]), out), 1)

        def scan_decode():
            b = read_bag(bag)
            t = b.topics[STATE.name]
            decode_columns(b.fielddefs, t.msgtype, t.raws, [*CHANNELS, "header.stamp"])

        t_scan = _best(lambda: read_bag(bag), args.runs)
        t_dec = _best(scan_decode, args.runs)

    r_ros, r_red = n / t_ros, n / t_red
    ratio = r_red / r_ros
    print(f"rosbags AnyReader read + deserialise : {r_ros:12,.0f} msg/s  ({t_ros * 1e3:7.1f} ms)")
    print(f"reduce (no report), {tps:3d} test points : {r_red:12,.0f} msg/s  "
          f"({t_red * 1e3:7.1f} ms)")
    print(f"reduce + HTML/PNG/CSV/JSON report    : {n / t_rep:12,.0f} msg/s  "
          f"({t_rep * 1e3:7.1f} ms)")
    print(f"  reduction's MCAP scan              : {n / t_scan:12,.0f} msg/s")
    print(f"  scan + columnar decode of the state: {n / t_dec:12,.0f} msg/s")
    verdict = "meets" if ratio >= GOAL else "MISSES"
    print(f"ratio reduce / rosbags = {ratio:.2f} ({verdict} the goal of >= {GOAL:.2f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
