"""Our values in the thesis's units, indexed like the thesis's tables.

A :class:`ResultSet` is built from run records. Its ``series(table, metric, variation)``
has the signature of :data:`agility_metrics.study.layout.Series`, so the same layout code
fits our slopes and the thesis's.

Values inside are SI (records, metrics); :data:`TO_THESIS` converts them at this edge to
the thesis's printed units (ft, deg, KCAS, and the x 10^-n factors of Tables 17-19).
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from agility_metrics.display import unit_factor
from agility_metrics.study.records import RunRecord
from agility_metrics.study.settings import TRAJECTORIES
from agility_metrics.study.thesis_tables import thesis_table

#: the SI unit of each study row (and, where it is not the default, the thesis's unit)
ROW_UNITS: dict[str, str | tuple[str, str]] = {
    "herbst_axial": "m/s^3", "herbst_turn": "rad/s^2", "herbst_pitch": "rad/s^2",
    "eidetics_torsional_inst": "rad/s^2", "eidetics_torsional_sust": "rad/s^2",
    "eidetics_torsional": "rad/s^2", "eidetics_axial": "m/s^2", "eidetics_axial_eq3": "m/s^2",
    "kalviste_dt": "m*s", "kalviste_v_vc": "-", "kalviste_cct": "s",
    "dorn_inv_dt": "1/(m*s)", "dorn_ea": "m*s", "dorn_alat": "1/(m^2*s^2)",
    "mcatee_turn_rate": "rad/s", "mcatee_bleed_rate": ("m/s^2", "kt/s"),
    "mcatee_accel_rate": ("m/s^2", "kt/s"),
    "classic_turn_rate_corner": "rad/s", "eidetics_torsional_corner": "rad/s^2",
    "eidetics_torsional_max": "rad/s^2", "corner_mach": "-", "ta_max_mach": "-",
    "pitch_rate_1s": "rad/s", "pitch_rate_5s": "rad/s",
    "pitch_agility_1s": "s", "pitch_agility_5s": "s", "roll_time_90": "s",
    "transition_time": "s", "mitchell_t_steer": "s", "mitchell_t_roll": "s",
    # trajectory outputs
    "distance": "m", "altitude": "m", "gamma": "rad", "mach": "-", "time": "s", "energy": "-",
}
#: SI value x factor = the thesis's unit (before a block's printed x 10^-n scale)
TO_THESIS: dict[str, float] = {
    row: (unit_factor(*u) if isinstance(u, tuple) else unit_factor(u))[0]
    for row, u in ROW_UNITS.items()}
TRAJECTORY_KEYS = ("distance", "mach", "gamma", "time", "altitude", "energy")

Key = tuple[str, int, str, float]  #: (kind, trajectory, mode, level %)


def _num(v) -> float | None:
    if v is None:
        return None
    f = float(v)
    return f if math.isfinite(f) else None


class ResultSet:
    """Run records indexed by (kind, trajectory, variation mode, level)."""

    def __init__(self, records: Iterable[RunRecord]) -> None:
        self.records: list[RunRecord] = list(records)
        self.index: dict[Key, RunRecord] = {}
        for r in self.records:
            for v in r.spec.variations:
                self.index[(r.spec.kind, r.spec.trajectory, v.mode, v.level_pct)] = r

    def record(self, kind: str, trajectory: int, mode: str, level: float) -> RunRecord | None:
        return self.index.get((kind, trajectory, mode, float(level)))

    def failed(self) -> list[RunRecord]:
        return [r for r in self.records if r.status == "failed"]

    # -- single values ----------------------------------------------------------------
    @staticmethod
    def output_si(rec: RunRecord, key: str) -> float | None:
        """A trajectory output (distance, mach, gamma, time, altitude, energy), SI."""
        name = TRAJECTORIES[rec.spec.trajectory].outputs.get(key)
        if name is None or rec.status == "failed":
            return None
        return _num(rec.outputs.get(name))

    @staticmethod
    def metric_si(rec: RunRecord, key: str) -> float | None:
        m = rec.metrics.get(key)
        if not m or not m.get("valid", True):
            return None
        return _num(m.get("value"))

    def value(self, table: int, metric: str, variation: str, level: float) -> float | None:
        """Our value of a thesis cell, in the thesis's units (block scale not applied)."""
        t = thesis_table(table)
        traj = t.trajectory or 1
        if metric in TRAJECTORY_KEYS and t.kind == "trajectory":
            rec = self.record("trajectory", traj, variation, level)
            v = None if rec is None else self.output_si(rec, metric)
        else:
            kind = "trajectory" if t.kind == "control" else "metrics"
            rec = self.record(kind, traj, variation, level)
            v = None if rec is None else self.metric_si(rec, metric)
        return None if v is None else v * TO_THESIS.get(metric, 1.0)

    def parts(self, table: int, metric: str, variation: str, level: float):
        """Composite cells: (M_end, M_corner, V/Vc) or (TR, M_corner) as the thesis prints."""
        t = thesis_table(table)
        rec = self.record("metrics", t.trajectory or 1, variation, level)
        if rec is None:
            return None
        main = self.value(table, metric, variation, level)
        if metric == "kalviste_v_vc":
            mc = self.metric_si(rec, "corner_mach")
            if main is None or mc is None:
                return None
            return (main * mc, mc, main)
        mach_key = "ta_max_mach" if metric == "eidetics_torsional_max" else "corner_mach"
        mc = self.metric_si(rec, mach_key)
        if main is None or mc is None:
            return None
        return (main, mc)

    def series(self, table: int, metric: str, variation: str):
        """(levels %, values in printed units) of our row, or None if the thesis has no row."""
        try:
            block, _ = thesis_table(table).row(metric, variation)
        except KeyError:
            return None
        vals = []
        for lv in block.levels_pct:
            v = self.value(table, metric, variation, lv)
            vals.append(None if v is None else v / block.scale)
        return block.levels_pct, vals
