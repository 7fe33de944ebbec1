"""Graph runs you can trust: concurrent runs never see each other (each gets a private ROS
domain, discovery on this host), the lockstep holds on a busy machine, and runs never share
a bag or a log directory. (Nodes die with their launcher: test_graph_kill.py.)"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest
from support.graph import (
    AGILITY,
    assert_history_equal,
    env,
    fly_process,
    headless,
    recorded_history,
)

pytestmark = pytest.mark.graph

#: (maneuver, overrides) of the short flights these tests fly
ROLL = ("loaded_roll", ())
PITCH = ("pitch_capture", ())
SHORT_ROLL = ("loaded_roll", (("stabilize_s", 0.2),))


def test_three_runs_at_once_each_equal_their_headless_run(tmp_path):
    """Two identical runs and one other maneuver started together: each prints its own
    maneuver, in its own domain, and records exactly its headless history."""
    runs = [(tmp_path / "a", ROLL), (tmp_path / "b", ROLL), (tmp_path / "c", PITCH)]
    procs = [fly_process(bag, name) for bag, (name, _) in runs]
    outs = [p.communicate(timeout=600) for p in procs]
    domains = set()
    for (bag, (name, over)), p, (out, err) in zip(runs, procs, outs, strict=True):
        assert p.returncode == 0, (name, err[-2000:])
        doc = json.loads(out)
        assert doc["maneuver"] == name and doc["graph_ok"] and doc["completed"], doc
        domains.add(doc["domain_id"])
        h, _, _ = headless(name, over)
        assert_history_equal(h, recorded_history(bag), f"concurrent {bag.name}")
    assert len(domains) == 3  # never shared


#: the soak: rounds of graph runs flown two at a time, beside two CPU-bound processes
SOAK_ROUNDS, SOAK_AT_ONCE = 4, 2


@pytest.mark.slow
def test_runs_under_load_never_fail(tmp_path):
    """Eight graph runs, two at a time (each in its own domain), with two CPU-bound
    processes beside them on the machine: every one completes its lockstep and equals the
    headless run (a short roll; the pilot loop, one metric node and the recorder)."""
    from concurrent.futures import ThreadPoolExecutor

    from agility_graph.launcher import run_card
    from agility_sim.card import CardEntry

    name, over = SHORT_ROLL
    h, _, _ = headless(name, over)

    def fly(k: int):
        bag = tmp_path / f"r{k:02d}"
        res = run_card([CardEntry(name, overrides=dict(over))], "f99a", bag,
                       families=("ta",))
        try:
            assert res.ok, (res.crashes, res.missing, res.foreign)
            assert res.completed(0)
            assert_history_equal(h, recorded_history(bag), f"run {k}")
        except AssertionError as exc:
            return f"run {k}: {exc}"
        return res.domain_id

    hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2)]
    outcomes = []
    try:
        with ThreadPoolExecutor(SOAK_AT_ONCE) as pool:
            for r in range(SOAK_ROUNDS):
                ks = range(r * SOAK_AT_ONCE, (r + 1) * SOAK_AT_ONCE)
                round_ = list(pool.map(fly, ks))
                outcomes += round_
                assert len(set(round_)) == SOAK_AT_ONCE, round_  # distinct domains
    finally:
        for hog in hogs:
            hog.kill()
            hog.wait()
    failures = [o for o in outcomes if isinstance(o, str)]
    assert failures == [] and len(outcomes) == SOAK_ROUNDS * SOAK_AT_ONCE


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
