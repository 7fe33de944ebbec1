"""Conversions between the core's and the metric library's values and the agility_msgs
messages (exact, SI).

Every float travels as float64 and the flags as uint32, so a state rebuilt from a message
equals the core's to the bit, and the graph reproduces the headless run exactly.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence

import numpy as np
from agility_metrics.maneuver_metrics import MetricResult, metrics_to_json
from agility_msgs.msg import AgilityMetric, AircraftState, ManeuverEvent, PilotCommand
from agility_sim.maneuvers.runner import Event
from agility_sim.sim import Outputs
from agility_sim.state import Commands
from builtin_interfaces.msg import Time

#: Outputs fields that are float64 (all but the flags).
FLOAT_FIELDS = tuple(f for f in Outputs._fields if f != "flags")
COMMAND_MODES = {"roll_mode": (0, 1), "normal_mode": (0, 1), "power_mode": (0, 1)}


# ---- time ------------------------------------------------------------------------------
def seconds_to_ns(t_s: float) -> int:
    """Sim time [s] to integer nanoseconds (rounded)."""
    return int(round(float(t_s) * 1e9))


def ns_to_time(t_ns: int) -> Time:
    """Integer nanoseconds to builtin_interfaces/Time."""
    sec, nsec = divmod(int(t_ns), 1_000_000_000)
    return Time(sec=sec, nanosec=nsec)


def time_to_ns(t: Time) -> int:
    return int(t.sec) * 1_000_000_000 + int(t.nanosec)


# ---- state -----------------------------------------------------------------------------
def state_msg(out: Outputs, maneuver_index: int, step: int, stamp_ns: int,
              msg: AircraftState | None = None) -> AircraftState:
    """An AircraftState from the outputs of one (scalar) state."""
    m = msg if msg is not None else AircraftState()
    m.header.stamp = ns_to_time(stamp_ns)
    m.header.frame_id = "ned"
    m.maneuver_index = int(maneuver_index)
    m.step = int(step)
    for f in FLOAT_FIELDS:
        setattr(m, f, float(getattr(out, f)))
    m.flags = int(out.flags)
    return m


def outputs_from_msg(m) -> Outputs:
    """The Outputs of an AircraftState (rclpy message or any object with the same fields)."""
    vals = {f: np.float64(getattr(m, f)) for f in FLOAT_FIELDS}
    return Outputs(flags=np.uint32(m.flags), **vals)


def history_from_msgs(msgs: Sequence) -> dict[str, np.ndarray]:
    """A time history (Outputs field -> array) from AircraftState messages in step order."""
    hist = {f: np.fromiter((getattr(m, f) for m in msgs), dtype=np.float64, count=len(msgs))
            for f in FLOAT_FIELDS}
    hist["flags"] = np.fromiter((m.flags for m in msgs), dtype=np.uint32, count=len(msgs))
    return {f: hist[f] for f in Outputs._fields}


# ---- commands --------------------------------------------------------------------------
def command_msg(cmd: Commands, maneuver_index: int, step: int, stamp_ns: int) -> PilotCommand:
    """A PilotCommand from the core's (scalar) commands."""
    m = PilotCommand()
    m.header.stamp = ns_to_time(stamp_ns)
    m.maneuver_index = int(maneuver_index)
    m.step = int(step)
    m.roll_mode = int(cmd.roll_mode)
    m.roll_value = float(cmd.roll_value)
    m.normal_mode = int(cmd.normal_mode)
    m.normal_value = float(cmd.normal_value)
    m.power_mode = int(cmd.power_mode)
    m.power_value = float(cmd.power_value)
    m.speedbrake = float(cmd.speedbrake)
    return m


def commands_from_msg(m: PilotCommand) -> tuple[Commands, list[str]]:
    """The core's commands from a PilotCommand, and what is malformed in it.

    An unknown mode makes that axis's value NaN, so the core replaces it by the hold command
    and raises FLAG_COMMAND_REJECTED, as it does for a NaN value. Out-of-range values are
    clamped (and flagged) by the core; they are reported here for the log line.
    """
    problems: list[str] = []
    fields: dict[str, np.ndarray] = {}
    for axis in ("roll", "normal", "power"):
        mode, value = int(getattr(m, axis + "_mode")), float(getattr(m, axis + "_value"))
        if mode not in COMMAND_MODES[axis + "_mode"]:
            problems.append(f"{axis}_mode={mode} (allowed 0 or 1)")
            mode, value = 0, math.nan
        elif not math.isfinite(value):
            problems.append(f"{axis}_value={value}")
        elif axis == "power" and mode == 0 and not 0.0 <= value <= 1.0:
            problems.append(f"power_value={value} (allowed 0..1)")
        # 0-d arrays, as the pilot's (make_commands): the core's scalar path, bit for bit
        fields[axis + "_mode"] = np.array(mode, dtype=np.int64)
        fields[axis + "_value"] = np.array(value, dtype=np.float64)
    sb = float(m.speedbrake)
    if not (math.isfinite(sb) and 0.0 <= sb <= 1.0):
        problems.append(f"speedbrake={sb} (allowed 0..1)")
    fields["speedbrake"] = np.array(sb, dtype=np.float64)
    return Commands(**fields), problems


# ---- events ----------------------------------------------------------------------------
def event_msg(e: Event, maneuver_index: int, stamp_ns: int) -> ManeuverEvent:
    m = ManeuverEvent()
    m.header.stamp = ns_to_time(stamp_ns)
    m.maneuver_index = int(maneuver_index)
    m.step = int(e.step)
    m.time_s = float(e.time_s)
    m.maneuver = e.maneuver
    m.phase = e.phase
    m.event = int(e.event)
    m.reason = e.reason
    return m


# ---- metrics ---------------------------------------------------------------------------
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
    return metrics_to_json(results)
