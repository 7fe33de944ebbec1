"""``recorder``: records the graph's topics into a rosbag2 directory (MCAP storage, CDR).

Messages are written as they arrive, still serialized (raw subscriptions). Their log and
publish time in the bag is their sim time, as ``ros2 bag record --use-sim-time`` gives: the
header stamp of the graph's stamped messages (state, command, event, metrics, pose, path,
/clock), and for the others (the run description, /rosout) the latest sim time recorded so
far. So a bag's timeline is the flight's (0.01 s per step), whatever the machine's load.
The definitions of every type and the publishers' QoS are embedded. The run description
(aircraft file content, maneuvers and parameters, software version) is recorded as the
latched ``/agility/run_info`` topic and copied into metadata.yaml's custom_data. The nodes'
log messages (``/rosout``) are recorded too. Chunks are small and flushed when they close
(see :mod:`agility_metrics.bag.writer`), so a SIGKILL loses at most the open chunk. On
SIGINT or SIGTERM the recorder first takes every message still waiting, then closes the bag.

Parameters: bag (directory to create), topics (default: every recorded graph topic and
/rosout), chunk_size_bytes, chunk_period_s, and the handshake parameters.
"""

from __future__ import annotations

import datetime
import json
import time

from agility_metrics import __version__
from agility_metrics.bag.metadata import qos_entry
from agility_metrics.bag.typestore import leading_stamp, stamp_ns, typestore
from agility_metrics.bag.writer import CHUNK_PERIOD_S, CHUNK_SIZE, BagWriter
from rclpy.serialization import deserialize_message
from std_msgs.msg import String

from agility_graph.drain import take_pending
from agility_graph.graph_node import GraphNode, run_node
from agility_graph.qos import RECORDED, RUN_INFO, Topic, message_class, reliable, topic_qos

ROSOUT = Topic("/rosout", "rcl_interfaces/msg/Log", reliable(1000))
DEFAULT_TOPICS = [f"{t.name}={t.type}" for t in (*RECORDED, ROSOUT)]


def offered_qos(qos) -> list[dict]:
    """An rclpy QoSProfile as rosbag2's offered_qos_profiles entry."""
    return [qos_entry(qos.history.name.lower(), qos.depth, qos.reliability.name.lower(),
                      qos.durability.name.lower(), qos.liveliness.name.lower())]


def utc_stamp() -> str:
    return datetime.datetime.now(datetime.UTC).strftime("%Y%m%dT%H%M%SZ")


class Recorder(GraphNode):
    """Raw subscriptions to every topic, written to one bag."""

    def __init__(self) -> None:
        super().__init__("recorder", batch_period_s=0.05)
        bag = str(self.param("bag", f"bags/recording-{utc_stamp()}"))
        topics = [str(t) for t in self.param("topics", DEFAULT_TOPICS) if str(t).strip()]
        chunk_size = int(self.param("chunk_size_bytes", CHUNK_SIZE))
        chunk_period = float(self.param("chunk_period_s", CHUNK_PERIOD_S))
        self.writer = BagWriter(bag, chunk_size, chunk_period)
        self.started_utc = datetime.datetime.now(datetime.UTC).isoformat()
        self.run_info = ""
        self.received = 0
        self.sim_now_ns = 0  #: the latest sim time recorded [ns]
        for entry in topics:
            name, _, typ = entry.partition("=")
            self.add(Topic(name, typ, ROSOUT.qos if name == ROSOUT.name else topic_qos(name)))
        self.create_timer(0.25, self.writer.close_stale_chunk, clock=self.steady)
        self.get_logger().info(f"recording {len(topics)} topics to {bag}")

    def add(self, topic: Topic) -> None:
        message_class(topic.type)  # fail early on a type that is not installed
        self.writer.add_topic(topic.name, topic.type, offered_qos(topic.qos))
        # the graph's stamped types carry their sim time; /rosout's stamps are wall clock
        stamped = topic.name != ROSOUT.name and leading_stamp(typestore().fielddefs,
                                                              topic.type)
        holder: list = []

        def callback(raw: bytes, info) -> None:
            for data, _ in [(raw, info), *take_pending(holder[0], with_info=True)]:
                self.write(topic.name, data, stamped)

        holder.append(self.sub(topic, callback, raw=True))

    def write(self, name: str, raw: bytes, stamped: bool) -> None:
        if stamped and len(raw) >= 12:
            t = stamp_ns(raw)
            if t > self.sim_now_ns:
                self.sim_now_ns = t
        else:
            t = self.sim_now_ns
        self.writer.write(name, t, raw)
        self.received += 1
        if name == RUN_INFO.name:
            self.run_info = deserialize_message(raw, String).data

    def on_crash(self) -> None:
        self.writer.close()

    def on_shutdown(self, executor) -> None:
        """Take whatever is still waiting (until quiet), then close the bag."""
        quiet = 0
        deadline = time.monotonic() + 10.0
        while quiet < 3 and time.monotonic() < deadline:
            before = self.received
            executor.spin_once(timeout_sec=0.05)
            quiet = quiet + 1 if self.received == before else 0
        if self.run_info:
            self.writer.set_custom_data("agility.run_info", self.run_info)
        self.writer.set_custom_data("agility.recorder", json.dumps({
            "software_version": f"agility_metrics {__version__}",
            "started_utc": self.started_utc,
            "counts": self.writer.counts}, sort_keys=True))
        self.writer.close()
        self.get_logger().info(f"closed {self.writer.path}: {self.received} messages "
                               + json.dumps(self.writer.counts, sort_keys=True))


def main(args: list[str] | None = None) -> int:
    return run_node(Recorder, args)


if __name__ == "__main__":
    raise SystemExit(main())
