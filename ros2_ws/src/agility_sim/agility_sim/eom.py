"""3-DOF point-mass equations of motion in wind axes over a flat, non-rotating Earth.

    dV/dt     = g (T cos(alpha) - D) / W - g sin(gamma)
    dgamma/dt = g (n_N cos(mu) - cos(gamma)) / V
    dpsi/dt   = g n_N sin(mu) / (V cos(gamma))
    dN/dt = V cos(gamma) cos(psi),  dE/dt = V cos(gamma) sin(psi),  dh/dt = V sin(gamma)
    dW/dt = -(fuel weight flow)

n_N = (L + T sin(alpha)) / W is the total normal force over weight (N_z = L/W plus the
thrust's normal component), mu the bank about the velocity vector. No wind. psi is the
heading (track), unwrapped; gamma may pass 90 deg (loops).
"""

from __future__ import annotations

import math

import numpy as np

from agility_sim.aerodynamics import fmax
from agility_sim.jit import flat_broadcast, kernel
from agility_sim.units import G0_MPS2

_COS_GAMMA_MIN = 1e-9


@kernel
def rates_at(v_mps, gamma_rad, psi_rad, weight_n, cos_bank, sin_bank, load_factor, thrust_n,
             drag_n, alpha_rad, fuel_weight_flow_n_s):
    """The time derivatives (V, gamma, psi, north, east, h, W) at one point, the bank given
    by its cosine and sine (the integrator shares them between RK4 stages)."""
    g = G0_MPS2
    cg = np.cos(gamma_rad)
    sg = np.sin(gamma_rad)
    cg_safe = math.copysign(fmax(abs(cg), _COS_GAMMA_MIN), cg)
    g_over_w = g / weight_n
    v_dot = g_over_w * (thrust_n * np.cos(alpha_rad) - drag_n) - g * sg
    n_total = load_factor + thrust_n * np.sin(alpha_rad) / weight_n
    g_over_v = g / v_mps
    gamma_dot = g_over_v * (n_total * cos_bank - cg)
    psi_dot = g_over_v * n_total * sin_bank / cg_safe
    horiz = v_mps * cg
    return (v_dot, gamma_dot, psi_dot, horiz * np.cos(psi_rad), horiz * np.sin(psi_rad),
            v_mps * sg, -fuel_weight_flow_n_s)


@kernel
def _rates(x, out):
    for i in range(x.shape[1]):
        r = rates_at(x[0, i], x[1, i], x[2, i], x[3, i], x[4, i], x[5, i], x[6, i], x[7, i],
                     x[8, i], x[9, i], x[10, i])
        for k in range(7):
            out[k, i] = r[k]


def derivatives(v_mps, gamma_rad, psi_rad, weight_n, bank_rad, load_factor,
                thrust_n, drag_n, alpha_rad, fuel_weight_flow_n_s, *, bank_cos_sin=None):
    """Time derivatives (V, gamma, psi, north, east, h, W); ``load_factor`` is N_z = L/W.

    ``bank_cos_sin`` optionally gives (cos(mu), sin(mu)) already computed; ``bank_rad`` is
    then unused.
    """
    cmu, smu = (np.cos(bank_rad), np.sin(bank_rad)) if bank_cos_sin is None else bank_cos_sin
    shape, flat = flat_broadcast(v_mps, gamma_rad, psi_rad, weight_n, cmu, smu, load_factor,
                                 thrust_n, drag_n, alpha_rad, fuel_weight_flow_n_s)
    x = np.stack(flat)
    out = np.empty((7, x.shape[1]))
    _rates(x, out)
    return tuple(row.reshape(shape) for row in out)
