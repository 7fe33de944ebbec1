"""Run a sweep: designs split into partitions, each one Dask task, written as it arrives.

Layout of ``out``::

    manifest.json              the spec (and its digest), design and partition counts
    partitions/part-NNNNN.parquet   one per task, written atomically (temporary + rename)
    designs.parquet, designs.csv    the final table, one row per design

Partitions are fixed by the spec alone (each aircraft's designs in runs of
``run.batch_size``), never by the cluster, so every partition's batch, and hence every
bit of the table, is the same serially, on a LocalCluster or on any cluster. A worker
that dies loses only its running tasks, which the scheduler gives to another worker;
``resume`` skips the partitions already on disk (of the same spec digest).
"""

from __future__ import annotations

import json
import os
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv
import pyarrow.parquet as pq

from agility_metrics.sweep.design import build_designs, factors_of
from agility_metrics.sweep.spec import SpecError, SweepSpec

PARTITIONS = "partitions"
#: task retries after an exception (a killed worker is rescheduled by the scheduler itself)
TASK_RETRIES = 1


@dataclass(frozen=True)
class Partition:
    index: int
    rows: np.ndarray  #: indices into the design table

    @property
    def name(self) -> str:
        return f"part-{self.index:05d}.parquet"


@dataclass
class SweepResult:
    out: Path
    designs: int
    partitions: int
    flown_designs: int = 0
    reused_designs: int = 0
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


def _payload(spec: SweepSpec, designs: dict, p: Partition) -> tuple[dict, dict]:
    cols = {k: ([v[i] for i in p.rows] if isinstance(v, list) else np.asarray(v)[p.rows])
            for k, v in designs.items()}
    return cols, factors_of(spec, designs, p.rows)


def _task(spec: SweepSpec, cols: dict, factors: dict) -> pa.Table:
    from agility_metrics.sweep.tasks import fly_partition

    return fly_partition(spec, cols, factors)


def _write_atomic(table: pa.Table, path: Path) -> None:
    tmp = path.with_suffix(f".tmp{os.getpid()}")
    pq.write_table(table, tmp)
    os.replace(tmp, path)


def _finished(path: Path, p: Partition, designs: dict) -> bool:
    """A partition file on disk holds exactly this partition's designs."""
    try:
        ids = pq.read_table(path, columns=["design_id"]).column(0).to_numpy()
    except (OSError, pa.ArrowException, KeyError):
        return False
    return np.array_equal(ids, np.asarray(designs["design_id"])[p.rows])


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
            for f in parts.glob("part-*.parquet"):
                f.unlink()
        manifest.write_text(json.dumps({"digest": spec.digest(), "spec": spec.to_json(),
                                        "designs": n_designs, "partitions": n_parts},
                                       indent=2) + "\n")
    except OSError as exc:
        raise SpecError(f"{exc.filename or out}: cannot write: {exc.strerror}") from None
    return parts


def local_client(workers: int | None = None):
    """A Client of a new LocalCluster: one single-threaded worker process per core."""
    from distributed import Client, LocalCluster

    n = workers or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                           dashboard_address=None, silence_logs=40)
    return Client(cluster)


def run_sweep(spec: SweepSpec, out: str | Path, client=None, resume: bool = False,
              progress: bool | None = None,
              on_partition: Callable[[Partition, pa.Table], None] | None = None
              ) -> SweepResult:
    """Fly every partition not yet on disk (on ``client``, or serially in this process
    when it is None), then write the final table. ``on_partition`` is called after each
    partition is written (in completion order)."""
    out = Path(out)
    t0 = time.perf_counter()
    designs = build_designs(spec)
    parts = plan(spec, designs)
    n = len(designs["design_id"])
    pdir = prepare_out(spec, out, resume, n, len(parts))
    todo = [p for p in parts if not (resume and _finished(pdir / p.name, p, designs))]
    res = SweepResult(out, n, len(parts))
    res.reused_designs = n - sum(p.rows.size for p in todo)
    from tqdm import tqdm

    show = sys.stderr.isatty() if progress is None else progress
    bar = tqdm(total=n, initial=res.reused_designs, unit="design", file=sys.stderr,
               disable=not show, dynamic_ncols=True, smoothing=0.1)

    def done(p: Partition, table: pa.Table) -> None:
        _write_atomic(table, pdir / p.name)
        res.flown_designs += p.rows.size
        bar.update(p.rows.size)
        if on_partition is not None:
            on_partition(p, table)

    try:
        if client is None:
            for p in todo:
                done(p, _task(spec, *_payload(spec, designs, p)))
        elif todo:
            _run_dask(client, spec, designs, todo, done, res)
    finally:
        bar.close()
    res.wall_s = time.perf_counter() - t0
    if not res.failed:
        write_table(out, parts, designs)
    return res


def _run_dask(client, spec, designs, todo, done, res: SweepResult) -> None:
    from distributed import as_completed

    spec_f = client.scatter(spec, broadcast=True)
    futs = {}
    for p in todo:
        cols, factors = _payload(spec, designs, p)
        fut = client.submit(_task, spec_f, cols, factors, key=f"sweep-{spec.digest()}-"
                            f"{p.index:05d}-{os.getpid()}", retries=TASK_RETRIES)
        futs[fut] = p
    try:
        for fut in as_completed(list(futs)):
            p = futs[fut]
            try:
                table = fut.result()
            except Exception as exc:  # noqa: BLE001 - a task that failed twice: report it
                res.failed.append(f"{p.name}: {type(exc).__name__}: {exc}")
                continue
            finally:
                fut.release()
            done(p, table)
    finally:
        client.cancel([f for f in futs if not f.done()])


def _designs_schema(designs: dict) -> list[str]:
    return list(designs)


def write_table(out: Path, parts: list[Partition], designs: dict) -> pa.Table:
    """designs.parquet and designs.csv from the partitions, in design order; a column a
    partition lacks (a metric none of its designs produced) is null there, and its valid
    flag False."""
    tables = [pq.read_table(out / PARTITIONS / p.name) for p in parts]
    t = pa.concat_tables(tables, promote_options="default")
    first = _designs_schema(designs)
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
