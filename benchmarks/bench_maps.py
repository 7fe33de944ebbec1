"""Benchmark: a 25-Mach x 8-altitude DT / V/V_c / CCT map (200 combat cycles).

Flies the map once as one batch (the batch core) and once aircraft by aircraft, in the same
run, at the envelope maps' integration step (MAP_DT_S, 0.02 s), and prints both times and
their ratio, and the batch at the flights' 0.01 s for reference. Goals: at least 20x
from batching and under 5 s for the batch on a 2-core machine. A benchmark, not a test.

The one-at-a-time pass takes minutes, so by default it flies an evenly spread sample of
the grid and scales its mean time to 200 (printed as such); ``--full`` flies all 200.
Both passes reduce every run with compute_maneuver_metrics, and the sampled single runs are
checked against their batch members (DT, V/V_c, CCT identical to 1e-9).

This machine's speed drifts by tens of percent from minute to minute (shared cores), so the
batch is timed as the best of ``--repeats`` passes. The JSBSim F-16 anchor (the project's
reference rate: about 56,000 steps/s on this machine kind) is measured in the same run,
and the batch's aircraft-steps per second of flying (each aircraft counted to its own end;
the 0.02-s steps of the map against JSBSim's own steps, so a ratio of steps, not of
simulated time) are given as a ratio to it.

Run: ``tools/env.sh python benchmarks/bench_maps.py [--full] [--sample N] [--repeats N]``.
"""

from __future__ import annotations

import argparse
import math
import os
import time

import numpy as np
from agility_metrics.envelope.trajectory_charts import MAP_DT_S
from agility_metrics.maneuver_metrics import compute_maneuver_metrics, metric_context
from agility_sim.aircraft import load_aircraft
from agility_sim.maneuvers import build_maneuver, fly
from bench_core import bench_jsbsim

MACHS = np.linspace(0.3, 0.9, 25)
ALTS_FT = np.linspace(0.0, 35000.0, 8)
KEYS = ("dt_m_s", "v_over_vc", "combat_cycle_time_s")
ANCHOR_JSBSIM_STEPS_S = 56_000.0  #: the reference JSBSim F-16 rate on this machine kind


def reduce(ac, man, h) -> tuple[float, ...]:
    m = compute_maneuver_metrics(man.name, h, None, metric_context(ac, man.name, h, man.params))
    return tuple(m[k].value for k in KEYS)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--full", action="store_true", help="fly all 200 one at a time")
    ap.add_argument("--sample", type=int, default=16, help="single runs to time (default 16)")
    ap.add_argument("--repeats", type=int, default=3,
                    help="batched passes; the best is reported (default 3)")
    args = ap.parse_args()
    if args.sample < 1 or args.repeats < 1:
        ap.error("--sample and --repeats must be at least 1")
    ac = load_aircraft("f99a")
    man = build_maneuver("combat_cycle", {"max_time_s": 60.0})
    mm, aa = np.meshgrid(MACHS, ALTS_FT)
    mach, alt = mm.ravel(), aa.ravel()
    n = mach.size

    passes = []  # (total, fly) per batched pass
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        run = fly(man, ac, MAP_DT_S, mach=mach, altitude_ft=alt)
        t_fly = time.perf_counter() - t0
        batch = [reduce(ac, man, run.single(i)) for i in range(n)]
        passes.append((time.perf_counter() - t0, t_fly))
    t_batch, t_fly = min(passes)
    steps = run.history["time_s"].shape[0]
    flown = int(np.sum(run.end_step))  # aircraft-steps to each aircraft's own end

    idx = np.arange(n) if args.full else np.unique(np.linspace(0, n - 1, args.sample).astype(int))
    t0 = time.perf_counter()
    for i in idx:
        single = fly(man, ac, MAP_DT_S, mach=float(mach[i]), altitude_ft=float(alt[i]))
        one = reduce(ac, man, single.single())
        for a, b in zip(one, batch[i], strict=True):
            assert (math.isnan(a) and math.isnan(b)) or math.isclose(a, b, rel_tol=1e-9), (i, a, b)
    t_single = (time.perf_counter() - t0) * n / idx.size

    t0 = time.perf_counter()
    fine = fly(man, ac, 0.01, mach=mach, altitude_ft=alt)
    fine_rows = [reduce(ac, man, fine.single(i)) for i in range(n)]
    t_fine = time.perf_counter() - t0
    dev = max((abs(a / b - 1.0) for ra, rb in zip(batch, fine_rows, strict=True)
               for a, b in zip(ra, rb, strict=True) if math.isfinite(a) and math.isfinite(b)),
              default=math.nan)

    jsb = bench_jsbsim(20_000, 3)
    valid = sum(all(math.isfinite(v) for v in row) for row in batch)
    print(f"map: {MACHS.size} Mach x {ALTS_FT.size} altitudes = {n} combat cycles "
          f"({valid} with DT, V/Vc and CCT), {steps} steps of the longest, {os.cpu_count()} cores")
    spread = ", ".join(f"{p[0]:.2f}" for p in passes)
    print(f"batched:       {t_batch:7.2f} s  (best of {spread} s; dt {MAP_DT_S} s; fly "
          f"{t_fly:.2f} s + metrics {t_batch - t_fly:.2f} s)")
    label = "all 200" if args.full else f"{idx.size} flown, scaled to {n}"
    print(f"one at a time: {t_single:7.2f} s  ({label})")
    print(f"ratio:         {t_single / t_batch:7.1f} x   (goals: >= 20 x, batch < 5 s)")
    if jsb is None:
        print("JSBSim: not installed (pip package 'jsbsim'); no anchor")
    else:
        rate = flown / t_fly
        speed = jsb / ANCHOR_JSBSIM_STEPS_S
        print(f"anchor:        JSBSim F-16 {jsb:,.0f} steps/s ({speed:.2f} x "
              f"the reference {ANCHOR_JSBSIM_STEPS_S:,.0f}); the batch flies {rate:,.0f} "
              f"aircraft-steps/s = {rate / jsb:.2f} x JSBSim")
    print(f"at dt 0.01 s:  {t_fine:7.2f} s batched; DT, V/Vc, CCT differ from the "
          f"{MAP_DT_S} s map by {100 * dev:.2f} % at most")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
