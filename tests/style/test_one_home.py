"""One home for each fact, and the places that must agree with it do.

* units: standard gravity and the unit factors are defined only in ``agility_sim.units``;
* event kinds: ``agility_sim.events.EventKind`` = the ``ManeuverEvent`` constants, and no
  module compares an event with a bare 3 or 4;
* state channels: ``Outputs`` = ``AircraftState`` fields = ``agility_sim.channels``;
* state flags: ``agility_sim.state.FLAG_*`` = the ``AircraftState`` constants;
* topics: the graph's QoS table names exactly the topics of ``agility_metrics.bag.topics``;
* metric families: the launcher, the metric node and setup.py take them from the registry
  (one ``metric`` executable, not one per family).
"""

from __future__ import annotations

import re

import pytest
from conftest import ROOT

SRC = ROOT / "ros2_ws" / "src"
PY_DIRS = (SRC, ROOT / "tests", ROOT / "benchmarks", ROOT / "tools")


def python_files():
    for d in PY_DIRS:
        for p in sorted(d.rglob("*.py")):
            if not any(part in ("build", "install", "log", "__pycache__") for part in p.parts):
                yield p


def test_physical_constants_are_defined_once():
    """Standard gravity, and constants named like a unit, are defined only in units.py (a
    test may still state a printed value in its own units, as a literal)."""
    units = SRC / "agility_sim" / "agility_sim" / "units.py"
    patterns = {"standard gravity": r"9\.80665",
                "a constant named like a unit": r"^\s*(G0?|G0_MPS2|FT|FT_M|KT|KT_MPS|DEG|D2R|LBF|"
                                                r"LBF_N)\s*=\s*[\d.(]"}
    bad = []
    for p in python_files():
        if p == units:
            continue
        for i, line in enumerate(p.read_text().splitlines(), 1):
            for what, pat in patterns.items():
                if re.search(pat, line):
                    bad.append(f"{p.relative_to(ROOT)}:{i}: {what}: {line.strip()}")
    assert not bad, "define it in agility_sim.units:\n" + "\n".join(bad)


def test_event_kinds_equal_the_message_constants():
    msg = pytest.importorskip("agility_msgs.msg")
    from agility_sim.events import EVENT_NAMES, EventKind

    for k in EventKind:
        assert getattr(msg.ManeuverEvent, k.name) == k.value
    consts = {n for n in dir(msg.ManeuverEvent) if n.isupper() and not n.startswith("_")
              and isinstance(getattr(msg.ManeuverEvent, n), int)}
    assert consts == set(EVENT_NAMES)


def test_no_bare_event_codes():
    """Events are compared with EventKind, never with a bare 3 or 4."""
    pat = re.compile(r"\.event\)?\s*(==|!=|in)\s*\(?\s*[34]\b")
    bad = [f"{p.relative_to(ROOT)}:{i}: {line.strip()}"
           for p in python_files() for i, line in enumerate(p.read_text().splitlines(), 1)
           if pat.search(line)]
    assert not bad, "\n".join(bad)


def test_state_channels_agree():
    msg = pytest.importorskip("agility_msgs.msg")
    from agility_sim.channels import CHANNELS, TIME
    from agility_sim.sim import Outputs

    fields = list(msg.AircraftState.get_fields_and_field_types())
    assert fields[:3] == ["header", "maneuver_index", "step"]
    assert list(Outputs._fields) == fields[3:]
    assert [TIME, *CHANNELS] == list(Outputs._fields)


def test_state_flags_agree():
    msg = pytest.importorskip("agility_msgs.msg")
    from agility_sim import state

    ours = {n: getattr(state, n) for n in dir(state) if n.startswith("FLAG_")}
    theirs = {n: getattr(msg.AircraftState, n) for n in dir(msg.AircraftState)
              if n.startswith("FLAG_")}
    assert ours == theirs


def test_graph_topics_are_the_table():
    pytest.importorskip("rclpy")
    from agility_graph import qos
    from agility_metrics.bag import topics

    assert {t.name: (t.type, t.recorded) for t in qos.TOPICS.values()} == {
        t.name: (t.type, t.recorded) for t in topics.TOPIC_NAMES.values()}


def test_no_topic_name_literal_outside_the_table():
    """The product names its topics through the table only (tests may spell them out)."""
    table = SRC / "agility_metrics" / "agility_metrics" / "bag" / "topics.py"
    pat = re.compile(r"[\"'](/agility/[a-z_]+|/aircraft_state|/maneuver_event|/agility_metric)"
                     r"[\"']")
    bad = [f"{p.relative_to(ROOT)}:{i}: {line.strip()}"
           for p in sorted(SRC.rglob("*.py")) if p != table and "launch" not in p.parts
           for i, line in enumerate(p.read_text().splitlines(), 1) if pat.search(line)]
    assert not bad, "\n".join(bad)


def test_metric_families_come_from_the_registry():
    pytest.importorskip("rclpy")
    from agility_graph.launcher import METRIC_FAMILIES, metric_specs
    from agility_graph.nodes import metric
    from agility_metrics.metrics.registry import NODE_FAMILIES

    assert METRIC_FAMILIES == NODE_FAMILIES == metric.FAMILIES
    specs = metric_specs(NODE_FAMILIES)
    assert {s.executable for s in specs} == {"metric"}
    assert [s.params["family"] for s in specs] == list(NODE_FAMILIES)
    setup = (SRC / "agility_graph" / "setup.py").read_text()
    scripts = re.findall(r"'(\w+) = agility_graph\.nodes\.", setup)
    assert sorted(scripts) == ["flight_dynamics", "maneuver_script", "metric", "player",
                               "recorder"]
