"""Pilot-input laws and trigger conditions, vectorised over a batch of aircraft.

A law maps (outputs, context) to a command value; a condition maps them to a boolean.
``Context`` holds the per-aircraft reference values of the maneuver and of the segment.
All values are SI (rad, m/s, s); conversions happen in the maneuver library.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from agility_sim.sim import Outputs
from agility_sim.state import (
    NORMAL_G_ONSET,
    NORMAL_LOAD_FACTOR,
    POWER_LEVEL,
    ROLL_BANK_ANGLE,
    ROLL_RATE,
)
from agility_sim.units import DEG_RAD, G0_MPS2

ROLL_RATE_STILL_RAD_S = 5.0 * DEG_RAD


@dataclass
class Context:
    """Per-aircraft reference values: maneuver start, segment start, hold timers."""

    start: Outputs
    segment_start: Outputs
    command_bank_rad: np.ndarray
    previous: Outputs | None = None
    timers: dict[int, np.ndarray] = field(default_factory=dict)
    dt_s: float = 0.01
    #: per-law values carried from step to step (keyed by the law's id)
    memory: dict[int, np.ndarray] = field(default_factory=dict)


# ---- roll laws -----------------------------------------------------------------------
@dataclass(frozen=True)
class Bank:
    """Bank-angle command [rad]; ``relative`` adds it to the bank at segment start."""

    angle_rad: float
    relative: bool = False

    def __call__(self, out: Outputs, ctx: Context):
        base = ctx.segment_start.bank_angle_rad if self.relative else 0.0
        return ROLL_BANK_ANGLE, base + self.angle_rad


@dataclass(frozen=True)
class MirrorBank:
    """Bank to the mirror image of the bank at segment start (a reversal)."""

    def __call__(self, out: Outputs, ctx: Context):
        return ROLL_BANK_ANGLE, -ctx.segment_start.bank_angle_rad


@dataclass(frozen=True)
class LevelBank:
    """The bank that keeps a turn level at the present load factor, gamma fed back.

    cos(mu) = (cos(gamma) - V k gamma / g) / n_N with n_N = (L + T sin(alpha))/W;
    ``direction`` +1 turns right, -1 left, 0 keeps the side of the bank at segment start.
    """

    direction: int = 0
    k_gamma_per_s: float = 1.0

    def __call__(self, out: Outputs, ctx: Context):
        n = np.maximum(out.normal_load_factor, 1e-6)
        c = (np.cos(out.flight_path_angle_rad) - out.true_airspeed_mps * self.k_gamma_per_s
             * out.flight_path_angle_rad / G0_MPS2) / n
        mu = np.arccos(np.clip(c, -1.0, 1.0))
        side = (np.where(ctx.segment_start.bank_angle_rad < 0, -1.0, 1.0)
                if self.direction == 0 else float(self.direction))
        return ROLL_BANK_ANGLE, side * mu


@dataclass(frozen=True)
class RollRate:
    """Roll-rate command [rad/s]."""

    rate_rad_s: float

    def __call__(self, out: Outputs, ctx: Context):
        return ROLL_RATE, np.full(np.shape(out.time_s), self.rate_rad_s)


# ---- normal laws ---------------------------------------------------------------------
@dataclass(frozen=True)
class LoadFactor:
    """Load-factor command [-]; ``inf`` means the maximum available."""

    value: float

    def __call__(self, out: Outputs, ctx: Context):
        return NORMAL_LOAD_FACTOR, np.minimum(self.value, out.load_factor_available)


@dataclass(frozen=True)
class GOnset:
    """Load-factor rate command [1/s] until ``target`` is reached, then hold it."""

    rate_per_s: float
    target: float

    def __call__(self, out: Outputs, ctx: Context):
        going = (out.load_factor - self.target) * np.sign(self.rate_per_s) < 0
        mode = np.where(going, NORMAL_G_ONSET, NORMAL_LOAD_FACTOR)
        return mode, np.where(going, self.rate_per_s, self.target)


@dataclass(frozen=True)
class HoldLevel:
    """The N_z that holds level flight at the present bank, gamma fed back.

    The thrust's share of the normal force (n_N - N_z) is taken at its present value.
    """

    k_gamma_per_s: float = 1.0

    def __call__(self, out: Outputs, ctx: Context):
        c = np.cos(out.bank_angle_rad)
        need = (np.cos(out.flight_path_angle_rad) - out.true_airspeed_mps * self.k_gamma_per_s
                * out.flight_path_angle_rad / G0_MPS2)
        thrust_part = out.normal_load_factor - out.load_factor
        n = np.where(c > 0.05, need / np.maximum(c, 0.05) - thrust_part,
                     out.load_factor_available)
        return NORMAL_LOAD_FACTOR, np.minimum(n, out.load_factor_available)


_ALPHA_MIN_RAD = 0.1 * DEG_RAD


@dataclass(frozen=True)
class PitchTo:
    """Wings-level pitch-attitude capture and hold, as an attitude command.

    The commanded attitude moves from its value at the segment start to the target theta_t
    (the attitude at the maneuver start, the trim, plus the change) as a first-order
    response, theta_c = theta_t - (theta_t - theta_0) exp(-k t). theta = gamma + alpha and
    alpha follows the lift, so the law commands the lift for alpha = theta_c - gamma:
    n_L = (theta_c - gamma) C_L_alpha q S / W, with C_L_alpha q S = L / alpha (kept from
    the last step with |alpha| > 0.1 deg). The attitude then follows theta_c within the
    g-onset and lift limits and holds theta_t while the flight path settles.
    """

    delta_theta_rad: float
    k_theta_per_s: float = 3.0

    def __call__(self, out: Outputs, ctx: Context):
        target = ctx.start.pitch_angle_rad + self.delta_theta_rad
        theta0 = ctx.segment_start.pitch_angle_rad
        tau = np.maximum(out.time_s - ctx.segment_start.time_s, 0.0)
        theta_c = target - (target - theta0) * np.exp(-self.k_theta_per_s * tau)
        a = out.angle_of_attack_rad
        lifting = np.abs(a) > _ALPHA_MIN_RAD
        cla_qs = np.where(lifting, out.lift_n / np.where(lifting, a, 1.0),
                          ctx.memory.get(id(self), np.inf))
        ctx.memory[id(self)] = cla_qs
        n = (theta_c - out.flight_path_angle_rad) * cla_qs / out.weight_n
        n = np.where(np.isfinite(n), n, out.load_factor)
        return NORMAL_LOAD_FACTOR, np.minimum(n, out.load_factor_available)


# ---- power laws ----------------------------------------------------------------------
@dataclass(frozen=True)
class Power:
    """Power-level command: 0 idle, 0.5 MIL, 1 max A/B."""

    level: float

    def __call__(self, out: Outputs, ctx: Context):
        return POWER_LEVEL, np.full(np.shape(out.time_s), self.level)


# ---- conditions ----------------------------------------------------------------------
class Condition:
    """A trigger; ``describe`` gives the reason text of its event."""

    def __call__(self, out: Outputs, ctx: Context) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError

    def describe(self) -> str:
        return type(self).__name__


def _held(cond: np.ndarray, ctx: Context, key: int, hold_s: float) -> np.ndarray:
    """True where ``cond`` has held for ``hold_s``; the timer lives in the context."""
    t = ctx.timers.get(key)
    if t is None:
        t = np.zeros(np.shape(cond))
    t = np.where(cond, t + ctx.dt_s, 0.0)
    ctx.timers[key] = t
    return cond & (t >= hold_s - 1e-9)


@dataclass(frozen=True)
class After(Condition):
    seconds: float

    def __call__(self, out, ctx):
        return out.time_s - ctx.segment_start.time_s >= self.seconds - 1e-9

    def describe(self):
        return f"{self.seconds:g} s elapsed"


@dataclass(frozen=True)
class HeadingChange(Condition):
    """|psi - psi_ref| >= change; reference is the maneuver start, or the segment start."""

    change_rad: float
    from_segment: bool = False

    def __call__(self, out, ctx):
        ref = ctx.segment_start if self.from_segment else ctx.start
        return np.abs(out.heading_rad - ref.heading_rad) >= self.change_rad

    def describe(self):
        return f"heading changed by {self.change_rad / DEG_RAD:g} deg"


@dataclass(frozen=True)
class BankCaptured(Condition):
    """|mu - mu_cmd| <= tol and |p| <= 5 deg/s, held for ``hold_s``."""

    tol_rad: float = 5.0 * DEG_RAD
    hold_s: float = 0.5

    def __call__(self, out, ctx):
        ok = (np.abs(out.bank_angle_rad - ctx.command_bank_rad) <= self.tol_rad) & (
            np.abs(out.roll_rate_rad_s) <= ROLL_RATE_STILL_RAD_S)
        return _held(ok, ctx, id(self), self.hold_s)

    def describe(self):
        return "bank captured"


@dataclass(frozen=True)
class SpeedRegained(Condition):
    """V >= V0 - tol (true airspeed at maneuver start; same altitude means same CAS)."""

    tol_mps: float

    def __call__(self, out, ctx):
        return out.true_airspeed_mps >= ctx.start.true_airspeed_mps - self.tol_mps

    def describe(self):
        return "entry speed regained"


@dataclass(frozen=True)
class CasGain(Condition):
    """CAS >= CAS0 + gain."""

    gain_mps: float

    def __call__(self, out, ctx):
        return out.calibrated_airspeed_mps >= ctx.start.calibrated_airspeed_mps + self.gain_mps

    def describe(self):
        return f"CAS gained {self.gain_mps:g} m/s"


@dataclass(frozen=True)
class GammaAtLeast(Condition):
    gamma_rad: float

    def __call__(self, out, ctx):
        return out.flight_path_angle_rad >= self.gamma_rad

    def describe(self):
        return f"flight-path angle reached {self.gamma_rad / DEG_RAD:g} deg"


@dataclass(frozen=True)
class Unloaded(Condition):
    """n <= n_max and |mu| <= bank_max."""

    load_factor_max: float = 1.1
    bank_max_rad: float = 5.0 * DEG_RAD

    def __call__(self, out, ctx):
        return (out.load_factor <= self.load_factor_max) & (
            np.abs(out.bank_angle_rad) <= self.bank_max_rad)

    def describe(self):
        return "unloaded"


@dataclass(frozen=True)
class InputsSettled(Condition):
    """Power level and speed brake have reached their commands."""

    throttle: float
    speedbrake: float

    def __call__(self, out, ctx):
        return (np.abs(out.throttle - self.throttle) < 1e-9) & (
            np.abs(out.speedbrake - self.speedbrake) < 1e-9)

    def describe(self):
        return "power and speed brake settled"


@dataclass(frozen=True)
class PitchCaptured(Condition):
    """theta within tol of its maneuver-start value plus the change and pitch rate small,
    held for ``hold_s``."""

    delta_theta_rad: float
    tol_rad: float
    rate_tol_rad_s: float = 2.0 * DEG_RAD
    hold_s: float = 1.0

    def __call__(self, out, ctx):
        target = ctx.start.pitch_angle_rad + self.delta_theta_rad
        prev = out if ctx.previous is None else ctx.previous
        rate = (out.pitch_angle_rad - prev.pitch_angle_rad) / ctx.dt_s
        ok = (np.abs(out.pitch_angle_rad - target) <= self.tol_rad) & (
            np.abs(rate) <= self.rate_tol_rad_s)
        return _held(ok, ctx, id(self), self.hold_s)

    def describe(self):
        return "pitch attitude captured"


@dataclass(frozen=True)
class AllOf(Condition):
    parts: tuple[Condition, ...]

    def __call__(self, out, ctx):
        result = np.ones(np.shape(out.time_s), dtype=bool)
        for p in self.parts:
            result = result & p(out, ctx)
        return result

    def describe(self):
        return " and ".join(p.describe() for p in self.parts)


@dataclass(frozen=True)
class Segment:
    """One phase of a maneuver: four input laws and the condition that ends it."""

    name: str
    roll: object
    normal: object
    power: object
    speedbrake: float
    until: Condition
    capture: bool = False  #: emit a CAPTURE event when it ends
