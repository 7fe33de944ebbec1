"""Slope fit through the origin and eq. 14 correlation against hand-worked cases."""

from __future__ import annotations

import math

import pytest
from agility_metrics.study.correlate import (
    APPLICABLE_DESIGN,
    figure_bars,
    figures,
    required_change,
)
from agility_metrics.study.fit import fit_origin, fit_series, percent_change, signs_agree
from agility_metrics.study.thesis_tables import thesis_series

LEVELS = (-10.0, -5.0, 0.0, 5.0, 10.0)
CONTROL = (-50.0, -25.0, 0.0, 25.0, 50.0)


def test_exact_line_has_slope_r2_one_and_zero_residuals():
    f = fit_origin(LEVELS, [-20.0, -10.0, 0.0, 10.0, 20.0])
    assert f.slope == pytest.approx(2.0)
    assert f.r2 == pytest.approx(1.0)
    assert max(abs(r) for r in f.residuals) < 1e-12


def test_slope_is_x_dot_y_over_x_dot_x():
    # by hand: x.y = -10*-9 + -5*-6 + 5*4 + 10*11 = 90 + 30 + 20 + 110 = 250; x.x = 250
    f = fit_origin(LEVELS, [-9.0, -6.0, 0.0, 4.0, 11.0])
    assert f.slope == pytest.approx(1.0)
    assert f.residuals == pytest.approx((1.0, -1.0, 0.0, -1.0, 1.0))
    # uncentred R^2 = 1 - 4 / (81 + 36 + 16 + 121)
    assert f.r2 == pytest.approx(1.0 - 4.0 / 254.0)


def test_percent_change_and_missing_points():
    assert percent_change([90.0, 100.0, None, 125.0], 100.0) == pytest.approx(
        [-10.0, 0.0, None, 25.0], nan_ok=True)
    f = fit_series(LEVELS, [0.9, 0.95, 1.0, None, 1.1])  # a lost cell is left out
    assert f.n == 4 and f.slope == pytest.approx(1.0)


def test_table_32_axial_agility_slope_is_minus_1_280():
    # AA = 586.4 / t with t = 4 (1 + d): y = 100 (1/(1+d) - 1) = 100, 33.3, 0, -20, -33.3
    # a = (-50*100 - 25*33.33 + 25*-20 + 50*-33.33) / 6250 = -8000 / 6250 = -1.28 (Table 6)
    f = fit_series(CONTROL, thesis_series(32, "eidetics_axial", "power_time"))
    assert f.slope == pytest.approx(-1.280, abs=5e-4)


@pytest.mark.parametrize(("table", "metric", "variation", "levels", "slope"), [
    (9, "herbst_axial", "tw_w_fixed", LEVELS, -1.496),  # Table 3
    (8, "herbst_axial", "tw_w_fixed", LEVELS, 22.789),  # Table 4
    (14, "kalviste_dt", "tw_w_fixed", LEVELS, -0.600),  # Table 5
    (12, "eidetics_torsional_sust", "tw_w_fixed", LEVELS, 0.307),  # Table 3 uses sustained TA
    (29, "pitch_agility_1s", "g_onset", CONTROL, -0.880),  # Table 6
    (25, "gamma", "tw_w_fixed", LEVELS, -0.829),  # Table 5
])
def test_thesis_slopes_recompute_from_appendix_b(table, metric, variation, levels, slope):
    f = fit_series(levels, thesis_series(table, metric, variation))
    assert f.slope == pytest.approx(slope, abs=2e-3)


def test_v_shaped_response_fits_badly():
    # Table 23's distances 1439.7, 1424.5, 1402.6, 1424.0, 1439.4: a ~ 0 but a strong effect
    f = fit_series(LEVELS, thesis_series(23, "distance", "tw_w_fixed"))
    assert abs(f.slope) < 0.005  # thesis -0.0014
    assert f.r2 < 0.01
    assert max(abs(r) for r in f.residuals) > 2.0


def test_sign_agreement_has_a_dead_band():
    assert signs_agree(0.5, 0.1) and not signs_agree(-0.5, 0.1)
    assert signs_agree(0.01, 0.0)  # both zero within 0.02
    assert signs_agree(None, 1.0) is None


def test_eq14_worked_example():
    # (-1.49 / -0.17) x (-1 %) = -8.76 %: Herbst axial for a 1 % cut in trajectory 1's time
    assert required_change(-1.49, -0.17, -1.0) == pytest.approx(-8.7647, abs=1e-3)
    assert math.isnan(required_change(1.0, 0.0))
    assert math.isnan(required_change(None, 1.0))


def test_figure_53_shows_only_the_applicable_metrics():
    fig53 = next(f for f in figures() if f.number == 53)
    ms = {("herbst_axial", "tw_w_fixed"): -1.496, ("herbst_pitch", "tw_w_fixed"): -1.409,
          ("mcatee_bleed_rate", "tw_w_fixed"): -1.412, ("kalviste_dt", "tw_w_fixed"): 0.091,
          ("tw", "tw_w_fixed"): 1.0, ("ws", "tw_w_fixed"): 0.0}
    ts = {("time", "tw_w_fixed"): -0.173}
    bars = figure_bars(fig53, ms, ts)
    assert [b.metric for b in bars] == list(APPLICABLE_DESIGN[1])
    assert "kalviste_dt" not in [b.metric for b in bars]
    axial = bars[0]
    assert axial.required_pct == pytest.approx(-1.496 / -0.173 * -1.0)
    tw = next(b for b in bars if b.metric == "tw")
    assert tw.required_pct == pytest.approx(1.0 / 0.173)  # +5.8 % T/W buys -1 % time
    fig52 = next(f for f in figures() if f.number == 52)
    assert "kalviste_dt" in [b.metric for b in figure_bars(fig52, ms, ts)]


def test_figures_52_to_89_are_all_defined():
    assert sorted(f.number for f in figures()) == list(range(52, 90))
