"""US Standard Atmosphere (1976; identical to 1962 below 51 km), SI, scalar or array.

Values come from ``ambiance``. For speed in large batches, ambiance is evaluated once on a
fine altitude grid (5 m) at import and interpolated linearly (direct cell index on the
uniform grid) by compiled kernels; the interpolation error is below 1e-7 relative, far
under the table's own precision.
"""

from __future__ import annotations

import os
from typing import NamedTuple

import numpy as np

from agility_sim.errors import InputRangeError
from agility_sim.jit import CACHE_DIR, flat_broadcast, inline, kernel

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


def _grid() -> np.ndarray:
    """(5, n) temperature, pressure, density, speed of sound and density gradient on _H,
    from ambiance; kept in the kernel cache directory, so that a warm start does not
    import ambiance (and scipy with it)."""
    from importlib.metadata import version

    path = CACHE_DIR / f"atmosphere-ambiance-{version('ambiance')}-{_STEP_M:g}m.npy"
    try:
        grid = np.load(path)
        if grid.shape == (5, _H.size):
            return grid
    except (OSError, ValueError):
        pass
    from ambiance import Atmosphere

    a = Atmosphere(_H)
    rho = np.asarray(a.density, dtype=float)
    grid = np.array([np.asarray(a.temperature, dtype=float), np.asarray(a.pressure, float),
                     rho, np.asarray(a.speed_of_sound, dtype=float), np.gradient(rho, _H)])
    try:
        tmp = path.with_suffix(f".{os.getpid()}.npy")
        np.save(tmp, grid)
        os.replace(tmp, path)
    except OSError:
        pass
    return grid


_T, _P, _RHO, _SOS, _DRHO = _grid()
_LAST_CELL = _H.size - 2
# Per 5-m cell and quantity (temperature, pressure, density, speed of sound, density
# gradient): the value at its lower edge and the step to the upper edge.
_BASE = np.ascontiguousarray(np.stack([f[:-1] for f in (_T, _P, _RHO, _SOS, _DRHO)]))
_STEPS = np.ascontiguousarray(np.stack([np.diff(f) for f in (_T, _P, _RHO, _SOS, _DRHO)]))
TEMPERATURE, PRESSURE, DENSITY, SPEED_OF_SOUND, DENSITY_GRADIENT = range(5)


@inline
def cell(altitude_m):
    """Cell index and fraction on the 5-m grid (clamped to the table; NaN: the last cell
    and a NaN fraction)."""
    h = ALTITUDE_MIN_M if ALTITUDE_MIN_M > altitude_m else altitude_m
    h = ALTITUDE_MAX_M if ALTITUDE_MAX_M < h else h
    u = (h - ALTITUDE_MIN_M) * (1.0 / _STEP_M)
    i = int(u) if u < _LAST_CELL else _LAST_CELL
    return i, u - i


@inline
def value(quantity, i, f):
    """Quantity (0 temperature, 1 pressure, 2 density, 3 speed of sound, 4 density
    gradient) in cell ``i`` at fraction ``f``."""
    return _BASE[quantity, i] + f * _STEPS[quantity, i]


@inline
def density_and_speed_of_sound_at(altitude_m):
    """(density [kg/m^3], speed of sound [m/s]) at one altitude [m]."""
    i, f = cell(altitude_m)
    return value(DENSITY, i, f), value(SPEED_OF_SOUND, i, f)


@kernel
def _table(altitude_m, quantities, out):
    for n in range(altitude_m.size):
        i, f = cell(altitude_m[n])
        for k in range(quantities.size):
            out[k, n] = value(quantities[k], i, f)


def _lookup(altitude_m, quantities) -> list[np.ndarray]:
    h = np.asarray(altitude_m, dtype=float)
    flat = np.ascontiguousarray(h.ravel())
    q = np.asarray(quantities, dtype=np.int64)
    out = np.empty((q.size, flat.size))
    _table(flat, q, out)
    return [row.reshape(h.shape) for row in out]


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
    return AtmosphereState(*_lookup(h, range(5)))


def density_and_speed_of_sound(altitude_m):
    """(density [kg/m^3], speed of sound [m/s]) at ``altitude_m``, clamped like
    :func:`atmosphere`: the two quantities the equations of motion need, for the hot path."""
    rho, a = _lookup(altitude_m, (DENSITY, SPEED_OF_SOUND))
    return rho, a


def static_pressure_pa(altitude_m):
    """Static pressure [Pa] at ``altitude_m``, clamped like :func:`atmosphere`."""
    return _lookup(altitude_m, (PRESSURE,))[0]


_LOG_RAYLEIGH = float(np.log(_RAYLEIGH))
_R_SONIC = 1.2**3.5  #: p0/p at CAS = a0


@kernel
def cas_at(mach, pressure_pa):
    """Calibrated airspeed [m/s] at one Mach and static pressure [Pa]
    (:func:`calibrated_airspeed`)."""
    m, p = mach, pressure_pa
    if m < 1.0:
        qc = p * ((1.0 + 0.2 * (m * m)) ** 3.5 - 1.0)
    else:  # supersonic (or NaN): the Rayleigh pitot relation
        ms = m if (m >= 1.0 or m != m) else 1.0
        qc = p * (_RAYLEIGH * ms**7.0 / (7.0 * (ms * ms) - 1.0) ** 2.5 - 1.0)
    r = qc / SEA_LEVEL_PRESSURE_PA + 1.0
    x = np.sqrt(5.0 * (r ** (2.0 / 7.0) - 1.0))  # CAS / a0 where CAS <= a0
    if r > _R_SONIC:  # CAS > a0: invert the Rayleigh relation (Newton, monotone)
        xs = x if (x >= 1.0 or x != x) else 1.0
        log_r = np.log(r)
        for _ in range(8):
            f = _LOG_RAYLEIGH + 7.0 * np.log(xs) - 2.5 * np.log(7.0 * (xs * xs) - 1.0) - log_r
            xs = xs - f / (7.0 / xs - 35.0 * xs / (7.0 * (xs * xs) - 1.0))
        x = xs
    return SEA_LEVEL_SPEED_OF_SOUND_MPS * x


@kernel
def _cas(mach, pressure_pa, out):
    for n in range(out.size):
        out[n] = cas_at(mach[n], pressure_pa[n])


def calibrated_airspeed(mach, pressure_pa):
    """Calibrated airspeed [m/s] from Mach and static pressure [Pa], sub- and supersonic.

    Impact pressure from the isentropic (M < 1) or Rayleigh pitot (M >= 1) relation, then
    the same relations at sea-level standard conditions solved for the speed: the
    standard definition of CAS (isentropic up to CAS = a0, Rayleigh above it). So CAS
    equals TAS at sea level, sub- and supersonic.
    """
    shape, (m, p) = flat_broadcast(mach, pressure_pa)
    out = np.empty(m.size)
    _cas(m, p, out)
    return out.reshape(shape)


def cas_to_mach(cas_mps, pressure_pa):
    """Mach number for a calibrated airspeed [m/s] at static pressure [Pa] (subsonic CAS)."""
    v = np.asarray(cas_mps, dtype=float)
    qc = SEA_LEVEL_PRESSURE_PA * ((1.0 + 0.2 * (v / SEA_LEVEL_SPEED_OF_SOUND_MPS) ** 2) ** 3.5
                                  - 1.0)
    return np.sqrt(5.0 * ((qc / np.asarray(pressure_pa) + 1.0) ** (2.0 / 7.0) - 1.0))
