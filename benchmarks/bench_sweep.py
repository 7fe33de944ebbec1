"""Benchmark: design-space sweeps on a Dask LocalCluster.

Measures, in one run on this machine:

* ``--designs`` (default 10,000) combat-cycle designs (Latin hypercube over thrust, wing
  area, weight and C_Lmax; point metrics too) on a LocalCluster of 1 and of 2 worker
  processes, in ``--rounds`` interleaved rounds: designs/s, and the scaling 2 workers /
  1 worker (ideal 2x on two idle cores);
* a serial partition in this process in every round, the anchor the clusters' rates are
  scaled by (cluster over serial designs/s);
* ``--sobol`` base samples of a Sobol design over C_Lmax and n_max (the combat cycle and
  the point metrics; every design its own pair of scales), flown serially: designs/s,
  against the same design over thrust and wing area (the core's own per-aircraft scales);
* the thesis's study as a sweep (the bundled ``thesis`` spec: 29 designs, each trajectory
  flown for the variations of its tables) against the headless ``study`` matrix (121
  runs, 2 jobs), interleaved ``--repeats`` times (medians): in this process on a
  LocalCluster of 2 threads (what the sweep picks for so small a sweep) and of 2 worker
  processes (start included, and without it) against the matrix (records only); and end
  to end, ``agility sweep thesis --no-report`` against ``agility study --headless
  --no-report`` (its bags written).

A benchmark, not a test: ratios, no asserted times; other load on the machine lowers
every number (each line says the load average when it was measured).

Run: ``tools/env.sh python benchmarks/bench_sweep.py [--designs N] [--batch N]
[--rounds N] [--sobol N] [--skip-study] [--repeats N]``.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

from agility_metrics.sweep.design import design_count
from agility_metrics.sweep.run import local_client, run_sweep
from agility_metrics.sweep.spec import load_spec, parse_spec

AGILITY = Path(__file__).resolve().parents[1] / "agility"


def combat_cycle_spec(designs: int, batch: int, seed: int = 1):
    return parse_spec({
        "name": "bench_combat_cycle", "aircraft": ["f99a"],
        "condition": {"mach": 0.5, "altitude_ft": 10000},
        "maneuvers": [{"name": "combat_cycle",
                       "params": {"roll_rate_scale": 10, "g_onset_scale": 10}}],
        "point_metrics": "all",
        "parameters": [{"name": n, "range": [0.9, 1.1]} for n in
                       ("thrust_scale", "wing_area_scale", "weight_scale", "cl_max_scale")],
        "design": {"method": "latin_hypercube", "samples": designs, "seed": seed},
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


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--designs", type=int, default=10_000, help="0: the study comparison only")
    ap.add_argument("--batch", type=int, default=250, help="designs per task")
    ap.add_argument("--rounds", type=int, default=4,
                    help="interleaved rounds of the 1- and 2-worker measurement")
    ap.add_argument("--skip-study", action="store_true")
    ap.add_argument("--repeats", type=int, default=3,
                    help="interleaved repetitions of the study comparison (medians)")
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
            _study(work, args.repeats)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 0


def _designs(args, work: Path) -> None:
    """``--designs`` on 1 and on 2 workers, interleaved: both clusters are started once,
    then ``--rounds`` rounds each fly designs/rounds fresh designs (a seed per round) on
    both, in alternating order, each beside a serial partition in this process, so a load
    that comes and goes falls on both. Rates: designs over the summed sweep times."""
    t0 = time.perf_counter()
    clients = {w: local_client(w) for w in (1, 2)}
    for c in clients.values():
        c.run(lambda: __import__("agility_metrics.sweep.tasks"))  # warm imports
    start = time.perf_counter() - t0
    per_round = -(-args.designs // args.rounds)
    run_sweep(combat_cycle_spec(args.batch, args.batch), work / "warm", progress=False)
    wall = {1: 0.0, 2: 0.0, "serial": 0.0}
    done = {1: 0, 2: 0, "serial": 0}
    loads = []
    try:
        for r in range(args.rounds):
            spec = combat_cycle_spec(per_round, args.batch, seed=r + 1)
            for w in ((1, 2) if r % 2 == 0 else (2, 1)):
                res = run_sweep(spec, work / f"w{w}-{r}", client=clients[w], progress=False)
                assert not res.failed, res.failed
                wall[w] += res.wall_s
                done[w] += res.designs
            res = run_sweep(combat_cycle_spec(args.batch, args.batch, seed=100 + r),
                            work / f"serial-{r}", progress=False)
            wall["serial"] += res.wall_s
            done["serial"] += res.designs
            loads.append(os.getloadavg()[0])
    finally:
        for c in clients.values():
            cluster = c.cluster
            c.close()
            cluster.close()
    rate = {k: done[k] / wall[k] for k in wall}
    load = f"load {min(loads):.1f}..{max(loads):.1f}"
    print(f"combat-cycle designs, {args.rounds} interleaved rounds, {load}; both clusters "
          f"started in {start:4.1f} s")
    for w in (1, 2):
        print(f"  LocalCluster {w} worker(s): {done[w]} designs, {rate[w]:7.1f} designs/s "
              f"= x{rate[w] / rate['serial']:4.2f} serial in one process")
    print(f"  serial in one process: {done['serial']} designs, {rate['serial']:7.1f} "
          f"designs/s")
    print(f"  scaling 1 -> 2 workers: x{rate[2] / rate[1]:4.2f} (ideal x2.00)")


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


def _median(xs: list[float]) -> float:
    return statistics.median(xs)


def _thesis_on(kind: str, thesis, out: Path) -> tuple[float, float]:
    """(wall including the cluster's start, the cluster's start) of the thesis spec on a
    LocalCluster of 2 worker processes or of 2 threads in this process."""
    t0 = time.perf_counter()
    client = local_client(2, processes=kind == "processes")
    if kind == "processes":
        client.run(lambda: __import__("agility_metrics.sweep.tasks"))  # workers' imports
    t_start = time.perf_counter() - t0
    try:
        res = run_sweep(thesis, out, client=client, progress=False)
    finally:
        cluster = client.cluster
        client.close()
        cluster.close()
    assert not res.failed, res.failed
    return time.perf_counter() - t0, t_start


def _study(work: Path, repeats: int) -> None:
    """The thesis spec against the study, interleaved ``repeats`` times (medians): in this
    process (the study's matrix, records only, on 2 jobs; the spec on the cluster the
    sweep picks for it, 2 threads here, and on 2 worker processes), then end to end as
    the commands a user types (``agility study --headless --no-report`` writes its bags,
    ``agility sweep thesis --no-report`` its table)."""
    from agility_metrics.study.driver import run_matrix
    from agility_metrics.study.matrix import build_matrix
    from agility_metrics.sweep.run import THREADS_MAX_FLIGHTS, flight_count

    specs = build_matrix()
    thesis = load_spec("thesis")
    flights = flight_count(thesis)
    picked = "threads" if flights <= THREADS_MAX_FLIGHTS else "processes"
    t: dict[str, list[float]] = {k: [] for k in ("study", "threads", "processes", "start",
                                                 "cli study", "cli sweep")}
    loads = []
    for r in range(repeats):
        t0 = time.perf_counter()
        out = run_matrix(specs, work / f"study{r}", jobs=2, write_bags=False)
        t["study"].append(time.perf_counter() - t0)
        assert all(o.status == "completed" for o in out), \
            [o for o in out if o.status != "completed"]
        t["threads"].append(_thesis_on("threads", thesis, work / f"thesis-t{r}")[0])
        wall, start = _thesis_on("processes", thesis, work / f"thesis-p{r}")
        t["processes"].append(wall)
        t["start"].append(start)
        loads.append(os.getloadavg()[0])
    for r in range(repeats):
        for key, cmd in (("cli study", ["study", "--headless", "--jobs", "2", "--no-report",
                                        "--out", str(work / f"cli-study{r}")]),
                         ("cli sweep", ["sweep", "thesis", "--no-report",
                                        "--out", str(work / f"cli-sweep{r}")])):
            t0 = time.perf_counter()
            subprocess.run([str(AGILITY), *cmd], check=True, capture_output=True)
            t[key].append(time.perf_counter() - t0)
        loads.append(os.getloadavg()[0])
    m = {k: _median(v) for k, v in t.items()}
    load = f"load {min(loads):.1f}..{max(loads):.1f}"
    print(f"thesis spec: {design_count(thesis)} designs, {len(thesis.maneuvers)} maneuvers, "
          f"{flights} flights (the sweep picks {picked} for it); study: {len(specs)} runs; "
          f"medians of {repeats}; {load}")
    print(f"  study (headless, 2 jobs, records only):      {m['study']:5.2f} s")
    print(f"  thesis spec, LocalCluster of 2 threads:      {m['threads']:5.2f} s "
          f"= x{m['threads'] / m['study']:4.2f} the study's time (start included)")
    print(f"  thesis spec, LocalCluster of 2 processes:    {m['processes']:5.2f} s "
          f"= x{m['processes'] / m['study']:4.2f} (start and imports {m['start']:4.2f} s; "
          f"without them x{(m['processes'] - m['start']) / m['study']:4.2f})")
    print(f"  agility study --headless --jobs 2 --no-report: {m['cli study']:5.2f} s")
    print(f"  agility sweep thesis --no-report:            {m['cli sweep']:5.2f} s "
          f"= x{m['cli sweep'] / m['cli study']:4.2f} the command's time")


if __name__ == "__main__":
    raise SystemExit(main())
