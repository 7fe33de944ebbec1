"""A tolerant, linear MCAP scanner: reads every record it can and reports the rest.

Unlike an indexed reader it needs no summary or footer, so a file whose writer was killed
(no footer, a half-written chunk) still yields every complete chunk and message before
the damage. Damage ends the scan at that point with an issue naming the byte offset;
undecodable chunks are skipped (their length is known) and the scan goes on.

Only the data section is read: Header, Schema, Channel, Message, Chunk and Metadata
records; indexes, attachments and the summary section are skipped.
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass, field
from pathlib import Path

MAGIC = b"\x89MCAP0\r\n"
_OP_HEADER, _OP_FOOTER, _OP_SCHEMA, _OP_CHANNEL, _OP_MESSAGE, _OP_CHUNK = 1, 2, 3, 4, 5, 6
_OP_METADATA, _OP_DATA_END = 0x0C, 0x0F
_U16 = struct.Struct("<H")
_U32 = struct.Struct("<I")
_U64 = struct.Struct("<Q")
_MSG_HEAD = struct.Struct("<HIQQ")  # channel id, sequence, log time, publish time


class ScanError(Exception):
    """A record that cannot be parsed; ``offset`` is where it starts."""

    def __init__(self, message: str, offset: int) -> None:
        super().__init__(message)
        self.offset = offset


@dataclass
class McapChannel:
    """One MCAP channel: a topic with its schema and message encoding."""

    id: int
    topic: str
    message_encoding: str
    schema_id: int
    metadata: dict[str, str] = field(default_factory=dict)


@dataclass
class McapSchema:
    """A schema record: type name, encoding (ros2msg, ros2idl, jsonschema, ...) and text."""

    id: int
    name: str
    encoding: str
    data: bytes


@dataclass
class McapContent:
    """Everything a scan recovered from one file."""

    path: str
    profile: str = ""
    schemas: dict[int, McapSchema] = field(default_factory=dict)
    channels: dict[int, McapChannel] = field(default_factory=dict)
    #: channel id -> list of (log time [ns], message bytes)
    messages: dict[int, list[tuple[int, bytes]]] = field(default_factory=dict)
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    issues: list[str] = field(default_factory=list)
    complete: bool = False  #: a footer (or DataEnd) was reached


class _Buf:
    """A bounds-checked reader over a bytes-like object."""

    __slots__ = ("data", "pos", "end")

    def __init__(self, data, pos: int = 0, end: int | None = None) -> None:
        self.data = data
        self.pos = pos
        self.end = len(data) if end is None else end

    def need(self, n: int) -> None:
        if n < 0 or self.pos + n > self.end:
            raise ScanError(f"record needs {n} bytes, {self.end - self.pos} left", self.pos)

    def u16(self) -> int:
        self.need(2)
        (v,) = _U16.unpack_from(self.data, self.pos)
        self.pos += 2
        return v

    def u32(self) -> int:
        self.need(4)
        (v,) = _U32.unpack_from(self.data, self.pos)
        self.pos += 4
        return v

    def u64(self) -> int:
        self.need(8)
        (v,) = _U64.unpack_from(self.data, self.pos)
        self.pos += 8
        return v

    def raw(self, n: int) -> bytes:
        self.need(n)
        v = bytes(self.data[self.pos:self.pos + n])
        self.pos += n
        return v

    def string(self) -> str:
        return self.raw(self.u32()).decode("utf-8", errors="replace")

    def string_map(self) -> dict[str, str]:
        size = self.u32()
        stop = self.pos + size
        if stop > self.end:
            raise ScanError("string map runs past its record", self.pos)
        out: dict[str, str] = {}
        while self.pos < stop:
            k = self.string()
            out[k] = self.string()
        return out


def _decompress(kind: str, data: bytes, size: int) -> bytes:
    if kind == "":
        return data
    if kind == "zstd":
        try:
            from compression import zstd  # type: ignore[import-not-found]
        except ImportError:  # Python < 3.14
            from backports import zstd  # type: ignore[no-redef]
        return zstd.decompress(data)
    if kind == "lz4":
        import lz4.frame

        return lz4.frame.decompress(data)
    raise ValueError(f"unsupported chunk compression {kind!r}")


class _Scanner:
    def __init__(self, content: McapContent, topics: set[str] | None) -> None:
        self.c = content
        self.topics = topics
        self.wanted: dict[int, list[tuple[int, bytes]]] = {}

    def channel(self, b: _Buf) -> None:
        cid = b.u16()
        sid = b.u16()
        topic = b.string()
        enc = b.string()
        meta = b.string_map()
        self.c.channels[cid] = McapChannel(cid, topic, enc, sid, meta)
        if self.topics is None or topic in self.topics:
            self.wanted[cid] = self.c.messages.setdefault(cid, [])

    def records(self, data, pos: int, end: int, top: bool) -> int:
        """Parse records in data[pos:end]; return the offset after the last good one."""
        c = self.c
        u64 = _U64.unpack_from
        head = _MSG_HEAD.unpack_from
        while pos < end:
            if end - pos < 9:
                raise ScanError("record header cut short", pos)
            op = data[pos]
            (length,) = u64(data, pos + 1)
            body = pos + 9
            stop = body + length
            if stop > end:
                raise ScanError(f"record (op 0x{op:02x}) of {length} bytes runs past the end",
                                pos)
            if op == _OP_MESSAGE:
                if length < 22:
                    raise ScanError(f"message record of {length} bytes", pos)
                cid, _seq, log_time, _pub = head(data, body)
                sink = self.wanted.get(cid)
                if sink is not None:
                    sink.append((log_time, bytes(data[body + 22:stop])))
                elif cid not in c.channels:
                    c.messages.setdefault(cid, []).append((log_time, bytes(data[body + 22:stop])))
            elif op == _OP_CHUNK:
                if not top:
                    raise ScanError("nested chunk", pos)
                self.chunk(_Buf(data, body, stop))
            elif op == _OP_SCHEMA:
                b = _Buf(data, body, stop)
                sid = b.u16()
                name = b.string()
                enc = b.string()
                c.schemas[sid] = McapSchema(sid, name, enc, b.raw(b.u32()))
            elif op == _OP_CHANNEL:
                self.channel(_Buf(data, body, stop))
            elif op == _OP_METADATA and top:
                b = _Buf(data, body, stop)
                name = b.string()
                c.metadata[name] = b.string_map()
            elif op in (_OP_DATA_END, _OP_FOOTER) and top:
                c.complete = True
                return stop
            elif op == _OP_HEADER and top:
                c.profile = _Buf(data, body, stop).string()
            pos = stop
        return pos

    def chunk(self, b: _Buf) -> None:
        start = b.pos
        b.u64()  # message start time
        b.u64()  # message end time
        size = b.u64()
        crc = b.u32()
        kind = b.string()
        n = b.u64()
        raw = b.raw(n)
        try:
            data = _decompress(kind, raw, size)
        except Exception as exc:  # noqa: BLE001 - any codec failure skips the chunk
            self.c.issues.append(f"chunk at byte {start}: cannot decompress ({exc}); skipped")
            return
        if len(data) != size or (crc and zlib.crc32(data) != crc):
            self.c.issues.append(f"chunk at byte {start}: size or CRC mismatch; skipped")
            return
        try:
            self.records(memoryview(data), 0, len(data), top=False)
        except ScanError as exc:
            # keep what parsed before the damage inside the chunk
            self.c.issues.append(f"chunk at byte {start}: {exc} (inner offset {exc.offset}); "
                                 "rest of chunk skipped")


def scan_mcap(path: str | Path, topics: set[str] | None = None,
              data: bytes | None = None) -> McapContent:
    """Scan an MCAP file; keep messages of ``topics`` (all if None).

    Never raises for damaged content: problems become ``issues``. Raises OSError if the
    file cannot be opened and ValueError if it is not MCAP at all (bad magic).
    """
    path = str(path)
    if data is None:
        with open(path, "rb") as f:
            data = f.read()
    if data[:8] != MAGIC:
        raise ValueError("not an MCAP file (bad magic)")
    content = McapContent(path)
    scanner = _Scanner(content, topics)
    view = memoryview(data)
    end = len(data)
    if end >= 16 and data[-8:] == MAGIC:
        end -= 8  # closing magic
    try:
        scanner.records(view, 8, end, top=True)
    except ScanError as exc:
        content.issues.append(f"truncated or damaged at byte {exc.offset} of {len(data)}: {exc}; "
                              "read everything before it")
    if not content.complete:
        content.issues.append("no footer: the writer did not close the file (killed?)")
    # messages of channels never declared cannot be decoded
    orphans = [cid for cid in content.messages if cid not in content.channels]
    for cid in orphans:
        n = len(content.messages.pop(cid))
        content.issues.append(f"{n} messages on undeclared channel {cid}; skipped")
    return content
