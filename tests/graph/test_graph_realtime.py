"""Real-time mode: the flight-dynamics node steps on the wall clock at 1/dt with the
latest command. Nothing here is timed: the run must complete, the node reports its
step-period jitter, and when every command arrived in time the result is the headless one.
"""

from __future__ import annotations

import re

import pytest
from support.graph import TMP, assert_history_equal, headless

pytestmark = [pytest.mark.graph, pytest.mark.slow]


def test_realtime_run_completes_and_reports_its_jitter():
    from agility_graph.launcher import run_card
    from agility_metrics.bag import open_bag, read_run
    from agility_sim.card import CardEntry

    bag = TMP / "realtime"
    result = run_card([CardEntry("loaded_roll")], "f99a", bag, realtime=True)
    assert result.ok, (result.crashes, result.missing)
    assert result.completed(0)
    log = (result.log_dir / "flight_dynamics.log").read_text()
    m = re.search(r"realtime: (\d+) periods, (\d+) late commands, jitter p50 (\d+) us, "
                  r"p99 (\d+) us", log)
    assert m, log
    rec = read_run(open_bag(bag))[0]
    n = len(rec.history["time_s"])
    assert int(m.group(1)) >= n - 2
    assert open_bag(bag).run_info()["mode"] == "realtime"
    if int(m.group(2)) == 0:  # every command in time: the same flight as lockstep
        h, _, _ = headless("loaded_roll")
        assert_history_equal(h, rec.history, "realtime")
