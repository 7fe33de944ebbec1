"""The live metric nodes: thin adapters over :func:`compute_maneuver_metrics`.

Each node buffers the AircraftState stream (taken as CDR bytes, kept as
:class:`agility_graph.convert.StateRow`) and the ManeuverEvent stream of a maneuver and,
when the maneuver completes (END, ABORT or LIMIT), calls the same function that the headless
run and offline reduction call, on the buffered arrays, and publishes the metrics of its family:
one AgilityMetric each on ``/agility/metric`` and all of them together in one
AgilityMetricArray on ``/agility/metrics`` (which marks them complete). The aircraft model
and the maneuver parameters come from the latched run description, so a replay needs no
aircraft file. A node that starts in the middle of a maneuver (restarted) skips it and
resumes with the next one.

One executable, ``metric``, runs any family (parameter ``family``; the launcher names the
node ``metric_<family>``). Which family publishes which metric is the metric registry's
``node`` column (:mod:`agility_metrics.metrics.registry`): ``ta`` (Eidetics torsional
agility), ``aa`` (axial agility), ``kalviste`` (DT, V/V_c, CCT), ``dorn`` (EA, A_LAT),
``herbst`` (Herbst agility, also continuously), ``pa`` (pitch agility, and every remaining
metric: McAtee, T/W, W/S), so that together they publish every metric.
"""

from __future__ import annotations

import json

from agility_metrics.maneuver_metrics import (
    compute_maneuver_metrics,
    herbst_point,
    metric_context,
)
from agility_metrics.metrics.registry import CATCH_ALL as REGISTRY_CATCH_ALL
from agility_metrics.metrics.registry import NODE_FAMILIES, REGISTRY, node_family
from agility_msgs.msg import AgilityMetric, AgilityMetricArray, ManeuverEvent
from agility_sim.card import aircraft_from_info, card_from_info
from agility_sim.errors import InputRangeError
from agility_sim.events import as_flown, event_dicts, final_step, is_closing
from std_msgs.msg import String

from agility_graph.convert import StateRow, history_from_msgs, metric_msg, ns_to_time, state_row
from agility_graph.drain import take_pending
from agility_graph.graph_node import GraphNode, run_node
from agility_graph.qos import EVENT, METRIC, METRICS, RUN_INFO, STATE

#: the live node families (the registry's); each is one ``metric`` process, family=<name>
FAMILIES = NODE_FAMILIES
#: the family that also takes every metric without a registry row
CATCH_ALL = REGISTRY_CATCH_ALL
#: the instantaneous Herbst values the herbst node publishes while a maneuver flies
HERBST_INSTANT = ("herbst_axial_instant_mps3", "herbst_turn_instant_rad_s2",
                  "herbst_pitch_instant_rad_s2")


def family_of(name: str) -> str:
    """The node family that publishes metric ``name`` (from the metric registry)."""
    return node_family(name)


class MetricNode(GraphNode):
    """Computes the metrics of one family as each maneuver completes."""

    def __init__(self, family: str | None = None) -> None:
        super().__init__(f"metric_{family}" if family else "metric", batch_period_s=0.05)
        # the family: the parameter, else the node's name (metric_<family>)
        default = family or self.get_name().removeprefix("metric_")
        self.family = str(self.param("family", default))
        if self.family not in FAMILIES:
            raise InputRangeError("family", self.family, ", ".join(FAMILIES))
        self.herbst_period_s = float(self.param("herbst_period_s", 0.1))
        self.metric_pub = self.pub(METRIC)
        self.array_pub = self.pub(METRICS)
        self.state_sub = self.sub(STATE, self.on_state, raw=True)  # CDR bytes: StateRows
        self.event_sub = self.sub(EVENT, self.on_event)
        self.sub(RUN_INFO, self.on_run_info)
        self.info: dict | None = None
        self.aircraft = None
        self.params: list[dict] = []
        self.states: dict[int, list] = {}  #: maneuver index -> states from step 0 on
        self.events: dict[int, list] = {}
        self.ends: dict[int, int] = {}  #: maneuver index -> its last state's step
        self.names: dict[int, str] = {}
        self.skipped: set[int] = set()
        self.done: set[int] = set()
        self.next_herbst_s = 0.0

    def waiting_for(self) -> str:
        return "" if self.info is not None else "the run description on /agility/run_info"

    # -- input -----------------------------------------------------------------------------
    def on_run_info(self, msg: String) -> None:
        self.info = json.loads(msg.data)
        self.aircraft = aircraft_from_info(self.info)
        self.params = [e.build().params for e in card_from_info(self.info)]
        for i in list(self.ends):
            self.try_complete(i)

    def on_state(self, raw: bytes) -> None:
        for r in [raw, *take_pending(self.state_sub)]:
            self.add_state(state_row(r))

    def add_state(self, m: StateRow) -> None:
        i = int(m.maneuver_index)
        if i in self.done or i in self.skipped:
            return
        buf = self.states.get(i)
        if buf is None:
            if int(m.step) != 0:
                self.skipped.add(i)
                self.get_logger().warning(f"joined maneuver {i} at step {m.step}: skipping it; "
                                          "resuming with the next maneuver")
                return
            buf = self.states[i] = []
            self.next_herbst_s = 0.0
        buf.append(m)
        if self.family == "herbst":
            self.herbst_continuous(i, buf)
        if i in self.ends and int(m.step) >= self.ends[i]:
            self.try_complete(i)

    def on_event(self, msg: ManeuverEvent) -> None:
        for m in [msg, *take_pending(self.event_sub)]:
            i = int(m.maneuver_index)
            if i in self.done:
                continue
            self.events.setdefault(i, []).append(m)
            self.names[i] = str(m.maneuver)
            if is_closing(m):
                self.ends[i] = final_step(m)
                self.try_complete(i)

    # -- output ----------------------------------------------------------------------------
    def herbst_continuous(self, i: int, buf: list) -> None:
        """Herbst's instantaneous agility (causal, last three samples), every period."""
        t = float(buf[-1].time_s)
        if t + 1e-9 < self.next_herbst_s or len(buf) < 3:
            return
        self.next_herbst_s = t + self.herbst_period_s
        h = history_from_msgs(buf[-3:])
        values = herbst_point(h, -1)
        stamp = ns_to_time(buf[-1].stamp_ns)
        for name, v in zip(HERBST_INSTANT, values, strict=True):
            units = REGISTRY[name].units
            m = AgilityMetric(name=name, value=float(v), units=units, valid=bool(v == v),
                              reason="instantaneous (causal differences)",
                              maneuver=self.name_of(i), maneuver_index=i,
                              mach=float(buf[-1].mach), altitude_m=float(buf[-1].altitude_m),
                              load_factor=float(buf[-1].load_factor), window_start_s=t,
                              window_end_s=t, source=AgilityMetric.SOURCE_LIVE)
            m.header.stamp = stamp
            self.metric_pub.publish(m)

    def try_complete(self, i: int) -> None:
        if i in self.done or i not in self.ends:
            return
        if i in self.skipped:
            self.done.add(i)
            self.drop(i)
            return
        if i not in self.states:
            return  # its states are still on their way (another writer)
        end = self.ends[i]
        buf = self.states[i]
        if int(buf[-1].step) < end or self.aircraft is None:
            return  # wait for the last states (another writer) or the run description
        buf = as_flown([m for m in buf if int(m.step) <= end])
        name = self.name_of(i)
        history = history_from_msgs(buf)
        params = self.params[i] if i < len(self.params) else None
        ctx = metric_context(self.aircraft, name, history, params)
        results = compute_maneuver_metrics(name, history, event_dicts(self.events.get(i, [])),
                                           ctx)
        mine = [r for n, r in results.items() if family_of(n) == self.family]
        stamp_ns = buf[-1].stamp_ns
        msgs = [metric_msg(r, name, i, stamp_ns) for r in mine]
        for m in msgs:
            self.metric_pub.publish(m)
        arr = AgilityMetricArray(node=self.get_name(), maneuver=name, maneuver_index=i,
                                 metrics=msgs)
        arr.header.stamp = ns_to_time(stamp_ns)
        self.array_pub.publish(arr)
        self.get_logger().info(f"maneuver {i} ({name}): "
                               + ", ".join(f"{r.name}={r.value:.6g}" for r in mine))
        self.done.add(i)
        self.drop(i)

    def name_of(self, i: int) -> str:
        """The maneuver's name: from the run description (deterministic), else its events."""
        if self.info and i < len(self.info.get("maneuvers", [])):
            return str(self.info["maneuvers"][i]["name"])
        return self.names.get(i, "")

    def drop(self, i: int) -> None:
        for d in (self.states, self.events):
            d.pop(i, None)


def main(args: list[str] | None = None) -> int:
    """Run one metric node; its family is the ``family`` parameter (or its name)."""
    return run_node(MetricNode, args)
