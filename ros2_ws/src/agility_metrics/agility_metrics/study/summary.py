"""The headline numbers of a study comparison (written to summary.json)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from agility_metrics.study.compare import BASELINE_TOLERANCE, SIGN_TARGET


@dataclass
class Summary:
    """Headline numbers of a comparison."""

    sign_cells: int = 0
    sign_agree: int = 0
    sign_by_table: dict[int, tuple[int, int]] = field(default_factory=dict)
    sign_by_section: dict[str, tuple[int, int]] = field(default_factory=dict)
    baseline_cells: int = 0
    baseline_within: int = 0
    baseline_rows: list[dict] = field(default_factory=list)
    runs: int = 0
    failed: list[str] = field(default_factory=list)
    missing_slopes: int = 0
    missing_runs: list[str] = field(default_factory=list)  #: run ids absent from the study
    thesis_inconsistent: list[dict] = field(default_factory=list)
    thesis_inconsistent_reconstructed: list[dict] = field(default_factory=list)
    #: signs (strict, dead band) and magnitudes (+-25 %, +-50 %) per view (study.compare)
    slopes: dict = field(default_factory=dict)
    #: non-trivial slopes outside +-50 % of the thesis's, with their stated cause
    far_slopes: list[dict] = field(default_factory=list)
    #: composite cells (Table 13 TR/M, TA/M; Tables 14-16 M_end/M_corner V/Vc), by part
    composite: list[dict] = field(default_factory=list)
    reconstructed_cells: list[dict] = field(default_factory=list)
    mitchell: list[dict] = field(default_factory=list)  #: T_steer, T_roll per trajectory
    figures: dict = field(default_factory=dict)  #: the thesis's chart formats we draw

    @property
    def sign_fraction(self) -> float:
        return self.sign_agree / self.sign_cells if self.sign_cells else math.nan

    def to_json(self) -> dict:
        return {"sign_cells": self.sign_cells, "sign_agree": self.sign_agree,
                "sign_fraction": self.sign_fraction, "sign_target": SIGN_TARGET,
                "sign_by_table": {str(k): v for k, v in self.sign_by_table.items()},
                "sign_by_section": self.sign_by_section,
                "baseline_cells": self.baseline_cells, "baseline_within": self.baseline_within,
                "baseline_tolerance": BASELINE_TOLERANCE, "baselines": self.baseline_rows,
                "runs": self.runs, "failed": self.failed,
                "missing_slopes": self.missing_slopes, "missing_runs": self.missing_runs,
                "thesis_inconsistent": self.thesis_inconsistent,
                "thesis_inconsistent_reconstructed": self.thesis_inconsistent_reconstructed,
                "slopes": self.slopes, "far_slopes": self.far_slopes,
                "composite": self.composite, "reconstructed_cells": self.reconstructed_cells,
                "mitchell": self.mitchell, "figures": self.figures}
