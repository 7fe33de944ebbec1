"""The study end to end, headless: a reduced matrix (+-5 %, +-25 %) flown, recorded,
reduced offline and reported; resume, failure isolation and batch = single equality."""

from __future__ import annotations

import csv
import json
import subprocess

import numpy as np
import pytest
from agility_metrics.study.driver import run_matrix
from agility_metrics.study.headless import fly_batch, fly_one, group_runs
from agility_metrics.study.matrix import RunSpec, Variation, build_matrix, reduced_matrix
from agility_metrics.study.records import list_runs, read_record
from agility_metrics.study.reduce import load_results
from agility_metrics.study.report import build_report
from agility_metrics.study.thesis_tables import thesis_table
from conftest import AGILITY

pytestmark = pytest.mark.slow


def test_full_matrix_has_every_cell_of_the_thesis():
    specs = build_matrix()
    cells = {(s.kind, s.trajectory, v.mode, v.level_pct) for s in specs for v in s.variations}
    for n in (1, 2, 3):
        for mode in ("tw_w_fixed", "tw_thrust_fixed", "ws_w_fixed", "ws_s_fixed"):
            for lv in (-10.0, -5.0, 0.0, 5.0, 10.0):
                assert ("trajectory", n, mode, lv) in cells
                assert ("metrics", n, mode, lv) in cells
    for n, mode in ((1, "g_onset"), (2, "roll_rate"), (3, "g_onset"), (3, "power_time")):
        for lv in (-50.0, -25.0, 0.0, 25.0, 50.0):
            assert ("trajectory", n, mode, lv) in cells
    assert len(specs) == 121  # 4 x 5 cells - 3 shared baselines, x 3 x 2, + 20 - 1 shared
    tw = next(s for s in specs if s.run_id == "t1-tw_thrust_fixed-10")
    assert tw.params["weight_lb"] == pytest.approx(22222.2, abs=0.1)


def test_batched_flight_equals_single_flights(f99a):
    """Design scales and weights vary within one batch; each run equals its single flight."""
    specs = [s for s in reduced_matrix(trajectories=(3,), metrics=False)
             if s.family == "design"]
    assert len(group_runs(specs)) == 1
    weights = {s.params.get("weight_lb", 0.0) for s in specs}
    assert len(weights) >= 3  # the aircraft file's, and W/S and T/W modes with W changed
    batch = fly_batch(specs, f99a)
    heavy = next(i for i, s in enumerate(specs) if s.params.get("weight_lb", 0.0) > 20000.0)
    for i in (0, 1, heavy):
        s, b = specs[i], batch[i]
        one = fly_one(s, f99a)
        assert b.completed and one.completed
        for k in ("time_s", "north_m", "altitude_m", "true_airspeed_mps"):
            np.testing.assert_array_equal(b.history[k], one.history[k])


@pytest.fixture(scope="module")
def f99a():
    from agility_sim.aircraft import load_aircraft

    return load_aircraft("f99a")


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    """Trajectory 3's reduced matrix with its metrics runs, flown headless on 2 jobs."""
    bags = tmp_path_factory.mktemp("bags")
    specs = reduced_matrix(trajectories=(3,))
    seen = []
    out = run_matrix(specs, bags, jobs=2, headless=True, progress=seen.append)
    return specs, bags, out, seen


def test_reduced_matrix_flies_records_and_reports(study, tmp_path):
    specs, bags, outcomes, seen = study
    assert len(outcomes) == len(specs) == len(seen)
    assert {o.status for o in outcomes} == {"completed"}
    runs = list_runs(bags)
    assert {p.name for p in runs} == {s.run_id for s in specs}
    rec = read_record(bags / "t3-tw_w_fixed+05")
    assert rec.spec.variations == (Variation("tw_w_fixed", 5.0),)
    assert rec.history["time_s"].size > 100 and rec.outputs["time_s"] > 3.0
    if rec.bag:  # recorded to a rosbag2 bag whose metadata names the variation
        meta = (bags / "t3-tw_w_fixed+05" / rec.bag / "metadata.yaml").read_text()
        assert "tw_w_fixed" in meta and "t3-tw_w_fixed+05" in meta

    res, problems = load_results(bags)
    assert not [p for p in problems if "unreadable" in p]
    s = build_report(res, tmp_path, charts=False)
    assert s.runs == len(specs) and not s.failed
    assert s.sign_cells >= 30 and s.sign_fraction >= 0.8
    # Table 25 written with the thesis's rows and columns; baseline within 2 % there
    rows = list(csv.DictReader((tmp_path / "tables" / "table_25.csv").open()))
    assert len(rows) == 100
    base = [r for r in rows if r["level_pct"] == "0.0" and r["variation"] == "tw_w_fixed"]
    assert all(abs(float(r["diff_pct"])) < 2.0 for r in base)
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["sign_agree"] == s.sign_agree
    # magnitudes beside the signs: trajectory 3's reduced matrix feeds Table 5
    t5 = summary["slopes"]["printed"]["by_table"]["5"]
    assert t5["nontrivial"] >= 30 and t5["within_50"] >= t5["within_25"] >= 0.6 * t5["nontrivial"]
    assert all(f["cause"] for f in summary["far_slopes"] if f["table"] == 5)
    md = (tmp_path / "report.md").read_text()
    assert "## Slopes by magnitude" in md and "Within ±25 %" in md
    # Mitchell's T_steer (the 180-deg max-performance turn) and T_roll (90 deg / p_max)
    (m3,) = [r for r in summary["mitchell"] if r["trajectory"] == 3]
    assert 10.0 < m3["t_steer_s"] < 13.0 and m3["t_roll_s"] == pytest.approx(1.125)
    assert m3["t_steer_s"] == pytest.approx(res.metric_si(
        res.record("metrics", 3, "tw_w_fixed", 0.0), "mitchell_t_steer"))
    # composite cells compared part by part: Table 14's M_end/M_corner V/Vc, all three
    parts = {c["name"]: c for c in summary["composite"] if c["table"] == 14}
    assert set(parts) == {"M_end", "M_corner", "V/Vc"}
    assert parts["M_corner"]["cells"] >= 12 and abs(parts["M_corner"]["mean_diff_pct"]) < 0.5
    assert abs(parts["M_end"]["mean_diff_pct"]) < 5.0
    assert (tmp_path / "report.md").read_text().startswith("# Study report")
    # metrics runs feed the Kalviste/Dorn rows of Tables 14 and 17 at M 0.2728
    dt = res.value(14, "kalviste_dt", "tw_w_fixed", 0.0)
    assert dt is not None and 15000 < dt < 40000
    assert res.series(17, "dorn_ea", "ws_s_fixed")[1][2] is not None
    assert len(thesis_table(25).blocks) == 4


def test_rerun_reuses_finished_runs(study):
    specs, bags, _, _ = study
    again = run_matrix(specs, bags, jobs=1, headless=True)
    assert {o.status for o in again} == {"reused"}


def test_a_failed_run_is_reported_and_the_others_continue(tmp_path):
    good = reduced_matrix(trajectories=(3,), metrics=False)[0]
    bad = RunSpec("t3-broken", "trajectory", 3, "design", "max_accel", 0.2728, 10000.0,
                  {**good.params, "unload_load_factor": 7.0}, (Variation("tw_w_fixed", 99.0),),
                  "t3_design")
    out = {o.run_id: o for o in run_matrix([good, bad], tmp_path, jobs=1, headless=True)}
    assert out[good.run_id].status == "completed"
    assert out["t3-broken"].status == "failed" and "unload_load_factor" in out["t3-broken"].reason
    assert read_record(tmp_path / "t3-broken").status == "failed"
    assert group_runs([good, bad]) == [[good], [bad]]


def test_correlate_cli_bad_directory_is_one_line_exit_2(tmp_path):
    p = subprocess.run([str(AGILITY), "correlate", str(tmp_path / "nope"), "--out",
                        str(tmp_path / "o")], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2
    assert p.stderr.count("\n") == 1 and "not a directory" in p.stderr
    (tmp_path / "empty").mkdir()
    p = subprocess.run([str(AGILITY), "correlate", str(tmp_path / "empty"), "--out",
                        str(tmp_path / "o")], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and "no study runs" in p.stderr
