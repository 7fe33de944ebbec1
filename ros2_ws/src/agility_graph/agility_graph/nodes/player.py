"""``player``: replays a bag on the same topics, so the metric nodes recompute from it.

Messages are published still serialized, in recorded order. Timing is the recorded one
(receive times) scaled by ``rate`` (2.0 = twice as fast), or with ``rate`` 0 as fast as the
subscribers take it: reliable, deep histories, and a wait for every subscriber's
acknowledgement every ``ack_every`` messages and at the end of each maneuver. The run is
replayed maneuver by maneuver: with ``wait_for_go`` the player starts maneuver i only when
the launcher releases it (which it does once the metric nodes have published maneuver
i - 1's metrics). The latched run description is published first. ``skip_topics`` are not
replayed (the launcher skips the recorded metrics, which the metric nodes recompute).

A bag read with ``recover`` (cut, or with a damaged range skipped) is played to where it
ends: a maneuver the bag ends in gets an ABORT event after its last recorded state, whose
reason says that the bag ends there, so the metric nodes report on what was recorded.

Parameters: bag, rate, recover (read a cut or damaged bag: every message that checks out),
skip_topics, ack_every, and the handshake parameters.
"""

from __future__ import annotations

import time

from agility_metrics.bag import BagMessage, open_bag
from agility_msgs.msg import ManeuverEvent
from agility_sim.events import is_closing
from rclpy.duration import Duration

from agility_graph.graph_node import GraphNode, run_node
from agility_graph.qos import (
    COMMAND,
    EVENT,
    RUN_INFO,
    STATE,
    TOPICS,
    Topic,
    message_class,
    topic_qos,
)


class Player(GraphNode):
    """Publishes a bag's messages, one maneuver segment at a time."""

    def __init__(self) -> None:
        super().__init__("player")
        path = str(self.param("bag", ""))
        self.rate = float(self.param("rate", 1.0))
        recover = bool(self.param("recover", False))
        skip = {str(t) for t in self.param("skip_topics", [""]) if str(t).strip()}
        self.ack_every = int(self.param("ack_every", 500))
        bag = open_bag(path, recover=recover)
        self.pubs = {}
        for name, typ in sorted(bag.topics.items()):
            if name in skip or name == "/rosout" or (name in TOPICS and not TOPICS[name].recorded):
                continue
            try:
                message_class(typ)
            except (ImportError, AttributeError, ValueError):
                self.get_logger().warning(f"not replaying {name}: type {typ} not installed")
                continue
            self.pubs[name] = self.pub(Topic(name, typ, topic_qos(name)))
        self.segments = self.split(bag)
        if bag.recovered:
            self.end_where_the_bag_ends(bag)
        self.segment = 0
        self.position = 0
        self.playing = False
        self.finished = False
        self.t_bag0 = 0
        self.t_wall0 = 0.0
        self.sent = 0
        self.get_logger().info(f"{path}: {len(bag.messages)} messages, "
                               f"{len(self.segments)} maneuver(s), rate {self.rate:g}")

    def split(self, bag) -> list[list]:
        """The messages per maneuver, in recorded order. States, commands and events go to
        their own maneuver (by maneuver_index); the others to the maneuver being flown."""
        indexed = {STATE.name, COMMAND.name, EVENT.name}
        segments: dict[int, list] = {}
        current = 0
        for m in bag.messages:
            if m.topic not in self.pubs or m.topic == RUN_INFO.name:
                continue
            if m.topic in indexed:
                i = int(bag.decode(m).maneuver_index)
                current = max(current, i)
            else:
                i = current
            segments.setdefault(i, []).append(m)
        info = [m for m in bag.messages if m.topic == RUN_INFO.name]
        if info and RUN_INFO.name in self.pubs:
            self.pubs[RUN_INFO.name].publish(info[-1].raw)
        return [segments[i] for i in sorted(segments)]

    def end_where_the_bag_ends(self, bag) -> None:
        """Close an unfinished last maneuver with an ABORT at its last recorded state."""
        from rclpy.serialization import serialize_message

        if not self.segments:
            return
        seg = self.segments[-1]
        events = [bag.decode(m) for m in seg if m.topic == EVENT.name]
        if any(is_closing(e) for e in events):
            return
        states = [m for m in seg if m.topic == STATE.name]
        if not states:
            return
        last = bag.decode(states[-1])
        info = bag.run_info()
        i = int(last.maneuver_index)
        mans = info.get("maneuvers", [])
        e = ManeuverEvent(maneuver_index=i, step=int(last.step), time_s=float(last.time_s),
                          maneuver=str(mans[i]["name"]) if i < len(mans) else "",
                          phase="", event=ManeuverEvent.ABORT,
                          reason=f"the bag ends here ({bag.cut or 'damaged'}): not flown "
                                 "to its end")
        e.header.stamp.sec = int(last.header.stamp.sec)
        e.header.stamp.nanosec = int(last.header.stamp.nanosec)
        if EVENT.name not in self.pubs:
            self.pubs[EVENT.name] = self.pub(EVENT)
        seg.append(BagMessage(EVENT.name, EVENT.type, states[-1].log_time_ns,
                              serialize_message(e)))
        self.get_logger().info(f"maneuver {i}: the bag ends at step {last.step}; ended there")

    def spin_step(self, executor) -> None:
        if self.finished or not self.playing:
            if not self.finished and self.released(self.segment):
                self.start_segment()
            executor.spin_once(timeout_sec=0.02)
            return
        self.play_some(executor)

    def start_segment(self) -> None:
        if self.segment >= len(self.segments):
            self.finished = True
            self.get_logger().info(f"replay complete: {self.sent} messages")
            return
        self.playing = True
        self.position = 0
        self.t_bag0 = self.segments[self.segment][0].log_time_ns
        self.t_wall0 = time.monotonic()

    def play_some(self, executor) -> None:
        seg = self.segments[self.segment]
        for _ in range(100):
            if self.position >= len(seg):
                self.wait_acked()
                self.playing = False
                self.get_logger().info(f"maneuver {self.segment}: {len(seg)} messages in "
                                       f"{time.monotonic() - self.t_wall0:.3f} s")
                self.segment += 1
                if self.segment >= len(self.segments):
                    self.finished = True
                    self.get_logger().info(f"replay complete: {self.sent} messages")
                return
            m = seg[self.position]
            if self.rate > 0:
                due = self.t_wall0 + (m.log_time_ns - self.t_bag0) * 1e-9 / self.rate
                wait = due - time.monotonic()
                if wait > 0:
                    executor.spin_once(timeout_sec=min(wait, 0.05))
                    return
            self.pubs[m.topic].publish(m.raw)
            self.position += 1
            self.sent += 1
            if self.rate <= 0 and self.sent % self.ack_every == 0:
                self.wait_acked()
        executor.spin_once(timeout_sec=0)

    def wait_acked(self) -> None:
        for name, p in self.pubs.items():
            if not p.wait_for_all_acked(Duration(seconds=10)):
                self.get_logger().warning(f"{name}: not every subscriber acknowledged in 10 s")


def main(args: list[str] | None = None) -> int:
    return run_node(Player, args)


if __name__ == "__main__":
    raise SystemExit(main())
