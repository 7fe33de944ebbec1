"""Conversions between MetricResult and AgilityMetric, and the JSON ``metrics`` object.

Floats travel as float64, so a metric rebuilt from its message equals the computed one.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping

from agility_metrics.maneuver_metrics import MetricResult
from agility_msgs.msg import AgilityMetric

from agility_graph.convert import (  # noqa: F401 - re-exports for the metric side
    event_dict,
    event_dicts,
    history_from_msgs,
    ns_to_time,
    seconds_to_ns,
    time_to_ns,
)


def _f(x) -> float:
    return float(x) if x is not None else math.nan


def metric_msg(r: MetricResult, maneuver: str, maneuver_index: int, stamp_ns: int,
               source: int = AgilityMetric.SOURCE_LIVE) -> AgilityMetric:
    m = AgilityMetric()
    m.header.stamp = ns_to_time(stamp_ns)
    m.name = r.name
    m.value = _f(r.value)
    m.units = r.units
    m.valid = bool(r.valid)
    m.reason = r.reason
    m.maneuver = maneuver
    m.maneuver_index = int(maneuver_index)
    m.mach = _f(r.mach)
    m.altitude_m = _f(r.altitude_m)
    m.load_factor = _f(r.load_factor)
    m.window_start_s = _f(r.window_start_s)
    m.window_end_s = _f(r.window_end_s)
    m.source = int(source)
    return m


def result_from_msg(m) -> MetricResult:
    """The MetricResult of an AgilityMetric (rclpy or rosbags message)."""
    return MetricResult(str(m.name), float(m.value), str(m.units), bool(m.valid),
                        str(m.reason), float(m.window_start_s), float(m.window_end_s),
                        float(m.mach), float(m.altitude_m), float(m.load_factor))


def results_from_msgs(msgs: Iterable) -> dict[str, MetricResult]:
    return {str(m.name): result_from_msg(m) for m in msgs}


def metrics_json(results: Mapping[str, MetricResult]) -> dict[str, dict]:
    """The ``metrics`` object of the JSON outputs, the same serialiser as headless."""
    from agility_metrics.maneuver_metrics import metrics_to_json

    return metrics_to_json(results)
