"""Trimmed aerodynamics: linear C_L(alpha), parabolic polar, speed brake, lift limit.

The simulator's load-factor state is the thesis's N_z = L/W (wind axes). Thrust acts along
the body axis at alpha, so the total normal force that turns the flight path is
N = L + T sin(alpha) (agility_sim.eom). The lift limit holds L <= C_Lmax q S; the
structural limit n_max holds the total normal load factor N/W, what the airframe and the
pilot feel (:func:`state_limits`).

The polar is C_D = C_D0 + K C^2 + C_D,SB * speedbrake, where C is the lift coefficient
C_L = L/(q S) (``induced_drag_basis: lift``, the physical default) or the normal-force
coefficient C_N = N/(q S) (``normal_force``: the thrust's normal component costs induced
drag as if it were lift). The F-99A uses ``normal_force``: it is the reading of the
thesis's trajectory code under which its maximum-g turns both pull about 0.7 g more than
q S C_Lmax / W (docs/metrics.md §4.1; docs/f99a.md) *and* decelerate faster than the point bleed
rates of Tables 20-22.

Point performance (agility_metrics.point) is stated in the total normal load factor N/W:
:func:`trim_normal` solves the lift that, with T sin(alpha), gives it.

The ``*_at`` functions are the compiled kernels (one point, floats); the others apply them
over numpy arrays.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from agility_sim.aircraft import Aircraft
from agility_sim.jit import flat_broadcast, inline, kernel
from agility_sim.tables import locate3, value3

_NEWTON_STEPS = 4


class AeroState(NamedTuple):
    """Aerodynamic forces at a trimmed condition (SI)."""

    angle_of_attack_rad: np.ndarray
    lift_coefficient: np.ndarray
    drag_coefficient: np.ndarray
    lift_n: np.ndarray
    drag_n: np.ndarray
    table_clamped: np.ndarray


def limits_from_lift(ac: Aircraft, lift_load_factor, n_max_scale=1.0):
    """Available (max, min) load factor and whether the max is lift-limited, from the
    lift-limited load factor C_Lmax q S / W: min(n_max, it) and max(n_min, -it), n_max
    the aircraft's times ``n_max_scale`` (per point; n_min is not scaled)."""
    n_struct = ac.load_factor_max * np.asarray(n_max_scale, dtype=float)
    n_max = np.minimum(n_struct, lift_load_factor)
    n_min = np.maximum(ac.load_factor_min, -lift_load_factor)
    return n_max, n_min, lift_load_factor < n_struct


@inline
def fmax(a, b):
    """np.maximum of two floats: NaN if either is NaN."""
    return a if (a >= b or a != a) else b


@inline
def fmin(a, b):
    """np.minimum of two floats: NaN if either is NaN."""
    return a if (a <= b or a != a) else b


@inline
def lift_for_normal_at(normal_load_factor, thrust_over_weight, alpha_per_load_factor,
                       newton_steps):
    """:func:`lift_for_normal` at one point."""
    tw, b = thrust_over_weight, alpha_per_load_factor
    n = normal_load_factor / (1.0 + tw * b)
    for _ in range(newton_steps):
        bn = b * n
        n = n - (n + tw * np.sin(bn) - normal_load_factor) / (1.0 + tw * b * np.cos(bn))
    return n


@kernel
def _lift_for_normal(normal, tw, b, steps, out):
    for i in range(out.size):
        out[i] = lift_for_normal_at(normal[i], tw[i], b[i], steps)


def lift_for_normal(normal_load_factor, thrust_over_weight, alpha_per_load_factor,
                    newton_steps: int = 1):
    """The N_z = L/W whose total normal load factor N_z + (T/W) sin(b N_z) is the given
    one, b = W / (C_L_alpha q S) the angle of attack per unit N_z.

    A small-angle start and ``newton_steps`` Newton steps. Every iterate approaches the root
    from inside (|sin x| < |x|, and the function is concave for positive N_z, convex for
    negative), so as a limit the result never lets the normal load factor pass it; after
    one step it is short by about (T/W) alpha^5 / 36 (~2e-6 g at alpha = 20 deg,
    T/W = 1.5), after four converged to rounding.
    """
    shape, (n, tw, b) = flat_broadcast(normal_load_factor, thrust_over_weight,
                                       alpha_per_load_factor)
    out = np.empty(n.size)
    _lift_for_normal(n, tw, b, int(newton_steps), out)
    return out.reshape(shape)


@inline
def state_limits_at(load_factor_max, load_factor_min, lift_load_factor, thrust_n, weight_n,
                    cla_qs_n, need_min):
    """:func:`state_limits` at one point, with the aircraft's structural limits."""
    tw, b = thrust_n / weight_n, weight_n / cla_qs_n
    struct_hi = lift_for_normal_at(load_factor_max, tw, b, 1)
    n_max = fmin(struct_hi, lift_load_factor)
    n_min = -lift_load_factor
    if need_min:
        n_min = fmax(lift_for_normal_at(load_factor_min, tw, b, 1), n_min)
    return n_max, n_min, lift_load_factor < struct_hi


@kernel
def _state_limits(n_hi, n_lo, lift, t, w, cla_qs, need_min, out):
    for i in range(lift.size):
        out[0, i], out[1, i], lim = state_limits_at(n_hi, n_lo, lift[i], t[i], w[i], cla_qs[i],
                                                    need_min)
        out[2, i] = lim


def state_limits(ac: Aircraft, lift_load_factor, thrust_n, weight_n, cla_qs_n,
                 need_min: bool = True):
    """The simulator's available (max, min) N_z = L/W and whether the max is lift-limited.

    The lift limit is on L: |N_z| <= C_Lmax q S / W (``lift_load_factor``). The structural
    limits n_max and n_min are on the total normal load factor (L + T sin(alpha))/W, what
    the airframe and the pilot feel: N_z <= the L/W at which it reaches n_max
    (:func:`lift_for_normal`; ``cla_qs_n`` = C_L_alpha q S [N/rad]). ``need_min=False``
    skips the negative structural limit (n_min is then just -C_Lmax q S / W).
    """
    shape, (lift, t, w, cla) = flat_broadcast(lift_load_factor, thrust_n, weight_n, cla_qs_n)
    out = np.empty((3, lift.size))
    _state_limits(ac.load_factor_max, ac.load_factor_min, lift, t, w, cla, bool(need_min), out)
    return out[0].reshape(shape), out[1].reshape(shape), out[2].reshape(shape) != 0.0


def load_factor_limits(ac: Aircraft, altitude_m, dynamic_pressure_pa, mach, weight_n,
                       wing_area_m2, cl_max_scale=1.0, n_max_scale=1.0):
    """The energy-maneuverability available load factor n_i = min(n_max, C_Lmax q S / W)
    (and its negative counterpart) and whether each is lift-limited: thrust's normal
    component left out, as in the thesis's point metrics (agility_metrics.point). C_Lmax
    (at the altitude and Mach) and n_max are the aircraft's times the (per-point) scales,
    as the core's Design."""
    clmax = ac.cl_max(altitude_m, mach)[0] * np.asarray(cl_max_scale, dtype=float)
    return limits_from_lift(ac, clmax * dynamic_pressure_pa * wing_area_m2 / weight_n,
                            n_max_scale)


@kernel
def trim_at(cla, cd0, k, cdsb, dynamic_pressure_pa, load_factor, weight_n, speedbrake,
            wing_area_m2, thrust_n, normal_force, polar, polar_at, mach, altitude_m):
    """(alpha, C_L, C_D, lift, drag, polar clamped) at one point (:func:`trim_coefficients`);
    ``normal_force``: the polar is on C_N (``thrust_n`` used), else on C_L. ``polar_at``
    >= 0: a tabulated clean polar C_D(|C|, Mach) (per altitude where it has layers),
    packed at ``polar[polar_at:]`` (agility_sim.tables.LayeredTable2D), replaces
    C_D0 + K C^2, looked up at ``mach`` and ``altitude_m``."""
    qs = dynamic_pressure_pa * wing_area_m2
    cl = load_factor * weight_n / qs
    alpha = cl / cla
    c = cl + thrust_n * np.sin(alpha) / qs if normal_force else cl
    clamped = False
    if polar_at < 0:
        cd = cd0 + k * (c * c) + cdsb * speedbrake
    else:
        i, tw, cell, tx, ty, clamped = locate3(polar, polar_at, altitude_m, abs(c), mach)
        cd = value3(polar, polar_at, i, tw, cell, tx, ty) + cdsb * speedbrake
    return alpha, cl, cd, qs * cl, qs * cd, clamped


@kernel
def _trim(coef, q, n, w, sb, s, t, normal_force, polar, polar_at, mach, h, out, clamped):
    for i in range(q.size):
        (out[0, i], out[1, i], out[2, i], out[3, i], out[4, i],
         clamped[i]) = trim_at(coef[0, i], coef[2, i], coef[3, i], coef[4, i], q[i], n[i], w[i],
                               sb[i], s[i], t[i], normal_force, polar, polar_at, mach[i], h[i])


_NO_POLAR = np.zeros(1)


def trim_coefficients(coefficients, clamped, dynamic_pressure_pa, load_factor, weight_n,
                      speedbrake, wing_area_m2, thrust_n=None, polar=None,
                      mach=None, altitude_m=None) -> AeroState:
    """Lift L = N_z W, alpha from the linear lift curve, drag from the parabolic polar, with
    the AERO_FIELDS coefficients at the Mach already looked up. ``thrust_n`` given means the
    polar is on the normal-force coefficient C_N (pass it when the aircraft's basis is
    normal_force). ``polar`` (the aircraft's ``drag_polar``, a table of C_D against |C| and
    Mach, per altitude where it has layers) replaces C_D0 + K C^2 when given, looked up at
    ``mach`` and ``altitude_m``."""
    normal_force = thrust_n is not None
    if polar is not None and polar.w is not None and altitude_m is None:
        raise ValueError("a drag polar with altitude layers needs altitude_m")
    shape, flat = flat_broadcast(*coefficients, dynamic_pressure_pa, load_factor, weight_n,
                                 speedbrake, wing_area_m2, 0.0 if thrust_n is None else thrust_n,
                                 0.0 if mach is None else mach,
                                 0.0 if altitude_m is None else altitude_m)
    coef = np.stack(flat[:5])
    out = np.empty((5, coef.shape[1]))
    polar_clamped = np.zeros(coef.shape[1], dtype=bool)
    blob, at = (_NO_POLAR, -1) if polar is None else (polar.blob, 0)
    _trim(coef, *flat[5:11], normal_force, blob, at, flat[11], flat[12], out, polar_clamped)
    alpha, cl, cd, lift, drag = (row.reshape(shape) for row in out)
    if polar is not None:
        clamped = clamped | polar_clamped.reshape(shape)
    return AeroState(alpha, cl, cd, lift, drag, clamped)


def trim_normal(ac: Aircraft, altitude_m, dynamic_pressure_pa, mach, normal_load_factor,
                weight_n, speedbrake, wing_area_m2, thrust_n) -> AeroState:
    """:func:`trim_coefficients` at a total normal load factor (L + T sin(alpha))/W: the N_z
    for it by :func:`lift_for_normal`, converged; the aircraft's polar basis applied."""
    coefficients, clamped = ac.aero.fields(mach)
    cla_qs = coefficients[0] * dynamic_pressure_pa * wing_area_m2
    lift_factor = lift_for_normal(normal_load_factor, thrust_n / weight_n, weight_n / cla_qs,
                                  _NEWTON_STEPS)
    return trim_coefficients(coefficients, clamped, dynamic_pressure_pa, lift_factor, weight_n,
                             speedbrake, wing_area_m2,
                             thrust_n if ac.drag_on_normal_force else None,
                             ac.drag_polar, mach, altitude_m)
