"""Study runs as rosbag2 bags, through the project's bag module (``agility_metrics.bag``).

A headless run is written as the graph's recorder would write it: ``/agility/state``
(AircraftState, one per step), ``/agility/event`` (ManeuverEvent) and ``/agility/run_info``
(std_msgs/String, JSON: the graph's run description, agility_sim.card.run_info), with
that description also in metadata.yaml's custom_data (``agility.run_info``) and the study's
own (``agility.study``: the run id, its variation and spec). Graph runs get the same
``agility.study`` entry added to their metadata.yaml once the recorder has closed the bag.
Reading goes through :func:`agility_metrics.bag.open_bag` and ``read_run``.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from agility_sim.events import EventKind, event_dicts

from agility_metrics.bag import topics

BAG_SUBDIR = "bag"
STATE_TOPIC = topics.STATE.name
EVENT_TOPIC = topics.EVENT.name
INFO_TOPIC = topics.RUN_INFO.name


def available() -> bool:
    try:
        from agility_metrics.bag import BagWriter, open_bag, read_run  # noqa: F401
    except ImportError:
        return False
    return True


STUDY_KEY = "agility.study"


def study_info(rec) -> dict:
    """The study description stored in the bag's custom_data: names the run and variation."""
    return {"run_id": rec.spec.run_id, "spec": rec.spec.to_json(),
            "variations": [{"mode": v.mode, "level_pct": v.level_pct}
                           for v in rec.spec.variations],
            "mode": rec.mode, "status": rec.status, "reason": rec.reason}


def graph_run_info(rec, aircraft) -> dict:
    """The run description in the graph's own format (agility_sim.card.run_info)."""
    from agility_sim.card import CardEntry, run_info

    entry = CardEntry(rec.spec.maneuver, rec.spec.mach, rec.spec.altitude_ft,
                      dict(rec.spec.params))
    return run_info(aircraft, [entry], rec.dt_s, rec.mode)


def annotate(bag: Path, rec) -> None:
    """Add the study description to a closed bag's metadata.yaml custom_data (atomic)."""
    import os

    import yaml

    meta = Path(bag) / "metadata.yaml"
    doc = yaml.safe_load(meta.read_text())
    info = doc["rosbag2_bagfile_information"]
    info.setdefault("custom_data", {})
    info["custom_data"] = dict(info["custom_data"] or {})
    info["custom_data"][STUDY_KEY] = json.dumps(study_info(rec), sort_keys=True)
    tmp = meta.with_suffix(".yaml.tmp")
    tmp.write_text(yaml.safe_dump(doc, sort_keys=False))
    os.replace(tmp, meta)


def read_study_info(bag: Path) -> dict:
    from agility_metrics.bag import open_bag

    text = open_bag(bag).custom_data.get(STUDY_KEY, "")
    return json.loads(text) if text else {}


def _stamp(store, t_s: float):
    Time = store.types["builtin_interfaces/msg/Time"]
    sec = int(np.floor(t_s))
    return Time(sec=sec, nanosec=int(round((t_s - sec) * 1e9)) % 1_000_000_000)


def write_bag(path: str | Path, rec, aircraft=None) -> Path:
    """Write ``rec`` (history, events, descriptions) as a new rosbag2 directory."""
    from agility_sim.sim import Outputs

    from agility_metrics.bag import BagWriter
    from agility_metrics.bag.types import typestore

    store = typestore()
    State = store.types["agility_msgs/msg/AircraftState"]
    Event = store.types["agility_msgs/msg/ManeuverEvent"]
    Header = store.types["std_msgs/msg/Header"]
    String = store.types["std_msgs/msg/String"]
    path = Path(path)
    w = BagWriter(path)
    try:
        if aircraft is None:
            from agility_sim.aircraft import load_aircraft

            aircraft = load_aircraft(rec.aircraft)
        info = json.dumps(graph_run_info(rec, aircraft))
        w.set_custom_data("agility.run_info", info)
        w.set_custom_data(STUDY_KEY, json.dumps(study_info(rec), sort_keys=True))
        for topic, typ in ((STATE_TOPIC, "agility_msgs/msg/AircraftState"),
                           (EVENT_TOPIC, "agility_msgs/msg/ManeuverEvent"),
                           (INFO_TOPIC, "std_msgs/msg/String")):
            w.add_topic(topic, typ)
        w.write(INFO_TOPIC, 0, store.serialize_cdr(String(data=info), "std_msgs/msg/String"))
        h = rec.history
        n = len(h["time_s"])
        cols = {f: np.asarray(h[f]).tolist() for f in Outputs._fields}
        dt = rec.dt_s
        for k in range(n):
            t = float(cols["time_s"][k])
            fields = {f: (int(cols[f][k]) if f == "flags" else float(cols[f][k]))
                      for f in Outputs._fields}
            msg = State(header=Header(stamp=_stamp(store, t), frame_id="ned"), maneuver_index=0,
                        step=int(round(t / dt)), **fields)
            w.write(STATE_TOPIC, int(round(t * 1e9)),
                    store.serialize_cdr(msg, "agility_msgs/msg/AircraftState"))
        for e in rec.events:
            t = float(e["time_s"])
            msg = Event(header=Header(stamp=_stamp(store, t), frame_id="ned"), maneuver_index=0,
                        step=int(e["step"]), time_s=t, maneuver=rec.spec.maneuver,
                        phase=e["phase"], event=int(EventKind[e["event"]]), reason=e["reason"])
            w.write(EVENT_TOPIC, int(round(t * 1e9)),
                    store.serialize_cdr(msg, "agility_msgs/msg/ManeuverEvent"))
    except BaseException:
        w.abort()
        raise
    w.close()
    return path


def write_bag_if_available(root, rec, aircraft=None) -> str:
    """Write the run's bag under ``root/<run_id>/bag``; the relative path, or '' if no bag
    module exists (then the record's history.npz is the only copy)."""
    if not available() or not rec.history:
        return ""
    import shutil

    d = Path(root) / rec.spec.run_id / BAG_SUBDIR
    if d.exists():
        shutil.rmtree(d)  # an unfinished earlier attempt
    write_bag(d, rec, aircraft)
    return BAG_SUBDIR


def read_history(path: Path) -> dict[str, np.ndarray]:
    """The state history (SI Outputs channels) of the bag's first maneuver."""
    from agility_metrics.bag import open_bag, read_run

    runs = read_run(open_bag(path))
    if not runs:
        raise ValueError(f"{path}: no maneuver in the bag")
    return runs[0].history


def read_events(path: Path) -> list[dict]:
    from agility_metrics.bag import open_bag, read_run

    runs = read_run(open_bag(path))
    return event_dicts(runs[0].events if runs else [])
