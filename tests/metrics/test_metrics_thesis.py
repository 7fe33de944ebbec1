"""The thesis's metric targets on the F-99A (10,000 ft, 20,000 lb; Fox 1991 App. B).

Targets: Herbst Tables 7-9 within 2 %; Eidetics Tables 10-12 within 5 %, Table 30
and Table 32 exactly (at the table's precision); Kalviste Tables 14-16 within 10 %; Dorn
Tables 17-19 within 15 %. Where the consistent model cannot reach a table, the test is an
``xfail(strict=True)`` that names the reason, so that it flags if the gap ever closes.

Besides the baselines (some of which pinned the model: the idle thrust and speed-brake drag
at the three Machs come from Tables 10-12's baseline and T/W slope), the parametric columns
that did *not* enter any fit are checked as independent predictions.
"""

from __future__ import annotations

import numpy as np
import pytest
from agility_metrics.maneuver_metrics import compute_maneuver_metrics, metric_context
from agility_metrics.point_metrics import (
    axial_agility_point,
    herbst_point,
    point_metrics,
    roll_capture_time_s,
    torsional_agility_point,
)
from agility_metrics.study.settings import KALVISTE_CONTROLS
from agility_sim.aircraft import load_aircraft
from agility_sim.maneuvers import build_maneuver, fly
from agility_sim.units import DEG_RAD as DEG
from agility_sim.units import FT_M as FT
from agility_sim.units import KT_MPS

H = 10000.0 * FT
MACHS = (0.2728, 0.4, 0.8)

# Tables 7-9 baselines: axial [ft/s^3], turn, pitch [deg/s^2]
HERBST = {0.2728: (1.9628, -0.8906, -0.4802), 0.4: (0.3488, -0.0856, -0.0658),
          0.8: (-5.906, 0.906, 0.8202)}
# Tables 10-12: TA inst, TA sust [deg/s^2], AA [ft/s^2]
EIDETICS = {0.2728: (2.484, None, 190.716), 0.4: (3.530, None, 293.292),
            0.8: (3.165, 2.730, 605.419)}
# Tables 14-19 baselines: DT [ft s], V/V_c, CCT [s], 1/DT [1/(ft s)], EA [ft s], A_LAT
KALVISTE = {0.2728: (28001.0, 0.5353, 11.5, 3.571e-5, -5134.4, -6.955e-9),
            0.4: (25701.0, 0.5592, 11.3, 3.891e-5, 5079.1, 7.661e-9),
            0.8: (24438.0, 0.7146, 17.0, 4.092e-5, 75056.0, 5.452e-10)}


@pytest.fixture(scope="module")
def f99a():
    return load_aircraft("f99a")


def _design(ac, kw: dict) -> dict:
    """The thesis's variation modes as keyword arguments (weight_scale -> weight_n)."""
    out = dict(kw)
    if "weight_scale" in out:
        out["weight_n"] = ac.weight_n * out.pop("weight_scale")
    return out


# ---- Herbst (Tables 7-9) ----------------------------------------------------------------------
@pytest.mark.parametrize("mach", MACHS)
def test_herbst_turn_and_pitch_tables_7_to_9(f99a, mach):
    hb = herbst_point(f99a, H, mach)
    _, turn, pitch = HERBST[mach]
    assert hb.turn_rad_s2 / DEG == pytest.approx(turn, rel=0.02)
    assert hb.pitch_rad_s2 / DEG == pytest.approx(pitch, rel=0.02)
    # at the maximum available N_z (1.82, 3.92, 10 g)
    assert float(hb.load_factor) == pytest.approx({0.2728: 1.82, 0.4: 3.917, 0.8: 10.0}[mach],
                                                  abs=0.01)


def test_herbst_axial_table_8(f99a):
    assert herbst_point(f99a, H, 0.4).axial_mps3 / FT == pytest.approx(HERBST[0.4][0], rel=0.02)


@pytest.mark.xfail(strict=True, reason=(
    "V'' = (g/W) d(T cos a - D)/dV at constant n x V' carries the Mach slopes of the thrust "
    "and drag curves (the thesis's missing Figs. 13-17); the F-99A's tables pin only their "
    "values at M 0.2728/0.4/0.8 (Tables 20-22): +36 % at M 0.2728, -17 % at M 0.8. Table "
    "7's own T/W sweep over Table 20's bleed rates implies (g/W) d(T cos a)/dV ~ -0.045/s "
    "at M 0.2728, a thrust falling ~30,000 lbf per Mach, which the thrust levels of Tables "
    "20-22 (rising from M 0.2728 to 0.4) do not allow for a plausible curve."))
@pytest.mark.parametrize("mach", (0.2728, 0.8))
def test_herbst_axial_tables_7_and_9(f99a, mach):
    assert herbst_point(f99a, H, mach).axial_mps3 / FT == pytest.approx(HERBST[mach][0],
                                                                        rel=0.02)


# Independent predictions: the parametric columns of Tables 7 and 9 (turn agility).
@pytest.mark.parametrize("mach,kw,turn", [
    (0.2728, {"weight_scale": 1 / 0.9}, -0.6830), (0.2728, {"weight_scale": 1 / 1.1}, -1.1169),
    (0.2728, {"weight_scale": 0.9}, -1.1434), (0.2728, {"weight_scale": 1.1}, -0.7008),
    (0.8, {"weight_scale": 1 / 0.9}, 1.219), (0.8, {"weight_scale": 1.1}, 1.191),
    (0.8, {"thrust_scale": 0.9}, 1.034), (0.8, {"thrust_scale": 1.1}, 0.778),
])
def test_herbst_turn_parametric(f99a, mach, kw, turn):
    kw = _design(f99a, kw)
    assert herbst_point(f99a, H, mach, **kw).turn_rad_s2 / DEG == pytest.approx(turn, rel=0.025)


# ---- Eidetics (Tables 10-13, 30, 32) -----------------------------------------------------------
@pytest.mark.parametrize("mach", MACHS)
def test_torsional_agility_tables_10_to_12(f99a, mach):
    inst, sust, _ = EIDETICS[mach]
    ta = torsional_agility_point(f99a, H, mach)
    assert ta.value_rad_s2 / DEG == pytest.approx(inst, rel=0.05)
    if sust is not None:
        ts = torsional_agility_point(f99a, H, mach, sustained=True)
        assert ts.value_rad_s2 / DEG == pytest.approx(sust, rel=0.05)


@pytest.mark.parametrize("mach,kw,ta", [
    (0.2728, {"weight_scale": 1 / 0.9}, 2.159), (0.2728, {"wing_area_scale": 1 / 0.9}, 2.812),
    (0.4, {"weight_scale": 1 / 0.9}, 3.262), (0.4, {"weight_scale": 1 / 1.1}, 3.778),
    (0.4, {"wing_area_scale": 1 / 1.1}, 3.287),
])
def test_torsional_agility_parametric(f99a, mach, kw, ta):
    kw = _design(f99a, kw)
    assert torsional_agility_point(f99a, H, mach, **kw).value_rad_s2 / DEG == pytest.approx(
        ta, rel=0.05)


def test_torsional_agility_corner_table_13(f99a):
    """TA at the corner (M 0.6395, 10 g): 3.890 deg/s^2 with the Fig. 19 model."""
    ta = torsional_agility_point(f99a, H, 0.6395)
    assert ta.value_rad_s2 / DEG == pytest.approx(3.890, rel=0.05)


def test_table_30_exactly(f99a):
    """Trajectory 2 (M 0.4): TA = 16.2 deg/s over 90 deg / p, p = 80 deg/s x (0.5..1.5)."""
    for scale, t90, ta_table in ((0.5, 2.25, 7.2), (0.75, 1.50, 10.8), (1.0, 1.125, 14.4),
                                 (1.25, 0.900, 18.0), (1.5, 0.750, 21.6)):
        ta = torsional_agility_point(f99a, H, 0.4, roll_model="rate_limit",
                                     roll_rate_scale=scale)
        assert float(ta.capture_time_s) == pytest.approx(t90, abs=5e-4)
        assert round(float(ta.turn_rate_rad_s) / DEG, 1) == 16.2
        assert round(float(ta.value_rad_s2) / DEG, 1) == ta_table


def test_roll_capture_model_fig_19(f99a):
    """The Fig. 19 capture times implied by Tables 10-13 (docs/metrics.md §3.1)."""
    for n, t in ((1.82, 3.84), (3.92, 4.59), (8.68, 6.35), (10.0, 6.80)):
        assert float(roll_capture_time_s(f99a, n, 0.5)) == pytest.approx(t, abs=0.01)


@pytest.mark.parametrize("mach", MACHS)
def test_axial_agility_tables_10_to_12(f99a, mach):
    aa = axial_agility_point(f99a, H, mach)
    assert aa.value_mps2 / FT == pytest.approx(EIDETICS[mach][2], rel=0.05)
    assert float(aa.transition_time_s) == 2.0  # max(Fig. 21 time 2.0 s, speed brake 1.0 s)


@pytest.mark.parametrize("mach,kw,aa", [
    # W/S with W fixed (S scaled), W/S with S fixed (W scaled), T/W with thrust fixed
    (0.2728, {"wing_area_scale": 1 / 0.9}, 192.387), (0.2728, {"weight_scale": 0.9}, 211.934),
    (0.2728, {"weight_scale": 1 / 0.9}, 171.645), (0.4, {"wing_area_scale": 1 / 1.1}, 290.817),
    (0.4, {"weight_scale": 1.1}, 266.648), (0.8, {"wing_area_scale": 1 / 0.9}, 610.542),
    (0.8, {"weight_scale": 0.9}, 662.710), (0.8, {"weight_scale": 1 / 1.1}, 656.888),
])
def test_axial_agility_parametric(f99a, mach, kw, aa):
    kw = _design(f99a, kw)
    assert axial_agility_point(f99a, H, mach, **kw).value_mps2 / FT == pytest.approx(aa,
                                                                                    rel=0.05)


def test_table_32_exactly(f99a):
    """AA = Delta P_s / (2..6 s). The model's Delta P_s at M 0.4 (Table 11's state) is
    586.6 ft/s against Table 32's 586.4; at M 0.2728, the table's label, it is 381 ft/s."""
    dt = np.array([2.0, 3.0, 4.0, 5.0, 6.0])
    table = np.array([293.20, 195.47, 146.60, 117.28, 97.73])
    aa = axial_agility_point(f99a, H, 0.4, transition_time_s=dt)
    assert float(aa.delta_ps_mps[0]) / FT == pytest.approx(586.4, rel=1e-3)
    assert aa.value_mps2 / FT == pytest.approx(table, rel=1e-3)
    # AA x dt is the same Delta P_s for every transition time (the table's structure)
    assert aa.value_mps2 * dt == pytest.approx(np.full(5, float(aa.delta_ps_mps[0])), rel=1e-12)
    # spool-time scaling: Table 32's 'power rate' variation through the aircraft's own time
    scaled = axial_agility_point(f99a, H, 0.4, spool_time_scale=dt / 2.0)
    assert scaled.value_mps2 == pytest.approx(aa.value_mps2, rel=1e-12)


def test_axial_agility_both_transitions_named(f99a):
    """'point' (2.0 s at a point, Tables 10-12) and 'eq3' (Eq. 3's max(spool, speed brake)
    = 4 s, Table 32): the same Delta P_s over either time."""
    from agility_metrics.point_metrics import AA_TRANSITIONS, aa_transition_time_s
    from agility_sim.errors import AgilityError

    assert AA_TRANSITIONS == ("point", "eq3")
    pt = axial_agility_point(f99a, H, 0.2728, transition="point")
    e3 = axial_agility_point(f99a, H, 0.2728, transition="eq3")
    assert float(pt.transition_time_s) == 2.0 and float(e3.transition_time_s) == 4.0
    assert float(e3.transition_time_s) == max(f99a.spool_time_s, f99a.speedbrake_time_s)
    assert float(pt.value_mps2) / FT == pytest.approx(190.716, rel=1e-3)  # Table 10
    assert float(e3.value_mps2) == pytest.approx(float(pt.value_mps2) / 2.0, rel=1e-12)
    # Table 32's 2-6 s are Eq. 3's 4 s x (1 + d), d = -50 ... +50 %
    scales = np.array([0.5, 0.75, 1.0, 1.25, 1.5])
    assert aa_transition_time_s(f99a, "eq3", scales) == pytest.approx([2, 3, 4, 5, 6])
    d = point_metrics(f99a, H, 0.2728)
    assert d["axial_agility_eq3_mps2"] == pytest.approx(float(e3.value_mps2), rel=1e-12)
    with pytest.raises(AgilityError, match="transition"):
        aa_transition_time_s(f99a, "guess")


def test_mitchell_t_roll_is_90_deg_over_the_roll_rate_limit(f99a):
    """T_roll at a point: the least time to bank 90 deg about V; with the F-99A's 80 deg/s
    limit it is Table 30's baseline roll time, 1.125 s, at every condition."""
    for mach in MACHS:
        d = point_metrics(f99a, H, mach)
        assert float(d["mitchell_t_roll_s"]) == pytest.approx(90.0 / 80.0, rel=1e-9)


def test_point_metrics_keys_and_mcatee(f99a):
    d = point_metrics(f99a, H, 0.4)
    for key in ("herbst_axial_mps3", "herbst_turn_rad_s2", "herbst_pitch_rad_s2",
                "torsional_agility_rad_s2", "torsional_agility_sustained_rad_s2",
                "axial_agility_mps2", "mcatee_turn_rate_rad_s", "mcatee_bleed_rate_mps2",
                "mcatee_accel_1g_mps2"):
        assert np.isfinite(d[key]), key
    assert d["mcatee_turn_rate_rad_s"] / DEG == pytest.approx(16.20, rel=0.01)
    assert d["mcatee_bleed_rate_mps2"] / KT_MPS == pytest.approx(1.186, abs=0.06)
    assert d["mcatee_accel_1g_mps2"] / KT_MPS == pytest.approx(20.91, rel=0.01)


# ---- Kalviste and Dorn (Tables 14-19), one batched run ----------------------------------------
def _fly_cycles(ac, params: dict) -> dict:
    man = build_maneuver("combat_cycle", params)
    run = fly(man, ac, mach=np.array(MACHS), altitude_ft=np.full(3, 10000.0))
    out = {}
    for i, mach in enumerate(MACHS):
        h = run.single(i)
        ctx = metric_context(ac, man.name, h, man.params)
        out[mach] = compute_maneuver_metrics(man.name, h, None, ctx)
    return out


@pytest.fixture(scope="module")
def cycles(f99a):
    """The thesis's combat cycles: no control-rate limits (study.settings)."""
    return _fly_cycles(f99a, KALVISTE_CONTROLS)


@pytest.fixture(scope="module")
def limited_cycles(f99a):
    """The same at the aircraft's own 80 deg/s roll and 10 g/s onset."""
    return _fly_cycles(f99a, {})


def _check(cycles, mach, key, index, rel, scale=1.0):
    value = cycles[mach][key].value * scale
    assert value == pytest.approx(KALVISTE[mach][index], rel=rel), (key, mach, value)


@pytest.mark.slow
@pytest.mark.parametrize("mach", MACHS)
def test_combat_cycle_time_tables_14_to_16(cycles, mach):
    _check(cycles, mach, "combat_cycle_time_s", 2, 0.10)


@pytest.mark.slow
@pytest.mark.parametrize("mach", MACHS)
def test_dt_tables_14_to_16(cycles, mach):
    _check(cycles, mach, "dt_m_s", 0, 0.10, 1 / FT)
    _check(cycles, mach, "inverse_dt_per_m_s", 3, 0.15, FT)  # Tables 17-19, 1/DT


@pytest.mark.parametrize("mach", MACHS)
def test_v_over_vc_tables_14_to_16(cycles, mach):
    _check(cycles, mach, "v_over_vc", 1, 0.10)


@pytest.mark.parametrize("mach", MACHS)
def test_energy_agility_and_a_lat_tables_17_to_19(cycles, mach):
    _check(cycles, mach, "energy_agility_m_s", 4, 0.15, 1 / FT)
    _check(cycles, mach, "a_lat_per_m2_s2", 5, 0.15, FT * FT)


@pytest.mark.slow
@pytest.mark.parametrize("mach", MACHS)
def test_control_rate_limits_slow_the_cycle(cycles, limited_cycles, mach):
    """The aircraft's own roll and g-onset limits make every cycle longer; V/V_c stays within
    10 % of the thesis even so, DT within 20 % (the 80 deg/s roll-in to ~80 deg of bank
    takes about 1 s of the turn; at M 0.8 DT is 15 % higher)."""
    slow, fast = limited_cycles[mach], cycles[mach]
    assert slow["combat_cycle_time_s"].value > fast["combat_cycle_time_s"].value
    assert slow["turn_time_s"].value > fast["turn_time_s"].value
    assert slow["dt_m_s"].value > fast["dt_m_s"].value
    _check(limited_cycles, mach, "dt_m_s", 0, 0.20, 1 / FT)
    _check(limited_cycles, mach, "v_over_vc", 1, 0.10)


@pytest.mark.parametrize("mach", MACHS)
def test_a_lat_is_exactly_inverse_dt_over_ea(cycles, mach):
    m = cycles[mach]
    assert m["a_lat_per_m2_s2"].value == (1.0 / m["dt_m_s"].value) / m["energy_agility_m_s"].value
    # the sign convention of Tables 17-19: energy gained at M 0.2728 -> negative A_LAT
    if mach == 0.2728:
        assert m["energy_agility_m_s"].value < 0 and m["a_lat_per_m2_s2"].value < 0
        assert "pathological" in m["a_lat_per_m2_s2"].reason
    if mach == 0.8:
        assert m["energy_agility_m_s"].value > 0 and m["a_lat_per_m2_s2"].reason == ""


# ---- Eidetics pitch-rate proxies of trajectory 1 (Table 29) -------------------------------
@pytest.mark.slow
def test_pitch_rate_proxies_table_29(f99a):
    """The vertical loop at M 0.8 with the 10 g/s onset (Table 29's baseline, flown as
    Table 26): 30 deg over the mean pitch rate of the first 1 s and 5 s. The 1-s proxy is
    set by how fast angle of attack builds, i.e. by C_L_alpha at M 0.8 (the F-99A's is the
    low-speed slope; with x1.15 it was 20 % high); 1.017 s and 1.136 s in the thesis."""
    man = build_maneuver("vertical_loop", {}, mach=0.8, altitude_ft=10000.0)
    h = fly(man, f99a).single()
    m = compute_maneuver_metrics(man.name, h, None, metric_context(f99a, man.name, h,
                                                                  man.params))
    assert m["pitch_agility_proxy_s"].value == pytest.approx(1.017, rel=0.12)
    assert m["pitch_agility_proxy_5s_s"].value == pytest.approx(1.136, rel=0.05)


def test_max_g_bleed_rate_thrust_sensitivity_is_that_of_a_polar_on_c_l():
    """Tables 20-22's max-g bleed rates gain more per % of thrust (W fixed) than the
    F-99A's (polar on C_N: the induced drag of T sin alpha takes some back); with the
    polar on C_L and the same tables the gain is the thesis's within 7 % at each Mach, on
    C_N 13-21 % short (study.differences, 'Thrust at maximum g')."""
    import yaml
    from agility_metrics.point import point_performance
    from agility_sim.aircraft import parse_aircraft

    ac = load_aircraft("f99a")
    d = yaml.safe_load(ac.text)
    d["aerodynamics"]["induced_drag_basis"] = "lift"
    on_cl = parse_aircraft(d, "lift", yaml.safe_dump(d))
    # the thesis's slopes (Tables 3-5, T/W with W fixed) times its baseline bleed rates:
    # kt/s per % of thrust
    thesis = {0.8: 1.412 * 19.87 / 100, 0.4: 23.015 * 1.186 / 100,
              0.2728: 1.788 * 14.09 / 100}
    scales = np.array([0.95, 1.05])
    for mach, want in thesis.items():
        got = {}
        for name, a in (("c_n", ac), ("c_l", on_cl)):
            rate = point_performance(a, np.full(2, H), np.full(2, mach),
                                     thrust_scale=scales).cas_rate_max_g_mps2 / KT_MPS
            got[name] = abs(rate[1] - rate[0]) / 10.0
        assert 0.78 <= got["c_n"] / want <= 0.88, (mach, got)
        assert 0.92 <= got["c_l"] / want <= 1.02, (mach, got)
