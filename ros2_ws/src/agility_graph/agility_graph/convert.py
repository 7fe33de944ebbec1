"""Conversions between the core's and the metric library's values and the agility_msgs
messages (exact, SI).

Every float travels as float64 and the flags as uint32, so a state rebuilt from a message
equals the core's to the bit, and the graph reproduces the headless run exactly. The
lockstep loop's messages (state, command, /clock, pose) are made and read as CDR bytes
(:mod:`agility_graph.cdr`); the ``*_msg`` functions give the same messages as objects.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from typing import NamedTuple

import numpy as np
from agility_metrics.maneuver_metrics import MetricResult, metrics_to_json
from agility_msgs.msg import AgilityMetric, AircraftState, ManeuverEvent, PilotCommand
from agility_sim.maneuvers.runner import Event
from agility_sim.sim import Outputs
from agility_sim.state import Commands
from builtin_interfaces.msg import Time
from geometry_msgs.msg import PoseStamped
from rclpy.serialization import deserialize_message
from rosgraph_msgs.msg import Clock

from agility_graph.cdr import FlatCodec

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


# ---- state ---------------------------------------------------------------------------
# The lockstep loop's messages travel as CDR bytes packed and unpacked here (agility_graph.cdr:
# one struct call instead of rclpy's field-by-field conversion of a message object).
_STATE = FlatCodec(AircraftState)
_COMMAND = FlatCodec(PilotCommand)
_CLOCK = FlatCodec(Clock)
_POSE = FlatCodec(PoseStamped)
_STAMP = ("header.stamp.sec", "header.stamp.nanosec")
if _STATE.names != (*_STAMP, "maneuver_index", "step", *Outputs._fields):
    raise ImportError("AircraftState's fields are not the stamp, maneuver_index, step and "
                      "the Outputs fields in order (agility_sim.channels)")
_COMMAND_VALUES = (*_STAMP, "maneuver_index", "step", *Commands._fields)
if _COMMAND.names != _COMMAND_VALUES:
    raise ImportError("PilotCommand's fields are not the stamp, maneuver_index, step and the "
                      "Commands fields in order")
_state_bytes = _STATE.fixed(("ned",))
_clock_bytes = _CLOCK.fixed()
_pose_bytes = _POSE.fixed(("map",))
_command_bytes = _COMMAND.fixed(("",))


class StateIn(NamedTuple):
    """An AircraftState as the pilot takes it: its outputs packed as the compiled pilot
    reads them, (28, 1) in Outputs order (agility_sim.maneuvers.runner.pack_outputs)."""

    maneuver_index: int
    step: int
    stamp_ns: int
    outputs: np.ndarray


def state_bytes(out: Outputs, maneuver_index: int, step: int, stamp_ns: int) -> bytes:
    """The AircraftState (CDR) of the outputs of one (scalar) state; frame "ned"."""
    sec, nsec = divmod(int(stamp_ns), 1_000_000_000)
    return _state_bytes(sec, nsec, int(maneuver_index), int(step), *out[:-1], int(out.flags))


def state_from_bytes(raw: bytes) -> StateIn:
    """The pilot's view of an AircraftState (CDR), exact (float64, flags as float)."""
    v, _ = _STATE.unpack(raw)
    return StateIn(v[2], v[3], v[0] * 1_000_000_000 + v[1],
                   np.array(v[4:], dtype=np.float64).reshape(len(Outputs._fields), 1))


class StateRow(NamedTuple):
    """An AircraftState as a row of values (the consumers that buffer the stream: the
    metric nodes): its stamp [ns], maneuver index, step and the Outputs fields."""

    stamp_ns: int
    maneuver_index: int
    step: int
    time_s: float
    north_m: float
    east_m: float
    altitude_m: float
    true_airspeed_mps: float
    calibrated_airspeed_mps: float
    mach: float
    dynamic_pressure_pa: float
    flight_path_angle_rad: float
    heading_rad: float
    bank_angle_rad: float
    roll_rate_rad_s: float
    angle_of_attack_rad: float
    pitch_angle_rad: float
    load_factor: float
    normal_load_factor: float
    load_factor_rate_per_s: float
    load_factor_available: float
    lift_n: float
    drag_n: float
    thrust_n: float
    weight_n: float
    weight_rate_n_s: float
    specific_energy_m: float
    specific_excess_power_mps: float
    throttle: float
    speedbrake: float
    flags: int


if StateRow._fields[3:] != Outputs._fields:
    raise ImportError("StateRow's fields are not the Outputs fields in order")


def state_row(raw: bytes) -> StateRow:
    """The StateRow of an AircraftState (CDR), exact."""
    v, _ = _STATE.unpack(raw)
    return StateRow(v[0] * 1_000_000_000 + v[1], *v[2:])


def state_msg(out: Outputs, maneuver_index: int, step: int, stamp_ns: int) -> AircraftState:
    """An AircraftState message object (for tools and tests; the nodes send the bytes)."""
    return deserialize_message(state_bytes(out, maneuver_index, step, stamp_ns),
                               AircraftState)


def history_from_msgs(msgs: Sequence) -> dict[str, np.ndarray]:
    """A time history (Outputs field -> array) from AircraftState messages (or StateRows)
    in step order."""
    hist = {f: np.fromiter((getattr(m, f) for m in msgs), dtype=np.float64, count=len(msgs))
            for f in FLOAT_FIELDS}
    hist["flags"] = np.fromiter((m.flags for m in msgs), dtype=np.uint32, count=len(msgs))
    return {f: hist[f] for f in Outputs._fields}


def clock_bytes(stamp_ns: int) -> bytes:
    """A rosgraph_msgs/Clock (CDR) at ``stamp_ns``."""
    return _clock_bytes(*divmod(int(stamp_ns), 1_000_000_000))


def pose_values(out: Outputs) -> tuple[float, ...]:
    """The aircraft pose in the ENU "map" frame (x east, y north, z up) and its attitude
    quaternion (x, y, z, w) from heading, pitch and bank (bank about the velocity vector
    used as body roll)."""
    yaw = math.pi / 2.0 - float(out.heading_rad)
    pitch = -float(out.pitch_angle_rad)  # FLU: a positive y-rotation is nose down
    roll = float(out.bank_angle_rad)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    return (float(out.east_m), float(out.north_m), float(out.altitude_m),
            sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy)


def pose_bytes(out: Outputs, stamp_ns: int) -> bytes:
    """A geometry_msgs/PoseStamped (CDR) of the outputs (frame "map", see pose_values)."""
    return _pose_bytes(*divmod(int(stamp_ns), 1_000_000_000), *pose_values(out))


def pose_msg(out: Outputs, stamp_ns: int) -> PoseStamped:
    """The same PoseStamped as a message object (the path's poses)."""
    p = PoseStamped()
    p.header.stamp = ns_to_time(stamp_ns)
    p.header.frame_id = "map"
    pos, q = p.pose.position, p.pose.orientation
    pos.x, pos.y, pos.z, q.x, q.y, q.z, q.w = pose_values(out)
    return p


# ---- commands --------------------------------------------------------------------------
def command_bytes(cmd: Commands, maneuver_index: int, step: int, stamp_ns: int) -> bytes:
    """The PilotCommand (CDR) of the core's (scalar) commands."""
    sec, nsec = divmod(int(stamp_ns), 1_000_000_000)
    return _command_bytes(sec, nsec, int(maneuver_index), int(step),
                          int(cmd.roll_mode), float(cmd.roll_value), int(cmd.normal_mode),
                          float(cmd.normal_value), int(cmd.power_mode),
                          float(cmd.power_value), float(cmd.speedbrake))


def command_msg(cmd: Commands, maneuver_index: int, step: int, stamp_ns: int) -> PilotCommand:
    """A PilotCommand message object (for tools and tests; the nodes send the bytes)."""
    return deserialize_message(command_bytes(cmd, maneuver_index, step, stamp_ns),
                               PilotCommand)


class CommandIn(NamedTuple):
    """A PilotCommand as flight_dynamics takes it."""

    maneuver_index: int
    step: int
    commands: Commands
    problems: list[str]  #: what is malformed in it (see checked_commands)


def command_from_bytes(raw: bytes) -> CommandIn:
    """A PilotCommand (CDR) as the core's commands, checked (see checked_commands)."""
    v, _ = _COMMAND.unpack(raw)
    cmd, problems = checked_commands(*v[4:])
    return CommandIn(v[2], v[3], cmd, problems)


def checked_commands(roll_mode, roll_value, normal_mode, normal_value, power_mode,
                     power_value, speedbrake) -> tuple[Commands, list[str]]:
    """The core's commands from a PilotCommand's fields, and what is malformed in them.

    An unknown mode makes that axis's value NaN, so the core replaces it by the hold command
    and raises FLAG_COMMAND_REJECTED, as it does for a NaN value. Out-of-range values are
    clamped (and flagged) by the core; they are reported here for the log line.
    """
    problems: list[str] = []
    fields: dict[str, np.generic] = {}
    for axis, mode, value in (("roll", roll_mode, roll_value),
                              ("normal", normal_mode, normal_value),
                              ("power", power_mode, power_value)):
        mode, value = int(mode), float(value)
        if mode not in COMMAND_MODES[axis + "_mode"]:
            problems.append(f"{axis}_mode={mode} (allowed 0 or 1)")
            mode, value = 0, math.nan
        elif not math.isfinite(value):
            problems.append(f"{axis}_value={value}")
        elif axis == "power" and mode == 0 and not 0.0 <= value <= 1.0:
            problems.append(f"power_value={value} (allowed 0..1)")
        # numpy scalars, as one aircraft's state fields: the core packs them as float64
        fields[axis + "_mode"] = np.int64(mode)
        fields[axis + "_value"] = np.float64(value)
    sb = float(speedbrake)
    if not (math.isfinite(sb) and 0.0 <= sb <= 1.0):
        problems.append(f"speedbrake={sb} (allowed 0..1)")
    fields["speedbrake"] = np.float64(sb)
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
