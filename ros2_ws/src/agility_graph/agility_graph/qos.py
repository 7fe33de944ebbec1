"""The QoS of the node graph's topics (their names and types: :mod:`agility_metrics.bag.topics`).

Commands, events and metrics are reliable. State is reliable with a history deep enough that
the recorder and the metric nodes lose nothing while they lag behind the lockstep loop. The
run description and the start/readiness handshake are transient-local, so a node that joins
late (a restarted metric node, the recorder) still gets them.
"""

from __future__ import annotations

from typing import NamedTuple

from agility_metrics.bag import topics as T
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



    @classmethod
    def of(cls, t: T.TopicName, qos: QoSProfile) -> Topic:
        return cls(t.name, t.type, qos, t.recorded)


STATE = Topic.of(T.STATE, reliable(STATE_DEPTH))
COMMAND = Topic.of(T.COMMAND, reliable(1000))
EVENT = Topic.of(T.EVENT, reliable(1000))
METRIC = Topic.of(T.METRIC, reliable(STATE_DEPTH))
METRICS = Topic.of(T.METRICS, reliable(1000))
RUN_INFO = Topic.of(T.RUN_INFO, reliable(1, latched=True))
CLOCK = Topic.of(T.CLOCK, reliable(STATE_DEPTH))
POSE = Topic.of(T.POSE, reliable(STATE_DEPTH))
PATH = Topic.of(T.PATH, reliable(1000))
# The control plane (not recorded). Every node writes /agility/ready once; the reader's
# history must hold one sample per writer (a keyless topic has one instance: with depth 1 a
# reader keeps only the latest writer's).
READY = Topic.of(T.READY, reliable(100, latched=True))
GO = Topic.of(T.GO, reliable(1, latched=True))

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
