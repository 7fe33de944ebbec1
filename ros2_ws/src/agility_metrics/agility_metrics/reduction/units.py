"""Units a channel map may name, as affine conversions to SI: ``si = raw * scale + offset``.

Conversion happens once, when a channel is loaded; everything after works in SI (m, s,
m/s, rad, rad/s, N, Pa, K). Names are case-sensitive where case carries meaning (``K``,
``N``, ``Pa``); the common spellings of each unit are accepted.
"""

from __future__ import annotations

from typing import NamedTuple

from agility_sim.units import DEG_RAD, FT_M, KT_MPS, LB_KG, LBF_N, NMI_M, PSF_PA
from agility_sim.units import G0_MPS2 as _G0

from agility_metrics.reduction.errors import ChannelMapError


class Unit(NamedTuple):
    """An affine conversion to SI and the SI unit it yields."""

    scale: float
    offset: float
    si: str


_TABLE: dict[str, Unit] = {}


def _add(names: str, scale: float, si: str, offset: float = 0.0) -> None:
    for name in names.split():
        _TABLE[name] = Unit(scale, offset, si)


# length
_add("m meter meters metre metres", 1.0, "m")
_add("km", 1000.0, "m")
_add("ft feet foot", FT_M, "m")
_add("kft", 1000.0 * FT_M, "m")
_add("nmi NM nm", NMI_M, "m")
# speed
_add("m/s mps m_s", 1.0, "m/s")
_add("ft/s fps ft_s", FT_M, "m/s")
_add("kt kts knot knots KTAS KCAS KEAS kn", KT_MPS, "m/s")
_add("km/h kph", 1000.0 / 3600.0, "m/s")
_add("mph", 1609.344 / 3600.0, "m/s")
_add("ft/min fpm", FT_M / 60.0, "m/s")
# acceleration and load factor (load factors are dimensionless in SI here: g units)
_add("g G", 1.0, "-")
_add("m/s^2 m/s2 mps2", 1.0, "m/s^2")
_add("ft/s^2 ft/s2", FT_M, "m/s^2")
# angles and rates
_add("rad radian radians", 1.0, "rad")
_add("deg degree degrees", DEG_RAD, "rad")
_add("rad/s rad_s rps", 1.0, "rad/s")
_add("deg/s deg_s dps", DEG_RAD, "rad/s")
# time
_add("s sec second seconds", 1.0, "s")
_add("ms", 1e-3, "s")
_add("us", 1e-6, "s")
_add("ns", 1e-9, "s")
_add("min", 60.0, "s")
_add("h hr", 3600.0, "s")
# force and weight
_add("N newton", 1.0, "N")
_add("kN", 1000.0, "N")
_add("lbf lb lbs", LBF_N, "N")
_add("kgf", _G0, "N")
_add("kg", _G0, "N")  # a mass channel feeding a weight channel
_add("N/s", 1.0, "N/s")
_add("lbf/s lb/s", LBF_N, "N/s")
_add("lb/h lb/hr pph", LB_KG * _G0 / 3600.0, "N/s")  # fuel flow as weight rate magnitude
_add("kg/s", _G0, "N/s")
# pressure
_add("Pa", 1.0, "Pa")
_add("hPa mbar", 100.0, "Pa")
_add("kPa", 1000.0, "Pa")
_add("psf lbf/ft^2 lb/ft2", PSF_PA, "Pa")
_add("psi", 6894.757293168, "Pa")
_add("inHg", 3386.389, "Pa")
# temperature
_add("K", 1.0, "K")
_add("degC C", 1.0, "K", 273.15)
_add("degF F", 5.0 / 9.0, "K", 273.15 - 32.0 * 5.0 / 9.0)
# dimensionless
_add("- 1 none ratio mach Mach fraction", 1.0, "-")
_add("% percent pct", 0.01, "-")
_add("1/s per_s", 1.0, "1/s")
_add("g/s g_s", 1.0, "1/s")


def unit(name: str, where: str = "units") -> Unit:
    """The conversion of unit ``name``; ChannelMapError names ``where`` if it is unknown."""
    try:
        return _TABLE[str(name).strip()]
    except KeyError:
        known = ", ".join(sorted(_TABLE))
        raise ChannelMapError(f"{where}: unknown unit {name!r}; known: {known}") from None


def known_units() -> list[str]:
    """Every unit name a channel map may use."""
    return sorted(_TABLE)
