"""Pilot-input dynamics: roll, normal load factor, power level and speed brake.

Each input moves toward its command at a rate limit over one step, exactly (no overshoot):
roll at the roll-rate limit p_max(n, M) (FLAG_ROLL_RATE_LIMITED whenever the limit binds,
for a bank-angle command as for a roll-rate command), load factor at the g-onset limit and
within the available load factor, power level at 1/spool_time (idle to max A/B in one
spool time), speed brake at 1/travel_time. The integrator interpolates them linearly
within the step. Compiled kernels, one aircraft per call.
"""

from __future__ import annotations

import numpy as np

from agility_sim.aerodynamics import fmax, fmin
from agility_sim.jit import inline, kernel
from agility_sim.state import (
    FLAG_COMMAND_REJECTED,
    FLAG_G_LIMITED,
    FLAG_G_ONSET_LIMITED,
    FLAG_LIFT_LIMITED,
    FLAG_ROLL_RATE_LIMITED,
    NORMAL_G_ONSET,
    POWER_RATE,
    ROLL_RATE,
)


@inline
def clip(x, lo, hi):
    """np.clip's value (NaN stays NaN)."""
    return fmin(fmax(x, lo), hi)


@inline
def finite_or(value, fallback):
    """(``value`` if finite else ``fallback``, whether it was replaced)."""
    if np.isfinite(value):
        return value, False
    return fallback, True


@kernel
def step_inputs(roll_mode, roll_value, normal_mode, normal_value, power_mode, power_value,
                speedbrake_cmd, bank_rad, load_factor, throttle, speedbrake,
                roll_rate_max_rad_s, g_onset_max_per_s, spool_time_s, speedbrake_time_s,
                n_max_avail, n_min_avail, lift_limited, dt_s):
    """The four pilot inputs advanced by ``dt_s`` under their limits: (bank, N_z, power
    level, speed brake, flags)."""
    flags = 0

    # Roll: a bank-angle command flown at the roll-rate limit, or a roll-rate command.
    p_lim = roll_rate_max_rad_s * dt_s
    want = roll_value * dt_s if roll_mode == ROLL_RATE else roll_value - bank_rad
    dphi = clip(want, -p_lim, p_lim)
    if abs(want) > p_lim:  # either mode
        flags |= FLAG_ROLL_RATE_LIMITED
    bank1 = bank_rad + dphi

    # Normal: a load-factor command flown at the g-onset limit, or a g-onset command.
    dn_lim = g_onset_max_per_s * dt_s
    target = (load_factor + normal_value * dt_s if normal_mode == NORMAL_G_ONSET
              else normal_value)
    clamped = clip(target, n_min_avail, n_max_avail)
    was_clamped = clamped != target
    dn = clip(clamped - load_factor, -dn_lim, dn_lim)
    if abs(clamped - load_factor) > dn_lim:
        flags |= FLAG_G_ONSET_LIMITED
    n1 = clip(load_factor + dn, n_min_avail, n_max_avail)
    if was_clamped or n1 != load_factor + dn:
        flags |= FLAG_LIFT_LIMITED if lift_limited else FLAG_G_LIMITED

    # Power: a level command with spool dynamics (rate limit), or a power-rate command.
    dp_lim = dt_s / spool_time_s
    want_p = (power_value * dt_s if power_mode == POWER_RATE
              else clip(power_value, 0.0, 1.0) - throttle)
    p1 = clip(throttle + clip(want_p, -dp_lim, dp_lim), 0.0, 1.0)

    # Speed brake: travel at full range per travel time.
    db_lim = dt_s / speedbrake_time_s
    sb1 = speedbrake + clip(clip(speedbrake_cmd, 0.0, 1.0) - speedbrake, -db_lim, db_lim)

    if ((power_mode != POWER_RATE and (power_value < 0 or power_value > 1))
            or speedbrake_cmd < 0 or speedbrake_cmd > 1):
        flags |= FLAG_COMMAND_REJECTED
    return bank1, n1, p1, sb1, flags
