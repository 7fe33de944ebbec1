"""``recorder``: records the graph's topics into a rosbag2 directory (MCAP storage, CDR).

Messages are written as they arrive, still serialized (raw subscriptions), with their
receive time as the bag timestamp, as ``ros2 bag record`` does. The definitions of every
type are embedded. The run description (aircraft file content, maneuvers and parameters,
software version) is recorded as the latched ``/agility/run_info`` topic and copied into
metadata.yaml's custom_data. Chunks are small and flushed when they close (see
:mod:`agility_metrics.bag.writer`), so a SIGKILL loses at most the open chunk. On SIGINT or
SIGTERM the recorder first takes every message still waiting, then closes the bag.

Parameters: bag (directory to create), topics (default: every recorded graph topic),
chunk_size_bytes, chunk_period_s, and the handshake parameters.
"""

from __future__ import annotations

import datetime
import json
import time

from agility_metrics import __version__
from agility_metrics.bag.writer import CHUNK_PERIOD_S, CHUNK_SIZE, BagWriter
from rclpy.serialization import deserialize_message
from std_msgs.msg import String

from agility_graph.drain import take_pending
from agility_graph.graph_node import GraphNode, run_node
from agility_graph.qos import RECORDED, RUN_INFO, Topic, message_class, topic_qos

DEFAULT_TOPICS = [f"{t.name}={t.type}" for t in RECORDED]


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
        for entry in topics:
            name, _, typ = entry.partition("=")
            self.add(Topic(name, typ, topic_qos(name)))
        self.create_timer(0.25, self.writer.close_stale_chunk, clock=self.steady)
        self.enable_sim_time()
        self.get_logger().info(f"recording {len(topics)} topics to {bag}")

    def add(self, topic: Topic) -> None:
        message_class(topic.type)  # fail early on a type that is not installed
        self.writer.add_topic(topic.name, topic.type)
        holder: list = []

        def callback(raw: bytes, info) -> None:
            for data, inf in [(raw, info), *take_pending(holder[0], with_info=True)]:
                self.write(topic.name, data, inf)

        holder.append(self.sub(topic, callback, raw=True))

    def write(self, name: str, raw: bytes, info) -> None:
        stamp = info.get("received_timestamp") if isinstance(info, dict) else None
        self.writer.write(name, int(stamp or time.time_ns()), raw)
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
