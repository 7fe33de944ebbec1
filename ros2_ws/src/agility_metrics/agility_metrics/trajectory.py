"""Trajectory outputs of a flown maneuver, as the thesis tabulates them (Tables 23-28).

Pure functions of a time history: a mapping of SI channel names (the AircraftState
fields: ``time_s``, ``north_m``, ``east_m``, ``altitude_m``, ``true_airspeed_mps``,
``mach``, ``flight_path_angle_rad``, ``heading_rad``, ``specific_energy_m``, ...) to arrays.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np


def trajectory_outputs(h: Mapping[str, np.ndarray]) -> dict[str, float]:
    """End-point outputs relative to the start: distances, Mach, gamma, time, energy ratio.

    ``downrange_m`` is the distance along the initial heading, ``radial_distance_m`` the
    straight-line horizontal distance from the start point, ``energy_ratio`` h_e,end/h_e,0,
    ``turn_rate_rad_s`` the mean turn rate (heading change over time).
    """
    t = np.asarray(h["time_s"])
    n = np.asarray(h["north_m"]) - h["north_m"][0]
    e = np.asarray(h["east_m"]) - h["east_m"][0]
    psi0 = float(h["heading_rad"][0])
    he = np.asarray(h["specific_energy_m"])
    duration = float(t[-1] - t[0])
    turn = float(h["heading_rad"][-1] - psi0)
    return {
        "time_s": duration,
        "mach": float(h["mach"][-1]),
        "altitude_m": float(h["altitude_m"][-1]),
        "true_airspeed_mps": float(h["true_airspeed_mps"][-1]),
        "flight_path_angle_rad": float(h["flight_path_angle_rad"][-1]),
        "heading_change_rad": turn,
        "turn_rate_rad_s": turn / duration if duration > 0 else 0.0,
        "downrange_m": float(n[-1] * np.cos(psi0) + e[-1] * np.sin(psi0)),
        "radial_distance_m": float(np.hypot(n[-1], e[-1])),
        "energy_ratio": float(he[-1] / he[0]),
        "altitude_change_max_m": float(np.max(np.abs(np.asarray(h["altitude_m"])
                                                     - h["altitude_m"][0]))),
    }
