"""Dorn energy agility EA and large-amplitude task agility A_LAT (docs/metrics.md §5).

EA = integral from t0 to t_k/r of (h_e(t0) - h_e(t)) dt [m s]: the energy-height deficit,
integrated until the task is complete and h_e is back to its initial value (within a
tolerance). If h_e at task completion is already at or above h_e(t0), the integral stops
at task completion. A_LAT = (1/DT)/EA [1/(m^2 s^2)].

Pathological cases (the thesis's Discussion): energy gained gives EA < 0 and a negative
A_LAT; energy held gives EA = 0 and an infinite A_LAT. Both are flagged, never hidden.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from agility_sim.units import FT_M

NAN = math.nan


class EnergyAgility(NamedTuple):
    """EA and the window it was integrated over."""

    value_m_s: float
    end_time_s: float  #: t_k/r
    recovered: bool  #: h_e came back to h_e(t0) (or was never below it at task completion)


def energy_agility(t, specific_energy_m, task_end_s: float, start: int = 0,
                   tolerance_m: float = 10.0 * FT_M,
                   cycle_end_s: float = NAN) -> EnergyAgility:
    """EA from ``start`` to t_k/r, with the task complete at ``task_end_s``.

    t_k/r is ``task_end_s`` if h_e is then within ``tolerance_m`` of h_e(t0) or above;
    otherwise the first later time it is back within the tolerance, but no later than
    ``cycle_end_s`` (the end of the combat cycle: entry speed regained), if given. Without
    either, the integral runs to the end of the record and ``recovered`` is False.
    """
    t = np.asarray(t, dtype=float)
    he = np.asarray(specific_energy_m, dtype=float)
    he0 = float(he[start])
    if not math.isfinite(task_end_s):
        return EnergyAgility(NAN, NAN, False)
    level = he0 - tolerance_m
    he_task = float(np.interp(task_end_s, t, he))
    if he_task >= level:
        t_end, recovered = task_end_s, True
    else:
        k_task = int(np.searchsorted(t, task_end_s, side="right"))
        back = np.flatnonzero(he[k_task:] >= level)
        t_end, recovered = float(t[-1]), False
        if back.size:
            k = k_task + int(back[0])
            t_lo, he_lo = (task_end_s, he_task) if k == k_task else (t[k - 1], he[k - 1])
            f = (level - he_lo) / (he[k] - he_lo)
            t_end, recovered = float(t_lo + f * (t[k] - t_lo)), True
        if math.isfinite(cycle_end_s) and cycle_end_s <= t_end:
            t_end, recovered = float(cycle_end_s), True
    return EnergyAgility(integrate_deficit(t, he, he0, float(t[start]), t_end), t_end, recovered)


def integrate_deficit(t, he, he0: float, t0: float, t1: float) -> float:
    """Integral of (he0 - he) dt over [t0, t1], trapezoidal with interpolated ends."""
    inside = (t > t0) & (t < t1)
    tt = np.concatenate(([t0], t[inside], [t1]))
    yy = he0 - np.concatenate(([np.interp(t0, t, he)], he[inside], [np.interp(t1, t, he)]))
    return float(np.trapezoid(yy, tt))


class LargeAmplitude(NamedTuple):
    """A_LAT and its flag."""

    value: float  #: (1/DT)/EA [1/(m^2 s^2)]; nan when EA = 0 (infinite)
    reason: str  #: '' or the pathological case


def a_lat(dt_m_s: float, ea_m_s: float, zero_tolerance_m_s: float = 1e-9) -> LargeAmplitude:
    """A_LAT = (1/DT)/EA, exactly, with the energy-gained / energy-held cases flagged."""
    if not (math.isfinite(dt_m_s) and math.isfinite(ea_m_s)) or dt_m_s <= 0:
        return LargeAmplitude(NAN, "DT or EA not available")
    if abs(ea_m_s) <= zero_tolerance_m_s:
        return LargeAmplitude(NAN, "energy held (EA = 0): A_LAT infinite (pathological)")
    value = (1.0 / dt_m_s) / ea_m_s
    if ea_m_s < 0:
        return LargeAmplitude(value, "energy gained (EA < 0): A_LAT negative (pathological)")
    return LargeAmplitude(value, "")
