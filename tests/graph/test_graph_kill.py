"""Nodes die with their launcher whatever kills it (SIGTERM, SIGKILL), the bag it recorded
stays readable, and a new run right after is the headless one."""

from __future__ import annotations

import signal
import time
from pathlib import Path

import pytest
from support.graph import assert_history_equal, fly_process, headless, recorded_history

pytestmark = pytest.mark.graph

#: (maneuver, overrides) of the run after the kill: a short roll
SHORT_ROLL = ("loaded_roll", (("stabilize_s", 0.2),))


def _node_pids(log_dir: Path) -> list[int]:
    """Processes whose command line names the run's log directory (its nodes)."""
    out = []
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            cmd = (d / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue
        if str(log_dir) in cmd:
            out.append(int(d.name))
    return out


def _wait_flying(bag: Path, timeout_s: float = 300.0) -> None:
    """Until the recorder has flushed a few chunks of the flight."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        files = list(bag.glob("*.mcap")) if bag.is_dir() else []
        if files and files[0].stat().st_size > 200_000:
            return
        time.sleep(0.2)
    raise AssertionError(f"the graph did not start flying: {bag}")


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL], ids=["SIGTERM", "SIGKILL"])
def test_nodes_die_with_their_launcher(tmp_path, sig):
    """Kill the launcher mid-flight: no node survives 5 s, the bag is closed (or, at worst,
    recoverable), and a new run right after equals its headless run bit for bit."""
    bag = tmp_path / "killed"
    log = tmp_path / "killed.log"
    p = fly_process(bag, "level_turn", "--set", "duration_s=100")
    _wait_flying(bag)
    assert len(_node_pids(log)) == 9
    p.send_signal(sig)
    p.communicate(timeout=120)
    deadline = time.monotonic() + 5.0
    while _node_pids(log) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert _node_pids(log) == [], "nodes outlived their launcher"
    if sig == signal.SIGTERM:
        assert p.returncode == 128 + signal.SIGTERM
    h = recorded_history(bag, recover=not (bag / "metadata.yaml").exists())
    assert len(h["time_s"]) > 10
    after = tmp_path / "after"
    q = fly_process(after, SHORT_ROLL[0], "--set", "stabilize_s=0.2")
    out, err = q.communicate(timeout=600)
    assert q.returncode == 0, err[-2000:]
    assert_history_equal(headless(*SHORT_ROLL)[0], recorded_history(after), "run after the kill")
