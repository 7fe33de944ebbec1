"""The graph's composition: which executables a run starts, what each publishes and
subscribes (:data:`TOPOLOGY`), a node's process specification (:class:`NodeSpec`), and the
discovery counts each node waits for (:func:`expected_counts`). Data only: no processes."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from agility_metrics.metrics.registry import NODE_FAMILIES

from agility_graph.qos import (
    CLOCK,
    COMMAND,
    EVENT,
    METRIC,
    METRICS,
    PATH,
    POSE,
    RECORDED,
    RUN_INFO,
    STATE,
)

METRIC_FAMILIES = NODE_FAMILIES  #: the metric registry's node families
#: real-time mode: scheduling of flight_dynamics and maneuver_script (SCHED_FIFO where the
#: process may, else this niceness)
REALTIME_FIFO_PRIORITY = 10
REALTIME_NICENESS = -10
LAUNCHER = "agility_launcher"

#: (package, executable) -> (published topics, subscribed topics); ``*`` = every recorded one
TOPOLOGY: dict[tuple[str, str], tuple[tuple[str, ...], tuple[str, ...]]] = {
    ("agility_graph", "flight_dynamics"): (
        (STATE.name, CLOCK.name, POSE.name, PATH.name, RUN_INFO.name),
        (COMMAND.name, EVENT.name)),
    ("agility_graph", "maneuver_script"): ((COMMAND.name, EVENT.name), (STATE.name,)),
    ("agility_graph", "metric"): ((METRIC.name, METRICS.name),
                                  (STATE.name, EVENT.name, RUN_INFO.name)),
    ("agility_graph", "recorder"): ((), ("*",)),
    ("agility_graph", "player"): (("*",), ()),
}
LAUNCHER_SUBS = (EVENT.name, METRICS.name)

@dataclass
class NodeSpec:
    """One node process: executable, parameters, topics (for the discovery counts)."""

    name: str
    package: str
    executable: str
    params: dict
    pubs: tuple[str, ...] = ()
    subs: tuple[str, ...] = ()
    respawn: bool = False

    @classmethod
    def of(cls, package: str, exe: str, params: dict | None = None, name: str | None = None,
           pubs: Sequence[str] | None = None, respawn: bool = False) -> NodeSpec:
        p, s = TOPOLOGY[(package, exe)]
        return cls(name or exe, package, exe, dict(params or {}),
                   tuple(pubs) if pubs is not None else p, s, respawn)


def expected_counts(specs: Sequence[NodeSpec]) -> None:
    """Fill each node's expected_subscribers / expected_publishers parameters."""
    every = tuple(t.name for t in RECORDED)

    def expand(topics):
        return tuple(t for x in topics for t in (every if x == "*" else (x,)))

    pubs = {s.name: expand(s.pubs) for s in specs}
    subs = {s.name: expand(s.subs) for s in specs}
    subs[LAUNCHER] = LAUNCHER_SUBS
    for s in specs:
        es = [f"{t}={sum(t in v for k, v in subs.items() if k != s.name)}"
              for t in pubs[s.name]]
        ep = [f"{t}={sum(t in v for k, v in pubs.items() if k != s.name)}" for t in subs[s.name]]
        s.params["expected_subscribers"] = [e for e in es if not e.endswith("=0")] or [""]
        s.params["expected_publishers"] = [e for e in ep if not e.endswith("=0")] or [""]
        s.params["wait_for_go"] = True
