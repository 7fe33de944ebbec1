"""Fly maneuvers: a vectorised pilot (ManeuverRunner) and the headless executive (fly).

The same ManeuverRunner is used by the headless run and by the maneuver_script node, so
the commands, events and phases are identical in both.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from agility_sim.aircraft import Aircraft
from agility_sim.events import EventKind
from agility_sim.maneuvers.laws import Context
from agility_sim.maneuvers.library import Maneuver
from agility_sim.sim import Outputs, Simulation, end_reason
from agility_sim.state import FLAG_ENDED, Commands, Design, SimState, make_commands
from agility_sim.units import FT_M, LBF_N


class Event(NamedTuple):
    """A maneuver event (see agility_msgs/ManeuverEvent)."""

    step: int
    time_s: float
    index: int  #: aircraft index in the batch (0 for a single run)
    maneuver: str
    phase: str
    event: int  #: an EventKind value
    reason: str


def _where(mask, new: Outputs, old: Outputs) -> Outputs:
    return Outputs(*(np.where(mask, a, b) for a, b in zip(new, old, strict=True)))


class ManeuverRunner:
    """The pilot: turns the state stream into commands and events, segment by segment."""

    def __init__(self, maneuver: Maneuver, dt_s: float) -> None:
        self.maneuver = maneuver
        self.dt_s = dt_s
        self.segment: np.ndarray | None = None
        self.done: np.ndarray | None = None
        self.ctx: Context | None = None
        self.cmd: Commands | None = None

    def start(self, out: Outputs) -> list[Event]:
        """Begin at the state ``out`` (maneuver start, step 0)."""
        shape = np.shape(out.time_s)
        self.segment = np.zeros(shape, dtype=np.int64)
        self.done = np.zeros(shape, dtype=bool)
        self.ctx = Context(start=out, segment_start=out,
                           command_bank_rad=np.asarray(out.bank_angle_rad, float).copy(),
                           dt_s=self.dt_s)
        first = self.maneuver.segments[0].name
        return [self._event(out, i, first, EventKind.START, "maneuver started")
                for i in range(int(np.prod(shape)))]

    def _event(self, out: Outputs, i: int, phase: str, kind: int, reason: str) -> Event:
        step = int(np.ravel(np.round(out.time_s / self.dt_s))[i])
        return Event(step, float(np.ravel(out.time_s)[i]), i, self.maneuver.name, phase,
                     int(kind), reason)

    def update(self, out: Outputs) -> tuple[Commands, list[Event]]:
        """Check triggers at ``out``, move on segments, and return the next commands."""
        segs = self.maneuver.segments
        ctx = self.ctx
        events: list[Event] = []
        ended = ((np.asarray(out.flags) & FLAG_ENDED) != 0) & ~self.done
        for i in np.flatnonzero(np.ravel(ended)):
            phase = segs[int(np.ravel(self.segment)[i])].name
            events.append(self._event(out, i, phase, EventKind.ABORT,
                                      end_reason(int(np.ravel(out.flags)[i]))))
        timeout = (out.time_s - ctx.start.time_s >= self.maneuver.params["max_time_s"] - 1e-9)
        timeout = timeout & ~self.done & ~ended
        for i in np.flatnonzero(np.ravel(timeout)):
            phase = segs[int(np.ravel(self.segment)[i])].name
            events.append(self._event(out, i, phase, EventKind.ABORT, "time limit reached"))
        self.done = self.done | ended | timeout

        # Each aircraft makes at most one transition per step (its events stay ordered), and
        # every aircraft's triggers are checked every step, whatever segment the others fly:
        # a batch behaves exactly as its members flown one by one.
        segment_now = self.segment.copy()
        for j, seg in enumerate(segs):
            # A segment runs at least one step, so its own commands are in force first.
            mask = (segment_now == j) & ~self.done & (out.time_s > ctx.segment_start.time_s)
            if not mask.any():
                continue
            before = dict(ctx.timers)
            fired = seg.until(out, ctx) & mask
            # Hold timers advance only for the aircraft that fly this segment.
            for key, t in ctx.timers.items():
                ctx.timers[key] = np.where(mask, t, before.get(key, 0.0))
            if not fired.any():
                continue
            for i in np.flatnonzero(np.ravel(fired)):
                reason = seg.until.describe()
                if seg.capture:
                    events.append(self._event(out, i, seg.name, EventKind.CAPTURE, reason))
                if j + 1 < len(segs):
                    events.append(self._event(out, i, segs[j + 1].name, EventKind.PHASE, reason))
                else:
                    events.append(self._event(out, i, seg.name, EventKind.END, reason))
            last = fired & (j + 1 >= len(segs))
            self.done = self.done | last
            self.segment = np.where(fired & ~last, j + 1, self.segment)
            ctx.segment_start = _where(fired, out, ctx.segment_start)
            # A new segment starts its hold timers afresh.
            for key in list(ctx.timers):
                ctx.timers[key] = np.where(fired, 0.0, ctx.timers[key])
        self.cmd = self._commands(out)
        ctx.previous = out
        return self.cmd, events

    def _commands(self, out: Outputs) -> Commands:
        shape = np.shape(out.time_s)
        cmd = make_commands(shape)
        fields = {k: np.array(v) for k, v in cmd._asdict().items()}
        ctx = self.ctx
        for j, seg in enumerate(self.maneuver.segments):
            mask = self.segment == j
            if not mask.any():
                continue
            for prefix, law in (("roll", seg.roll), ("normal", seg.normal), ("power", seg.power)):
                mode, value = law(out, ctx)
                fields[prefix + "_mode"] = np.where(mask, mode, fields[prefix + "_mode"])
                fields[prefix + "_value"] = np.where(mask, value, fields[prefix + "_value"])
            fields["speedbrake"] = np.where(mask, seg.speedbrake, fields["speedbrake"])
        ctx.command_bank_rad = np.where(fields["roll_mode"] == 0, fields["roll_value"],
                                        out.bank_angle_rad)
        return Commands(**{k: fields[k].astype(v.dtype) for k, v in cmd._asdict().items()})


# ---- the headless executive ------------------------------------------------------------
def design_of(maneuver: Maneuver) -> Design:
    p = maneuver.params
    return Design(thrust_scale=p["thrust_scale"], wing_area_scale=p["wing_area_scale"],
                  roll_rate_scale=p["roll_rate_scale"], g_onset_scale=p["g_onset_scale"],
                  spool_time_scale=p["spool_time_scale"])


_TRIM_ITERATIONS = 6  #: fixed point on T sin(alpha)/W; contracts by ~T/(C_L_alpha q S)


def setup(maneuver: Maneuver, aircraft: Aircraft, dt_s: float = 0.01, mach=None,
          altitude_ft=None, design: Design | None = None,
          weight_lb=None) -> tuple[Simulation, SimState]:
    """The simulation and initial state of a maneuver (batch if mach/altitude/weight are
    arrays). ``weight_lb`` (per aircraft, <= 0 = the aircraft file's) overrides the
    maneuver's ``weight_lb`` parameter."""
    sim = Simulation(aircraft, design or design_of(maneuver), dt_s)
    h = np.asarray(maneuver.altitude_ft if altitude_ft is None else altitude_ft, float) * FT_M
    m = np.asarray(maneuver.mach if mach is None else mach, float)
    w_lb = np.asarray(maneuver.params["weight_lb"] if weight_lb is None else weight_lb, float)
    w = np.where(w_lb <= 0, aircraft.weight_n, w_lb * LBF_N)
    state = sim.initial_state(h, m, throttle=maneuver.initial.throttle, weight_n=w)
    ini = maneuver.initial
    n = np.full(np.shape(state.time_s), ini.load_factor)
    # The initial load factor is within the available one (lift limit and n_max on the
    # normal load factor, at the initial power), like every later one (inf = the maximum).
    n_hi = sim.outputs(state).load_factor_available
    n = np.minimum(n, n_hi)
    state = state._replace(load_factor=n,
                           flight_path_angle_rad=np.full_like(n, ini.flight_path_angle_rad))
    if ini.level_bank:  # the bank of a level turn, with the thrust's normal force included
        n_total = sim.outputs(state).normal_load_factor
        state = state._replace(bank_angle_rad=np.arccos(np.clip(1.0 / n_total, -1.0, 1.0)))
    elif np.isfinite(ini.load_factor):  # wings level: the *normal* load factor (1 = level)
        for _ in range(_TRIM_ITERATIONS):
            excess = sim.outputs(state).normal_load_factor - ini.load_factor
            state = state._replace(load_factor=np.minimum(state.load_factor - excess, n_hi))
    return sim, state


@dataclass
class FlightRun:
    """The result of a headless flight: time histories, events and outcome."""

    maneuver: Maneuver
    aircraft: Aircraft
    dt_s: float
    history: dict[str, np.ndarray]  #: Outputs field -> array (steps, *batch)
    events: list[Event]
    end_step: np.ndarray  #: last recorded step of each aircraft
    completed: np.ndarray  #: maneuver ended normally (END), per aircraft
    reason: list[str]  #: end or abort reason, per aircraft

    def single(self, i: int = 0) -> dict[str, np.ndarray]:
        """The time history of aircraft ``i``, cut at its end step: one row per step.

        A run ended by a limit (Mach, ground, speed) does not take its last step, so the
        history holds its last valid state twice, as flown and with the end flags; only
        the flagged row is kept, and the times stay strictly increasing.
        """
        k = int(np.ravel(self.end_step)[i]) + 1
        if np.ndim(self.end_step) == 0:
            h = {f: v[:k] for f, v in self.history.items()}
        else:
            h = {f: v[:k, i] for f, v in self.history.items()}
        t = h["time_s"]
        if len(t) >= 2 and t[-1] == t[-2]:
            h = {f: np.delete(v, -2, axis=0) for f, v in h.items()}
        return h

    def events_of(self, i: int = 0) -> list[Event]:
        return [e for e in self.events if e.index == i]


def fly(maneuver: Maneuver, aircraft: Aircraft, dt_s: float = 0.01, mach=None,
        altitude_ft=None, design: Design | None = None, progress=None,
        weight_lb=None) -> FlightRun:
    """Fly ``maneuver`` with the core alone (one aircraft, or a batch over mach, altitude,
    design scales and weight; see :func:`setup`)."""
    sim, state = setup(maneuver, aircraft, dt_s, mach, altitude_ft, design, weight_lb)
    runner = ManeuverRunner(maneuver, dt_s)
    out = sim.outputs(state)
    events = runner.start(out)
    rows: list[Outputs] = [out]
    max_steps = int(math.ceil(maneuver.params["max_time_s"] / dt_s)) + 1
    end_step = np.full(np.shape(state.time_s), -1, dtype=np.int64)
    for k in range(max_steps + 1):
        cmd, ev = runner.update(out)
        events.extend(ev)
        end_step = np.where(runner.done & (end_step < 0), k, end_step)
        if runner.done.all():
            break
        state = sim.step(state, cmd)
        out = sim.outputs(state)
        rows.append(out)
        if progress is not None:
            progress(k, max_steps)
    end_step = np.where(end_step < 0, len(rows) - 1, end_step)
    history = {f: np.stack([getattr(r, f) for r in rows]) for f in Outputs._fields}
    completed = np.zeros(end_step.size, dtype=bool)
    reasons = [""] * end_step.size
    for e in events:
        if e.event in (EventKind.END, EventKind.ABORT):
            completed[e.index] = e.event == EventKind.END
            reasons[e.index] = e.reason
    return FlightRun(maneuver, aircraft, dt_s, history, events, end_step,
                     completed.reshape(end_step.shape), reasons)
