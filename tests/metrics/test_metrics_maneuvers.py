"""compute_maneuver_metrics on flown maneuvers, and the ``fly``/``point`` command lines.

Checks: every maneuver gives its metrics with units and a validity flag; the function is
deterministic and gives bit-identical results from arrays rebuilt from Python floats (what
a live node receives); detection from data alone agrees with the event-hinted one; the
time-history metrics agree with independent recomputations and with the model.
"""

from __future__ import annotations

import json
import math
import pathlib
import re
import subprocess

import numpy as np
import pytest
from agility_metrics.maneuver_metrics import (
    MetricContext,
    MetricResult,
    compute_maneuver_metrics,
    herbst_point,
    herbst_series,
    metric_context,
)
from agility_metrics.point_metrics import axial_agility_point
from agility_sim.aircraft import load_aircraft
from agility_sim.events import EVENT_NAMES
from agility_sim.maneuvers import MANEUVERS, build_maneuver, fly
from agility_sim.maneuvers.library import PITCH_HOLD_MARGIN_S
from agility_sim.units import DEG_RAD as DEG
from agility_sim.units import FT_M as FT
from agility_sim.units import KT_MPS

pytestmark = pytest.mark.slow

AGILITY = pathlib.Path(__file__).resolve().parents[2] / "agility"

EXPECTED = {
    "combat_cycle": ("dt_m_s", "v_over_vc", "v_over_vc_90", "two_turn_pass",
                     "combat_cycle_time_s", "energy_agility_m_s", "a_lat_per_m2_s2"),
    "loaded_roll": ("torsional_agility_rad_s2", "roll_capture_time_s"),
    "power_transition": ("axial_agility_mps2", "axial_agility_onset_mps2", "transition_time_s"),
    "pitch_capture": ("pitch_agility_s", "pitch_agility_proxy_s", "pitch_overshoot_rad"),
    "vertical_loop": ("pitch_agility_proxy_s", "pitch_agility_proxy_5s_s",
                      "mcatee_bleed_rate_mps2"),
    "scissors": ("torsional_agility_rad_s2", "roll_time_90_s", "dt_m_s"),
    "max_accel": ("pitch_agility_proxy_s", "pitch_agility_proxy_5s_s"),
    "level_turn": (),
}
HERBST = ("herbst_axial_mps3", "herbst_turn_rad_s2", "herbst_pitch_rad_s2")


@pytest.fixture(scope="module")
def f99a():
    return load_aircraft("f99a")


@pytest.fixture(scope="module")
def flights(f99a):
    """Every library maneuver flown once at its defaults: (history, events, context)."""
    out = {}
    for name in MANEUVERS:
        man = build_maneuver(name)
        run = fly(man, f99a)
        h = run.single()
        events = [{"time_s": e.time_s, "phase": e.phase, "event": EVENT_NAMES[e.event],
                   "reason": e.reason} for e in run.events_of(0)]
        out[name] = (h, events, metric_context(f99a, name, h, man.params))
    return out


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_every_maneuver_gives_its_metrics(flights, name):
    h, events, ctx = flights[name]
    m = compute_maneuver_metrics(name, h, events, ctx)
    for key in EXPECTED[name] + HERBST:
        r = m[key]
        assert isinstance(r, MetricResult) and r.name == key
        assert r.units and isinstance(r.valid, bool)
        assert r.valid, (key, r.reason)
        assert math.isfinite(r.value)


@pytest.mark.parametrize("name", ("combat_cycle", "loaded_roll", "power_transition",
                                  "pitch_capture"))
def test_pure_deterministic_and_float_exact(flights, name):
    h, events, ctx = flights[name]
    a = compute_maneuver_metrics(name, h, events, ctx)
    rebuilt = {k: np.array([float(x) for x in v]) for k, v in h.items()}
    b = compute_maneuver_metrics(name, rebuilt, [dict(e) for e in events], ctx)
    assert list(a) == list(b)
    for key in a:
        assert a[key] == b[key] or (math.isnan(a[key].value) and math.isnan(b[key].value)), key
    # from the data alone (no events), the same values
    c = compute_maneuver_metrics(name, h, None, ctx)
    for key in EXPECTED[name]:
        assert c[key].value == pytest.approx(a[key].value, rel=5e-3, abs=1e-12), key


def test_combat_cycle_against_a_brute_force_recomputation(flights):
    """DT and V/V_c from the raw arrays, by a different route (dense resampling)."""
    h, events, ctx = flights["combat_cycle"]
    m = compute_maneuver_metrics("combat_cycle", h, events, ctx)
    t = h["time_s"]
    fine = np.linspace(t[0], t[-1], 200001)
    psi = np.interp(fine, t, np.abs(h["heading_rad"] - h["heading_rad"][0]))
    k = int(np.argmax(psi >= math.pi))
    d = math.hypot(np.interp(fine[k], t, h["north_m"]) - h["north_m"][0],
                   np.interp(fine[k], t, h["east_m"]) - h["east_m"][0])
    assert m["dt_m_s"].value == pytest.approx(d * (fine[k] - t[0]), rel=1e-4)
    v_end = np.interp(fine[k], t, h["true_airspeed_mps"])
    assert m["v_over_vc"].value == pytest.approx(v_end / ctx.corner_speed_mps, rel=1e-4)
    assert ctx.corner_speed_mps == pytest.approx(689.0 * FT, rel=0.01)  # METRICS §9 item 4
    assert m["a_lat_per_m2_s2"].value == (1.0 / m["dt_m_s"].value) / \
        m["energy_agility_m_s"].value
    assert m["inverse_dt_per_m_s"].value == 1.0 / m["dt_m_s"].value


def test_loaded_roll_time_history(flights):
    """The simulator rolls at its 80 deg/s limit: dt_c90 = 90/80 s (+ one step)."""
    h, events, ctx = flights["loaded_roll"]
    m = compute_maneuver_metrics("loaded_roll", h, events, ctx)
    assert m["roll_capture_time_s"].value == pytest.approx(1.125, abs=0.021)
    ta = m["torsional_agility_rad_s2"]
    assert ta.value == pytest.approx(m["turn_rate_rad_s"].value / m["roll_capture_time_s"].value,
                                     rel=1e-12)
    at_start = np.interp(ta.window_start_s, h["time_s"], h["load_factor"])
    assert ta.load_factor == pytest.approx(float(at_start), rel=1e-12)


def test_power_transition_time_history_matches_the_model(f99a, flights):
    """AA from P_s data equals the model's Delta P_s / dt at the common Mach (same N_z)."""
    h, events, ctx = flights["power_transition"]
    m = compute_maneuver_metrics("power_transition", h, events, ctx)
    for key in ("axial_agility_mps2", "axial_agility_onset_mps2"):
        r = m[key]
        dt = r.window_end_s - r.window_start_s  # the measured transition time
        model = axial_agility_point(f99a, r.altitude_m, r.mach, load_factor=r.load_factor,
                                    transition_time_s=dt)
        assert r.value == pytest.approx(float(model.value_mps2), rel=0.05), key
    assert m["transition_time_s"].value == pytest.approx(3.84, abs=0.02)  # 5 % of the step


def test_pitch_capture_time_history(flights):
    h, events, ctx = flights["pitch_capture"]
    m = compute_maneuver_metrics("pitch_capture", h, events, ctx)
    pa = m["pitch_agility_s"]
    t_end = float(h["time_s"][-1])
    # the capture condition held 1 s, then the maneuver flies on for its margin
    assert pa.window_end_s == pytest.approx(t_end - 1.0 - PITCH_HOLD_MARGIN_S, abs=0.02)
    assert pa.value == pytest.approx(pa.window_end_s - pa.window_start_s, rel=1e-12)


def test_context_from_parameters(f99a, flights):
    h, _, _ = flights["combat_cycle"]
    ctx = metric_context(f99a, "combat_cycle", h, {"heading_change_deg": 90.0})
    assert ctx.heading_change_rad == pytest.approx(math.pi / 2)
    assert ctx.with_(roll_hold_s=1.0).roll_hold_s == 1.0
    assert MetricContext().heading_change_rad == math.pi
    m = compute_maneuver_metrics("combat_cycle", h, None, ctx)
    m180 = compute_maneuver_metrics("combat_cycle", h, None, flights["combat_cycle"][2])
    assert m["turn_time_s"].value < m180["turn_time_s"].value


def test_invalid_results_say_why(flights, f99a):
    h, _, ctx = flights["combat_cycle"]
    cut = {k: v[:300] for k, v in h.items()}  # 3 s: no 180-deg heading change
    m = compute_maneuver_metrics("combat_cycle", cut, None, ctx)
    assert not m["dt_m_s"].valid and math.isnan(m["dt_m_s"].value)
    assert "heading change" in m["dt_m_s"].reason
    h2, _, ctx2 = flights["power_transition"]
    short = {k: v[:500] for k, v in h2.items()}  # cut during the spool-down
    r = compute_maneuver_metrics("power_transition", short, None, ctx2)["axial_agility_mps2"]
    assert not r.valid and r.reason


def test_herbst_point_streams_like_the_series(flights):
    h, _, _ = flights["loaded_roll"]
    s = herbst_series(h, causal=True)
    for k in (5, 100, 250, len(h["time_s"]) - 1):
        window = {key: v[max(0, k - 2):k + 1] for key, v in h.items()}
        assert herbst_point(window) == (s.axial_mps3[k], s.turn_rad_s2[k], s.pitch_rad_s2[k])


# ---- command lines ------------------------------------------------------------------------
def _run(*args):
    proc = subprocess.run([str(AGILITY), *args], capture_output=True, text=True, timeout=120)
    return proc


def test_fly_json_has_metrics():
    proc = _run("fly", "combat_cycle", "--headless", "--mach", "0.2728", "--json")
    assert proc.returncode == 0, proc.stderr
    d = json.loads(proc.stdout)
    m = d["metrics"]
    for key in EXPECTED["combat_cycle"] + HERBST:
        assert {"value", "valid", "reason", "units"} <= set(m[key]), key
    assert m["dt_m_s"]["valid"] is True and m["dt_m_s"]["units"] == "m*s"
    assert m["energy_agility_m_s"]["value"] < 0  # the M 0.2728 turn gains energy
    assert "pathological" in m["a_lat_per_m2_s2"]["reason"]
    text = _run("fly", "loaded_roll", "--headless")
    # the readable table: a display name with its unit, never the SI key
    assert re.search(r"torsional agility TA +[-\d.,]+ deg/s\^2", text.stdout), text.stdout
    assert "torsional_agility_rad_s2" not in text.stdout


def test_point_json_has_the_metric_keys():
    proc = _run("point", "--mach", "0.8", "--json")
    assert proc.returncode == 0, proc.stderr
    d = json.loads(proc.stdout)
    assert d["torsional_agility_rad_s2"] / DEG == pytest.approx(3.165, rel=0.05)
    assert d["torsional_agility_sustained_rad_s2"] / DEG == pytest.approx(2.730, rel=0.05)
    assert d["axial_agility_mps2"] / FT == pytest.approx(605.4, rel=0.05)
    assert d["herbst_turn_rad_s2"] / DEG == pytest.approx(0.906, rel=0.02)
    assert d["mcatee_bleed_rate_mps2"] / KT_MPS == pytest.approx(-19.87, rel=0.05)
    assert d["mcatee_accel_1g_mps2"] / KT_MPS == pytest.approx(21.69, rel=0.05)
    assert d["mcatee_turn_rate_rad_s"] / DEG == pytest.approx(21.325, rel=0.01)
    assert "herbst_axial_mps3" in d and "herbst_pitch_rad_s2" in d
