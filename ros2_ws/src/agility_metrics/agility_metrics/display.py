"""SI to display units: the one conversion table of the project's human-readable output.

Everything inside is SI; what a person reads (printed tables, reports, chart axes, the
thesis comparison) is in the thesis's units: ft, deg, kt, lb/ft^2. A value is multiplied by
the factor of its SI unit, and a metric is shown with the display name and unit of its
registry row (:mod:`agility_metrics.metrics.registry`), so that a table reads
``DT  25,935 ft*s``, never an SI key beside an imperial value.
"""

from __future__ import annotations

import math

from agility_sim.units import DEG_RAD, FT_M, KT_MPS, PSF_PA

from agility_metrics.metrics.registry import REGISTRY
from agility_metrics.trajectory import OUTPUT_LABELS

#: SI unit -> (display unit, factor): SI value x factor = display value
UNITS: dict[str, tuple[str, float]] = {
    "m": ("ft", 1 / FT_M), "m/s": ("ft/s", 1 / FT_M), "m/s^2": ("ft/s^2", 1 / FT_M),
    "m/s^3": ("ft/s^3", 1 / FT_M), "m*s": ("ft*s", 1 / FT_M),
    "rad": ("deg", 1 / DEG_RAD), "rad/s": ("deg/s", 1 / DEG_RAD),
    "rad/s^2": ("deg/s^2", 1 / DEG_RAD), "1/(m*s)": ("1/(ft*s)", FT_M),
    "1/(m^2*s^2)": ("1/(ft*s)^2", FT_M**2), "Pa": ("lb/ft^2", 1 / PSF_PA),
    "s": ("s", 1.0), "-": ("-", 1.0),
}
#: display units that are not the default of their SI unit: (SI, display) -> factor
SPECIAL: dict[tuple[str, str], float] = {("m/s^2", "kt/s"): 1 / KT_MPS}


def unit_factor(units: str, shown: str | None = None) -> tuple[float, str]:
    """(factor, display unit) of an SI unit; ``shown`` picks a non-default display unit."""
    if shown is not None and (units, shown) in SPECIAL:
        return SPECIAL[(units, shown)], shown
    label, factor = UNITS.get(units, (units, 1.0))
    return factor, label


def metric_factor(name: str, units: str) -> tuple[float, str]:
    """(factor, display unit) of metric ``name`` with SI unit ``units``."""
    spec = REGISTRY.get(name)
    return unit_factor(units, spec.display_units if spec is not None else None)


def label(name: str) -> str:
    """The display name of a metric or a trajectory output (its key when it has neither)."""
    spec = REGISTRY.get(name)
    return spec.label if spec is not None else OUTPUT_LABELS.get(name, name)


def display(name: str, value: float, units: str) -> tuple[float, str]:
    """A metric value in its display unit: (value, unit); NaN stays NaN."""
    factor, shown = metric_factor(name, units)
    return (value * factor if math.isfinite(value) else math.nan), shown
