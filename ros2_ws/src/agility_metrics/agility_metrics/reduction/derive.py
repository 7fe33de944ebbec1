"""Conditioning a time history: smoothing noisy channels and deriving missing ones.

**The smoother (documented, configurable).** Channels are smoothed only if the record is
noisy. A channel's white-noise level is estimated from its second differences,
``sigma = 1.4826 * MAD(diff(x, 2)) / sqrt(6)``, which a smooth signal sampled at >= 20 Hz
barely moves. The record counts as noisy when a state that cannot jitter physically
(altitude, airspeed, Mach, position: :data:`WITNESSES`) has ``sigma`` above the noise floor
of its kind (:data:`NOISE_FLOOR`: 0.05 m, 0.02 m/s, 1e-4 Mach). Then each
position, altitude, speed, Mach and angle channel whose own ``sigma`` exceeds its floor
(0.05 m, 0.02 m/s, 1e-4, 0.011 deg) is replaced by a Savitzky-Golay fit: polynomial order
3, window ``smooth_window_s`` (default 0.5 s, i.e. 11 samples at 20 Hz, 51 at 100 Hz; a
-3 dB bandwidth near 2.5 Hz), twice that for the pitch attitude and flight-path angle,
whose rates the metrics take by differencing (:data:`DIFFERENTIATED`). Rates, load
factors, forces, commands (throttle, speed brake) and flag words are never smoothed
(:data:`SMOOTHED_KINDS` says why); derivatives of them use the Savitzky-Golay derivative
instead (below). Clean data, such as this project's own bags, pass unchanged
(``--smooth on|off`` overrides).

**Derivatives** of channels (roll rate, load-factor rate, heading and flight-path rates,
P_s = dh_e/dt) use a Savitzky-Golay first derivative, quadratic, over
``derivative_window_s`` (default 0.5 s), through
:func:`agility_metrics.metrics.derivatives.smoothed` - the same function the metrics use.

**Derived channels**, in order, only where the input lacks them (each noted):
weight (map constant or aircraft file), Mach / TAS / CAS from one another and the standard
atmosphere at the altitude, dynamic pressure, flight-path angle asin(h'/V), heading from
the ground track, position by integrating V cos(gamma) (cos psi, sin psi), bank angle from
the turn kinematics atan2(V cos(gamma) psi', V gamma' + g cos(gamma)), normal load factor
from the kinematics, roll rate, angle of attack from pitch attitude (zero sideslip) or the
reverse, lift = N_z W, available load factor from the aircraft model, h_e = h + V^2/2g,
P_s, weight rate. Thrust, drag and throttle cannot be derived without an engine model and
stay absent (the metrics then use the kinematic forms, or say what is missing).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from agility_sim.atmosphere import atmosphere, calibrated_airspeed, cas_to_mach
from agility_sim.channels import CHANNELS, TIME
from agility_sim.units import G0_MPS2 as G0

from agility_metrics.metrics import derivatives
from agility_metrics.point import load_factor_available

#: Noise floor per kind [SI]: a channel whose estimated white-noise level exceeds it is
#: smoothed. Clean simulated data at 20-100 Hz stays far below these.
NOISE_FLOOR: dict[str, float] = {
    "position": 0.05, "length": 0.05, "speed": 0.02, "ratio": 1e-4, "angle": 2e-4,
    "rate": 1e-3, "load": 2e-3, "force": 50.0,
}


@dataclass(frozen=True)
class Conditioning:
    """Smoother settings (the defaults are the documented ones)."""

    smooth: str = "auto"  #: "auto" (only noisy channels), "on" (all continuous), "off"
    smooth_window_s: float = 0.5
    smooth_order: int = 3
    derivative_window_s: float = 0.5


@dataclass
class Notes:
    """What conditioning did: smoothed channels (with noise estimate) and derived ones."""

    smoothed: dict[str, float] = field(default_factory=dict)  #: channel -> noise sigma [SI]
    derived: dict[str, str] = field(default_factory=dict)  #: channel -> how
    unavailable: list[str] = field(default_factory=list)


def noise_sigma(x: np.ndarray) -> float:
    """Estimated white-noise standard deviation of a sampled signal (MAD of 2nd differences)."""
    x = np.asarray(x, float)
    if x.size < 5:
        return 0.0
    d2 = np.diff(x, 2)
    d2 = d2[np.isfinite(d2)]
    if not d2.size:
        return 0.0
    return float(1.4826 * np.median(np.abs(d2 - np.median(d2))) / np.sqrt(6.0))


def _window(dt: float, seconds: float, order: int, n: int) -> int:
    w = int(round(seconds / dt)) | 1
    w = max(w, order + 2 + (order % 2 == 0))
    return w if w <= n else (n if n % 2 else n - 1)


def sg_smooth(t: np.ndarray, x: np.ndarray, window_s: float, order: int) -> np.ndarray:
    """Savitzky-Golay smoothing over ``window_s`` (uniform sampling assumed)."""
    from scipy.signal import savgol_filter

    dt = float(np.median(np.diff(t)))
    w = _window(dt, window_s, order, x.size)
    if w <= order:
        return x
    return savgol_filter(x, w, order, mode="interp")


def rate(t: np.ndarray, x: np.ndarray, window_s: float) -> np.ndarray:
    """dx/dt by the Savitzky-Golay derivative over ``window_s`` (quadratic)."""
    dt = float(np.median(np.diff(t))) if t.size > 1 else 1.0
    w = _window(dt, window_s, 2, x.size)
    return derivatives.smoothed(t, x, w if w >= 5 else 0)


#: Kinds that are smoothed: states that the metrics differentiate or threshold finely.
#: Rates, load factors and forces are left raw: their noise is far below the metrics'
#: thresholds (5 deg/s, 0.5 g, 5 % of a spool), while their steps (a roll stopping, a
#: g-onset) would ring through any smoother and fake an early start.
SMOOTHED_KINDS = ("position", "length", "speed", "ratio", "angle")

#: Attitudes whose rate the metrics take by differencing (pitch rate for PA, gamma' for
#: Herbst): smoothed over twice the window.
DIFFERENTIATED = ("pitch_angle_rad", "flight_path_angle_rad")

#: States that cannot physically jitter from one sample to the next: white noise on any
#: of them means the record carries measurement noise. (Bank or roll rate can legitimately
#: chatter in a simulation, so they do not decide.)
WITNESSES = ("altitude_m", "true_airspeed_mps", "calibrated_airspeed_mps", "mach", "north_m",
             "east_m")


def is_noisy(h: dict[str, np.ndarray]) -> dict[str, float]:
    """The witness channels whose noise estimate exceeds their floor (name -> sigma)."""
    out = {}
    for name in WITNESSES:
        x = h.get(name)
        if x is not None and x.size >= 7:
            sigma = noise_sigma(x)
            if sigma > NOISE_FLOOR[CHANNELS[name].kind]:
                out[name] = sigma
    return out


def smooth_noisy(h: dict[str, np.ndarray], cfg: Conditioning, notes: Notes) -> None:
    """Smooth noisy channels in place (``cfg.smooth``: auto, on or off).

    ``auto``: if a witness state shows measurement noise, every continuous channel whose
    own noise estimate exceeds its floor is smoothed; a clean record is left untouched.
    ``on``: every continuous channel is smoothed.
    """
    if cfg.smooth == "off":
        return
    t = h[TIME]
    if t.size < 7 or (cfg.smooth == "auto" and not is_noisy(h)):
        return
    for name, x in list(h.items()):
        ch = CHANNELS.get(name)
        if ch is None or ch.kind not in SMOOTHED_KINDS:
            continue
        sigma = noise_sigma(x)
        if cfg.smooth == "on" or sigma > NOISE_FLOOR[ch.kind]:
            window = cfg.smooth_window_s * (2.0 if name in DIFFERENTIATED else 1.0)
            h[name] = sg_smooth(t, x, window, cfg.smooth_order)
            notes.smoothed[name] = sigma


def derive(h: dict[str, np.ndarray], weight_n: float | None, aircraft, cfg: Conditioning,
           notes: Notes) -> None:
    """Fill in missing channels (in place); see the module docstring for the order."""
    t = h[TIME]
    n = t.size
    win = cfg.derivative_window_s

    def put(name: str, value, how: str) -> None:
        h[name] = np.broadcast_to(np.asarray(value, float), (n,)).copy()
        notes.derived[name] = how

    have = h.__contains__
    if not have("weight_n"):
        if weight_n is not None:
            put("weight_n", weight_n, "aircraft file weight (constant)")
    alt = h.get("altitude_m")
    atm = atmosphere(alt) if alt is not None else None
    if atm is not None:
        a, p, rho = atm.speed_of_sound_mps, atm.pressure_pa, atm.density_kgpm3
        if not have("mach"):
            if have("true_airspeed_mps"):
                put("mach", h["true_airspeed_mps"] / a, "TAS / speed of sound (std atmosphere)")
            elif have("calibrated_airspeed_mps"):
                put("mach", cas_to_mach(h["calibrated_airspeed_mps"], p),
                    "from CAS and static pressure (std atmosphere)")
        if not have("true_airspeed_mps") and have("mach"):
            put("true_airspeed_mps", h["mach"] * a, "Mach x speed of sound (std atmosphere)")
        if not have("calibrated_airspeed_mps") and have("mach"):
            put("calibrated_airspeed_mps", calibrated_airspeed(h["mach"], p),
                "from Mach and static pressure (std atmosphere)")
        if not have("dynamic_pressure_pa") and have("true_airspeed_mps"):
            put("dynamic_pressure_pa", 0.5 * rho * h["true_airspeed_mps"] ** 2, "rho V^2 / 2")
    v = h.get("true_airspeed_mps")
    if v is None or alt is None:
        return
    vs = np.maximum(v, 1.0)
    if not have("flight_path_angle_rad"):
        put("flight_path_angle_rad", np.arcsin(np.clip(rate(t, alt, win) / vs, -1, 1)),
            f"asin(h'/V), SG derivative {win:g} s")
    gam = h["flight_path_angle_rad"]
    if not have("heading_rad") and have("north_m") and have("east_m"):
        put("heading_rad", np.unwrap(np.arctan2(rate(t, h["east_m"], win),
                                                rate(t, h["north_m"], win))),
            "ground-track angle from north/east rates")
    if have("heading_rad") and not (have("north_m") and have("east_m")):
        from scipy.integrate import cumulative_trapezoid

        psi = h["heading_rad"]
        put("north_m", cumulative_trapezoid(v * np.cos(gam) * np.cos(psi), t, initial=0.0),
            "integrated V cos(gamma) cos(psi) (no wind)")
        put("east_m", cumulative_trapezoid(v * np.cos(gam) * np.sin(psi), t, initial=0.0),
            "integrated V cos(gamma) sin(psi) (no wind)")
    if not have("heading_rad"):
        return
    psid = rate(t, h["heading_rad"], win)
    gamd = rate(t, gam, win)
    if not have("bank_angle_rad"):
        put("bank_angle_rad", np.arctan2(vs * np.cos(gam) * psid, vs * gamd + G0 * np.cos(gam)),
            "turn kinematics atan2(V cos(gamma) psi', V gamma' + g cos(gamma))")
    if not have("roll_rate_rad_s"):
        put("roll_rate_rad_s", rate(t, h["bank_angle_rad"], win),
            f"SG derivative of bank angle, {win:g} s")
    kin_n = np.hypot(vs * gamd / G0 + np.cos(gam), vs * np.cos(gam) * psid / G0)
    w = h.get("weight_n")
    thrust_part = None
    if have("thrust_n") and have("angle_of_attack_rad") and w is not None:
        thrust_part = h["thrust_n"] * np.sin(h["angle_of_attack_rad"]) / w
    if not have("load_factor"):
        if thrust_part is not None and np.all(np.isfinite(thrust_part)):
            put("load_factor", kin_n - thrust_part, "kinematic normal load factor - T sin(a)/W")
        else:
            put("load_factor", kin_n, "turn kinematics (includes T sin(alpha)/W)")
    if not have("normal_load_factor"):
        if thrust_part is not None:
            put("normal_load_factor", h["load_factor"] + thrust_part, "N_z + T sin(alpha)/W")
        else:
            put("normal_load_factor", h["load_factor"], "taken equal to N_z (no thrust/alpha)")
    if not have("load_factor_rate_per_s"):
        put("load_factor_rate_per_s", rate(t, h["load_factor"], win),
            f"SG derivative of N_z, {win:g} s")
    mu = h["bank_angle_rad"]
    if not have("angle_of_attack_rad") and have("pitch_angle_rad"):
        a_, b_ = np.cos(gam) * np.cos(mu), np.sin(gam)
        r_ = np.maximum(np.hypot(a_, b_), 1e-6)
        alpha = np.arcsin(np.clip(np.sin(h["pitch_angle_rad"]) / r_, -1, 1)) - np.arctan2(b_, a_)
        put("angle_of_attack_rad", alpha, "from pitch attitude, gamma and bank (zero sideslip)")
    if not have("pitch_angle_rad") and have("angle_of_attack_rad"):
        al = h["angle_of_attack_rad"]
        put("pitch_angle_rad", np.arcsin(np.clip(np.cos(al) * np.sin(gam) + np.sin(al)
                                                 * np.cos(gam) * np.cos(mu), -1, 1)),
            "from alpha, gamma and bank (zero sideslip)")
    if w is not None:
        if not have("lift_n"):
            put("lift_n", h["load_factor"] * w, "N_z x W")
        if not have("weight_rate_n_s"):
            put("weight_rate_n_s", rate(t, w, max(win, 2.0)), "SG derivative of weight")
    if not have("load_factor_available") and aircraft is not None and have("mach"):
        n_av, _ = load_factor_available(aircraft, alt, h["mach"], w)
        put("load_factor_available", n_av, f"aircraft model {aircraft.name}")
    if not have("specific_energy_m"):
        put("specific_energy_m", alt + v**2 / (2 * G0), "h + V^2/2g")
    if not have("specific_excess_power_mps"):
        put("specific_excess_power_mps", rate(t, h["specific_energy_m"], win),
            f"SG derivative of h_e, {win:g} s")
    if not have("speedbrake"):
        put("speedbrake", 0.0, "assumed stowed (no channel)")
    if not have("flags"):
        put("flags", 0.0, "none recorded")
    notes.unavailable = [name for name in CHANNELS if name not in h]
