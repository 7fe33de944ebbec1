"""Sweep spec validation, designs, per-design C_Lmax/n_max scales and the sensitivity
analysis (no cluster: see test_sweep_dask.py)."""

from __future__ import annotations

import copy
import math
import subprocess

import numpy as np
import pyarrow as pa
import pytest
import yaml
from agility_metrics.sweep import analysis
from agility_metrics.sweep.design import build_designs, design_count, factors_of
from agility_metrics.sweep.spec import EXAMPLE, SpecError, load_spec, parse_spec
from agility_sim.aircraft import load_aircraft, parse_aircraft
from agility_sim.maneuvers import build_maneuver, fly
from agility_sim.state import Design
from agility_sim.units import LBF_N
from conftest import AGILITY


def _spec(**changes):
    d = yaml.safe_load(EXAMPLE)
    for k, v in changes.items():
        d[k] = v
    return d


def test_example_and_bundled_specs_parse():
    s = parse_spec(yaml.safe_load(EXAMPLE), "example.yaml")
    assert s.method == "latin_hypercube" and s.samples == 32
    assert [m.label for m in s.maneuvers] == ["combat_cycle", "accel"]
    t = load_spec("thesis")
    assert t.method == "one_at_a_time" and t.aircraft == ("f99a",)


@pytest.mark.parametrize("change, needle", [
    ({"design": {"method": "grid"}}, "design.method: 'grid' is not one of one_at_a_time, "
                                     "full_factorial, latin_hypercube, sobol"),
    ({"parameters": [{"name": "thrust", "range": [0.9, 1.1]}]},
     "parameters[0].name: 'thrust' is not one of thrust_scale"),
    ({"parameters": [{"name": "thrust_scale", "range": [0.9, 11]}]},
     "parameters[0].range: 11 is not a number in 0.1..5"),
    ({"parameters": [{"name": "thrust_scale"}]}, "parameters[0].range: missing"),
    ({"design": {"method": "sobol", "samples": 24}}, "design.samples: 24 is not a power of 2"),
    ({"maneuvers": [{"name": "loop"}]}, "maneuvers[0].name: 'loop' is not one of"),
    ({"maneuvers": [{"name": "combat_cycle", "params": {"heading_change_deg": 0}}]},
     "maneuvers[0].params: heading_change_deg"),
    ({"aircraft": ["no_such_plane"]}, "aircraft:"),
    ({"point_metrics": ["nope"]}, "point_metrics: 'nope' is not one of herbst_axial_mps3"),
    ({"colour": 1}, "colour: unknown key; allowed: name, aircraft"),
])
def test_bad_specs_name_the_key_and_the_allowed_values(change, needle):
    with pytest.raises(SpecError) as e:
        parse_spec(_spec(**change), "s.yaml")
    msg = str(e.value)
    assert msg.startswith("s.yaml: ") and needle in msg and "\n" not in msg


@pytest.mark.slow
def test_cli_bad_spec_is_one_line_exit_2(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text(yaml.safe_dump(_spec(design={"method": "grid"})))
    r = subprocess.run([str(AGILITY), "sweep", str(p), "--out", str(tmp_path / "o")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "design.method" in lines[0] and "Traceback" not in r.stderr


def test_one_at_a_time_designs_as_the_thesis():
    d = _spec(design={"method": "one_at_a_time"}, aircraft=["f99a"], parameters=[
        {"name": "thrust_scale", "levels_pct": [-10, -5, 5, 10]},
        {"name": "weight_scale", "label": "tw_weight", "inverse": True,
         "levels_pct": [-10, 10]}])
    s = parse_spec(d, "oat.yaml")
    t = build_designs(s)
    assert design_count(s) == 1 + 4 + 2 == len(t["design_id"])
    assert t["oat_parameter"][0] == "baseline"
    f = factors_of(s, t, np.arange(7))
    # the thesis's T/W +10 % at fixed thrust: W = W0 / 1.1
    i = [k for k in range(7) if t["oat_parameter"][k] == "tw_weight"
         and t["oat_level_pct"][k] == 10.0][0]
    assert f["weight_scale"][i] == pytest.approx(1 / 1.1, rel=1e-15)
    assert f["thrust_scale"][i] == 1.0
    j = t["oat_parameter"].index("thrust_scale")
    assert f["thrust_scale"][j] == pytest.approx(0.9) and f["weight_scale"][j] == 1.0


def test_factorial_lhs_and_sobol_designs():
    two = [{"name": "thrust_scale", "range": [0.8, 1.2]},
           {"name": "altitude_ft", "range": [5000, 20000]}]
    ff = parse_spec(_spec(design={"method": "full_factorial", "levels": 3}, parameters=two), "f")
    t = build_designs(ff)
    assert len(t["design_id"]) == 9
    assert sorted(set(t["thrust_scale"])) == pytest.approx([0.8, 1.0, 1.2])
    lhs = parse_spec(_spec(design={"method": "latin_hypercube", "samples": 10, "seed": 3},
                           parameters=two), "l")
    t = build_designs(lhs)
    # Latin hypercube: one sample in each of the 10 strata of every parameter
    strata = np.floor((t["altitude_ft"] - 5000) / 1500).astype(int)
    assert sorted(strata) == list(range(10))
    assert np.array_equal(build_designs(lhs)["altitude_ft"], t["altitude_ft"])  # the seed decides
    sob = parse_spec(_spec(design={"method": "sobol", "samples": 8}, parameters=two), "s")
    t = build_designs(sob)
    assert len(t["design_id"]) == 8 * 4
    blk = np.array(t["sobol_block"])
    a, b = np.flatnonzero(blk == "A"), np.flatnonzero(blk == "B")
    ab = np.flatnonzero(blk == "AB:altitude_ft")
    assert np.array_equal(t["thrust_scale"][ab], t["thrust_scale"][a])
    assert np.array_equal(t["altitude_ft"][ab], t["altitude_ft"][b])


def _edited_aircraft(cl_scale: float, n_scale: float):
    """The F-99A with its file's C_Lmax row and n_max really edited (independent of the
    sweep's scaling)."""
    ac = load_aircraft("f99a")
    data = yaml.safe_load(ac.text)
    data = copy.deepcopy(data)
    aero = data["aerodynamics"]["cl_max"]
    vals = aero["values"] if isinstance(aero, dict) else aero
    new = [float(v) * cl_scale for v in vals]
    if isinstance(aero, dict):
        aero["values"] = new
    else:
        data["aerodynamics"]["cl_max"] = new
    data["configuration"]["load_factor_max"] = data["configuration"]["load_factor_max"] * n_scale
    return parse_aircraft(data, "edited", yaml.safe_dump(data))


@pytest.mark.slow
def test_cl_max_and_n_max_scales_match_an_edited_aircraft_file():
    """The core's per-design C_Lmax and n_max scales, four designs in one batch, fly as
    the aircraft file with its C_Lmax row and n_max edited."""
    ac = load_aircraft("f99a")
    scales = [(1.0, 1.0), (0.85, 1.0), (1.0, 0.5), (1.1, 0.6)]
    man = build_maneuver("combat_cycle", {"heading_change_deg": 45.0})
    cl, nm = (np.array(v) for v in zip(*scales, strict=True))
    batch = fly(man, ac, mach=np.full(4, 0.5), design=Design(cl_max_scale=cl, n_max_scale=nm))
    peak_g = []
    for i, (c, n) in enumerate(scales):
        ours = batch.single(i)
        want = fly(man, _edited_aircraft(c, n), mach=0.5).single(0)
        assert ours["time_s"].size == want["time_s"].size
        for k in ("load_factor", "true_airspeed_mps", "heading_rad"):
            np.testing.assert_allclose(ours[k], want[k], rtol=1e-12, atol=1e-12)
        peak_g.append(float(np.max(ours["normal_load_factor"])))
    # less C_Lmax or less n_max: less g in the max-g turn; n_max 0.5 x 10 = 5 holds
    assert peak_g[1] < peak_g[0] and peak_g[2] < peak_g[0]
    assert peak_g[2] == pytest.approx(0.5 * ac.load_factor_max, abs=0.01)


def test_point_metrics_scales_match_an_edited_aircraft_file():
    """Per-point C_Lmax and n_max scales of the point metrics, as the edited file."""
    from agility_metrics.point_metrics import point_metrics

    ac = load_aircraft("f99a")
    scales = [(1.0, 1.0), (0.85, 1.0), (1.0, 0.5), (1.1, 0.6)]
    cl, nm = (np.array(v) for v in zip(*scales, strict=True))
    h, m = np.full(4, 3048.0), np.full(4, 0.6)
    ours = point_metrics(ac, h, m, cl_max_scale=cl, n_max_scale=nm)
    for i, (c, n) in enumerate(scales):
        want = point_metrics(_edited_aircraft(c, n), h[i], m[i])
        for k, v in want.items():
            np.testing.assert_allclose(ours[k][i], v, rtol=1e-9, atol=1e-12, err_msg=k)
    assert ours["mcatee_turn_rate_rad_s"][1] < ours["mcatee_turn_rate_rad_s"][0]


def test_weight_scale_is_the_files_weight_times_the_scale():
    ac = load_aircraft("f99a")
    assert ac.weight_n / LBF_N * 1.1 == pytest.approx(22000.0, rel=1e-3)


def _oat_table(levels, values):
    n = len(levels)
    return pa.table({"design_id": np.arange(n), "aircraft": ["f99a"] * n,
                     "thrust_scale": 1 + np.array(levels) / 100,
                     "oat_parameter": ["baseline"] + ["thrust_scale"] * (n - 1),
                     "oat_level_pct": np.array(levels, float),
                     "t.out.time_s": np.array(values, float),
                     "t.out.time_s.valid": np.ones(n, bool)})


def test_oat_slopes_are_the_thesis_fit():
    s = parse_spec(_spec(design={"method": "one_at_a_time"},
                         parameters=[{"name": "thrust_scale",
                                      "levels_pct": [-10, -5, 5, 10]}]), "o")
    # y = 100 (v / v0 - 1) = -0.5 x exactly: slope -0.5, R^2 1
    levels = [0, -10, -5, 5, 10]
    vals = [10 * (1 - 0.005 * x) for x in levels]
    rows = analysis.slopes(s, _oat_table(levels, vals))
    assert len(rows) == 1
    assert rows[0]["slope"] == pytest.approx(-0.5, rel=1e-12)
    assert rows[0]["r2"] == pytest.approx(1.0, abs=1e-12)


def test_linear_sensitivities_recover_a_plane():
    s = parse_spec(_spec(parameters=[{"name": "thrust_scale", "range": [0.9, 1.1]},
                                     {"name": "weight_scale", "range": [0.9, 1.1]}]), "l")
    rng = np.random.default_rng(0)
    x1, x2 = rng.uniform(0.9, 1.1, 40), rng.uniform(0.9, 1.1, 40)
    y = 3.0 + 2.0 * x1 - 1.0 * x2
    t = pa.table({"design_id": np.arange(40), "aircraft": ["f99a"] * 40, "thrust_scale": x1,
                  "weight_scale": x2, "t.out.time_s": y, "t.out.time_s.valid": np.ones(40, bool),
                  "m.dt_m_s": 5 * y + 1, "m.dt_m_s.valid": np.ones(40, bool)})
    rows = {r["parameter"]: r for r in analysis.linear_sensitivities(s, t)
            if r["response"] == "t.out.time_s"}
    assert rows["thrust_scale"]["coefficient"] == pytest.approx(2.0, rel=1e-9)
    assert rows["weight_scale"]["coefficient"] == pytest.approx(-1.0, rel=1e-9)
    assert rows["thrust_scale"]["r2"] == pytest.approx(1.0, abs=1e-12)
    mets, outs, r = analysis.correlations(s, t)
    assert mets == ["m.dt_m_s"] and outs == ["t.out.time_s"] and r[0, 0] == pytest.approx(1.0)
    p = analysis.predicts(mets, outs, r)
    assert p[0]["predicts"] and p[0]["best_output"] == "t.out.time_s"


def test_sobol_estimators_on_the_ishigami_function():
    """The Ishigami function's indices are known in closed form (a = 7, b = 0.1)."""
    from scipy.stats import qmc

    a_, b_ = 7.0, 0.1
    n, k = 2 ** 14, 3
    u = qmc.Sobol(d=2 * k, scramble=True, rng=np.random.default_rng(1)).random(n)
    x = -math.pi + 2 * math.pi * u

    def f(z):
        return np.sin(z[:, 0]) + a_ * np.sin(z[:, 1]) ** 2 + b_ * z[:, 2] ** 4 * np.sin(z[:, 0])

    xa, xb = x[:, :k], x[:, k:]
    fab = []
    for j in range(k):
        m = xa.copy()
        m[:, j] = xb[:, j]
        fab.append(f(m))
    s1, st = analysis.sobol_estimates(f(xa), f(xb), np.vstack(fab))
    v = a_ ** 2 / 8 + b_ * math.pi ** 4 / 5 + b_ ** 2 * math.pi ** 8 / 18 + 0.5
    v1 = 0.5 * (1 + b_ * math.pi ** 4 / 5) ** 2
    v2 = a_ ** 2 / 8
    v13 = b_ ** 2 * math.pi ** 8 * (1 / 18 - 1 / 50)
    np.testing.assert_allclose(s1, [v1 / v, v2 / v, 0.0], atol=0.02)
    np.testing.assert_allclose(st, [(v1 + v13) / v, v2 / v, v13 / v], atol=0.02)


def test_point_metrics_take_every_scale_factor():
    """Point metrics of designs with C_Lmax, roll-rate and spool-time scales: the AA's
    transition time is max(P_s change time x scale, speed-brake time), the TA falls with
    the roll rate, the turn rate with C_Lmax (where lift-limited)."""
    from agility_metrics.sweep.spec import SCALE_FACTORS
    from agility_metrics.sweep.tasks import point_columns

    s = parse_spec(_spec(point_metrics="all"), "p")
    ac = load_aircraft("f99a")
    f = {k: np.ones(3) for k in SCALE_FACTORS}
    f["spool_time_scale"] = np.array([1.0, 0.5, 2.0])
    f["roll_rate_scale"] = np.array([1.0, 1.0, 0.5])
    f["cl_max_scale"] = np.array([1.0, 0.8, 1.0])
    cols = {"design_id": np.arange(3)}
    point_columns(s, ac, f, cols)
    assert cols["point.error"] == [""] * 3
    tt = cols["point.axial_agility_transition_time_s"]
    want = np.maximum(ac.ps_transition_time_s * f["spool_time_scale"], ac.speedbrake_time_s)
    np.testing.assert_array_equal(tt, want)
    assert cols["point.torsional_agility_rate_limit_rad_s2"][2] < \
        cols["point.torsional_agility_rate_limit_rad_s2"][0]
    assert cols["point.mcatee_turn_rate_rad_s"][1] < cols["point.mcatee_turn_rate_rad_s"][0]


@pytest.mark.slow
def test_the_thesis_spec_flies_the_studys_runs(tmp_path):
    """Trajectory 3 of the bundled thesis spec at T/W +10 % (thrust) is the study's run
    t3-tw_w_fixed+10: the same flight, so the same outputs (to a batch's rounding)."""
    import dataclasses

    from agility_metrics.study.headless import fly_one
    from agility_metrics.study.matrix import build_matrix
    from agility_metrics.sweep.run import read_table, run_sweep
    from agility_metrics.trajectory import trajectory_outputs

    thesis = load_spec("thesis")
    t3 = next(m for m in thesis.maneuvers if m.label == "t3")
    tw = next(p for p in thesis.parameters if p.label == "tw_w_fixed")
    spec = dataclasses.replace(thesis, maneuvers=(t3,), point_metrics=(),
                               parameters=(dataclasses.replace(tw, levels_pct=(0.0, 10.0)),))
    run_sweep(spec, tmp_path)
    t = read_table(tmp_path).to_pydict()
    assert t["oat_level_pct"] == [0.0, 10.0]
    study = {s.run_id: s for s in build_matrix(trajectories=(3,), metrics=False,
                                               control=False)}
    ac = load_aircraft("f99a")
    for i, rid in enumerate(("t3-baseline", "t3-tw_w_fixed+10")):
        want = trajectory_outputs(fly_one(study[rid], ac).history)
        for k in ("time_s", "downrange_m", "altitude_m", "energy_ratio"):
            assert t[f"t3.out.{k}"][i] == pytest.approx(want[k], rel=1e-9), (rid, k)


def test_a_maneuver_only_for_some_parameters(tmp_path):
    """``only``: flown for the baseline and the designs varying the listed parameters; the
    others are null, not valid, and say why."""
    from agility_metrics.sweep.run import read_table, run_sweep

    d = _spec(design={"method": "one_at_a_time"}, point_metrics="none",
              maneuvers=[{"name": "combat_cycle", "label": "cc", "only": ["thrust_scale"],
                          "params": {"heading_change_deg": 20}}],
              parameters=[{"name": "thrust_scale", "levels_pct": [10]},
                          {"name": "weight_scale", "levels_pct": [10]}],
              run={"dt_s": 0.02})
    s = parse_spec(d, "only.yaml")
    run_sweep(s, tmp_path)
    t = read_table(tmp_path).to_pydict()
    assert t["oat_parameter"] == ["baseline", "thrust_scale", "weight_scale"]
    assert t["cc.completed"] == [True, True, False]
    assert t["cc.error"] == ["", "", "not flown: only for thrust_scale"]
    assert t["cc.out.time_s"][2] is None and not t["cc.out.time_s.valid"][2]
    assert t["cc.out.time_s"][0] is not None
    bad = _spec(maneuvers=[{"name": "combat_cycle", "only": ["thrust_scale"]}])
    with pytest.raises(SpecError, match="maneuvers.0..only: only for design.method"):
        parse_spec(bad, "x")
