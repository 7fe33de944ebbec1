"""Importing JSBSim models and checking them against JSBSim itself (the real jsbsim wheel;
small grids so that each test trims for seconds, not minutes)."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
import yaml
from agility_metrics.jsbsim_import import fdm, fit, flights, survey, validate
from agility_metrics.jsbsim_import.build import TOOL
from agility_sim.aircraft import parse_aircraft
from agility_sim.units import FT_M

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def t38_small():
    model = fdm.Model("t38")
    s = survey.Survey(model.name, thrust_alt_ft=(0.0, 10000.0, 20000.0),
                      thrust_mach=(0.0, 0.4, 0.8, 1.2))
    survey.engine_tables(model, s)
    survey.aero_trims(model, s, machs=(0.5, 0.7, 0.9), alts=(10000.0, 20000.0),
                      factors=(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0))
    limits = flights.measure_limits(model)
    limits["alpha_max_deg"] = max(p.alpha_deg for p in s.points)
    meta = {"name": "T-38 test", "description": "test", "engines": model.engines,
            "version": fdm.jsbsim_version(), "model_path": model.path, "tool": TOOL,
            "seconds": 0.0, "fbw_override": model.fbw_override,
            "lift_factors": [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]}
    return model, s, fit.aircraft_mapping(s, limits, meta)


def test_import_writes_a_valid_file_with_its_provenance(t38_small):
    model, s, mapping = t38_small
    text = yaml.safe_dump(mapping, sort_keys=False)
    ac = parse_aircraft(yaml.safe_load(text), "t38-test", text)
    prov = mapping["jsbsim"]
    assert prov["version"] == fdm.jsbsim_version() == "1.3.3"
    assert prov["model"] == "T38" and ac.engines == 2
    # every failure is listed, none is silently in the tables
    assert len(prov["not_trimmed"]) == len(s.failed) > 0
    assert prov["grid"]["trims_tried"] >= len(s.points) + len(s.failed)
    assert prov["trim_residual_max"]["udot_ft_s2"] <= survey.UDOT_TOL
    # T-38: published limits, no FCS g-limiter in the model
    assert "published" in prov["limits"]["load_factor_max"]
    assert ac.load_factor_max == pytest.approx(7.33)


def test_imported_tables_reproduce_the_trims(t38_small):
    """The file's drag at a trimmed C_L and Mach is JSBSim's trimmed drag there (the trims at
    or below 20,000 ft that the polar passes through), and its thrust is JSBSim's."""
    model, s, mapping = t38_small
    ac = parse_aircraft(mapping, "t38-test")
    fitted = [p for p in s.points if p.mach in ac.drag_polar.y]  # Machs with 3+ trims
    assert len(fitted) >= 6
    for p in fitted:
        (cd,), _ = ac.drag_polar.fields(p.cl, p.mach)
        assert cd == pytest.approx(p.cd, rel=0.02), (p.mach, p.altitude_ft, p.cl)
    (idle, mil, mx), _ = ac.thrust_n.fields(10000.0 * FT_M, 0.8)
    assert mx / 4.4482216152605 == pytest.approx(s.thrust_lbf["max"][1, 2], rel=1e-4)
    assert idle <= mil < mx
    model.start(0.8, 10000.0)
    assert model.steady_thrust(1.0) == pytest.approx(s.thrust_lbf["max"][1, 2], rel=1e-3)


def test_point_mass_matches_jsbsim_at_m06_10000ft():
    """A subset of docs/aircraft/jsbsim_validation.md on the bundled F-16: JSBSim trimmed
    again here, the point-mass numbers from the bundled file, within 3 %."""
    from agility_sim.aircraft import load_aircraft

    ac = load_aircraft("f16")
    model = fdm.Model("f16")
    j = validate.jsbsim_condition(model, 0.6, 10000.0, ac.load_factor_max)
    p = validate.point_condition(ac, 0.6, 10000.0)
    for key in ("ps_1g_fps", "accel_1g_fps2", "n_sustained", "str_deg_s", "ps_half_fps"):
        assert p[key] == pytest.approx(j[key], rel=0.03), key
    assert j["ps_1g_fps"] > 300.0 and 4.0 < j["n_sustained"] < ac.load_factor_max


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
    from agility_sim.aircraft import load_aircraft

    ac = load_aircraft("f16")
    m = validate.point_max_mach(ac, 10000.0)
    h = 10000.0 * FT_M
    assert float(level_forces(ac, h, m * 0.999, 1.0).specific_excess_power_mps) >= 0
    if m < ac.mach_max:
        assert float(level_forces(ac, h, m * 1.001, 1.0).specific_excess_power_mps) < 0
    assert math.isfinite(m) and np.isfinite(ac.mach_max)
