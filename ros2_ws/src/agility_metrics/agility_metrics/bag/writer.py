"""The one bag writer: rosbag2 directories (MCAP storage, CDR), crash tolerant and checked.

What a reader gets, and why:

* schema and channel records sit outside chunks, straight after the header, and are flushed,
  so a reader can decode any chunk that follows, also in a file whose writer was killed;
* chunks close every ``chunk_size`` bytes (default 64 KiB) or ``chunk_period_s`` of wall
  time, and each closed chunk is flushed to the operating system at once: a SIGKILL loses at
  most the open chunk;
* every CRC of the MCAP format is written: each chunk's (of its records), the data
  section's (in DataEnd) and the summary's (in the footer), so a flipped bit is found;
* channel metadata carries ``offered_qos_profiles`` and ``topic_type_hash`` as Jazzy's
  rosbag2 writes them, and the MCAP ``rosbag2`` metadata record carries
  ``serialized_metadata`` and ``ROS_DISTRO``; metadata.yaml (rosbag2 format version 9,
  :mod:`agility_metrics.bag.metadata`) says ``ros_distro: jazzy``.

Timestamps are what the caller gives: the recorder gives each message's sim time.
"""

from __future__ import annotations

import os
import struct
import time
import zlib
from pathlib import Path

from agility_metrics import __version__
from agility_metrics.bag.errors import BagError
from agility_metrics.bag.metadata import dump_qos, write_metadata
from agility_metrics.bag.typestore import msgdef

CHUNK_SIZE = 64 * 1024
CHUNK_PERIOD_S = 1.0
MAGIC = b"\x89MCAP0\r\n"
ROS_DISTRO = "jazzy"

_MSG = struct.Struct("<BQHIQQ")  # opcode, length, channel, sequence, log time, publish time
_REC = struct.Struct("<BQ")
_U16, _U32, _U64 = struct.Struct("<H"), struct.Struct("<I"), struct.Struct("<Q")


def _s(text: str) -> bytes:
    b = text.encode()
    return _U32.pack(len(b)) + b


def _map(items: dict[str, str]) -> bytes:
    body = b"".join(_s(k) + _s(v) for k, v in items.items())
    return _U32.pack(len(body)) + body


def _record(op: int, body: bytes) -> bytes:
    return _REC.pack(op, len(body)) + body


class _Topic:
    __slots__ = ("id", "name", "msgtype", "rihs01", "qos", "count", "first", "last")

    def __init__(self, cid: int, name: str, msgtype: str, rihs01: str, qos: list[dict]):
        self.id, self.name, self.msgtype, self.rihs01, self.qos = cid, name, msgtype, rihs01, qos
        self.count, self.first, self.last = 0, 2**63 - 1, 0


class BagWriter:
    """Write raw CDR messages of known types to a new rosbag2 directory (MCAP storage)."""

    def __init__(self, path: str | Path, chunk_size: int = CHUNK_SIZE,
                 chunk_period_s: float = CHUNK_PERIOD_S) -> None:
        self.path = Path(path)
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self.path.mkdir()  # atomic: two writers never share a directory
        except FileExistsError:
            raise BagError(self.path, "exists already; give a new bag directory") from None
        except OSError as exc:
            raise BagError(self.path, f"cannot create the bag directory ({exc.strerror})"
                           ) from None
        self.chunk_size = int(chunk_size)
        self.chunk_period_s = float(chunk_period_s)
        self.file = self.path / f"{self.path.name}.mcap"
        self._f = self.file.open("xb")
        self._crc = 0  #: CRC32 of the data section written so far
        self._pos = 0
        self._out(MAGIC + _record(0x01, _s("ros2") + _s(f"agility {__version__}")))
        self._f.flush()
        self.topics: dict[str, _Topic] = {}
        self._schemas: dict[str, int] = {}
        self._schema_records: list[bytes] = []
        self._channel_records: list[bytes] = []
        self._chunk_indexes: list[bytes] = []
        self._custom: dict[str, str] = {}
        self._new_chunk()
        self._closed = False

    @property
    def counts(self) -> dict[str, int]:
        """Messages written per topic."""
        return {t.name: t.count for t in self.topics.values()}

    def _out(self, data: bytes) -> None:
        self._f.write(data)
        self._crc = zlib.crc32(data, self._crc)
        self._pos += len(data)

    def _new_chunk(self) -> None:
        self._buf = bytearray()
        self._index: dict[int, list[int]] = {}  #: channel -> [log time, offset, ...]
        self._chunk_first, self._chunk_last = 2**63 - 1, 0
        self._chunk_opened = time.monotonic()

    def add_topic(self, topic: str, msgtype: str, qos: list[dict] | None = None,
                  store=None, definition: tuple[str, str] | None = None) -> None:
        """Register a topic; its type's full definition is embedded in the bag. ``qos`` is
        the publishers' offered QoS (dicts as in rosbag2's metadata, see ``dump_qos``);
        ``store`` a typestore that defines ``msgtype`` (default: the project's), or
        ``definition`` the (text, RIHS01 hash) to embed as it is."""
        if topic in self.topics:
            raise BagError(self.path, f"topic {topic} registered twice")
        text, rihs01 = definition if definition is not None else msgdef(msgtype, store)
        sid = self._schemas.get(msgtype)
        if sid is None:
            sid = self._schemas[msgtype] = len(self._schemas) + 1
            rec = _record(0x03, _U16.pack(sid) + _s(msgtype) + _s("ros2msg") + _s(text))
            self._schema_records.append(rec)
            self._out(rec)
        t = self.topics[topic] = _Topic(len(self.topics) + 1, topic, msgtype, rihs01,
                                        list(qos or []))
        meta = {"offered_qos_profiles": dump_qos(t.qos), "topic_type_hash": rihs01}
        rec = _record(0x04, _U16.pack(t.id) + _U16.pack(sid) + _s(topic) + _s("cdr")
                      + _map(meta))
        self._channel_records.append(rec)
        self._out(rec)
        self._f.flush()

    def write(self, topic: str, timestamp_ns: int, data: bytes) -> None:
        """One message; ``timestamp_ns`` is its log and publish time."""
        t = self.topics[topic]
        ts = int(timestamp_ns)
        buf = self._buf
        self._index.setdefault(t.id, []).extend((ts, len(buf)))
        buf += _MSG.pack(0x05, 22 + len(data), t.id, t.count, ts, ts)
        buf += data
        t.count += 1
        if ts < t.first:
            t.first = ts
        if ts > t.last:
            t.last = ts
        if ts < self._chunk_first:
            self._chunk_first = ts
        if ts > self._chunk_last:
            self._chunk_last = ts
        if len(buf) > self.chunk_size:
            self.close_chunk()

    def close_chunk(self) -> None:
        """Write the open chunk and its message indexes, and flush them."""
        if not self._buf:
            self._chunk_opened = time.monotonic()
            return
        data = bytes(self._buf)
        start = self._pos
        self._out(_record(0x06, _U64.pack(self._chunk_first) + _U64.pack(self._chunk_last)
                          + _U64.pack(len(data)) + _U32.pack(zlib.crc32(data)) + _s("")
                          + _U64.pack(len(data)) + data))
        end = self._pos
        offsets = []
        for cid, entries in self._index.items():
            offsets.append(_U16.pack(cid) + _U64.pack(self._pos))
            body = struct.pack(f"<{len(entries)}Q", *entries)
            self._out(_record(0x07, _U16.pack(cid) + _U32.pack(len(body)) + body))
        self._f.flush()
        offs = b"".join(offsets)
        self._chunk_indexes.append(_record(0x08, _U64.pack(self._chunk_first)
                                           + _U64.pack(self._chunk_last) + _U64.pack(start)
                                           + _U64.pack(end - start) + _U32.pack(len(offs))
                                           + offs + _U64.pack(self._pos - end) + _s("")
                                           + _U64.pack(len(data)) + _U64.pack(len(data))))
        self._new_chunk()

    def close_stale_chunk(self) -> None:
        """Close the open chunk if it is older than ``chunk_period_s`` (call periodically)."""
        if not self._buf:
            self._chunk_opened = time.monotonic()
        elif time.monotonic() - self._chunk_opened > self.chunk_period_s:
            self.close_chunk()

    def set_custom_data(self, key: str, value: str) -> None:
        """A metadata.yaml custom_data entry (rosbag2 format version 9)."""
        if not isinstance(value, str):
            raise TypeError(f"custom_data {key!r}: a string is needed")
        self._custom[key] = value

    def close(self) -> None:
        """Write the remaining chunk, the MCAP summary and metadata.yaml."""
        if self._closed:
            return
        self.close_chunk()
        meta_text = write_metadata(self.path, self.file.name, list(self.topics.values()),
                                   self._custom, ROS_DISTRO)
        meta_start = self._pos
        self._out(_record(0x0C, _s("rosbag2") + _map({"serialized_metadata": meta_text,
                                                      "ROS_DISTRO": ROS_DISTRO})))
        meta_len = self._pos - meta_start
        self._f.write(_record(0x0F, _U32.pack(self._crc)))  # DataEnd: the data section CRC
        summary_start = self._pos + 13
        groups: list[tuple[int, bytes]] = [
            (0x03, b"".join(self._schema_records)), (0x04, b"".join(self._channel_records)),
            (0x08, b"".join(self._chunk_indexes)),
            (0x0D, _record(0x0D, _U64.pack(meta_start) + _U64.pack(meta_len) + _s("rosbag2"))),
            (0x0B, self._statistics())]
        summary = bytearray()
        offsets = bytearray()
        for op, body in groups:
            if body:
                offsets += _record(0x0E, bytes([op]) + _U64.pack(summary_start + len(summary))
                                   + _U64.pack(len(body)))
                summary += body
        summary_offset_start = summary_start + len(summary)
        summary += offsets
        footer_head = _REC.pack(0x02, 20) + _U64.pack(summary_start) \
            + _U64.pack(summary_offset_start)
        crc = zlib.crc32(footer_head, zlib.crc32(summary))
        self._f.write(bytes(summary) + footer_head + _U32.pack(crc) + MAGIC)
        self._f.flush()
        os.fsync(self._f.fileno())
        self._f.close()
        self._closed = True

    def _statistics(self) -> bytes:
        ts = [t for t in self.topics.values() if t.count]
        first = min((t.first for t in ts), default=0)
        last = max((t.last for t in ts), default=0)
        counts = b"".join(_U16.pack(t.id) + _U64.pack(t.count) for t in self.topics.values())
        body = (_U64.pack(sum(t.count for t in ts)) + _U16.pack(len(self._schemas))
                + _U32.pack(len(self.topics)) + _U32.pack(0) + _U32.pack(1)
                + _U32.pack(len(self._chunk_indexes)) + _U64.pack(first) + _U64.pack(last)
                + _U32.pack(len(counts)) + counts)
        return _record(0x0B, body)

    def abort(self) -> None:
        """Close the file as it is (no summary, no metadata.yaml)."""
        if not self._closed:
            self._f.close()
            self._closed = True
