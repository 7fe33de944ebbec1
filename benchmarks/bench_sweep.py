"""Benchmark: design-space sweeps on a Dask LocalCluster.

Measures, in one run on this machine:

* ``--designs`` (default 10,000) combat-cycle designs (Latin hypercube over thrust, wing
  area, weight and C_Lmax; point metrics too) on a LocalCluster of 1 and of 2 worker
  processes: designs/s, and the scaling 2 workers / 1 worker (ideal 2x on two idle cores);
* the serial run of one partition of the same designs in this process, just before each
  cluster run, the anchor the cluster's rate is scaled by (cluster over serial designs/s);
* ``--sobol`` base samples of a Sobol design over C_Lmax and n_max (the combat cycle and
  the point metrics; every design its own pair of scales), flown serially: designs/s,
  against the same design over thrust and wing area (the core's own per-aircraft scales);
* the thesis's study as a sweep (the bundled ``thesis`` spec: 29 designs, each trajectory
  flown for the variations of its tables) on 2 workers against the current headless
  ``study`` matrix (121 runs, records only, 2 jobs): wall times and their ratio.

A benchmark, not a test: ratios, no asserted times; other load on the machine lowers
every number (each line says the load average when it was measured).

Run: ``tools/env.sh python benchmarks/bench_sweep.py [--designs N] [--batch N]
[--sobol N] [--skip-study]``.
"""

from __future__ import annotations

import argparse
import os
import shutil
import tempfile
import time
from pathlib import Path

from agility_metrics.sweep.run import local_client, read_table, run_sweep
from agility_metrics.sweep.spec import load_spec, parse_spec


def combat_cycle_spec(designs: int, batch: int):
    return parse_spec({
        "name": "bench_combat_cycle", "aircraft": ["f99a"],
        "condition": {"mach": 0.5, "altitude_ft": 10000},
        "maneuvers": [{"name": "combat_cycle",
                       "params": {"roll_rate_scale": 10, "g_onset_scale": 10}}],
        "point_metrics": "all",
        "parameters": [{"name": n, "range": [0.9, 1.1]} for n in
                       ("thrust_scale", "wing_area_scale", "weight_scale", "cl_max_scale")],
        "design": {"method": "latin_hypercube", "samples": designs, "seed": 1},
        "run": {"batch_size": batch},
    }, "bench")


def sobol_spec(samples: int, batch: int, names=("cl_max_scale", "n_max_scale")):
    """A Sobol design over two scale factors (default C_Lmax and n_max: every design its
    own pair of scales): the combat cycle and the point metrics."""
    return parse_spec({
        "name": "bench_sobol_cl_n", "aircraft": ["f99a"],
        "condition": {"mach": 0.5, "altitude_ft": 10000},
        "maneuvers": [{"name": "combat_cycle",
                       "params": {"roll_rate_scale": 10, "g_onset_scale": 10}}],
        "point_metrics": "all",
        "parameters": [{"name": n, "range": [0.8, 1.2]} for n in names],
        "design": {"method": "sobol", "samples": samples, "seed": 1},
        "run": {"batch_size": batch},
    }, "bench")


def _load() -> str:
    return f"load {os.getloadavg()[0]:.1f}"


def _on_cluster(spec, out: Path, workers: int) -> tuple[float, float]:
    """(designs/s of the sweep alone, wall including the cluster's start) on ``workers``."""
    t0 = time.perf_counter()
    client = local_client(workers)
    try:
        client.run(lambda: __import__("agility_metrics.sweep.tasks"))  # warm imports
        res = run_sweep(spec, out, client=client, progress=False)
    finally:
        cluster = client.cluster
        client.close()
        cluster.close()
    assert not res.failed, res.failed
    return res.rate, time.perf_counter() - t0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--designs", type=int, default=10_000, help="0: the study comparison only")
    ap.add_argument("--batch", type=int, default=250, help="designs per task")
    ap.add_argument("--skip-study", action="store_true")
    ap.add_argument("--sobol", type=int, default=64,
                    help="Sobol base samples over C_Lmax and n_max, flown serially (0: skip)")
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="bench-sweep-"))
    try:
        if args.sobol > 0:
            _sobol(args, work)
        if args.designs > 0:
            _designs(args, work)
        if not args.skip_study:
            _study(work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 0


def _designs(args, work: Path) -> None:
    spec = combat_cycle_spec(args.designs, args.batch)
    sample = combat_cycle_spec(args.batch, args.batch)
    run_sweep(sample, work / "warm", progress=False)
    rates = {}
    for w in (1, 2):
        # the anchor just before each cluster run: the load here changes by the minute
        t0 = time.perf_counter()
        run_sweep(sample, work / f"serial{w}", progress=False)
        serial = args.batch / (time.perf_counter() - t0)
        rate, wall = _on_cluster(spec, work / f"w{w}", w)
        rates[w] = rate
        print(f"LocalCluster {w} worker(s): {args.designs} combat-cycle designs, "
              f"{rate:7.1f} designs/s = x{rate / serial:4.2f} serial in one process "
              f"({serial:5.1f} designs/s, {args.batch} designs); {wall:6.1f} s with the "
              f"cluster's start; {_load()}")
    print(f"scaling 1 -> 2 workers: x{rates[2] / rates[1]:4.2f} (ideal x2.00)")


def _sobol(args, work: Path) -> None:
    run_sweep(sobol_spec(2, 8), work / "sobol-warm", progress=False)
    rate = {}
    for names in (("thrust_scale", "wing_area_scale"), ("cl_max_scale", "n_max_scale")):
        res = run_sweep(sobol_spec(args.sobol, args.batch, names), work / names[0],
                        progress=False)
        assert not res.failed, res.failed
        rate[names[0]] = res.rate
        print(f"Sobol over {' and '.join(names)} ({res.designs} designs, {res.partitions} "
              f"partition(s), serial in one process): {res.rate:6.1f} designs/s; {_load()}")
    print(f"C_Lmax/n_max designs / thrust/wing-area designs: "
          f"x{rate['cl_max_scale'] / rate['thrust_scale']:4.2f} (one batch each: ~x1)")


def _study(work: Path) -> None:
    from agility_metrics.study.driver import run_matrix
    from agility_metrics.study.matrix import build_matrix

    specs = build_matrix()
    t0 = time.perf_counter()
    out = run_matrix(specs, work / "study", jobs=2, write_bags=False)
    t_study = time.perf_counter() - t0
    assert all(o.status == "completed" for o in out), [o for o in out if o.status != "completed"]
    thesis = load_spec("thesis")
    t0 = time.perf_counter()
    client = local_client(2)
    client.run(lambda: __import__("agility_metrics.sweep.tasks"))  # workers' imports
    t_start = time.perf_counter() - t0
    try:
        res = run_sweep(thesis, work / "thesis", client=client, progress=False)
    finally:
        cluster = client.cluster
        client.close()
        cluster.close()
    t_sweep = time.perf_counter() - t0
    flights = int(sum(sum(read_table(work / "thesis").column(f"{m.label}.completed")
                              .to_pylist()) for m in thesis.maneuvers))
    print(f"study (headless, 2 jobs, records only): {len(specs)} runs in {t_study:6.1f} s "
          f"({len(specs) / t_study:5.2f} runs/s; {_load()})")
    print(f"thesis spec (LocalCluster 2 workers, start included): {res.designs} designs, "
          f"{len(thesis.maneuvers)} maneuvers, {flights} flights in {t_sweep:6.1f} s "
          f"({flights / t_sweep:5.2f} flights/s)")
    print(f"  of which the cluster's start and the workers' imports {t_start:5.1f} s; the "
          f"sweep alone x{(t_sweep - t_start) / t_study:4.2f} the study's time")
    print(f"thesis spec / study wall time: x{t_sweep / t_study:4.2f} "
          f"(flights per second x{flights / t_sweep / (len(specs) / t_study):4.2f})")


if __name__ == "__main__":
    raise SystemExit(main())
