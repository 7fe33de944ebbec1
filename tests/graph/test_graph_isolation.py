"""Graph runs you can trust: concurrent runs never see each other (each gets a private ROS
domain, discovery on this host), nodes die with their launcher whatever kills it, the
lockstep holds on a busy machine, and runs never share a bag or a log directory."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from support.graph import AGILITY, assert_history_equal, env, headless

pytestmark = pytest.mark.graph

#: (maneuver, overrides) of the short flights these tests fly
ROLL = ("loaded_roll", ())
PITCH = ("pitch_capture", ())


def _fly(bag: Path, maneuver: str, *extra: str) -> subprocess.Popen:
    return subprocess.Popen([str(AGILITY), "fly", maneuver, "--bag", str(bag), "--json",
                             *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env(), start_new_session=True)


def _recorded(bag: Path, recover: bool = False) -> dict:
    from agility_metrics.bag import open_bag, read_run

    return read_run(open_bag(bag, recover=recover))[0].history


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


def test_three_runs_at_once_each_equal_their_headless_run(tmp_path):
    """Two identical runs and one other maneuver started together: each prints its own
    maneuver, in its own domain, and records exactly its headless history."""
    runs = [(tmp_path / "a", ROLL), (tmp_path / "b", ROLL), (tmp_path / "c", PITCH)]
    procs = [_fly(bag, name) for bag, (name, _) in runs]
    outs = [p.communicate(timeout=600) for p in procs]
    domains = set()
    for (bag, (name, over)), p, (out, err) in zip(runs, procs, outs, strict=True):
        assert p.returncode == 0, (name, err[-2000:])
        doc = json.loads(out)
        assert doc["maneuver"] == name and doc["graph_ok"] and doc["completed"], doc
        domains.add(doc["domain_id"])
        h, _, _ = headless(name, over)
        assert_history_equal(h, _recorded(bag), f"concurrent {bag.name}")
    assert len(domains) == 3  # never shared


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
    p = _fly(bag, "level_turn", "--set", "duration_s=100")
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
    h = _recorded(bag, recover=not (bag / "metadata.yaml").exists())
    assert len(h["time_s"]) > 10
    after = tmp_path / "after"
    q = _fly(after, ROLL[0])
    out, err = q.communicate(timeout=600)
    assert q.returncode == 0, err[-2000:]
    assert_history_equal(headless(*ROLL)[0], _recorded(after), "run after the kill")


@pytest.mark.slow
def test_twenty_runs_under_load_never_fail(tmp_path):
    """Twenty graph runs in a row with two CPU-bound processes beside them: every one
    completes its lockstep and equals the headless run (a short roll; the pilot loop, one
    metric node and the recorder)."""
    from agility_graph.launcher import run_card
    from agility_sim.card import CardEntry

    over = (("stabilize_s", 0.2),)
    h, _, _ = headless("loaded_roll", over)
    hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2)]
    failures = []
    try:
        for k in range(20):
            bag = tmp_path / f"r{k:02d}"
            res = run_card([CardEntry("loaded_roll", overrides=dict(over))], "f99a", bag,
                           families=("ta",))
            try:
                assert res.ok, (res.crashes, res.missing, res.foreign)
                assert res.completed(0)
                assert_history_equal(h, _recorded(bag), f"run {k}")
            except AssertionError as exc:
                failures.append(f"run {k}: {exc}")
    finally:
        for hog in hogs:
            hog.kill()
            hog.wait()
    assert failures == []


def test_bag_names_and_log_directories_are_never_shared(tmp_path):
    from agility_graph.launcher import LaunchError, claim_log_dir, default_bag

    names = {default_bag("combat_cycle") for _ in range(1000)}
    assert len(names) == 1000
    bag = tmp_path / "same"
    assert claim_log_dir(bag) == tmp_path / "same.log"
    with pytest.raises(LaunchError, match="taken by another run"):
        claim_log_dir(bag)  # a second run given the same bag cannot start


def test_private_domains_are_leased_once(tmp_path):
    from agility_graph.launcher.domains import lease

    a, b = lease(), lease()
    try:
        assert a.domain_id != b.domain_id
        c = subprocess.run([sys.executable, "-c", "from agility_graph.launcher.domains import "
                            "lease; print(lease().domain_id)"], capture_output=True, text=True,
                           env=env(), timeout=120)
        assert int(c.stdout) not in (a.domain_id, b.domain_id)
    finally:
        a.release()
        b.release()


@pytest.mark.parametrize("value", ["abc", "-1", "233", "1e3", ""])
def test_bad_domain_ids_are_one_line_errors(value):
    r = subprocess.run([str(AGILITY), "fly", "loaded_roll", "--domain-id", value],
                       capture_output=True, text=True, env=env(), timeout=120)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert "0..232" in r.stderr and "Traceback" not in r.stderr
    e = dict(env(), ROS_DOMAIN_ID=value or " x")
    r = subprocess.run([str(AGILITY), "fly", "loaded_roll"], capture_output=True, text=True,
                       env=e, timeout=120)
    assert r.returncode == 2 and "ROS_DOMAIN_ID" in r.stderr and "0..232" in r.stderr


def test_a_foreign_node_in_the_domain_makes_the_run_not_ok(tmp_path):
    """Joining a domain on purpose where another node lives: the run refuses success."""
    from agility_graph.launcher import run_card
    from agility_sim.card import CardEntry

    domain = 200 + os.getpid() % 30
    code = ("import rclpy, time\nrclpy.init()\nn = rclpy.create_node('intruder')\n"
            "t = time.monotonic()\nwhile time.monotonic() - t < 600: rclpy.spin_once(n, "
            "timeout_sec=0.1)\n")
    intruder = subprocess.Popen([sys.executable, "-c", code],
                                env=dict(env(), ROS_DOMAIN_ID=str(domain)))
    try:
        res = run_card([CardEntry("loaded_roll", overrides={"stabilize_s": 0.2})], "f99a",
                       tmp_path / "joined", families=("ta",), domain_id=domain)
    finally:
        intruder.kill()
        intruder.wait()
    assert res.domain_id == domain
    assert not res.ok and any("intruder" in f for f in res.foreign), res.foreign
