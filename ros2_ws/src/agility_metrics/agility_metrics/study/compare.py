"""Our slopes of Tables 3-6 against the thesis's: by sign and by magnitude.

Sign agreement is counted two ways: strictly (the signs of the two numbers) and with the
dead band of :data:`agility_metrics.study.fit.ZERO_SLOPE` (|a| < 0.02 counts as 0). A
magnitude agrees within a band b when |ours - thesis| <= b |thesis|; it is counted over the
non-trivial thesis slopes only (|thesis| >= the dead band: a ratio to a printed 0.0 or
-0.0014 says nothing). Each count is made against the thesis as printed and as
reconstructed (:data:`agility_metrics.study.thesis_tables.VIEWS`), and with or without the
cells of Table 6 that repeat another column (:func:`thesis_tables.duplicate_cells`).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import asdict, dataclass

from agility_metrics.study.fit import ZERO_SLOPE, Fit, signs_agree
from agility_metrics.study.layout import SlopeKey
from agility_metrics.study.thesis_tables import VIEWS, duplicate_cells, thesis_table

#: the study's targets: slope signs agreeing, baseline trajectory outputs within a tolerance
SIGN_TARGET = 0.80
BASELINE_TOLERANCE = 0.10
#: relative bands of the magnitude comparison
MAGNITUDE_BANDS = (0.25, 0.50)
#: the magnitude goal: this share of the non-trivial slopes within the first band
MAGNITUDE_TARGET = 0.85
SLOPE_TABLES = (3, 4, 5, 6)
#: metric families of the slope rows (trajectory outputs are one family of their own)
FAMILIES = ("herbst", "eidetics", "kalviste", "dorn", "mcatee", "trajectory")


def family_of(key: str, section: str | None) -> str:
    """The metric family of a slope row (``trajectory`` for the trajectory outputs)."""
    if section == "trajectory":
        return "trajectory"
    if key.startswith("pitch_agility"):
        return "eidetics"
    return key.split("_", 1)[0]


def strict_sign(a: float) -> int:
    return (a > 0.0) - (a < 0.0)


def within(ours: float, thesis: float, band: float) -> bool:
    """|ours - thesis| <= band |thesis|."""
    return abs(ours - thesis) <= band * abs(thesis)


@dataclass(frozen=True)
class SlopeCell:
    """One slope of Tables 3-6, ours against the thesis's in one view."""

    table: int
    key: str
    column: str
    section: str
    family: str
    thesis: float
    ours: float | None  #: None: we have no slope for it
    duplicate: bool  #: a Table 6 cell that repeats another column
    reconstructed: bool  #: the thesis value is a reconstructed one

    @property
    def trivial(self) -> bool:
        return abs(self.thesis) < ZERO_SLOPE

    @property
    def sign_strict(self) -> bool | None:
        if self.ours is None or not math.isfinite(self.ours):
            return None
        return strict_sign(self.ours) == strict_sign(self.thesis)

    @property
    def sign_band(self) -> bool | None:
        return signs_agree(self.ours, self.thesis)

    def within(self, band: float) -> bool | None:
        """None for a trivial thesis slope or a missing one of ours."""
        if self.trivial or self.ours is None or not math.isfinite(self.ours):
            return None
        return within(self.ours, self.thesis, band)

    @property
    def ratio(self) -> float | None:
        if self.ours is None or self.thesis == 0.0:
            return None
        return self.ours / self.thesis


def slope_cells(ours: dict[SlopeKey, Fit] | dict[SlopeKey, float],
                view: str = "printed") -> list[SlopeCell]:
    """Every printed (or reconstructed) slope of Tables 3-6 beside ours."""
    dup = duplicate_cells()
    out = []
    for n in SLOPE_TABLES:
        t = thesis_table(n, view)
        for b in t.blocks:
            for r in b.rows:
                rec = r.reconstructed or (None,) * len(r.values)
                for c, v, rv in zip(b.columns, r.values, rec, strict=True):
                    if v is None:
                        continue
                    f = ours.get((n, r.key, c))
                    a = None if f is None else float(getattr(f, "slope", f))
                    out.append(SlopeCell(n, r.key, c, b.section, family_of(r.key, b.section),
                                         float(v), a, (n, r.key, c) in dup,
                                         view != "printed" and rv is not None))
    return out


@dataclass
class Tally:
    """Counts over a set of slope cells."""

    cells: int = 0  #: thesis slopes with one of ours
    sign_strict: int = 0
    sign_band: int = 0
    nontrivial: int = 0  #: of those, |thesis| >= the dead band
    within_25: int = 0
    within_50: int = 0

    def add(self, c: SlopeCell) -> None:
        if c.sign_band is None:
            return
        self.cells += 1
        self.sign_strict += int(bool(c.sign_strict))
        self.sign_band += int(bool(c.sign_band))
        w25, w50 = c.within(MAGNITUDE_BANDS[0]), c.within(MAGNITUDE_BANDS[1])
        if w25 is not None:
            self.nontrivial += 1
            self.within_25 += int(w25)
            self.within_50 += int(w50)

    def fraction(self, name: str) -> float:
        den = self.nontrivial if name.startswith("within") else self.cells
        return getattr(self, name) / den if den else math.nan

    def to_json(self) -> dict:
        d = asdict(self)
        for k in ("sign_strict", "sign_band", "within_25", "within_50"):
            d[f"{k}_fraction"] = self.fraction(k)
        return d


def tally(cells: Iterable[SlopeCell], duplicates: bool = True) -> Tally:
    t = Tally()
    for c in cells:
        if duplicates or not c.duplicate:
            t.add(c)
    return t


def comparison(ours: dict[SlopeKey, Fit]) -> dict:
    """Counts in every view: overall, without Table 6's duplicates, per table, per family."""
    out = {}
    for view in VIEWS:
        cells = slope_cells(ours, view)
        out[view] = {
            "all": tally(cells).to_json(),
            "without_duplicates": tally(cells, duplicates=False).to_json(),
            "by_table": {str(n): tally(c for c in cells if c.table == n).to_json()
                         for n in SLOPE_TABLES},
            "by_family": {f: tally(c for c in cells if c.family == f).to_json()
                          for f in FAMILIES},
        }
    return out


def outside(cells: Iterable[SlopeCell], band: float = MAGNITUDE_BANDS[1]) -> list[SlopeCell]:
    """The non-trivial cells whose slope is outside ``band`` of the thesis's."""
    return [c for c in cells if c.within(band) is False]
