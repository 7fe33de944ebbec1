"""Installed propulsion: thrust and fuel flow against altitude, Mach and power level."""

from __future__ import annotations

import numpy as np

from agility_sim.aircraft import Aircraft


def thrust(ac: Aircraft, altitude_m, mach, throttle, thrust_scale=1.0):
    """Installed thrust [N], weight flow of fuel [N/s] and a table-clamped mask.

    ``throttle`` is the power level: 0 idle, 0.5 MIL, 1 max A/B; thrust is linear in it
    between idle and MIL and between MIL and max A/B.
    """
    (idle, mil, mx), clamped = ac.thrust_n.fields(altitude_m, mach)
    x = 2.0 * np.minimum(np.maximum(throttle, 0.0), 1.0)
    afterburner = np.maximum(x - 1.0, 0.0)  # 0 up to MIL, then 0..1 to max A/B
    t = idle + (mil - idle) * np.minimum(x, 1.0) + (mx - mil) * afterburner
    tsfc = ac.tsfc_mil_per_s + (ac.tsfc_max_per_s - ac.tsfc_mil_per_s) * afterburner
    if not (isinstance(thrust_scale, float) and thrust_scale == 1.0):
        t = t * thrust_scale
    return t, tsfc * t, clamped
