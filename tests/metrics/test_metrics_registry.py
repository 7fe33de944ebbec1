"""The metric registry is complete and consistent: every metric the library computes has a
row with its SI unit, every row's display unit is one the display table converts to, and
the live node families are the registry's."""

from __future__ import annotations

import math

import pytest
from agility_metrics.display import display, label, metric_factor, unit_factor
from agility_metrics.metrics.registry import METRICS, NODE_FAMILIES, REGISTRY, node_family
from agility_sim.units import FT_M, KT_MPS


def test_rows_are_unique_and_complete():
    assert len(REGISTRY) == len(METRICS)
    for m in METRICS:
        assert m.node in NODE_FAMILIES, m
        assert m.label and m.units and m.display_units, m
        assert bool(m.thesis_row) == bool(m.thesis_from), m
        factor, shown = metric_factor(m.name, m.units)
        assert shown == m.display_units, m  # the display table knows the pair
        assert math.isfinite(factor) and factor > 0


def test_every_family_has_a_node_and_a_metric():
    assert set(NODE_FAMILIES) == {m.node for m in METRICS}


def test_an_unknown_metric_goes_to_the_catch_all_node():
    assert node_family("some_future_metric") == "pa"
    assert label("some_future_metric") == "some_future_metric"


def test_display_by_hand():
    """25,935 ft*s of DT, 1 kt/s of McAtee bleed rate, 90 deg: converted as a person would."""
    v, u = display("dt_m_s", 25935.0 * FT_M, "m*s")
    assert u == "ft*s" and v == pytest.approx(25935.0, rel=1e-15)
    v, u = display("mcatee_bleed_rate_mps2", KT_MPS, "m/s^2")
    assert u == "kt/s" and v == pytest.approx(1.0, rel=1e-15)
    assert unit_factor("rad")[1] == "deg" and unit_factor("rad")[0] * math.pi / 2 == \
        pytest.approx(90.0, rel=1e-15)
    assert math.isnan(display("dt_m_s", math.nan, "m*s")[0])


@pytest.mark.slow
def test_every_computed_metric_has_a_row_with_its_units():
    from agility_metrics.maneuver_metrics import compute_maneuver_metrics, metric_context
    from agility_sim.aircraft import load_aircraft
    from agility_sim.events import event_dicts
    from agility_sim.maneuvers import MANEUVERS, build_maneuver, fly

    ac = load_aircraft("f99a")
    seen = set()
    for name in MANEUVERS:
        man = build_maneuver(name, {})
        run = fly(man, ac)
        h = run.single()
        got = compute_maneuver_metrics(name, h, event_dicts(run.events_of(0)),
                                       metric_context(ac, name, h, man.params))
        for key, r in got.items():
            assert key in REGISTRY, f"{name}: {key} has no registry row"
            assert REGISTRY[key].units == r.units, key
            seen.add(key)
    # every row but the node-only instantaneous Herbst values is computed somewhere
    assert {m.name for m in METRICS if "instant" not in m.name} == seen
