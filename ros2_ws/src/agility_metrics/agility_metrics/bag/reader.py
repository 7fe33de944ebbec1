"""Bags as messages: :func:`open_bag` reads a bag with the salvage reader
(:func:`agility_metrics.bag.storage.read_bag`, the same one ``reduce`` uses) and gives its
messages in recorded order, decoded on demand with the types the bag embeds.

A bag that its writer did not close (no MCAP footer: the recorder was killed, or the file
was cut) raises :class:`TruncatedBagError`, and one with a damaged range (a chunk whose CRC
does not match) raises :class:`DamagedBagError`, unless ``recover=True``: then every message
that checks out is read, and :attr:`Bag.cut` / :attr:`Bag.damaged` say where the data ends
and what was skipped.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from agility_sim.input_files import InputFileError, check_regular_file
from rosbags.typesys.store import Typestore

from agility_metrics.bag import topics
from agility_metrics.bag.errors import (
    BagError,
    DamagedBagError,
    NotABagError,
    TruncatedBagError,
    UnknownTypeError,
)
from agility_metrics.bag.scan import MAGIC as MCAP_MAGIC
from agility_metrics.bag.storage import SQLITE_MAGIC, BagContent, read_bag
from agility_metrics.bag.typestore import standard_store

RUN_INFO_KEY = "agility.run_info"
RUN_INFO_TOPIC = topics.RUN_INFO.name


@dataclass(frozen=True)
class BagMessage:
    """One recorded message: topic, type, log time (the recorder's sim time) and CDR bytes."""

    topic: str
    msgtype: str
    log_time_ns: int
    raw: bytes


@dataclass
class Bag:
    """The content of a bag, in recorded (file) order."""

    path: Path
    messages: list[BagMessage]
    typestore: Typestore
    custom_data: dict[str, str] = field(default_factory=dict)
    recovered: bool = False  #: read from a cut or damaged file (what checks out)
    topics: dict[str, str] = field(default_factory=dict)  #: topic -> type
    content: BagContent | None = None  #: the salvage reader's result (columns, issues)
    cut: str = ""  #: where a cut file ends ('' = closed by its writer)
    damaged: list[str] = field(default_factory=list)  #: byte ranges skipped as damaged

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
        """The run description: metadata.yaml's copy, else the ``/agility/run_info`` message
        (so a damaged or folded metadata entry never loses it); {} if the bag has none."""
        for text in (self.custom_data.get(RUN_INFO_KEY, ""), *self._info_messages()):
            try:
                info = json.loads(text) if text else None
            except json.JSONDecodeError:
                continue
            if isinstance(info, dict):
                return info
        if self.custom_data.get(RUN_INFO_KEY) or self.of(RUN_INFO_TOPIC):
            raise BagError(self.path, "the run description is not valid JSON")
        return {}

    def _info_messages(self) -> list[str]:
        if self.topics.get(RUN_INFO_TOPIC) != topics.RUN_INFO.type:
            return []
        return [str(m.data) for m in reversed(self.decoded(RUN_INFO_TOPIC))]


def _check_path(p: Path) -> None:
    if not p.exists():
        raise NotABagError(p, "no such file or directory")
    files = [p] if p.is_file() else sorted(x for x in p.iterdir()
                                           if x.suffix in (".mcap", ".db3"))
    if not files:
        if (p / "metadata.yaml").exists():
            raise NotABagError(p, "no storage file (.mcap or .db3) in the bag directory")
        raise NotABagError(p, "not a rosbag2 directory (no metadata.yaml and no .mcap file)")
    heads = []
    for f in files:
        _regular(f)
        try:
            with f.open("rb") as fh:
                heads.append(fh.read(16))
        except OSError as exc:
            raise NotABagError(f, f"cannot read: {exc.strerror}") from None
    if not any(h.startswith(MCAP_MAGIC) or h.startswith(SQLITE_MAGIC) for h in heads):
        raise NotABagError(files[0], "not an MCAP file (bad magic)")


def _regular(f: Path) -> None:
    """A FIFO or device is refused before it is opened (it would block or never end)."""
    try:
        check_regular_file(f, "bag file")
    except InputFileError as exc:
        raise NotABagError(f, exc.problem) from None


def _custom_data(content: BagContent) -> dict[str, str]:
    meta = content.metadata.get("rosbag2") or {}
    custom = meta.get("custom_data")
    if isinstance(custom, dict):
        return {str(k): str(v) for k, v in custom.items()}
    # no usable metadata.yaml: the copy the writer put into the MCAP file
    text = (content.metadata.get("mcap", {}).get("rosbag2") or {}).get("serialized_metadata")
    if text:
        try:
            import yaml

            info = yaml.safe_load(text)["rosbag2_bagfile_information"]
            return {str(k): str(v) for k, v in (info.get("custom_data") or {}).items()}
        except Exception:  # noqa: BLE001 - damaged copy: no custom data
            pass
    return {}


def _store(content: BagContent, path: Path) -> Typestore:
    store = standard_store()
    new = {k: v for k, v in content.types.items() if k not in store.fielddefs}
    if new:
        try:
            store.register(new)
        except Exception as exc:  # noqa: BLE001 - malformed embedded definitions
            raise UnknownTypeError(path, f"bad embedded definitions: {exc}") from None
    return store


def open_bag(path: str | Path, recover: bool = False) -> Bag:
    """Read a bag directory (or .mcap/.db3 file); see the module docstring."""
    p = Path(path)
    _check_path(p)
    try:
        content = read_bag(p)
    except OSError as exc:
        raise NotABagError(p, f"cannot read: {exc.strerror}") from None
    if not content.topics:
        why = "; ".join(content.issues[:2]) or "no topics"
        raise NotABagError(p, f"nothing readable in the bag ({why})")
    cut = "; ".join(content.cut_at)
    if cut and not recover:
        raise TruncatedBagError(p, f"truncated bag (cut: {cut}; no MCAP footer: the recorder "
                                   "was probably killed); read it with --recover to get "
                                   "everything up to the cut")
    if content.damaged and not recover:
        raise DamagedBagError(p, f"damaged bag ({'; '.join(content.damaged)} fail their "
                                 "checks); read it with --recover to skip the damage")
    for topic in sorted(content.unknown):
        raise UnknownTypeError(p, f"topic {topic} [{content.topics[topic].msgtype or '?'}]: "
                                  f"{content.unknown[topic]}")
    rows = []
    for t in content.topics.values():
        if t.encoding != "cdr":
            continue
        rows.extend(zip(t.order, [t.topic] * t.count, t.log_time_ns, t.raws, strict=True))
    rows.sort(key=lambda r: r[0])
    types = {t.topic: t.msgtype for t in content.topics.values()}
    msgs = [BagMessage(topic, types[topic], int(ts), raw) for _, topic, ts, raw in rows]
    return Bag(p, msgs, _store(content, p), _custom_data(content),
               bool(cut or content.damaged), types, content, cut, list(content.damaged))
