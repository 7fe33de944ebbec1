"""The study through the node graph: a reduced (+-5 %) slice of the matrix flown by the
launcher in parallel workers (each in its own ROS domain), recorded, then reduced offline;
the graph's numbers equal the headless core's."""

from __future__ import annotations

import csv
import json
import subprocess

import pytest
from agility_metrics.study.driver import worker_domains
from agility_metrics.study.headless import fly_one
from agility_metrics.study.matrix import reduced_matrix
from agility_metrics.study.records import read_record, read_study_info
from agility_metrics.trajectory import trajectory_outputs
from conftest import AGILITY

pytestmark = [pytest.mark.graph, pytest.mark.slow]

RUNS = ("t3-baseline", "t3-tw_w_fixed+05")


def test_worker_domains_are_distinct_and_linux_safe(monkeypatch):
    monkeypatch.setenv("ROS_DOMAIN_ID", "7")
    d = worker_domains(8, seed=1)
    assert len(set(d)) == 8 and 7 not in d and all(1 <= x <= 101 for x in d)


@pytest.fixture(scope="module")
def graph_study(tmp_path_factory):
    out = tmp_path_factory.mktemp("graph_study")
    p = subprocess.run([str(AGILITY), "study", "--reduced", "--trajectories", "3",
                        "--no-metrics", "--runs", ",".join(RUNS), "--jobs", "2",
                        "--no-charts", "--out", str(out)], capture_output=True, text=True,
                       timeout=600)
    return out, p


def test_reduced_slice_through_the_graph(graph_study):
    out, p = graph_study
    assert p.returncode == 0, p.stderr[-2000:]
    assert "2 runs (graph, 2 jobs)" in p.stderr
    from agility_sim.aircraft import load_aircraft

    ac = load_aircraft("f99a")
    specs = {s.run_id: s for s in reduced_matrix(trajectories=(3,), metrics=False)}
    for rid in RUNS:
        rec = read_record(out / "bags" / rid)
        assert rec.mode == "graph" and rec.status == "completed"
        assert rec.history_source == "bag"
        info = read_study_info(out / "bags" / rid / rec.bag)  # the bag names its variation
        assert info["run_id"] == rid and info["variations"]
        head = trajectory_outputs(fly_one(specs[rid], ac).history)
        for k in ("time_s", "downrange_m", "altitude_m", "energy_ratio"):
            assert rec.outputs[k] == pytest.approx(head[k], rel=1e-9, abs=1e-9)
    rows = list(csv.DictReader((out / "tables" / "table_05.csv").open()))
    cell = next(r for r in rows if r["key"] == "time" and r["column"] == "tw_w_fixed")
    assert float(cell["ours"]) < 0 and cell["sign_agrees"] == "1"
    assert json.loads((out / "summary.json").read_text())["runs"] == 2
    assert not list(out.rglob("*.png"))  # --no-charts (the charts: test_study_charts.py)
