"""Topics and QoS of the graph. Defined once, in :mod:`agility_sim.nodes.qos` (the
flight-dynamics side needs them too and agility_sim cannot import agility_metrics);
re-exported here for the agility_metrics nodes and the launcher."""

from agility_sim.nodes.qos import (  # noqa: F401 - re-exports
    CLOCK,
    COMMAND,
    EVENT,
    GO,
    METRIC,
    METRICS,
    PATH,
    POSE,
    READY,
    RECORDED,
    RUN_INFO,
    STATE,
    STATE_DEPTH,
    TOPICS,
    Topic,
    message_class,
    reliable,
    topic_qos,
)
