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

The step and the outputs are compiled kernels (agility_sim.jit) over a packed state, one
(16, N) float array (one aircraft: N = 1); the same kernel advances one aircraft or a
batch, aircraft by aircraft, so a batch equals its members flown one by one exactly.
SimState and Outputs are the numpy views of the packed arrays.
"""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np

from agility_sim.aerodynamics import fmax, fmin, trim_at
from agility_sim.aircraft import Aircraft
from agility_sim.atmosphere import PRESSURE, atmosphere, cas_at, cell, value
from agility_sim.controls import clip, finite_or, step_inputs
from agility_sim.eom import rates_at
from agility_sim.errors import InputRangeError
from agility_sim.jit import kernel, parallel_kernel
from agility_sim.model import (
    CL_MAX_SCALE,
    G_ONSET_MAX,
    G_ONSET_SCALE,
    MACH_MAX,
    N_MAX_SCALE,
    NORMAL_FORCE,
    POLAR,
    ROLL,
    ROLL_RATE_SCALE,
    SPEEDBRAKE_TIME,
    SPOOL_TIME,
    SPOOL_TIME_SCALE,
    THRUST_SCALE,
    WING_AREA,
    air_at,
    constant,
    model_data,
)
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
from agility_sim.tables import locate2, value2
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


# ---- the compiled step and outputs -------------------------------------------------------
# A packed state is a (16, N) float array, one row per SimState field (step and flags as
# exact floats); packed commands (7, N) in Commands order; a packed design (7, N), rows
# agility_sim.model.THRUST_SCALE .. N_MAX_SCALE (the wing area in m^2).
(_T, _STEP, _V, _GAMMA, _PSI, _NORTH, _EAST, _H, _W, _BANK, _N, _THROTTLE, _SPEEDBRAKE,
 _ROLL_RATE, _N_RATE, _FLAGS) = range(16)


@kernel
def _stage(model, tscale, area, clscale, nscale, v, gam, psi, h, w, n, thr, sb, cmu, smu):
    """One RK4 stage: atmosphere -> propulsion -> aerodynamics -> equations of motion, the
    load factor held within the available one at this stage. (7 rates, clamped)."""
    air = air_at(model, h, v, thr, w, tscale, area, n < 0.0, clscale, nscale)
    return _stage_at(model, air, area, v, gam, psi, h, w, n, sb, cmu, smu)


@kernel
def _stage_at(model, air, area, v, gam, psi, h, w, n, sb, cmu, smu):
    """:func:`_stage` with the air data (model.air_at) at its point given. The negative
    structural limit in them may be left out for N_z >= 0, where it never binds."""
    rho, _, mach, coef, t, fuel, clamped, limits = air
    n_hi, n_lo, _ = limits
    n = fmin(fmax(n, n_lo), n_hi)
    qs = 0.5 * rho * v * v * area
    q = qs / area
    alpha, _, _, _, drag, _ = trim_at(coef[0], coef[2], coef[3], coef[4], q, n, w, sb, area, t,
                                      constant(model, NORMAL_FORCE) != 0.0, model,
                                      int(model[POLAR]), mach, h)
    return rates_at(v, gam, psi, w, cmu, smu, n, t, drag, alpha, fuel), clamped


@kernel
def air_of(model, s, d, i):
    """The air data (model.air_at) of aircraft ``i`` of packed state ``s``: what a step
    starts from and the outputs are made of."""
    return air_at(model, s[_H, i], s[_V, i], s[_THROTTLE, i], s[_W, i], d[THRUST_SCALE, i],
                  d[WING_AREA, i], True, d[CL_MAX_SCALE, i], d[N_MAX_SCALE, i])


@kernel
def step_one(model, s, c, d, i, dt, out):
    """Advance aircraft ``i`` of packed state ``s`` under packed commands ``c``; write its
    new state into ``out``."""
    step_from(model, s, c, d, i, dt, out, air_of(model, s, d, i), bank_trig(s, i))


@kernel
def bank_trig(s, i):
    """(cos, sin) of the bank angle of aircraft ``i`` of packed state ``s``."""
    return np.cos(s[_BANK, i]), np.sin(s[_BANK, i])


@kernel
def step_from(model, s, c, d, i, dt, out, air0, trig0):
    """:func:`step_one` from the state's air data ``air0`` (:func:`air_of`) and bank cosine
    and sine ``trig0`` (:func:`bank_trig`); returns both of the new state (the step ends
    with them), so that a loop of steps and outputs evaluates each once."""
    tscale, area = d[THRUST_SCALE, i], d[WING_AREA, i]
    clscale, nscale = d[CL_MAX_SCALE, i], d[N_MAX_SCALE, i]
    v0, gam0, psi0, h0, w0 = s[_V, i], s[_GAMMA, i], s[_PSI, i], s[_H, i], s[_W, i]
    bank0, n0, thr0, sb0 = s[_BANK, i], s[_N, i], s[_THROTTLE, i], s[_SPEEDBRAKE, i]
    # non-finite command values are replaced by the ones that hold the present inputs
    roll_value, bad1 = finite_or(c[1, i], bank0)
    normal_value, bad2 = finite_or(c[3, i], n0)
    power_value, bad3 = finite_or(c[5, i], thr0)
    sb_cmd, bad4 = finite_or(c[6, i], sb0)
    rejected = bad1 or bad2 or bad3 or bad4

    rho0, _, mach0, coef0, t0, _, _, limits0 = air0
    n_hi, n_lo, lift_lim = limits0
    qs0 = 0.5 * rho0 * v0 * v0 * area
    o_roll = int(model[ROLL])
    cell, tx, ty, _ = locate2(model, o_roll, n0, mach0)
    p_max = value2(model, o_roll, 0, cell, tx, ty)
    # g onset (commanded and limit) is a rate of the normal load factor, what the pilot
    # feels: per unit N_z it moves by 1 + T cos(alpha) / (C_L_alpha q S)
    per_nz = 1.0 + t0 * np.cos(n0 * w0 / (coef0[0] * qs0)) / (coef0[0] * qs0)
    if c[2, i] == NORMAL_G_ONSET:
        normal_value = normal_value / per_nz
    bank1, n_in, thr1, sb1, flags = step_inputs(
        c[0, i], roll_value, c[2, i], normal_value, c[4, i], power_value, sb_cmd,
        bank0, n0, thr0, sb0, p_max * d[ROLL_RATE_SCALE, i],
        constant(model, G_ONSET_MAX) * d[G_ONSET_SCALE, i] / per_nz,
        constant(model, SPOOL_TIME) * d[SPOOL_TIME_SCALE, i], constant(model, SPEEDBRAKE_TIME),
        n_hi, n_lo, lift_lim, dt)
    # The inputs move linearly across the step: at its start, middle (RK4 stages 2 and 3
    # share it) and end.
    bank_m = bank0 + 0.5 * (bank1 - bank0)
    n_m = n0 + 0.5 * (n_in - n0)
    thr_m = thr0 + 0.5 * (thr1 - thr0)
    sb_m = sb0 + 0.5 * (sb1 - sb0)
    cm0, sm0 = trig0
    cmm, smm = np.cos(bank_m), np.sin(bank_m)
    cm1, sm1 = np.cos(bank1), np.sin(bank1)

    half = 0.5 * dt
    k1, c1 = _stage_at(model, air0, area, v0, gam0, psi0, h0, w0, n0, sb0, cm0, sm0)
    k2, c2 = _stage(model, tscale, area, clscale, nscale, v0 + half * k1[0],
                    gam0 + half * k1[1], psi0 + half * k1[2], h0 + half * k1[5],
                    w0 + half * k1[6], n_m, thr_m, sb_m, cmm, smm)
    k3, c3 = _stage(model, tscale, area, clscale, nscale, v0 + half * k2[0],
                    gam0 + half * k2[1], psi0 + half * k2[2], h0 + half * k2[5],
                    w0 + half * k2[6], n_m, thr_m, sb_m, cmm, smm)
    k4, c4 = _stage(model, tscale, area, clscale, nscale, v0 + dt * k3[0], gam0 + dt * k3[1],
                    psi0 + dt * k3[2], h0 + dt * k3[5], w0 + dt * k3[6], n_in, thr1, sb1,
                    cm1, sm1)
    sixth = dt / 6.0
    v1 = v0 + sixth * (k1[0] + 2.0 * (k2[0] + k3[0]) + k4[0])
    gam1 = gam0 + sixth * (k1[1] + 2.0 * (k2[1] + k3[1]) + k4[1])
    psi1 = psi0 + sixth * (k1[2] + 2.0 * (k2[2] + k3[2]) + k4[2])
    north1 = s[_NORTH, i] + sixth * (k1[3] + 2.0 * (k2[3] + k3[3]) + k4[3])
    east1 = s[_EAST, i] + sixth * (k1[4] + 2.0 * (k2[4] + k3[4]) + k4[4])
    h1 = h0 + sixth * (k1[5] + 2.0 * (k2[5] + k3[5]) + k4[5])
    w1 = w0 + sixth * (k1[6] + 2.0 * (k2[6] + k3[6]) + k4[6])

    # The load factor state stays within the available one at the new (q, M).
    air1 = air_at(model, h1, v1, thr1, w1, tscale, area, True, clscale, nscale)
    _, _, mach1, _, _, _, _, limits1 = air1
    n1 = fmin(fmax(n_in, limits1[1]), limits1[0])

    if rejected:
        flags |= FLAG_COMMAND_REJECTED
    if c1 or c2 or c3 or c4:
        flags |= FLAG_TABLE_CLAMPED
    if n1 != n_in:
        flags |= FLAG_LIFT_LIMITED
    total = v1 + gam1 + psi1 + north1 + east1 + h1 + w1
    if mach1 >= constant(model, MACH_MAX):
        flags |= FLAG_MACH_LIMIT | FLAG_ENDED
    if h1 <= 0.0:
        flags |= FLAG_GROUND | FLAG_ENDED
    if v1 < MIN_AIRSPEED_MPS or not np.isfinite(total):
        flags |= FLAG_LOW_SPEED | FLAG_ENDED
    old_flags = int(s[_FLAGS, i])
    if (old_flags & FLAG_ENDED) != 0:  # ended before: nothing moves, the flags stay
        for j in range(16):
            out[j, i] = s[j, i]
        out[_ROLL_RATE, i] = 0.0
        out[_N_RATE, i] = 0.0
        return air0, trig0
    if (flags & FLAG_ENDED) != 0:  # a step that ends a run is not taken
        for j in range(16):
            out[j, i] = s[j, i]
        out[_ROLL_RATE, i] = 0.0
        out[_N_RATE, i] = 0.0
        out[_FLAGS, i] = flags
        return air0, trig0
    out[_STEP, i] = s[_STEP, i] + 1.0
    out[_T, i] = (s[_STEP, i] + 1.0) * dt
    out[_V, i] = v1
    out[_GAMMA, i] = gam1
    out[_PSI, i] = psi1
    out[_NORTH, i] = north1
    out[_EAST, i] = east1
    out[_H, i] = h1
    out[_W, i] = w1
    out[_BANK, i] = bank1
    out[_N, i] = n1
    out[_THROTTLE, i] = thr1
    out[_SPEEDBRAKE, i] = sb1
    out[_ROLL_RATE, i] = (bank1 - bank0) / dt
    out[_N_RATE, i] = (n1 - n0) / dt
    out[_FLAGS, i] = flags
    return air1, (cm1, sm1)


@kernel
def step_packed(model, s, c, d, dt, out):
    """Advance every aircraft of packed state ``s`` by one step (see the module docstring)."""
    for i in range(s.shape[1]):
        step_one(model, s, c, d, i, dt, out)


@parallel_kernel
def step_packed_parallel(model, s, c, d, dt, out):
    """:func:`step_packed` over the machine's cores (aircraft are independent: the same
    numbers)."""
    for i in numba.prange(s.shape[1]):
        step_one(model, s, c, d, i, dt, out)


#: batches at least this large are stepped on all cores
PARALLEL_MIN_AIRCRAFT = 2048


N_OUTPUTS = 28


@kernel
def outputs_one(model, s, d, i, o):
    """Write the Outputs of aircraft ``i`` of packed state ``s`` into column ``i`` of
    ``o`` (28 rows in Outputs order)."""
    outputs_from(model, s, d, i, o, air_of(model, s, d, i))


@kernel
def outputs_from(model, s, d, i, o, air):
    """:func:`outputs_one` with the state's air data given (:func:`air_of`)."""
    area = d[WING_AREA, i]
    v, h, w, n = s[_V, i], s[_H, i], s[_W, i], s[_N, i]
    gam, phi, sb = s[_GAMMA, i], s[_BANK, i], s[_SPEEDBRAKE, i]
    rho, _, mach, coef, t, fuel, _, limits = air
    q = 0.5 * rho * (v * v)
    a, _, _, lift, drag, _ = trim_at(coef[0], coef[2], coef[3], coef[4], q, n, w, sb, area, t,
                                     constant(model, NORMAL_FORCE) != 0.0, model,
                                     int(model[POLAR]), mach, h)
    theta = np.arcsin(clip(np.cos(a) * np.sin(gam) + np.sin(a) * np.cos(gam) * np.cos(phi),
                           -1.0, 1.0))
    ps = v * (t * np.cos(a) - drag) / w
    j, f = cell(h)
    o[0, i] = s[_T, i]
    o[1, i] = s[_NORTH, i]
    o[2, i] = s[_EAST, i]
    o[3, i] = h
    o[4, i] = v
    o[5, i] = cas_at(mach, value(PRESSURE, j, f))
    o[6, i] = mach
    o[7, i] = q
    o[8, i] = gam
    o[9, i] = s[_PSI, i]
    o[10, i] = phi
    o[11, i] = s[_ROLL_RATE, i]
    o[12, i] = a
    o[13, i] = theta
    o[14, i] = n
    o[15, i] = n + t * np.sin(a) / w
    o[16, i] = s[_N_RATE, i]
    o[17, i] = limits[0]
    o[18, i] = lift
    o[19, i] = drag
    o[20, i] = t
    o[21, i] = w
    o[22, i] = -fuel
    o[23, i] = h + (v * v) / (2.0 * G0_MPS2)
    o[24, i] = ps
    o[25, i] = s[_THROTTLE, i]
    o[26, i] = sb
    o[27, i] = s[_FLAGS, i]


@kernel
def outputs_packed(model, s, d, o):
    """The Outputs of every aircraft of packed state ``s`` into ``o`` (28, N)."""
    for i in range(s.shape[1]):
        outputs_one(model, s, d, i, o)


def _pack(values, n: int) -> np.ndarray:
    """NamedTuple fields (arrays of one shape, or broadcastable) as one (k, n) float array."""
    try:
        packed = np.array(values, dtype=float)
    except ValueError:  # fields of different shapes: broadcast them
        packed = np.array(np.broadcast_arrays(*(np.asarray(v, float) for v in values)))
    return packed.reshape(len(values), n)


def _shape(value) -> tuple[int, ...]:
    """np.shape of a state field, without its cost for numpy values (one aircraft's
    fields are numpy scalars, a batch's arrays: both carry their shape)."""
    shape = getattr(value, "shape", None)
    return np.shape(value) if shape is None else shape


def _state_of(packed: np.ndarray, shape: tuple[int, ...]) -> SimState:
    """The SimState of a packed (16, N) array: row views for a batch; numpy scalars (0-d,
    like the arrays of one aircraft, and far quicker to make) for one aircraft."""
    if shape == ():
        rows = list(packed.flat)  # (16, 1): the flat iterator makes the scalars quickest
        rows[_STEP] = np.int64(rows[_STEP])
        rows[_FLAGS] = np.uint32(rows[_FLAGS])
    else:
        rows = [packed[k].reshape(shape) for k in range(16)]
        rows[_STEP] = rows[_STEP].astype(np.int64)
        rows[_FLAGS] = rows[_FLAGS].astype(np.uint32)
    return SimState._make(rows)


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
        self.model = model_data(aircraft)
        self._designs: dict[tuple[int, ...], np.ndarray] = {}
        #: (state, its packed form) of the last state made here, (commands, packed)
        self._last_state: tuple[SimState, np.ndarray] | None = None
        self._last_cmd: tuple[Commands, np.ndarray] | None = None

    # -- packing for the kernels ----------------------------------------------------------
    def packed_design(self, shape: tuple[int, ...]) -> np.ndarray:
        """The design as the kernels take it, (7, N) for states of ``shape``."""
        d = self._designs.get(shape)
        if d is None:
            n = int(np.prod(shape))
            rows = (self.design.thrust_scale, self.wing_area_m2, self.design.roll_rate_scale,
                    self.design.g_onset_scale, self.design.spool_time_scale,
                    self.design.cl_max_scale, self.design.n_max_scale)
            d = np.ascontiguousarray(np.array(
                [np.broadcast_to(np.asarray(r, dtype=float), shape) for r in rows]
            ).reshape(len(rows), n))
            self._designs[shape] = d
        return d

    def packed_state(self, state: SimState) -> np.ndarray:
        """``state`` as one (16, N) float array (the last state made here is not packed
        again: states are values)."""
        last = self._last_state
        if last is not None and last[0] is state:
            return last[1]
        return _pack(state, int(np.size(state.time_s)))

    def state_of(self, packed: np.ndarray, shape: tuple[int, ...]) -> SimState:
        """The SimState of a packed (16, N) array, remembered as the last made here."""
        state = _state_of(packed, shape)
        self._last_state = (state, packed)
        return state

    def _packed_commands(self, cmd: Commands, n: int) -> np.ndarray:
        last = self._last_cmd
        if last is not None and last[0] is cmd:
            return last[1]
        packed = _pack(cmd, n)
        self._last_cmd = (cmd, packed)
        return packed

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

    # -- the step -----------------------------------------------------------------------
    def step(self, state: SimState, cmd: Commands) -> SimState:
        """Advance every active aircraft by one step of ``dt_s`` under ``cmd``."""
        shape = _shape(state.time_s)
        s = self.packed_state(state)
        n = s.shape[1]
        out = np.empty(s.shape)
        kernel = step_packed_parallel if n >= PARALLEL_MIN_AIRCRAFT else step_packed
        kernel(self.model, s, self._packed_commands(cmd, n), self.packed_design(shape),
               self.dt_s, out)
        return self.state_of(out, shape)

    # -- derived quantities ---------------------------------------------------------
    def outputs(self, state: SimState) -> Outputs:
        """All derived quantities of ``state``."""
        shape = _shape(state.time_s)
        s = self.packed_state(state)
        o = np.empty((N_OUTPUTS, s.shape[1]))
        outputs_packed(self.model, s, self.packed_design(shape), o)
        return outputs_of(o, shape)


def outputs_of(packed: np.ndarray, shape: tuple[int, ...]) -> Outputs:
    """The Outputs of a packed (28, N) array (numpy scalars for one aircraft)."""
    if shape == ():
        rows = list(packed.flat)
        rows[27] = np.uint32(rows[27])
    else:
        rows = [packed[k].reshape(shape) for k in range(N_OUTPUTS)]
        rows[27] = rows[27].astype(np.uint32)
    return Outputs._make(rows)


def end_reason(flags: int) -> str:
    """Text for the end flags of a state, or '' when it has not ended."""
    for bit, text in END_REASONS.items():
        if int(flags) & bit:
            return text
    return ""
