"""End to end: every maneuver of the library flown through the node graph (real processes,
real Fast DDS on the suite's isolated domain), recorded, and replayed.

One graph run flies the whole library as a card (one maneuver after the other), which is
what ``make demo`` does too; its bag is then replayed through the player and the metric
nodes. Three sources must agree to 1e-9: the headless core, the live graph, the replay.
"""

from __future__ import annotations

import json

import pytest
from agility_sim.events import EventKind
from support.bag_readers import history_of, states_mcap, states_rosbags
from support.graph import (
    assert_history_equal,
    assert_metrics_agree,
    card_id,
    card_replay,
    card_run,
    headless_of,
    library_card,
    no_children_left,
)

pytestmark = [pytest.mark.graph, pytest.mark.slow]

ENTRIES = library_card()
CARD = [e.name for e in ENTRIES]
IDS = [card_id(e) for e in ENTRIES]


@pytest.fixture(scope="module")
def run():
    result, bag = card_run()
    assert result.ok, f"graph run failed: {result.crashes} {result.missing}"
    return result, bag


@pytest.fixture(scope="module")
def records(run):
    from agility_metrics.bag import open_bag, read_run

    _, bag = run
    return read_run(open_bag(bag))


def test_every_node_stopped_cleanly(run):
    result, _ = run
    assert no_children_left(result)
    assert all(code == 0 for code in result.returncodes.values()), result.returncodes


@pytest.mark.parametrize("index", range(len(CARD)), ids=IDS)
def test_graph_reproduces_the_headless_run(records, index):
    """The recorded state history equals the headless core's bit for bit (nothing lost)."""
    name = CARD[index]
    h, ev, _ = headless_of(ENTRIES[index])
    rec = records[index]
    assert rec.name == name
    assert_history_equal(h, rec.history, name)
    got = [{"time_s": e.time_s, "step": int(e.step), "phase": e.phase,
            "event": EventKind(e.event).name,
            "reason": e.reason} for e in rec.events]
    assert got == ev


@pytest.mark.parametrize("index", range(len(CARD)), ids=IDS)
def test_live_metrics_agree_with_headless(run, index):
    from agility_graph.convert import results_from_msgs

    result, _ = run
    _, _, expected = headless_of(ENTRIES[index])
    assert result.completed(index) or any(e.event == EventKind.LIMIT for e in result.events[index])
    live = results_from_msgs(result.metrics(index).values())
    assert_metrics_agree(expected, live, f"live {CARD[index]}")


@pytest.mark.parametrize("index", range(len(CARD)), ids=IDS)
def test_replayed_metrics_agree_with_headless(index):
    from agility_graph.convert import results_from_msgs

    rep = card_replay()
    assert rep.ok, f"replay failed: {rep.crashes} {rep.missing}"
    _, _, expected = headless_of(ENTRIES[index])
    assert_metrics_agree(expected, results_from_msgs(rep.metrics(index).values()),
                         f"replay {CARD[index]}")


def test_every_metric_node_reports_every_maneuver(run):
    from agility_graph.launcher import METRIC_FAMILIES

    result, _ = run
    for i in range(len(CARD)):
        assert set(result.arrays[i]) == {f"metric_{f}" for f in METRIC_FAMILIES}


def test_a_run_ended_by_a_limit_is_flown_like_headless(run, records):
    """The dive ends on the ground: LIMIT, and the flagged last state is in the history."""
    result, _ = run
    i = len(CARD) - 1
    ends = [e for e in result.events[i] if e.event == EventKind.LIMIT]
    assert ends and ends[0].reason == "ground reached"
    assert int(records[i].history["flags"][-1]) & 128  # FLAG_GROUND


def test_topics_recorded_completely(run, records):
    """Per maneuver: one command per step, /clock and pose with every state; the path."""
    from agility_metrics.bag import open_bag

    _, bag = run
    b = open_bag(bag)
    states = b.decoded("/agility/state")
    commands = b.decoded("/agility/command")
    assert len(b.of("/clock")) == len(states) == len(b.of("/agility/pose"))
    for rec in records:
        n = len([s for s in states if s.maneuver_index == rec.index])
        mine = [c for c in commands if c.maneuver_index == rec.index]
        assert [c.step for c in mine] == list(range(n - 1))
    assert b.of("/agility/path")
    stamps = [s.header.stamp.sec * 10**9 + s.header.stamp.nanosec for s in states]
    # monotonic run time; a run ended by a limit holds its last time twice (the dive)
    assert stamps == sorted(stamps) and len(stamps) - len(set(stamps)) == 1


def test_run_description_is_in_the_bag(run):
    from agility_metrics.bag import open_bag
    from agility_sim.aircraft import load_aircraft

    _, bag = run
    b = open_bag(bag)
    info = b.run_info()
    assert info == json.loads(b.custom_data["agility.run_info"])
    assert info["aircraft"]["text"] == load_aircraft("f99a").text
    assert [m["name"] for m in info["maneuvers"]] == CARD
    assert info["maneuvers"][-1]["overrides"] == {"pitch_change_deg": -60.0, "hold_s": 10.0}
    assert info["maneuvers"][0]["params"]["max_time_s"] == 120.0
    assert info["software_version"].startswith("agility ")
    assert info["dt_s"] == 0.01 and info["mode"] == "lockstep"


@pytest.mark.parametrize("reader", [states_rosbags, states_mcap], ids=["rosbags", "mcap"])
def test_graph_bag_read_independently(run, reader):
    """The card's recorded bag, read by either library, is the headless history."""
    result, bag = run
    assert result.ok
    states = reader(bag)
    for i, entry in enumerate(ENTRIES):
        h, _, _ = headless_of(entry)
        assert_history_equal(h, history_of(states, i), f"{reader.__name__} {entry.name}")
