"""Importing JSBSim models and checking them against JSBSim itself (the real jsbsim wheel;
small grids so that each test solves for seconds, not minutes)."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
import yaml
from agility_metrics.jsbsim_import import fdm, fit, flights, survey, validate
from agility_metrics.jsbsim_import.build import PULLUP, TOOL
from agility_sim.aircraft import load_aircraft, parse_aircraft
from agility_sim.units import FT_M

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def t38_small():
    model = fdm.Model("t38")
    s = survey.Survey(model.name, thrust_alt_ft=(0.0, 10000.0, 20000.0),
                      thrust_mach=(0.0, 0.4, 0.8, 1.2))
    survey.engine_tables(model, s)
    survey.aero_trims(model, s, machs=(0.5, 0.7, 0.9), alts=(10000.0, 20000.0))
    limits = flights.measure_limits(model)
    limits["alpha_max_deg"] = max(d["alpha_deg"] for d in s.limits)
    meta = {"name": "T-38 test", "description": "test", "engines": model.engines,
            "version": fdm.jsbsim_version(), "model_path": model.path, "tool": TOOL,
            "seconds": 0.0, "fbw_override": model.fbw_override, "lift_factors": "test",
            "max_power": model.augmentation, "pullup": PULLUP}
    return model, s, fit.aircraft_mapping(s, limits, meta)


def test_pullup_is_jsbsim_in_balance_clean_and_level():
    """The solved pull-up is JSBSim's own state: its normal force is n W and its pitch
    acceleration zero to the solver's bounds, the pitch rate g (n - 1)/V, gear up; solving
    for the load factor at that angle of attack gives the same state back."""
    m = fdm.Model("f16")
    p = m.pullup(0.6, 10000.0, n=3.0)
    assert abs(p.normal_load_factor - 3.0) <= fdm.N_TOL and abs(p.qdot_rps2) <= fdm.QDOT_TOL
    g = m["accelerations/gravity-ft_sec2"]
    assert m["velocities/q-rad_sec"] == pytest.approx(g * 2.0 / p.vt_fps, rel=1e-6)
    assert m["gear/gear-pos-norm"] == 0.0 and m["aero/beta-deg"] == pytest.approx(0.0, abs=1e-9)
    back = m.pullup(0.6, 10000.0, alpha_deg=p.alpha_deg, guess=p)
    assert back.target_nlf == pytest.approx(3.0, abs=1e-4)
    # P_s is V (T cos(alpha) - D)/W with JSBSim's forces at the state
    a = math.radians(p.alpha_deg)
    assert p.ps_fps == pytest.approx(p.vt_fps * (p.thrust_lbf * math.cos(a) - p.drag_lbf)
                                     / p.weight_lbf, rel=1e-9)


def test_f15_maximum_power_is_its_afterburner():
    """JSBSim's F100 (augmethod 2) burns over throttle positions 1..2; the F-15 has no FCS
    throttle law, so its maximum is a command of 2 (the F-16's law doubles the command)."""
    f15, f16 = fdm.Model("f15"), fdm.Model("f16")
    assert f15.max_throttle == 2.0 and "augmethod 2" in f15.augmentation
    assert f16.max_throttle == 1.0
    f15.start(0.6, 10000.0)
    mil = f15.steady_thrust(1.0)
    ab = f15.steady_thrust(2.0)
    assert ab > 1.5 * mil
    assert f15.steady_thrust(2.5) == pytest.approx(ab, rel=1e-3)  # nothing beyond 2
    assert survey.mil_throttle(f15) == 1.0


def test_lift_limit_is_the_stall_bisected():
    """The T-38's lift table peaks at alpha = 0.33 rad: its column's limit is there, to the
    bisection's tolerance, and no pull-up solves just above it."""
    m = fdm.Model("t38")
    done, top, info = survey.column(m, 0.6, 10000.0)
    assert "bisected" in info["source"]
    assert top.alpha_deg == pytest.approx(math.degrees(0.33), abs=0.1)
    assert m.pullup(0.6, 10000.0, n=top.target_nlf + 2 * survey.LIMIT_TOL, guess=top) is None
    # the flown step's peak (a transient) passes the steady limit only a little
    step = flights.pitch_step(m, 0.6, 10000.0, 3.0)
    assert top.normal_load_factor * 0.9 < float(np.max(step[1][step[0] >= 0.25])) \
        < top.normal_load_factor * 1.1


def test_f16_fcs_holds_alpha_low_and_n_high():
    m = fdm.Model("f16")
    lim = flights.measure_limits(m)
    assert lim["fcs_limiter"] and 7.5 < lim["load_factor_max"] < 8.5
    alpha, g_limited = flights.alpha_held(m, 0.6, 10000.0, lim["load_factor_max"])
    assert 10.0 < alpha < 15.0 and not g_limited
    assert flights.alpha_held(m, 0.9, 10000.0, lim["load_factor_max"])[1]
    done, top, info = survey.column(m, 0.6, 10000.0, lim["load_factor_max"])
    assert top.alpha_deg == pytest.approx(alpha, abs=1e-6) and "alpha limiter" in info["source"]


def test_import_writes_a_valid_file_with_its_provenance(t38_small):
    model, s, mapping = t38_small
    text = yaml.safe_dump(mapping, sort_keys=False)
    ac = parse_aircraft(yaml.safe_load(text), "t38-test", text)
    prov = mapping["jsbsim"]
    assert prov["version"] == fdm.jsbsim_version() == "1.3.3"
    assert prov["model"] == "T38" and ac.engines == 2
    assert len(prov["not_trimmed"]) == len(s.failed)
    assert prov["grid"]["trims_tried"] >= len(s.points)
    assert prov["trim_residual_max"]["normal_load_factor"] <= fdm.N_TOL
    assert prov["trim_residual_max"]["qdot_rad_s2"] <= fdm.QDOT_TOL
    assert "published" in prov["limits"]["load_factor_max"]
    assert ac.load_factor_max == pytest.approx(7.33)
    # one lift limit per (Mach, altitude), each in the C_Lmax table, its source named
    lim = prov["lift_limits"]
    assert lim["source"] == ["AAA", "AAA"] and "bisected" in lim["legend"]["A"]
    assert len(s.limits) == 6 and ac.cl_max_altitude is not None
    for d in s.limits:
        v, clamped = ac.cl_max(d["altitude_ft"] * FT_M, d["mach"])
        assert float(v) == pytest.approx(d["cl_max"], abs=1e-4) and not bool(clamped)
        assert d["alpha_deg"] == pytest.approx(math.degrees(0.33), abs=0.1)  # the stall


def test_imported_tables_reproduce_the_pullups(t38_small):
    """The file's drag at a solved C_L, Mach and altitude is JSBSim's there (its layer of the
    polar passes through the pull-ups), and its thrust is JSBSim's."""
    model, s, mapping = t38_small
    ac = parse_aircraft(mapping, "t38-test")
    fitted = [p for p in s.points if p.mach in ac.drag_polar.y]
    assert len(fitted) >= 60
    err = np.array([float(ac.drag_polar.fields(p.altitude_ft * FT_M, p.cl, p.mach)[0][0])
                    / p.cd - 1 for p in fitted])
    # piecewise linear on a 0.025 grid of C_L: exact to rounding mostly, a few per cent in
    # the cells where JSBSim's drag bends hardest (near the stall)
    assert np.median(np.abs(err)) < 1e-3 and np.max(np.abs(err)) < 0.03
    (idle, mil, mx), _ = ac.thrust_n.fields(10000.0 * FT_M, 0.8)
    assert mx / 4.4482216152605 == pytest.approx(s.thrust_lbf["max"][1, 2], rel=1e-4)
    assert idle <= mil < mx
    model.start(0.8, 10000.0)
    assert model.steady_thrust(1.0) == pytest.approx(s.thrust_lbf["max"][1, 2], rel=1e-3)


@pytest.mark.parametrize("name, mach, alt_ft", [("f16", 0.6, 10000.0), ("f15", 0.9, 20000.0)])
def test_point_mass_matches_jsbsim(name, mach, alt_ft):
    """A subset of docs/aircraft/jsbsim_validation.md: JSBSim solved again here, the
    point-mass numbers from the bundled file, every steady quantity within 3 %."""
    ac = load_aircraft(name)
    model = fdm.Model(name)
    fcs = bool(flights.measure_limits(model)["fcs_limiter"])
    j = validate.jsbsim_condition(model, mach, alt_ft, ac.load_factor_max, fcs)
    p = validate.point_condition(ac, mach, alt_ft)
    for key in validate.STEADY:
        assert p[key] == pytest.approx(j[key], rel=0.03), key
    assert j["ps_1g_fps"] > 300.0 and 2.0 < j["n_sustained"] <= j["n_instantaneous"]


def test_the_core_runs_without_jsbsim():
    code = ("import sys; from agility_sim.aircraft import load_aircraft; "
            "from agility_sim.sim import Simulation; import agility_metrics.point as p; "
            "ac = load_aircraft('f16'); p.point_performance(ac, 3048.0, 0.6); "
            "sys.exit(1 if 'jsbsim' in sys.modules else 0)")
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0


def test_unknown_model_and_bad_path_are_one_line():
    with pytest.raises(fdm.UnknownNameError) as exc:
        fdm.resolve_model("f99")
    assert "f16" in str(exc.value) and "T38" in str(exc.value)
    with pytest.raises(fdm.ImportFailure, match="not a JSBSim aircraft"):
        fdm.resolve_model("/nonexistent/dir")
    assert fdm.resolve_model("t38")[0] == "T38"
    root = fdm.jsbsim_root() / "aircraft" / "f15"
    assert fdm.resolve_model(str(root))[0] == "f15"
    assert fdm.resolve_model(str(root / "f15.xml"))[0] == "f15"


def test_max_level_mach_bisection_is_consistent():
    from agility_metrics.point import level_forces

    ac = load_aircraft("f16")
    m, at_edge = validate.point_max_mach(ac, 10000.0)
    h = 10000.0 * FT_M
    assert not at_edge and m < ac.mach_max
    assert float(level_forces(ac, h, m * 0.999, 1.0).specific_excess_power_mps) >= 0
    assert float(level_forces(ac, h, m * 1.001, 1.0).specific_excess_power_mps) < 0
    # the F-15's file ends where JSBSim's F-15 still flies level at altitude: flagged
    f15 = load_aircraft("f15")
    prov = yaml.safe_load(f15.text)["jsbsim"]["mach_grid_end"]
    assert prov["mach"] == f15.mach_max
    top, edge = validate.point_max_mach(f15, 35000.0)
    assert edge == prov["level_flight_there"] and (not edge or top == f15.mach_max)
