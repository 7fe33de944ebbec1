"""The one bag reader underneath everything: rosbag2 bags (MCAP or SQLite 3 storage), whole
or damaged, into raw topic data. ``reduce`` uses it directly, ``replay``, the player and
the study through :func:`agility_metrics.bag.reader.open_bag`, so they accept the same bags.

Inputs: a rosbag2 directory (``metadata.yaml`` plus storage files; the metadata may be
missing when the writer was killed), or a single ``.mcap`` or ``.db3`` file. MCAP files
are scanned linearly (see :mod:`agility_metrics.bag.scan`), so truncated files yield
everything before the cut and damaged chunks are named and skipped. Message types are
registered from the definitions embedded in the bag (``ros2msg`` or ``ros2idl``), with the
ROS 2 Jazzy standard types as a fallback for bags that embed none. A topic whose type cannot
be resolved is reported, not fatal.

Decoding to numbers is columnar (:mod:`agility_metrics.bag.columns`); JSON-encoded MCAP
channels are read too.
"""

from __future__ import annotations

import json
import sqlite3
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from agility_sim.input_files import InputFileError, check_regular_file

from agility_metrics.bag.columns import Columns, decode_columns, field_kinds, resolve
from agility_metrics.bag.scan import MAGIC as MCAP_MAGIC
from agility_metrics.bag.scan import scan_mcap
from agility_metrics.bag.typestore import missing_type, parse_definition, standard_store

SQLITE_MAGIC = b"SQLite format 3\x00"


@dataclass
class TopicData:
    """The raw messages of one topic, in file order."""

    topic: str
    msgtype: str
    encoding: str  #: "cdr" or "json"
    log_time_ns: list[int] = field(default_factory=list)
    raws: list[bytes] = field(default_factory=list)
    order: list[int] = field(default_factory=list)  #: position in the file (all topics)

    @property
    def count(self) -> int:
        return len(self.raws)


@dataclass
class BagContent:
    """What could be read from one bag."""

    path: str
    topics: dict[str, TopicData] = field(default_factory=dict)
    fielddefs: dict = field(default_factory=dict)
    unknown: dict[str, str] = field(default_factory=dict)  #: topic -> why it cannot be decoded
    metadata: dict = field(default_factory=dict)
    issues: list[str] = field(default_factory=list)
    complete: bool = True  #: every storage file was closed by its writer (MCAP footer)
    cut_at: list[str] = field(default_factory=list)  #: "FILE at byte N of SIZE" per cut file
    damaged: list[str] = field(default_factory=list)  #: "FILE bytes A..B" per skipped range
    schema_problems: dict[str, str] = field(default_factory=dict)  #: type -> why unusable
    seen: int = 0  #: messages met so far (file order across storage files)
    types: dict = field(default_factory=dict)  #: the types the bag defines (parsed schemas)

    def decodable(self, topic: str) -> bool:
        t = self.topics.get(topic)
        return t is not None and topic not in self.unknown and t.count > 0

    def fields_of(self, topic: str) -> dict[str, str]:
        """Leaf paths of a topic's type -> primitive name (for error messages and maps)."""
        t = self.topics.get(topic)
        if t is None:
            return {}
        if t.encoding == "json":
            return _json_fields(t)
        return field_kinds(self.fielddefs, t.msgtype)

    def kind(self, topic: str, path: str) -> str | None:
        """What a field path names: "number", "time", "string", or None."""
        t = self.topics[topic]
        if t.encoding == "json":
            return "number" if path in _json_fields(t) else None
        return resolve(self.fielddefs, t.msgtype, path)

    def columns(self, topic: str, numbers: list[str], strings: list[str] = ()) -> Columns:
        """Decode the given fields of every message of ``topic``."""
        t = self.topics[topic]
        if t.encoding == "json":
            return _json_columns(t, numbers, strings)
        return decode_columns(self.fielddefs, t.msgtype, t.raws, numbers, strings)


def is_bag_path(path: Path) -> bool:
    """True if ``path`` looks like a bag (directory, MCAP or SQLite file)."""
    if path.is_dir():
        return True
    try:
        with open(path, "rb") as f:
            head = f.read(16)
    except OSError:
        return False
    return head.startswith(MCAP_MAGIC) or head.startswith(SQLITE_MAGIC)


def read_bag(path: str | Path, topics: set[str] | None = None) -> BagContent:
    """Read a bag; keep messages of ``topics`` (all if None). Never raises on bad content.

    OSError is raised only if the path cannot be read at all. An empty result (no topics)
    means nothing was readable; ``issues`` says why.
    """
    p = Path(path)
    bag = BagContent(str(p))
    files: list[Path]
    if p.is_dir():
        files = _storage_files(p, bag)
    else:
        files = [p]
    schemas: dict[str, tuple[str, str]] = {}  # type name -> (encoding, text)
    for f in files:
        try:
            check_regular_file(f, "bag file")
        except InputFileError as exc:
            bag.issues.append(f"{f.name}: {exc.problem}")
            continue
        try:
            with open(f, "rb") as fh:
                data = fh.read()
        except OSError as exc:
            bag.issues.append(f"{f.name}: cannot read ({exc.strerror})")
            continue
        if data.startswith(MCAP_MAGIC):
            _read_mcap(f, data, topics, bag, schemas)
        elif data.startswith(SQLITE_MAGIC):
            _read_sqlite(f, topics, bag, schemas)
        elif not data:
            bag.issues.append(f"{f.name}: empty file")
        else:
            bag.issues.append(f"{f.name}: not an MCAP or SQLite 3 file")
    _register_types(bag, schemas)
    return bag


def _storage_files(p: Path, bag: BagContent) -> list[Path]:
    meta = p / "metadata.yaml"
    names: list[str] = []
    if meta.exists():
        try:
            import yaml

            doc = yaml.safe_load(meta.read_text())
            info = doc["rosbag2_bagfile_information"]
            names = [Path(x).name for x in info.get("relative_file_paths", [])]
            bag.metadata["rosbag2"] = {k: info.get(k) for k in (
                "storage_identifier", "message_count", "ros_distro", "custom_data")}
            if info.get("compression_mode", "") not in ("", "none", None, "NONE"):
                bag.issues.append(f"metadata.yaml: compression {info.get('compression_format')}"
                                  f"/{info.get('compression_mode')} (file mode unsupported)")
        except Exception as exc:  # noqa: BLE001 - any YAML damage is an issue, not fatal
            bag.issues.append(f"metadata.yaml unreadable ({type(exc).__name__}); "
                              "reading the storage files directly")
    else:
        bag.issues.append("metadata.yaml missing (writer killed?); reading the storage "
                          "files directly")
    found = sorted(x for x in p.iterdir() if x.suffix in (".mcap", ".db3"))
    files = [p / n for n in names if (p / n).exists()]
    for n in names:
        if not (p / n).exists():
            bag.issues.append(f"storage file {n} listed in metadata.yaml is missing")
    files += [x for x in found if x not in files]
    if not files:
        bag.issues.append("no .mcap or .db3 storage file in the directory")
    return files


def _read_mcap(f: Path, data: bytes, topics, bag: BagContent, schemas) -> None:
    content = scan_mcap(f, topics, data=data)
    bag.issues.extend(f"{f.name}: {m}" for m in content.issues)
    if not content.complete:
        bag.complete = False
        bag.cut_at.append(f"{f.name} at byte {content.cut_at} of {content.size}")
    bag.damaged.extend(f"{f.name} bytes {a}..{b}" for a, b in content.damaged)
    base = bag.seen
    bag.seen += content.seen
    for name, entries in content.metadata.items():
        bag.metadata.setdefault("mcap", {})[name] = entries
    for cid, ch in content.channels.items():
        sch = content.schemas.get(ch.schema_id)
        msgtype = sch.name if sch else ""
        if sch is not None and sch.encoding in ("ros2msg", "ros2idl") and sch.data:
            schemas.setdefault(sch.name, (sch.encoding, sch.data.decode("utf-8", "replace")))
        elif sch is not None and sch.encoding not in ("ros2msg", "ros2idl", ""):
            bag.schema_problems[sch.name] = (f"unsupported schema encoding {sch.encoding!r} "
                                             "(expected ros2msg)")
        enc = ch.message_encoding
        t = bag.topics.get(ch.topic)
        if t is None:
            t = bag.topics[ch.topic] = TopicData(ch.topic, msgtype, enc)
        msgs = content.messages.get(cid, [])
        t.order.extend(base + m[0] for m in msgs)
        t.log_time_ns.extend(m[1] for m in msgs)
        t.raws.extend(m[2] for m in msgs)
        if enc not in ("cdr", "json"):
            bag.unknown[ch.topic] = f"message encoding {enc!r} is not supported"
        elif enc == "cdr" and not msgtype:
            bag.unknown[ch.topic] = "no schema (type unknown)"
        elif enc == "cdr" and msgtype in bag.schema_problems:
            bag.unknown[ch.topic] = bag.schema_problems[msgtype]


def _read_sqlite(f: Path, topics, bag: BagContent, schemas) -> None:
    try:
        con = sqlite3.connect(f"file:{f}?mode=ro", uri=True)
    except sqlite3.Error as exc:
        bag.issues.append(f"{f.name}: cannot open SQLite ({exc})")
        return
    try:
        tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table'")}
        if "message_definitions" in tables:
            for typ, enc, text in con.execute(
                    "SELECT topic_type, encoding, encoded_message_definition "
                    "FROM message_definitions"):
                schemas.setdefault(typ, (enc, text))
        ids: dict[int, TopicData] = {}
        for tid, name, typ, fmt in con.execute(
                "SELECT id, name, type, serialization_format FROM topics"):
            if topics is not None and name not in topics:
                continue
            ids[tid] = bag.topics.setdefault(name, TopicData(name, typ, fmt))
            if fmt != "cdr":
                bag.unknown[name] = f"serialization format {fmt!r} is not supported"
        base = bag.seen
        for k, (tid, stamp, data) in enumerate(con.execute(
                "SELECT topic_id, timestamp, data FROM messages ORDER BY id")):
            t = ids.get(tid)
            if t is not None:
                t.order.append(base + k)
                bag.seen = base + k + 1
                t.log_time_ns.append(int(stamp))
                t.raws.append(bytes(data))
    except sqlite3.Error as exc:
        bag.issues.append(f"{f.name}: SQLite damaged ({exc}); read what came before")
    finally:
        con.close()


def _register_types(bag: BagContent, schemas: dict[str, tuple[str, str]]) -> None:
    defs = dict(standard_store().fielddefs)
    for name, (enc, text) in schemas.items():
        try:
            parsed = parse_definition(name, enc, text)
        except Exception as exc:  # noqa: BLE001 - a bad definition makes only its topics unknown
            bag.issues.append(f"type {name}: definition unparsable ({type(exc).__name__})")
            bag.schema_problems.setdefault(name, f"bad embedded definition "
                                                 f"({type(exc).__name__})")
            continue
        defs.update(parsed)
        bag.types.update(parsed)
    bag.fielddefs = defs
    for t in bag.topics.values():
        if t.encoding == "cdr" and t.topic not in bag.unknown:
            missing = missing_type(defs, t.msgtype)
            if missing:
                bag.unknown[t.topic] = f"unknown type {missing} (no definition in the bag)"


# ---- JSON-encoded MCAP channels ---------------------------------------------------------
def _json_get(obj, path: str):
    import re

    for part in path.split("."):
        m = re.match(r"^([^\[\]]+)((?:\[\d+\])*)$", part)
        if not m or not isinstance(obj, dict):
            return None
        obj = obj.get(m.group(1))
        for idx in re.findall(r"\[(\d+)\]", m.group(2)):
            if not isinstance(obj, list) or int(idx) >= len(obj):
                return None
            obj = obj[int(idx)]
    return obj


def _json_fields(t: TopicData) -> dict[str, str]:
    def walk(obj, prefix, out):
        if isinstance(obj, dict):
            for k, v in obj.items():
                walk(v, f"{prefix}.{k}" if prefix else k, out)
        elif isinstance(obj, bool):
            out[prefix] = "bool"
        elif isinstance(obj, (int, float)):
            out[prefix] = "float64"
        elif isinstance(obj, str):
            out[prefix] = "string"

    out: dict[str, str] = {}
    for raw in t.raws[:5]:
        try:
            walk(json.loads(raw), "", out)
        except ValueError:
            continue
    return out


def _json_columns(t: TopicData, numbers, strings) -> Columns:
    n = t.count
    num = {p: np.full(n, np.nan) for p in numbers}
    txt = {p: [""] * n for p in strings}
    failed = 0
    for i, raw in enumerate(t.raws):
        try:
            obj = json.loads(raw)
        except ValueError:
            failed += 1
            continue
        for p in numbers:
            v = _json_get(obj, p)
            if isinstance(v, dict) and "sec" in v:  # a Time-like object
                v = float(v.get("sec", 0)) + float(v.get("nanosec", v.get("nsec", 0))) * 1e-9
            if isinstance(v, (int, float)):
                num[p][i] = float(v)
        for p in strings:
            v = _json_get(obj, p)
            if isinstance(v, str):
                txt[p][i] = v
    return Columns(num, txt, failed, [])
