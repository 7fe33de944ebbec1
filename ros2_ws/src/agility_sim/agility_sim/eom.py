"""3-DOF point-mass equations of motion in wind axes over a flat, non-rotating Earth.

    dV/dt     = g (T cos(alpha) - D) / W - g sin(gamma)
    dgamma/dt = g (n_N cos(mu) - cos(gamma)) / V
    dpsi/dt   = g n_N sin(mu) / (V cos(gamma))
    dN/dt = V cos(gamma) cos(psi),  dE/dt = V cos(gamma) sin(psi),  dh/dt = V sin(gamma)
    dW/dt = -(fuel weight flow)

n_N = (L + T sin(alpha)) / W is the total normal force over weight (N_z = L/W plus the
thrust's normal component), mu the bank about the velocity vector. No wind. psi is the heading (track), unwrapped; gamma may pass 90 deg (loops).
"""

from __future__ import annotations

import numpy as np

from agility_sim.units import G0_MPS2

_COS_GAMMA_MIN = 1e-9


def derivatives(v_mps, gamma_rad, psi_rad, weight_n, bank_rad, load_factor,
                thrust_n, drag_n, alpha_rad, fuel_weight_flow_n_s):
    """Time derivatives (V, gamma, psi, north, east, h, W); ``load_factor`` is N_z = L/W."""
    g = G0_MPS2
    cg = np.cos(gamma_rad)
    sg = np.sin(gamma_rad)
    cg_safe = np.where(np.abs(cg) < _COS_GAMMA_MIN, np.copysign(_COS_GAMMA_MIN, cg), cg)
    v_dot = g * (thrust_n * np.cos(alpha_rad) - drag_n) / weight_n - g * sg
    n_total = load_factor + thrust_n * np.sin(alpha_rad) / weight_n
    gamma_dot = g * (n_total * np.cos(bank_rad) - cg) / v_mps
    psi_dot = g * n_total * np.sin(bank_rad) / (v_mps * cg_safe)
    horiz = v_mps * cg
    return (v_dot, gamma_dot, psi_dot, horiz * np.cos(psi_rad), horiz * np.sin(psi_rad),
            v_mps * sg, -fuel_weight_flow_n_s)
