"""The executive: one fixed-step RK4 step function for one aircraft or a numpy batch.

Order within a step (the models are called in this fixed order):
  1. pilot inputs (controls) advance under their limits, evaluated at the step start (the
     g-onset command and limit are rates of the normal load factor, converted to N_z);
  2. RK4 integrates the point mass; in each stage, with the inputs interpolated linearly
     across the step: atmosphere -> propulsion -> aerodynamics (trim alpha, which needs
     T sin(alpha), hence thrust first) -> equations of motion. In every stage the load
     factor is held within the available one at that stage (C_L <= C_Lmax, and the
     normal load factor (L + T sin(alpha))/W within [n_min, n_max];
     aerodynamics.state_limits), and so is the load-factor state at the step's end, also
     while the speed bleeds at the lift limit;
  3. end conditions (Mach limit, ground, low speed) freeze the aircraft that meet them;
  4. derived quantities (:func:`Simulation.outputs`) are computed on demand.

The same code advances one aircraft (0-d arrays, where the table and atmosphere lookups
take a plain-float path) or a batch of N (1-d arrays); a batch equals its members flown
one by one to rounding (tested to 1e-12).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from agility_sim import aerodynamics, controls, propulsion
from agility_sim.aircraft import Aircraft
from agility_sim.atmosphere import (
    atmosphere,
    calibrated_airspeed,
    density_and_speed_of_sound,
    static_pressure_pa,
)
from agility_sim.eom import derivatives
from agility_sim.errors import InputRangeError
from agility_sim.state import (
    FLAG_COMMAND_REJECTED,
    FLAG_ENDED,
    FLAG_GROUND,
    FLAG_LIFT_LIMITED,
    FLAG_LOW_SPEED,
    FLAG_MACH_LIMIT,
    FLAG_TABLE_CLAMPED,
    NORMAL_G_ONSET,
    POWER_LEVEL,
    Commands,
    Design,
    SimState,
    make_commands,
)
from agility_sim.units import G0_MPS2

DT_DEFAULT_S = 0.01
MIN_AIRSPEED_MPS = 10.0

END_REASONS = {
    FLAG_MACH_LIMIT: "Mach limit reached",
    FLAG_GROUND: "ground reached",
    FLAG_LOW_SPEED: "airspeed below 10 m/s",
}


class Outputs(NamedTuple):
    """Derived quantities of a state (SI); the CSV columns and AircraftState fields."""

    time_s: np.ndarray
    north_m: np.ndarray
    east_m: np.ndarray
    altitude_m: np.ndarray
    true_airspeed_mps: np.ndarray
    calibrated_airspeed_mps: np.ndarray
    mach: np.ndarray
    dynamic_pressure_pa: np.ndarray
    flight_path_angle_rad: np.ndarray
    heading_rad: np.ndarray
    bank_angle_rad: np.ndarray
    roll_rate_rad_s: np.ndarray
    angle_of_attack_rad: np.ndarray
    pitch_angle_rad: np.ndarray
    load_factor: np.ndarray  #: N_z = L/W
    normal_load_factor: np.ndarray  #: (L + T sin(alpha))/W, what turns the flight path
    load_factor_rate_per_s: np.ndarray
    load_factor_available: np.ndarray
    lift_n: np.ndarray
    drag_n: np.ndarray
    thrust_n: np.ndarray
    weight_n: np.ndarray
    weight_rate_n_s: np.ndarray
    specific_energy_m: np.ndarray
    specific_excess_power_mps: np.ndarray
    throttle: np.ndarray
    speedbrake: np.ndarray
    flags: np.ndarray


class Simulation:
    """A point-mass simulation of one aircraft model, with per-aircraft design scales."""

    def __init__(self, aircraft: Aircraft, design: Design | None = None,
                 dt_s: float = DT_DEFAULT_S) -> None:
        if not (np.isfinite(dt_s) and 1e-4 <= dt_s <= 0.1):
            raise InputRangeError("dt_s", dt_s, "0.0001..0.1 s")
        self.aircraft = aircraft
        self.design = design or Design()
        self.dt_s = float(dt_s)
        d = self.design
        self.wing_area_m2 = aircraft.wing_area_m2 * np.asarray(d.wing_area_scale, dtype=float)
        self._air_memo: tuple | None = None  #: ((h, V, power level, W), result) of the last _air

    # -- initial conditions -------------------------------------------------------------
    def initial_state(self, altitude_m, mach, *, flight_path_angle_rad=0.0, heading_rad=0.0,
                      bank_angle_rad=0.0, load_factor=1.0, throttle=1.0, speedbrake=0.0,
                      weight_n=None) -> SimState:
        """A state at (altitude, Mach); shapes broadcast to a batch. Range-checked."""
        ac = self.aircraft
        h = np.asarray(altitude_m, dtype=float)
        m = np.asarray(mach, dtype=float)
        if np.any(~np.isfinite(h)) or np.any(h < 0) or np.any(h > 25000):
            raise InputRangeError("altitude", float(np.max(h)), "0..25000 m (0..82,000 ft)")
        if np.any(~np.isfinite(m)) or np.any(m < 0.05) or np.any(m >= ac.mach_max):
            raise InputRangeError("mach", float(np.max(m)), f"0.05..{ac.mach_max} (Mach limit)")
        w = ac.weight_n if weight_n is None else weight_n
        parts = np.broadcast_arrays(h, m, np.asarray(flight_path_angle_rad, float),
                                    np.asarray(heading_rad, float),
                                    np.asarray(bank_angle_rad, float),
                                    np.asarray(load_factor, float), np.asarray(throttle, float),
                                    np.asarray(speedbrake, float), np.asarray(w, float),
                                    self.wing_area_m2)
        h, m, gam, psi, phi, n, thr, sb, w, _ = (np.array(p, dtype=float) for p in parts)
        atm = atmosphere(h)
        zero = np.zeros_like(h)
        return SimState(
            time_s=zero.copy(), step=np.zeros(h.shape, dtype=np.int64),
            true_airspeed_mps=m * atm.speed_of_sound_mps, flight_path_angle_rad=gam,
            heading_rad=psi, north_m=zero.copy(), east_m=zero.copy(), altitude_m=h,
            weight_n=w, bank_angle_rad=phi, load_factor=n, throttle=thr, speedbrake=sb,
            roll_rate_rad_s=zero.copy(), load_factor_rate_per_s=zero.copy(),
            flags=np.zeros(h.shape, dtype=np.uint32),
        )

    def hold_commands(self, state: SimState) -> Commands:
        """Commands that hold the present inputs (used as the safe fallback)."""
        return make_commands(np.shape(state.time_s))._replace(
            roll_value=np.asarray(state.bank_angle_rad, float),
            normal_value=np.asarray(state.load_factor, float),
            power_mode=np.full(np.shape(state.time_s), POWER_LEVEL),
            power_value=np.asarray(state.throttle, float),
            speedbrake=np.asarray(state.speedbrake, float),
        )

    def trim_level(self, state: SimState, iterations: int = 60) -> SimState:
        """Straight-and-level trim at the state's (h, V, W): throttle and N_z such that
        T cos(alpha) = D and L + T sin(alpha) = W, wings level. Bisection on throttle."""
        lo = np.zeros(np.shape(state.time_s))
        hi = np.ones(np.shape(state.time_s))
        s = state._replace(bank_angle_rad=np.zeros_like(lo),
                           flight_path_angle_rad=np.zeros_like(lo))
        for _ in range(iterations):
            mid = 0.5 * (lo + hi)
            s = s._replace(throttle=mid)
            for _ in range(3):
                o = self.outputs(s)
                s = s._replace(load_factor=s.load_factor + 1.0 - o.normal_load_factor)
            o = self.outputs(s)
            excess = o.specific_excess_power_mps > 0
            hi = np.where(excess, mid, hi)
            lo = np.where(excess, lo, mid)
        return s

    # -- models ---------------------------------------------------------------------
    def _air(self, h, v, throttle, w):
        """(density, speed of sound, Mach, (aero coefficients, clamped), propulsion.thrust,
        aerodynamics.state_limits) at altitude h, true airspeed V, power level and weight:
        the lookups every evaluation at a state starts with, and its available load factors.

        The last result is remembered by the identity of its four arrays (states are never
        modified in place), so a step's end, the outputs of the state it makes and the next
        step's start share one set of lookups and limits.
        """
        memo = self._air_memo
        if memo is not None and all(a is b for a, b in zip(memo[0], (h, v, throttle, w),
                                                         strict=True)):
            return memo[1]
        ac = self.aircraft
        rho, sos = density_and_speed_of_sound(h)
        mach = v / sos
        coef, c_aero = ac.aero.fields(mach)
        thrust = propulsion.thrust(ac, h, mach, throttle, self.design.thrust_scale)
        qs = 0.5 * rho * v * v * self.wing_area_m2
        limits = aerodynamics.state_limits(ac, coef[1] * qs / w, thrust[0], w, coef[0] * qs)
        air = (rho, sos, mach, (coef, c_aero), thrust, limits)
        self._air_memo = ((h, v, throttle, w), air)
        return air

    def _rates(self, x, n, thr, sb, bank_cos_sin, air=None, thrust=None):
        """One RK4 stage: atmosphere -> propulsion -> aerodynamics -> equations of motion.

        ``x`` is (V, gamma, psi, h, W); the load factor is held within the available one
        at this stage (aerodynamics.state_limits: C_L never exceeds C_Lmax, the total normal
        load factor never n_max). ``air`` optionally gives the (density, speed of sound,
        Mach, coefficients, clamped) and ``thrust`` the propulsion.thrust result already
        evaluated at this point.
        """
        ac = self.aircraft
        v, gam, psi, h, w = x
        if air is None:
            rho, sos = density_and_speed_of_sound(h)
            mach = v / sos
            coef, c_aero = ac.aero.fields(mach)
        else:
            rho, sos, mach, coef, c_aero = air
        if thrust is None:
            t, fuel, c_prop = propulsion.thrust(ac, h, mach, thr, self.design.thrust_scale)
        else:
            t, fuel, c_prop = thrust
        qs = 0.5 * rho * v * v * self.wing_area_m2
        # (the negative structural limit only matters where N_z is negative)
        n_hi, n_lo, _ = aerodynamics.state_limits(ac, coef[1] * qs / w, t, w, coef[0] * qs,
                                                  need_min=bool(np.any(n < 0.0)))
        n = np.minimum(np.maximum(n, n_lo), n_hi)
        q = qs / self.wing_area_m2
        aero = aerodynamics.trim_coefficients(coef, c_aero, q, n, w, sb, self.wing_area_m2,
                                              t if ac.drag_on_normal_force else None,
                                              ac.drag_polar, mach)
        rates = derivatives(v, gam, psi, w, None, n, t, aero.drag_n, aero.angle_of_attack_rad,
                            fuel, bank_cos_sin=bank_cos_sin)
        return rates, c_aero | c_prop

    def step(self, state: SimState, cmd: Commands) -> SimState:
        """Advance every active aircraft by one step of ``dt_s`` under ``cmd``."""
        ac, d, dt = self.aircraft, self.design, self.dt_s
        cmd, rejected = controls.sanitize(cmd, lambda: self.hold_commands(state))
        v0, h0, w0 = state.true_airspeed_mps, state.altitude_m, state.weight_n
        rho0, sos0, mach0, (coef0, c_aero0), thrust0, limits0 = self._air(h0, v0, state.throttle,
                                                                          w0)
        n_hi, n_lo, lift_lim = limits0
        qs0 = 0.5 * rho0 * v0 * v0 * self.wing_area_m2
        p_max, _ = ac.roll_rate_max_rad_s.fields(state.load_factor, mach0)
        # g onset (commanded and limit) is a rate of the normal load factor, what the pilot
        # feels: per unit N_z it moves by 1 + T cos(alpha) / (C_L_alpha q S)
        per_nz = 1.0 + thrust0[0] * np.cos(state.load_factor * w0 / (coef0[0] * qs0)) / (
            coef0[0] * qs0)
        cmd = cmd._replace(normal_value=np.where(cmd.normal_mode == NORMAL_G_ONSET,
                                                 cmd.normal_value / per_nz, cmd.normal_value))
        inp = controls.step_inputs(
            cmd, state.bank_angle_rad, state.load_factor, state.throttle, state.speedbrake,
            p_max[0] * d.roll_rate_scale, ac.g_onset_max_per_s * d.g_onset_scale / per_nz,
            ac.spool_time_s * d.spool_time_scale, ac.speedbrake_time_s, n_hi, n_lo, lift_lim, dt,
        )
        # The inputs move linearly across the step: at its start, middle (RK4 stages 2 and
        # 3 share it) and end.
        u0 = (state.bank_angle_rad, state.load_factor, state.throttle, state.speedbrake)
        u1 = (inp.bank_angle_rad, inp.load_factor, inp.throttle, inp.speedbrake)
        um = tuple(a + 0.5 * (b - a) for a, b in zip(u0, u1, strict=True))
        trig = [(np.cos(u[0]), np.sin(u[0])) for u in (u0, um, u1)]

        x0 = (v0, state.flight_path_angle_rad, state.heading_rad, h0, w0)
        half = 0.5 * dt
        k1, c1 = self._rates(x0, *u0[1:], trig[0], air=(rho0, sos0, mach0, coef0, c_aero0),
                             thrust=thrust0)
        x = tuple(a + half * k for a, k in zip(x0, _fed_back(k1), strict=True))
        k2, c2 = self._rates(x, *um[1:], trig[1])
        x = tuple(a + half * k for a, k in zip(x0, _fed_back(k2), strict=True))
        k3, c3 = self._rates(x, *um[1:], trig[1])
        x = tuple(a + dt * k for a, k in zip(x0, _fed_back(k3), strict=True))
        k4, c4 = self._rates(x, *u1[1:], trig[2])
        sixth = dt / 6.0
        start = (v0, x0[1], x0[2], state.north_m, state.east_m, h0, w0)
        x1 = tuple(a + sixth * (p + 2.0 * (q + r) + s)
                   for a, p, q, r, s in zip(start, k1, k2, k3, k4, strict=True))
        v1, h1, w1 = x1[0], x1[5], x1[6]

        # The load factor state stays within the available one at the new (q, M).
        _, _, mach1, _, _, (n_hi1, n_lo1, _) = self._air(h1, v1, inp.throttle, w1)
        n1 = np.minimum(np.maximum(inp.load_factor, n_lo1), n_hi1)

        active = (np.asarray(state.flags) & FLAG_ENDED) == 0
        flags = inp.flags | controls.bits(rejected, FLAG_COMMAND_REJECTED)
        flags |= controls.bits(c1 | c2 | c3 | c4, FLAG_TABLE_CLAMPED)
        flags |= controls.bits(n1 != inp.load_factor, FLAG_LIFT_LIMITED)
        total = x1[0] + x1[1] + x1[2] + x1[3] + x1[4] + x1[5] + x1[6]
        flags |= controls.bits(mach1 >= ac.mach_max, FLAG_MACH_LIMIT | FLAG_ENDED)
        flags |= controls.bits(h1 <= 0.0, FLAG_GROUND | FLAG_ENDED)
        flags |= controls.bits((v1 < MIN_AIRSPEED_MPS) | ~np.isfinite(total),
                               FLAG_LOW_SPEED | FLAG_ENDED)
        # A step that ends a run is not taken: the state stays at its last valid values.
        take = active & ((flags & FLAG_ENDED) == 0)
        new = SimState(
            time_s=(state.step + 1) * dt, step=state.step + 1,
            true_airspeed_mps=v1, flight_path_angle_rad=x1[1], heading_rad=x1[2],
            north_m=x1[3], east_m=x1[4], altitude_m=h1, weight_n=w1,
            bank_angle_rad=inp.bank_angle_rad, load_factor=n1, throttle=inp.throttle,
            speedbrake=inp.speedbrake, roll_rate_rad_s=(inp.bank_angle_rad - u0[0]) / dt,
            load_factor_rate_per_s=(n1 - u0[1]) / dt, flags=flags,
        )
        if take.all():
            return new
        old = state._replace(roll_rate_rad_s=np.zeros_like(v0),
                             load_factor_rate_per_s=np.zeros_like(v0))
        fields = [np.where(take, a, b) for a, b in zip(new[:-1], old[:-1], strict=True)]
        return SimState(*fields, flags=np.where(active, flags, state.flags).astype(np.uint32))

    # -- derived quantities ---------------------------------------------------------
    def outputs(self, state: SimState) -> Outputs:
        """All derived quantities of ``state``."""
        ac = self.aircraft
        v, h, w, n = (state.true_airspeed_mps, state.altitude_m, state.weight_n,
                      state.load_factor)
        rho, _, mach, (coef, c_aero), (t, fuel, _), (n_hi, _, _) = self._air(
            h, v, state.throttle, w)
        q = 0.5 * rho * v**2
        aero = aerodynamics.trim_coefficients(coef, c_aero, q, n, w, state.speedbrake,
                                              self.wing_area_m2,
                                              t if ac.drag_on_normal_force else None,
                                              ac.drag_polar, mach)
        a, gam, phi = aero.angle_of_attack_rad, state.flight_path_angle_rad, state.bank_angle_rad
        theta = np.arcsin(np.clip(np.cos(a) * np.sin(gam) + np.sin(a) * np.cos(gam) * np.cos(phi),
                                  -1.0, 1.0))
        ps = v * (t * np.cos(a) - aero.drag_n) / w
        return Outputs(
            time_s=state.time_s, north_m=state.north_m, east_m=state.east_m, altitude_m=h,
            true_airspeed_mps=v,
            calibrated_airspeed_mps=calibrated_airspeed(mach, static_pressure_pa(h)),
            mach=mach, dynamic_pressure_pa=q, flight_path_angle_rad=gam,
            heading_rad=state.heading_rad, bank_angle_rad=phi,
            roll_rate_rad_s=state.roll_rate_rad_s, angle_of_attack_rad=a, pitch_angle_rad=theta,
            load_factor=n, normal_load_factor=n + t * np.sin(a) / w,
            load_factor_rate_per_s=state.load_factor_rate_per_s,
            load_factor_available=n_hi, lift_n=aero.lift_n, drag_n=aero.drag_n, thrust_n=t,
            weight_n=w, weight_rate_n_s=-fuel, specific_energy_m=h + v**2 / (2.0 * G0_MPS2),
            specific_excess_power_mps=ps, throttle=state.throttle, speedbrake=state.speedbrake,
            flags=state.flags,
        )


def _fed_back(k):
    """The rates of the state components the stage rates depend on: (V, gamma, psi, h, W)."""
    return k[0], k[1], k[2], k[5], k[6]


def end_reason(flags: int) -> str:
    """Text for the end flags of a state, or '' when it has not ended."""
    for bit, text in END_REASONS.items():
        if int(flags) & bit:
            return text
    return ""
