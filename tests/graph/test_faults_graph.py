"""Faults of a graph run: the recorder SIGKILLed mid-run, a metric node killed and
respawned, a node crash, and Ctrl-C on ``agility fly``. Triggers are maneuver events, so
nothing here depends on timing."""

from __future__ import annotations

import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
from support.graph import (
    AGILITY,
    TMP,
    assert_metrics_agree,
    env,
    headless,
    no_children_left,
)

pytestmark = [pytest.mark.graph, pytest.mark.slow]


def _card(*names):
    from agility_sim.card import CardEntry

    return [CardEntry(n) for n in names]


def _kill_on(phase: str, node: str, maneuver_index: int = 0, sig=signal.SIGKILL):
    """(graph_hook, on_event) that kill ``node`` when ``phase`` begins."""
    box = {}

    def hook(g):
        box["g"] = g

    def on_event(msg):
        if (msg.maneuver_index == maneuver_index and msg.phase == phase
                and int(msg.event) == 1 and "killed" not in box):
            box["killed"] = True
            box["g"].kill(node, sig)

    return hook, on_event, box


def _live_processes(marker: str) -> list[int]:
    """Pids of processes whose command line mentions ``marker`` (the run's log dir)."""
    pids = []
    for p in Path("/proc").iterdir():
        if p.name.isdigit():
            try:
                if marker in (p / "cmdline").read_bytes().decode(errors="replace"):
                    pids.append(int(p.name))
            except OSError:
                pass
    return pids


# ---- the recorder is SIGKILLed ----------------------------------------------------------
@pytest.fixture(scope="module")
def killed_recorder():
    from agility_graph.launcher import run_card

    bag = TMP / "recorder-killed"
    hook, on_event, box = _kill_on("to_idle", "recorder")  # at step 300 of 1700
    result = run_card(_card("power_transition"), "f99a", bag, graph_hook=hook,
                      on_event=on_event)
    assert box.get("killed")
    return result, bag


def test_recorder_kill_is_reported_and_the_graph_stops(killed_recorder):
    result, _ = killed_recorder
    assert not result.ok
    assert any("'recorder'" in c and "-9" in c for c in result.crashes), result.crashes
    assert no_children_left(result)


def test_killed_recorder_bag_is_readable_to_its_last_chunk(killed_recorder):
    from agility_metrics.bag import TruncatedBagError, open_bag, read_run

    _, bag = killed_recorder
    assert not (bag / "metadata.yaml").exists()
    with pytest.raises(TruncatedBagError):
        open_bag(bag)
    b = open_bag(bag, recover=True)
    assert b.recovered
    rec = read_run(b)[0]
    n = len(rec.history["time_s"])
    h, _, _ = headless("power_transition")
    assert 100 < n < len(h["time_s"])  # killed after the first dwell, well before the end
    for f, v in h.items():  # what was recorded is exactly the run's beginning
        assert np.array_equal(v[:n], rec.history[f]), f
    assert b.run_info()["maneuvers"][0]["name"] == "power_transition"


def test_killed_recorder_bag_read_independently_by_mcap(killed_recorder):
    """The mcap library's stream reader decodes the same messages (mcap_ros2)."""
    from agility_metrics.bag import open_bag
    from mcap.exceptions import McapError
    from mcap.records import Channel, Message, Schema
    from mcap.stream_reader import StreamReader
    from mcap_ros2.decoder import DecoderFactory

    _, bag = killed_recorder
    schemas, channels, states = {}, {}, []
    factory = DecoderFactory()
    with next(bag.glob("*.mcap")).open("rb") as f:
        try:
            for rec in StreamReader(f).records:
                if isinstance(rec, Schema):
                    schemas[rec.id] = rec
                elif isinstance(rec, Channel):
                    channels[rec.id] = rec
                elif isinstance(rec, Message):
                    ch = channels[rec.channel_id]
                    if ch.topic == "/agility/state":
                        decode = factory.decoder_for(ch.message_encoding, schemas[ch.schema_id])
                        states.append(decode(rec.data))
        except McapError:
            pass  # the truncated tail
    ours = open_bag(bag, recover=True).decoded("/agility/state")
    assert len(states) == len(ours) > 0
    assert [s.time_s for s in states] == [s.time_s for s in ours]


def test_replay_of_truncated_bag_is_one_line_exit_2(killed_recorder):
    _, bag = killed_recorder
    p = subprocess.run([str(AGILITY), "replay", str(bag)], capture_output=True, text=True,
                       env=env(), timeout=120)
    assert p.returncode == 2
    assert len(p.stderr.strip().splitlines()) == 1 and "truncated" in p.stderr
    assert "Traceback" not in p.stderr


# ---- a metric node is killed and respawned -------------------------------------------------
def test_killed_metric_node_resumes_with_the_next_maneuver():
    from agility_graph.convert import results_from_msgs
    from agility_graph.launcher import run_card

    bag = TMP / "metric-restart"
    hook, on_event, box = _kill_on("roll", "metric_ta")
    result = run_card(_card("loaded_roll", "loaded_roll"), "f99a", bag, graph_hook=hook,
                      on_event=on_event, respawn_metrics=True)
    assert box.get("killed")
    assert any("metric_ta" in c and "restarted" in c for c in result.crashes), result.crashes
    assert "metric_ta" not in result.arrays[0]  # it missed the maneuver it was killed in
    assert any(m.startswith("metric_ta: maneuver 0") for m in result.missing)
    assert "metric_ta" in result.arrays[1]  # and resumed with the next one
    _, _, expected = headless("loaded_roll")
    for i in (0, 1):  # the other nodes were not disturbed; the respawned one agrees
        assert result.completed(i)
        got = results_from_msgs(result.metrics(i).values())
        want = {k: v for k, v in expected.items()
                if i == 1 or k not in {m.name for m in result.arrays[1]["metric_ta"]}}
        assert_metrics_agree(want, got, f"maneuver {i}")
    assert no_children_left(result)


# ---- a node crashes -------------------------------------------------------------------
def test_node_crash_stops_the_graph_and_keeps_the_bag():
    from agility_graph.launcher import run_card
    from agility_metrics.bag import open_bag, read_run

    bag = TMP / "pilot-crash"
    hook, on_event, box = _kill_on("roll", "maneuver_script")
    result = run_card(_card("loaded_roll"), "f99a", bag, graph_hook=hook, on_event=on_event)
    assert box.get("killed")
    assert any("'maneuver_script'" in c for c in result.crashes), result.crashes
    assert no_children_left(result)
    b = open_bag(bag)  # closed cleanly by the recorder: complete, not truncated
    assert not b.recovered and len(read_run(b)[0].history["time_s"]) > 100


def test_bad_node_parameter_is_a_crash_with_its_reason():
    from agility_graph.launcher import run_card

    result = run_card(_card("loaded_roll"), "f99a", None, record=False,
                      extra_fd_params={"mode": "warp"})
    assert any("'flight_dynamics'" in c and "mode='warp'" in c for c in result.crashes), \
        result.crashes
    assert no_children_left(result)


# ---- Ctrl-C -----------------------------------------------------------------------------
def test_ctrl_c_stops_every_process_and_closes_the_bag():
    from agility_metrics.bag import open_bag

    bag = TMP / "ctrl-c"
    log = bag.parent / f"{bag.name}.log"
    p = subprocess.Popen([str(AGILITY), "fly", "level_turn", "--bag", str(bag)], env=env(),
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    fd_log = log / "flight_dynamics.log"
    for _ in range(1200):  # until the flight is under way (at most 120 s)
        if fd_log.exists() and "maneuver 0:" in fd_log.read_text():
            break
        time.sleep(0.1)
    else:
        p.kill()
        pytest.fail("the flight never started")
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 130, err
    assert "interrupted" in err and "Traceback" not in err
    assert _live_processes(str(log)) == []
    b = open_bag(bag)  # complete: metadata.yaml written, nothing recorded lost
    assert not b.recovered and b.of("/agility/state")
