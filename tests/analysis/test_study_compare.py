"""Slopes compared by sign (strict, dead band) and by magnitude; causes; composite cells."""

from __future__ import annotations

import math

import numpy as np
import pytest
from agility_metrics.study import compare
from agility_metrics.study.causes import CAUSES, KINDS, cause_of
from agility_metrics.study.fit import Fit
from agility_metrics.study.layout import slope_cells as layout_cells
from agility_metrics.study.report import thesis_slopes
from agility_metrics.study.thesis_tables import thesis_slope


def _fit(a: float) -> Fit:
    return Fit(a, 1.0, (), (), (), 5)


def test_hand_made_counts():
    # thesis -1.496 (Table 3 Herbst axial, T/W W fixed); three of ours, worked by hand
    k = (3, "herbst_axial", "tw_w_fixed")
    th = thesis_slope(*k)
    assert th == -1.496
    for ours, w25, w50 in ((-1.8, True, True),     # |-0.304| <= 0.374
                           (-2.2, False, True),    # 0.704: > 0.374, <= 0.748
                           (-0.7, False, False)):  # 0.796 > 0.748
        c = next(c for c in compare.slope_cells({k: _fit(ours)})
                 if (c.table, c.key, c.column) == k)
        assert (c.within(0.25), c.within(0.5)) == (w25, w50)
        assert c.sign_strict and c.sign_band
    t = compare.tally(compare.slope_cells({k: _fit(-2.2)}))
    assert (t.cells, t.nontrivial, t.within_25, t.within_50) == (1, 1, 0, 1)


def test_strict_sign_and_dead_band_differ_near_zero():
    # Table 3's distance slope -0.0014 is trivial: no magnitude, the dead band agrees with
    # +0.01, the strict sign does not
    k = (3, "distance", "tw_w_fixed")
    c = next(c for c in compare.slope_cells({k: _fit(0.01)}) if (c.table, c.key, c.column) == k)
    assert c.trivial and c.within(0.25) is None
    assert c.sign_band is True and c.sign_strict is False


def test_counts_over_every_thesis_slope_with_ours_equal_to_thesis():
    ours = {k: _fit(v) for k, v in thesis_slopes().items()}
    cmp_ = compare.comparison(ours)
    p = cmp_["printed"]["all"]
    assert p["cells"] == len(thesis_slopes()) == 227
    assert p["sign_strict"] == p["sign_band"] == p["cells"]
    assert p["within_25"] == p["within_50"] == p["nontrivial"]
    assert p["nontrivial"] == sum(abs(v) >= 0.02 for v in thesis_slopes().values())
    assert cmp_["printed"]["without_duplicates"]["cells"] == p["cells"] - 3
    assert sum(t["cells"] for t in cmp_["printed"]["by_table"].values()) == p["cells"]
    assert sum(t["cells"] for t in cmp_["printed"]["by_family"].values()) == p["cells"]
    # against the reconstructed thesis, the printed values disagree where reconstructed
    r = cmp_["reconstructed"]["all"]
    # Table 6's four swapped pitch cells (Table 4's 1.414 is within 25 % of its 1.614)
    assert r["nontrivial"] - r["within_25"] == 4


def test_families():
    assert compare.family_of("pitch_agility_1s", "metrics") == "eidetics"
    assert compare.family_of("kalviste_dt", "metrics") == "kalviste"
    assert compare.family_of("mach_gamma", "trajectory") == "trajectory"


def test_every_cause_names_thesis_slope_cells():
    cells = {(n, key, col) for n in (3, 4, 5, 6) for key, col, _ in layout_cells(n)}
    for c in CAUSES:
        assert c.kind in KINDS and c.text
        assert any(c.matches(*k) for k in cells), c
    assert cause_of(4, "time", "ws_w_fixed").kind == "model"
    assert cause_of(6, "pitch_agility_1s", "t3_power_time").kind == "thesis"
    assert cause_of(3, "herbst_axial", "tw_w_fixed") is None


def test_table_23_baseline_is_off_its_own_variation_runs():
    """The evidence of the Table 3 loop-end causes, in the transcription: every distance
    row of Table 23 has its minimum at the baseline, and in every mode a quadratic through
    the four variation runs' M_final passes 0.0035 or more above the printed baseline."""
    from agility_metrics.study.thesis_tables import thesis_table

    t = thesis_table(23)
    implied = []
    for mode in ("tw_w_fixed", "tw_thrust_fixed", "ws_w_fixed", "ws_s_fixed"):
        _, dist = t.row("distance", mode)
        assert min(dist.values) == dist.values[2], mode
        _, m = t.row("mach", mode)
        x = np.array([-10.0, -5.0, 5.0, 10.0])
        y = np.array([m.values[i] for i in (0, 1, 3, 4)])
        at0 = float(np.polyval(np.polyfit(x, y, 2), 0.0))
        assert at0 - m.values[2] >= 0.0035, mode
        implied.append(at0)
    assert min(implied) == pytest.approx(0.4276, abs=1e-4)
    assert max(implied) == pytest.approx(0.4291, abs=1e-4)
    for key, col in (("distance", "ws_w_fixed"), ("distance", "ws_s_fixed"),
                     ("mach", "ws_s_fixed")):
        assert cause_of(3, key, col).kind == "thesis"


def test_ta_maximum_moves_to_the_thesis_mach_with_its_10g_capture_time():
    from agility_metrics.study.pointrows import ta_maximum
    from agility_sim.aircraft import load_aircraft
    from agility_sim.units import FT_M

    ac = load_aircraft("f99a")
    h = 10000.0 * FT_M
    m_file, ta_file, n_file = ta_maximum(ac, h)
    assert m_file == pytest.approx(0.639, abs=0.002) and n_file > 9.9  # at the corner
    times = list(ac.roll_capture_time_90_s.y)
    assert times[-1] == 6.80
    times[-1] = 6.85  # what Table 13's corner TA (3.890 at 26.65 deg/s) implies at 10 g
    m_th, ta_th, n_th = ta_maximum(ac, h, times)
    assert m_th == pytest.approx(0.5958, rel=0.003)  # the thesis's M_max
    assert n_th == pytest.approx(8.68, abs=0.02)
    assert math.degrees(ta_th) == pytest.approx(3.901, rel=0.002)
