"""The state channels, in one place: names, SI units and what kind of signal each is.

A time history is a mapping of these names (plus ``time_s``) to numpy arrays. They are the
fields of :class:`agility_sim.sim.Outputs` and of ``agility_msgs/msg/AircraftState``, in
this order (a test checks that the three agree). ``kind`` drives the reduction's smoother
noise floor and how a channel is resampled:

- ``position``, ``length``, ``speed``, ``angle``, ``rate``, ``load``, ``force``, ``ratio``:
  continuous signals, linearly interpolated, smoothed when noisy;
- ``command``: pilot or engine settings (throttle, speed brake), interpolated, never
  smoothed;
- ``bits``: flag words, taken from the previous sample, never interpolated.
"""

from __future__ import annotations

from typing import NamedTuple


class Channel(NamedTuple):
    """A channel of the time-history convention."""

    name: str
    units: str  #: SI unit
    kind: str
    description: str


_ROWS = [
    ("north_m", "m", "position", "position north of the start point"),
    ("east_m", "m", "position", "position east of the start point"),
    ("altitude_m", "m", "length", "geometric altitude"),
    ("true_airspeed_mps", "m/s", "speed", "true airspeed V"),
    ("calibrated_airspeed_mps", "m/s", "speed", "calibrated airspeed"),
    ("mach", "-", "ratio", "Mach number"),
    ("dynamic_pressure_pa", "Pa", "force", "dynamic pressure q"),
    ("flight_path_angle_rad", "rad", "angle", "flight-path angle gamma"),
    ("heading_rad", "rad", "angle", "heading (track) psi, unwrapped"),
    ("bank_angle_rad", "rad", "angle", "bank angle mu about the velocity vector"),
    ("roll_rate_rad_s", "rad/s", "rate", "bank-angle rate"),
    ("angle_of_attack_rad", "rad", "angle", "angle of attack alpha"),
    ("pitch_angle_rad", "rad", "angle", "pitch attitude theta"),
    ("load_factor", "-", "load", "load factor N_z = L/W"),
    ("normal_load_factor", "-", "load", "normal load factor (L + T sin alpha)/W"),
    ("load_factor_rate_per_s", "1/s", "rate", "rate of N_z"),
    ("load_factor_available", "-", "load", "largest N_z under the lift and n_max limits"),
    ("lift_n", "N", "force", "lift L"),
    ("drag_n", "N", "force", "drag D"),
    ("thrust_n", "N", "force", "installed thrust T"),
    ("weight_n", "N", "force", "weight W"),
    ("weight_rate_n_s", "N/s", "force", "dW/dt"),
    ("specific_energy_m", "m", "length", "specific energy h_e"),
    ("specific_excess_power_mps", "m/s", "speed", "specific excess power P_s"),
    ("throttle", "-", "command", "power level 0 idle, 0.5 MIL, 1 max A/B"),
    ("speedbrake", "-", "command", "speed-brake position 0..1"),
    ("flags", "-", "bits", "limit and flag bits"),
]

CHANNELS: dict[str, Channel] = {r[0]: Channel(*r) for r in _ROWS}
TIME = "time_s"
def si_units(name: str) -> str:
    """SI unit of a channel (``s`` for time)."""
    return "s" if name == TIME else CHANNELS[name].units
