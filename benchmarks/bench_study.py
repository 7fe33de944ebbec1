"""Benchmark: the thesis's full parametric matrix (121 runs), headless and through the graph.

Measures, in one run on this machine:

* headless, batched, ``--jobs`` processes: flying + measuring + recording (rosbag2) every
  run; also without bags, which gives the bag-writing cost per run;
* batching: the matrix's largest batch flown as one batch and one run at a time;
* through the node graph (``agility_graph.launcher``, one graph per run, ``--jobs``
  in parallel, each in its own ROS domain): a sample of runs, scaled to the matrix
  (``--graph-full`` flies all 121); the overhead per run is the graph's wall time per run
  minus the headless single-run time of the same runs;
* ``correlate`` over the recorded bags (read, reduce, fit, tables, charts, report).

Steps per second through the graph are compared with the lockstep ceiling (an
rclpy round trip of about 630 us, i.e. about 1,600 steps/s), which is quoted, not
re-measured here. A benchmark, not a test; other load on the machine lowers every number.

Run: ``tools/env.sh python benchmarks/bench_study.py [--jobs N] [--graph-sample N]
[--graph-full] [--skip-graph]``.
"""

from __future__ import annotations

import argparse
import os
import random
import shutil
import tempfile
import time
from pathlib import Path

from agility_metrics.study.driver import run_matrix
from agility_metrics.study.headless import fly_batch, fly_one, group_runs
from agility_metrics.study.matrix import build_matrix
from agility_metrics.study.reduce import load_results
from agility_metrics.study.report import build_report
from agility_sim.aircraft import load_aircraft

ROUND_TRIP_CEILING_STEPS_S = 1600.0  #: lockstep ceiling (one rclpy round trip ~630 us)


def _timed(fn, *a, **kw):
    t0 = time.perf_counter()
    out = fn(*a, **kw)
    return out, time.perf_counter() - t0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--graph-sample", type=int, default=4, help="graph runs to time")
    ap.add_argument("--graph-full", action="store_true", help="fly all 121 through the graph")
    ap.add_argument("--skip-graph", action="store_true")
    args = ap.parse_args()
    specs = build_matrix()
    n = len(specs)
    ac = load_aircraft("f99a")
    work = Path(tempfile.mkdtemp(prefix="bench-study-"))
    print(f"matrix: {n} runs; jobs {args.jobs}; scratch {work}")
    try:
        out, t_bags = _timed(run_matrix, specs, work / "bags", jobs=args.jobs)
        bad = [o for o in out if o.status != "completed"]
        assert not bad, bad
        print(f"headless, batched, with bags: {t_bags:7.1f} s ({t_bags / n * 1e3:6.0f} ms/run)")

        _, t_nobag = _timed(run_matrix, specs, work / "nobags", jobs=args.jobs,
                            write_bags=False)
        print(f"headless, batched, no bags: {t_nobag:7.1f} s ({t_nobag / n * 1e3:6.0f} ms/run)"
              f"; bag writing {max(0.0, t_bags - t_nobag) / n * 1e3:.0f} ms/run (x{args.jobs} "
              "jobs wall)")

        rng = random.Random(1)
        groups = group_runs(specs, 64)
        big = max(groups, key=len)
        _, t_big = _timed(fly_batch, big, ac)
        one = [_timed(fly_one, s, ac)[1] for s in rng.sample(big, min(3, len(big)))]
        t_one = sum(one) / len(one)
        t_all = t_one * len(big)
        print(f"batching: {len(groups)} batches for {n} runs (runs of different weights cannot "
              f"share one); largest batch {len(big)} x {big[0].maneuver}: {t_big:5.2f} s "
              f"batched vs {t_all:5.2f} s one at a time (x{t_all / t_big:.1f})")

        _, t_corr = _timed(lambda: build_report(load_results(work / "bags")[0], work / "out"))
        print(f"correlate (read bags, reduce, tables, charts, report): {t_corr:7.1f} s")

        if not args.skip_graph:
            gspecs = specs if args.graph_full else rng.sample(specs, min(args.graph_sample, n))
            from agility_graph.study_run import fly_spec

            gout, t_graph = _timed(run_matrix, gspecs, work / "graph", jobs=args.jobs,
                                   headless=False, fly_graph=fly_spec)
            ok = [o for o in gout if o.status == "completed"]
            bad = [o for o in gout if o.status != "completed"]
            per_run = sum(o.wall_s for o in ok) / max(1, len(ok))
            steps = 0
            head = 0.0
            for s in gspecs:
                f, dt = _timed(fly_one, s, ac)
                steps += len(f.history["time_s"])
                head += dt
            head /= len(gspecs)
            scale = n / len(gspecs)
            print(f"graph ({len(gspecs)} runs, {len(bad)} failed): {t_graph:7.1f} s wall; "
                  f"{per_run:5.1f} s/run per worker; overhead per run {per_run - head:5.1f} s "
                  f"(headless {head * 1e3:.0f} ms)")
            print(f"graph, full matrix {'(flown)' if args.graph_full else '(scaled)'}: "
                  f"{t_graph * scale:7.0f} s with {args.jobs} jobs; "
                  f"x{t_graph * scale / t_bags:.0f} the headless study")
            sps = steps / max(1e-9, sum(o.wall_s for o in ok))
            print(f"graph steps/s per run: {sps:6.0f} (lockstep ceiling "
                  f"~{ROUND_TRIP_CEILING_STEPS_S:.0f}: {sps / ROUND_TRIP_CEILING_STEPS_S:.2f}; "
                  "includes process start-up and discovery)")
            for o in bad:
                print(f"  failed: {o.run_id}: {o.reason}")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
