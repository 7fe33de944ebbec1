"""Pilot-input dynamics: roll, normal load factor, power level and speed brake.

Each input moves toward its command at a rate limit over one step, exactly (no overshoot):
roll at the roll-rate limit p_max(n, M) (FLAG_ROLL_RATE_LIMITED whenever the limit binds,
for a bank-angle command as for a roll-rate command), load factor at the g-onset limit and
within the available load factor, power level at 1/spool_time (idle to max A/B in one
spool time), speed brake at 1/travel_time. The integrator interpolates them linearly
within the step.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from agility_sim.state import (
    FLAG_COMMAND_REJECTED,
    FLAG_G_LIMITED,
    FLAG_G_ONSET_LIMITED,
    FLAG_LIFT_LIMITED,
    FLAG_ROLL_RATE_LIMITED,
    NORMAL_G_ONSET,
    POWER_RATE,
    ROLL_RATE,
    Commands,
)


class InputStep(NamedTuple):
    """Pilot-input states at the end of a step, and the flags raised on the way."""

    bank_angle_rad: np.ndarray
    load_factor: np.ndarray
    throttle: np.ndarray
    speedbrake: np.ndarray
    flags: np.ndarray


def _clip(x, lo, hi):
    """np.clip's values (NaN stays NaN) with two ufunc calls: faster for one aircraft."""
    return np.minimum(np.maximum(x, lo), hi)


def bits(condition, flag: int) -> np.ndarray:
    """``flag`` where ``condition`` holds, else 0 (uint32)."""
    return np.asarray(condition, dtype=np.uint32) * np.uint32(flag)


def sanitize(cmd: Commands, fallback) -> tuple[Commands, np.ndarray]:
    """Replace non-finite command values by ``fallback`` ones; return (commands, rejected).

    ``fallback`` is a Commands, or a callable that returns one (called only when needed).
    """
    values = [np.asarray(v) for v in cmd]
    floats = [i for i, v in enumerate(values) if v.dtype.kind == "f"]
    total = sum(values[i] for i in floats)
    if np.isfinite(total).all():  # the usual case: nothing to replace
        return Commands(*values), np.zeros(np.shape(cmd.roll_value), dtype=bool)
    safe = fallback() if callable(fallback) else fallback
    rejected = np.zeros(np.shape(cmd.roll_value), dtype=bool)
    for i in floats:
        bad = ~np.isfinite(values[i])
        rejected = rejected | bad
        values[i] = np.where(bad, safe[i], values[i])
    return Commands(*values), rejected


def step_inputs(
    cmd: Commands,
    bank_rad, load_factor, throttle, speedbrake,
    roll_rate_max_rad_s, g_onset_max_per_s, spool_time_s, speedbrake_time_s,
    n_max_avail, n_min_avail, lift_limited, dt_s: float,
) -> InputStep:
    """Advance the four pilot inputs by ``dt_s`` under their limits."""
    flags = np.zeros(np.shape(bank_rad), dtype=np.uint32)

    # Roll: a bank-angle command flown at the roll-rate limit, or a roll-rate command.
    p_lim = roll_rate_max_rad_s * dt_s
    want = np.where(cmd.roll_mode == ROLL_RATE, cmd.roll_value * dt_s, cmd.roll_value - bank_rad)
    dphi = _clip(want, -p_lim, p_lim)
    flags |= bits(np.abs(want) > p_lim, FLAG_ROLL_RATE_LIMITED)  # either mode
    bank1 = bank_rad + dphi

    # Normal: a load-factor command flown at the g-onset limit, or a g-onset command.
    dn_lim = g_onset_max_per_s * dt_s
    target = np.where(cmd.normal_mode == NORMAL_G_ONSET, load_factor + cmd.normal_value * dt_s,
                      cmd.normal_value)
    clamped = _clip(target, n_min_avail, n_max_avail)
    was_clamped = clamped != target
    dn = _clip(clamped - load_factor, -dn_lim, dn_lim)
    onset_limited = np.abs(clamped - load_factor) > dn_lim
    n1 = _clip(load_factor + dn, n_min_avail, n_max_avail)
    flags |= bits(onset_limited, FLAG_G_ONSET_LIMITED)
    limit_hit = was_clamped | (n1 != load_factor + dn)
    flags |= bits(limit_hit & lift_limited, FLAG_LIFT_LIMITED)
    flags |= bits(limit_hit & ~lift_limited, FLAG_G_LIMITED)

    # Power: a level command with spool dynamics (rate limit), or a power-rate command.
    dp_lim = dt_s / spool_time_s
    want_p = np.where(cmd.power_mode == POWER_RATE, cmd.power_value * dt_s,
                      _clip(cmd.power_value, 0.0, 1.0) - throttle)
    p1 = _clip(throttle + _clip(want_p, -dp_lim, dp_lim), 0.0, 1.0)

    # Speed brake: travel at full range per travel time.
    db_lim = dt_s / speedbrake_time_s
    sb1 = speedbrake + _clip(_clip(cmd.speedbrake, 0.0, 1.0) - speedbrake, -db_lim, db_lim)

    bad_range = ((cmd.power_mode != POWER_RATE) & ((cmd.power_value < 0) | (cmd.power_value > 1))
                 ) | (cmd.speedbrake < 0) | (cmd.speedbrake > 1)
    flags |= bits(bad_range, FLAG_COMMAND_REJECTED)
    return InputStep(bank1, n1, p1, sb1, flags)
