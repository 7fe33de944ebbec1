"""Synthetic inputs for the reduction's tests, the reduce examples and benchmark (ROS-free;
a test fixture, not part of the product). Bags are written with the product's own writer
(:class:`agility_metrics.bag.BagWriter`).

- :func:`flight`: a headless run of a library maneuver (cached per process);
- :func:`write_project_bag`: a bag as this project records it (AircraftState,
  ManeuverEvent, live AgilityMetric computed as the metric nodes do, run info);
- :func:`write_foreign_bag`: the same flight as a *foreign* flight-test bag: its own message
  types (``fti_msgs/...``, defined here as .msg text and embedded), its own topic and field
  names, English units, wrapped heading, different rates per topic, plus a topic of an
  unknown type; reduce it with ``examples/foreign_bag_map.yaml``;
- :func:`write_foreign_csv`: a legacy-simulator CSV export (``;``-separated, a units row,
  ft/kt/deg/%/lbf); reduce it with ``examples/foreign_csv_map.yaml``;
- :func:`add_noise`, :func:`resample`: measurement noise and a lower sample rate.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from pathlib import Path

import numpy as np
from agility_metrics.bag import topics
from agility_sim.events import EventKind, event_dicts
from agility_sim.units import FT_M as FT
from agility_sim.units import KT_MPS as KT
from agility_sim.units import LBF_N as LBF

#: measurement noise (1 sigma, SI) of a typical flight-test instrumentation fit
NOISE_SIGMA = {
    "north_m": 1.0, "east_m": 1.0, "altitude_m": 1.0, "true_airspeed_mps": 0.3,
    "calibrated_airspeed_mps": 0.3, "mach": 0.001, "flight_path_angle_rad": math.radians(0.1),
    "heading_rad": math.radians(0.1), "bank_angle_rad": math.radians(0.2),
    "roll_rate_rad_s": math.radians(0.5), "angle_of_attack_rad": math.radians(0.1),
    "pitch_angle_rad": math.radians(0.1), "load_factor": 0.01, "thrust_n": 500.0,
}
#: what a flight-test system measures (the rest is derived by the reduction)
MEASURED = ("time_s", "north_m", "east_m", "altitude_m", "true_airspeed_mps",
            "calibrated_airspeed_mps", "mach", "flight_path_angle_rad", "heading_rad",
            "bank_angle_rad", "roll_rate_rad_s", "angle_of_attack_rad", "pitch_angle_rad",
            "load_factor", "thrust_n", "throttle", "speedbrake", "weight_n")


@functools.lru_cache(maxsize=32)
def _flight(name: str, items: tuple, mach: float | None) -> tuple[dict, tuple, dict]:
    from agility_sim.aircraft import load_aircraft
    from agility_sim.maneuvers import build_maneuver, fly

    man = build_maneuver(name, dict(items), mach=mach)
    run = fly(man, load_aircraft("f99a"))
    h = {k: np.asarray(v, dtype=float) for k, v in run.single().items()}
    ev = tuple(event_dicts(run.events_of(0)))
    return h, ev, dict(man.params)


def flight(name: str, mach: float | None = None, **overrides: float
           ) -> tuple[dict[str, np.ndarray], list[dict], dict]:
    """(history, events, params) of a headless F-99A run (copies; cached)."""
    h, ev, params = _flight(name, tuple(sorted(overrides.items())), mach)
    return {k: v.copy() for k, v in h.items()}, [dict(e) for e in ev], dict(params)


def live_metrics(name: str, history, events, params=None) -> dict:
    """The metrics a live metric node computes for this run (script events, card params)."""
    from agility_metrics.maneuver_metrics import compute_maneuver_metrics, metric_context
    from agility_sim.aircraft import load_aircraft

    ctx = metric_context(load_aircraft("f99a"), name, history, params)
    return compute_maneuver_metrics(name, history, events, ctx)


# ---- messages ---------------------------------------------------------------------------
def _default(store, desc):
    from rosbags.interfaces import Nodetype

    kind, spec = desc
    if kind == Nodetype.BASE:
        return "" if spec[0] == "string" else (False if spec[0] == "bool" else 0)
    if kind == Nodetype.NAME:
        return make_msg(store, spec, {})
    if kind == Nodetype.ARRAY:
        sub, n = spec
        if sub[0] == Nodetype.BASE and sub[1][0] != "string":
            return np.zeros(n, dtype=_np_type(sub[1][0]))
        return [_default(store, sub) for _ in range(n)]
    sub = spec[0]
    if sub[0] == Nodetype.BASE and sub[1][0] != "string":
        return np.zeros(0, dtype=_np_type(sub[1][0]))
    return []


def _np_type(name: str):
    return {"float64": np.float64, "float32": np.float32, "uint8": np.uint8, "int8": np.int8,
            "uint16": np.uint16, "int16": np.int16, "uint32": np.uint32, "int32": np.int32,
            "uint64": np.uint64, "int64": np.int64, "bool": np.bool_, "byte": np.uint8,
            "char": np.uint8}[name]


def make_msg(store, typename: str, values: dict):
    """A message of ``typename`` with ``values`` (by field name) and defaults elsewhere."""
    cls = store.types[typename]
    _, fields = store.fielddefs[typename]
    kw = {}
    for fname, desc in fields:
        if fname in values:
            v = values[fname]
            if desc[1][0] in ("float64", "float32") and desc[0] == 1:
                v = float(v)
            elif desc[0] == 1 and desc[1][0] not in ("string", "bool"):
                v = int(v)
            kw[fname] = v
        else:
            kw[fname] = _default(store, desc)
    return cls(**kw)


def _stamp(store, t_s: float):
    ns = int(round(t_s * 1e9))
    return make_msg(store, "builtin_interfaces/msg/Time", {"sec": ns // 10**9,
                                                           "nanosec": ns % 10**9})


def _header(store, t_s: float, frame: str = "ned"):
    return make_msg(store, "std_msgs/msg/Header", {"stamp": _stamp(store, t_s), "frame_id": frame})


def project_typestore():
    """The project's typestore (Jazzy standard types plus agility_msgs)."""
    from agility_metrics.bag.typestore import typestore

    return typestore()


def project_messages(runs: list[tuple[str, dict, list[dict], dict]], metrics: bool = True,
                     info: bool = True, gap_s: float = 0.01) -> list[tuple[str, int, bytes]]:
    """(topic, log time [ns], CDR) of a card [(maneuver, history, events, params)], in order.

    Run time runs on across the card (``gap_s`` between maneuvers); ``time_s`` restarts at
    each maneuver; live metrics are those of :func:`live_metrics`.
    """
    import json

    store = project_typestore()
    out: list[tuple[str, int, bytes]] = []
    if info:
        from agility_sim.aircraft import load_aircraft

        ac = load_aircraft("f99a")
        doc = {"aircraft": {"name": ac.name, "source": ac.source, "text": ac.text},
               "maneuvers": [{"name": r[0]} for r in runs]}
        msg = make_msg(store, "std_msgs/msg/String", {"data": json.dumps(doc)})
        out.append((topics.RUN_INFO.name, 0, store.serialize_cdr(msg, "std_msgs/msg/String")))
    names = [f for f, _ in store.fielddefs["agility_msgs/msg/AircraftState"][1]]
    t_run = 0.0
    for index, (name, h, events, params) in enumerate(runs):
        start = t_run
        for i in range(len(h["time_s"])):
            tr = start + float(h["time_s"][i])
            vals = {f: h[f][i] for f in names if f in h}
            vals.update(header=_header(store, tr), maneuver_index=index, step=i)
            out.append((topics.STATE.name, int(round(tr * 1e9)), store.serialize_cdr(
                make_msg(store, "agility_msgs/msg/AircraftState", vals),
                "agility_msgs/msg/AircraftState")))
        for e in events:
            tr = start + e["time_s"]
            m = make_msg(store, "agility_msgs/msg/ManeuverEvent", {
                "header": _header(store, tr, ""), "maneuver_index": index,
                "step": e.get("step", 0), "time_s": e["time_s"], "maneuver": name,
                "phase": e["phase"], "event": int(EventKind[e["event"]]),
                "reason": e["reason"]})
            out.append((topics.EVENT.name, int(round(tr * 1e9)) + 1,
                        store.serialize_cdr(m, "agility_msgs/msg/ManeuverEvent")))
        end = start + float(h["time_s"][-1])
        if metrics:
            for r in live_metrics(name, h, events, params).values():
                m = make_msg(store, "agility_msgs/msg/AgilityMetric", {
                    "header": _header(store, end, ""), "name": r.name, "value": r.value,
                    "units": r.units, "valid": bool(r.valid), "reason": r.reason,
                    "maneuver": name, "maneuver_index": index, "mach": r.mach,
                    "altitude_m": r.altitude_m, "load_factor": r.load_factor,
                    "window_start_s": r.window_start_s, "window_end_s": r.window_end_s})
                out.append((topics.METRIC.name, int(round(end * 1e9)) + 2,
                            store.serialize_cdr(m, "agility_msgs/msg/AgilityMetric")))
        t_run = end + gap_s
    out.sort(key=lambda m: m[1])
    return out


PROJECT_TOPICS = {t.name: t.type for t in (topics.RUN_INFO, topics.STATE, topics.EVENT,
                                            topics.METRIC)}


def write_messages(path: str | Path, messages: list[tuple[str, int, bytes]],
                   types: dict[str, str] | None = None, store=None,
                   chunk_bytes: int | None = None, kill_after: int | None = None) -> Path:
    """Write (topic, ns, CDR) messages in list order to a rosbag2/MCAP bag.

    ``chunk_bytes`` closes chunks early (a recorder that flushes often); ``kill_after``
    SIGKILLs this process after that many messages (a recorder killed mid-run).
    """
    import os
    import signal

    from agility_metrics.bag import BagWriter

    store = store or project_typestore()
    types = types or PROJECT_TOPICS
    p = Path(path)
    used = {m[0] for m in messages}
    w = BagWriter(p, chunk_size=chunk_bytes or 2**20, chunk_period_s=math.inf)
    for t, ty in types.items():
        if t in used:
            w.add_topic(t, ty, store=store)
    for k, (topic, ns, raw) in enumerate(messages):
        w.write(topic, ns, raw)
        if kill_after is not None and k + 1 >= kill_after:
            os.kill(os.getpid(), signal.SIGKILL)
    w.close()
    return p


def write_project_bag(path: str | Path, runs: list[tuple[str, dict, list[dict], dict]],
                      metrics: bool = True, info: bool = True, gap_s: float = 0.01,
                      mutate=None, chunk_bytes: int | None = None,
                      kill_after: int | None = None) -> Path:
    """A card [(maneuver, history, events, params)] as the graph records it.

    ``mutate`` maps the message list to another (drop, duplicate, reorder messages).
    """
    msgs = project_messages(runs, metrics, info, gap_s)
    if mutate is not None:
        msgs = mutate(msgs)
    return write_messages(path, msgs, chunk_bytes=chunk_bytes, kill_after=kill_after)


# ---- a foreign flight-test bag ------------------------------------------------------------
FOREIGN_MSGS = {
    "fti_msgs/msg/AirData": """# air data computer, English units
std_msgs/Header header
float32 pressure_altitude_ft
float32 kcas
float32 ktas
float32 mach_number
string adc_id
""",
    "fti_msgs/msg/Vector3ft": "float64 x\nfloat64 y\nfloat64 z\n",
    "fti_msgs/msg/Inertial": """# INS solution: attitude [deg], heading 0..360, position [ft] (NED)
std_msgs/Header header
float64 roll_deg
float64 pitch_deg
float64 true_heading_deg
float64 flight_path_deg
float64 roll_rate_dps
fti_msgs/Vector3ft position_ned_ft
uint8[] status_words
""",
    "fti_msgs/msg/Loads": """std_msgs/Header header
float32 nz_g
float32 alpha_deg
float64[4] spare
""",
    "fti_msgs/msg/Engine": """std_msgs/Header header
string engine_id
float32 pla_deg
float32 thrust_lbf
float32 speedbrake_pct
float32 gross_weight_lb
""",
}
#: topic -> (type, rate in Hz)
FOREIGN_TOPICS = {
    "/fti/air_data": ("fti_msgs/msg/AirData", 20.0),
    "/fti/ins": ("fti_msgs/msg/Inertial", 50.0),
    "/fti/loads": ("fti_msgs/msg/Loads", 50.0),
    "/fti/engine": ("fti_msgs/msg/Engine", 25.0),
}
PLA_IDLE_DEG, PLA_MAX_DEG = 18.0, 130.0


@functools.lru_cache(maxsize=1)
def foreign_typestore():
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    for name, text in FOREIGN_MSGS.items():
        types.update(get_types_from_msg(text, name))
    store.register(types)
    return store


def _at(h: dict, t: np.ndarray, key: str) -> np.ndarray:
    return np.interp(t, h["time_s"], h[key])


def foreign_samples(h: dict, t0_epoch_s: float = 1.7e9) -> dict[str, list[tuple[float, dict]]]:
    """Per topic: (epoch time, field values) at the topic's own rate."""
    out: dict[str, list[tuple[float, dict]]] = {}
    t_end = float(h["time_s"][-1])
    for topic, (_, rate) in FOREIGN_TOPICS.items():
        t = np.arange(0.0, t_end + 1e-9, 1.0 / rate)
        if topic == "/fti/air_data":
            cols = {"pressure_altitude_ft": _at(h, t, "altitude_m") / FT,
                    "kcas": _at(h, t, "calibrated_airspeed_mps") / KT,
                    "ktas": _at(h, t, "true_airspeed_mps") / KT, "mach_number": _at(h, t, "mach")}
        elif topic == "/fti/ins":
            cols = {"roll_deg": np.degrees(_at(h, t, "bank_angle_rad")),
                    "pitch_deg": np.degrees(_at(h, t, "pitch_angle_rad")),
                    "true_heading_deg": np.degrees(_at(h, t, "heading_rad")) % 360.0,
                    "flight_path_deg": np.degrees(_at(h, t, "flight_path_angle_rad")),
                    "roll_rate_dps": np.degrees(_at(h, t, "roll_rate_rad_s")),
                    "position_ned_ft.x": _at(h, t, "north_m") / FT,
                    "position_ned_ft.y": _at(h, t, "east_m") / FT,
                    "position_ned_ft.z": -_at(h, t, "altitude_m") / FT}
        elif topic == "/fti/loads":
            cols = {"nz_g": _at(h, t, "load_factor"),
                    "alpha_deg": np.degrees(_at(h, t, "angle_of_attack_rad"))}
        else:
            cols = {"pla_deg": PLA_IDLE_DEG + (PLA_MAX_DEG - PLA_IDLE_DEG) * _at(h, t, "throttle"),
                    "thrust_lbf": _at(h, t, "thrust_n") / LBF,
                    "speedbrake_pct": 100.0 * _at(h, t, "speedbrake"),
                    "gross_weight_lb": _at(h, t, "weight_n") / LBF}
        out[topic] = [(t0_epoch_s + float(t[i]), {k: float(v[i]) for k, v in cols.items()})
                      for i in range(t.size)]
    return out


def write_foreign_bag(path: str | Path, h: dict, unknown_topic: bool = True,
                      storage: str = "mcap") -> Path:
    """The flight ``h`` as a foreign flight-test rosbag2 bag (see the module docstring):
    MCAP through the project's writer, or SQLite 3 (``storage="sqlite3"``) through rosbags'
    (a bag as another tool writes it)."""
    from agility_metrics.bag import BagWriter
    from rosbags.rosbag2 import StoragePlugin, Writer

    store = foreign_typestore()
    p = Path(path)
    samples = foreign_samples(h)
    msgs = []
    video = ("/fti/video_meta", "vendor_msgs/msg/FrameMeta", "RIHS01_" + "0" * 64)
    if storage == "mcap":
        w = BagWriter(p, chunk_size=2**20, chunk_period_s=math.inf)
        for topic, (typ, _) in FOREIGN_TOPICS.items():
            w.add_topic(topic, typ, store=store)
        if unknown_topic:  # a topic whose type the bag does not define (schema without text)
            w.add_topic(video[0], video[1], definition=("", video[2]))
        write = w.write
    else:
        w = Writer(p, version=9, storage_plugin=StoragePlugin.SQLITE3)
        w.open()
        conns = {topic: w.add_connection(topic, typ, typestore=store)
                 for topic, (typ, _) in FOREIGN_TOPICS.items()}
        if unknown_topic:
            conns[video[0]] = w.add_connection(video[0], video[1], msgdef="", rihs01=video[2])

        def write(topic, ns, raw):
            w.write(conns[topic], ns, raw)
    try:
        for topic, rows in samples.items():
            typ = FOREIGN_TOPICS[topic][0]
            for i, (t, vals) in enumerate(rows):
                v = {k: x for k, x in vals.items() if "." not in k}
                v["header"] = _header(store, t, "fti")
                if topic == "/fti/ins":
                    v["position_ned_ft"] = make_msg(store, "fti_msgs/msg/Vector3ft", {
                        "x": vals["position_ned_ft.x"], "y": vals["position_ned_ft.y"],
                        "z": vals["position_ned_ft.z"]})
                    v["status_words"] = np.arange(i % 3, dtype=np.uint8)
                if topic == "/fti/air_data":
                    v["adc_id"] = "ADC-1"
                if topic == "/fti/engine":
                    v["engine_id"] = "F1xx-GE-1" if i % 2 else "F1xx-GE-1A"
                msgs.append((t, topic, store.serialize_cdr(make_msg(store, typ, v), typ)))
        if unknown_topic:
            msgs += [(samples["/fti/air_data"][0][0] + k, "/fti/video_meta", b"\x00\x01\x00\x00"
                      + bytes(8)) for k in range(3)]
        msgs.sort(key=lambda m: m[0])
        for t, topic, raw in msgs:
            write(topic, int(round(t * 1e9)), raw)
    finally:
        w.close()
    return p


# ---- a foreign CSV ----------------------------------------------------------------------
CSV_COLUMNS = [  # column, units, from history
    ("TIME", "s", lambda h: h["time_s"]),
    ("ALT", "ft", lambda h: h["altitude_m"] / FT),
    ("KCAS", "kt", lambda h: h["calibrated_airspeed_mps"] / KT),
    ("KTAS", "kt", lambda h: h["true_airspeed_mps"] / KT),
    ("MACH", "-", lambda h: h["mach"]),
    ("PHI", "deg", lambda h: np.degrees(h["bank_angle_rad"])),
    ("THETA", "deg", lambda h: np.degrees(h["pitch_angle_rad"])),
    ("PSI", "deg", lambda h: np.degrees(h["heading_rad"]) % 360.0),
    ("GAMMA", "deg", lambda h: np.degrees(h["flight_path_angle_rad"])),
    ("ALPHA", "deg", lambda h: np.degrees(h["angle_of_attack_rad"])),
    ("P", "deg/s", lambda h: np.degrees(h["roll_rate_rad_s"])),
    ("NZ", "g", lambda h: h["load_factor"]),
    ("XN", "ft", lambda h: h["north_m"] / FT),
    ("YE", "ft", lambda h: h["east_m"] / FT),
    ("PLA", "%", lambda h: 100.0 * h["throttle"]),
    ("THRUST", "lbf", lambda h: h["thrust_n"] / LBF),
    ("SPDBRK", "%", lambda h: 100.0 * h["speedbrake"]),
    ("GW", "lb", lambda h: h["weight_n"] / LBF),
]


def write_foreign_csv(path: str | Path, h: dict, delimiter: str = ";") -> Path:
    """The flight ``h`` as a legacy-simulator CSV export (header, units row, English units)."""
    p = Path(path)
    cols = [(name, unit, f(h)) for name, unit, f in CSV_COLUMNS]
    lines = ["# legacy 6-DOF simulator export (synthetic)",
             delimiter.join(c[0] for c in cols), delimiter.join(c[1] for c in cols)]
    data = np.column_stack([c[2] for c in cols])
    lines += [delimiter.join(f"{x:.9g}" for x in row) for row in data]
    p.write_text("\n".join(lines) + "\n")
    return p


def write_project_csv(path: str | Path, h: dict) -> Path:
    """The SI CSV that ``./agility fly --csv`` writes."""
    p = Path(path)
    cols = list(h)
    rows = [",".join(cols)] + [",".join(repr(float(x)) for x in r)
                               for r in zip(*(h[c] for c in cols), strict=True)]
    p.write_text("\n".join(rows) + "\n")
    return p


# ---- noise and resampling ---------------------------------------------------------------
def extend(h: dict, seconds: float = 1.0, slope_s: float = 0.1) -> dict[str, np.ndarray]:
    """The run followed by ``seconds`` of its last state, extrapolated at its final rates.

    Stands in for the steady flight after a test point (a simulated run ends exactly at
    its END trigger); commands and flags are held.
    """
    t = h["time_s"]
    dt = float(t[1] - t[0])
    k = max(1, int(round(slope_s / dt)))
    extra = t[-1] + dt * np.arange(1, int(round(seconds / dt)) + 1)
    out = {}
    for key, v in h.items():
        if key == "time_s":
            tail = extra
        elif key in ("throttle", "speedbrake", "flags", "weight_n"):
            tail = np.full(extra.size, v[-1])
        else:
            slope = (v[-1] - v[-1 - k]) / (t[-1] - t[-1 - k])
            tail = v[-1] + slope * (extra - t[-1])
        out[key] = np.concatenate([v, tail])
    return out


def concatenate(runs: list[dict], gap_s: float = 5.0) -> dict[str, np.ndarray]:
    """Several runs in one time history, ``gap_s`` of no data between them (a sortie)."""
    out: dict[str, list] = {k: [] for k in runs[0]}
    t0 = 0.0
    for h in runs:
        for k in out:
            out[k].append(h[k] + (t0 if k == "time_s" else 0.0))
        t0 = t0 + float(h["time_s"][-1]) + gap_s
    return {k: np.concatenate(v) for k, v in out.items()}


def resample(h: dict, rate_hz: float) -> dict[str, np.ndarray]:
    """Linear resampling of every channel onto a uniform grid at ``rate_hz``."""
    t = h["time_s"]
    grid = np.arange(t[0], t[-1] + 1e-9, 1.0 / rate_hz)
    return {k: (grid if k == "time_s" else np.interp(grid, t, v)) for k, v in h.items()}


def add_noise(h: dict, seed: int = 0, sigma: dict | None = None,
              keep: tuple[str, ...] = MEASURED) -> dict[str, np.ndarray]:
    """White measurement noise on the measured channels; the others are dropped."""
    rng = np.random.default_rng(seed)
    sig = NOISE_SIGMA if sigma is None else sigma
    out = {}
    for k in keep:
        if k in h:
            v = np.asarray(h[k], float)
            out[k] = v + rng.normal(0.0, sig[k], v.size) if k in sig else v.copy()
    return out


def fields_of(obj) -> list[str]:
    """Field names of a rosbags message (for tests)."""
    return [f.name for f in dataclasses.fields(obj)]
