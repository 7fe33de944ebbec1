"""Bag round trips: what the writer records is read back independently by rosbags
(AnyReader, types from the embedded definitions) and by the mcap library (mcap_ros2
decoder), for a unit-written bag and the committed reference bag (the graph's recorded bag:
tests/graph/test_graph_card.py).
The writer's crash tolerance: a process killed while writing leaves every closed chunk
readable."""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from support.bag_readers import history_of, states_mcap, states_rosbags
from support.graph import env

pytestmark = [pytest.mark.graph, pytest.mark.slow]

REFERENCE = Path(__file__).resolve().parents[2] / "bags" / "reference" / "loaded_roll"


def _rclpy_messages():
    """A few messages of every agility type, serialised by rclpy (real ROS CDR)."""
    from agility_msgs.msg import (
        AgilityMetric,
        AgilityMetricArray,
        AircraftState,
        ManeuverEvent,
        PilotCommand,
    )
    from rclpy.serialization import serialize_message

    s = AircraftState(maneuver_index=2, step=7, time_s=0.07, mach=0.4, altitude_m=3048.0,
                      heading_rad=-1.25, flags=16 | 256, normal_load_factor=3.9)
    s.header.stamp.sec, s.header.stamp.nanosec, s.header.frame_id = 12, 345, "ned"
    c = PilotCommand(step=7, roll_mode=1, roll_value=math.nan, normal_value=9.5,
                     power_value=0.25, speedbrake=1.0)
    e = ManeuverEvent(step=7, time_s=0.07, maneuver="loaded_roll", phase="roll",
                      event=ManeuverEvent.CAPTURE, reason="bank captured")
    m = AgilityMetric(name="torsional_agility_rad_s2", value=0.287, units="rad/s^2",
                      valid=True, maneuver="loaded_roll", window_start_s=2.0,
                      window_end_s=3.1, mach=0.41, altitude_m=3050.0, load_factor=3.9)
    a = AgilityMetricArray(node="metric_ta", maneuver="loaded_roll", maneuver_index=2,
                           metrics=[m, m])
    return [("/agility/state", "agility_msgs/msg/AircraftState", s),
            ("/agility/command", "agility_msgs/msg/PilotCommand", c),
            ("/agility/event", "agility_msgs/msg/ManeuverEvent", e),
            ("/agility/metric", "agility_msgs/msg/AgilityMetric", m),
            ("/agility/metrics", "agility_msgs/msg/AgilityMetricArray", a)], serialize_message


def _same(a, b) -> bool:
    if isinstance(a, float):
        return (math.isnan(a) and math.isnan(b)) or a == b
    return a == b


@pytest.fixture(scope="module")
def unit_bag(tmp_path_factory):
    from agility_metrics.bag import BagWriter

    msgs, ser = _rclpy_messages()
    path = tmp_path_factory.mktemp("rt") / "unit"
    w = BagWriter(path)
    for topic, typ, _ in msgs:
        w.add_topic(topic, typ)
    for k, (topic, _, m) in enumerate(msgs):
        w.write(topic, 1000 + k, ser(m))
    w.set_custom_data("agility.run_info", '{"x": 1}')
    w.close()
    return path, msgs


def test_unit_bag_read_by_rosbags(unit_bag):
    from rosbags.highlevel import AnyReader

    path, msgs = unit_bag
    with AnyReader([path]) as r:
        got = [(c.topic, r.deserialize(raw, c.msgtype)) for c, _, raw in r.messages()]
    assert [t for t, _ in got] == [t for t, _, _ in msgs]
    state = got[0][1]
    assert (state.maneuver_index, state.step, state.time_s, state.flags) == (2, 7, 0.07, 272)
    assert state.header.stamp.sec == 12 and state.header.frame_id == "ned"
    assert math.isnan(got[1][1].roll_value) and got[1][1].normal_value == 9.5
    assert got[2][1].reason == "bank captured"
    arr = got[4][1]
    assert arr.node == "metric_ta" and [x.value for x in arr.metrics] == [0.287, 0.287]


def test_unit_bag_read_by_mcap(unit_bag):
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    path, msgs = unit_bag
    with next(path.glob("*.mcap")).open("rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        got = [(ch.topic, m) for _, ch, _, m in reader.iter_decoded_messages()]
        summary = reader.get_summary()
    assert [t for t, _ in got] == [t for t, _, _ in msgs]
    for (_, _, want), (_, have) in zip(msgs, got, strict=True):
        for field in want.get_fields_and_field_types():
            if field in ("header", "metrics"):
                continue
            assert _same(getattr(want, field), getattr(have, field)), field
    assert got[4][1].metrics[1].name == "torsional_agility_rad_s2"
    assert summary.statistics.message_count == len(msgs)


def test_definitions_are_embedded_with_their_units(unit_bag):
    """Every schema is the full .msg text (comments with the SI units included)."""
    from mcap.reader import make_reader

    path, _ = unit_bag
    with next(path.glob("*.mcap")).open("rb") as f:
        schemas = {s.name: s.data.decode() for s in make_reader(f).get_summary()
                   .schemas.values()}
    state = schemas["agility_msgs/msg/AircraftState"]
    assert "float64 true_airspeed_mps            # true airspeed V [m/s]" in state
    assert "MSG: std_msgs/Header" in state and "MSG: builtin_interfaces/Time" in state


def test_custom_data_in_metadata(unit_bag):
    from agility_metrics.bag import open_bag

    path, _ = unit_bag
    assert open_bag(path).custom_data["agility.run_info"] == '{"x": 1}'


@pytest.mark.parametrize("reader", [states_rosbags, states_mcap], ids=["rosbags", "mcap"])
def test_reference_bag_read_independently(reader):
    states = reader(REFERENCE)
    h = history_of(states, 0)
    assert len(h["time_s"]) > 100 and np.all(np.diff(h["time_s"]) > 0)


def test_killed_writer_leaves_closed_chunks_readable(tmp_path):
    """A process that writes and is SIGKILLed: every message of its closed chunks is back."""
    from agility_metrics.bag import open_bag

    bag = tmp_path / "killed"
    code = textwrap.dedent(f"""
        import os, signal
        from agility_metrics.bag import BagWriter
        w = BagWriter({str(bag)!r}, chunk_size=4096)
        w.add_topic("/chatter", "std_msgs/msg/String")
        for k in range(1000):
            data = ("%04d" % k).encode()
            w.write("/chatter", k, b"\\x00\\x01\\x00\\x00\\x05\\x00\\x00\\x00" + data + b"\\x00")
        os.kill(os.getpid(), signal.SIGKILL)
    """)
    p = subprocess.run([sys.executable, "-c", code], env=env(), timeout=120)
    assert p.returncode == -signal.SIGKILL
    b = open_bag(bag, recover=True)
    got = [x.data for x in b.decoded("/chatter")]
    # all closed chunks (about 4 KiB each) survive; at most the open chunk is lost
    assert 800 < len(got) <= 1000
    assert got == [f"{k:04d}" for k in range(len(got))]
    assert os.path.getsize(next(bag.glob("*.mcap"))) > 0
