"""Topics and QoS of the node graph, in one place.

Commands, events and metrics are reliable. State is reliable with a history deep enough that
the recorder and the metric nodes lose nothing while they lag behind the lockstep loop. The
run description and the start/readiness handshake are transient-local, so a node that joins
late (a restarted metric node, the recorder) still gets them.
"""

from __future__ import annotations

from typing import NamedTuple

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

#: Depth of the state-stream histories: a whole maneuver of 100 s at dt 0.01 s.
STATE_DEPTH = 10000


def reliable(depth: int, latched: bool = False) -> QoSProfile:
    """A reliable KEEP_LAST profile; ``latched`` makes it transient-local."""
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=depth, reliability=ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)


class Topic(NamedTuple):
    """A topic of the graph: name, ROS type name ('pkg/msg/Type') and QoS."""

    name: str
    type: str
    qos: QoSProfile
    recorded: bool = True  #: the recorder records it


STATE = Topic("/agility/state", "agility_msgs/msg/AircraftState", reliable(STATE_DEPTH))
COMMAND = Topic("/agility/command", "agility_msgs/msg/PilotCommand", reliable(1000))
EVENT = Topic("/agility/event", "agility_msgs/msg/ManeuverEvent", reliable(1000))
METRIC = Topic("/agility/metric", "agility_msgs/msg/AgilityMetric", reliable(STATE_DEPTH))
METRICS = Topic("/agility/metrics", "agility_msgs/msg/AgilityMetricArray", reliable(1000))
RUN_INFO = Topic("/agility/run_info", "std_msgs/msg/String", reliable(1, latched=True))
CLOCK = Topic("/clock", "rosgraph_msgs/msg/Clock", reliable(STATE_DEPTH))
POSE = Topic("/agility/pose", "geometry_msgs/msg/PoseStamped", reliable(STATE_DEPTH))
PATH = Topic("/agility/path", "nav_msgs/msg/Path", reliable(1000))
# The control plane: not recorded (it carries process ids and wall-clock order). Every node
# writes /agility/ready once; the reader's history must hold one sample per writer (a
# keyless topic has one instance: with depth 1 a reader keeps only the latest writer's).
READY = Topic("/agility/ready", "std_msgs/msg/String", reliable(100, latched=True), False)
GO = Topic("/agility/go", "std_msgs/msg/UInt32", reliable(1, latched=True), False)

TOPICS: dict[str, Topic] = {t.name: t for t in (
    STATE, COMMAND, EVENT, METRIC, METRICS, RUN_INFO, CLOCK, POSE, PATH, READY, GO)}
RECORDED: tuple[Topic, ...] = tuple(t for t in TOPICS.values() if t.recorded)


def topic_qos(name: str) -> QoSProfile:
    """The QoS of a graph topic; unknown topics get a reliable depth-1000 profile."""
    t = TOPICS.get(name)
    return t.qos if t else reliable(1000)


def message_class(type_name: str) -> type:
    """The Python message class of 'pkg/msg/Type' (raises ImportError if not installed)."""
    import importlib

    pkg, kind, name = type_name.split("/")
    return getattr(importlib.import_module(f"{pkg}.{kind}"), name)
