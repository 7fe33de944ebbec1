"""Herbst instantaneous agility: the thesis's eqs. 11-13 (docs/metrics.md §2), SI, any shape.

The three are the time derivatives of the wind-axis point-mass equations

    V'     = g (T cos a - D)/W - g sin(gamma)
    gamma' = g (N cos(phi) - W cos(gamma)) / (W V)
    psi'   = g N sin(phi) / (W V cos(gamma)),     N = L + T sin(a) = n_N W

written with the first derivatives of the forces (T', a', D', N', W') and of the bank
(phi'); the first-order rates V', gamma', psi' enter as well. ``herbst_*`` take these
directly (model use); :func:`herbst_series` and :func:`herbst_at` evaluate them along a
time history, where the force rates come from differentiating the force channels once.

Sign conventions: axial [m/s^3], turn and pitch [rad/s^2]. Turn agility is singular at
gamma = +-90 deg (returned as nan where |cos(gamma)| < 1e-6).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import NamedTuple

import numpy as np
from agility_sim.units import G0_MPS2

from agility_metrics.metrics import derivatives

_COS_MIN = 1e-6


def axial_force_rate(thrust_rate_n_s, thrust_n, alpha_rad, alpha_rate_rad_s, drag_rate_n_s):
    """d(T cos a - D)/dt = T' cos a - T a' sin a - D' [N/s]."""
    return (np.asarray(thrust_rate_n_s) * np.cos(alpha_rad)
            - np.asarray(thrust_n) * np.asarray(alpha_rate_rad_s) * np.sin(alpha_rad)
            - np.asarray(drag_rate_n_s))


def herbst_axial(weight_n, axial_force_rate_n_s, weight_rate_n_s, v_dot_mps2,
                 flight_path_angle_rad, gamma_dot_rad_s):
    """Axial agility V'' [m/s^3] (eq. 11):
    (g/W)[d(T cos a - D)/dt - W'(sin(gamma) + V'/g)] - g gamma' cos(gamma)."""
    g = G0_MPS2
    w = np.asarray(weight_n, dtype=float)
    gam = np.asarray(flight_path_angle_rad, dtype=float)
    return (g / w * (np.asarray(axial_force_rate_n_s)
                     - np.asarray(weight_rate_n_s) * (np.sin(gam) + np.asarray(v_dot_mps2) / g))
            - g * np.asarray(gamma_dot_rad_s) * np.cos(gam))


def herbst_turn(true_airspeed_mps, weight_n, normal_force_n, normal_force_rate_n_s,
                bank_angle_rad, bank_rate_rad_s, weight_rate_n_s, v_dot_mps2,
                flight_path_angle_rad, gamma_dot_rad_s, heading_rate_rad_s):
    """Turn agility psi'' [rad/s^2] (eq. 12):
    [(g/W)(N' sin phi + N phi' cos phi) - (W'/W) V psi' cos g - V' psi' cos g
     + V gamma' psi' sin g] / (V cos g)."""
    g = G0_MPS2
    v = np.asarray(true_airspeed_mps, dtype=float)
    w = np.asarray(weight_n, dtype=float)
    phi = np.asarray(bank_angle_rad, dtype=float)
    gam = np.asarray(flight_path_angle_rad, dtype=float)
    cg = np.cos(gam)
    psid = np.asarray(heading_rate_rad_s, dtype=float)
    num = (g / w * (np.asarray(normal_force_rate_n_s) * np.sin(phi)
                    + np.asarray(normal_force_n) * np.asarray(bank_rate_rad_s) * np.cos(phi))
           - np.asarray(weight_rate_n_s) / w * v * psid * cg
           - np.asarray(v_dot_mps2) * psid * cg
           + v * np.asarray(gamma_dot_rad_s) * psid * np.sin(gam))
    den = v * cg
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(np.abs(cg) < _COS_MIN, np.nan, num / den)


def herbst_pitch(true_airspeed_mps, weight_n, normal_force_n, normal_force_rate_n_s,
                 bank_angle_rad, bank_rate_rad_s, weight_rate_n_s, v_dot_mps2,
                 flight_path_angle_rad, gamma_dot_rad_s):
    """Pitch agility gamma'' [rad/s^2] (eq. 13):
    [(g/W)(N' cos phi - N phi' sin phi) - (W'/W)(V gamma' + g cos g) + g gamma' sin g
     - V' gamma'] / V."""
    g = G0_MPS2
    v = np.asarray(true_airspeed_mps, dtype=float)
    w = np.asarray(weight_n, dtype=float)
    phi = np.asarray(bank_angle_rad, dtype=float)
    gam = np.asarray(flight_path_angle_rad, dtype=float)
    gd = np.asarray(gamma_dot_rad_s, dtype=float)
    wr = np.asarray(weight_rate_n_s, dtype=float)
    num = (g / w * (np.asarray(normal_force_rate_n_s) * np.cos(phi)
                    - np.asarray(normal_force_n) * np.asarray(bank_rate_rad_s) * np.sin(phi))
           - wr / w * (v * gd + g * np.cos(gam)) + g * gd * np.sin(gam)
           - np.asarray(v_dot_mps2) * gd)
    return num / v


class HerbstSeries(NamedTuple):
    """Herbst agility along a time history, with the first-order rates used (SI)."""

    axial_mps3: np.ndarray
    turn_rad_s2: np.ndarray
    pitch_rad_s2: np.ndarray
    v_dot_mps2: np.ndarray
    gamma_dot_rad_s: np.ndarray
    heading_rate_rad_s: np.ndarray


def first_order_rates(h: Mapping[str, np.ndarray]):
    """(V', gamma', psi') from the force channels and the point-mass equations.

    Uses thrust, drag and alpha when the history has them; otherwise the rates come from
    differentiating V, gamma and psi (flight-test data without a force model).
    """
    g = G0_MPS2
    v = np.asarray(h["true_airspeed_mps"], dtype=float)
    gam = np.asarray(h["flight_path_angle_rad"], dtype=float)
    phi = np.asarray(h["bank_angle_rad"], dtype=float)
    w = np.asarray(h["weight_n"], dtype=float)
    if all(k in h for k in ("thrust_n", "drag_n", "angle_of_attack_rad", "normal_load_factor")):
        a = np.asarray(h["angle_of_attack_rad"], dtype=float)
        nn = np.asarray(h["normal_load_factor"], dtype=float)
        v_dot = g * (np.asarray(h["thrust_n"]) * np.cos(a) - np.asarray(h["drag_n"])) / w \
            - g * np.sin(gam)
        gamma_dot = g * (nn * np.cos(phi) - np.cos(gam)) / v
        cg = np.cos(gam)
        with np.errstate(divide="ignore", invalid="ignore"):
            psi_dot = np.where(np.abs(cg) < _COS_MIN, np.nan, g * nn * np.sin(phi) / (v * cg))
        return v_dot, gamma_dot, psi_dot
    t = np.asarray(h["time_s"], dtype=float)
    return (derivatives.central(t, v), derivatives.central(t, gam),
            derivatives.central(t, np.asarray(h["heading_rad"], dtype=float)))


def herbst_series(h: Mapping[str, np.ndarray], causal: bool = False,
                  smoothing_window: int = 0) -> HerbstSeries:
    """Herbst axial, turn and pitch agility at every sample of a time history.

    Needs time_s, true_airspeed_mps, flight_path_angle_rad, heading_rad, bank_angle_rad,
    normal_load_factor, weight_n; uses thrust_n, drag_n, angle_of_attack_rad and
    weight_rate_n_s when present. The force rates are first derivatives: central
    differences offline (``causal=False``, optionally Savitzky-Golay smoothed) or the
    three-point backward difference (``causal=True``), which :func:`herbst_at` matches.
    """
    t = np.asarray(h["time_s"], dtype=float)
    if causal:
        def ddt(y):
            return derivatives.causal(t, y)
    else:
        def ddt(y):
            return derivatives.smoothed(t, y, smoothing_window)
    g = G0_MPS2
    v = np.asarray(h["true_airspeed_mps"], dtype=float)
    gam = np.asarray(h["flight_path_angle_rad"], dtype=float)
    phi = np.asarray(h["bank_angle_rad"], dtype=float)
    w = np.asarray(h["weight_n"], dtype=float)
    normal = np.asarray(h["normal_load_factor"], dtype=float) * w
    v_dot, gamma_dot, psi_dot = first_order_rates(h)
    if all(k in h for k in ("thrust_n", "drag_n", "angle_of_attack_rad")):
        fx = (np.asarray(h["thrust_n"], dtype=float) * np.cos(h["angle_of_attack_rad"])
              - np.asarray(h["drag_n"], dtype=float))
    else:
        fx = w * (v_dot / g + np.sin(gam))
    w_dot = (np.asarray(h["weight_rate_n_s"], dtype=float) if "weight_rate_n_s" in h
             else ddt(w))
    n_dot = ddt(normal)
    phi_dot = ddt(phi)
    axial = herbst_axial(w, ddt(fx), w_dot, v_dot, gam, gamma_dot)
    turn = herbst_turn(v, w, normal, n_dot, phi, phi_dot, w_dot, v_dot, gam, gamma_dot, psi_dot)
    pitch = herbst_pitch(v, w, normal, n_dot, phi, phi_dot, w_dot, v_dot, gam, gamma_dot)
    return HerbstSeries(axial, turn, pitch, v_dot, gamma_dot, psi_dot)


def herbst_at(h: Mapping[str, np.ndarray], k: int = -1) -> tuple[float, float, float]:
    """(axial, turn, pitch) Herbst agility at sample ``k`` from samples up to k only.

    For a live node: call it with the last three (or more) samples received. It equals
    ``herbst_series(h, causal=True)`` at k, bit for bit.
    """
    n = np.asarray(h["time_s"]).shape[0]
    k = k % n
    lo = max(0, k - 2)
    window = {key: np.asarray(val)[lo:k + 1] for key, val in h.items()
              if np.ndim(val) >= 1 and np.shape(val)[0] == n}
    s = herbst_series(window, causal=True)
    return float(s.axial_mps3[-1]), float(s.turn_rad_s2[-1]), float(s.pitch_rad_s2[-1])
