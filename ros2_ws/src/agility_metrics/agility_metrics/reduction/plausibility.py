"""Plausibility limits of the time-history channels: what no aircraft in flight can show.

One place for every limit, in SI (the channel's unit, :mod:`channels`). A sample outside
its channel's limits is physically impossible (a corrupt cell, a wrong unit, a sign
error); the reduction excludes it and says how many it excluded, so nothing impossible is
ever part of a valid metric. The limits are wide on purpose: they catch the impossible,
not the unusual (a zoom climb, a 9-g pull, a 600-s turn's unwrapped heading all pass).
"""

from __future__ import annotations

import math

import numpy as np
from agility_sim.channels import si_units

_PI = math.pi

#: channel -> (lowest, highest) plausible value [the channel's SI unit], and why
LIMITS: dict[str, tuple[float, float, str]] = {
    "north_m": (-2.0e7, 2.0e7, "half the Earth's circumference"),
    "east_m": (-2.0e7, 2.0e7, "half the Earth's circumference"),
    "altitude_m": (-1000.0, 40000.0, "below the Dead Sea to above any zoom climb"),
    "true_airspeed_mps": (0.0, 3000.0, "a speed is not negative; above Mach 8"),
    "calibrated_airspeed_mps": (0.0, 3000.0, "a speed is not negative; above Mach 8"),
    "mach": (0.0, 10.0, "a Mach number is not negative; the aircraft files' upper bound"),
    "dynamic_pressure_pa": (0.0, 1.0e7, "q = rho V^2 / 2 is not negative"),
    "flight_path_angle_rad": (-4 * _PI, 4 * _PI, "two loops, unwrapped"),
    "heading_rad": (-1.0e4, 1.0e4, "over 1,500 turns, unwrapped"),
    "bank_angle_rad": (-4 * _PI, 4 * _PI, "two rolls, unwrapped"),
    "roll_rate_rad_s": (-20.0, 20.0, "over 1,100 deg/s"),
    "angle_of_attack_rad": (-_PI, _PI, "half a turn"),
    "pitch_angle_rad": (-4 * _PI, 4 * _PI, "two loops, unwrapped"),
    "load_factor": (-30.0, 30.0, "beyond any airframe"),
    "normal_load_factor": (-30.0, 30.0, "beyond any airframe"),
    "load_factor_rate_per_s": (-1000.0, 1000.0, "1,000 g/s"),
    "load_factor_available": (-30.0, 30.0, "beyond any airframe"),
    "lift_n": (-1.0e8, 1.0e8, "ten thousand tonnes"),
    "drag_n": (0.0, 1.0e8, "drag is not negative"),
    "thrust_n": (-1.0e7, 1.0e8, "ram drag at idle to ten thousand tonnes"),
    "weight_n": (1.0, 1.0e8, "a weight is positive"),
    "weight_rate_n_s": (-1.0e5, 1.0e5, "ten tonnes of fuel a second"),
    "specific_energy_m": (-1000.0, 1.0e6, "h + V^2 / 2g"),
    "specific_excess_power_mps": (-1.0e4, 1.0e4, "10 km/s of climb"),
    "throttle": (-0.05, 1.05, "0 idle to 1 max A/B, a little calibration slack"),
    "speedbrake": (-0.05, 1.05, "0 stowed to 1 full, a little calibration slack"),
    "flags": (0.0, 2.0**32 - 1.0, "a 32-bit flag word"),
}


def _fmt(x: float) -> str:
    if abs(x) < 1e6 and x == round(x):
        return f"{x:.0f}"
    return f"{x:.4g}"


def limits_text(name: str) -> str:
    """The plausible range of a channel as text with its unit, e.g. ``-1000..4e+04 m``."""
    lo, hi, _ = LIMITS[name]
    return f"{_fmt(lo)}..{_fmt(hi)} {si_units(name)}"


def plausible(name: str, values) -> np.ndarray:
    """Boolean mask: which samples of channel ``name`` are physically possible (finite and
    inside the limits; a channel without limits needs only be finite)."""
    v = np.asarray(values, dtype=float)
    ok = np.isfinite(v)
    if name in LIMITS:
        lo, hi, _ = LIMITS[name]
        ok &= (v >= lo) & (v <= hi)
    return ok


def implausible(name: str, value: float) -> str | None:
    """Why one value of channel ``name`` is impossible, or None if it is plausible."""
    if bool(plausible(name, [value])[0]):
        return None
    if name in LIMITS:
        return (f"{float(value)!r} is physically impossible for {name}; "
                f"allowed: {limits_text(name)}")
    return f"{float(value)!r} is not a finite number"


__all__ = ["LIMITS", "implausible", "limits_text", "plausible"]
