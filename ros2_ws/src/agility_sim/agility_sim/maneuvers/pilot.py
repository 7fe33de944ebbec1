"""The compiled pilot: a maneuver's laws and triggers as a program, flown by kernels.

:func:`program` turns a Maneuver's segments (agility_sim.maneuvers.laws) into arrays of
law codes and parameters; :func:`pilot_step` applies them to every aircraft of a batch for
one step: end and time-limit checks, the segment's trigger (hold timers), the move to the
next segment, and the commands of the segment it is then in. ManeuverRunner calls it step
by step (the maneuver_script node); :func:`fly_chunk` runs whole stretches of a headless
flight (pilot, step, outputs) without returning to Python.

Each aircraft is flown on its own, exactly as if alone in the batch: its segment, timers,
law memory and segment-start outputs are its own. Events are recorded with a sort key
(row, group, segment, aircraft) that orders them as a batch lists them: the ends at the
limits by aircraft, then the time-limit aborts, then the segment changes by segment and
aircraft.
"""

from __future__ import annotations

import numba
import numpy as np

from agility_sim.aerodynamics import fmax, fmin
from agility_sim.controls import clip
from agility_sim.events import EventKind
from agility_sim.jit import kernel, parallel_kernel
from agility_sim.maneuvers import laws as L
from agility_sim.sim import N_OUTPUTS, Outputs, air_of, bank_trig, outputs_from, step_from
from agility_sim.state import (
    FLAG_ENDED,
    NORMAL_G_ONSET,
    NORMAL_LOAD_FACTOR,
    POWER_LEVEL,
    ROLL_BANK_ANGLE,
    ROLL_RATE,
)
from agility_sim.units import G0_MPS2

_F = {name: i for i, name in enumerate(Outputs._fields)}
O_T, O_V, O_CAS = _F["time_s"], _F["true_airspeed_mps"], _F["calibrated_airspeed_mps"]
O_GAMMA, O_PSI, O_BANK = _F["flight_path_angle_rad"], _F["heading_rad"], _F["bank_angle_rad"]
O_P, O_ALPHA, O_THETA = _F["roll_rate_rad_s"], _F["angle_of_attack_rad"], _F["pitch_angle_rad"]
O_N, O_NN, O_NAVAIL = _F["load_factor"], _F["normal_load_factor"], _F["load_factor_available"]
O_LIFT, O_W, O_FLAGS = _F["lift_n"], _F["weight_n"], _F["flags"]
O_THR, O_SB = _F["throttle"], _F["speedbrake"]

# law codes
BANK, MIRROR_BANK, LEVEL_BANK, ROLL_RATE_LAW = 1, 2, 3, 4
LOAD_FACTOR, G_ONSET, HOLD_LEVEL, PITCH_TO = 1, 2, 3, 4
POWER = 1
# condition codes
AFTER, HEADING_CHANGE, BANK_CAPTURED, SPEED_REGAINED, CAS_GAIN, GAMMA_AT_LEAST, UNLOADED, \
    INPUTS_SETTLED, PITCH_CAPTURED = range(1, 10)
# event kinds (agility_sim.events), groups and reasons
EV_PHASE, EV_CAPTURE, EV_END, EV_ABORT, EV_LIMIT = (
    int(k) for k in (EventKind.PHASE, EventKind.CAPTURE, EventKind.END, EventKind.ABORT,
                     EventKind.LIMIT))
GROUP_ENDED, GROUP_TIMEOUT, GROUP_SEGMENT = 0, 1, 2
REASON_TRIGGER, REASON_FLAGS, REASON_TIME = 0, 1, 2
#: event record columns: row, group, segment, aircraft, order within, kind, phase segment,
#: reason, flags
EVENT_COLUMNS = 9


class UnsupportedLawError(TypeError):
    """A law or condition the compiled pilot has no code for."""


def _roll(law) -> tuple[float, ...]:
    if type(law) is L.Bank:
        return BANK, law.angle_rad, float(law.relative), 0.0, 0.0
    if type(law) is L.MirrorBank:
        return MIRROR_BANK, 0.0, 0.0, 0.0, 0.0
    if type(law) is L.LevelBank:
        return LEVEL_BANK, float(law.direction), law.k_gamma_per_s, 0.0, 0.0
    if type(law) is L.RollRate:
        return ROLL_RATE_LAW, law.rate_rad_s, 0.0, 0.0, 0.0
    raise UnsupportedLawError(f"roll law {law!r}")


def _normal(law) -> tuple[float, ...]:
    if type(law) is L.LoadFactor:
        return LOAD_FACTOR, law.value, 0.0, 0.0, 0.0
    if type(law) is L.GOnset:
        return G_ONSET, law.rate_per_s, law.target, 0.0, 0.0
    if type(law) is L.HoldLevel:
        return HOLD_LEVEL, law.k_gamma_per_s, 0.0, 0.0, 0.0
    if type(law) is L.PitchTo:
        return PITCH_TO, law.delta_theta_rad, law.k_theta_per_s, 0.0, 0.0
    raise UnsupportedLawError(f"normal law {law!r}")


def _power(law) -> tuple[float, ...]:
    if type(law) is L.Power:
        return POWER, law.level, 0.0, 0.0, 0.0
    raise UnsupportedLawError(f"power law {law!r}")


def _leaves(cond) -> list[tuple[float, ...]]:
    t = type(cond)
    if t is L.AllOf:
        return [leaf for part in cond.parts for leaf in _leaves(part)]
    if t is L.After:
        return [(AFTER, cond.seconds, 0.0, 0.0, 0.0)]
    if t is L.HeadingChange:
        return [(HEADING_CHANGE, cond.change_rad, float(cond.from_segment), 0.0, 0.0)]
    if t is L.BankCaptured:
        return [(BANK_CAPTURED, cond.tol_rad, cond.hold_s, 0.0, 0.0)]
    if t is L.SpeedRegained:
        return [(SPEED_REGAINED, cond.tol_mps, 0.0, 0.0, 0.0)]
    if t is L.CasGain:
        return [(CAS_GAIN, cond.gain_mps, 0.0, 0.0, 0.0)]
    if t is L.GammaAtLeast:
        return [(GAMMA_AT_LEAST, cond.gamma_rad, 0.0, 0.0, 0.0)]
    if t is L.Unloaded:
        return [(UNLOADED, cond.load_factor_max, cond.bank_max_rad, 0.0, 0.0)]
    if t is L.InputsSettled:
        return [(INPUTS_SETTLED, cond.throttle, cond.speedbrake, 0.0, 0.0)]
    if t is L.PitchCaptured:
        return [(PITCH_CAPTURED, cond.delta_theta_rad, cond.tol_rad, cond.rate_tol_rad_s,
                 cond.hold_s)]
    raise UnsupportedLawError(f"condition {cond!r}")


def _per_aircraft(params: tuple, n: int) -> np.ndarray:
    """A law's (code, parameters) as (5, n): a parameter may be one value per aircraft."""
    return np.array([np.broadcast_to(np.asarray(v, dtype=float), (n,)) for v in params])


def program(segments, n: int = 1) -> tuple[np.ndarray, ...]:
    """(laws (S, 3, 5, n): per segment the roll, normal and power law's code and parameters
    per aircraft; segment (S, 2): speed brake, capture; leaves (C, 5, n): the trigger
    conditions' codes and parameters (a segment's trigger is all of its leaves); first leaf
    per segment (S+1)). A law's parameter may be an array of one value per aircraft."""
    laws = np.array([[_per_aircraft(f(law), n) for f, law in
                      ((_roll, s.roll), (_normal, s.normal), (_power, s.power))]
                     for s in segments], dtype=float)
    seg = np.array([[s.speedbrake, float(s.capture)] for s in segments], dtype=float)
    leaves, first = [], [0]
    for s in segments:
        leaves += [_per_aircraft(leaf, n) for leaf in _leaves(s.until)]
        first.append(len(leaves))
    return (np.ascontiguousarray(laws), seg,
            np.ascontiguousarray(np.array(leaves, dtype=float).reshape(-1, 5, n)),
            np.array(first, dtype=np.int64))


# ---- the kernels -------------------------------------------------------------------------
@kernel
def _held(ok, timers, slot, i, dt, hold_s):
    t = timers[slot, i] + dt if ok else 0.0
    timers[slot, i] = t
    return ok and t >= hold_s - 1e-9


@kernel
def _leaf(code, p, o, start, seg0, prev, have_prev, command_bank, timers, slot, i, dt):
    """A trigger condition of aircraft ``i`` (column of the packed outputs ``o``)."""
    if code == AFTER:
        return o[O_T, i] - seg0[O_T, i] >= p[1, i] - 1e-9
    if code == HEADING_CHANGE:
        ref = seg0[O_PSI, i] if p[2, i] != 0.0 else start[O_PSI, i]
        return abs(o[O_PSI, i] - ref) >= p[1, i]
    if code == BANK_CAPTURED:
        ok = (abs(o[O_BANK, i] - command_bank[i]) <= p[1, i]) and (
            abs(o[O_P, i]) <= L.ROLL_RATE_STILL_RAD_S)
        return _held(ok, timers, slot, i, dt, p[2, i])
    if code == SPEED_REGAINED:
        return o[O_V, i] >= start[O_V, i] - p[1, i]
    if code == CAS_GAIN:
        return o[O_CAS, i] >= start[O_CAS, i] + p[1, i]
    if code == GAMMA_AT_LEAST:
        return o[O_GAMMA, i] >= p[1, i]
    if code == UNLOADED:
        return o[O_N, i] <= p[1, i] and abs(o[O_BANK, i]) <= p[2, i]
    if code == INPUTS_SETTLED:
        return abs(o[O_THR, i] - p[1, i]) < 1e-9 and abs(o[O_SB, i] - p[2, i]) < 1e-9
    if code == PITCH_CAPTURED:
        target = start[O_THETA, i] + p[1, i]
        prev_theta = prev[O_THETA, i] if have_prev else o[O_THETA, i]
        rate = (o[O_THETA, i] - prev_theta) / dt
        ok = abs(o[O_THETA, i] - target) <= p[2, i] and abs(rate) <= p[3, i]
        return _held(ok, timers, slot, i, dt, p[4, i])
    return False


@kernel
def _roll_law(p, o, seg0, i):
    code = p[0, i]
    if code == BANK:
        base = seg0[O_BANK, i] if p[2, i] != 0.0 else 0.0
        return ROLL_BANK_ANGLE, base + p[1, i]
    if code == MIRROR_BANK:
        return ROLL_BANK_ANGLE, -seg0[O_BANK, i]
    if code == LEVEL_BANK:
        n = fmax(o[O_NN, i], 1e-6)
        gam = o[O_GAMMA, i]
        c = (np.cos(gam) - o[O_V, i] * p[2, i] * gam / G0_MPS2) / n
        mu = np.arccos(clip(c, -1.0, 1.0))
        if p[1, i] == 0.0:
            side = -1.0 if seg0[O_BANK, i] < 0 else 1.0
        else:
            side = p[1, i]
        return ROLL_BANK_ANGLE, side * mu
    return ROLL_RATE, p[1, i]


@kernel
def _normal_law(p, o, start, seg0, memory, slot, i):
    code = p[0, i]
    if code == LOAD_FACTOR:
        return NORMAL_LOAD_FACTOR, fmin(p[1, i], o[O_NAVAIL, i])
    if code == G_ONSET:
        going = (o[O_N, i] - p[2, i]) * np.sign(p[1, i]) < 0
        if going:
            return NORMAL_G_ONSET, p[1, i]
        return NORMAL_LOAD_FACTOR, p[2, i]
    if code == HOLD_LEVEL:
        c = np.cos(o[O_BANK, i])
        gam = o[O_GAMMA, i]
        need = np.cos(gam) - o[O_V, i] * p[1, i] * gam / G0_MPS2
        thrust_part = o[O_NN, i] - o[O_N, i]
        n = need / fmax(c, 0.05) - thrust_part if c > 0.05 else o[O_NAVAIL, i]
        return NORMAL_LOAD_FACTOR, fmin(n, o[O_NAVAIL, i])
    # PITCH_TO
    target = start[O_THETA, i] + p[1, i]
    theta0 = seg0[O_THETA, i]
    tau = fmax(o[O_T, i] - seg0[O_T, i], 0.0)
    theta_c = target - (target - theta0) * np.exp(-p[2, i] * tau)
    a = o[O_ALPHA, i]
    if abs(a) > L._ALPHA_MIN_RAD:
        cla_qs = o[O_LIFT, i] / a
    else:
        cla_qs = memory[slot, i]
    memory[slot, i] = cla_qs
    n = (theta_c - o[O_GAMMA, i]) * cla_qs / o[O_W, i]
    if not np.isfinite(n):
        n = o[O_N, i]
    return NORMAL_LOAD_FACTOR, fmin(n, o[O_NAVAIL, i])


@kernel
def _event(events, n_events, row, group, seg, i, order, kind, phase, reason, flags):
    e = events[n_events]
    e[0], e[1], e[2], e[3], e[4] = row, group, seg, i, order
    e[5], e[6], e[7], e[8] = kind, phase, reason, flags
    return n_events + 1


@kernel
def pilot_one(prog, i, o, start, seg0, prev, have_prev, segment, done, timers, memory,
              command_bank, cmd, dt, max_time_s, row, events, n_events):
    """One aircraft's pilot for one step at its outputs (column ``i`` of ``o``): triggers,
    segment change (``seg0`` takes the outputs), commands into column ``i`` of ``cmd``.
    Returns the new number of event records."""
    laws, seg, leaves, first = prog
    n_seg = seg.shape[0]
    if not done[i]:
        flags = int(o[O_FLAGS, i])
        j = segment[i]
        if (flags & FLAG_ENDED) != 0:
            n_events = _event(events, n_events, row, GROUP_ENDED, 0, i, 0, EV_LIMIT, j,
                              REASON_FLAGS, flags)
            done[i] = True
        elif o[O_T, i] - start[O_T, i] >= max_time_s - 1e-9:
            n_events = _event(events, n_events, row, GROUP_TIMEOUT, 0, i, 0, EV_ABORT, j,
                              REASON_TIME, flags)
            done[i] = True
        elif o[O_T, i] > seg0[O_T, i]:  # a segment runs at least one step
            fired = True
            for leaf in range(first[j], first[j + 1]):  # every leaf: all timers advance
                if not _leaf(leaves[leaf, 0, i], leaves[leaf], o, start, seg0, prev, have_prev,
                             command_bank, timers, leaf, i, dt):
                    fired = False
            if fired:
                order = 0
                if seg[j, 1] != 0.0:
                    n_events = _event(events, n_events, row, GROUP_SEGMENT, j, i, order,
                                      EV_CAPTURE, j, REASON_TRIGGER, j)
                    order += 1
                if j + 1 < n_seg:
                    n_events = _event(events, n_events, row, GROUP_SEGMENT, j, i, order,
                                      EV_PHASE, j + 1, REASON_TRIGGER, j)
                    segment[i] = j + 1
                else:
                    n_events = _event(events, n_events, row, GROUP_SEGMENT, j, i, order,
                                      EV_END, j, REASON_TRIGGER, j)
                    done[i] = True
                for f in range(o.shape[0]):
                    seg0[f, i] = o[f, i]
                for leaf in range(timers.shape[0]):  # a new segment starts its timers afresh
                    timers[leaf, i] = 0.0
    # the commands of the segment flown now
    j = segment[i]
    roll_mode, roll_value = _roll_law(laws[j, 0], o, seg0, i)
    normal_mode, normal_value = _normal_law(laws[j, 1], o, start, seg0, memory, j, i)
    cmd[0, i], cmd[1, i] = roll_mode, roll_value
    cmd[2, i], cmd[3, i] = normal_mode, normal_value
    cmd[4, i], cmd[5, i] = POWER_LEVEL, laws[j, 2][1, i]
    cmd[6, i] = seg[j, 0]
    command_bank[i] = roll_value if roll_mode == ROLL_BANK_ANGLE else o[O_BANK, i]
    return n_events


@kernel
def pilot_step(prog, o, start, seg0, prev, have_prev, segment, done, timers, memory,
               command_bank, cmd, dt, max_time_s, row, events, n_events):
    """:func:`pilot_one` for every aircraft; returns the number of event records."""
    for i in range(o.shape[1]):
        n_events = pilot_one(prog, i, o, start, seg0, prev, have_prev, segment, done, timers,
                             memory, command_bank, cmd, dt, max_time_s, row, events, n_events)
    return n_events


def events_per_aircraft(prog) -> int:
    """Event records one aircraft can make in a whole flight: at most a capture and a phase
    change (or the end) per segment, or one limit or time-limit abort (segments only move
    forward)."""
    return 2 * prog[1].shape[0] + 1


@kernel
def _fly_one(model, design, dt, prog, state, o, start, seg0, prev, segment, done, timers,
             memory, command_bank, cmd, max_time_s, end_step, history, k0, k_stop, events,
             scratch, i):
    """Aircraft ``i`` from loop count ``k0`` until it is done or the count ``k_stop``:
    per count k the pilot at its outputs, then (unless it is done) the step and the outputs
    of the new state into ``history[k - k0]``. ``events``: this aircraft's own record
    buffer. Returns (the count it stopped at, its number of event records)."""
    n_events = 0
    k = k0
    # each state's air data and bank cosine and sine are evaluated once
    air, trig = air_of(model, state, design, i), bank_trig(state, i)
    while k < k_stop:
        n_events = pilot_one(prog, i, o, start, seg0, prev, k > 0, segment, done, timers,
                             memory, command_bank, cmd, dt, max_time_s, k, events, n_events)
        if done[i]:
            if end_step[i] < 0:
                end_step[i] = k
            return k, n_events
        for f in range(N_OUTPUTS):
            prev[f, i] = o[f, i]
        air, trig = step_from(model, state, cmd, design, i, dt, scratch, air, trig)
        for f in range(16):
            state[f, i] = scratch[f, i]
        outputs_from(model, state, design, i, o, air)
        for f in range(N_OUTPUTS):
            history[k - k0, f, i] = o[f, i]
        k += 1
    return k, n_events


@kernel
def _chunk_end(o, done, history, k0, k_stop, max_steps, reached):
    """After every aircraft flew its part of a chunk: the next count and whether the flight
    is finished; the rows of the aircraft that were done before the chunk's end repeat their
    last outputs (as if the batch had been stepped count by count)."""
    n = o.shape[1]
    all_done = True
    k_end = k0
    for i in range(n):
        all_done = all_done and done[i]
        k_end = max(k_end, reached[i])
    if not all_done:
        k_end = k_stop
    for i in range(n):
        for k in range(reached[i], k_end):
            for f in range(N_OUTPUTS):
                history[k - k0, f, i] = o[f, i]
    return k_end, all_done or k_end > max_steps


@kernel
def fly_chunk(model, design, dt, prog, state, o, start, seg0, prev, segment, done, timers,
              memory, command_bank, cmd, max_time_s, end_step, history, k0, max_steps,
              events, n_events, scratch, reached):
    """Fly on from loop count ``k0`` (the outputs ``o`` are those of history row ``k0``):
    per count k the pilot at the outputs, then, unless every aircraft is done, the step and
    the outputs of the new state into ``history[k - k0]`` (row k + 1 of the flight), until
    ``history`` is full. Each aircraft is flown on its own, its event records into
    ``events[i]`` (``n_events[i]`` of them; sized by :func:`events_per_aircraft`); aircraft
    that are done are no longer stepped (their outputs repeat). Returns (the next count,
    finished)."""
    k_stop = min(k0 + history.shape[0], max_steps + 1)
    for i in range(o.shape[1]):
        reached[i], n_events[i] = _fly_one(model, design, dt, prog, state, o, start, seg0,
                                           prev, segment, done, timers, memory, command_bank,
                                           cmd, max_time_s, end_step, history, k0, k_stop,
                                           events[i], scratch, i)
    return _chunk_end(o, done, history, k0, k_stop, max_steps, reached)


@parallel_kernel
def fly_chunk_parallel(model, design, dt, prog, state, o, start, seg0, prev, segment, done,
                       timers, memory, command_bank, cmd, max_time_s, end_step, history, k0,
                       max_steps, events, n_events, scratch, reached):
    """:func:`fly_chunk` with the aircraft spread over the machine's cores (each is flown
    on its own: the same numbers)."""
    k_stop = min(k0 + history.shape[0], max_steps + 1)
    for i in numba.prange(o.shape[1]):
        reached[i], n_events[i] = _fly_one(model, design, dt, prog, state, o, start, seg0,
                                           prev, segment, done, timers, memory, command_bank,
                                           cmd, max_time_s, end_step, history, k0, k_stop,
                                           events[i], scratch, i)
    return _chunk_end(o, done, history, k0, k_stop, max_steps, reached)
