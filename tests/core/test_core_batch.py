"""A batch of N aircraft equals N single runs, to 1e-12, in every history channel.

Also a crafted maneuver whose aircraft change segments at different times (hold timers
run while others are still in an earlier segment): the batch must not couple them.
"""

from __future__ import annotations

import numpy as np
import pytest
from agility_sim.aircraft import load_aircraft
from agility_sim.events import EventKind
from agility_sim.maneuvers import build_maneuver, fly
from agility_sim.maneuvers import laws as L
from agility_sim.maneuvers.library import COMMON_PARAMS, Initial, Maneuver
from agility_sim.units import DEG_RAD

pytestmark = pytest.mark.slow

MACHS = np.array([0.3, 0.4, 0.55, 0.7, 0.85])
ALTS_FT = np.array([5000.0, 10000.0, 15000.0, 10000.0, 20000.0])


@pytest.fixture(scope="module")
def f99a():
    return load_aircraft("f99a")


def _assert_same(batch, i, single):
    hb, hs = batch.single(i), single.single()
    assert set(hb) == set(hs)
    assert len(hb["time_s"]) == len(hs["time_s"]), "different run lengths"
    for name in hs:
        a, b = np.asarray(hb[name]), np.asarray(hs[name])
        if a.dtype.kind in "iub":
            np.testing.assert_array_equal(a, b, err_msg=name)
        else:
            scale = max(1.0, float(np.max(np.abs(b))))
            np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12 * scale, err_msg=name)
    ev_b = [(e.step, e.phase, e.event, e.reason) for e in batch.events_of(i)]
    ev_s = [(e.step, e.phase, e.event, e.reason) for e in single.events_of(0)]
    assert ev_b == ev_s
    assert batch.reason[i] == single.reason[0]
    assert bool(np.ravel(batch.completed)[i]) == bool(single.completed)
    assert int(np.ravel(batch.end_step)[i]) == int(single.end_step)


def test_combat_cycle_batch_equals_single_runs(f99a):
    man = build_maneuver("combat_cycle")
    batch = fly(man, f99a, mach=MACHS, altitude_ft=ALTS_FT)
    assert np.all(batch.completed)
    assert len(set(int(s) for s in batch.end_step)) == MACHS.size  # all different lengths
    for i, (m, h) in enumerate(zip(MACHS, ALTS_FT, strict=True)):
        _assert_same(batch, i, fly(man, f99a, mach=float(m), altitude_ft=float(h)))


def _crafted():
    """'a' ends when the power level has spooled from 0.5 to max A/B: after
    0.5 x spool time x spool_time_scale, different per aircraft."""
    wings_level = (L.Bank(0.0), L.LoadFactor(1.0), L.Power(1.0), 0.0)
    segments = (
        L.Segment("a", *wings_level, L.InputsSettled(1.0, 0.0)),
        L.Segment("b", *wings_level, L.BankCaptured(5.0 * DEG_RAD, 0.3), capture=True),
        L.Segment("c", *wings_level, L.After(0.05)),
    )
    params = {k: v[0] for k, v in COMMON_PARAMS.items()}
    params["max_time_s"] = 5.0
    return Maneuver("crafted", segments, Initial(throttle=0.5), params, 0.5, 10000.0, ())


@pytest.mark.parametrize("a_s", [(0.05, 0.10), (0.4, 0.8)])
def test_segment_changes_at_different_times(f99a, a_s):
    """(0.4, 0.8) s in 'a': aircraft 0 holds its bank capture in 'b' (0.3 s) while aircraft
    1 is still in 'a'. (0.05, 0.10) s: aircraft 0 leaves 'a' at 0.05 s, aircraft 1 at
    0.10 s, while aircraft 0 holds in 'b'."""
    from agility_sim.state import Design

    man = _crafted()
    scales = np.array(a_s) / (0.5 * f99a.spool_time_s)
    batch = fly(man, f99a, mach=np.full(2, 0.5), altitude_ft=np.full(2, 10000.0),
                design=Design(spool_time_scale=scales))
    assert np.all(batch.completed)
    for i, scale in enumerate(scales):
        single = fly(man, f99a, mach=0.5, altitude_ft=10000.0,
                     design=Design(spool_time_scale=float(scale)))
        assert single.completed
        _assert_same(batch, i, single)
    # and the timing is the one designed: 'a' for its spool time, then the 0.3 s hold of
    # 'b' (captured at once: wings level), then 0.05 s of 'c'
    for i, a in enumerate(a_s):
        ends = [e.time_s for e in batch.events_of(i) if e.event == EventKind.END]
        assert ends == [pytest.approx(a + 0.3 + 0.05, abs=1e-9)]


def test_design_batch_equals_single_runs(f99a):
    """Parametric batches (studies): per-aircraft design scales in one batch."""
    from agility_sim.state import Design

    scales = np.array([0.9, 1.0, 1.1])
    man = build_maneuver("loaded_roll")
    design = Design(thrust_scale=scales, wing_area_scale=scales[::-1],
                    roll_rate_scale=np.array([0.5, 1.0, 1.5]),
                    cl_max_scale=np.array([1.0, 0.8, 1.2]), n_max_scale=np.array([0.5, 1.0, 0.9]))
    batch = fly(man, f99a, mach=np.full(3, 0.4), altitude_ft=np.full(3, 10000.0),
                design=design)
    assert len(set(int(s) for s in batch.end_step)) > 1
    for i in range(3):
        one = Design(*(float(np.broadcast_to(v, 3)[i]) for v in design))
        _assert_same(batch, i, fly(man, f99a, mach=0.4, altitude_ft=10000.0, design=one))
