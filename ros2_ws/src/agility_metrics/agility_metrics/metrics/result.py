"""The result record of every time-history metric (SI values, unit-suffixed names)."""

from __future__ import annotations

import math
from typing import NamedTuple

NAN = math.nan


class MetricResult(NamedTuple):
    """One metric of one maneuver: the value (SI; nan if invalid) and its context.

    ``window_start_s`` .. ``window_end_s`` is the part of the time history the value comes
    from; ``mach``, ``altitude_m`` and ``load_factor`` describe the condition at its start.
    """

    name: str
    value: float
    units: str
    valid: bool
    reason: str
    window_start_s: float = NAN
    window_end_s: float = NAN
    mach: float = NAN
    altitude_m: float = NAN
    load_factor: float = NAN


def invalid(name: str, units: str, reason: str, **condition: float) -> MetricResult:
    """An invalid result: value nan, with the reason."""
    return MetricResult(name, NAN, units, False, reason, **condition)


def result(name: str, value: float, units: str, reason: str = "", valid: bool | None = None,
           **condition: float) -> MetricResult:
    """A result; valid unless ``valid`` says otherwise or the value is not finite."""
    v = float(value)
    ok = math.isfinite(v) if valid is None else bool(valid) and math.isfinite(v)
    return MetricResult(name, v if ok else NAN, units, ok, reason, **condition)
