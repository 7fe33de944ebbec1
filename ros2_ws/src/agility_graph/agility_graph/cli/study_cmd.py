"""``agility study``: fly the thesis's parametric matrix and record every run."""

from __future__ import annotations

import os
import sys
from pathlib import Path

from agility_sim.errors import AgilityError
from agility_sim.units import LBF_N

from agility_graph.cli.common import add_aircraft_arg, get_aircraft
from agility_graph.cli.correlate_cmd import correlate


def register(sub) -> None:
    p = sub.add_parser(
        "study", help="fly the thesis's parametric matrix (Tables 2-33), one bag per run",
        description="Fly the thesis's design (ΔT/W, ΔW/S +-5/10 %% in four modes) and "
                    "control-rate (+-25/50 %%) variations of trajectories 1-3, and the metrics "
                    "runs at each trajectory's initial condition. Every run is recorded under "
                    "--bags; finished runs are reused, so a rerun resumes. Then writes the "
                    "tables, correlation, charts and report to --out (as `agility correlate`).")
    add_aircraft_arg(p)
    p.add_argument("--out", required=True, metavar="DIR", help="tables, charts and report")
    p.add_argument("--bags", metavar="DIR", help="run records/bags (default: OUT/bags)")
    p.add_argument("--jobs", type=int, default=None,
                   help="parallel processes (default: the core count)")
    p.add_argument("--headless", action="store_true",
                   help="fly the core directly (default: through the node graph)")
    p.add_argument("--reduced", action="store_true",
                   help="the +-5 %% / +-25 %% matrix only (quick check)")
    p.add_argument("--trajectories", default="1,2,3", help="subset, e.g. 1,3 (default 1,2,3)")
    p.add_argument("--runs", metavar="PATTERNS",
                   help="only the runs whose ids match these comma-separated shell patterns, "
                        "e.g. 't3-*,m3-baseline' (ids: t<traj>-<mode><level>, m<traj>-...)")
    p.add_argument("--no-metrics", action="store_true",
                   help="skip the metrics runs (trajectory tables only)")
    p.add_argument("--no-report", action="store_true", help="fly and record only")
    p.add_argument("--no-charts", action="store_true", help="skip the PNG charts")
    p.add_argument("--rerun", action="store_true", help="fly again even if a run is finished")
    p.add_argument("--dt", type=float, default=0.01, help="integration step [s] (default 0.01)")
    p.set_defaults(func=run)


def _trajectories(text: str) -> tuple[int, ...]:
    try:
        out = tuple(sorted({int(x) for x in text.split(",") if x.strip()}))
    except ValueError:
        out = ()
    if not out or any(n not in (1, 2, 3) for n in out):
        raise AgilityError(f"--trajectories {text!r}: expected a list of 1, 2, 3")
    return out


def run(args) -> int:
    from agility_metrics.study.driver import run_matrix
    from agility_metrics.study.matrix import build_matrix, reduced_matrix

    ac = get_aircraft(args.aircraft)  # validates the aircraft before anything is flown
    if args.jobs is not None and args.jobs < 1:
        raise AgilityError(f"--jobs {args.jobs}: expected 1 or more")
    if not (0.0001 <= args.dt <= 0.1):
        raise AgilityError(f"--dt {args.dt}: expected 0.0001..0.1 s")
    trajs = _trajectories(args.trajectories)
    w0_lb = ac.weight_n / LBF_N
    specs = (reduced_matrix(w0_lb, trajs, not args.no_metrics) if args.reduced
             else build_matrix(w0_lb, trajectories=trajs, metrics=not args.no_metrics))
    if args.runs:
        import fnmatch

        pats = [x.strip() for x in args.runs.split(",") if x.strip()]
        specs = [s for s in specs if any(fnmatch.fnmatchcase(s.run_id, p) for p in pats)]
        if not specs:
            raise AgilityError(f"--runs {args.runs!r}: matches no run of the matrix")
    out = Path(args.out)
    bags = Path(args.bags) if args.bags else out / "bags"
    try:
        bags.mkdir(parents=True, exist_ok=True)
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise AgilityError(f"{exc.filename}: cannot create: {exc.strerror}") from None
    from agility_metrics.study.driver import bound_jobs

    jobs = bound_jobs(args.jobs, len(specs), args.headless)
    if args.jobs and jobs < args.jobs:
        sys.stderr.write(f"agility study: --jobs {args.jobs} reduced to {jobs} ({len(specs)} "
                         f"runs, {os.cpu_count() or 1} CPUs)\n")
    mode = "headless" if args.headless else "graph"
    if not args.headless:  # fail fast, in one line, if the graph is not installed
        from agility_graph.launcher import LaunchError, executable

        try:
            executable("agility_graph", "flight_dynamics")
        except LaunchError as exc:
            raise AgilityError(f"graph mode: {exc} (or use --headless)") from None
    sys.stderr.write(f"agility study: {len(specs)} runs ({mode}, {jobs} jobs) -> {bags}\n")
    from tqdm import tqdm

    bar = tqdm(total=len(specs), unit="run", file=sys.stderr, dynamic_ncols=True,
               disable=not sys.stderr.isatty())  # a bar only on a terminal
    failed: list[str] = []

    def progress(o) -> None:
        bar.update(1)
        bar.set_postfix_str(o.run_id, refresh=False)
        if o.status == "failed":
            failed.append(f"{o.run_id}: {o.reason}")
            bar.write(f"agility study: run {o.run_id} FAILED: {o.reason}", file=sys.stderr)

    fly_graph = None
    if not args.headless:
        from agility_graph.study_run import fly_spec as fly_graph
    outcomes = run_matrix(specs, bags, args.aircraft, jobs, args.headless, args.dt,
                          resume=not args.rerun, progress=progress, fly_graph=fly_graph)
    bar.close()
    counts: dict[str, int] = {}
    for o in outcomes:
        counts[o.status] = counts.get(o.status, 0) + 1
    sys.stderr.write("agility study: " + ", ".join(f"{v} {k}" for k, v in counts.items())
                     + "\n")
    if not args.no_report:
        correlate(bags, out, charts=not args.no_charts, ids={s.run_id for s in specs})
    return 1 if failed else 0
