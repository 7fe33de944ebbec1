"""Installed propulsion: thrust and fuel flow against altitude, Mach and power level."""

from __future__ import annotations

import numpy as np

from agility_sim.aerodynamics import fmax, fmin
from agility_sim.aircraft import Aircraft
from agility_sim.jit import flat_broadcast, inline, kernel
from agility_sim.tables import locate2, value2


@inline
def thrust_at(b, o, tsfc_mil_per_s, tsfc_max_per_s, altitude_m, mach, throttle,
              thrust_scale):
    """(thrust [N], fuel weight flow [N/s], clamped) at one point (:func:`thrust`); the
    thrust table packed at ``b[o:]`` (agility_sim.tables)."""
    cell, tx, ty, clamped = locate2(b, o, altitude_m, mach)
    idle = value2(b, o, 0, cell, tx, ty)
    mil = value2(b, o, 1, cell, tx, ty)
    mx = value2(b, o, 2, cell, tx, ty)
    x = 2.0 * fmin(fmax(throttle, 0.0), 1.0)
    afterburner = fmax(x - 1.0, 0.0)  # 0 up to MIL, then 0..1 to max A/B
    t = idle + (mil - idle) * fmin(x, 1.0) + (mx - mil) * afterburner
    tsfc = tsfc_mil_per_s + (tsfc_max_per_s - tsfc_mil_per_s) * afterburner
    t = t * thrust_scale
    return t, tsfc * t, clamped


@kernel
def _thrust(table, tsfc_mil, tsfc_max, h, mach, throttle, scale, out, clamped):
    for i in range(h.size):
        out[0, i], out[1, i], clamped[i] = thrust_at(table, 0, tsfc_mil, tsfc_max, h[i], mach[i],
                                                     throttle[i], scale[i])


def thrust(ac: Aircraft, altitude_m, mach, throttle, thrust_scale=1.0):
    """Installed thrust [N], weight flow of fuel [N/s] and a table-clamped mask.

    ``throttle`` is the power level: 0 idle, 0.5 MIL, 1 max A/B; thrust is linear in it
    between idle and MIL and between MIL and max A/B.
    """
    shape, (h, m, p, k) = flat_broadcast(altitude_m, mach, throttle, thrust_scale)
    out = np.empty((2, h.size))
    clamped = np.empty(h.size, dtype=bool)
    _thrust(ac.thrust_n.blob, ac.tsfc_mil_per_s, ac.tsfc_max_per_s, h, m, p, k, out, clamped)
    return out[0].reshape(shape), out[1].reshape(shape), clamped.reshape(shape)
