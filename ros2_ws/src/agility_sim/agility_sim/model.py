"""The aircraft model as the compiled kernels take it, and the kernels of a state.

:func:`model_data` packs an Aircraft into one flat float array of tables and constants;
:func:`air_at` is what every evaluation at a state starts with (atmosphere, Mach, aero
coefficients, thrust, the available load factors), for the step and the outputs alike.
"""

from __future__ import annotations

import numpy as np

from agility_sim.aerodynamics import state_limits_at
from agility_sim.aircraft import Aircraft
from agility_sim.atmosphere import density_and_speed_of_sound_at
from agility_sim.jit import inline, kernel
from agility_sim.propulsion import thrust_at
from agility_sim.tables import locate1, locate2, value1, value2

# the model blob: [offsets of the aero, thrust and roll-rate tables, of the constants, of
# the optional tabulated drag polar and of the optional C_Lmax(altitude, Mach) table (-1:
# none), the packed tables (agility_sim.tables) and the constants]
AERO, THRUST, ROLL, CONSTANTS, POLAR, CL_MAX = range(6)
# indices of the constants
N_MAX, N_MIN, MACH_MAX, TSFC_MAX, TSFC_MIL, G_ONSET_MAX, SPOOL_TIME, SPEEDBRAKE_TIME, \
    NORMAL_FORCE = range(9)
# rows of a packed design (Simulation): per aircraft
THRUST_SCALE, WING_AREA, ROLL_RATE_SCALE, G_ONSET_SCALE, SPOOL_TIME_SCALE, CL_MAX_SCALE, \
    N_MAX_SCALE = range(7)


def model_data(ac: Aircraft) -> np.ndarray:
    """``ac`` as one flat float array (the model blob) for the kernels."""
    constants = np.array([ac.load_factor_max, ac.load_factor_min, ac.mach_max,
                          ac.tsfc_max_per_s, ac.tsfc_mil_per_s, ac.g_onset_max_per_s,
                          ac.spool_time_s, ac.speedbrake_time_s,
                          1.0 if ac.drag_on_normal_force else 0.0])
    parts = [ac.aero.blob, ac.thrust_n.blob, ac.roll_rate_max_rad_s.blob, constants]
    optional = [t.blob if t is not None else None for t in (ac.drag_polar, ac.cl_max_altitude)]
    head = len(parts) + len(optional)
    offsets = []
    at = head
    for p in parts + optional:
        offsets.append(-1 if p is None else at)
        at += 0 if p is None else p.size
    present = [p for p in parts + optional if p is not None]
    return np.ascontiguousarray(np.concatenate([np.array(offsets, dtype=float), *present]))


@inline
def constant(model, k):
    """Constant ``k`` (N_MAX ... NORMAL_FORCE) of the model blob."""
    return model[int(model[CONSTANTS]) + k]


@inline
def aero_at(model, mach):
    """(C_L_alpha, C_Lmax, C_D0, K, C_D,SB, clamped) at ``mach``."""
    o = int(model[AERO])
    i, t, clamped = locate1(model, o, mach)
    return (value1(model, o, 0, i, t), value1(model, o, 1, i, t), value1(model, o, 2, i, t),
            value1(model, o, 3, i, t), value1(model, o, 4, i, t), clamped)


@kernel
def air_at(model, altitude_m, v_mps, throttle, weight_n, thrust_scale, wing_area_m2,
           need_min, cl_max_scale, n_max_scale):
    """(rho, speed of sound, Mach, (C_L_alpha, C_Lmax, C_D0, K, C_D,SB), thrust, fuel flow,
    clamped, (n_max, n_min, lift-limited)) at a state: the available N_z from
    aerodynamics.state_limits_at with q S = 0.5 rho V V S, the model's C_Lmax (at the
    altitude too where it has the table) and n_max times the design's scales (a scale of 1
    changes no bit)."""
    rho, sos = density_and_speed_of_sound_at(altitude_m)
    mach = v_mps / sos
    cla, clmax0, cd0, k, cdsb, c_aero = aero_at(model, mach)
    o_cl = int(model[CL_MAX])
    if o_cl >= 0:  # C_Lmax against altitude and Mach
        cell, tx, ty, c_cl = locate2(model, o_cl, altitude_m, mach)
        clmax0 = value2(model, o_cl, 0, cell, tx, ty)
        c_aero = c_aero or c_cl
    clmax = clmax0 * cl_max_scale
    t, fuel, c_prop = thrust_at(model, int(model[THRUST]), constant(model, TSFC_MIL),
                                constant(model, TSFC_MAX), altitude_m, mach, throttle,
                                thrust_scale)
    qs = 0.5 * rho * v_mps * v_mps * wing_area_m2
    limits = state_limits_at(constant(model, N_MAX) * n_max_scale, constant(model, N_MIN),
                             clmax * qs / weight_n, t, weight_n, cla * qs, need_min)
    return rho, sos, mach, (cla, clmax, cd0, k, cdsb), t, fuel, c_aero or c_prop, limits
