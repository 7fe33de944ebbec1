"""One study run through the node graph (the launcher), recorded to a bag: the flyer that
``agility study --graph`` gives :func:`agility_metrics.study.driver.run_matrix`.

The launcher starts the graph's processes in this process's ROS domain (the driver gives
every worker its own), flies the run's one-maneuver card, records ``<run>/bag`` and stops
the graph. The record is then built from the bag, as `agility correlate` would read it, and
the bag's metadata gets the study description (``agility.study``).
"""

from __future__ import annotations

import shutil
import time
from pathlib import Path

from agility_metrics.bag.runs import read_events, read_history
from agility_metrics.study.headless import Flown
from agility_metrics.study.matrix import RunSpec
from agility_metrics.study.records import (
    BAG_SUBDIR,
    FAILURE_GRAPH,
    FAILURE_RUN,
    RunRecord,
    annotate,
    failed,
    record_of,
)
from agility_sim.aircraft import load_aircraft
from agility_sim.card import CardEntry
from agility_sim.events import CLOSING_NAMES

from agility_graph.launcher import METRIC_FAMILIES, run_card

#: metric families of the graph (all of the launcher's by default)
FAMILIES: tuple[str, ...] | None = None


def fly_spec(spec: RunSpec, aircraft_name: str, bags: Path, dt_s: float = 0.01,
             families: tuple[str, ...] | None = None) -> RunRecord:
    """Fly ``spec`` through the graph; the run's record (status failed if the graph was not
    healthy, FAILURE_GRAPH, or the maneuver produced no data, FAILURE_RUN)."""
    run_dir = Path(bags) / spec.run_id
    bag = run_dir / BAG_SUBDIR
    if bag.exists():
        shutil.rmtree(bag)  # an unfinished earlier attempt
    log = run_dir / "graph.log"
    if log.exists():
        shutil.rmtree(log)
    run_dir.mkdir(parents=True, exist_ok=True)
    entry = CardEntry(spec.maneuver, spec.mach, spec.altitude_ft, dict(spec.params))
    t0 = time.perf_counter()
    result = run_card([entry], aircraft_name, bag, dt_s=dt_s, quiet=True, log_dir=log,
                      families=families or FAMILIES or METRIC_FAMILIES)
    wall = time.perf_counter() - t0
    problems = result.crashes + [f"metrics missing from {m}" for m in result.missing]
    if result.interrupted:
        problems.append("interrupted")
    if problems or not bag.exists():
        return failed(spec, "; ".join(problems) or "no bag recorded", FAILURE_GRAPH,
                      aircraft_name, "graph", dt_s, wall, BAG_SUBDIR if bag.exists() else "")
    try:
        history = read_history(bag)
        events = read_events(bag)
    except ValueError as exc:
        return failed(spec, str(exc), FAILURE_RUN, aircraft_name, "graph", dt_s, wall,
                      BAG_SUBDIR)
    ends = [e for e in events if e["event"] in CLOSING_NAMES]
    completed = bool(ends and ends[-1]["event"] == "END")
    reason = ends[-1]["reason"] if ends else "no END event in the bag"
    flown = Flown(spec, history, events, completed, reason, wall)
    ac = load_aircraft(aircraft_name)
    rec = record_of(flown, aircraft_name, "graph", dt_s, aircraft=ac,
                    bag=BAG_SUBDIR)
    if len(history["time_s"]) < 2:
        rec.status, rec.reason, rec.failure = "failed", "no state recorded", FAILURE_RUN
    annotate(bag, rec)
    return rec
