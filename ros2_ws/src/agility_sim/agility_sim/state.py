"""Named state, commands and design parameters of the point-mass simulation.

Every field is a float (or int) numpy array of one common shape: ``()`` for a single
aircraft (a 0-d array or a numpy scalar), ``(N,)`` for a batch of N. Units are in the
names (SI).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

# Flag bits; identical to the constants of agility_msgs/AircraftState.
FLAG_LIFT_LIMITED = 1
FLAG_G_LIMITED = 2
FLAG_ROLL_RATE_LIMITED = 4
FLAG_G_ONSET_LIMITED = 8
FLAG_COMMAND_REJECTED = 16
FLAG_TABLE_CLAMPED = 32
FLAG_MACH_LIMIT = 64
FLAG_GROUND = 128
FLAG_ENDED = 256
FLAG_LOW_SPEED = 512

# Command modes; identical to the constants of agility_msgs/PilotCommand.
ROLL_BANK_ANGLE = 0
ROLL_RATE = 1
NORMAL_LOAD_FACTOR = 0
NORMAL_G_ONSET = 1
POWER_LEVEL = 0
POWER_RATE = 1


class SimState(NamedTuple):
    """Integrated point-mass state plus the pilot-input (actuator) states.

    States are values: make a new one (``_replace``) rather than writing into its arrays.
    Simulation remembers its last air-data lookup by the identity of a state's altitude,
    airspeed and power-level arrays (and hands the looked-up arrays out in Outputs), so an
    array written in place would be served stale results.
    """

    time_s: np.ndarray
    step: np.ndarray  #: integer step index
    true_airspeed_mps: np.ndarray
    flight_path_angle_rad: np.ndarray
    heading_rad: np.ndarray
    north_m: np.ndarray
    east_m: np.ndarray
    altitude_m: np.ndarray
    weight_n: np.ndarray
    bank_angle_rad: np.ndarray
    load_factor: np.ndarray  #: N_z = L/W (thrust's normal component not included)
    throttle: np.ndarray  #: power level 0 idle, 0.5 MIL, 1 max A/B
    speedbrake: np.ndarray  #: 0 stowed .. 1 full
    roll_rate_rad_s: np.ndarray  #: bank rate over the last step
    load_factor_rate_per_s: np.ndarray  #: load-factor rate over the last step
    flags: np.ndarray  #: FLAG_* bits (uint32)


class Commands(NamedTuple):
    """Pilot inputs (see agility_msgs/PilotCommand for the modes)."""

    roll_mode: np.ndarray
    roll_value: np.ndarray  #: bank [rad] or roll rate [rad/s]
    normal_mode: np.ndarray
    normal_value: np.ndarray  #: load factor [-] or g-onset [1/s]
    power_mode: np.ndarray
    power_value: np.ndarray  #: power level [-] or power rate [1/s]
    speedbrake: np.ndarray  #: speed-brake command 0..1 [-]


class Design(NamedTuple):
    """Per-aircraft scale factors on the aircraft file, for parametric batches (default 1).

    ``cl_max_scale`` multiplies the C_Lmax looked up at each Mach, ``n_max_scale`` the
    structural n_max (the negative limit n_min is not scaled)."""

    thrust_scale: np.ndarray | float = 1.0
    wing_area_scale: np.ndarray | float = 1.0
    roll_rate_scale: np.ndarray | float = 1.0
    g_onset_scale: np.ndarray | float = 1.0
    spool_time_scale: np.ndarray | float = 1.0
    cl_max_scale: np.ndarray | float = 1.0
    n_max_scale: np.ndarray | float = 1.0


def make_commands(
    shape: tuple[int, ...] = (),
    *,
    roll_mode: int = ROLL_BANK_ANGLE,
    roll_value: float = 0.0,
    normal_mode: int = NORMAL_LOAD_FACTOR,
    normal_value: float = 1.0,
    power_mode: int = POWER_LEVEL,
    power_value: float = 1.0,
    speedbrake: float = 0.0,
) -> Commands:
    """Commands of one value broadcast to ``shape``."""

    def f(v: float) -> np.ndarray:
        return np.full(shape, v, dtype=float)

    def i(v: int) -> np.ndarray:
        return np.full(shape, v, dtype=np.int64)

    return Commands(
        i(roll_mode), f(roll_value), i(normal_mode), f(normal_value),
        i(power_mode), f(power_value), f(speedbrake),
    )


def index_state(state: SimState, idx) -> SimState:
    """The state of the aircraft selected by ``idx`` in a batch."""
    return SimState(*(np.asarray(v)[idx] for v in state))
