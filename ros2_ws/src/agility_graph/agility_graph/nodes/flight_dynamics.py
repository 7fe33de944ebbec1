"""``flight_dynamics``: integrates the point-mass core from PilotCommand and publishes
AircraftState, /clock, PoseStamped and Path (and the latched run description).

Time: the node owns sim time. In ``lockstep`` mode (the default) it advances step k only
once the command for step k has arrived, so a graph run is deterministic and equals the
headless run. In ``realtime`` mode it steps on the wall clock at 1/dt and uses the latest
command (late commands are counted). A maneuver ends on its closing event (END, ABORT,
LIMIT); the next one of the card starts from its own initial condition, with the run time
(header stamps, /clock) continuing monotonically.

Parameters: aircraft (bundled name or YAML path), maneuvers (card entries, JSON), dt_s,
mode, clock_period_s and pose_period_s (sim-time periods of /clock and the pose; 0 = every
step), path_pose_period_s, path_period_s, software_version, and the handshake parameters.
"""

from __future__ import annotations

import json
import time

import numpy as np
from agility_msgs.msg import ManeuverEvent
from agility_sim.aircraft import load_aircraft
from agility_sim.card import CardEntry, decode_entry, encode_entry, run_info
from agility_sim.events import is_closing
from agility_sim.maneuvers.runner import setup
from agility_sim.state import FLAG_COMMAND_REJECTED
from nav_msgs.msg import Path
from std_msgs.msg import String

from agility_graph.convert import (
    CommandIn,
    checked_commands,
    clock_bytes,
    command_from_bytes,
    ns_to_time,
    pose_bytes,
    pose_msg,
    seconds_to_ns,
    state_bytes,
)
from agility_graph.graph_node import GraphNode, run_node
from agility_graph.qos import CLOCK, COMMAND, EVENT, PATH, POSE, RUN_INFO, STATE

MODES = ("lockstep", "realtime")
SLEEP_WINDOW_S = 0.002  #: realtime: the last part of a period is slept, not spun
DEFAULT_CARD = [encode_entry(CardEntry("combat_cycle"))]


class FlightDynamics(GraphNode):
    """The executive of the graph: one Simulation stepped by PilotCommand messages."""

    def __init__(self) -> None:
        super().__init__("flight_dynamics", default_subscribers={STATE.name: 1},
                         default_publishers={COMMAND.name: 1})
        self.aircraft = load_aircraft(self.param("aircraft", "f99a"))
        self.card = [decode_entry(s) for s in self.param("maneuvers", DEFAULT_CARD)]
        self.maneuvers = [e.build() for e in self.card]
        self.dt_s = float(self.param("dt_s", 0.01))
        self.mode = str(self.param("mode", "lockstep"))
        if self.mode not in MODES:
            raise ValueError(f"parameter mode={self.mode!r}: allowed {', '.join(MODES)}")
        self.clock_period_s = float(self.param("clock_period_s", 0.0))
        self.pose_period_s = float(self.param("pose_period_s", 0.0))
        self.path_pose_period_s = float(self.param("path_pose_period_s", 0.1))
        self.path_period_s = float(self.param("path_period_s", 1.0))
        version = str(self.param("software_version", ""))

        self.state_pub = self.pub(STATE)
        self.clock_pub = self.pub(CLOCK)
        self.pose_pub = self.pub(POSE)
        self.path_pub = self.pub(PATH)
        self.info_pub = self.pub(RUN_INFO)
        self.sub(COMMAND, self.on_command, raw=True)  # CDR bytes, unpacked in one call
        self.sub(EVENT, self.on_event)
        # load the kernels before ready, not at the first maneuver's start
        sim, state = setup(self.maneuvers[0], self.aircraft, self.dt_s)
        sim.outputs(sim.step(state, sim.hold_commands(state)))
        info = run_info(self.aircraft, self.card, self.dt_s, self.mode, version)
        self.info_pub.publish(String(data=json.dumps(info, sort_keys=True)))

        self.index = -1  #: maneuver being flown (-1 before the first)
        self.active = False
        self.finished = False
        self.offset_ns = 0  #: run time of the current maneuver's start [ns]
        self.sim = None
        self.state = None
        self.step = 0
        self.end_stamp_ns = 0
        self.path = Path()
        self.next_path_pose_s = 0.0
        self.next_path_pub_s = 0.0
        self.next_clock_s = 0.0
        self.next_pose_s = 0.0
        self.latest_cmd: CommandIn | None = None
        self.deadline = 0.0
        self.last_step_time: float | None = None
        self.periods: list[float] = []  # realtime: wall-clock step periods [s]
        self.late = 0
        self.rejected = 0
        self.published = 0
        self.get_logger().info(
            f"{self.aircraft.name}: {len(self.card)} maneuver(s), dt {self.dt_s} s, {self.mode}")

    # -- maneuver sequencing ---------------------------------------------------------------
    def on_ready(self) -> None:
        self.maybe_start()

    def on_go(self, maneuver_index: int) -> None:
        self.maybe_start()

    def maybe_start(self) -> None:
        nxt = self.index + 1
        if self.active or self.finished or not self.released(nxt):
            return
        if nxt >= len(self.maneuvers):
            self.finished = True
            return
        self.index = nxt
        man = self.maneuvers[nxt]
        self.sim, self.state = setup(man, self.aircraft, self.dt_s)
        self.step = 0
        self.active = True
        self.latest_cmd = None
        self.path = Path()
        self.path.header.frame_id = "map"
        self.next_path_pose_s = 0.0
        self.next_path_pub_s = 0.0
        self.next_clock_s = 0.0
        self.next_pose_s = 0.0
        self.get_logger().info(f"maneuver {nxt}: {man.name} at M {man.mach:g}, "
                               f"{man.altitude_ft:,.0f} ft")
        self.publish_state()
        self.deadline = time.monotonic() + self.dt_s
        self.last_step_time = None

    def on_event(self, msg: ManeuverEvent) -> None:
        if not self.active or msg.maneuver_index != self.index:
            return
        if is_closing(msg):
            self.active = False
            self.publish_path(force=True)
            self.offset_ns = self.end_stamp_ns + seconds_to_ns(self.dt_s)
            self.get_logger().info(f"maneuver {self.index} ended at step {msg.step}: "
                                   f"{msg.reason}")
            if self.index + 1 >= len(self.maneuvers):
                self.finished = True
                self.report()
            else:
                self.maybe_start()

    # -- stepping ------------------------------------------------------------------------
    def on_command(self, raw: bytes) -> None:
        """A PilotCommand, as CDR bytes (agility_graph.convert.command_from_bytes)."""
        msg = command_from_bytes(raw)
        if not self.active or msg.maneuver_index != self.index:
            return
        if self.mode == "realtime":
            if msg.step <= self.step:
                self.latest_cmd = msg
            return
        if msg.step != self.step:
            self.get_logger().warning(f"ignored a command for step {msg.step} at {self.step}")
            return
        self.advance(msg)

    def advance(self, msg: CommandIn) -> None:
        """Step the core once under ``msg`` and publish the new state."""
        state = self.sim.step(self.state, msg.commands)
        if msg.problems or (int(state.flags) & FLAG_COMMAND_REJECTED):
            self.rejected += 1
            self.get_logger().warning(
                f"step {self.step}: malformed command clamped/rejected "
                f"({'; '.join(msg.problems) or 'out of range'}); FLAG_COMMAND_REJECTED set")
        self.state = state
        # the message's step counts the states published: when a limit ends the run the
        # core does not take the step (same time, end flags) but this is a new state
        self.step += 1
        self.publish_state()

    def publish_state(self) -> None:
        """Publish the state (the lockstep's critical path), then /clock, pose and path,
        each as CDR bytes (agility_graph.convert)."""
        out = self.sim.outputs(self.state)
        t_s = float(out.time_s)
        stamp = self.offset_ns + seconds_to_ns(t_s)
        self.end_stamp_ns = stamp
        self.state_pub.publish(state_bytes(out, self.index, self.step, stamp))
        self.published += 1
        if t_s >= self.next_clock_s - 1e-9:
            self.clock_pub.publish(clock_bytes(stamp))
            self.next_clock_s = t_s + self.clock_period_s
        if t_s >= self.next_pose_s - 1e-9:
            self.pose_pub.publish(pose_bytes(out, stamp))
            self.next_pose_s = t_s + self.pose_period_s
        if t_s >= self.next_path_pose_s - 1e-9:
            self.path.poses.append(pose_msg(out, stamp))
            self.next_path_pose_s += self.path_pose_period_s
        self.path.header.stamp = ns_to_time(stamp)
        if t_s >= self.next_path_pub_s - 1e-9:
            self.publish_path(force=True)
            self.next_path_pub_s += self.path_period_s

    def publish_path(self, force: bool = False) -> None:
        if force and self.path.poses:
            self.path_pub.publish(self.path)

    def spin_step(self, executor) -> None:
        if self.mode != "realtime" or not self.active:
            executor.spin_once(timeout_sec=0.1)
            return
        remaining = self.deadline - time.monotonic()
        if remaining > SLEEP_WINDOW_S:  # serve callbacks until just before the deadline
            executor.spin_once(timeout_sec=min(remaining - SLEEP_WINDOW_S, 0.1))
            return
        executor.spin_once(timeout_sec=0.0)  # a command that is already there
        remaining = self.deadline - time.monotonic()
        if remaining > 0:
            time.sleep(remaining)  # then sleep to the deadline: less jitter than a wait set
        self.realtime_step()

    def realtime_step(self) -> None:
        """Step on the wall clock: the command for this step, or else the latest one."""
        now = time.monotonic()
        if self.last_step_time is not None:
            self.periods.append(now - self.last_step_time)
        self.last_step_time = now
        self.deadline += self.dt_s
        if self.deadline < now:  # overrun: keep the schedule but do not try to catch up
            self.deadline = now + self.dt_s
        cmd = self.latest_cmd
        if cmd is None or cmd.step != self.step:
            self.late += 1
        if cmd is None:  # no command yet: hold the present inputs
            hold = self.sim.hold_commands(self.state)
            commands, problems = checked_commands(0, hold.roll_value, 0, hold.normal_value, 0,
                                                  hold.power_value, hold.speedbrake)
            cmd = CommandIn(self.index, self.step, commands, problems)
        self.advance(cmd)

    def report(self) -> None:
        msg = (f"run complete: {self.published} states published, {self.rejected} malformed "
               "commands")
        if self.mode == "realtime" and self.periods:
            jit = np.abs(np.array(self.periods) - self.dt_s) * 1e6
            msg += (f"; realtime: {len(jit)} periods, {self.late} late commands, jitter "
                    f"p50 {np.percentile(jit, 50):.0f} us, p99 {np.percentile(jit, 99):.0f} us, "
                    f"max {jit.max():.0f} us")
        self.get_logger().info(msg)

    def on_shutdown(self, executor) -> None:
        if not self.finished:
            self.report()
        super().on_shutdown(executor)


def main(args: list[str] | None = None) -> int:
    return run_node(FlightDynamics, args)


if __name__ == "__main__":
    raise SystemExit(main())
