"""Shared helpers of the graph, bag and fault tests (no tests here).

Graph runs are expensive (real processes, real DDS), so the few that several test modules
use are memoised here for the whole session.
"""

from __future__ import annotations

import functools
import math
import os
import subprocess
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
AGILITY = ROOT / "agility"
TMP = Path(tempfile.mkdtemp(prefix="agility-graph-tests-"))
REL = 1e-9


def library_card():
    """Every maneuver of the library at its default condition, and one that a limit ends
    (a dive into the ground: the core does not take the last step)."""
    from agility_sim.card import CardEntry
    from agility_sim.maneuvers.library import MANEUVERS

    dive = CardEntry("pitch_capture", 0.6, 1000.0, {"pitch_change_deg": -60.0, "hold_s": 10.0})
    return [CardEntry(name) for name in MANEUVERS] + [dive]


def card_id(entry) -> str:
    return entry.name + ("-" + "-".join(f"{k}{v:g}" for k, v in entry.overrides.items())
                         if entry.overrides else "")


def headless_of(entry):
    """:func:`headless` of a card entry."""
    return headless(entry.name, tuple(sorted(entry.overrides.items())), entry.mach,
                    entry.altitude_ft)


@functools.cache
def headless(name: str, overrides: tuple = (), mach=None, altitude_ft=None, dt_s=0.01):
    """(history, events, metrics) of the headless core for one maneuver."""
    from agility_metrics.maneuver_metrics import compute_maneuver_metrics, metric_context
    from agility_sim.aircraft import load_aircraft
    from agility_sim.events import event_dicts
    from agility_sim.maneuvers import build_maneuver, fly

    ac = load_aircraft("f99a")
    man = build_maneuver(name, dict(overrides), mach=mach, altitude_ft=altitude_ft)
    run = fly(man, ac, dt_s)
    h = run.single()
    ev = event_dicts(run.events_of(0))
    res = compute_maneuver_metrics(name, h, ev, metric_context(ac, name, h, man.params))
    return h, ev, res


def close(a: float, b: float, rel: float = REL) -> bool:
    if a is None or b is None:
        return a is None and b is None
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return a == b or abs(a - b) <= rel * max(abs(a), abs(b))


def assert_metrics_agree(expected: dict, got: dict, what: str, rel: float = REL) -> None:
    """Same names, validity and reasons; values, windows and conditions within ``rel``."""
    assert set(got) == set(expected), f"{what}: names differ: {set(got) ^ set(expected)}"
    for name, e in expected.items():
        g = got[name]
        assert bool(g.valid) == bool(e.valid), f"{what}: {name} valid {g.valid} != {e.valid}"
        assert g.units == e.units and g.reason == e.reason, f"{what}: {name}: {g} != {e}"
        for f in ("value", "window_start_s", "window_end_s", "mach", "altitude_m",
                  "load_factor"):
            assert close(float(getattr(e, f)), float(getattr(g, f)), rel), \
                f"{what}: {name}.{f}: {getattr(g, f)!r} != {getattr(e, f)!r}"


def assert_json_metrics_agree(expected: dict, got: dict, what: str, rel: float = REL) -> None:
    """The same for the JSON ``metrics`` objects (None stands for NaN)."""
    assert set(got) == set(expected), f"{what}: names differ: {set(got) ^ set(expected)}"
    for name, e in expected.items():
        g = got[name]
        assert set(g) == set(e), f"{what}: {name}: keys {set(g) ^ set(e)}"
        for k, v in e.items():
            if isinstance(v, float) or isinstance(g[k], float):
                assert close(v, g[k], rel), f"{what}: {name}.{k}: {g[k]!r} != {v!r}"
            else:
                assert g[k] == v, f"{what}: {name}.{k}: {g[k]!r} != {v!r}"


def assert_history_equal(expected: dict, got: dict, what: str) -> None:
    """Bit for bit: the graph reproduces the headless core exactly."""
    assert set(got) == set(expected), what
    n = len(expected["time_s"])
    assert len(got["time_s"]) == n, f"{what}: {len(got['time_s'])} states, headless {n}"
    for f, v in expected.items():
        assert np.array_equal(np.asarray(v), np.asarray(got[f])), f"{what}: {f} differs"


def fly_process(bag: Path, maneuver: str, *extra: str) -> subprocess.Popen:
    """``./agility fly MANEUVER --bag BAG --json EXTRA...`` started (its own session)."""
    return subprocess.Popen([str(AGILITY), "fly", maneuver, "--bag", str(bag), "--json",
                             *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env(), start_new_session=True)


def recorded_history(bag: Path, recover: bool = False) -> dict:
    """The state history of the first maneuver recorded in ``bag``."""
    from agility_metrics.bag import open_bag, read_run

    return read_run(open_bag(bag, recover=recover))[0].history


def env() -> dict:
    """The environment for child processes (inherits the suite's ROS_DOMAIN_ID)."""
    return dict(os.environ)


@functools.cache
def card_run():
    """One graph run of the whole library card, recorded (shared by several tests)."""
    from agility_graph.launcher import run_card

    bag = TMP / "card"
    result = run_card(library_card(), "f99a", bag)
    return result, bag


@functools.cache
def card_replay():
    """The replay of :func:`card_run`'s bag (as fast as possible)."""
    from agility_graph.launcher import replay

    _, bag = card_run()
    return replay(bag, rate=0.0)


def no_children_left(result) -> bool:
    """Every node process of a run has exited."""
    return all(code is not None for code in result.returncodes.values())
