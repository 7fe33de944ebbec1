"""Run end conditions: the Mach limit, the ground and too low a speed end a run cleanly,
with their reason; malformed commands are rejected, not flown.

"Cleanly": the step that would cross the limit is not taken, the state stays at its last
valid values with the end flags set, later steps leave it unchanged, and the command line
reports the reason (exit code 1: the maneuver did not complete; no traceback).
"""

from __future__ import annotations

import csv
import json
import math
import pathlib
import subprocess

import numpy as np
import pytest
import yaml
from agility_sim.aircraft import BUNDLED_DIR, load_aircraft
from agility_sim.sim import Simulation, end_reason
from agility_sim.state import (
    FLAG_COMMAND_REJECTED,
    FLAG_ENDED,
    FLAG_GROUND,
    FLAG_LOW_SPEED,
    FLAG_MACH_LIMIT,
    make_commands,
)
from agility_sim.units import DEG_RAD as DEG

AGILITY = pathlib.Path(__file__).resolve().parents[2] / "agility"


@pytest.fixture(scope="module")
def f99a():
    return load_aircraft("f99a")


def _until_ended(sim, state, cmd, max_steps=20000):
    for _ in range(max_steps):
        new = sim.step(state, cmd)
        if int(new.flags) & FLAG_ENDED:
            return state, new
        state = new
    raise AssertionError("the run did not end")


def _assert_frozen(sim, ended, cmd):
    again = sim.step(ended, cmd)
    for a, b in zip(again, ended, strict=True):
        assert np.array_equal(np.asarray(a), np.asarray(b))


def test_ground_ends_the_run(f99a):
    sim = Simulation(f99a)
    state = sim.initial_state(120.0, 0.5, flight_path_angle_rad=-30 * DEG)
    cmd = make_commands(normal_value=math.cos(30 * DEG))  # keep diving
    last, ended = _until_ended(sim, state, cmd)
    assert int(ended.flags) & FLAG_GROUND
    assert end_reason(int(ended.flags)) == "ground reached"
    assert float(ended.altitude_m) == float(last.altitude_m) > 0.0  # the step was not taken
    assert float(ended.time_s) == float(last.time_s)
    v = float(last.true_airspeed_mps)
    assert float(ended.altitude_m) < v * math.sin(30 * DEG) * sim.dt_s * 1.5  # last step
    _assert_frozen(sim, ended, cmd)


def test_mach_limit_ends_the_run(f99a):
    sim = Simulation(f99a)
    state = sim.initial_state(12000.0, 2.45, flight_path_angle_rad=-45 * DEG)  # max A/B dive
    cmd = make_commands(normal_value=math.cos(45 * DEG))
    last, ended = _until_ended(sim, state, cmd)
    assert int(ended.flags) & FLAG_MACH_LIMIT
    assert end_reason(int(ended.flags)) == "Mach limit reached"
    mach = float(sim.outputs(ended).mach)
    assert mach < f99a.mach_max
    assert mach > f99a.mach_max - 0.01  # ended at the limit, not before
    _assert_frozen(sim, ended, cmd)


def test_low_speed_ends_the_run(f99a):
    sim = Simulation(f99a)
    state = sim.initial_state(3000.0, 0.1, flight_path_angle_rad=85 * DEG, throttle=0.0)
    cmd = make_commands(normal_value=0.0, power_value=0.0)
    _, ended = _until_ended(sim, state, cmd)
    assert int(ended.flags) & FLAG_LOW_SPEED
    assert end_reason(int(ended.flags)) == "airspeed below 10 m/s"
    assert float(ended.true_airspeed_mps) >= 10.0


def test_batch_members_end_independently(f99a):
    """In a batch the aircraft that end freeze; the others fly on."""
    sim = Simulation(f99a)
    state = sim.initial_state(np.array([80.0, 3000.0]), np.array([0.5, 0.5]),
                              flight_path_angle_rad=np.array([-30 * DEG, 0.0]))
    cmd = make_commands((2,), normal_value=1.0)
    for _ in range(200):
        state = sim.step(state, cmd)
    flags = state.flags.astype(int)
    assert flags[0] & FLAG_GROUND and not flags[1] & FLAG_ENDED
    assert float(state.time_s[1]) == pytest.approx(2.0, rel=1e-12)
    assert float(state.time_s[0]) < 2.0


def test_malformed_command_is_rejected_not_flown(f99a):
    sim = Simulation(f99a)
    state = sim.initial_state(3000.0, 0.5)
    bad = make_commands(roll_value=math.nan, normal_value=math.inf, power_value=1.0)
    new = sim.step(state, bad)
    assert int(new.flags) & FLAG_COMMAND_REJECTED and not int(new.flags) & FLAG_ENDED
    assert float(new.bank_angle_rad) == float(state.bank_angle_rad)
    assert float(new.load_factor) == float(state.load_factor)
    assert all(np.all(np.isfinite(np.asarray(v, dtype=float))) for v in new)


def _fly_json(args):
    proc = subprocess.run([str(AGILITY), "fly", *args, "--headless", "--json"],
                          capture_output=True, text=True, timeout=300)
    assert proc.stderr == ""  # no traceback, and no warnings either
    return proc.returncode, json.loads(proc.stdout)


@pytest.mark.slow
def test_cli_mach_limit(tmp_path):
    """An aircraft with a Mach limit of 0.85 accelerating from M 0.8 (max_accel)."""
    data = yaml.safe_load((BUNDLED_DIR / "f99a.yaml").read_text())
    data["configuration"]["mach_max"] = 0.85
    path = tmp_path / "slow.yaml"
    path.write_text(yaml.safe_dump(data))
    rc, d = _fly_json(["max_accel", "--aircraft", str(path), "--mach", "0.8"])
    assert rc == 1
    assert d["completed"] is False and d["end_reason"] == "Mach limit reached"
    assert d["events"][-1]["event"] == "LIMIT"
    assert 0.84 < d["trajectory"]["mach"] < 0.85


@pytest.mark.slow
def test_cli_ground(tmp_path):
    """A -60 deg pitch capture from 1,000 ft reaches the ground. The time history keeps one
    row per step: the last is the last valid state, carrying the end flags."""
    path = tmp_path / "dive.csv"
    rc, d = _fly_json(["pitch_capture", "--alt-ft", "1000", "--set", "pitch_change_deg=-60",
                       "--csv", str(path)])
    assert rc == 1
    assert d["completed"] is False and d["end_reason"] == "ground reached"
    assert 0.0 < d["trajectory"]["altitude_m"] < 15.0
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["time_s"]) for r in rows])
    np.testing.assert_allclose(np.diff(t), 0.01, rtol=1e-9)
    flags = [int(float(r["flags"])) for r in rows]
    assert flags[-1] & FLAG_GROUND and flags[-1] & FLAG_ENDED
    assert not any(f & FLAG_ENDED for f in flags[:-1])
    assert float(rows[-1]["altitude_m"]) == pytest.approx(d["trajectory"]["altitude_m"])


def test_history_of_an_ended_batch_member(f99a):
    """In a batch, the member that hits the ground has one row per step up to its end."""
    from agility_sim.maneuvers import build_maneuver, fly

    man = build_maneuver("pitch_capture", {"pitch_change_deg": -60.0})
    run = fly(man, f99a, mach=np.array([0.4, 0.4]), altitude_ft=np.array([1000.0, 20000.0]))
    low, high = run.single(0), run.single(1)
    assert run.reason[0] == "ground reached" and run.completed[1]
    for h in (low, high):
        assert np.all(np.diff(h["time_s"]) > 0)
    assert int(low["flags"][-1]) & FLAG_GROUND
