"""Pilot-input laws and trigger conditions, as data.

A law gives a command (mode and value) from the outputs and the maneuver's and segment's
reference values; a condition a boolean. Each class here names a law and holds its
parameters; the arithmetic of every one is a kernel of the compiled pilot
(agility_sim.maneuvers.pilot), which flies them for one aircraft or a batch alike. All
values are SI (rad, m/s, s); conversions happen in the maneuver library.
"""

from __future__ import annotations

from dataclasses import dataclass

from agility_sim.units import DEG_RAD

ROLL_RATE_STILL_RAD_S = 5.0 * DEG_RAD


# ---- roll laws -----------------------------------------------------------------------
@dataclass(frozen=True)
class Bank:
    """Bank-angle command [rad]; ``relative`` adds it to the bank at segment start."""

    angle_rad: float
    relative: bool = False


@dataclass(frozen=True)
class MirrorBank:
    """Bank to the mirror image of the bank at segment start (a reversal)."""


@dataclass(frozen=True)
class LevelBank:
    """The bank that keeps a turn level at the present load factor, gamma fed back.

    cos(mu) = (cos(gamma) - V k gamma / g) / n_N with n_N = (L + T sin(alpha))/W;
    ``direction`` +1 turns right, -1 left, 0 keeps the side of the bank at segment start.
    """

    direction: int = 0
    k_gamma_per_s: float = 1.0


@dataclass(frozen=True)
class RollRate:
    """Roll-rate command [rad/s]."""

    rate_rad_s: float


# ---- normal laws ---------------------------------------------------------------------
@dataclass(frozen=True)
class LoadFactor:
    """Load-factor command [-]; ``inf`` means the maximum available."""

    value: float


@dataclass(frozen=True)
class GOnset:
    """Load-factor rate command [1/s] until ``target`` is reached, then hold it."""

    rate_per_s: float
    target: float


@dataclass(frozen=True)
class HoldLevel:
    """The N_z that holds level flight at the present bank, gamma fed back.

    The thrust's share of the normal force (n_N - N_z) is taken at its present value.
    """

    k_gamma_per_s: float = 1.0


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


# ---- power laws ----------------------------------------------------------------------
@dataclass(frozen=True)
class Power:
    """Power-level command: 0 idle, 0.5 MIL, 1 max A/B."""

    level: float


# ---- conditions ----------------------------------------------------------------------
class Condition:
    """A trigger; ``describe`` gives the reason text of its event."""

    def describe(self) -> str:
        return type(self).__name__


@dataclass(frozen=True)
class After(Condition):
    seconds: float

    def describe(self):
        return f"{self.seconds:g} s elapsed"


@dataclass(frozen=True)
class HeadingChange(Condition):
    """|psi - psi_ref| >= change; reference is the maneuver start, or the segment start."""

    change_rad: float
    from_segment: bool = False

    def describe(self):
        return f"heading changed by {self.change_rad / DEG_RAD:g} deg"


@dataclass(frozen=True)
class BankCaptured(Condition):
    """|mu - mu_cmd| <= tol and |p| <= 5 deg/s, held for ``hold_s``."""

    tol_rad: float = 5.0 * DEG_RAD
    hold_s: float = 0.5

    def describe(self):
        return "bank captured"


@dataclass(frozen=True)
class SpeedRegained(Condition):
    """V >= V0 - tol (true airspeed at maneuver start; same altitude means same CAS)."""

    tol_mps: float

    def describe(self):
        return "entry speed regained"


@dataclass(frozen=True)
class CasGain(Condition):
    """CAS >= CAS0 + gain."""

    gain_mps: float

    def describe(self):
        return f"CAS gained {self.gain_mps:g} m/s"


@dataclass(frozen=True)
class GammaAtLeast(Condition):
    gamma_rad: float

    def describe(self):
        return f"flight-path angle reached {self.gamma_rad / DEG_RAD:g} deg"


@dataclass(frozen=True)
class Unloaded(Condition):
    """n <= n_max and |mu| <= bank_max."""

    load_factor_max: float = 1.1
    bank_max_rad: float = 5.0 * DEG_RAD

    def describe(self):
        return "unloaded"


@dataclass(frozen=True)
class InputsSettled(Condition):
    """Power level and speed brake have reached their commands."""

    throttle: float
    speedbrake: float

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

    def describe(self):
        return "pitch attitude captured"


@dataclass(frozen=True)
class AllOf(Condition):
    parts: tuple[Condition, ...]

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
