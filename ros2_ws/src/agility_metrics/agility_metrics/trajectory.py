"""Trajectory outputs of a flown maneuver, as the thesis tabulates them (Tables 23-28).

Pure functions of a time history: a mapping of SI channel names (the AircraftState
fields: ``time_s``, ``north_m``, ``east_m``, ``altitude_m``, ``true_airspeed_mps``,
``mach``, ``flight_path_angle_rad``, ``heading_rad``, ``specific_energy_m``, ...) to arrays.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

#: display names of the outputs (what a person reads; the key keeps its SI unit suffix)
OUTPUT_LABELS: dict[str, str] = {
    "time_s": "time", "mach": "Mach", "altitude_m": "altitude",
    "true_airspeed_mps": "true airspeed", "flight_path_angle_rad": "flight-path angle",
    "heading_change_rad": "heading change", "turn_rate_rad_s": "mean turn rate",
    "downrange_m": "downrange distance", "radial_distance_m": "radial distance",
    "energy_ratio": "energy ratio h_e/h_e0", "altitude_change_max_m": "largest altitude change",
    "time_mid_s": "time to the loop's top", "altitude_mid_m": "altitude at the loop's top",
    "mach_mid": "Mach at the loop's top", "downrange_mid_m": "downrange at the loop's top",
    "energy_ratio_mid": "energy ratio at the loop's top",
}


def trajectory_outputs(h: Mapping[str, np.ndarray]) -> dict[str, float]:
    """End-point outputs relative to the start: distances, Mach, gamma, time, energy ratio.

    ``downrange_m`` is the distance along the initial heading, ``radial_distance_m`` the
    straight-line horizontal distance from the start point, ``energy_ratio`` h_e,end/h_e,0,
    ``turn_rate_rad_s`` the mean turn rate (heading change over time). A record whose
    flight-path angle reaches 180 deg (a loop) also gets its values at the top of the loop,
    the thesis's "mid" point of trajectory 1 (:func:`loop_top_outputs`).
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
        **loop_top_outputs(h),
    }


def loop_top_outputs(h: Mapping[str, np.ndarray]) -> dict[str, float]:
    """At the first gamma = 180 deg (interpolated between samples): ``time_mid_s`` from the
    start, ``altitude_mid_m``, ``mach_mid``, ``downrange_mid_m`` and ``energy_ratio_mid``
    (h_e,mid/h_e,0); empty if gamma never reaches 180 deg."""
    gam = np.asarray(h["flight_path_angle_rad"], dtype=float)
    k = int(np.argmax(gam >= np.pi))
    if gam[k] < np.pi:
        return {}
    f = 0.0 if k == 0 else (np.pi - gam[k - 1]) / (gam[k] - gam[k - 1])
    j = max(k - 1, 0)

    def at(name: str) -> float:
        x = np.asarray(h[name], dtype=float)
        return float(x[j] + f * (x[k] - x[j]))

    t = np.asarray(h["time_s"], dtype=float)
    psi0 = float(h["heading_rad"][0])
    down = ((at("north_m") - float(h["north_m"][0])) * np.cos(psi0)
            + (at("east_m") - float(h["east_m"][0])) * np.sin(psi0))
    return {"time_mid_s": at("time_s") - float(t[0]), "altitude_mid_m": at("altitude_m"),
            "mach_mid": at("mach"), "downrange_mid_m": float(down),
            "energy_ratio_mid": at("specific_energy_m") / float(h["specific_energy_m"][0])}
