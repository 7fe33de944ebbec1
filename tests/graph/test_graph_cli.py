"""The command line through the graph: ``agility fly MANEUVER --bag DIR --json`` and
``agility replay BAG --json`` print the same ``metrics`` object as the headless run (to
1e-9), and two graph runs of the same maneuver record identical bags apart from wall-clock
fields (receive timestamps, recording start): every message equal, field for field."""

from __future__ import annotations

import json
import subprocess

import pytest
from support.graph import AGILITY, TMP, assert_json_metrics_agree, env

pytestmark = [pytest.mark.graph, pytest.mark.slow]

MANEUVER = "loaded_roll"


def agility(*args: str, timeout: float = 300) -> subprocess.CompletedProcess:
    return subprocess.run([str(AGILITY), *args], capture_output=True, text=True,
                          timeout=timeout, env=env())


@pytest.fixture(scope="module")
def headless_json():
    p = agility("fly", MANEUVER, "--headless", "--json")
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


@pytest.fixture(scope="module")
def graph_json():
    bag = TMP / "cli-fly"
    p = agility("fly", MANEUVER, "--bag", str(bag), "--json")
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout), bag


def test_fly_graph_json_matches_headless(headless_json, graph_json):
    out, bag = graph_json
    assert out["bag"] == str(bag) and out["graph_ok"] is True
    assert_json_metrics_agree(headless_json["metrics"], out["metrics"], "fly --json")
    for key in ("maneuver", "aircraft", "initial", "params", "dt_s", "completed",
                "end_reason", "events", "trajectory"):
        assert out[key] == headless_json[key], key


def test_replay_json_matches_headless(headless_json, graph_json):
    _, bag = graph_json
    p = agility("replay", str(bag), "--json")
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    assert_json_metrics_agree(headless_json["metrics"], out["metrics"], "replay --json")
    assert out["trajectory"] == headless_json["trajectory"]


def canonical(msg):
    """A message as nested tuples, floats by their bits (NaN == NaN). Raw CDR bytes are not
    compared: the serializer leaves alignment padding uninitialised."""
    import dataclasses
    import struct

    import numpy as np

    if dataclasses.is_dataclass(msg):
        return tuple(canonical(getattr(msg, f.name)) for f in dataclasses.fields(msg))
    if isinstance(msg, float):
        return struct.pack("<d", msg)
    if isinstance(msg, (list, tuple, np.ndarray)):
        return tuple(canonical(x) for x in msg)
    return msg


def test_two_graph_runs_record_identical_bags(graph_json):
    """Same messages on every topic, field for field; only wall-clock fields differ."""
    from agility_graph.launcher import run_card
    from agility_metrics.bag import open_bag
    from agility_sim.card import entry_of
    from agility_sim.maneuvers import build_maneuver

    _, bag1 = graph_json
    bag2 = TMP / "cli-fly-again"
    result = run_card([entry_of(build_maneuver(MANEUVER))], "f99a", bag2)
    assert result.ok, result.crashes
    a, b = open_bag(bag1), open_bag(bag2)
    assert a.topics == b.topics
    for topic in a.topics:
        if topic == "/agility/run_info":  # compared below, without the software version
            continue
        if topic == "/rosout":  # the nodes' log lines: wall-clock stamps, paths and pids
            continue
        ma = [canonical(m) for m in a.decoded(topic)]
        mb = [canonical(m) for m in b.decoded(topic)]
        assert len(ma) == len(mb), topic
        # the metric nodes publish in their own order; within one node it is fixed
        if topic in ("/agility/metrics", "/agility/metric"):
            ma, mb = sorted(ma), sorted(mb)
        diff = [k for k, (x, y) in enumerate(zip(ma, mb, strict=True)) if x != y]
        assert not diff, f"{topic} differs between two runs at {diff[:5]}: {ma[diff[0]]} != " \
            f"{mb[diff[0]]}"
    ia, ib = a.run_info(), b.run_info()
    ia.pop("software_version"), ib.pop("software_version")  # a commit may land in between
    assert ia == ib
    ta = [m.log_time_ns for m in a.of("/agility/state")]
    assert ta == sorted(ta)  # log times are the states' sim times
    assert ta == [m.log_time_ns for m in b.of("/agility/state")]
