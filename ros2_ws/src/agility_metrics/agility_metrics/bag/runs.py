"""Runs as bags: a recorded run read back maneuver by maneuver (:func:`read_run`), and a
headless run written as the graph's recorder writes it (:func:`write_run`). ROS-free.

The recorded format: ``/agility/state`` (AircraftState, one per step), ``/agility/event``
(ManeuverEvent), ``/agility/metrics`` (AgilityMetricArray, one per metric node and
maneuver) and the latched ``/agility/run_info`` (std_msgs/String, JSON: the run
description), which is also in metadata.yaml's custom_data (``agility.run_info``).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from agility_sim.events import EventKind, event_dicts, is_closing
from agility_sim.sim import Outputs
from agility_sim.state import FLAG_ENDED

from agility_metrics.bag import topics
from agility_metrics.bag.errors import BagError
from agility_metrics.bag.reader import RUN_INFO_KEY, RUN_INFO_TOPIC, Bag, open_bag
from agility_metrics.bag.typestore import typestore
from agility_metrics.bag.writer import BagWriter

STATE_TOPIC = topics.STATE.name
EVENT_TOPIC = topics.EVENT.name
METRICS_TOPIC = topics.METRICS.name
STATE_TYPE = topics.STATE.type
EVENT_TYPE = topics.EVENT.type


@dataclass
class ManeuverRecord:
    """One maneuver of a recorded run."""

    index: int
    name: str
    history: dict[str, np.ndarray]
    events: list  #: decoded ManeuverEvent messages
    metrics: dict[str, list]  #: node -> decoded AgilityMetric list (from the arrays)
    end_step: int  #: step of the maneuver's last state (-1 if the maneuver did not finish)


def _channels() -> tuple[str, ...]:
    return Outputs._fields


def _state_columns(bag: Bag) -> dict[str, np.ndarray]:
    """Every recorded state's maneuver_index, step and Outputs fields (columnar decode)."""
    content = bag.content
    t = content.topics.get(STATE_TOPIC) if content is not None else None
    fields = ["maneuver_index", "step", *_channels()]
    if t is None or t.count == 0:
        return {f: np.zeros(0) for f in fields}
    cols = content.columns(STATE_TOPIC, fields)
    if cols.failed or cols.missing:  # not the columnar layout: decode message by message
        states = bag.decoded(STATE_TOPIC)
        return {f: np.array([float(getattr(s, f)) for s in states]) for f in fields}
    return cols.numbers


def _last_step(events: list, steps: np.ndarray, flags: np.ndarray) -> int:
    """The step of the maneuver's last state, from its closing event (END, ABORT, LIMIT):
    the event's step, or one more when a limit ended the run (the core holds the time and
    the next state, flagged FLAG_ENDED, is the last); -1 if the maneuver has none."""
    ends = [int(e.step) for e in events if is_closing(e)]
    if not ends:
        return -1
    end = ends[0]
    nxt = np.flatnonzero(steps == end + 1)
    if nxt.size and int(flags[nxt[0]]) & FLAG_ENDED:
        return end + 1
    return end


def read_run(bag: Bag) -> list[ManeuverRecord]:
    """The maneuvers of a run: state history (cut at the maneuver's last state), events,
    metrics. A maneuver the bag ends in (cut) has end_step -1 and the states recorded.
    BagError if the bag reuses the graph's topic names with other types (not a run)."""
    foreign = topics.foreign_types(bag.topics)
    if foreign:
        raise BagError(bag.path, f"not a run of this project: {'; '.join(foreign)}")
    cols = _state_columns(bag)
    index = cols["maneuver_index"].astype(np.int64)
    steps = cols["step"].astype(np.int64)
    flags = cols["flags"].astype(np.uint32)
    events: dict[int, list] = {}
    for e in bag.decoded(EVENT_TOPIC):
        events.setdefault(int(e.maneuver_index), []).append(e)
    arrays: dict[int, dict[str, list]] = {}
    for a in bag.decoded(METRICS_TOPIC):
        arrays.setdefault(int(a.maneuver_index), {})[a.node] = list(a.metrics)
    records = []
    for i in sorted(set(index.tolist()) | set(events)):
        mine = np.flatnonzero(index == i)
        mine = mine[np.argsort(steps[mine], kind="stable")]
        ev = events.get(i, [])
        end = _last_step(ev, steps[mine], flags[mine])
        if end >= 0:
            mine = mine[steps[mine] <= end]
            # a last state held twice (a limit ended the run): keep only the flagged one
            t = cols["time_s"][mine]
            if mine.size >= 2 and t[-1] == t[-2]:
                mine = np.delete(mine, -2)
        history = {f: (cols[f][mine].astype(np.uint32) if f == "flags" else cols[f][mine])
                   for f in _channels()}
        name = str(ev[0].maneuver) if ev else ""
        records.append(ManeuverRecord(i, name, history, ev, arrays.get(i, {}), end))
    return records


def read_history(path: str | Path) -> dict[str, np.ndarray]:
    """The state history (SI Outputs channels) of the bag's first maneuver."""
    runs = read_run(open_bag(path))
    if not runs:
        raise ValueError(f"{path}: no maneuver in the bag")
    return runs[0].history


def read_events(path: str | Path) -> list[dict]:
    """The events of the bag's first maneuver, as the headless run's event dicts."""
    runs = read_run(open_bag(path))
    return event_dicts(runs[0].events if runs else [])


def _stamp(store, t_ns: int):
    Time = store.types["builtin_interfaces/msg/Time"]
    sec, nsec = divmod(int(t_ns), 1_000_000_000)
    return Time(sec=sec, nanosec=nsec)


def write_run(path: str | Path, history: dict, events: list[dict], maneuver: str,
              info: dict, dt_s: float, custom: dict[str, str] | None = None) -> Path:
    """Write one headless maneuver (``history``: Outputs channels; ``events``: the headless
    event dicts) as a new bag in the recorded format; ``info`` is the run description.
    Log times are sim times, as the recorder writes them."""
    store = typestore()
    State = store.types[STATE_TYPE]
    Event = store.types[EVENT_TYPE]
    Header = store.types["std_msgs/msg/Header"]
    String = store.types["std_msgs/msg/String"]
    path = Path(path)
    w = BagWriter(path)
    try:
        text = json.dumps(info, sort_keys=True)
        w.set_custom_data(RUN_INFO_KEY, text)
        for k, v in (custom or {}).items():
            w.set_custom_data(k, v)
        for topic, typ in ((STATE_TOPIC, STATE_TYPE), (EVENT_TOPIC, EVENT_TYPE),
                           (RUN_INFO_TOPIC, topics.RUN_INFO.type)):
            w.add_topic(topic, typ)
        w.write(RUN_INFO_TOPIC, 0, store.serialize_cdr(String(data=text),
                                                       "std_msgs/msg/String"))
        names = _channels()
        cols = {f: np.asarray(history[f]).tolist() for f in names}
        for k in range(len(cols["time_s"])):
            t = float(cols["time_s"][k])
            ns = int(round(t * 1e9))
            fields = {f: (int(cols[f][k]) if f == "flags" else float(cols[f][k]))
                      for f in names}
            msg = State(header=Header(stamp=_stamp(store, ns), frame_id="ned"),
                        maneuver_index=0, step=int(round(t / dt_s)), **fields)
            w.write(STATE_TOPIC, ns, store.serialize_cdr(msg, STATE_TYPE))
        for e in events:
            t = float(e["time_s"])
            ns = int(round(t * 1e9))
            msg = Event(header=Header(stamp=_stamp(store, ns), frame_id="ned"),
                        maneuver_index=0, step=int(e["step"]), time_s=t, maneuver=maneuver,
                        phase=e["phase"], event=int(EventKind[e["event"]]),
                        reason=e["reason"])
            w.write(EVENT_TOPIC, ns, store.serialize_cdr(msg, EVENT_TYPE))
    except BaseException:
        w.abort()
        raise
    w.close()
    return path
