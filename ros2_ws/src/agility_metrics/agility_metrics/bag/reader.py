"""Read bags of graph runs without ROS: raw messages, decoded messages and whole runs.

A complete bag (metadata.yaml plus an MCAP file with its summary) is read with rosbags. A
truncated one (the recorder was killed: no metadata.yaml, or an MCAP file without footer)
raises :class:`TruncatedBagError`, unless ``recover=True``: then every record up to the
last complete chunk is read with the mcap library's stream reader. Types are registered from
the definitions embedded in the bag.
"""

from __future__ import annotations

import json
import struct
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from agility_sim.events import as_flown, final_step, is_closing
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosbags.typesys.store import Typestore

from agility_metrics.bag import topics
from agility_metrics.bag.errors import BagError, NotABagError, TruncatedBagError, UnknownTypeError

MCAP_MAGIC = b"\x89MCAP0\r\n"


@dataclass(frozen=True)
class BagMessage:
    """One recorded message: topic, type, log (receive) time and CDR bytes."""

    topic: str
    msgtype: str
    log_time_ns: int
    raw: bytes


@dataclass
class Bag:
    """The content of a bag, in file order per topic (which is receive order)."""

    path: Path
    messages: list[BagMessage]
    typestore: Typestore
    custom_data: dict[str, str] = field(default_factory=dict)
    recovered: bool = False  #: read from a truncated file (up to its last complete chunk)
    topics: dict[str, str] = field(default_factory=dict)  #: topic -> type

    def decode(self, m: BagMessage):
        try:
            return self.typestore.deserialize_cdr(m.raw, m.msgtype)
        except Exception as exc:  # noqa: BLE001 - any decoding failure is a bad bag
            raise BagError(self.path, f"cannot decode a {m.msgtype} message on {m.topic}: "
                                      f"{exc}") from None

    def of(self, topic: str) -> list[BagMessage]:
        return [m for m in self.messages if m.topic == topic]

    def decoded(self, topic: str) -> list:
        return [self.decode(m) for m in self.of(topic)]

    def run_info(self) -> dict:
        """The run description (from /agility/run_info, else metadata custom_data)."""
        text = self.custom_data.get("agility.run_info")
        if not text:
            msgs = self.decoded(topics.RUN_INFO.name)
            text = msgs[-1].data if msgs else ""
        try:
            return json.loads(text) if text else {}
        except json.JSONDecodeError:
            raise BagError(self.path, "the run description is not valid JSON") from None


def _find_mcap(path: Path) -> Path:
    if not path.is_dir():
        return _regular(path)
    files = sorted(path.glob("*.mcap"))
    if not files:
        if (path / "metadata.yaml").exists():
            raise NotABagError(path, "not an MCAP bag (storage is not mcap, or its file is "
                                     "missing)")
        raise NotABagError(path, "not a rosbag2 directory (no metadata.yaml and no .mcap file)")
    return _regular(files[0])


def _regular(f: Path) -> Path:
    """``f`` if it is a regular file; a FIFO or device is refused before it is opened."""
    from agility_sim.input_files import InputFileError, check_regular_file

    try:
        check_regular_file(f, "bag file")
    except InputFileError as exc:
        raise NotABagError(f, exc.problem) from None
    return f


def _has_footer(mcap: Path) -> bool:
    with mcap.open("rb") as f:
        head = f.read(8)
        if head != MCAP_MAGIC:
            raise NotABagError(mcap, "not an MCAP file (bad magic)")
        f.seek(0, 2)
        if f.tell() < 8 + 37:
            return False
        f.seek(-8, 2)
        return f.read(8) == MCAP_MAGIC


def _register(store: Typestore, msgtype: str, encoding: str, text: str, path: Path) -> None:
    if not text.strip():
        if msgtype not in store.fielddefs:
            raise UnknownTypeError(path, f"unknown message type {msgtype!r} (no definition "
                                         f"embedded in the bag)")
        return
    if encoding != "ros2msg":
        raise UnknownTypeError(path, f"type {msgtype!r}: unsupported schema encoding "
                                     f"{encoding!r} (expected ros2msg)")
    try:
        store.register(get_types_from_msg(text, msgtype))
    except Exception as exc:  # noqa: BLE001 - malformed embedded definition
        raise UnknownTypeError(path, f"type {msgtype!r}: bad embedded definition: {exc}"
                               ) from None


def _validate(store: Typestore, msgtype: str, topic: str, path: Path) -> None:
    """Every type a topic needs (nested ones too) is defined."""
    try:
        store.generate_msgdef(msgtype, ros_version=2)
    except Exception as exc:  # noqa: BLE001 - rosbags raises several kinds here
        raise UnknownTypeError(path, f"topic {topic}: message type {msgtype!r} cannot be "
                                     f"decoded ({exc})") from None


def _read_complete(path: Path) -> Bag:
    from rosbags.highlevel import AnyReader

    try:
        with AnyReader([path]) as reader:
            topics = {}
            for c in reader.connections:
                if c.msgtype not in reader.typestore.fielddefs:
                    raise UnknownTypeError(path, f"unknown message type {c.msgtype!r} on "
                                                 f"{c.topic} (no definition embedded)")
                _validate(reader.typestore, c.msgtype, c.topic, path)
                topics[c.topic] = c.msgtype
            store = reader.typestore
            msgs = [BagMessage(c.topic, c.msgtype, int(t), bytes(raw))
                    for c, t, raw in reader.messages()]
            custom = {}
            for r in reader.readers:
                meta = getattr(getattr(r, "storage", None), "metadata", None)
                custom.update(getattr(meta, "custom", None) or {})
    except BagError:
        raise
    except Exception as exc:  # noqa: BLE001 - rosbags' errors become one line
        raise NotABagError(path, f"cannot read the bag: {exc}") from None
    return Bag(path, msgs, store, custom, False, topics)


def _read_stream(path: Path, mcap: Path) -> Bag:
    """Every message of the complete records of an MCAP file (tolerates a truncated tail)."""
    from mcap.exceptions import McapError
    from mcap.records import Channel, Message, Schema
    from mcap.stream_reader import StreamReader

    store = get_typestore(Stores.ROS2_JAZZY)
    schemas: dict[int, Schema] = {}
    channels: dict[int, tuple[str, str]] = {}
    msgs: list[BagMessage] = []
    custom: dict[str, str] = {}
    with mcap.open("rb") as f:
        reader = StreamReader(f, skip_magic=False)
        try:
            for rec in reader.records:
                if isinstance(rec, Schema):
                    schemas[rec.id] = rec
                elif isinstance(rec, Channel):
                    s = schemas.get(rec.schema_id)
                    if s is None:
                        raise UnknownTypeError(path, f"channel {rec.topic} has no schema")
                    _register(store, s.name, s.encoding, s.data.decode(errors="replace"), path)
                    _validate(store, s.name, rec.topic, path)
                    channels[rec.id] = (rec.topic, s.name)
                elif isinstance(rec, Message):
                    if rec.channel_id in channels:
                        topic, typ = channels[rec.channel_id]
                        msgs.append(BagMessage(topic, typ, int(rec.log_time), bytes(rec.data)))
        except BagError:
            raise
        except (McapError, EOFError, ValueError, OSError, IndexError, KeyError, struct.error):
            pass  # the truncated or damaged tail: keep what came before it
    return Bag(path, msgs, store, custom, True, {t: typ for t, typ in channels.values()})


def open_bag(path: str | Path, recover: bool = False) -> Bag:
    """Read a bag directory (or .mcap file); see the module docstring."""
    p = Path(path)
    if not p.exists():
        raise NotABagError(p, "no such file or directory")
    mcap = _find_mcap(p)
    try:
        complete = _has_footer(mcap) and (p.is_file() or (p / "metadata.yaml").exists())
    except OSError as exc:
        raise NotABagError(p, f"cannot read: {exc.strerror}") from None
    if complete and p.is_dir():
        return _read_complete(p)
    if complete or recover:
        bag = _read_stream(p, mcap)
        bag.recovered = not complete
        return bag
    raise TruncatedBagError(p, "truncated bag (no MCAP footer or no metadata.yaml: the "
                               "recorder was probably killed); read it with --recover to get "
                               "everything up to its last complete chunk")


# ---- runs -------------------------------------------------------------------------------
@dataclass
class ManeuverRecord:
    """One maneuver of a recorded run."""

    index: int
    name: str
    history: dict[str, np.ndarray]
    events: list  #: decoded ManeuverEvent messages
    metrics: dict[str, list]  #: node -> decoded AgilityMetric list (from the arrays)
    end_step: int  #: step of the END/ABORT event (-1 if the maneuver did not finish)


def _history(states: list) -> dict[str, np.ndarray]:
    from agility_sim.sim import Outputs

    out = {}
    for f in Outputs._fields:
        dtype = np.uint32 if f == "flags" else np.float64
        out[f] = np.fromiter((getattr(s, f) for s in states), dtype=dtype, count=len(states))
    return out


def read_run(bag: Bag) -> list[ManeuverRecord]:
    """The maneuvers of a run: state history (cut at the END/ABORT step), events, metrics."""
    foreign = topics.foreign_types(bag.topics)
    if foreign:
        raise BagError(bag.path, f"not a run of this project: {'; '.join(foreign)}")
    states: dict[int, list] = {}
    for s in bag.decoded(topics.STATE.name):
        states.setdefault(int(s.maneuver_index), []).append(s)
    events: dict[int, list] = {}
    for e in bag.decoded(topics.EVENT.name):
        events.setdefault(int(e.maneuver_index), []).append(e)
    arrays: dict[int, dict[str, list]] = {}
    for a in bag.decoded(topics.METRICS.name):
        arrays.setdefault(int(a.maneuver_index), {})[a.node] = list(a.metrics)
    records = []
    for i in sorted(set(states) | set(events)):
        ev = events.get(i, [])
        ends = [final_step(e) for e in ev if is_closing(e)]
        end = ends[0] if ends else -1
        st = sorted(states.get(i, []), key=lambda s: int(s.step))
        if end >= 0:
            st = as_flown([s for s in st if int(s.step) <= end])
        name = ev[0].maneuver if ev else ""
        records.append(ManeuverRecord(i, name, _history(st), ev, arrays.get(i, {}), end))
    return records
