"""Sweeps on a real distributed.LocalCluster (2 worker processes): equal to the serial run
bit for bit, with a worker killed mid-sweep, resumed after an interrupt, and through the
command line against the cluster's scheduler address; a small sweep on the LocalCluster of
threads the sweep picks for it, equal too."""

from __future__ import annotations

import os
import signal
import subprocess

import pyarrow.parquet as pq
import pytest
import yaml
from agility_metrics.sweep.run import (
    THREADS_MAX_FLIGHTS,
    client_for,
    flight_count,
    read_table,
    run_sweep,
    wants_processes,
)
from agility_metrics.sweep.spec import load_spec, parse_spec
from conftest import AGILITY

pytestmark = pytest.mark.slow

SPEC = {
    "name": "tiny",
    "aircraft": ["f99a"],
    "condition": {"mach": 0.5, "altitude_ft": 10000},
    "maneuvers": [{"name": "combat_cycle", "label": "cc",
                   "params": {"heading_change_deg": 60, "roll_rate_scale": 10,
                              "g_onset_scale": 10}}],
    "point_metrics": ["herbst_axial_mps3", "mcatee_turn_rate_rad_s"],
    "parameters": [{"name": "thrust_scale", "range": [0.9, 1.1]},
                   {"name": "cl_max_scale", "range": [0.9, 1.1]}],
    "design": {"method": "latin_hypercube", "samples": 8, "seed": 7},
    "run": {"batch_size": 2, "dt_s": 0.02},
}


@pytest.fixture(scope="module")
def spec():
    return parse_spec(SPEC, "tiny.yaml")


@pytest.fixture(scope="module")
def serial(spec, tmp_path_factory):
    out = tmp_path_factory.mktemp("serial")
    res = run_sweep(spec, out)
    assert res.flown_designs == 8 and not res.failed
    return out


@pytest.fixture(scope="module")
def client():
    from distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                           dashboard_address=None, silence_logs=40)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def _same(a, b) -> None:
    ta, tb = read_table(a), read_table(b)
    assert ta.num_rows == 8
    assert ta.equals(tb)
    assert (a / "designs.csv").read_bytes() == (b / "designs.csv").read_bytes()


def test_dask_equals_serial(spec, serial, client, tmp_path):
    res = run_sweep(spec, tmp_path, client=client)
    assert res.flown_designs == 8 and res.partitions == 4 and not res.failed
    assert res.tasks == res.flown_tasks == 8  # per partition: the maneuver, the point metrics
    _same(tmp_path, serial)
    t = read_table(tmp_path)
    assert all(t.column("cc.completed").to_pylist())
    assert all(t.column("cc.dt_m_s.valid").to_pylist())


def test_killed_worker_costs_only_its_tasks(spec, serial, client, tmp_path):
    before = client.run(os.getpid)
    killed: list[int] = []

    def kill_one(p, table) -> None:
        if killed:
            return
        busy = [w for w, keys in client.processing().items() if keys and w in before]
        if busy:
            killed.append(before[busy[0]])
            os.kill(before[busy[0]], signal.SIGKILL)

    res = run_sweep(spec, tmp_path, client=client, on_piece=kill_one)
    assert killed, "no worker was busy after the first partition"
    assert not res.failed and res.flown_designs == 8
    _same(tmp_path, serial)
    client.wait_for_workers(2, timeout=60)  # the nanny restarted it
    assert killed[0] not in client.run(os.getpid).values()


class Interrupt(Exception):
    pass


def test_resume_flies_only_the_missing_designs(spec, serial, client, tmp_path):
    written: list[str] = []

    def stop_after_three(piece, table) -> None:
        written.append(piece.name)
        if len(written) == 3:
            raise Interrupt

    with pytest.raises(Interrupt):
        run_sweep(spec, tmp_path, client=client, on_piece=stop_after_three)
    on_disk = sorted(p.name for p in (tmp_path / "partitions").glob("part-*.parquet"))
    assert on_disk == sorted(written) and not (tmp_path / "designs.parquet").exists()
    complete = {n[:10] for n in on_disk if sum(m[:10] == n[:10] for m in on_disk) == 2}
    assert all(pq.read_metadata(tmp_path / "partitions" / n).num_rows == 2 for n in on_disk)
    res = run_sweep(spec, tmp_path, client=client, resume=True)
    assert res.flown_tasks == 8 - 3, res.failed
    assert res.reused_designs == 2 * len(complete) and res.flown_designs == 8 - 2 * len(complete)
    _same(tmp_path, serial)
    again = run_sweep(spec, tmp_path, client=client, resume=True)
    assert again.flown_tasks == 0 and again.reused_designs == 8


def test_cli_against_a_scheduler_address(serial, client, tmp_path):
    spec_file = tmp_path / "tiny.yaml"
    spec_file.write_text(yaml.safe_dump(SPEC))
    out = tmp_path / "out"
    r = subprocess.run([str(AGILITY), "sweep", str(spec_file), "--out", str(out),
                        "--scheduler", client.scheduler.address],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert f"scheduler {client.scheduler.address}" in r.stderr
    assert "flew 8 designs" in r.stderr
    _same(out, serial)
    report = (out / "report" / "report.md").read_text()
    assert "Do the metrics predict the trajectory outcomes?" in report
    assert (out / "report" / "tornado.png").stat().st_size > 1000


def test_a_small_sweep_runs_on_threads_and_equals_serial(spec, serial, tmp_path):
    """8 flights: a LocalCluster of threads in this process (worker processes would cost
    more to start than the sweep takes), the same table."""
    c, where = client_for(spec)
    try:
        assert "threads in this process" in where and "8 flights" in where
        assert all(w["nthreads"] >= 1 for w in c.scheduler_info()["workers"].values())
        assert len(c.scheduler_info()["workers"]) == 1
        res = run_sweep(spec, tmp_path, client=c)
    finally:
        cluster = c.cluster
        c.close()
        cluster.close()
    assert res.flown_designs == 8 and not res.failed
    _same(tmp_path, serial)


def test_flights_decide_threads_or_processes():
    """The thesis spec flies each trajectory for its tables' variations only: 116 flights
    (the study's 121 runs but Table 28's five unload-rate runs); a larger sweep, or
    workers asked for: processes."""
    assert flight_count(load_spec("thesis")) == 116
    assert not wants_processes(116)
    assert wants_processes(THREADS_MAX_FLIGHTS + 1)
    assert wants_processes(116, workers=2)
