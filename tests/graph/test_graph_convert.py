"""The node-side conversions are exact (float64 and uint32 end to end), so a graph run can
equal the headless run bit for bit; the card and run description survive their encoding."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from rclpy.serialization import deserialize_message, serialize_message


@pytest.fixture(scope="module")
def flown():
    from agility_sim.aircraft import load_aircraft
    from agility_sim.maneuvers import build_maneuver
    from agility_sim.maneuvers.runner import ManeuverRunner, setup

    man = build_maneuver("loaded_roll")
    sim, state = setup(man, load_aircraft("f99a"), 0.01)
    runner = ManeuverRunner(man, 0.01)
    out = sim.outputs(state)
    runner.start(out)
    for _ in range(50):
        cmd, _ = runner.update(out)
        state = sim.step(state, cmd)
        out = sim.outputs(state)
    return sim, state, out, runner


def test_state_round_trip_is_exact(flown):
    """The node's bytes decode with rclpy to the outputs, and rclpy's bytes decode back."""
    from agility_graph.convert import state_bytes, state_from_bytes
    from agility_msgs.msg import AircraftState
    from agility_sim.maneuvers.runner import pack_outputs

    _, state, out, _ = flown
    msg = deserialize_message(state_bytes(out, 3, 50, 123_456_789), AircraftState)
    for f in out._fields:
        assert float(getattr(msg, f)) == float(getattr(out, f)), f
    assert (msg.maneuver_index, msg.step, msg.header.stamp.nanosec) == (3, 50, 123_456_789)
    assert msg.header.frame_id == "ned"
    back = state_from_bytes(serialize_message(msg))
    assert (back.maneuver_index, back.step, back.stamp_ns) == (3, 50, 123_456_789)
    assert np.array_equal(back.outputs, pack_outputs(out))


def test_history_from_messages_is_exact(flown):
    from agility_graph.convert import history_from_msgs, state_msg

    _, _, out, _ = flown
    msgs = [state_msg(out, 0, k, k) for k in range(3)]
    h = history_from_msgs(msgs)
    assert list(h) == list(out._fields)
    assert h["flags"].dtype == np.uint32 and h["mach"].dtype == np.float64
    assert np.all(h["mach"] == float(out.mach))


def test_commands_round_trip_is_exact(flown):
    from agility_graph.convert import command_bytes, command_from_bytes
    from agility_msgs.msg import PilotCommand

    _, _, out, runner = flown
    cmd, _ = runner.update(out)
    msg = deserialize_message(command_bytes(cmd, 0, 51, 5), PilotCommand)
    assert [float(getattr(msg, f)) for f in cmd._fields] == [float(x) for x in cmd]
    back = command_from_bytes(serialize_message(msg))
    assert back.problems == [] and (back.maneuver_index, back.step) == (0, 51)
    for a, b in zip(cmd, back.commands, strict=True):
        assert float(a) == float(b)


def test_the_pilot_gives_the_same_command_from_a_message(flown):
    """The maneuver script's runner, fed the state as the node takes it (bytes)."""
    import copy

    from agility_graph.convert import state_bytes, state_from_bytes

    _, _, out, runner = flown
    twin = copy.deepcopy(runner)
    a, _ = runner.update(out)
    b, _ = twin.update(state_from_bytes(state_bytes(out, 0, 51, 0)).outputs)
    assert [float(x) for x in a] == [float(x) for x in b]


FLAT = ("agility_msgs/msg/AircraftState", "agility_msgs/msg/PilotCommand",
        "agility_msgs/msg/ManeuverEvent", "rosgraph_msgs/msg/Clock",
        "geometry_msgs/msg/PoseStamped", "builtin_interfaces/msg/Time")


@pytest.mark.parametrize("type_name", FLAT)
def test_flat_codec_equals_rclpy(type_name):
    """Every field distinct (strings of several lengths, so the alignment after them
    moves): the codec's bytes decode with rclpy, and rclpy's bytes decode with the codec,
    to the same values; the lengths agree."""
    from agility_graph.cdr import FlatCodec, flat_fields
    from agility_graph.qos import message_class

    cls = message_class(type_name)
    codec = FlatCodec(cls)
    types = dict(flat_fields(cls))
    for n_chars in (0, 1, 3, 6):
        values = [(k + 0.25 if types[n] in ("double", "float") else
                   (k % 2 == 1 if types[n] == "boolean" else k))
                  for k, n in enumerate(codec.names)]
        strings = tuple("x" * (n_chars + k) for k in range(len(codec.string_names)))
        raw = codec.pack(values, strings)
        msg = deserialize_message(raw, cls)
        for n, v in zip(codec.names, values, strict=True):
            got = msg
            for part in n.split("."):
                got = getattr(got, part)
            assert got == v, n
        ref = serialize_message(msg)
        assert len(ref) == len(raw)
        assert codec.unpack(ref) == (tuple(values), strings)
        if strings:
            assert codec.fixed(strings)(*values) == raw


def test_flat_codec_refuses_what_it_cannot_lay_out():
    from agility_graph.cdr import FlatCodec
    from agility_msgs.msg import AircraftState
    from nav_msgs.msg import Path

    with pytest.raises(TypeError, match="poses"):
        FlatCodec(Path)
    codec = FlatCodec(AircraftState)
    raw = codec.fixed(("ned",))(*range(len(codec.names)))
    with pytest.raises(ValueError, match="too short"):
        codec.unpack(raw[:100])
    with pytest.raises(ValueError, match="little-endian"):
        codec.unpack(b"\x00\x00" + raw[2:])


def test_metric_round_trip_is_exact():
    from agility_graph.convert import metric_msg, result_from_msg
    from agility_metrics.maneuver_metrics import MetricResult
    from agility_msgs.msg import AgilityMetric

    r = MetricResult("dt_m_s", 8023.251409680019, "m*s", True, "", 0.0, 9.903529068972526,
                     0.4, 3048.0, 1.0)
    bad = MetricResult("a_lat_per_m2_s2", math.nan, "1/(m^2*s^2)", False, "energy held")
    for x in (r, bad):
        m = deserialize_message(serialize_message(metric_msg(x, "combat_cycle", 2, 7)),
                                AgilityMetric)
        y = result_from_msg(m)
        assert y.name == x.name and y.valid == x.valid and y.reason == x.reason
        for f in ("value", "window_start_s", "window_end_s", "mach", "altitude_m",
                  "load_factor"):
            a, b = getattr(x, f), getattr(y, f)
            assert (math.isnan(a) and math.isnan(b)) or a == b
        assert m.maneuver_index == 2 and m.source == AgilityMetric.SOURCE_LIVE


def test_card_entry_and_run_info_survive_encoding():
    from agility_sim.aircraft import load_aircraft
    from agility_sim.card import (
        aircraft_from_info,
        card_from_info,
        decode_entry,
        encode_entry,
        entry_of,
        run_info,
    )
    from agility_sim.maneuvers import build_maneuver

    man = build_maneuver("loaded_roll", {"roll_angle_deg": 45.0}, mach=0.5, altitude_ft=5000)
    e = entry_of(man)
    assert e.overrides == {"roll_angle_deg": 45.0}
    assert decode_entry(encode_entry(e)).build().params == man.params
    assert math.isinf(man.params["load_factor"])
    ac = load_aircraft("f99a")
    info = json.loads(json.dumps(run_info(ac, [e], 0.01, "lockstep", "agility test"),
                                 allow_nan=False))
    assert info["maneuvers"][0]["params"]["load_factor"] == "inf"
    assert card_from_info(info)[0].build().params == man.params
    assert aircraft_from_info(info).text == ac.text


def test_metric_families_cover_every_metric_once():
    from agility_graph.nodes.metric import FAMILIES, family_of

    names = ["dt_m_s", "v_over_vc", "combat_cycle_time_s", "energy_agility_m_s",
             "a_lat_per_m2_s2", "torsional_agility_rad_s2", "axial_agility_mps2",
             "pitch_agility_s", "herbst_turn_rad_s2", "mcatee_bleed_rate_mps2",
             "some_future_metric"]
    fams = {n: family_of(n) for n in names}
    assert set(fams.values()) <= set(FAMILIES)
    assert fams["dt_m_s"] == "kalviste" and fams["a_lat_per_m2_s2"] == "dorn"
    assert fams["some_future_metric"] == "pa"  # the catch-all: nothing is dropped


def test_discovery_counts_follow_the_graph():
    from agility_graph.launcher import card_graph
    from agility_sim.card import CardEntry

    specs = card_graph([CardEntry("loaded_roll")], "f99a", None)
    from agility_graph.launcher import expected_counts

    expected_counts(specs)
    fd = next(s for s in specs if s.name == "flight_dynamics")
    counts = dict(x.split("=") for x in fd.params["expected_subscribers"])
    assert counts["/agility/state"] == "8"  # pilot, six metric nodes, recorder
    assert counts["/agility/run_info"] == "7"  # six metric nodes, recorder
    ms = next(s for s in specs if s.name == "maneuver_script")
    counts = dict(x.split("=") for x in ms.params["expected_subscribers"])
    assert counts["/agility/event"] == "9"  # flight dynamics, metrics, recorder, launcher
    assert all(s.params["wait_for_go"] for s in specs)


def test_state_row_equals_the_message(flown):
    """The metric nodes' StateRow of the bytes: every field as rclpy reads the message."""
    from agility_graph.convert import StateRow, state_bytes, state_row
    from agility_msgs.msg import AircraftState

    _, _, out, _ = flown
    raw = state_bytes(out, 2, 77, 5_000_000_123)
    msg = deserialize_message(raw, AircraftState)
    row = state_row(serialize_message(msg))
    assert (row.stamp_ns, row.maneuver_index, row.step) == (5_000_000_123, 2, 77)
    for f in StateRow._fields[3:]:
        assert getattr(row, f) == getattr(msg, f), f
