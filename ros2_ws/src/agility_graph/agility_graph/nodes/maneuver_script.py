"""``maneuver_script``: the pilot. Flies the card's maneuvers (the core's ManeuverRunner, the
same one the headless run uses) against the state stream, and publishes PilotCommand and
ManeuverEvent.

For each AircraftState of step k it runs the runner's update on the state's outputs and
publishes the command for step k, then the events; when the maneuver ends (END, ABORT, LIMIT) it
publishes no command, and the flight-dynamics node moves on to the next maneuver.

Parameters: maneuvers (card entries, JSON), dt_s, and the handshake parameters.
"""

from __future__ import annotations

from agility_sim.card import decode_entry
from agility_sim.events import EventKind, is_closing
from agility_sim.maneuvers.pilot import O_T
from agility_sim.maneuvers.runner import Event, ManeuverRunner
from agility_sim.sim import outputs_of
from agility_sim.warmup import warm_pilot

from agility_graph.convert import (
    command_bytes,
    event_msg,
    seconds_to_ns,
    state_from_bytes,
)
from agility_graph.graph_node import GraphNode, run_node
from agility_graph.nodes.flight_dynamics import DEFAULT_CARD
from agility_graph.qos import COMMAND, EVENT, STATE


class ManeuverScript(GraphNode):
    """Turns the state stream into commands and events, one maneuver of the card at a time."""

    def __init__(self) -> None:
        super().__init__("maneuver_script")
        self.card = [decode_entry(s) for s in self.param("maneuvers", DEFAULT_CARD)]
        self.maneuvers = [e.build() for e in self.card]
        self.dt_s = float(self.param("dt_s", 0.01))
        self.cmd_pub = self.pub(COMMAND)
        self.event_pub = self.pub(EVENT)
        self.sub(STATE, self.on_state, raw=True)  # CDR bytes, unpacked in one call
        self.index = -1
        self.runner: ManeuverRunner | None = None
        self.done = True
        self.last_step = -1
        warm_pilot(self.maneuvers[0], self.dt_s)  # before ready: no first-step load time

    def publish_events(self, events: list[Event], offset_ns: int) -> None:
        for e in events:
            self.event_pub.publish(event_msg(e, self.index, offset_ns + seconds_to_ns(e.time_s)))

    def on_state(self, raw: bytes) -> None:
        """One AircraftState, as CDR bytes (agility_graph.convert.state_from_bytes)."""
        msg = state_from_bytes(raw)
        i, k, o = msg.maneuver_index, msg.step, msg.outputs
        time_s = float(o[O_T, 0])
        offset_ns = msg.stamp_ns - seconds_to_ns(time_s)
        if i != self.index:
            if i >= len(self.maneuvers):
                self.get_logger().error(f"state for maneuver {i}: the card has "
                                        f"{len(self.maneuvers)}")
                return
            self.index = i
            man = self.maneuvers[i]
            self.runner = ManeuverRunner(man, self.dt_s)
            self.last_step = -1
            self.done = False
            start = self.runner.start(outputs_of(o, ()))
            if k != 0:  # joined mid-maneuver (restarted): the pilot cannot resume it
                self.get_logger().error(f"maneuver {i} is at step {k}: aborting it")
                self.done = True
                self.publish_events([Event(k, time_s, 0, man.name,
                                           man.segments[0].name, int(EventKind.ABORT),
                                           "maneuver script restarted mid-maneuver")],
                                    offset_ns)
                return
            self.publish_events(start, offset_ns)
        if self.done or k <= self.last_step:
            return
        self.last_step = k
        cmd, events = self.runner.update(o)
        if bool(self.runner.done):
            self.done = True
        else:  # the command first: it is on the lockstep's critical path
            self.cmd_pub.publish(command_bytes(cmd, i, k, msg.stamp_ns))
        self.publish_events(events, offset_ns)
        if self.done:
            ends = [e for e in events if is_closing(e)]
            self.get_logger().info(f"maneuver {i} ({self.runner.maneuver.name}) ended at step "
                                   f"{k}: {ends[-1].reason if ends else ''}")


def main(args: list[str] | None = None) -> int:
    return run_node(ManeuverScript, args)


if __name__ == "__main__":
    raise SystemExit(main())
