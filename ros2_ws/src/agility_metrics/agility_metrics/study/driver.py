"""Run the study matrix: headless batches or graph runs, in parallel, resumable.

* Finished runs (a record with the same content key) are reused, so a rerun resumes.
* Headless: batches (see :mod:`headless`) are spread over ``jobs`` worker processes.
* Graph: every run is one node-graph flight recorded to a bag, ``jobs`` at a time, each
  worker process in its own ROS domain. The flyer of a graph run is given by the caller
  (``agility_graph.study_run.fly_spec``): the study itself knows nothing of ROS.
* A run that fails is recorded as failed with its reason; the others continue.
"""

from __future__ import annotations

import os
import sys
import traceback
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass
from pathlib import Path

from agility_sim.aircraft import load_aircraft

from agility_metrics.study.headless import fly_batch, fly_one, group_runs
from agility_metrics.study.matrix import RunSpec
from agility_metrics.study.records import (
    FAILURE_GRAPH,
    FAILURE_RUN,
    RunRecord,
    failed,
    is_finished,
    record_of,
    write_bag,
    write_record,
)

#: flies one run through the node graph: (spec, aircraft name, bags dir, dt [s]) -> record
GraphFlyer = Callable[[RunSpec, str, Path, float], RunRecord]
#: ROS domain ids for graph workers: 1..101 (higher ids collide with Linux's ephemeral
#: ports under Fast DDS, and discovery then fails)
DOMAIN_RANGE = range(1, 102)


#: graph attempts per run (a failure of the graph, FAILURE_GRAPH, is retried in another
#: domain)
GRAPH_ATTEMPTS = 2


#: Most worker processes per CPU: the runs are CPU-bound (graph runs a little less)
JOBS_PER_CPU = 2


def bound_jobs(requested: int | None, work: int, headless: bool = True) -> int:
    """Worker processes for ``work`` runs: the request (default one per CPU), but never more
    than the runs, JOBS_PER_CPU per CPU, or (graph mode) the private domains available."""
    cpus = os.cpu_count() or 1
    jobs = requested or cpus
    limit = min(max(1, work), JOBS_PER_CPU * cpus)
    if not headless:
        limit = min(limit, len(DOMAIN_RANGE) - 1)
    return max(1, min(jobs, limit))


def worker_domains(jobs: int, seed: int | None = None) -> list[int]:
    """Distinct domains for ``jobs`` graph workers, never the caller's own; drawn at random
    (seeded by the process id) so that concurrent studies are unlikely to meet."""
    import random

    own = os.environ.get("ROS_DOMAIN_ID", "0")
    pool = [d for d in DOMAIN_RANGE if str(d) != own]
    return random.Random(os.getpid() if seed is None else seed).sample(pool, min(jobs, len(pool)))


@dataclass(frozen=True)
class Outcome:
    run_id: str
    status: str  #: completed / aborted / failed / reused
    reason: str
    wall_s: float


def headless_worker(specs: Sequence[RunSpec], aircraft_name: str, bags: str, dt_s: float,
                    write_bags: bool = True) -> list[Outcome]:
    """Fly one batch headless, measure and record each run (in a worker process)."""
    ac = load_aircraft(aircraft_name)
    try:
        flown = fly_batch(specs, ac, dt_s)
    except Exception:  # noqa: BLE001 - one bad run must not take the batch down: retry singly
        flown = []
        for s in specs:
            try:
                flown.append(fly_one(s, ac, dt_s))
            except Exception as exc:  # noqa: BLE001
                flown.append(exc)
    out = []
    for s, f in zip(specs, flown, strict=True):
        if isinstance(f, Exception):
            rec = failed(s, f"{type(f).__name__}: {f}", FAILURE_RUN, aircraft_name,
                         "headless")
        else:
            try:
                rec = record_of(f, aircraft_name, "headless", dt_s, aircraft=ac)
            except Exception as exc:  # noqa: BLE001
                rec = failed(s, f"{type(exc).__name__}: {exc}", FAILURE_RUN, aircraft_name,
                             "headless")
                traceback.print_exc(file=sys.stderr)
            if write_bags and rec.status != "failed":
                try:
                    rec.bag = write_bag(bags, rec, ac)
                except Exception as exc:  # noqa: BLE001 - the flight stands; say why no bag
                    rec.reason += f" (bag not written: {type(exc).__name__}: {exc})"
        write_record(bags, rec)
        out.append(Outcome(s.run_id, rec.status, rec.reason, rec.wall_s))
    return out


def graph_worker(spec: RunSpec, aircraft_name: str, bags: str, dt_s: float, fly: GraphFlyer,
                 domain: int) -> list[Outcome]:
    """Fly one run through the node graph (``fly``) in the ROS domain ``domain``."""
    saved = {k: os.environ.get(k) for k in ("ROS_DOMAIN_ID", "ROS_AUTOMATIC_DISCOVERY_RANGE")}
    os.environ["ROS_DOMAIN_ID"] = str(domain)
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    try:
        for attempt in range(GRAPH_ATTEMPTS):
            try:
                rec = fly(spec, aircraft_name, Path(bags), dt_s)
            except Exception as exc:  # noqa: BLE001 - an error of the flyer: the run's own
                rec = failed(spec, f"{type(exc).__name__}: {exc}", FAILURE_RUN, aircraft_name,
                             "graph")
            if rec.status != "failed" or rec.failure != FAILURE_GRAPH:
                break
            # a graph-level failure (discovery timeout under load or another graph in the
            # domain, a node that crashed or would not stop) is tried once more, in another
            # domain; a failure of the run itself (bad parameters) is not
            os.environ["ROS_DOMAIN_ID"] = str(worker_domains(1, seed=domain * 7 + attempt)[0])
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
    write_record(bags, rec)
    return [Outcome(spec.run_id, rec.status, rec.reason, rec.wall_s)]


def run_matrix(specs: Sequence[RunSpec], bags: str | Path, aircraft: str = "f99a",
               jobs: int | None = None, headless: bool = True, dt_s: float = 0.01,
               resume: bool = True, progress: Callable[[Outcome], None] | None = None,
               write_bags: bool = True, fly_graph: GraphFlyer | None = None) -> list[Outcome]:
    """Fly every run not yet finished under ``bags``; report each outcome as it arrives.

    ``write_bags=False`` (headless only) keeps just the records (history.npz), for timing.
    ``fly_graph`` flies one run through the node graph (needed unless ``headless``).
    """
    if not headless and fly_graph is None:
        raise ValueError("graph runs need a graph flyer (agility_graph.study_run.fly_spec)")
    bags = str(bags)
    Path(bags).mkdir(parents=True, exist_ok=True)
    outcomes: list[Outcome] = []
    todo = []
    for s in specs:
        if resume and is_finished(bags, s):
            o = Outcome(s.run_id, "reused", "finished bag reused", 0.0)
            outcomes.append(o)
            if progress:
                progress(o)
        else:
            todo.append(s)
    jobs = bound_jobs(jobs, len(todo), headless)
    if headless:
        # small batches keep every worker busy; a batch costs about as much as one run
        size = max(1, -(-len(todo) // (jobs * 2))) if jobs > 1 else 64
        tasks = [(headless_worker, (g, aircraft, bags, dt_s, write_bags))
                 for g in group_runs(todo, size)]
    else:
        tasks = [(graph_worker, (s, aircraft, bags, dt_s, fly_graph)) for s in todo]
    if not tasks:
        return outcomes
    jobs = min(jobs, len(tasks))
    domains = worker_domains(jobs)
    if jobs == 1:
        for fn, args in tasks:
            extra = (domains[0],) if fn is graph_worker else ()
            for o in _guard(fn, args + extra, _runs_of(fn, args)):
                outcomes.append(o)
                if progress:
                    progress(o)
        return outcomes
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        pending: dict[Future, list[RunSpec]] = {}
        free = list(range(jobs))
        queue = list(tasks)

        def submit() -> None:
            while queue and free:
                fn, args = queue.pop(0)
                slot = free.pop(0)
                extra = (domains[slot],) if fn is graph_worker else ()
                fut = pool.submit(fn, *args, *extra)
                fut.slot = slot  # type: ignore[attr-defined]
                pending[fut] = _runs_of(fn, args)

        submit()
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                runs = pending.pop(fut)
                free.append(fut.slot)  # type: ignore[attr-defined]
                try:
                    got = fut.result()
                except Exception as exc:  # noqa: BLE001 - a crashed worker fails its runs
                    got = []
                    for s in runs:
                        write_record(bags, failed(s, f"worker crashed: {exc}", FAILURE_GRAPH,
                                                  aircraft, "headless" if headless else "graph"))
                        got.append(Outcome(s.run_id, "failed", f"worker crashed: {exc}", 0.0))
                for o in got:
                    outcomes.append(o)
                    if progress:
                        progress(o)
            submit()
    return outcomes


def _runs_of(fn, args) -> list[RunSpec]:
    return list(args[0]) if fn is headless_worker else [args[0]]


def _guard(fn, args, runs: list[RunSpec]) -> list[Outcome]:
    try:
        return fn(*args)
    except Exception as exc:  # noqa: BLE001
        return [Outcome(s.run_id, "failed", f"{type(exc).__name__}: {exc}", 0.0) for s in runs]
