"""From one input file (bag or CSV) and a channel map to SI channel samples.

Without a channel map, this project's own formats are recognised: a bag with a topic of
type ``agility_msgs/msg/AircraftState`` (its ManeuverEvent and AgilityMetric topics become
the cross-check and the live metrics), or a CSV with a ``time_s`` column and SI columns
named like the AircraftState fields (``./agility fly --csv``). Anything else needs a map.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from agility_sim.channels import TIME
from agility_sim.events import event_name
from agility_sim.input_files import InputFileError, check_regular_file

from agility_metrics.bag import storage, topics
from agility_metrics.reduction.channel_map import (
    EVENT_TYPE,
    METRIC_ARRAY_TYPE,
    METRIC_TYPE,
    STATE_TYPE,
    ChannelMap,
    project_bag_map,
    project_csv_map,
)
from agility_metrics.reduction.csv_reader import read_csv
from agility_metrics.reduction.errors import ChannelMapError, UnreadableError
from agility_metrics.reduction.timeseries import Series
from agility_metrics.reduction.units import unit


@dataclass
class Extracted:
    """SI samples of one input, plus what came with them."""

    path: str
    kind: str  #: "bag" or "csv"
    cmap: ChannelMap
    series: dict[str, Series] = field(default_factory=dict)
    record_time: Series | None = None  #: the AircraftState time_s field (project bags)
    events: list[dict] = field(default_factory=list)
    live_metrics: list[dict] = field(default_factory=list)
    metadata: dict = field(default_factory=dict)
    issues: list[str] = field(default_factory=list)
    topics: dict[str, tuple[str, int]] = field(default_factory=dict)  #: topic -> (type, count)
    run_info: dict = field(default_factory=dict)  #: this project's run description, if any


def extract(path: str | Path, cmap: ChannelMap | None = None) -> Extracted:
    """Read ``path`` through ``cmap`` (or the project's own map). UnreadableError if nothing."""
    p = Path(path)
    if not p.exists():
        raise UnreadableError(f"{p}: no such file or directory")
    if not p.is_dir():  # a FIFO or device would block or stream forever: refused unopened
        try:
            check_regular_file(p, "input")
        except InputFileError as exc:
            raise UnreadableError(str(exc)) from None
    if storage.is_bag_path(p):
        return _from_bag(p, cmap)
    table = read_csv(p)
    if cmap is None:
        if TIME not in table.columns:
            raise UnreadableError(
                f"{p}: CSV has no '{TIME}' column and no channel map was given "
                f"(columns: {', '.join(list(table.columns)[:8])}...); pass --channels MAP.yaml")
        cmap = project_csv_map(list(table.columns))
    if any(s.topic for s in cmap.channels.values()):
        raise UnreadableError(f"{p}: the channel map {cmap.origin} names bag topics, "
                              "but this is a CSV")
    ex = Extracted(str(p), "csv", cmap, issues=list(table.issues))
    tcol = cmap.time.field if cmap.time.mode == "column" else TIME
    if tcol not in table.columns:
        raise UnreadableError(f"{p}: time column {tcol!r} not found (columns: "
                              f"{', '.join(list(table.columns)[:12])})")
    t = table.columns[tcol] * cmap.time.unit.scale + cmap.time.unit.offset
    for name, src in cmap.channels.items():
        col = table.columns.get(src.field)
        if col is None:
            ex.issues.append(f"channel {name}: column {src.field!r} not in the file")
            continue
        unit_src = src
        if not src.units_given and src.range is None and src.field in table.units \
                and not cmap.origin.startswith("builtin"):
            try:
                unit_src = _with_unit(src, unit(table.units[src.field], "units row"))
            except ChannelMapError:
                ex.issues.append(f"channel {name}: units row says {table.units[src.field]!r}, "
                                 "not a known unit; SI assumed")
        ex.series[name] = Series(t, unit_src.convert(col), src.label, src.unwrap)
    return ex


def _with_unit(src, u):
    from dataclasses import replace

    return replace(src, unit=u)


def _auto_map(bag: storage.BagContent) -> ChannelMap:
    types = {name: t.msgtype for name, t in bag.topics.items()}
    state = [n for n, ty in types.items() if ty == STATE_TYPE]
    if not state:
        listing = ", ".join(f"{n} [{ty}]" for n, ty in sorted(types.items())[:10]) or "none"
        raise UnreadableError(f"{bag.path}: no {STATE_TYPE} topic and no channel map given "
                              f"(topics: {listing}); pass --channels MAP.yaml")
    state.sort(key=lambda n: (n != topics.STATE.name, n))
    ev = sorted(n for n, ty in types.items() if ty == EVENT_TYPE)
    met = sorted((n for n, ty in types.items() if ty in (METRIC_TYPE, METRIC_ARRAY_TYPE)),
                 key=lambda n: (types[n] != METRIC_TYPE, n != topics.METRIC.name, n))
    return project_bag_map(state[0], ev[0] if ev else None, met[0] if met else None)


def _from_bag(p: Path, cmap: ChannelMap | None) -> Extracted:
    wanted = None if cmap is None else cmap.topics
    bag = storage.read_bag(p, wanted)
    if not bag.topics:
        why = "; ".join(bag.issues[:3]) or "no messages"
        raise UnreadableError(f"{p}: nothing readable in the bag ({why})")
    if cmap is None:
        cmap = _auto_map(bag)
    ex = Extracted(str(p), "bag", cmap, issues=list(bag.issues), metadata=dict(bag.metadata))
    ex.topics = {n: (t.msgtype, t.count) for n, t in bag.topics.items()}
    for topic, why in bag.unknown.items():
        ex.issues.append(f"topic {topic} [{bag.topics[topic].msgtype or '?'}]: {why}; skipped")
    by_topic: dict[str, list] = {}
    for name, src in cmap.channels.items():
        by_topic.setdefault(src.topic, []).append((name, src))
    state_topic = next(iter(by_topic)) if cmap.origin.startswith("builtin") else None
    for topic, items in by_topic.items():
        if topic not in bag.topics:
            ex.issues.append(f"topic {topic} not in the bag; channels "
                             f"{', '.join(n for n, _ in items)} unavailable")
            continue
        if not bag.decodable(topic):
            if bag.topics[topic].count == 0 and topic not in bag.unknown:
                ex.issues.append(f"topic {topic} has no messages")
            continue
        fields = []
        for name, src in items:
            kind = bag.kind(topic, src.field)
            if kind in ("number", "time"):
                fields.append((name, src))
            elif not cmap.origin.startswith("builtin"):
                ex.issues.append(f"channel {name}: field {src.field!r} not in {topic} "
                                 f"[{bag.topics[topic].msgtype}] (or not a number)")
        tpaths = _time_paths(bag, topic, cmap)
        extra = ["time_s"] if topic == state_topic and bag.kind(topic, "time_s") else []
        cols = bag.columns(topic, [s.field for _, s in fields] + tpaths + extra)
        if cols.failed:
            ex.issues.append(f"topic {topic}: {cols.failed} of {bag.topics[topic].count} "
                             "messages could not be decoded")
        t = _times(bag, topic, cmap, cols)
        for name, src in fields:
            ex.series[name] = Series(t, src.convert(cols.numbers[src.field]), src.label,
                                     src.unwrap)
        if extra:
            ex.record_time = Series(t, cols.numbers["time_s"], f"{topic}:time_s")
    ex.run_info = _run_info(bag, ex.issues)
    if cmap.events_topic:
        ex.events = _events(bag, cmap.events_topic, ex.issues)
    if cmap.metrics_topic:
        ex.live_metrics = _metrics(bag, cmap.metrics_topic, ex.issues)
    if not ex.series:
        raise UnreadableError(f"{p}: no mapped channel could be read "
                              f"({'; '.join(ex.issues[:3]) or 'no data'})")
    return ex


def _time_paths(bag, topic: str, cmap: ChannelMap) -> list[str]:
    mode = cmap.time.mode
    if mode == "field":
        return [cmap.time.field]
    if mode == "header" and bag.kind(topic, "header.stamp") == "time":
        return ["header.stamp"]
    return []


def _times(bag, topic: str, cmap: ChannelMap, cols) -> np.ndarray:
    mode = cmap.time.mode
    log = np.asarray(bag.topics[topic].log_time_ns, dtype=np.int64) * 1e-9
    if mode == "field" and cmap.time.field in cols.numbers:
        return cols.numbers[cmap.time.field] * cmap.time.unit.scale + cmap.time.unit.offset
    if mode == "header" and "header.stamp" in cols.numbers:
        return cols.numbers["header.stamp"]
    return log


def _deserialize(bag, topic: str, issues: list[str]) -> list[tuple[int, object]]:
    from rosbags.typesys import Stores, get_typestore

    t = bag.topics.get(topic)
    if t is None or not bag.decodable(topic):
        if t is None:
            issues.append(f"topic {topic} not in the bag")
        return []
    store = get_typestore(Stores.EMPTY)
    try:
        store.register(_closure(bag.fielddefs, t.msgtype))
    except Exception as exc:  # noqa: BLE001 - a bad type registry only loses this topic
        issues.append(f"topic {topic}: types cannot be registered ({type(exc).__name__})")
        return []
    out = []
    bad = 0
    for stamp, raw in zip(t.log_time_ns, t.raws, strict=True):
        try:
            out.append((stamp, store.deserialize_cdr(raw, t.msgtype)))
        except Exception:  # noqa: BLE001 - a damaged message is counted, not fatal
            bad += 1
    if bad:
        issues.append(f"topic {topic}: {bad} messages could not be decoded")
    return out


def _closure(defs: dict, typename: str) -> dict:
    """``typename`` and every type it uses, from ``defs``."""
    from rosbags.interfaces import Nodetype

    out: dict = {}
    todo = [typename]
    while todo:
        name = todo.pop()
        if name in out or name not in defs:
            continue
        out[name] = defs[name]
        for _, desc in defs[name][1]:
            while desc[0] in (Nodetype.ARRAY, Nodetype.SEQUENCE):
                desc = desc[1][0]
            if desc[0] == Nodetype.NAME:
                todo.append(desc[1])
    return out


RUN_INFO_TOPIC = topics.RUN_INFO.name


def _run_info(bag, issues: list[str]) -> dict:
    """The run description a graph run records (metadata custom_data, else its topic)."""
    import json

    custom = (bag.metadata.get("rosbag2") or {}).get("custom_data") or {}
    text = custom.get("agility.run_info") if isinstance(custom, dict) else None
    if not text and RUN_INFO_TOPIC in bag.topics:
        msgs = _deserialize(bag, RUN_INFO_TOPIC, issues)
        text = getattr(msgs[-1][1], "data", "") if msgs else ""
    if not text:
        return {}
    try:
        doc = json.loads(text)
    except (TypeError, ValueError):
        issues.append("run description is not valid JSON; ignored")
        return {}
    return doc if isinstance(doc, dict) else {}


def _stamp(msg, log_ns: int) -> float:
    h = getattr(msg, "header", None)
    if h is not None and hasattr(h, "stamp"):
        return float(h.stamp.sec) + float(h.stamp.nanosec) * 1e-9
    return log_ns * 1e-9


def _events(bag, topic: str, issues: list[str]) -> list[dict]:
    out = []
    for log_ns, m in _deserialize(bag, topic, issues):
        kind = int(getattr(m, "event", -1))
        out.append({"time_s": _stamp(m, log_ns),
                    "maneuver_time_s": float(getattr(m, "time_s", math.nan)),
                    "maneuver": str(getattr(m, "maneuver", "")),
                    "maneuver_index": int(getattr(m, "maneuver_index", 0)),
                    "phase": str(getattr(m, "phase", "")),
                    "event": event_name(kind),
                    "reason": str(getattr(m, "reason", ""))})
    out.sort(key=lambda e: e["time_s"])
    return out


def _metric_dict(m, stamp: float, node: str = "") -> dict:
    def f(name):
        v = getattr(m, name, math.nan)
        if hasattr(v, "sec"):
            return float(v.sec) + float(v.nanosec) * 1e-9
        return float(v)

    return {"name": str(m.name), "value": float(m.value), "units": str(m.units),
            "valid": bool(m.valid), "reason": str(m.reason), "maneuver": str(m.maneuver),
            "maneuver_index": int(getattr(m, "maneuver_index", 0)),
            "mach": f("mach"), "altitude_m": f("altitude_m"), "load_factor": f("load_factor"),
            "window_start_s": f("window_start_s") if hasattr(m, "window_start_s")
            else f("window_start"),
            "window_end_s": f("window_end_s") if hasattr(m, "window_end_s") else f("window_end"),
            "stamp_s": stamp, "node": node}


def _metrics(bag, topic: str, issues: list[str]) -> list[dict]:
    out = []
    bad = 0
    for log_ns, m in _deserialize(bag, topic, issues):
        try:  # a damaged or foreign definition may lack fields: that message is unusable
            stamp = _stamp(m, log_ns)
            if hasattr(m, "metrics"):
                out += [_metric_dict(x, stamp, str(getattr(m, "node", ""))) for x in m.metrics]
            elif hasattr(m, "name") and hasattr(m, "value"):
                out.append(_metric_dict(m, stamp))
        except (AttributeError, TypeError, ValueError):
            bad += 1
    if bad:
        issues.append(f"{topic}: {bad} live-metric messages lack the AgilityMetric fields; "
                      "ignored")
    return out
