"""US Standard Atmosphere (1976; identical to 1962 below 51 km), SI, scalar or array.

Values come from ``ambiance``. For speed in large batches, ambiance is evaluated once on a
fine altitude grid (5 m) at import and interpolated linearly; the interpolation error is
below 1e-7 relative, far under the table's own precision.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from ambiance import Atmosphere as _Ambiance

from agility_sim.errors import InputRangeError

ALTITUDE_MIN_M = -1000.0  #: lowest tabulated altitude [m]
ALTITUDE_MAX_M = 30000.0  #: highest tabulated altitude [m]
_STEP_M = 5.0
GAMMA_AIR = 1.4  #: ratio of specific heats [-]
GAS_CONSTANT_AIR = 287.05287  #: specific gas constant of air [J/(kg K)]
SEA_LEVEL_PRESSURE_PA = 101325.0
SEA_LEVEL_DENSITY_KGPM3 = 1.225
SEA_LEVEL_SPEED_OF_SOUND_MPS = 340.294

_H = np.arange(ALTITUDE_MIN_M, ALTITUDE_MAX_M + _STEP_M / 2, _STEP_M)
_A = _Ambiance(_H)
_T = np.asarray(_A.temperature, dtype=float)
_P = np.asarray(_A.pressure, dtype=float)
_RHO = np.asarray(_A.density, dtype=float)
_SOS = np.asarray(_A.speed_of_sound, dtype=float)
_DRHO = np.gradient(_RHO, _H)


class AtmosphereState(NamedTuple):
    """Atmospheric properties at a geometric altitude (SI)."""

    temperature_k: np.ndarray
    pressure_pa: np.ndarray
    density_kgpm3: np.ndarray
    speed_of_sound_mps: np.ndarray
    density_gradient_kgpm4: np.ndarray  #: d(rho)/dh [kg/m^4]


def atmosphere(altitude_m, *, check: bool = False) -> AtmosphereState:
    """Standard atmosphere at ``altitude_m`` [m] (scalar or array).

    Altitudes outside [-1 km, 30 km] are clamped to the table; with ``check=True`` they
    raise :class:`InputRangeError` instead.
    """
    h = np.asarray(altitude_m, dtype=float)
    if check and (np.any(h < ALTITUDE_MIN_M) or np.any(h > ALTITUDE_MAX_M)):
        raise InputRangeError("altitude_m", float(np.max(h)), f"{ALTITUDE_MIN_M}..{ALTITUDE_MAX_M}")
    return AtmosphereState(
        np.interp(h, _H, _T),
        np.interp(h, _H, _P),
        np.interp(h, _H, _RHO),
        np.interp(h, _H, _SOS),
        np.interp(h, _H, _DRHO),
    )


def calibrated_airspeed(mach, pressure_pa):
    """Calibrated airspeed [m/s] from Mach and static pressure [Pa], sub- and supersonic.

    Impact pressure from the isentropic (M < 1) or Rayleigh pitot (M >= 1) relation, then
    the subsonic sea-level calibration, which is the standard definition of CAS.
    """
    m = np.asarray(mach, dtype=float)
    p = np.asarray(pressure_pa, dtype=float)
    sub = p * ((1.0 + 0.2 * m**2) ** 3.5 - 1.0)
    ms = np.maximum(m, 1.0)
    sup = p * (166.92158 * ms**7 / (7.0 * ms**2 - 1.0) ** 2.5 - 1.0)
    qc = np.where(m < 1.0, sub, sup)
    return SEA_LEVEL_SPEED_OF_SOUND_MPS * np.sqrt(
        5.0 * ((qc / SEA_LEVEL_PRESSURE_PA + 1.0) ** (2.0 / 7.0) - 1.0)
    )


def cas_to_mach(cas_mps, pressure_pa):
    """Mach number for a calibrated airspeed [m/s] at static pressure [Pa] (subsonic CAS)."""
    v = np.asarray(cas_mps, dtype=float)
    qc = SEA_LEVEL_PRESSURE_PA * ((1.0 + 0.2 * (v / SEA_LEVEL_SPEED_OF_SOUND_MPS) ** 2) ** 3.5 - 1.0)
    return np.sqrt(5.0 * ((qc / np.asarray(pressure_pa) + 1.0) ** (2.0 / 7.0) - 1.0))
