"""Test points are found from the time history alone: every library maneuver, and a sortie."""

from __future__ import annotations

import numpy as np
import pytest
from agility_metrics.reduction import reduce_inputs
from agility_metrics.reduction.detect import detect, runs
from agility_sim.events import CLOSING_NAMES
from support import synth

pytestmark = pytest.mark.slow

MANEUVERS = ["combat_cycle", "loaded_roll", "power_transition", "pitch_capture",
             "vertical_loop", "scissors", "max_accel", "level_turn"]


@pytest.mark.parametrize("name", MANEUVERS)
def test_each_maneuver_is_found_once(name):
    h, events, _ = synth.flight(name)
    points = detect(h)
    assert [p.maneuver for p in points] == [name]
    p = points[0]
    start = next(e["time_s"] for e in events if e["event"] == "START")
    end = next(e["time_s"] for e in events if e["event"] in CLOSING_NAMES)
    assert p.start_s <= start + 1.0 and p.end_s >= end - 0.05
    assert not p.flags, p.flags


def test_a_sortie_of_test_points_in_one_csv(tmp_path):
    names = ["power_transition", "combat_cycle", "loaded_roll", "pitch_capture", "max_accel"]
    sortie = synth.concatenate([synth.flight(n)[0] for n in names], gap_s=5.0)
    path = synth.write_project_csv(tmp_path / "sortie.csv", sortie)
    inp = reduce_inputs([path]).inputs[0]
    assert inp.error is None
    assert len(inp.segments) == len(names)
    assert [tp.point.maneuver for tp in inp.test_points] == names
    assert any("record break" in i for i in inp.issues)


def test_steady_flight_has_no_test_point():
    h, _, _ = synth.flight("level_turn", load_factor=1.0, duration_s=10.0, throttle=0.5)
    assert detect(h) == []


def test_flags_from_the_data(tmp_path):
    """A loaded roll cut before its capture is flagged, and its TA is invalid."""
    h, _, _ = synth.flight("loaded_roll")
    cut = {k: v[: np.searchsorted(h["time_s"], 3.1)] for k, v in h.items()}
    path = synth.write_project_csv(tmp_path / "cut.csv", cut)
    tp = reduce_inputs([path]).inputs[0].test_points[0]
    assert tp.point.maneuver == "loaded_roll"
    assert any("capture not reached" in f for f in tp.flags)
    assert not tp.metrics["torsional_agility_rad_s2"].valid


def test_short_dwell_is_flagged():
    h, _, _ = synth.flight("power_transition", dwell_s=0.5)
    p = detect(h)[0]
    assert p.maneuver == "power_transition"
    assert any("too short" in f or "only" in f for f in p.flags), p.flags


def test_runs_helper():
    m = np.array([0, 1, 1, 0, 0, 1, 0, 1, 1, 1], bool)
    assert runs(m) == [(1, 3), (5, 6), (7, 10)]
    assert runs(m, join=1) == [(1, 3), (5, 10)]
    assert runs(m, min_len=2) == [(1, 3), (7, 10)]
