"""One study run on disk: its specification, time history, events and outcome.

Each run is a directory ``<bags>/<run_id>/``. The run is a rosbag2 bag (``bag/``, written
and read by the bag stack, :mod:`agility_metrics.bag`, in the graph's recorded format)
whose metadata.yaml custom_data names the run and its variation (``agility.study``);
``study_run.json`` and ``history.npz`` hold the same content. ``study_run.json`` is written
last, so a directory without it is an unfinished run and a rerun flies it again. Graph runs
get the same ``agility.study`` entry once the recorder has closed their bag.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from agility_sim.aircraft import load_aircraft
from agility_sim.card import CardEntry, run_info
from agility_sim.input_files import MAX_JSON_BYTES, InputFileError, read_text

from agility_metrics.bag.metadata import update_custom_data
from agility_metrics.bag.reader import open_bag
from agility_metrics.bag.runs import read_history, write_run
from agility_metrics.jsonio import to_jsonable
from agility_metrics.study.matrix import RunSpec
from agility_metrics.study.measure import measure_run
from agility_metrics.trajectory import trajectory_outputs

RECORD_FILE = "study_run.json"
HISTORY_FILE = "history.npz"
FORMAT_VERSION = 1
BAG_SUBDIR = "bag"
STUDY_KEY = "agility.study"
#: What a failed run failed on: the machinery around it (in the node graph a node crashed,
#: stalled or would not stop, discovery timed out, metrics or the bag are missing, the run
#: was interrupted; or its worker process died), which the study tries once more in graph
#: mode, or the run itself (its flight, data or measurement), which it does not. Records
#: written before the class existed have none ('').
FAILURE_GRAPH, FAILURE_RUN = "graph", "run"
FAILURES = ("", FAILURE_GRAPH, FAILURE_RUN)


@dataclass
class RunRecord:
    """A run's content, as written and as read back."""

    spec: RunSpec
    status: str  #: "completed", "aborted" (maneuver ended early) or "failed" (no result)
    reason: str
    aircraft: str
    dt_s: float
    mode: str  #: "headless" or "graph"
    wall_s: float
    history: dict[str, np.ndarray] = field(default_factory=dict)
    events: list[dict] = field(default_factory=list)
    metrics: dict[str, dict] = field(default_factory=dict)  #: measured at run time (SI)
    outputs: dict[str, float] = field(default_factory=dict)  #: trajectory outputs (SI)
    bag: str = ""  #: the rosbag2 directory (relative to the run directory), if written
    history_source: str = ""  #: where a read record's history came from (bag / npz)
    failure: str = ""  #: a failed run's class (FAILURE_GRAPH / FAILURE_RUN), else ''

    def meta(self) -> dict:
        return {"format": FORMAT_VERSION, "spec": self.spec.to_json(), "status": self.status,
                "reason": self.reason, "failure": self.failure, "aircraft": self.aircraft,
                "dt_s": self.dt_s, "mode": self.mode, "wall_s": self.wall_s,
                "events": self.events, "metrics": self.metrics, "outputs": self.outputs,
                "bag": self.bag}


def failed(spec: RunSpec, reason: str, failure: str, aircraft: str, mode: str,
           dt_s: float = 0.0, wall_s: float = 0.0, bag: str = "") -> RunRecord:
    """The record of a run that produced no result, with its failure class."""
    return RunRecord(spec, "failed", reason, aircraft, dt_s, mode, wall_s, bag=bag,
                     failure=failure)


def run_dir(root: str | Path, run_id: str) -> Path:
    return Path(root) / run_id


def write_record(root: str | Path, rec: RunRecord) -> Path:
    """Write ``rec`` under ``root``; the JSON goes last (atomically) and marks it finished."""
    d = run_dir(root, rec.spec.run_id)
    d.mkdir(parents=True, exist_ok=True)
    if rec.history:
        tmp = d / (HISTORY_FILE + ".tmp.npz")
        np.savez_compressed(tmp, **{k: np.asarray(v) for k, v in rec.history.items()})
        os.replace(tmp, d / HISTORY_FILE)
    tmp = d / (RECORD_FILE + ".tmp")
    tmp.write_text(json.dumps(to_jsonable(rec.meta()), indent=1, allow_nan=False))
    os.replace(tmp, d / RECORD_FILE)
    return d


def read_record(d: str | Path, with_history: bool = True, prefer_bag: bool = True) -> RunRecord:
    """Read a run directory written by :func:`write_record`.

    The time history comes from the run's bag when it has one (and ``prefer_bag``); the
    ``history.npz`` copy is the fallback (no bag module, or an unreadable bag: then
    ``history_source`` in the record's reason says so).
    """
    d = Path(d)
    meta = _read_meta(d / RECORD_FILE)
    history: dict[str, np.ndarray] = {}
    source = ""
    if with_history:
        if prefer_bag and meta.get("bag"):
            try:
                history = _history_from_bag(d / meta["bag"])
                source = "bag"
            except Exception as exc:  # noqa: BLE001 - fall back to the npz copy, say why
                source = f"history.npz (bag unreadable: {exc})"
        if not history and (d / HISTORY_FILE).exists():
            with np.load(d / HISTORY_FILE) as z:
                history = {k: z[k] for k in z.files}
            source = source or "history.npz"
    try:
        rec = RunRecord(RunSpec.from_json(meta["spec"]), meta["status"], meta["reason"],
                        meta["aircraft"], float(meta["dt_s"]), meta["mode"],
                        float(meta["wall_s"]), history, meta.get("events", []),
                        meta.get("metrics", {}),
                        {k: (math.nan if v is None else float(v))
                         for k, v in meta.get("outputs", {}).items()}, meta.get("bag", ""),
                        failure=meta.get("failure", ""))
    except KeyError as exc:
        raise ValueError(f"{d / RECORD_FILE}: no {exc.args[0]!r} entry") from None
    except (TypeError, AttributeError, ValueError) as exc:
        raise ValueError(f"{d / RECORD_FILE}: malformed run record ({exc})") from None
    rec.history_source = source
    return rec


def _read_meta(f: Path) -> dict:
    """A run record's JSON object; ValueError (one line) if it is not one, OSError if the
    file cannot be read."""
    try:
        meta = json.loads(read_text(f, "run record", MAX_JSON_BYTES))
    except InputFileError as exc:
        raise ValueError(str(exc)) from None
    if not isinstance(meta, dict):
        raise ValueError(f"{f}: not a run record (a JSON {type(meta).__name__}, expected an "
                         "object)")
    if meta.get("bag") is not None and not isinstance(meta.get("bag"), str):
        raise ValueError(f"{f}: malformed run record ('bag' is not a path)")
    if meta.get("failure", "") not in FAILURES:
        raise ValueError(f"{f}: malformed run record ('failure' is {meta['failure']!r}; "
                         f"allowed: {', '.join(repr(x) for x in FAILURES)})")
    return meta


def _history_from_bag(path: Path) -> dict[str, np.ndarray]:
    """The AircraftState time history of a recorded bag (SI channel names)."""
    return read_history(path)


# ---- the run's bag -----------------------------------------------------------------------
def study_info(rec: RunRecord) -> dict:
    """The study description stored in the bag's custom_data: names the run and variation."""
    return {"run_id": rec.spec.run_id, "spec": rec.spec.to_json(),
            "variations": [{"mode": v.mode, "level_pct": v.level_pct}
                           for v in rec.spec.variations],
            "mode": rec.mode, "status": rec.status, "reason": rec.reason}


def graph_run_info(rec: RunRecord, aircraft) -> dict:
    """The run description in the graph's own format (agility_sim.card.run_info)."""
    entry = CardEntry(rec.spec.maneuver, rec.spec.mach, rec.spec.altitude_ft,
                      dict(rec.spec.params))
    return run_info(aircraft, [entry], rec.dt_s, rec.mode)


def annotate(bag: Path, rec: RunRecord) -> None:
    """Add the study description to a closed bag's metadata.yaml custom_data (atomic)."""
    update_custom_data(Path(bag), STUDY_KEY, json.dumps(study_info(rec), sort_keys=True))


def read_study_info(bag: Path) -> dict:
    text = open_bag(bag).custom_data.get(STUDY_KEY, "")
    return json.loads(text) if text else {}


def write_bag(root: str | Path, rec: RunRecord, aircraft=None) -> str:
    """Write the headless run's bag under ``root/<run_id>/bag``; its path relative to the
    run directory ('' if the record has no history)."""
    import shutil

    if not rec.history:
        return ""
    d = Path(root) / rec.spec.run_id / BAG_SUBDIR
    if d.exists():
        shutil.rmtree(d)  # an unfinished earlier attempt
    if aircraft is None:
        aircraft = load_aircraft(rec.aircraft)
    write_run(d, rec.history, rec.events, rec.spec.maneuver, graph_run_info(rec, aircraft),
              rec.dt_s, {STUDY_KEY: json.dumps(study_info(rec), sort_keys=True)})
    return BAG_SUBDIR


def is_finished(root: str | Path, spec: RunSpec) -> bool:
    """A finished run of the same content (a failed one is flown again)."""
    f = run_dir(root, spec.run_id) / RECORD_FILE
    if not f.exists():
        return False
    try:
        meta = _read_meta(f)
    except (OSError, ValueError):
        return False
    s = meta.get("spec")
    return (meta.get("status") in ("completed", "aborted") and isinstance(s, dict)
            and s.get("content_key") == spec.content_key())


def list_runs(root: str | Path) -> list[Path]:
    """Every run directory under ``root`` with a record, sorted by name."""
    root = Path(root)
    return sorted(p.parent for p in root.glob(f"*/{RECORD_FILE}"))


def record_of(flown, aircraft_name: str, mode: str, dt_s: float, measure: bool = True,
              aircraft=None, bag: str = "") -> RunRecord:
    """A run record from a flight: outputs and (optionally) its metrics, measured now."""
    status = "completed" if flown.completed else "aborted"
    rec = RunRecord(flown.spec, status, flown.reason, aircraft_name, dt_s, mode, flown.wall_s,
                    flown.history, flown.events, {}, trajectory_outputs(flown.history), bag)
    if measure:
        rec.metrics = measure_run(rec, aircraft)
    return rec
