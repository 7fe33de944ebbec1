"""McAtee dynamic-speed-turn quantities (METRICS.md §6), pure and any shape.

Turn rate at the maximum available load factor, the max-g bleed rate and the 1-g
acceleration, as rates of calibrated airspeed (positive = gaining speed):
dV_CAS/dt = (dV_CAS/dV)_h dV/dt, with dV/dt = g P_s / V in level flight.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from agility_metrics.metrics import derivatives
from agility_metrics.metrics import events as ev

G0_MPS2 = 9.80665
KT_MPS = 1852.0 / 3600.0


def turn_rate_rad_s(load_factor, true_airspeed_mps):
    """Level-turn rate g sqrt(n^2 - 1)/V [rad/s]."""
    n = np.asarray(load_factor, dtype=float)
    return G0_MPS2 * np.sqrt(np.maximum(n * n - 1.0, 0.0)) / np.asarray(true_airspeed_mps)


def acceleration_from_ps(specific_excess_power_mps, true_airspeed_mps):
    """Level-flight dV/dt = g P_s / V [m/s^2]."""
    return G0_MPS2 * np.asarray(specific_excess_power_mps) / np.asarray(true_airspeed_mps)


def cas_rate(tas_rate_mps2, cas_per_tas):
    """dV_CAS/dt [m/s^2 of CAS] from dV/dt (TAS) and (dV_CAS/dV)_h."""
    return np.asarray(tas_rate_mps2) * np.asarray(cas_per_tas)


def kcas_per_s(cas_rate_mps2):
    """Knots CAS per second from m/s^2 of CAS (the thesis's units, at the print edge)."""
    return np.asarray(cas_rate_mps2) / KT_MPS


def cas_rate_from_history(h: Mapping[str, np.ndarray], t0: float, t1: float) -> float:
    """Mean dV_CAS/dt over [t0, t1] from the calibrated-airspeed channel [m/s^2]."""
    t = np.asarray(h["time_s"], dtype=float)
    v = np.asarray(h["calibrated_airspeed_mps"], dtype=float)
    if t1 <= t0:
        return float(derivatives.central(t, v)[int(np.searchsorted(t, t0))])
    return (ev.interp_at(t, v, t1) - ev.interp_at(t, v, t0)) / (t1 - t0)
