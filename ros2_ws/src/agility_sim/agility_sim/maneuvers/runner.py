"""Fly maneuvers: a vectorised pilot (ManeuverRunner) and the headless executive (fly).

The same ManeuverRunner is used by the headless run and by the maneuver_script node, so
the commands, events and phases are identical in both.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numba
import numpy as np

from agility_sim.aircraft import Aircraft
from agility_sim.events import EventKind, is_closing
from agility_sim.maneuvers import pilot
from agility_sim.maneuvers.library import Maneuver
from agility_sim.sim import N_OUTPUTS, Outputs, Simulation, end_reason
from agility_sim.state import Commands, Design, SimState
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


def pack_outputs(out: Outputs | np.ndarray) -> np.ndarray:
    """Outputs as one (28, N) float array, the compiled pilot's input (such an array, C
    contiguous float64, is returned as it is)."""
    if isinstance(out, np.ndarray):
        if out.ndim == 2 and out.shape[0] == N_OUTPUTS and out.dtype == np.float64 \
                and out.flags.c_contiguous:
            return out
        raise ValueError(f"packed outputs: a C-contiguous float64 array of shape "
                         f"({N_OUTPUTS}, N), got {out.dtype} {out.shape}")
    n = int(np.size(out.time_s))
    try:
        packed = np.array(out, dtype=float)
    except ValueError:  # fields of different shapes: broadcast them
        packed = np.array(np.broadcast_arrays(*(np.asarray(v, float) for v in out)))
    return np.ascontiguousarray(packed.reshape(N_OUTPUTS, n))


def _commands(cmd: np.ndarray, shape: tuple[int, ...]) -> Commands:
    rows = [cmd[k].reshape(shape) for k in range(7)]
    for k in (0, 2, 4):  # the modes
        rows[k] = rows[k].astype(np.int64)
    return Commands(*rows)


class ManeuverRunner:
    """The pilot: turns the state stream into commands and events, segment by segment.

    The laws and triggers run in the compiled pilot (agility_sim.maneuvers.pilot); this
    class holds each aircraft's pilot state between steps.
    """

    def __init__(self, maneuver: Maneuver, dt_s: float) -> None:
        self.maneuver = maneuver
        self.dt_s = dt_s
        self.program: tuple[np.ndarray, ...] = ()  #: the compiled pilot's (start())
        self.shape: tuple[int, ...] = ()
        self.cmd: Commands | None = None
        self.row = 0
        self._state: dict[str, np.ndarray] = {}

    @property
    def segment(self) -> np.ndarray:
        """Index of the segment each aircraft flies."""
        return self._state["segment"].reshape(self.shape)

    @property
    def done(self) -> np.ndarray:
        """Whether each aircraft's maneuver has ended (END, ABORT or LIMIT)."""
        return self._state["done"].reshape(self.shape)

    def start(self, out: Outputs) -> list[Event]:
        """Begin at the state ``out`` (maneuver start, step 0)."""
        self.shape = np.shape(out.time_s)
        o = pack_outputs(out)
        n = o.shape[1]
        self.program = pilot.program(self.maneuver.segments, n)
        leaves, segments = self.program[2].shape[0], self.program[1].shape[0]
        self._state = dict(
            start=o.copy(), seg0=o.copy(), prev=o.copy(),
            segment=np.zeros(n, dtype=np.int64), done=np.zeros(n, dtype=bool),
            timers=np.zeros((leaves, n)), memory=np.full((segments, n), np.inf),
            command_bank=o[pilot.O_BANK].copy(),
        )
        self.row = 0
        first = self.maneuver.segments[0].name
        times = o[pilot.O_T]
        return [Event(int(np.round(times[i] / self.dt_s)), float(times[i]), i,
                      self.maneuver.name, first, int(EventKind.START), "maneuver started")
                for i in range(n)]

    def update(self, out: Outputs | np.ndarray) -> tuple[Commands, list[Event]]:
        """Check triggers at ``out`` (Outputs, or packed as by :func:`pack_outputs`), move
        on segments, and return the next commands."""
        o = pack_outputs(out)
        n = o.shape[1]
        st = self._state
        cmd = np.empty((7, n))
        records = np.empty((2 * n + 1, pilot.EVENT_COLUMNS), dtype=np.int64)
        n_ev = pilot.pilot_step(self.program, o, st["start"], st["seg0"], st["prev"],
                                self.row > 0, st["segment"], st["done"], st["timers"],
                                st["memory"], st["command_bank"], cmd, self.dt_s,
                                float(self.maneuver.params["max_time_s"]), self.row, records,
                                0)
        st["prev"][...] = o
        self.row += 1
        self.cmd = _commands(cmd, self.shape)
        return self.cmd, self.events(records[:n_ev], lambda r, i: o[pilot.O_T, i])

    def events(self, records: np.ndarray, time_of) -> list[Event]:
        """Events of pilot records, in a batch's order; ``time_of(row, i)`` gives the time
        of aircraft ``i`` at history row ``row``."""
        segs = self.maneuver.segments
        order = np.lexsort(records[:, 4::-1].T) if len(records) else []
        result = []
        for r in records[order]:
            row, _, seg, i, _, kind, phase, reason, flags = (int(v) for v in r)
            if reason == pilot.REASON_FLAGS:
                text = end_reason(flags)
            elif reason == pilot.REASON_TIME:
                text = "time limit reached"
            else:
                text = segs[seg].until.describe()
            t = float(time_of(row, i))
            result.append(Event(int(np.round(t / self.dt_s)), t, i, self.maneuver.name,
                                segs[phase].name, kind, text))
        return result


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
        state = state._replace(bank_angle_rad=ini.bank_side
                               * np.arccos(np.clip(1.0 / n_total, -1.0, 1.0)))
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


#: batches of at least this many aircraft are flown on all cores (fly_chunk_parallel)
PARALLEL_MIN_FLIGHTS = 16


#: a flight's history is one array when its largest size (max_time_s) is at most this
HISTORY_RESERVE_BYTES = 2 << 30


def run_chunk(chunk, *args):
    """``chunk(*args)``; the parallel one hands the aircraft to the cores 8 at a time, in
    turn (dynamically: aircraft of one batch fly for very different times), 8 being the
    float64s of a cache line (a thread writes whole lines of the history)."""
    if chunk is not pilot.fly_chunk_parallel:
        return chunk(*args)
    before = numba.set_parallel_chunksize(8)
    try:
        return chunk(*args)
    finally:
        numba.set_parallel_chunksize(before)


def _chunk_rows(n: int) -> int:
    """History rows per compiled stretch: about 32 MB of outputs, 16..1024 rows."""
    return int(min(1024, max(16, (32 << 20) // (8 * N_OUTPUTS * n))))


def fly(maneuver: Maneuver, aircraft: Aircraft, dt_s: float = 0.01, mach=None,
        altitude_ft=None, design: Design | None = None, progress=None,
        weight_lb=None) -> FlightRun:
    """Fly ``maneuver`` with the core alone (one aircraft, or a batch over mach, altitude,
    design scales and weight; see :func:`setup`). Pilot, step and outputs run compiled, a
    stretch of steps per call; an aircraft whose maneuver has ended is no longer stepped
    (its history rows after its end step repeat its last outputs)."""
    sim, state = setup(maneuver, aircraft, dt_s, mach, altitude_ft, design, weight_lb)
    shape = np.shape(state.time_s)
    runner = ManeuverRunner(maneuver, dt_s)
    out = sim.outputs(state)
    events = runner.start(out)
    st = runner._state
    o = pack_outputs(out)
    n = o.shape[1]
    s = np.array(sim.packed_state(state), dtype=float)
    design_p = sim.packed_design(shape)
    max_steps = int(math.ceil(maneuver.params["max_time_s"] / dt_s)) + 1
    end_step = np.full(n, -1, dtype=np.int64)
    cmd = np.empty((7, n))
    scratch = np.empty_like(s)
    records = np.empty((n, pilot.events_per_aircraft(runner.program), pilot.EVENT_COLUMNS),
                       dtype=np.int64)
    n_records = np.zeros(n, dtype=np.int64)
    reached = np.zeros(n, dtype=np.int64)
    chunk = pilot.fly_chunk_parallel if n >= PARALLEL_MIN_FLIGHTS else pilot.fly_chunk
    kept: list[np.ndarray] = []
    # the history in one array when its largest size may be reserved (pages that are never
    # written cost nothing), so that no chunk is copied; else chunk by chunk, joined at the end
    whole = None
    if (max_steps + 2) * N_OUTPUTS * n * 8 <= HISTORY_RESERVE_BYTES:
        whole = np.empty((max_steps + 2, N_OUTPUTS, n))
        whole[0] = o
    chunks = [o.copy()[None]]
    k, finished = 0, False
    while not finished:
        rows_k = _chunk_rows(n)
        hist = (whole[k + 1:k + 1 + rows_k] if whole is not None
                else np.empty((rows_k, N_OUTPUTS, n)))
        k_next, finished = run_chunk(chunk,
            sim.model, design_p, sim.dt_s, runner.program, s, o, st["start"], st["seg0"],
            st["prev"], st["segment"], st["done"], st["timers"], st["memory"],
            st["command_bank"], cmd, float(maneuver.params["max_time_s"]), end_step, hist, k,
            max_steps, records, n_records, scratch, reached)
        if whole is None:
            chunks.append(hist[:k_next - k])
        kept += [records[i, :n_records[i]].copy() for i in np.flatnonzero(n_records)]
        k = k_next
        if progress is not None:
            progress(min(k, max_steps), max_steps)
    rows = whole[:k + 1] if whole is not None else np.concatenate(chunks)
    end_step = np.where(end_step < 0, len(rows) - 1, end_step)
    times = rows[:, pilot.O_T, :]
    events += runner.events(np.concatenate(kept) if kept else records[0, :0],
                            lambda r, i: times[r, i])
    history = {f: rows[:, j, :].reshape((len(rows),) + shape)
               for j, f in enumerate(Outputs._fields)}
    history["flags"] = history["flags"].astype(np.uint32)
    completed = np.zeros(n, dtype=bool)
    reasons = [""] * n
    for e in events:
        if is_closing(e):
            completed[e.index] = e.event == EventKind.END
            reasons[e.index] = e.reason
    return FlightRun(maneuver, aircraft, dt_s, history, events, end_step.reshape(shape),
                     completed.reshape(shape), reasons)
