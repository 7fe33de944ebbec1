"""The transcribed Tables 2-33: shapes as the thesis prints them, and our writers' shapes."""

from __future__ import annotations

import csv

import pytest
from agility_metrics.study.layout import slope_tables, thesis_series
from agility_metrics.study.matrix import RunSpec, Variation
from agility_metrics.study.records import RunRecord
from agility_metrics.study.results import ResultSet
from agility_metrics.study.tables import write_ours_layout, write_slope_table, write_value_table
from agility_metrics.study.thesis_tables import (
    DESIGN_MODES,
    TABLES,
    thesis_slope,
    thesis_table,
)

#: (table, number of blocks, rows per block) as printed in the thesis
SHAPES = {
    2: (4, 3), 7: (4, 3), 8: (4, 3), 9: (4, 3), 10: (4, 2), 11: (4, 2), 12: (4, 3), 13: (4, 3),
    14: (4, 3), 15: (4, 3), 16: (4, 3), 17: (3, 4), 18: (3, 4), 19: (3, 4),
    20: (4, 3), 21: (4, 3), 22: (4, 3), 23: (4, 5), 24: (4, 5), 25: (4, 5),
    26: (1, 5), 27: (1, 5), 28: (2, 5), 29: (1, 4), 30: (1, 2), 31: (1, 4), 32: (1, 2),
    33: (2, 5),
}


def test_every_table_2_to_33_is_there():
    assert sorted(TABLES) == list(range(2, 34))


@pytest.mark.parametrize("n", sorted(SHAPES))
def test_value_table_shape(n):
    t = thesis_table(n)
    blocks, rows = SHAPES[n]
    assert len(t.blocks) == blocks
    for b in t.blocks:
        assert len(b.rows) == rows
        assert len(b.columns) == 5
        assert 0.0 in b.levels_pct
        assert all(len(r.cells) == 5 for r in b.rows)
    if t.kind in ("metric", "trajectory") and blocks == 4:
        assert tuple(b.variation for b in t.blocks) == DESIGN_MODES


@pytest.mark.parametrize(("n", "metric_rows", "traj_rows"), [(3, 12, 5), (4, 12, 5),
                                                               (5, 12, 4), (6, 4, 5)])
def test_slope_table_shape(n, metric_rows, traj_rows):
    t = thesis_table(n)
    assert [b.section for b in t.blocks] == ["metrics", "trajectory"]
    assert [len(b.rows) for b in t.blocks] == [metric_rows, traj_rows]
    assert all(len(b.columns) == 4 for b in t.blocks)


def test_printed_cells_spot_checks():
    assert thesis_slope(3, "herbst_axial", "tw_w_fixed") == -1.496
    assert thesis_slope(6, "energy", "t3_g_onset") is None  # the thesis's dash
    assert thesis_table(13).row("classic_turn_rate_corner", "tw_thrust_fixed")[1].parts[0] == (
        25.29, 0.6741)
    v_vc = thesis_table(14).row("kalviste_v_vc", "tw_w_fixed")[1]
    assert v_vc.values[2] == 0.5353 and v_vc.parts[2] == (0.3423, 0.6395, 0.5353)
    block, row = thesis_table(19).row("dorn_alat", "ws_s_fixed")
    assert block.scale == 1e-10 and row.values[0] == 7.843
    assert thesis_table(10).row("eidetics_torsional_inst", "tw_thrust_fixed")[1].values[4] is None
    assert thesis_table(25).row("time", "ws_s_fixed")[1].values == (3.6, 3.8, 3.9, 4.1, 4.2)


def test_thesis_slopes_mostly_recompute_from_its_appendix():
    fits = slope_tables(thesis_series)
    close = [k for k, f in fits.items()
             if abs(f.slope - thesis_slope(*k)) <= max(0.006, 0.02 * abs(thesis_slope(*k)))]
    assert len(fits) == 227
    assert len(close) >= 215  # the rest are the thesis's own inconsistencies (report.md)


def _fake_results() -> ResultSet:
    """Two trajectory-3 design runs with made-up outputs (SI)."""
    recs = []
    for lv, t in ((0.0, 3.9), (5.0, 3.8)):
        spec = RunSpec(f"t3-x{lv}", "trajectory", 3, "design", "max_accel", 0.2728, 10000.0, {},
                       (Variation("tw_w_fixed", lv),), "t3_design")
        recs.append(RunRecord(spec, "completed", "", "f99a", 0.01, "headless", 0.0,
                              outputs={"time_s": t, "downrange_m": 447.3, "altitude_m": 2958.7,
                                       "flight_path_angle_rad": -0.328, "energy_ratio": 1.18}))
    return ResultSet(recs)


def test_written_tables_have_the_thesis_rows_and_columns(tmp_path):
    res = _fake_results()
    t = thesis_table(25)
    md, path = write_value_table(res, t, tmp_path)
    rows = list(csv.DictReader(path.open()))
    assert len(rows) == 4 * 5 * 5  # blocks x rows x levels
    cell = next(r for r in rows if r["metric"] == "time" and r["variation"] == "tw_w_fixed"
                and r["level_pct"] == "5.0")
    assert cell["thesis_text"] == "3.8" and cell["ours_text"] == "3.8"
    assert float(cell["diff_pct"]) == pytest.approx(0.0)
    layout = list(csv.reader(write_ours_layout(res, t, tmp_path).open()))
    assert len(layout) == 4 * (1 + 5) and all(len(r) == 6 for r in layout)
    assert "Table 25" in md.read_text()
    ours = slope_tables(res.series)
    assert ours[(5, "time", "tw_w_fixed")].n == 2
    md6, csv6 = write_slope_table(thesis_table(5), ours, slope_tables(thesis_series), tmp_path)
    rows5 = list(csv.DictReader(csv6.open()))
    assert len(rows5) == 12 * 4 + 4 * 4
    assert "R²" in md6.read_text()
