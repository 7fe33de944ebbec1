"""Trimmed aerodynamics: linear C_L(alpha), parabolic polar, speed brake, lift limit.

The load factor is the thesis's N_z = L/W (wind axes). The available load factor is
min(n_max, C_Lmax q S / W), and N_z never exceeds it. Thrust acts along the body axis at
alpha, so the total normal force is N = L + T sin(alpha): T sin(alpha) does *not* count in
the available load factor, but it *does* add to the turn (the equations of motion use N).
This reproduces both the thesis's point turn rates (McAtee, TA: g sqrt(N_z^2 - 1)/V at the
lift limit) and its trajectory turns, which need about 0.7 g more normal force than
q S C_Lmax / W (METRICS.md §4.1, §9 item 9).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from agility_sim.aircraft import Aircraft


class AeroState(NamedTuple):
    """Aerodynamic forces at a trimmed condition (SI)."""

    angle_of_attack_rad: np.ndarray
    lift_coefficient: np.ndarray
    drag_coefficient: np.ndarray
    lift_n: np.ndarray
    drag_n: np.ndarray
    table_clamped: np.ndarray


def limits_from_lift(ac: Aircraft, lift_load_factor):
    """Available (max, min) load factor and whether the max is lift-limited, from the
    lift-limited load factor C_Lmax q S / W: min(n_max, it) and max(n_min, -it)."""
    n_max = np.minimum(ac.load_factor_max, lift_load_factor)
    n_min = np.maximum(ac.load_factor_min, -lift_load_factor)
    return n_max, n_min, lift_load_factor < ac.load_factor_max


def load_factor_limits(ac: Aircraft, dynamic_pressure_pa, mach, weight_n, wing_area_m2):
    """Available (max, min) normal load factor and whether each is lift-limited."""
    clmax = ac.aero.fields(mach)[0][1]
    return limits_from_lift(ac, clmax * dynamic_pressure_pa * wing_area_m2 / weight_n)


def trim_coefficients(coefficients, clamped, dynamic_pressure_pa, load_factor, weight_n,
                      speedbrake, wing_area_m2) -> AeroState:
    """:func:`trim` with the AERO_FIELDS coefficients at the Mach already looked up."""
    cla, _, cd0, k, cdsb = coefficients
    qs = dynamic_pressure_pa * wing_area_m2
    cl = load_factor * weight_n / qs
    cd = cd0 + k * cl**2 + cdsb * speedbrake
    return AeroState(cl / cla, cl, cd, qs * cl, qs * cd, clamped)


def trim(ac: Aircraft, dynamic_pressure_pa, mach, load_factor, weight_n, speedbrake,
         wing_area_m2) -> AeroState:
    """Lift L = N_z W, alpha from the linear lift curve, drag from the parabolic polar."""
    coefficients, clamped = ac.aero.fields(mach)
    return trim_coefficients(coefficients, clamped, dynamic_pressure_pa, load_factor, weight_n,
                             speedbrake, wing_area_m2)
