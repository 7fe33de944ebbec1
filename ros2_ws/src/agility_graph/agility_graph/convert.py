"""Conversions between the core's named tuples and the agility_msgs messages (exact, SI).

Every float travels as float64 and the flags as uint32, so a state rebuilt from a message
equals the core's to the bit, and the graph reproduces the headless run exactly.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np
from agility_msgs.msg import AircraftState, ManeuverEvent, PilotCommand
from agility_sim.maneuvers.runner import EVENT_ABORT, EVENT_NAMES, Event
from agility_sim.sim import END_REASONS, Outputs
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


def final_step(event) -> int:
    """The step of a maneuver's last state, from its END/ABORT event.

    It is the event's step, except when a limit (Mach, ground, speed) ended the run: the
    core then does not take the step, and the flagged last state comes one step later with
    the same time.
    """
    ended_by_limit = int(event.event) == EVENT_ABORT and str(event.reason) in END_REASONS.values()
    return int(event.step) + (1 if ended_by_limit else 0)


def as_flown(states: Sequence) -> list:
    """The states of one maneuver, in step order, shaped as the headless run's history
    (:meth:`agility_sim.maneuvers.runner.FlightRun.single`): of a last state held twice (a
    limit ended the run) only the flagged one is kept."""
    out = sorted(states, key=lambda m: int(m.step))
    if len(out) >= 2 and float(out[-1].time_s) == float(out[-2].time_s):
        del out[-2]
    return out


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


def event_dict(m) -> dict:
    """A ManeuverEvent (or Event) as the metrics' event dict."""
    return {"time_s": float(m.time_s), "step": int(m.step), "phase": str(m.phase),
            "event": EVENT_NAMES[int(m.event)], "reason": str(m.reason)}


def event_dicts(events: Iterable) -> list[dict]:
    return [event_dict(e) for e in events]
