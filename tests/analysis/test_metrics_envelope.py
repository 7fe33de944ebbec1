"""``agility envelope``: every chart is a PNG with a CSV that holds the expected numbers.

The CSV values are checked against ``agility_metrics.point_metrics`` (the functions behind
``agility point``) at grid points, and the batched combat-cycle map against the same
combat cycle flown on its own.
"""

from __future__ import annotations

import csv
import math
import pathlib
import subprocess

import numpy as np
import pytest
from agility_metrics.envelope import check_grid, make_envelope
from agility_metrics.envelope.trajectory_charts import MAP_DT_S
from agility_metrics.maneuver_metrics import compute_maneuver_metrics, metric_context
from agility_metrics.point_metrics import point_metrics
from agility_sim.aircraft import load_aircraft
from agility_sim.errors import InputRangeError
from agility_sim.maneuvers import build_maneuver, fly
from agility_sim.units import DEG_RAD as DEG
from agility_sim.units import FT_M as FT
from agility_sim.units import KT_MPS

pytestmark = pytest.mark.slow

AGILITY = pathlib.Path(__file__).resolve().parents[2] / "agility"
ALTS = (5000.0, 10000.0, 20000.0)
MACHS = (0.3, 0.5, 0.7, 0.9)
CHARTS = ("herbst_mach", "torsional_agility_mach", "ps_torsional_agility",
          "torsional_agility_alt_mach", "axial_agility_alt_mach", "axial_agility_mach",
          "mcatee_accel_alt_mach", "doghouse", "mcatee_dst", "dt_alt_mach",
          "v_over_vc_alt_mach", "cct_alt_mach", "v_over_vc_heading", "dt_heading", "dt_mach",
          "model_cl_alpha", "model_drag_due_to_lift", "model_cd0_mach",
          "model_speedbrake_cd_mach", "model_cl_max_mach", "model_thrust_altitude",
          "model_idle_thrust_altitude", "model_roll_capture", "model_ps_transition")


@pytest.fixture(scope="module")
def f99a():
    return load_aircraft("f99a")


@pytest.fixture(scope="module")
def charts(f99a, tmp_path_factory):
    out = tmp_path_factory.mktemp("envelope")
    paths = make_envelope(f99a, out, ALTS, MACHS, 10000.0, progress=False)
    return out, paths


def _rows(path: pathlib.Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _value(rows, **match) -> dict[str, str]:
    for r in rows:
        if all(math.isclose(float(r[k]), v, rel_tol=1e-9) for k, v in match.items()):
            return r
    raise AssertionError(f"no row {match}")


def test_every_chart_is_a_png_with_a_csv(charts):
    from agility_metrics.study.figure_list import FIGURES

    out, paths = charts
    assert sorted(p.stem for p in paths) == sorted(CHARTS)
    # every envelope chart named in the thesis's list of figures is drawn
    named = {o.split(":", 1)[1] for f in FIGURES for o in f.ours if o.startswith("envelope:")}
    assert named <= set(CHARTS)
    for stem in CHARTS:
        png = out / f"{stem}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10000
        rows = _rows(out / f"{stem}.csv")
        assert rows, stem


def test_maps_agree_with_agility_point(f99a, charts):
    out, _ = charts
    ta = _rows(out / "torsional_agility_alt_mach.csv")
    aa = _rows(out / "axial_agility_alt_mach.csv")
    mc = _rows(out / "mcatee_accel_alt_mach.csv")
    for alt in ALTS:
        for mach in MACHS:
            d = point_metrics(f99a, alt * FT, mach)
            r = _value(ta, altitude_ft=alt, mach=mach)
            assert float(r["ta_inst_deg_s2"]) == pytest.approx(
                float(d["torsional_agility_rad_s2"]) / DEG, rel=1e-9)
            assert float(r["ta_sust_deg_s2"]) == pytest.approx(
                float(d["torsional_agility_sustained_rad_s2"]) / DEG, rel=1e-9)
            r = _value(aa, altitude_ft=alt, mach=mach)
            assert float(r["aa_ft_s2"]) == pytest.approx(float(d["axial_agility_mps2"]) / FT,
                                                         rel=1e-9)
            r = _value(mc, altitude_ft=alt, mach=mach)
            assert float(r["accel_1g_kcas_s"]) == pytest.approx(
                float(d["mcatee_accel_1g_mps2"]) / KT_MPS, rel=1e-9)
            assert float(r["bleed_max_g_kcas_s"]) == pytest.approx(
                float(d["mcatee_bleed_rate_mps2"]) / KT_MPS, rel=1e-9)


def test_line_charts_agree_with_agility_point(f99a, charts):
    out, _ = charts
    herbst = [r for r in _rows(out / "herbst_mach.csv") if r["series"] == "max available"]
    dog = [r for r in _rows(out / "doghouse.csv") if r["kind"] == "boundary"]
    for r in herbst[::10]:
        d = point_metrics(f99a, 10000.0 * FT, float(r["mach"]))
        assert float(r["herbst_turn_deg_s2"]) == pytest.approx(
            float(d["herbst_turn_rad_s2"]) / DEG, rel=1e-9, abs=1e-12)
        assert float(r["herbst_axial_ft_s3"]) == pytest.approx(
            float(d["herbst_axial_mps3"]) / FT, rel=1e-9, abs=1e-12)
    for r in dog[::10]:
        d = point_metrics(f99a, 10000.0 * FT, float(r["mach"]))
        assert float(r["turn_rate_deg_s"]) == pytest.approx(
            float(d["mcatee_turn_rate_rad_s"]) / DEG, rel=1e-9)
    # the doghouse peaks at the corner: M 0.6395, 26.65 deg/s (Table 13)
    best = max(dog, key=lambda r: float(r["turn_rate_deg_s"]))
    assert float(best["turn_rate_deg_s"]) == pytest.approx(26.65, rel=0.01)


def test_mcatee_dst_plot_ends_on_tables_20_to_22(f99a, charts):
    """Each Mach line of the DST plot runs from the 1-g acceleration (zero turn rate) to the
    max-g bleed rate at the available load factor: Tables 20-22's rates at its ends."""
    from agility_metrics.envelope.point_charts import dst_data

    mm, nn, rate, cas = dst_data(f99a, 10000.0 * FT, (0.2728, 0.4, 0.8))
    assert rate[:, 0] == pytest.approx(0.0, abs=1e-9)
    assert cas[:, 0] == pytest.approx([19.59, 20.91, 21.69], abs=0.01)  # 1-g acceleration
    assert cas[:, -1] == pytest.approx([14.09, 1.186, -19.87], abs=0.01)  # max-g bleed
    assert nn[2, -1] == pytest.approx(10.0)
    assert np.all(np.diff(rate, axis=1) > 0) and np.all(np.diff(cas, axis=1) < 0)
    out, _ = charts
    rows = _rows(out / "mcatee_dst.csv")
    assert {float(r["mach"]) for r in rows} == {0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9}


def test_model_curves_are_the_aircraft_files_numbers(f99a, charts):
    """Figs. 12-19, 21: the model's own tables, read back through the aircraft."""
    out, _ = charts
    cl = _rows(out / "model_cl_alpha.csv")
    r = _value(cl, alpha_deg=float(cl[10]["alpha_deg"]))
    assert float(r["cl_m0.4"]) == pytest.approx(3.056 * float(r["alpha_deg"]) * DEG, rel=1e-3)
    assert max(float(x["cl_m0.4"]) for x in cl) == pytest.approx(1.6, rel=1e-3)  # C_Lmax
    cap = _rows(out / "model_roll_capture.csv")
    for n, t in ((1.82, 3.84), (8.68, 6.35), (10.0, 6.80)):
        got = np.interp(n, [float(x["load_factor"]) for x in cap],
                        [float(x["capture_time_s"]) for x in cap])
        assert got == pytest.approx(t, abs=0.01)
    th = _rows(out / "model_thrust_altitude.csv")
    t0, _ = f99a.thrust_n.fields(np.array([0.0]), np.array([0.2728]))
    assert float(_value(th, altitude_ft=0.0)["max_m0.2728_lbf"]) == pytest.approx(
        float(t0[2][0]) / 4.4482216152605, rel=1e-9)
    ps = _rows(out / "model_ps_transition.csv")[0]
    assert (float(ps["ps_transition_s"]), float(ps["spool_s"]), float(ps["speedbrake_s"])) \
        == (2.0, 4.0, 1.0)


def test_dt_against_heading_change(f99a, charts):
    """The Fig. 4 format: DT at each heading change; at 180 deg it is the map's DT."""
    out, _ = charts
    rows = _rows(out / "dt_heading.csv")
    dt_map = _rows(out / "dt_alt_mach.csv")
    for mach in {float(r["mach"]) for r in rows}:
        line = sorted((float(r["heading_change_deg"]), float(r["dt_ft_s"])) for r in rows
                      if float(r["mach"]) == mach and r["dt_ft_s"])
        assert [p for p, _ in line] == [float(x) for x in range(15, 181, 15)]
        assert all(b > a for (_, a), (_, b) in zip(line, line[1:], strict=False))
        full = float(_value(dt_map, altitude_ft=10000.0, mach=mach)["dt_ft_s"])
        assert line[-1][1] == pytest.approx(full, rel=1e-9)


def test_combat_cycle_map_equals_single_flights(f99a, charts):
    out, _ = charts
    rows = _rows(out / "dt_alt_mach.csv")
    man = build_maneuver("combat_cycle", {"max_time_s": 30.0})
    for alt, mach in ((10000.0, 0.5), (20000.0, 0.9)):
        r = _value(rows, altitude_ft=alt, mach=mach)
        # the same flight alone at the map's step, and at the flights' 0.01 s (within 0.6 %)
        for dt, rel in ((MAP_DT_S, 1e-9), (0.01, 6e-3)):
            h = fly(man, f99a, dt, mach=mach, altitude_ft=alt).single()
            m = compute_maneuver_metrics(man.name, h, None, metric_context(f99a, man.name, h,
                                                                          man.params))
            assert float(r["dt_ft_s"]) == pytest.approx(m["dt_m_s"].value / FT, rel=rel)
            assert float(r["v_over_vc"]) == pytest.approx(m["v_over_vc"].value, rel=rel)
            assert float(r["combat_cycle_time_s"]) == pytest.approx(
                m["combat_cycle_time_s"].value, rel=rel)


def test_fixed_g_dt_is_a_level_turn_at_that_g(charts):
    """DT vs Mach with N_z contours: at one Mach, a harder turn has a smaller DT."""
    out, _ = charts
    rows = [r for r in _rows(out / "dt_mach.csv") if r["series"] == "N_z"]
    assert rows
    for r in rows:
        assert float(r["dt_ft_s"]) > 0
    by_n = {}
    for r in rows:
        by_n.setdefault(float(r["load_factor"]), []).append(float(r["dt_ft_s"]))
    ns = sorted(by_n)
    # at one Mach, more g -> smaller DT
    common = [r["mach"] for r in rows if float(r["load_factor"]) == ns[0]]
    for mach in common:
        vals = [float(r["dt_ft_s"]) for r in rows if r["mach"] == mach]
        assert vals == sorted(vals, reverse=True)


def test_bad_grids_are_one_line_errors(f99a, tmp_path):
    with pytest.raises(InputRangeError):
        check_grid(f99a, [10000.0], [0.5, 0.6])
    with pytest.raises(InputRangeError):
        check_grid(f99a, [0.0, 90000.0], [0.5, 0.6])
    with pytest.raises(InputRangeError):
        check_grid(f99a, [0.0, 1000.0], [0.5, 3.0])
    proc = subprocess.run([str(AGILITY), "envelope", "--out", str(tmp_path / "x"), "--mach",
                           "0.5", "9", "--quiet"], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "--mach" in proc.stderr


def test_thesis_controls_reproduce_table_15_and_the_aircraft_limits_cost_time(f99a):
    """--controls thesis flies the combat cycle as Tables 14-16 were flown (no control-rate
    limits): Table 15's DT 25,701 ft s and CCT 11.3 s at M 0.4, 10,000 ft, within 10 %; at
    the aircraft's own limits the roll-in costs time, so DT and CCT are larger."""
    from agility_metrics.envelope.trajectory_charts import fly_combat_cycles

    alt, mach = np.array([10000.0]), np.array([0.4])
    thesis = fly_combat_cycles(f99a, alt, mach, progress=False, controls="thesis")
    own = fly_combat_cycles(f99a, alt, mach, progress=False)
    assert thesis.dt_m_s[0, 0] / FT == pytest.approx(25701.0, rel=0.10)
    assert thesis.cct_s[0, 0] == pytest.approx(11.3, rel=0.10)
    assert own.dt_m_s[0, 0] > thesis.dt_m_s[0, 0] and own.cct_s[0, 0] > thesis.cct_s[0, 0]


def test_unknown_controls_is_a_one_line_error(tmp_path):
    r = subprocess.run([str(AGILITY), "envelope", "--out", str(tmp_path), "--controls", "x"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "controls" in r.stderr and "Traceback" not in r.stderr


def test_no_progress_bar_off_a_terminal():
    """Under pytest stderr is captured, not a terminal: no bar, so no ``\\r`` frames."""
    from agility_metrics.envelope.trajectory_charts import _progress

    cb, close = _progress("combat cycles", True)
    assert cb is None
    close()
