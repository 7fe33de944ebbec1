"""Reduced metrics of a project bag equal the live ones (recorded AgilityMetric messages).

The reference bag under bags/reference/ is used when it is there; a card bag written in
tmp_path the way the graph records it (synth.write_project_bag: live metrics computed as
the metric nodes compute them, with the script's events and the card's parameters) is
always checked too. The reduction sees only the AircraftState stream: it finds the
maneuvers and their events from the data; the recorded events are a cross-check.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from agility_metrics.reduction import reduce_inputs
from support import synth

ROOT = Path(__file__).resolve().parents[2]
#: equal to 1e-9 relative, except where the metric searches from a phase hint that the
#: data can place only to a sample (pitch capture: the target is theta at the hint)
CLOSE_REL = 1e-5


def _reference_bags() -> list[Path]:
    ref = ROOT / "bags" / "reference"
    if not ref.is_dir():
        return []
    found = {p.parent for p in ref.rglob("metadata.yaml")}
    found |= {p.parent for p in ref.rglob("*.mcap") if not (p.parent / "metadata.yaml").exists()}
    return sorted(found)


def _check_live(inp, min_compared: int) -> int:
    compared = 0
    for tp in inp.test_points:
        for name, live in tp.live.items():
            if name.endswith("_instant_mps3") or "_instant_" in name:
                continue  # continuous Herbst stream, not a test-point metric
            red = tp.metrics[name]
            assert live["agreement"] != "not reduced", name
            compared += 1
            if math.isfinite(live["value"]):
                rel = abs(red.value - live["value"]) / max(abs(live["value"]), 1e-12)
                assert rel <= CLOSE_REL, (tp.id, name, red.value, live["value"])
            else:
                assert not math.isfinite(red.value), (tp.id, name, red.value)
            assert bool(red.valid) == bool(live["valid"]), (tp.id, name, red.reason)
    assert compared >= min_compared
    return compared


@pytest.fixture(scope="module")
def card_bag(tmp_path_factory) -> Path:
    runs = [(n, *synth.flight(n)) for n in ("combat_cycle", "loaded_roll", "power_transition",
                                            "pitch_capture")]
    return synth.write_project_bag(tmp_path_factory.mktemp("card") / "card", runs)


@pytest.mark.slow
def test_card_bag_reduces_to_the_live_metrics(card_bag):
    red = reduce_inputs([card_bag])
    inp = red.inputs[0]
    assert inp.error is None
    assert [tp.point.maneuver for tp in inp.test_points] == [
        "combat_cycle", "loaded_roll", "power_transition", "pitch_capture"]
    assert [r["verdict"] for r in inp.crosscheck] == ["agrees"] * 4
    assert _check_live(inp, 25) >= 25
    # exact (bit for bit) where no phase hint is involved
    cc = inp.test_points[0]
    assert all(v["agreement"] == "equal" for v in cc.live.values())
    assert inp.aircraft == "F-99A (recorded in the bag)"  # from the run description


_REFS = _reference_bags() or [pytest.param(None, marks=pytest.mark.skip(
    reason="no bag under bags/reference/ yet (the card bag above stands in for it)"))]


@pytest.mark.parametrize("bag", _REFS, ids=lambda p: p.name if p else "none")
def test_reference_bag_reduces_to_the_live_metrics(bag):
    red = reduce_inputs([bag])
    inp = red.inputs[0]
    assert inp.error is None, inp.error
    assert inp.test_points, inp.issues
    if inp.live_metrics:
        _check_live(inp, 1)
    for row in inp.crosscheck:
        assert row["verdict"] == "agrees", row


@pytest.mark.slow
def test_events_are_not_needed(tmp_path):
    """Without the event topic the same test points and metrics come out."""
    h, ev, params = synth.flight("combat_cycle")
    with_ev = synth.write_project_bag(tmp_path / "a", [("combat_cycle", h, ev, params)])
    no_ev = synth.write_project_bag(tmp_path / "b", [("combat_cycle", h, [], params)],
                                    metrics=False)
    a = reduce_inputs([with_ev]).inputs[0].test_points[0]
    b = reduce_inputs([no_ev]).inputs[0].test_points[0]
    assert a.point.maneuver == b.point.maneuver == "combat_cycle"
    assert {k: m.value for k, m in a.metrics.items()} == {k: m.value for k, m in b.metrics.items()}
