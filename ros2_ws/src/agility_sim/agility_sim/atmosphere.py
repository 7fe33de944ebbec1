"""US Standard Atmosphere (1976; identical to 1962 below 51 km), SI, scalar or array.

Values come from ``ambiance``. For speed in large batches, ambiance is evaluated once on a
fine altitude grid (5 m) at import and interpolated linearly (direct cell index on the
uniform grid); the interpolation error is below 1e-7 relative, far under the table's own
precision.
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
#: Rayleigh pitot constant: p0/p = _RAYLEIGH M^7 / (7 M^2 - 1)^2.5 for M >= 1 (gamma 1.4)
_RAYLEIGH = 166.92158

_H = np.arange(ALTITUDE_MIN_M, ALTITUDE_MAX_M + _STEP_M / 2, _STEP_M)
_A = _Ambiance(_H)
_T = np.asarray(_A.temperature, dtype=float)
_P = np.asarray(_A.pressure, dtype=float)
_RHO = np.asarray(_A.density, dtype=float)
_SOS = np.asarray(_A.speed_of_sound, dtype=float)
_DRHO = np.gradient(_RHO, _H)
_LAST_CELL = _H.size - 2
# Per 5-m cell: the value at its lower edge and the step to the upper edge (hot path).
_CELLS = {name: (np.ascontiguousarray(f[:-1]), np.diff(f))
          for name, f in (("t", _T), ("p", _P), ("rho", _RHO), ("a", _SOS), ("drho", _DRHO))}


def _cells(altitude_m):
    """Cell index and fraction on the 5-m grid (clamped to the table)."""
    if np.ndim(altitude_m) == 0:  # one aircraft: plain floats, the same arithmetic, faster
        h = float(altitude_m)
        u = (min(max(h, ALTITUDE_MIN_M), ALTITUDE_MAX_M) - ALTITUDE_MIN_M) * (1.0 / _STEP_M)
        i = int(u) if u < _LAST_CELL else _LAST_CELL  # NaN: the last cell, a NaN fraction
        return i, u - i
    u = (np.clip(altitude_m, ALTITUDE_MIN_M, ALTITUDE_MAX_M) - ALTITUDE_MIN_M) * (1.0 / _STEP_M)
    i = np.fmin(u, _LAST_CELL).astype(np.intp)  # u >= 0; NaN gives the last cell, NaN fraction
    return i, u - i


_CELLS_SCALAR = {name: (list(base), list(step)) for name, (base, step) in _CELLS.items()}


def _value(name: str, i, f):
    if isinstance(i, int):
        base, step = _CELLS_SCALAR[name]
        return base[i] + f * step[i]
    base, step = _CELLS[name]
    return base.take(i) + f * step.take(i)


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
        bad = h[(h < ALTITUDE_MIN_M) | (h > ALTITUDE_MAX_M)].flat[0]
        raise InputRangeError("altitude_m", float(bad), f"{ALTITUDE_MIN_M}..{ALTITUDE_MAX_M}")
    i, f = _cells(h)
    return AtmosphereState(*(_value(name, i, f) for name in ("t", "p", "rho", "a", "drho")))


def density_and_speed_of_sound(altitude_m):
    """(density [kg/m^3], speed of sound [m/s]) at ``altitude_m``, clamped like
    :func:`atmosphere`: the two quantities the equations of motion need, for the hot path."""
    i, f = _cells(np.asarray(altitude_m, dtype=float))
    return _value("rho", i, f), _value("a", i, f)


def static_pressure_pa(altitude_m):
    """Static pressure [Pa] at ``altitude_m``, clamped like :func:`atmosphere`."""
    i, f = _cells(np.asarray(altitude_m, dtype=float))
    return _value("p", i, f)


def calibrated_airspeed(mach, pressure_pa):
    """Calibrated airspeed [m/s] from Mach and static pressure [Pa], sub- and supersonic.

    Impact pressure from the isentropic (M < 1) or Rayleigh pitot (M >= 1) relation, then
    the same relations at sea-level standard conditions solved for the speed: the
    standard definition of CAS (isentropic up to CAS = a0, Rayleigh above it). So CAS
    equals TAS at sea level, sub- and supersonic.
    """
    m = np.asarray(mach, dtype=float)
    p = np.asarray(pressure_pa, dtype=float)
    qc = p * ((1.0 + 0.2 * m**2) ** 3.5 - 1.0)
    if not np.all(m < 1.0):  # some supersonic (or NaN): the Rayleigh pitot relation there
        ms = np.maximum(m, 1.0)
        sup = p * (_RAYLEIGH * ms**7 / (7.0 * ms**2 - 1.0) ** 2.5 - 1.0)
        qc = np.where(m < 1.0, qc, sup)
    r = qc / SEA_LEVEL_PRESSURE_PA + 1.0
    x = np.sqrt(5.0 * (r ** (2.0 / 7.0) - 1.0))  # CAS / a0 where CAS <= a0
    beyond = r > 1.2**3.5  # CAS > a0: invert the Rayleigh relation (Newton, monotone)
    if np.any(beyond):
        xs = np.maximum(x, 1.0)
        log_r = np.log(np.where(beyond, r, 1.2**3.5))
        for _ in range(8):
            f = np.log(_RAYLEIGH) + 7.0 * np.log(xs) - 2.5 * np.log(7.0 * xs**2 - 1.0) - log_r
            xs = xs - f / (7.0 / xs - 35.0 * xs / (7.0 * xs**2 - 1.0))
        x = np.where(beyond, xs, x)
    return SEA_LEVEL_SPEED_OF_SOUND_MPS * x


def cas_to_mach(cas_mps, pressure_pa):
    """Mach number for a calibrated airspeed [m/s] at static pressure [Pa] (subsonic CAS)."""
    v = np.asarray(cas_mps, dtype=float)
    qc = SEA_LEVEL_PRESSURE_PA * ((1.0 + 0.2 * (v / SEA_LEVEL_SPEED_OF_SOUND_MPS) ** 2) ** 3.5
                                  - 1.0)
    return np.sqrt(5.0 * ((qc / np.asarray(pressure_pa) + 1.0) ** (2.0 / 7.0) - 1.0))
