"""McAtee dynamic-speed-turn quantities (docs/metrics.md §6), pure and any shape.

Turn rate at the maximum available load factor, the max-g bleed rate and the 1-g
acceleration, as rates of calibrated airspeed (positive = gaining speed):
dV_CAS/dt = (dV_CAS/dV)_h dV/dt, with dV/dt = g P_s / V in level flight.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from agility_sim.units import G0_MPS2

from agility_metrics.metrics import derivatives, em
from agility_metrics.metrics import events as ev

#: McAtee's turn rate is the level-turn rate at the maximum available load factor
turn_rate_rad_s = em.turn_rate_rad_s


def acceleration_from_ps(specific_excess_power_mps, true_airspeed_mps):
    """Level-flight dV/dt = g P_s / V [m/s^2]."""
    return G0_MPS2 * np.asarray(specific_excess_power_mps) / np.asarray(true_airspeed_mps)


def cas_rate(tas_rate_mps2, cas_per_tas):
    """dV_CAS/dt [m/s^2 of CAS] from dV/dt (TAS) and (dV_CAS/dV)_h."""
    return np.asarray(tas_rate_mps2) * np.asarray(cas_per_tas)


def cas_rate_from_history(h: Mapping[str, np.ndarray], t0: float, t1: float) -> float:
    """Mean dV_CAS/dt over [t0, t1] from the calibrated-airspeed channel [m/s^2]."""
    t = np.asarray(h["time_s"], dtype=float)
    v = np.asarray(h["calibrated_airspeed_mps"], dtype=float)
    if t1 <= t0:
        return float(derivatives.central(t, v)[int(np.searchsorted(t, t0))])
    return (ev.interp_at(t, v, t1) - ev.interp_at(t, v, t0)) / (t1 - t0)
