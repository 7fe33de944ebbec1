"""Run a sweep: designs split into partitions, each partition into pieces (one per maneuver
and one for the point metrics), each piece one Dask task, written as it arrives.

Layout of ``out``::

    manifest.json              the spec (and its digest), design and partition counts
    partitions/part-NNNNN-PIECE.parquet   one per task, written atomically (temporary +
                               rename): ``design_id`` and the piece's columns
    designs.parquet, designs.csv    the final table, one row per design

Partitions are fixed by the spec alone (each aircraft's designs in runs of
``run.batch_size``), never by the cluster, so every batch, and hence every bit of the
table, is the same serially, on a LocalCluster or on any cluster. A worker that dies loses
only its running tasks, which the scheduler gives to another worker; ``resume`` skips the
pieces already on disk (of the same spec digest).
"""

from __future__ import annotations

import json
import os
import sys
import time
import uuid
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv
import pyarrow.parquet as pq

from agility_metrics.sweep.design import build_designs, factors_of
from agility_metrics.sweep.spec import SpecError, SweepSpec
from agility_metrics.sweep.tasks import fly_piece, pieces

PARTITIONS = "partitions"
#: task retries after an exception (a killed worker is rescheduled by the scheduler itself)
TASK_RETRIES = 1


@dataclass(frozen=True)
class Partition:
    index: int
    rows: np.ndarray  #: indices into the design table


@dataclass(frozen=True)
class Piece:
    """One task: a partition's maneuver (its label) or its point metrics."""

    partition: Partition
    what: str

    @property
    def name(self) -> str:
        return f"part-{self.partition.index:05d}-{self.what}.parquet"

    @property
    def designs(self) -> int:
        return int(self.partition.rows.size)


@dataclass
class SweepResult:
    out: Path
    designs: int
    partitions: int
    tasks: int = 0
    flown_tasks: int = 0
    flown_designs: int = 0  #: designs with a piece flown in this run
    reused_designs: int = 0  #: designs whose every piece was on disk already
    failed: list[str] = field(default_factory=list)
    wall_s: float = 0.0

    @property
    def rate(self) -> float:
        return self.flown_designs / self.wall_s if self.wall_s > 0 else float("nan")


def plan(spec: SweepSpec, designs: dict) -> list[Partition]:
    """Partitions: each aircraft's design rows in runs of ``spec.batch_size``."""
    aircraft = np.asarray(designs["aircraft"], dtype=object)
    out: list[Partition] = []
    for a in spec.aircraft:
        rows = np.flatnonzero(aircraft == a)
        for s in range(0, rows.size, spec.batch_size):
            out.append(Partition(len(out), rows[s:s + spec.batch_size]))
    return out


def _payload(spec: SweepSpec, designs: dict, p: Partition) -> tuple[str, np.ndarray, dict]:
    aircraft = designs["aircraft"][int(p.rows[0])]
    return aircraft, np.asarray(designs["design_id"])[p.rows], factors_of(spec, designs, p.rows)


def _mask(spec: SweepSpec, designs: dict, c: Piece):
    """The designs of a piece its maneuver is flown for (None: all)."""
    m = next((m for m in spec.maneuvers if m.label == c.what), None)
    if m is None or not m.only:
        return None
    varied = np.asarray(designs["oat_parameter"], dtype=object)[c.partition.rows]
    return np.isin(varied, ("baseline", *m.only))


def _task(spec: SweepSpec, what: str, aircraft: str, design_id, factors: dict,
          mask=None) -> pa.Table:
    return fly_piece(spec, what, aircraft, design_id, factors, mask)


def _write_atomic(table: pa.Table, path: Path) -> None:
    tmp = path.with_suffix(f".tmp{os.getpid()}")
    pq.write_table(table, tmp)
    os.replace(tmp, path)


def _finished(path: Path, piece: Piece, designs: dict) -> bool:
    """A piece's file on disk holds exactly its partition's designs."""
    try:
        ids = pq.read_table(path, columns=["design_id"]).column(0).to_numpy()
    except (OSError, pa.ArrowException, KeyError):
        return False
    return np.array_equal(ids, np.asarray(designs["design_id"])[piece.partition.rows])


def prepare_out(spec: SweepSpec, out: Path, resume: bool, n_designs: int,
                n_parts: int) -> Path:
    """Create ``out`` and its manifest; without ``resume`` old partitions are removed.
    A resume onto another spec's sweep is refused (SpecError)."""
    parts = out / PARTITIONS
    manifest = out / "manifest.json"
    try:
        parts.mkdir(parents=True, exist_ok=True)
        if resume and manifest.exists():
            old = json.loads(manifest.read_text()).get("digest")
            if old != spec.digest():
                raise SpecError(f"--resume: {out} holds a sweep of another spec (digest {old}, "
                                f"this spec {spec.digest()}); use another --out or drop "
                                f"--resume")
        if not resume:
            for f in parts.glob("part-*"):
                f.unlink()
        manifest.write_text(json.dumps({"digest": spec.digest(), "spec": spec.to_json(),
                                        "designs": n_designs, "partitions": n_parts},
                                       indent=2) + "\n")
    except OSError as exc:
        raise SpecError(f"{exc.filename or out}: cannot write: {exc.strerror}") from None
    return parts


#: a sweep of at most this many flights runs on a LocalCluster of threads in this process:
#: starting worker processes, each importing the package and loading the compiled kernels,
#: costs 2-3 s, more than such a sweep takes on threads (a flight and its metrics take
#: ~5 ms; the kernels release the GIL, the metrics do not: 2 threads fly ~1.2x one)
THREADS_MAX_FLIGHTS = 2000


def flight_count(spec: SweepSpec, designs: dict | None = None) -> int:
    """The flights of a sweep: each maneuver's designs (``only`` counted)."""
    designs = build_designs(spec) if designs is None else designs
    n = len(designs["design_id"])
    varied = np.asarray(designs.get("oat_parameter", ["baseline"] * n), dtype=object)
    return int(sum(n if not m.only else np.isin(varied, ("baseline", *m.only)).sum()
                   for m in spec.maneuvers))


def local_client(workers: int | None = None, processes: bool = True):
    """A Client of a new LocalCluster of ``workers`` (default: the core count): single-
    threaded worker processes, or (``processes=False``) one worker in this process with
    that many threads."""
    from distributed import Client, LocalCluster

    n = workers or os.cpu_count() or 1
    if processes:
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=40)
    else:
        cluster = LocalCluster(n_workers=1, threads_per_worker=n, processes=False,
                               dashboard_address=None, silence_logs=40)
    return Client(cluster)


def wants_processes(flights: int, workers: int | None = None) -> bool:
    """Worker processes for a sweep of ``flights`` (threads in this process for a small
    one, :data:`THREADS_MAX_FLIGHTS`), or whenever ``workers`` are asked for."""
    return workers is not None or flights > THREADS_MAX_FLIGHTS


def client_for(spec: SweepSpec, workers: int | None = None):
    """(Client, description) of the LocalCluster for ``spec`` (:func:`wants_processes`)."""
    flights = flight_count(spec)
    processes = wants_processes(flights, workers)
    c = local_client(workers, processes)
    if processes:
        return c, f"a LocalCluster of {len(c.scheduler_info()['workers'])} worker processes"
    threads = sum(w["nthreads"] for w in c.scheduler_info()["workers"].values())
    return c, (f"a LocalCluster of {threads} threads in this process ({flights} flights: "
               f"too few for worker processes to pay for their start)")


def run_sweep(spec: SweepSpec, out: str | Path, client=None, resume: bool = False,
              progress: bool | None = None,
              on_piece: Callable[[Piece, pa.Table], None] | None = None) -> SweepResult:
    """Fly every piece not yet on disk (on ``client``, or serially in this process when
    it is None), then write the final table. ``on_piece`` is called after each piece is
    written (in completion order)."""
    out = Path(out)
    t0 = time.perf_counter()
    designs = build_designs(spec)
    parts = plan(spec, designs)
    whats = pieces(spec)
    n = len(designs["design_id"])
    pdir = prepare_out(spec, out, resume, n, len(parts))
    every = [Piece(p, w) for p in parts for w in whats]
    todo = [c for c in every if not (resume and _finished(pdir / c.name, c, designs))]
    res = SweepResult(out, n, len(parts), len(every))
    touched = {c.partition.index for c in todo}
    res.flown_designs = sum(p.rows.size for p in parts if p.index in touched)
    res.reused_designs = n - res.flown_designs
    from tqdm import tqdm

    show = sys.stderr.isatty() if progress is None else progress
    # progress in designs: a piece counts for its share of its partition's designs
    bar = tqdm(total=n, initial=res.reused_designs, unit="design", file=sys.stderr,
               disable=not show, dynamic_ncols=True, smoothing=0.1)
    share = 1.0 / max(1, len(whats))

    def done(c: Piece, table: pa.Table) -> None:
        _write_atomic(table, pdir / c.name)
        res.flown_tasks += 1
        bar.update(c.designs * share)
        if on_piece is not None:
            on_piece(c, table)

    try:
        if client is None:
            for c in todo:
                done(c, _task(spec, c.what, *_payload(spec, designs, c.partition),
                              _mask(spec, designs, c)))
        elif todo:
            _run_dask(client, spec, designs, todo, done, res)
    finally:
        bar.close()
    res.wall_s = time.perf_counter() - t0
    if not res.failed:
        write_table(out, parts, whats, designs)
    return res


def _run_dask(client, spec, designs, todo: list[Piece], done, res: SweepResult) -> None:
    from distributed import as_completed

    # keys unique to this run (the scattered spec's too, hash=False): a key of an earlier,
    # cancelled run may still be being forgotten by the scheduler, and a new task under it
    # would come back cancelled
    spec_f = client.scatter(spec, broadcast=True, hash=False)
    run_id = uuid.uuid4().hex[:12]
    futs = {}
    payloads: dict[int, tuple] = {}
    for c in todo:
        i = c.partition.index
        if i not in payloads:
            payloads[i] = _payload(spec, designs, c.partition)
        fut = client.submit(_task, spec_f, c.what, *payloads[i], _mask(spec, designs, c),
                            key=f"sweep-{spec.digest()}-{c.name}-{run_id}",
                            retries=TASK_RETRIES)
        futs[fut] = c
    try:
        for fut in as_completed(list(futs)):
            c = futs[fut]
            try:
                table = fut.result()
            except Exception as exc:  # noqa: BLE001 - a task that failed twice: report it
                res.failed.append(f"{c.name}: {type(exc).__name__}: {exc}")
                continue
            finally:
                fut.release()
            done(c, table)
    finally:
        client.cancel([f for f in futs if not f.done()])


def _design_table(designs: dict, rows: np.ndarray) -> pa.Table:
    return pa.table({k: pa.array([v[i] for i in rows] if isinstance(v, list)
                                 else np.asarray(v)[rows]) for k, v in designs.items()})


def write_table(out: Path, parts: list[Partition], whats: list[str], designs: dict
                ) -> pa.Table:
    """designs.parquet and designs.csv: per partition, the design columns beside every
    piece's columns; partitions in design order. A column a partition lacks (a metric none
    of its designs produced) is null there, and its valid flag False."""
    tables = []
    for p in parts:
        t = _design_table(designs, p.rows)
        for w in whats:
            piece = pq.read_table(out / PARTITIONS / Piece(p, w).name)
            if not piece.column("design_id").equals(t.column("design_id")):
                raise SpecError(f"{out}: {Piece(p, w).name} holds other designs; rerun "
                                f"without --resume")
            for name in piece.column_names[1:]:
                t = t.append_column(name, piece.column(name))
        tables.append(t)
    t = pa.concat_tables(tables, promote_options="default")
    first = list(designs)
    rest = sorted(c for c in t.column_names if c not in first)
    cols = {}
    for c in first + rest:
        col = t.column(c)
        if c.endswith(".valid") or c.endswith(".completed"):
            col = col.fill_null(False)
        cols[c] = col
    t = pa.table(cols)
    _write_atomic(t, out / "designs.parquet")
    tmp = out / f"designs.csv.tmp{os.getpid()}"
    pacsv.write_csv(t, tmp)
    os.replace(tmp, out / "designs.csv")
    return t


def read_table(out: str | Path) -> pa.Table:
    return pq.read_table(Path(out) / "designs.parquet")
