"""Unit conversions, used only at the edges (aircraft files, printing, plotting)."""

from __future__ import annotations

import math

G0_MPS2 = 9.80665  #: standard gravity [m/s^2]
FT_M = 0.3048  #: one foot [m]
LBF_N = 4.4482216152605  #: one pound-force [N]
LB_KG = 0.45359237  #: one pound-mass [kg]
NMI_M = 1852.0  #: one nautical mile [m]
KT_MPS = NMI_M / 3600.0  #: one knot [m/s]
SLUG_KG = LB_KG * G0_MPS2 / FT_M  #: one slug [kg]
PSF_PA = LBF_N / FT_M**2  #: one lbf/ft^2 [Pa]
DEG_RAD = math.pi / 180.0  #: one degree [rad]

#: Conversion factors from named units to SI, for aircraft files.
TO_SI: dict[str, float] = {
    "m": 1.0,
    "ft": FT_M,
    "m2": 1.0,
    "ft2": FT_M**2,
    "N": 1.0,
    "lbf": LBF_N,
    "kN": 1000.0,
    "rad": 1.0,
    "deg": DEG_RAD,
    "per_rad": 1.0,
    "per_deg": 1.0 / DEG_RAD,
    "rad_s": 1.0,
    "deg_s": DEG_RAD,
    "s": 1.0,
    "per_s": 1.0,
    "g_s": 1.0,
    "-": 1.0,
    "kg_s": 1.0,
    "lb_h": LB_KG / 3600.0,
    "per_h": 1.0 / 3600.0,
}

#: The physical kind of each named unit: an aircraft-file field accepts only units of its
#: kind (see agility_sim.aircraft.FIELD_KINDS).
UNIT_KINDS: dict[str, str] = {
    "m": "length", "ft": "length",
    "m2": "area", "ft2": "area",
    "N": "force", "lbf": "force", "kN": "force",
    "rad": "angle", "deg": "angle",
    "per_rad": "per angle", "per_deg": "per angle",
    "rad_s": "angular rate", "deg_s": "angular rate",
    "s": "time",
    "per_s": "rate", "per_h": "rate", "g_s": "rate",
    "-": "dimensionless",
    "kg_s": "mass flow", "lb_h": "mass flow",
}


def ft(x_m):
    """Metres to feet."""
    return x_m / FT_M


def kt(x_mps):
    """Metres per second to knots."""
    return x_mps / KT_MPS


def deg(x_rad):
    """Radians to degrees."""
    return x_rad / DEG_RAD


def lbf(x_n):
    """Newtons to pounds-force."""
    return x_n / LBF_N
