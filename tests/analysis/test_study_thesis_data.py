"""The thesis's tables as package data, and the reconstructed cells with their evidence.

Each reconstruction is checked against the thesis's own other tables with the same fit the
study uses: in the reconstructed view the evidence holds, in the printed view it does not.
"""

from __future__ import annotations

from importlib import resources

import pytest
from agility_metrics.study import thesis_tables as tt
from agility_metrics.study.fit import fit_series
from agility_metrics.study.layout import slope_tables, thesis_series_view


def _slope(table, metric, variation, view):
    block, row = tt.thesis_table(table, view).row(metric, variation)
    return fit_series(block.levels_pct, row.values).slope


def test_tables_are_package_data_read_through_the_package():
    f = resources.files("agility_metrics.study").joinpath(tt.DATA_FILE)
    assert f.is_file()
    assert tt._parse(f.read_text(encoding="utf-8")).keys() == tt.TABLES.keys()


def test_every_reconstruction_keeps_the_printed_cell():
    recs = tt.reconstructions()
    assert {(r.table, r.key) for r in recs} == {
        (4, "kalviste_dt"), (6, "pitch_agility_1s"), (6, "pitch_agility_5s"),
        (8, "herbst_turn"), (10, "eidetics_torsional_inst"), (33, "gamma")}
    for r in recs:
        assert r.evidence
        block, row = tt.thesis_table(r.table).row(r.key, r.variation)
        k = block.columns.index(r.column)
        assert row.cells[k] == r.printed_text
        assert row.values[k] == r.printed  # printed view: as printed (None when lost)
        _, row_r = tt.thesis_table(r.table, "reconstructed").row(r.key, r.variation)
        assert row_r.values[k] == r.value


def test_table8_turn_cell_makes_table4_slope_recompute():
    # printed -.0635 gives 2.287; -.0685 gives Table 4's printed 2.054
    printed = _slope(8, "herbst_turn", "tw_thrust_fixed", "printed")
    fixed = _slope(8, "herbst_turn", "tw_thrust_fixed", "reconstructed")
    target = tt.thesis_slope(4, "herbst_turn", "tw_thrust_fixed")
    assert target == 2.054
    assert abs(fixed - target) < 0.001 < 0.2 < abs(printed - target)


@pytest.mark.parametrize(("variation", "slope"), [("tw_thrust_fixed", 1.250),
                                                   ("ws_w_fixed", -1.252),
                                                   ("ws_s_fixed", -1.252)])
def test_table10_lost_cells_are_implied_by_table5(variation, slope):
    assert tt.thesis_series(10, "eidetics_torsional_inst", variation)[4] is None
    assert tt.thesis_slope(5, "eidetics_torsional_inst", variation) == slope
    got = _slope(10, "eidetics_torsional_inst", variation, "reconstructed")
    assert got == pytest.approx(slope, abs=0.002)


def test_table4_dt_slope_is_1_614_from_table15():
    assert tt.thesis_slope(4, "kalviste_dt", "ws_w_fixed") == 1.414
    assert tt.thesis_slope(4, "kalviste_dt", "ws_w_fixed", "reconstructed") == 1.614
    assert _slope(15, "kalviste_dt", "ws_w_fixed", "printed") == pytest.approx(1.614, abs=5e-4)


def test_table6_trajectory3_pitch_rows_swapped():
    one = _slope(31, "pitch_agility_1s", "g_onset", "printed")
    five = _slope(31, "pitch_agility_5s", "g_onset", "printed")
    assert one == pytest.approx(-2.263, abs=5e-4) and five == pytest.approx(-0.425, abs=5e-4)
    for col in ("t3_g_onset", "t3_power_time"):
        assert tt.thesis_slope(6, "pitch_agility_1s", col) == -0.425
        assert tt.thesis_slope(6, "pitch_agility_1s", col, "reconstructed") == -2.263
        assert tt.thesis_slope(6, "pitch_agility_5s", col, "reconstructed") == -0.425


def test_table33_gamma_follows_table28_and_table6():
    t28 = tt.thesis_series(28, "gamma", "g_onset")
    assert tt.thesis_series(33, "gamma", "g_onset")[4] == -14.6
    assert tt.thesis_series(33, "gamma", "g_onset", "reconstructed") == t28
    # Table 6's Mach/Gamma slope for trajectory 3 g-onset recomputes from -14.0 only
    assert tt.thesis_slope(6, "mach_gamma", "t3_g_onset") == 0.863
    assert _slope(28, "gamma", "g_onset", "printed") == pytest.approx(0.863, abs=5e-4)
    assert _slope(33, "gamma", "g_onset", "printed") == pytest.approx(0.905, abs=5e-4)


def test_reconstructed_view_recomputes_more_of_tables_3_to_6():
    def off(view):
        fits = slope_tables(thesis_series_view(view))
        assert len(fits) == 227
        return {k for k, f in fits.items() if abs(f.slope - tt.thesis_slope(*k, view=view))
                > max(0.006, 0.02 * abs(tt.thesis_slope(*k, view=view)))}

    printed, fixed = off("printed"), off("reconstructed")
    assert len(printed) == 12
    # what is left: two Table 3 McAtee cells and one Table 4 time cell, not reconstructed
    assert fixed == {(3, "mcatee_bleed_rate", "ws_w_fixed"),
                     (3, "mcatee_accel_rate", "tw_thrust_fixed"), (4, "time", "ws_w_fixed")}


def test_duplicated_table6_cells():
    dup = tt.duplicate_cells()
    assert dup == {(6, "eidetics_axial", "t3_g_onset"), (6, "pitch_agility_1s", "t3_power_time"),
                   (6, "pitch_agility_5s", "t3_power_time")}
    for n, key, col in dup:
        of = next(d.of for d in tt.thesis_table(n).duplicates if (d.key, d.column) == (key, col))
        assert tt.thesis_slope(n, key, col) == tt.thesis_slope(n, key, of)


def test_a_reconstruction_must_name_exactly_one_cell():
    text = ("@table 90 kind=metric | t | c\n@block variation=a | h\n@columns -1 0 1\n"
            "m | M | - | 1 2 3\n@block variation=b | h\nm | M | - | 1 2 3\n"
            "@reconstructed row=m column=1 value=4 | both blocks match\n")
    with pytest.raises(ValueError, match="matches 2 cells"):
        tt._parse(text)
    ok = tt._parse(text.replace("row=m column", "row=m block=b column"))[90]
    assert ok.blocks[1].rows[0].value_in("reconstructed") == (1.0, 2.0, 4.0)
    assert ok.blocks[0].rows[0].value_in("reconstructed") == (1.0, 2.0, 3.0)
    with pytest.raises(ValueError, match="unknown view"):
        tt.thesis_table(2, "guessed")
