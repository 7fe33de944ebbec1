"""The optional tabulated polar: absent, nothing changes; present, it replaces the parabola
(checked against a hand computation), and the bundled JSBSim files load and fly point."""

import copy

import numpy as np
import pytest
import yaml
from agility_sim import aerodynamics
from agility_sim.aircraft import BUNDLED_DIR, load_aircraft, parse_aircraft
from agility_sim.errors import AircraftFileError


def _f99a_data():
    return yaml.safe_load((BUNDLED_DIR / "f99a.yaml").read_text())


def test_polar_table_replaces_the_parabola_by_hand():
    data = _f99a_data()
    data["aerodynamics"]["drag_polar"] = {"units": "-", "lift_coefficient": [0.0, 1.0, 2.0],
                                          "mach": [0.0, 2.0],
                                          "values": [[0.02, 0.04], [0.10, 0.14], [0.40, 0.50]]}
    ac = parse_aircraft(data, "test")
    plain = parse_aircraft(_f99a_data(), "test")
    q, s, w, mach = 20000.0, ac.wing_area_m2, ac.weight_n, 1.0
    coef, clamped = ac.aero.fields(mach)
    cl = 1.5  # halfway between the 1.0 and 2.0 rows, Mach halfway: mean of four corners
    n = cl * q * s / w
    st = aerodynamics.trim_coefficients(coef, clamped, q, n, w, 0.0, s, None, ac.drag_polar,
                                        mach)
    assert st.drag_coefficient == pytest.approx((0.10 + 0.14 + 0.40 + 0.50) / 4, rel=1e-12)
    neg = aerodynamics.trim_coefficients(coef, clamped, q, -n, w, 0.0, s, None,
                                         ac.drag_polar, mach)
    assert neg.drag_coefficient == pytest.approx(st.drag_coefficient, rel=1e-12)
    base = aerodynamics.trim_coefficients(coef, clamped, q, n, w, 0.0, s)
    cla, _, cd0, k, _ = coef
    assert base.drag_coefficient == pytest.approx(cd0 + k * cl**2, rel=1e-12)
    assert plain.drag_polar is None


def test_polar_out_of_range_is_one_line():
    data = _f99a_data()
    bad = copy.deepcopy(data)
    bad["aerodynamics"]["drag_polar"] = {"units": "-", "lift_coefficient": [0.0, 1.0],
                                         "mach": [0.0, 2.0], "values": [[0.02, -0.1],
                                                                        [0.1, 0.1]]}
    with pytest.raises(AircraftFileError, match="drag_polar.values"):
        parse_aircraft(bad, "bad.yaml")


@pytest.mark.parametrize("name", ["f16", "f15", "t38"])
def test_bundled_jsbsim_aircraft_load_and_have_provenance(name):
    path = BUNDLED_DIR / f"{name}.yaml"
    if not path.exists():
        pytest.skip(f"{name} not bundled")
    ac = load_aircraft(name)
    assert ac.drag_polar is not None
    prov = yaml.safe_load(ac.text)["jsbsim"]
    assert prov["version"] and prov["model"] and "not_trimmed" in prov
    from agility_metrics.point import point_performance

    pp = point_performance(ac, 3048.0, 0.6)
    assert 1.0 < float(pp.load_factor_sustained) <= float(pp.load_factor_available)
    assert np.isfinite(float(pp.specific_excess_power_mps))
