"""Classic energy-maneuverability formulas (pure, SI, scalar or array)."""

from __future__ import annotations

import numpy as np
from agility_sim.units import G0_MPS2


def turn_rate_rad_s(load_factor, true_airspeed_mps):
    """Level-turn rate g sqrt(n^2 - 1) / V [rad/s] (0 for n <= 1)."""
    n = np.asarray(load_factor, dtype=float)
    return G0_MPS2 * np.sqrt(np.maximum(n * n - 1.0, 0.0)) / np.asarray(true_airspeed_mps)


def turn_radius_m(load_factor, true_airspeed_mps):
    """Level-turn radius V^2 / (g sqrt(n^2 - 1)) [m] (inf for n <= 1)."""
    n = np.asarray(load_factor, dtype=float)
    root = np.sqrt(np.maximum(n * n - 1.0, 0.0))
    with np.errstate(divide="ignore"):
        return np.asarray(true_airspeed_mps) ** 2 / (G0_MPS2 * root)


def specific_energy_m(altitude_m, true_airspeed_mps):
    """Energy height h_e = h + V^2 / (2 g) [m]."""
    return np.asarray(altitude_m) + np.asarray(true_airspeed_mps) ** 2 / (2.0 * G0_MPS2)


def specific_excess_power_mps(true_airspeed_mps, thrust_along_path_n, drag_n, weight_n):
    """P_s = V (T cos(alpha) - D) / W [m/s]."""
    return (np.asarray(true_airspeed_mps) * (np.asarray(thrust_along_path_n) - drag_n)
            / np.asarray(weight_n))


def corner_speed_mps(load_factor_max, weight_n, density_kgpm3, wing_area_m2, cl_max):
    """Speed where the lift limit meets n_max: sqrt(2 n_max W / (rho S C_Lmax)) [m/s]."""
    return np.sqrt(2.0 * load_factor_max * weight_n / (density_kgpm3 * wing_area_m2 * cl_max))


def thrust_to_weight(thrust_n, weight_n):
    """T/W [-]."""
    return np.asarray(thrust_n) / np.asarray(weight_n)


def wing_loading_pa(weight_n, wing_area_m2):
    """W/S [Pa]."""
    return np.asarray(weight_n) / np.asarray(wing_area_m2)
