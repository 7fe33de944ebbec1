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
                                        mach, 3000.0)
    assert st.drag_coefficient == pytest.approx((0.10 + 0.14 + 0.40 + 0.50) / 4, rel=1e-12)
    neg = aerodynamics.trim_coefficients(coef, clamped, q, -n, w, 0.0, s, None,
                                         ac.drag_polar, mach, 3000.0)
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


@pytest.mark.parametrize("name", ["f16", "f15", "t38", "f4n", "a4"])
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


def _with_cl_max_by_altitude(low: float, high: float) -> dict:
    """The F-99A with C_Lmax(altitude, Mach): its per-Mach row times ``low`` at 0 ft and
    times ``high`` at 20,000 ft."""
    data = _f99a_data()
    row = data["aerodynamics"]["cl_max"]["values"]
    data["aerodynamics"]["cl_max"] = {
        "units": "-", "altitude": {"units": "ft", "values": [0.0, 20000.0]},
        "values": [[low * v for v in row], [high * v for v in row]]}
    return data


def test_cl_max_by_altitude_is_bilinear_and_flies_in_the_core():
    """C_Lmax against altitude and Mach: halfway in altitude it is the mean of the rows
    (here the plain file's value), the point metrics' lift limit and the compiled
    simulator's available load factor both use it, and an altitude outside the table is
    clamped and flagged."""
    from agility_metrics.point import load_factor_available
    from agility_sim.maneuvers import build_maneuver, fly

    plain = parse_aircraft(_f99a_data(), "plain")
    ac = parse_aircraft(_with_cl_max_by_altitude(0.8, 1.2), "by-altitude")
    h10, mach = 10000.0 * 0.3048, np.array([0.3, 0.55, 0.9])
    assert np.all(np.isnan(ac.aero(mach)[0][1]))  # the per-Mach row is not the fact
    v, clamped = ac.cl_max(h10, mach)
    assert v == pytest.approx(plain.cl_max(h10, mach)[0], rel=1e-12) and not clamped.any()
    low, c0 = ac.cl_max(0.0, mach)
    assert low == pytest.approx(0.8 * plain.aero(mach)[0][1], rel=1e-12) and not c0.any()
    top, c30 = ac.cl_max(30000.0 * 0.3048, mach)
    assert top == pytest.approx(1.2 * plain.aero(mach)[0][1], rel=1e-12) and c30.all()
    for h in (0.0, h10, 6096.0):
        n_a, lim_a = load_factor_available(ac, h, 0.3)
        n_p, _ = load_factor_available(plain, h, 0.3)
        scale = float(ac.cl_max(h, 0.3)[0] / plain.cl_max(h, 0.3)[0])
        assert bool(lim_a) and float(n_a) == pytest.approx(scale * float(n_p), rel=1e-12)
    # the simulator holds N_z = L/W within C_Lmax(h, M) q S / W along a flight
    run = fly(build_maneuver("combat_cycle", {"max_time_s": 8.0}), ac, mach=np.array([0.4]),
              altitude_ft=np.array([15000.0]))
    hist = run.single(0)
    cl = ac.cl_max(hist["altitude_m"], hist["mach"])[0]
    lift_limit = cl * hist["dynamic_pressure_pa"] * ac.wing_area_m2 / hist["weight_n"]
    assert np.all(hist["load_factor"] <= lift_limit * (1 + 1e-12))
    assert np.any(np.isclose(hist["load_factor_available"], lift_limit, rtol=1e-12))


def test_cl_max_altitude_table_shape_is_checked():
    data = _with_cl_max_by_altitude(1.0, 1.0)
    data["aerodynamics"]["cl_max"]["values"] = data["aerodynamics"]["cl_max"]["values"][:1]
    with pytest.raises(AircraftFileError, match="cl_max.values"):
        parse_aircraft(data, "bad.yaml")
    data = _with_cl_max_by_altitude(1.0, 1.0)
    data["aerodynamics"]["cl_max"]["altitude"]["units"] = "s"
    with pytest.raises(AircraftFileError, match="cl_max.altitude.units"):
        parse_aircraft(data, "bad.yaml")


def test_polar_by_altitude_is_linear_between_layers_and_flies():
    """A polar with altitude layers: halfway between two layers the drag is their mean, a
    single-layer polar ignores altitude, an altitude outside the layers is clamped and
    flagged, and the point metrics and the compiled simulator use it."""
    from agility_metrics.point import level_forces
    from agility_sim.maneuvers import build_maneuver, fly

    layer = [[0.02, 0.04], [0.10, 0.14], [0.40, 0.50]]
    data = _f99a_data()
    data["aerodynamics"]["drag_polar"] = {
        "units": "-", "lift_coefficient": [0.0, 1.0, 2.0], "mach": [0.0, 2.0],
        "altitude": {"units": "ft", "values": [0.0, 20000.0]},
        "values": [layer, [[2 * v for v in row] for row in layer]]}
    ac = parse_aircraft(data, "layers")
    flat = _f99a_data()
    flat["aerodynamics"]["drag_polar"] = {"units": "-", "lift_coefficient": [0.0, 1.0, 2.0],
                                          "mach": [0.0, 2.0], "values": layer}
    one = parse_aircraft(flat, "one layer")
    h10 = 10000.0 * 0.3048
    (mid,), c = ac.drag_polar.fields(h10, 1.5, 1.0)
    (base,), c1 = one.drag_polar.fields(12345.0, 1.5, 1.0)
    assert float(mid) == pytest.approx(1.5 * float(base), rel=1e-12) and not c and not c1
    (top,), c_top = ac.drag_polar.fields(30000.0 * 0.3048, 1.5, 1.0)
    assert float(top) == pytest.approx(2 * float(base), rel=1e-12) and bool(c_top)
    # the point metrics' drag at 10,000 ft, by hand from the mean layer (the F-99A's polar is
    # on the normal-force coefficient C_N = n W / (q S))
    assert ac.drag_on_normal_force
    lf = level_forces(ac, h10, 0.6, 2.0)
    qs = float(lf.dynamic_pressure_pa) * ac.wing_area_m2
    (cd_mid,), _ = ac.drag_polar.fields(h10, 2.0 * ac.weight_n / qs, 0.6)
    assert float(lf.drag_n) == pytest.approx(float(cd_mid) * qs, rel=1e-9)
    with pytest.raises(ValueError, match="altitude_m"):
        coef, clamped = ac.aero.fields(0.6)
        aerodynamics.trim_coefficients(coef, clamped, 2e4, 1.0, ac.weight_n, 0.0,
                                       ac.wing_area_m2, None, ac.drag_polar, 0.6)
    # the simulator's drag along a flight is the layered table's at each state's altitude
    run = fly(build_maneuver("combat_cycle", {"max_time_s": 5.0}), ac, mach=np.array([0.5]),
              altitude_ft=np.array([8000.0]))
    hist = run.single(0)
    qs = hist["dynamic_pressure_pa"] * ac.wing_area_m2
    c_n = np.abs(hist["normal_load_factor"] * hist["weight_n"]) / qs
    (cd,), _ = ac.drag_polar.fields(hist["altitude_m"], c_n, hist["mach"])
    np.testing.assert_allclose(hist["drag_n"], cd * qs, rtol=1e-9)
