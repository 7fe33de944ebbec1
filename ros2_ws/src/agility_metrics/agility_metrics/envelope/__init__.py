"""The thesis's chart formats (Figs. 4-8, 10, 12-19, 21, 36-49) for an aircraft: PNGs with
their CSVs.

:func:`make_envelope` draws them all into a directory; ``agility envelope`` is its
command line. Point metrics are evaluated on (altitude, Mach) grids in one vectorised
call each; trajectory metrics fly the whole grid in one batched run.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from agility_sim.aircraft import Aircraft
from agility_sim.errors import AgilityError, InputRangeError
from agility_sim.units import FT_M

from agility_metrics.envelope import model_charts, point_charts, trajectory_charts
from agility_metrics.grids import DEFAULT_ALT_FT, DEFAULT_MACH  # noqa: E402

FIXED_G_CONTOURS = (3.0, 5.0, 7.0, 9.0)
LINE_POINTS = 71  #: Mach points of the line charts


def check_grid(ac: Aircraft, alt_ft: Sequence[float], machs: Sequence[float]):
    """Sorted, de-duplicated grids, range-checked (InputRangeError on bad values)."""
    for v in alt_ft:  # the first bad value is the one named
        if not (math.isfinite(v) and 0.0 <= v <= 60000.0):
            raise InputRangeError("--alt-ft", float(v), "0..60000 ft")
    for v in machs:
        if not (math.isfinite(v) and 0.1 <= v < ac.mach_max):
            raise InputRangeError("--mach", float(v),
                                  f"0.1..{ac.mach_max:g} (the aircraft's Mach limit)")
    a = np.unique(np.asarray(alt_ft, dtype=float))
    m = np.unique(np.asarray(machs, dtype=float))
    if a.size < 2 or m.size < 2:
        raise InputRangeError("grid", f"{a.size} altitudes x {m.size} Machs",
                              "at least 2 altitudes and 2 Mach numbers")
    return a, m


def check_inputs(ac: Aircraft, alt_ft: Sequence[float], machs: Sequence[float],
                 ref_alt_ft: float, controls: str) -> tuple[np.ndarray, np.ndarray]:
    """Every input of :func:`make_envelope` checked before any work: the grids."""
    trajectory_charts.controls_params(controls)  # an unknown choice fails before any work
    a, m = check_grid(ac, alt_ft, machs)
    if not (math.isfinite(ref_alt_ft) and 0.0 <= ref_alt_ft <= 60000.0):
        raise InputRangeError("--ref-alt-ft", ref_alt_ft, "0..60000 ft")
    return a, m


def make_envelope(ac: Aircraft, out_dir: str | Path, alt_ft: Sequence[float] = DEFAULT_ALT_FT,
                  machs: Sequence[float] = DEFAULT_MACH, ref_alt_ft: float = 10000.0,
                  trajectories: bool = True, progress: bool = True,
                  controls: str = "aircraft") -> list[Path]:
    """Draw every chart into ``out_dir``; returns the PNG paths (each has a CSV beside it).

    ``ref_alt_ft`` is the altitude of the line charts (against Mach); the maps cover the
    (altitude, Mach) grid. ``trajectories=False`` skips the flown (Kalviste) charts;
    ``controls`` is how they are flown (trajectory_charts: ``aircraft`` or ``thesis``).
    """
    a, m = check_inputs(ac, alt_ft, machs, ref_alt_ft, controls)
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise AgilityError(f"--out {out}: cannot create the directory: {exc.strerror}") from None
    h = ref_alt_ft * FT_M
    line = np.linspace(m[0], m[-1], LINE_POINTS)
    paths = [
        point_charts.herbst_chart(ac, out, h, line),
        point_charts.torsional_mach_chart(ac, out, h, line),
        point_charts.ps_torsional_chart(ac, out, h, line),
        point_charts.torsional_map_chart(ac, out, a, m),
        point_charts.axial_map_chart(ac, out, a, m),
        point_charts.axial_mach_chart(ac, out, h, a, line),
        point_charts.mcatee_map_chart(ac, out, a, m),
        point_charts.doghouse_chart(ac, out, h, line),
        point_charts.dst_chart(ac, out, h),
        *model_charts.model_charts(ac, out),
    ]
    if trajectories:
        grid = trajectory_charts.fly_combat_cycles(ac, a, m, progress, controls)
        paths += trajectory_charts.kalviste_map_charts(ac, out, grid)
        k = int(np.argmin(np.abs(a - ref_alt_ft)))
        paths.append(trajectory_charts.v_over_vc_heading_chart(ac, out, grid, k))
        paths.append(trajectory_charts.dt_heading_chart(ac, out, grid, k))
        fixed = trajectory_charts.fly_fixed_g_turns(ac, a[k] * FT_M, m, FIXED_G_CONTOURS,
                                                    progress, controls)
        paths.append(trajectory_charts.dt_mach_chart(ac, out, a[k] * FT_M, m, fixed, grid, k,
                                                     controls))
    return paths


__all__ = ["DEFAULT_ALT_FT", "DEFAULT_MACH", "check_grid", "make_envelope"]
