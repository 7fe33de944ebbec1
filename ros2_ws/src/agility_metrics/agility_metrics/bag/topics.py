"""The graph's topics, in one place and free of ROS: name, message type, recorded or not.

The graph (its QoS table, ``agility_graph.qos``), the recorder, the bag readers, the
reduction's automatic channel map and the test bags all take the names from here, so a bag
the graph records and a bag the tools expect cannot disagree.
"""

from __future__ import annotations

from typing import NamedTuple


class TopicName(NamedTuple):
    """A topic of the graph: name, ROS type name ('pkg/msg/Type'), recorded by the recorder."""

    name: str
    type: str
    recorded: bool = True


STATE = TopicName("/agility/state", "agility_msgs/msg/AircraftState")
COMMAND = TopicName("/agility/command", "agility_msgs/msg/PilotCommand")
EVENT = TopicName("/agility/event", "agility_msgs/msg/ManeuverEvent")
METRIC = TopicName("/agility/metric", "agility_msgs/msg/AgilityMetric")
METRICS = TopicName("/agility/metrics", "agility_msgs/msg/AgilityMetricArray")
RUN_INFO = TopicName("/agility/run_info", "std_msgs/msg/String")
CLOCK = TopicName("/clock", "rosgraph_msgs/msg/Clock")
POSE = TopicName("/agility/pose", "geometry_msgs/msg/PoseStamped")
PATH = TopicName("/agility/path", "nav_msgs/msg/Path")
# The control plane: not recorded (it carries process ids and wall-clock order).
READY = TopicName("/agility/ready", "std_msgs/msg/String", False)
GO = TopicName("/agility/go", "std_msgs/msg/UInt32", False)

TOPIC_NAMES: dict[str, TopicName] = {t.name: t for t in (
    STATE, COMMAND, EVENT, METRIC, METRICS, RUN_INFO, CLOCK, POSE, PATH, READY, GO)}


def foreign_types(recorded: dict[str, str]) -> list[str]:
    """Topics of a bag (topic -> type) that reuse one of the graph's names with another
    type, as 'topic (type, expected type)': such a bag is not one of this project's runs."""
    return [f"{name} holds {ty}, not {TOPIC_NAMES[name].type}" for name, ty in
            sorted(recorded.items()) if name in TOPIC_NAMES and ty != TOPIC_NAMES[name].type]
