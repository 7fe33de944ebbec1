"""The command line's graph runs: ``fly --graph``, the bag summaries that ``fly``, ``demo``
and ``replay`` print, and the lines they print while a graph runs.

A summary of a recorded maneuver has the headless run's shape (:func:`summary.run_summary`),
with the ``metrics`` object taken from the live AgilityMetric messages or from the bag.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np
from agility_metrics.bag import open_bag, read_run
from agility_metrics.bag.errors import BagError
from agility_metrics.display import display, label
from agility_sim.card import aircraft_from_info, card_from_info, entry_of
from agility_sim.events import EventKind, is_closing
from agility_sim.maneuvers.runner import Event, FlightRun

from agility_graph.cli.common import fail, graph_domain, print_json
from agility_graph.cli.summary import print_summary, run_summary, write_csv
from agility_graph.convert import metrics_json, results_from_msgs
from agility_graph.launcher import GraphResult, LaunchError, default_bag, run_card


def _shown(m) -> str:
    value, unit = display(m.name, m.value, m.units)
    return f"{label(m.name)} {value:.6g} {unit}" + ("" if m.valid else " (invalid)")


def print_metrics_line(msg) -> None:
    """One AgilityMetricArray as it arrives: display names, values in display units."""
    items = ", ".join(_shown(m) for m in msg.metrics)
    print(f"  [{msg.node}] {msg.maneuver}: {items or '(none for this maneuver)'}", flush=True)


def run_graph(start: Callable[[], GraphResult]) -> GraphResult:
    """Run a graph (``start()``): a launch failure is one line and exit code 2; node crashes
    and missing metrics are reported on stderr."""
    try:
        result = start()
    except LaunchError as exc:
        fail(str(exc))
    report_problems(result)
    return result


def report_problems(result: GraphResult) -> None:
    """Every problem of a graph run, one line each on stderr."""
    for c in result.crashes:
        sys.stderr.write(f"agility: {c}\n")
    for m in result.missing:
        sys.stderr.write(f"agility: metrics missing from {m}\n")
    if result.foreign:
        sys.stderr.write(f"agility: ROS nodes that are not this run's were in its domain "
                         f"{result.domain_id}: {', '.join(result.foreign)}; results not "
                         "trusted\n")


def exit_code(result: GraphResult) -> int | None:
    """The exit code of an interrupted run (130 Ctrl-C, 143 SIGTERM), else None."""
    if result.interrupted:
        return 128 + int(result.signal or 2)
    return None


def fly_graph(args, ac, man) -> int:
    """``agility fly MANEUVER`` through the node graph (see ``fly --help``)."""
    domain = graph_domain(args)
    bag = Path(args.bag).resolve() if args.bag else default_bag(man.name)
    if bag.exists():
        fail(f"--bag {bag}: exists already; give a new bag directory")
    if not args.json:
        mode = "real time" if args.realtime else "fast-time lockstep"
        print(f"{man.name} on {ac.name} through the node graph ({mode}); recording to {bag}",
              flush=True)
    result = run_graph(lambda: run_card([entry_of(man)], args.aircraft, bag, dt_s=args.dt,
                                        realtime=args.realtime, quiet=bool(args.json),
                                        on_metrics=None if args.json else print_metrics_line,
                                        domain_id=domain))
    if result.interrupted:
        return exit_code(result)
    summaries = summaries_from_bag(bag, result, recover=not result.ok)
    if getattr(args, "csv", None) and summaries:
        write_csv(args.csv, read_run(open_bag(bag, recover=not result.ok))[0].history)
    if args.json:
        out = summaries[0] if summaries else {"maneuver": man.name, "completed": False}
        out["bag"] = str(bag)
        out["graph_ok"] = result.ok
        out["domain_id"] = result.domain_id
        print_json(out)
    elif summaries:
        print_summary(summaries[0])
        print(f"  bag: {bag}")
    if not result.ok:
        return 1
    if not summaries:
        sys.stderr.write(f"agility: the run recorded no maneuver in {bag}\n")
        return 1
    if not summaries[0]["completed"]:
        sys.stderr.write(f"agility: {man.name} did not complete: "
                         f"{summaries[0].get('end_reason', '?')}\n")
        return 1
    return 0


def summaries_from_bag(bag: Path, result: GraphResult | None = None,
                       recover: bool = False) -> list[dict]:
    """The headless-style summary of each maneuver of a recorded run, with the ``metrics``
    object taken from the live AgilityMetric messages (``result``) or from the bag."""
    try:
        b = open_bag(bag, recover=recover)
    except BagError as exc:
        sys.stderr.write(f"agility: {exc}\n")
        return []
    return run_summaries(b, result)


def run_summaries(b, result: GraphResult | None = None) -> list[dict]:
    info = b.run_info()
    ac = aircraft_from_info(info)
    card = card_from_info(info)
    out = []
    for rec in read_run(b):
        if rec.index >= len(card) or not len(rec.history["time_s"]):
            continue
        man = card[rec.index].build()
        events = [Event(int(e.step), float(e.time_s), 0, str(e.maneuver), str(e.phase),
                        int(e.event), str(e.reason)) for e in rec.events]
        ends = [e for e in events if is_closing(e)]
        end_step = np.int64(len(rec.history["time_s"]) - 1)
        run = FlightRun(man, ac, float(info.get("dt_s", 0.01)), rec.history, events, end_step,
                        np.array(bool(ends and ends[-1].event == EventKind.END)),
                        [ends[-1].reason if ends else f"not finished: the bag ends here "
                                                      f"({b.cut or 'cut'})"])
        s = run_summary(run, rec.history)
        live = result.metrics(rec.index) if result is not None else {
            str(m.name): m for node in sorted(rec.metrics) for m in rec.metrics[node]}
        s["metrics"] = metrics_json(results_from_msgs(live.values()))
        s["maneuver_index"] = rec.index
        out.append(s)
    return out
