"""Benchmark: batch throughput of the point-mass core against JSBSim's F-16 (not a test).

Measures, in one run on this machine:

* ``Simulation.step`` in trajectory-steps per second (aircraft x steps / wall time) for
  batches of 1, 100 and 10,000 F-99As under combat-cycle-like commands: a maximum-g
  (lift- then n_max-limited) turn at full afterburner, with a roll reversal every 2 s,
  from a spread of Machs (0.3-0.9) and altitudes (1-9 km);
* the whole headless maneuver pipeline, ``fly(combat_cycle)`` (pilot laws, triggers,
  outputs every step), for 1 and 1,000 aircraft;
* JSBSim's F-16 (the ``jsbsim`` wheel), trimmed at M 0.6 and 10,000 ft and stepped from
  Python with ``run()``;

and prints every rate as a ratio to JSBSim (the batch's goal is >= 100). ``--goals`` adds
the combat-cycle map at dt 0.01 s and the thesis's full study flown headless, and prints
each goal of the compiled core with its ratio to JSBSim measured in the same run.

Run: ``make bench`` or ``tools/env.sh python benchmarks/bench_core.py [--quick] [--goals]
[--profile]``.
Timings take the best of a few repeats; other load on the machine lowers every number.
"""

from __future__ import annotations

import argparse
import contextlib
import cProfile
import io
import math
import os
import platform
import pstats
import sys
import time

import numpy as np
from agility_sim.aircraft import load_aircraft
from agility_sim.maneuvers import build_maneuver, fly
from agility_sim.sim import Simulation
from agility_sim.state import make_commands

GOAL_RATIO = 100.0


def _best(func, repeats: int) -> float:
    """Best wall time of ``repeats`` calls of ``func`` [s]."""
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - t0)
    return best


class CombatBatch:
    """N F-99As flying a max-g turn at max A/B with a roll reversal every 2 s."""

    def __init__(self, n: int, seed: int = 1991) -> None:
        rng = np.random.default_rng(seed)
        shape = () if n == 1 else (n,)  # one aircraft is a scalar state, as fly() makes it
        self.sim = Simulation(load_aircraft("f99a"))
        self.state0 = self.sim.initial_state(rng.uniform(1000.0, 9000.0, shape),
                                             rng.uniform(0.3, 0.9, shape), load_factor=1.0)
        bank = math.radians(75.0)
        self.cmds = [make_commands(shape, roll_value=s * bank, normal_value=9.0, power_value=1.0)
                     for s in (1.0, -1.0)]

    def run(self, steps: int) -> None:
        sim, state, cmds = self.sim, self.state0, self.cmds
        for k in range(steps):
            state = sim.step(state, cmds[(k // 200) % 2])
        self.final = state


def bench_steps(n: int, steps: int, repeats: int) -> float:
    batch = CombatBatch(n)
    batch.run(2)  # warm up
    return n * steps / _best(lambda: batch.run(steps), repeats)


def bench_fly(n: int, repeats: int) -> tuple[float, int]:
    ac = load_aircraft("f99a")
    man = build_maneuver("combat_cycle")
    rng = np.random.default_rng(7)
    mach = 0.4 if n == 1 else rng.uniform(0.35, 0.6, n)
    alt = 10000.0 if n == 1 else rng.uniform(5000.0, 20000.0, n)
    holder = {}
    # load the kernels of this batch size first (the parallel ones from 16 aircraft)
    fly(build_maneuver("combat_cycle", {"max_time_s": 0.1}), ac, mach=mach, altitude_ft=alt)

    def go():
        holder["run"] = fly(man, ac, mach=mach, altitude_ft=alt)

    t = _best(go, repeats)
    steps = int(np.sum(np.asarray(holder["run"].end_step)))  # trajectory steps flown
    return steps / t, steps


@contextlib.contextmanager
def _quiet_stdout():
    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(devnull)
        os.close(saved)


def bench_jsbsim(steps: int, repeats: int) -> float | None:
    try:
        import jsbsim
    except ImportError:
        return None
    with _quiet_stdout():  # JSBSim prints a banner from C++
        fdm = jsbsim.FGFDMExec(jsbsim.get_default_root_dir())
        fdm.set_debug_level(0)
        fdm.load_model("f16")
    fdm["ic/h-sl-ft"] = 10000.0
    fdm["ic/mach"] = 0.6
    fdm["ic/gamma-deg"] = 0.0
    fdm["ic/psi-true-deg"] = 0.0
    fdm.run_ic()
    fdm["propulsion/set-running"] = -1
    fdm["simulation/do_simple_trim"] = 1  # full trim, straight and level
    for _ in range(100):
        fdm.run()
    run = fdm.run

    def go():
        for _ in range(steps):
            run()

    rate = steps / _best(go, repeats)
    mach = fdm["velocities/mach"]
    if not 0.55 < mach < 0.65:
        print(f"warning: JSBSim F-16 drifted to M {mach:.3f}", file=sys.stderr)
    return rate


def profile_batch(n: int, steps: int) -> str:
    batch = CombatBatch(n)
    batch.run(2)
    prof = cProfile.Profile()
    prof.enable()
    batch.run(steps)
    prof.disable()
    out = io.StringIO()
    pstats.Stats(prof, stream=out).sort_stats("tottime").print_stats(15)
    return out.getvalue()


def bench_map(dt_s: float) -> tuple[float, float, int]:
    """The 25-Mach x 8-altitude combat-cycle map (200 aircraft, one batch) at ``dt_s``:
    (flying time [s], flying plus every run's DT / V/V_c / CCT [s], aircraft-steps)."""
    from agility_metrics.maneuver_metrics import compute_maneuver_metrics, metric_context

    ac = load_aircraft("f99a")
    man = build_maneuver("combat_cycle", {"max_time_s": 60.0})
    mm, aa = np.meshgrid(np.linspace(0.3, 0.9, 25), np.linspace(0.0, 35000.0, 8))
    t0 = time.perf_counter()
    run = fly(man, ac, dt_s, mach=mm.ravel(), altitude_ft=aa.ravel())
    t_fly = time.perf_counter() - t0
    for i in range(mm.size):
        h = run.single(i)
        compute_maneuver_metrics(man.name, h, None, metric_context(ac, man.name, h, man.params))
    return t_fly, time.perf_counter() - t0, int(np.sum(run.end_step))


def bench_study(jobs: int) -> float:
    """Wall time of the thesis's full matrix flown headless, measured and recorded to bags
    (the ``study`` command's flying part) with ``jobs`` processes [s]."""
    import shutil
    import tempfile
    from pathlib import Path

    from agility_metrics.study.driver import run_matrix
    from agility_metrics.study.matrix import build_matrix

    work = Path(tempfile.mkdtemp(prefix="bench-core-study-"))
    try:
        t0 = time.perf_counter()
        out = run_matrix(build_matrix(), work / "bags", jobs=jobs)
        elapsed = time.perf_counter() - t0
    finally:
        shutil.rmtree(work, ignore_errors=True)
    bad = [o for o in out if o.status != "completed"]
    if bad:
        print(f"warning: {len(bad)} study runs did not complete", file=sys.stderr)
    return elapsed


def goals(jsb: float, step1: float, fly1: float, batch: float, reps: int, jobs: int) -> None:
    """The compiled core's goals, each as a ratio to JSBSim measured in this run."""
    t_map, t_map_metrics, map_steps = min(bench_map(0.01) for _ in range(reps))
    t_study = bench_study(jobs)
    t_jsb_100k = 100_000 / jsb
    rows = [
        ("Simulation.step, 1 aircraft", f"{step1:,.0f} steps/s", step1 / jsb, ">= 2 x JSBSim",
         step1 / jsb >= 2.0),
        ("fly(combat_cycle), 1 aircraft", f"{fly1:,.0f} steps/s", fly1 / jsb, ">= 1 x JSBSim",
         fly1 / jsb >= 1.0),
        ("batch of 10,000", f"{batch:,.0f} aircraft-steps/s", batch / jsb, ">= 100 x JSBSim",
         batch / jsb >= 100.0),
        ("200-cycle map, dt 0.01 s (flying)", f"{t_map:.2f} s",
         (map_steps / t_map) / jsb, "< 0.5 s", t_map < 0.5),
        ("  the same with every run's metrics", f"{t_map_metrics:.2f} s",
         (map_steps / t_map_metrics) / jsb, "", None),
        (f"thesis study headless, bags, {jobs} jobs", f"{t_study:.1f} s",
         t_study / t_jsb_100k, "<= 10 x 100k JSBSim steps", t_study <= 10 * t_jsb_100k),
    ]
    print(f"\ngoals (JSBSim F-16 {jsb:,.0f} steps/s in this run; 100k steps "
          f"{t_jsb_100k:.2f} s). The map's ratio is its aircraft-steps/s to JSBSim's steps/s; "
          "the study's is its time over 100k JSBSim steps.")
    w = max(len(r[0]) for r in rows) + 2
    for name, value, ratio, goal, met in rows:
        verdict = "" if met is None else ("met" if met else "NOT met")
        print(f"{name:<{w}}{value:>26}{ratio:>9.2f} x   {goal:<28}{verdict}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer steps and repeats")
    ap.add_argument("--profile", action="store_true",
                    help="also print a cProfile of the 10,000-aircraft batch")
    ap.add_argument("--goals", action="store_true",
                    help="also the map at dt 0.01 s and the thesis study (minutes): every "
                         "goal of the compiled core as a ratio to JSBSim")
    ap.add_argument("--jobs", type=int, default=1, help="study processes for --goals")
    args = ap.parse_args(argv)
    reps = 2 if args.quick else 3
    scale = 0.25 if args.quick else 1.0

    print(f"agility core benchmark - Python {platform.python_version()}, numpy "
          f"{np.__version__}, {platform.machine()}, load average "
          f"{os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    rows = []
    for n, steps in ((1, 2000), (100, 1000), (10_000, 100)):
        rows.append((f"Simulation.step, batch {n:>6,}", bench_steps(n, max(10, int(steps * scale)),
                                                                   reps)))
    fly1, _ = bench_fly(1, reps)
    fly_n, _ = bench_fly(1000 if not args.quick else 200, 1 if args.quick else 2)
    rows.append(("fly(combat_cycle), 1 aircraft", fly1))
    rows.append((f"fly(combat_cycle), {1000 if not args.quick else 200:,} aircraft", fly_n))
    jsb = bench_jsbsim(int(20000 * scale), reps)

    width = max(len(r[0]) for r in rows) + 2
    print(f"{'':<{width}}{'trajectory-steps/s':>20}{'x JSBSim':>10}")
    for name, rate in rows:
        ratio = f"{rate / jsb:10.2f}" if jsb else f"{'-':>10}"
        print(f"{name:<{width}}{rate:>20,.0f}{ratio}")
    if jsb is None:
        print("JSBSim: not installed (pip package 'jsbsim'); no ratio")
        return 0
    print(f"{'JSBSim F-16, trimmed M 0.6 / 10,000 ft':<{width}}{jsb:>20,.0f}{1.0:10.2f}")
    ratio = rows[2][1] / jsb
    verdict = "meets" if ratio >= GOAL_RATIO else "does not meet"
    print(f"batch 10,000 / JSBSim = {ratio:.1f}x: {verdict} the goal of {GOAL_RATIO:.0f}x")
    if args.goals:
        goals(jsb, rows[0][1], rows[3][1], rows[2][1], reps, args.jobs)
    if args.profile:
        print(profile_batch(10_000, 20))
    return 0


if __name__ == "__main__":
    sys.exit(main())
