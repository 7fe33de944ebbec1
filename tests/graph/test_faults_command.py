"""Malformed pilot commands (NaN, out of range, unknown mode) are clamped or rejected with
FLAG_COMMAND_REJECTED and a log line; the state never holds a NaN. Checked on the core's
conversion and on the real flight_dynamics node driven by a pilot in this test."""

from __future__ import annotations

import math
import subprocess
import time

import numpy as np
import pytest
from support.graph import TMP, env

pytestmark = [pytest.mark.graph, pytest.mark.slow]

REJECTED = 16


def _msg(**kw):
    from agility_msgs.msg import PilotCommand

    m = PilotCommand(roll_mode=0, roll_value=0.5, normal_mode=0, normal_value=3.0,
                     power_mode=0, power_value=1.0, speedbrake=0.0)
    for k, v in kw.items():
        setattr(m, k, v)
    return m


def _taken(msg):
    """(commands, problems) as flight_dynamics takes ``msg``: its CDR bytes, unpacked."""
    from agility_graph.convert import command_from_bytes
    from rclpy.serialization import serialize_message

    got = command_from_bytes(serialize_message(msg))
    return got.commands, got.problems


BAD = {
    "nan roll": dict(roll_value=math.nan),
    "inf load factor": dict(normal_value=math.inf),
    "power out of range": dict(power_value=5.0),
    "speedbrake out of range": dict(speedbrake=-2.0),
    "unknown roll mode": dict(roll_mode=7),
}


@pytest.mark.parametrize("case", list(BAD), ids=list(BAD))
def test_core_clamps_and_flags_a_malformed_command(case):
    from agility_sim.aircraft import load_aircraft
    from agility_sim.maneuvers import build_maneuver
    from agility_sim.maneuvers.runner import setup

    cmd, problems = _taken(_msg(**BAD[case]))
    assert problems
    sim, state = setup(build_maneuver("loaded_roll"), load_aircraft("f99a"), 0.01)
    for _ in range(3):
        state = sim.step(state, cmd)
        out = sim.outputs(state)
        assert int(state.flags) & REJECTED
        assert all(np.all(np.isfinite(v)) for v in out)


def test_good_command_is_not_flagged():
    _, problems = _taken(_msg())
    assert problems == []


def test_flight_dynamics_node_rejects_malformed_commands():
    """A pilot sends good and bad commands to the real node (lockstep, standalone)."""
    import rclpy
    from agility_graph.launcher import executable
    from agility_graph.qos import COMMAND, STATE
    from agility_msgs.msg import AircraftState, PilotCommand
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.signals import SignalHandlerOptions

    schedule = {3: BAD["nan roll"], 4: BAD["power out of range"], 5: BAD["unknown roll mode"],
                6: BAD["inf load factor"], 7: BAD["speedbrake out of range"]}
    last = 12
    log = (TMP / "fd-malformed.log").open("w")
    proc = subprocess.Popen([str(executable("agility_graph", "flight_dynamics")), "--ros-args",
                             "-p", "aircraft:=f99a"], stdout=log, stderr=subprocess.STDOUT,
                            env=env())
    ctx = Context()
    rclpy.init(context=ctx, signal_handler_options=SignalHandlerOptions.NO)
    states: dict[int, AircraftState] = {}
    try:
        node = rclpy.create_node("test_pilot", context=ctx)
        pub = node.create_publisher(PilotCommand, COMMAND.name, COMMAND.qos)

        def on_state(s: AircraftState) -> None:
            states[int(s.step)] = s
            if s.step < last:
                m = _msg(**schedule.get(int(s.step), {}))
                m.maneuver_index, m.step = s.maneuver_index, s.step
                pub.publish(m)

        node.create_subscription(AircraftState, STATE.name, on_state, STATE.qos)
        ex = SingleThreadedExecutor(context=ctx)
        ex.add_node(node)
        deadline = time.monotonic() + 120
        while last not in states and time.monotonic() < deadline and proc.poll() is None:
            ex.spin_once(timeout_sec=0.05)
        ex.shutdown()
        node.destroy_node()
    finally:
        rclpy.try_shutdown(context=ctx)
        proc.send_signal(2)
        proc.wait(timeout=30)
        log.close()
    assert sorted(states) == list(range(last + 1))
    for k, s in states.items():
        values = [getattr(s, f) for f in s.get_fields_and_field_types()
                  if isinstance(getattr(s, f), float)]
        assert all(math.isfinite(v) for v in values), f"step {k} holds a non-finite value"
        assert bool(s.flags & REJECTED) == (k - 1 in schedule), f"step {k}: flags {s.flags}"
    text = (TMP / "fd-malformed.log").read_text()
    lines = [x for x in text.splitlines() if "malformed command clamped" in x]
    assert len(lines) == len(schedule), text
    assert "roll_value=nan" in text and "roll_mode=7" in text and "power_value=5.0" in text
