"""``agility sweep``: a design-space sweep on Dask (see agility_metrics.sweep)."""

from __future__ import annotations

import sys
from pathlib import Path

from agility_metrics.sweep.design import design_count
from agility_metrics.sweep.spec import EXAMPLE, load_spec
from agility_sim.errors import AgilityError


def register(sub) -> None:
    p = sub.add_parser(
        "sweep", help="design-space sweep on Dask: Parquet table, sensitivities, report",
        description="Fly every design of a sweep spec (aircraft, parameter ranges, design of "
                    "experiments, maneuvers, point metrics) in vectorised batches, one Dask "
                    "task per batch, on a LocalCluster of this machine's cores or an existing "
                    "cluster. Writes OUT/designs.parquet and OUT/designs.csv (one row per "
                    "design), the partitions (for --resume) and OUT/report/report.md. SPEC is "
                    "a YAML file or a bundled spec (thesis). `agility sweep --example` prints "
                    "a commented example spec.")
    p.add_argument("spec", nargs="?", metavar="SPEC", help="spec file or bundled spec name")
    p.add_argument("--out", metavar="DIR", help="output directory (required to run)")
    p.add_argument("--example", action="store_true", help="print a commented example spec")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="an existing Dask scheduler, e.g. tcp://HOST:8786 (its workers need "
                        "agility importable); default: a LocalCluster")
    p.add_argument("--workers", type=int, default=None,
                   help="LocalCluster worker processes (default: the core count; a small "
                        "sweep, at most 2,000 flights, runs on that many threads in this "
                        "process unless --workers is given)")
    p.add_argument("--serial", action="store_true",
                   help="no Dask: fly the partitions one after another in this process")
    p.add_argument("--resume", action="store_true",
                   help="keep the partitions already in OUT (same spec) and fly the rest")
    p.add_argument("--no-report", action="store_true", help="table only, no analysis")
    p.set_defaults(func=run)


def run(args) -> int:
    if args.example:
        sys.stdout.write(EXAMPLE)
        return 0
    if not args.spec:
        raise AgilityError("sweep: SPEC missing (a spec file, a bundled name such as thesis, "
                           "or --example)")
    if not args.out:
        raise AgilityError("sweep: --out DIR missing")
    if args.workers is not None and not 1 <= args.workers <= 256:
        raise AgilityError(f"--workers {args.workers}: expected 1..256")
    if args.serial and args.scheduler:
        raise AgilityError("--serial and --scheduler: choose one")
    spec = load_spec(args.spec)
    from agility_metrics.sweep.run import run_sweep

    n = design_count(spec)
    client = None
    where = "serial"
    if not args.serial:
        client, where = _client(args, spec)
    sys.stderr.write(f"agility sweep: {spec.name}: {n} designs ({spec.method}) on {where} "
                     f"-> {args.out}\n")
    try:
        res = run_sweep(spec, Path(args.out), client=client, resume=args.resume)
    finally:
        if client is not None:
            _close(client, own=not args.scheduler)
    sys.stderr.write(f"agility sweep: flew {res.flown_designs} designs ({res.flown_tasks} of "
                     f"{res.tasks} tasks), reused {res.reused_designs}, in {res.wall_s:.1f} s "
                     f"({res.rate:.1f} designs/s)\n")
    if res.failed:
        for f in res.failed:
            sys.stderr.write(f"agility sweep: FAILED {f}\n")
        sys.stderr.write("agility sweep: rerun with --resume to fly the failed tasks\n")
        return 1
    if not args.no_report:
        from agility_metrics.sweep.report import write_report
        from agility_metrics.sweep.run import read_table

        path = write_report(spec, read_table(args.out), args.out)
        sys.stderr.write(f"agility sweep: report {path}\n")
    return 0


def _client(args, spec):
    if args.scheduler:
        from distributed import Client

        try:
            c = Client(args.scheduler, timeout="10s")
        except (OSError, TimeoutError, ValueError) as exc:
            raise AgilityError(f"--scheduler {args.scheduler}: cannot connect "
                               f"({type(exc).__name__}: {exc})") from None
        return c, f"scheduler {args.scheduler}"
    from agility_metrics.sweep.run import client_for

    return client_for(spec, args.workers)


def _close(client, own: bool) -> None:
    cluster = client.cluster if own else None
    client.close()
    if cluster is not None:
        cluster.close()
