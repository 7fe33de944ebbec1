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
    from agility_graph.convert import outputs_from_msg, state_msg
    from agility_msgs.msg import AircraftState

    _, state, out, _ = flown
    msg = deserialize_message(serialize_message(state_msg(out, 3, 50, 123_456_789)),
                              AircraftState)
    back = outputs_from_msg(msg)
    for f in out._fields:
        assert float(getattr(back, f)) == float(getattr(out, f)), f
    assert back.flags.dtype == np.uint32
    assert (msg.maneuver_index, msg.step, msg.header.stamp.nanosec) == (3, 50, 123_456_789)


def test_history_from_messages_is_exact(flown):
    from agility_graph.convert import history_from_msgs, state_msg

    _, _, out, _ = flown
    msgs = [state_msg(out, 0, k, k) for k in range(3)]
    h = history_from_msgs(msgs)
    assert list(h) == list(out._fields)
    assert h["flags"].dtype == np.uint32 and h["mach"].dtype == np.float64
    assert np.all(h["mach"] == float(out.mach))


def test_commands_round_trip_is_exact(flown):
    from agility_graph.convert import command_msg, commands_from_msg
    from agility_msgs.msg import PilotCommand

    _, _, out, runner = flown
    cmd, _ = runner.update(out)
    msg = deserialize_message(serialize_message(command_msg(cmd, 0, 51, 5)), PilotCommand)
    back, problems = commands_from_msg(msg)
    assert problems == []
    for a, b in zip(cmd, back, strict=True):
        assert float(a) == float(b)


def test_the_pilot_gives_the_same_command_from_a_message(flown):
    """The maneuver script's runner, fed the state rebuilt from its message."""
    import copy

    from agility_graph.convert import outputs_from_msg, state_msg

    _, _, out, runner = flown
    twin = copy.deepcopy(runner)
    a, _ = runner.update(out)
    b, _ = twin.update(outputs_from_msg(state_msg(out, 0, 51, 0)))
    assert [float(x) for x in a] == [float(x) for x in b]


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
