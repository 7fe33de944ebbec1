"""A failed study run carries its failure class, set where the failure arises: the graph
around the run (tried once more, in another ROS domain) or the run itself (not). The retry
reads that class, never the reason's wording; records written before the class existed
still read."""

from __future__ import annotations

import json

import pytest
from agility_metrics.study.driver import GRAPH_ATTEMPTS, graph_worker
from agility_metrics.study.matrix import RunSpec, Variation
from agility_metrics.study.records import (
    FAILURE_GRAPH,
    FAILURE_RUN,
    RECORD_FILE,
    RunRecord,
    failed,
    read_record,
    write_record,
)

SPEC = RunSpec("t3-x0", "trajectory", 3, "design", "max_accel", 0.2728, 10000.0, {},
               (Variation("tw_w_fixed", 0.0),), "t3_design")


class Flyer:
    """A graph flyer that fails with the given records, then completes; it notes the ROS
    domain of every attempt."""

    def __init__(self, *failures: RunRecord) -> None:
        self.failures = list(failures)
        self.domains: list[str] = []

    def __call__(self, spec, aircraft, bags, dt_s):
        import os

        self.domains.append(os.environ["ROS_DOMAIN_ID"])
        if self.failures:
            return self.failures.pop(0)
        return RunRecord(spec, "completed", "", aircraft, dt_s, "graph", 1.0)


# reasons that read like the other class: the class decides, not the words
GRAPH_FAILURE = failed(SPEC, "maneuver 0 stalled: no progress for 60 s", FAILURE_GRAPH,
                       "f99a", "graph")
RUN_FAILURE = failed(SPEC, "node 'x' says: discovery of the bag failed, interrupted",
                     FAILURE_RUN, "f99a", "graph")


def test_a_graph_failure_is_tried_again_in_another_domain(tmp_path):
    fly = Flyer(GRAPH_FAILURE)
    [out] = graph_worker(SPEC, "f99a", str(tmp_path), 0.01, fly, 17)
    assert out.status == "completed"
    assert len(fly.domains) == 2 and fly.domains[0] == "17" and fly.domains[1] != "17"
    assert read_record(tmp_path / SPEC.run_id).status == "completed"


def test_a_failure_of_the_run_itself_is_not_tried_again(tmp_path):
    fly = Flyer(RUN_FAILURE)
    [out] = graph_worker(SPEC, "f99a", str(tmp_path), 0.01, fly, 17)
    assert out.status == "failed" and fly.domains == ["17"]
    rec = read_record(tmp_path / SPEC.run_id)
    assert (rec.status, rec.failure, rec.reason) == ("failed", FAILURE_RUN, RUN_FAILURE.reason)


def test_graph_failures_are_tried_at_most_graph_attempts_times(tmp_path):
    fly = Flyer(*[GRAPH_FAILURE] * (GRAPH_ATTEMPTS + 1))
    [out] = graph_worker(SPEC, "f99a", str(tmp_path), 0.01, fly, 17)
    assert out.status == "failed" and len(fly.domains) == GRAPH_ATTEMPTS
    assert read_record(tmp_path / SPEC.run_id).failure == FAILURE_GRAPH


def test_an_error_of_the_flyer_is_the_runs_own(tmp_path):
    def fly(spec, aircraft, bags, dt_s):
        raise ValueError("discovery")  # the wording of a graph failure, as an exception

    [out] = graph_worker(SPEC, "f99a", str(tmp_path), 0.01, fly, 17)
    rec = read_record(tmp_path / SPEC.run_id)
    assert out.status == "failed" and rec.failure == FAILURE_RUN
    assert rec.reason == "ValueError: discovery"


def test_a_record_from_before_the_failure_class_reads(tmp_path):
    d = write_record(tmp_path, failed(SPEC, "no bag recorded", FAILURE_GRAPH, "f99a", "graph"))
    meta = json.loads((d / RECORD_FILE).read_text())
    assert meta["failure"] == FAILURE_GRAPH
    del meta["failure"]
    (d / RECORD_FILE).write_text(json.dumps(meta))
    rec = read_record(d)
    assert (rec.status, rec.reason, rec.failure) == ("failed", "no bag recorded", "")


def test_an_unknown_failure_class_is_a_one_line_error(tmp_path):
    d = write_record(tmp_path, failed(SPEC, "x", FAILURE_RUN, "f99a", "graph"))
    meta = json.loads((d / RECORD_FILE).read_text())
    (d / RECORD_FILE).write_text(json.dumps({**meta, "failure": "cosmic rays"}))
    with pytest.raises(ValueError, match="'failure' is 'cosmic rays'; allowed: '', 'graph', "
                                         "'run'") as exc:
        read_record(d)
    assert "\n" not in str(exc.value)
