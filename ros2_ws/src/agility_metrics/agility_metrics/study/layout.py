"""Which Appendix B table feeds each slope of Tables 3-6, and the slope computation.

The same layout turns the thesis's printed values into slopes (a check of the
transcription and of the thesis's own arithmetic) and our values into our Tables 3-6:
``slope_tables(series)`` takes any ``series(table, metric, variation) -> (levels, values)``.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence

from agility_metrics.study.fit import Fit, fit_series
from agility_metrics.study.thesis_tables import (
    CONTROL_COLUMNS,
    CONTROL_SLOPE_TABLE,
    SLOPE_TABLE_OF_TRAJECTORY,
    thesis_table,
)

#: trajectory -> {metric family: Appendix B table at that trajectory's initial Mach}
METRIC_SOURCES: dict[int, dict[str, int]] = {
    1: {"herbst": 9, "eidetics": 12, "kalviste": 16, "dorn": 19, "mcatee": 22},
    2: {"herbst": 8, "eidetics": 11, "kalviste": 15, "dorn": 18, "mcatee": 21},
    3: {"herbst": 7, "eidetics": 10, "kalviste": 14, "dorn": 17, "mcatee": 20},
}
#: trajectory -> table of its outputs under the design variations
DESIGN_TRAJECTORY_TABLE = {1: 23, 2: 24, 3: 25}
#: Table 6 column -> (table of the trajectory outputs, output renames)
CONTROL_TRAJECTORY_TABLE = {"t1_g_onset": 26, "t2_roll_rate": 27, "t3_g_onset": 28,
                            "t3_power_time": 28}
#: Table 6 column -> {metric: table}; trajectory 3's two columns share their Eidetics rows
#: in the thesis (its power column repeats the g-onset one), so both read Tables 31 and 32
CONTROL_METRIC_TABLE = {
    "t1_g_onset": {"pitch_agility_1s": 29, "pitch_agility_5s": 29},
    "t2_roll_rate": {"eidetics_torsional": 30},
    "t3_g_onset": {"pitch_agility_1s": 31, "pitch_agility_5s": 31, "eidetics_axial": 32},
    "t3_power_time": {"pitch_agility_1s": 31, "pitch_agility_5s": 31, "eidetics_axial": 32},
}
#: the variation of each Table 31/32 row as the thesis printed it
_CONTROL_TABLE_VARIATION = {29: "g_onset", 30: "roll_rate", 31: "g_onset", 32: "power_time"}

Series = Callable[[int, str, str], tuple[Sequence[float], Sequence[float | None]] | None]
SlopeKey = tuple[int, str, str]  #: (slope table, row key, column key)


def _family(key: str) -> str:
    return key.split("_", 1)[0]


def source_of(table: int, key: str, column: str) -> tuple[int, str, str]:
    """(Appendix B table, metric/output key, variation) behind one slope of Tables 3-6."""
    t = thesis_table(table)
    section = next(b.section for b in t.blocks if any(r.key == key for r in b.rows))
    if table != CONTROL_SLOPE_TABLE:
        traj = t.trajectory
        if section == "trajectory":
            return DESIGN_TRAJECTORY_TABLE[traj], key, column
        return METRIC_SOURCES[traj][_family(key)], key, column
    traj, mode = CONTROL_COLUMNS[column]
    if section == "trajectory":
        out = key
        if key == "mach_gamma":
            out = "gamma" if traj == 3 else "mach"
        return CONTROL_TRAJECTORY_TABLE[column], out, mode
    src = CONTROL_METRIC_TABLE[column].get(key)
    if src is None:
        raise KeyError(f"Table 6: no source for {key!r} in {column!r}")
    return src, key, _CONTROL_TABLE_VARIATION[src]


def slope_cells(table: int) -> list[tuple[str, str, str]]:
    """(row key, column, section) of every slope cell of Table ``table`` that has a value
    in the thesis (the thesis's dashes are skipped)."""
    cells = []
    for b in thesis_table(table).blocks:
        for r in b.rows:
            for c, v in zip(b.columns, r.values, strict=True):
                if v is not None:
                    cells.append((r.key, c, b.section))
    return cells


def slope_tables(series: Series, tables: Sequence[int] = (3, 4, 5, 6)) -> dict[SlopeKey, Fit]:
    """Fit every slope of Tables 3-6 from ``series``; cells without data are left out."""
    out: dict[SlopeKey, Fit] = {}
    for n in tables:
        for key, column, _ in slope_cells(n):
            try:
                src, metric, variation = source_of(n, key, column)
            except KeyError:
                continue
            got = series(src, metric, variation)
            if got is None:
                continue
            levels, values = got
            fit = fit_series(levels, values)
            if fit.valid:
                out[(n, key, column)] = fit
    return out


def thesis_series(table: int, metric: str, variation: str, view: str = "printed"):
    """A :data:`Series` over the thesis's tables (printed, unless ``view`` says otherwise)."""
    try:
        block, row = thesis_table(table, view).row(metric, variation)
    except KeyError:
        return None
    return block.levels_pct, row.values


def thesis_series_view(view: str) -> Series:
    """:func:`thesis_series` in ``view`` ("printed" or "reconstructed")."""
    return functools.partial(thesis_series, view=view)


__all__ = ["SLOPE_TABLE_OF_TRAJECTORY", "slope_tables", "source_of", "thesis_series",
           "thesis_series_view"]
