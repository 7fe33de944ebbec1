"""The salvage scanner: a tolerant, linear MCAP reader that keeps every record it can and
reports the rest, with byte offsets.

Unlike an indexed reader it needs no summary or footer, so a file whose writer was killed
(no footer, a half-written chunk) still yields every complete chunk and message before the
cut, and says where the cut is (:attr:`McapContent.cut_at`). A chunk whose CRC or size does
not match is skipped (its length is known) and named with its byte range; a damaged record
outside chunks (a bad length) makes the scan look for the next record that checks out
(a chunk whose CRC matches, or a schema/channel record) and go on from there. The data
section CRC (DataEnd) and the summary CRC (footer) are verified when they are written.

Only the data section is decoded: Header, Schema, Channel, Message, Chunk and Metadata
records; indexes and attachments are skipped.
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
    #: channel id -> list of (file order, log time [ns], message bytes)
    messages: dict[int, list[tuple[int, int, bytes]]] = field(default_factory=dict)
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    issues: list[str] = field(default_factory=list)
    complete: bool = False  #: a footer (or DataEnd) was reached
    cut_at: int | None = None  #: byte offset where the readable data ends early (a cut)
    damaged: list[tuple[int, int]] = field(default_factory=list)  #: skipped byte ranges
    size: int = 0  #: bytes in the file
    seen: int = 0  #: message records met (kept or not)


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
        self.wanted: dict[int, list[tuple[int, int, bytes]]] = {}
        self.order = 0
        self.base = 0  #: file offset of the chunk being parsed (for issues)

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
                    sink.append((self.order, log_time, bytes(data[body + 22:stop])))
                elif cid not in c.channels:
                    c.messages.setdefault(cid, []).append(
                        (self.order, log_time, bytes(data[body + 22:stop])))
                self.order += 1
            elif op == _OP_CHUNK:
                if not top:
                    raise ScanError("nested chunk", pos)
                self.chunk(_Buf(data, body, stop), pos, stop)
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
            elif op == _OP_DATA_END and top:
                crc = _U32.unpack_from(data, body)[0] if length >= 4 else 0
                if crc and zlib.crc32(data[:pos]) != crc:
                    c.issues.append("data section CRC mismatch: a record outside the chunks "
                                    "is damaged")
                c.complete = True
                return stop
            elif op == _OP_FOOTER and top:
                c.complete = True
                return stop
            elif op == _OP_HEADER and top:
                c.profile = _Buf(data, body, stop).string()
            pos = stop
        return pos

    def chunk(self, b: _Buf, start: int, stop: int) -> None:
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
            self.c.issues.append(f"chunk at bytes {start}..{stop}: cannot decompress ({exc}); "
                                 "skipped")
            self.c.damaged.append((start, stop))
            return
        if len(data) != size or (crc and zlib.crc32(data) != crc):
            what = "size" if len(data) != size else "CRC"
            self.c.issues.append(f"chunk at bytes {start}..{stop}: {what} mismatch (damaged); "
                                 "skipped")
            self.c.damaged.append((start, stop))
            return
        try:
            self.records(memoryview(data), 0, len(data), top=False)
        except ScanError as exc:
            # keep what parsed before the damage inside the chunk
            self.c.issues.append(f"chunk at byte {start}: {exc} (inner offset {exc.offset}); "
                                 "rest of chunk skipped")


def _resync(data, pos: int, end: int) -> int | None:
    """The offset of the next top-level record after ``pos`` that checks out: a chunk whose
    CRC matches, or a schema or channel record of plausible size; None if there is none."""
    view = memoryview(data)
    p = pos + 1
    while True:
        cands = [x for x in (data.find(b"\x06", p, end), data.find(b"\x03", p, end),
                             data.find(b"\x04", p, end)) if x >= 0]
        if not cands:
            return None
        p = min(cands)
        if p + 9 <= end:
            (length,) = _U64.unpack_from(view, p + 1)
            stop = p + 9 + length
            if stop <= end and _plausible(view, data[p], p + 9, stop):
                return p
        p += 1


def _plausible(view, op: int, body: int, stop: int) -> bool:
    try:
        b = _Buf(view, body, stop)
        if op == _OP_CHUNK:
            b.u64()
            b.u64()
            size = b.u64()
            crc = b.u32()
            kind = b.string()
            n = b.u64()
            return bool(crc) and kind == "" and n == size == stop - b.pos and \
                zlib.crc32(view[b.pos:stop]) == crc
        if op == _OP_SCHEMA:
            b.u16()
            name = b.string()
            enc = b.string()
            b.raw(b.u32())
            return b.pos == stop and "/" in name and enc.startswith("ros2")
        b.u16()
        b.u16()
        topic = b.string()
        enc = b.string()
        b.string_map()
        return b.pos == stop and topic.startswith("/") and enc in ("cdr", "json")
    except ScanError:
        return False


def _check_summary(data, content: McapContent) -> None:
    """Verify the footer's summary CRC (when written)."""
    n = len(data)
    if n < 8 + 29 + 8 or data[-8:] != MAGIC or data[n - 37] != _OP_FOOTER:
        return
    f = n - 37
    summary_start = _U64.unpack_from(data, f + 9)[0]
    crc = _U32.unpack_from(data, f + 25)[0]
    if crc and 0 < summary_start <= f and zlib.crc32(data[summary_start:f + 25]) != crc:
        content.issues.append(f"summary CRC mismatch: the index at bytes {summary_start}..{n} "
                              "is damaged (the data section was read without it)")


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
    content = McapContent(path, size=len(data))
    scanner = _Scanner(content, topics)
    view = memoryview(data)
    end = len(data)
    if end >= 16 and data[-8:] == MAGIC:
        end -= 8  # closing magic
    pos = 8
    while True:
        try:
            scanner.records(view, pos, end, top=True)
            break
        except ScanError as exc:
            nxt = _resync(data, exc.offset, end)
            if nxt is None:
                content.cut_at = exc.offset
                content.issues.append(f"truncated: cut at byte {exc.offset} of {len(data)}: "
                                      f"{exc}; read everything before it")
                break
            content.damaged.append((exc.offset, nxt))
            content.issues.append(f"damaged at bytes {exc.offset}..{nxt}: {exc}; skipped to "
                                  "the next record that checks out")
            pos = nxt
    content.seen = scanner.order
    if not content.complete:
        if content.cut_at is None:
            content.cut_at = len(data)
        content.issues.append("no footer: the writer did not close the file (killed?)")
    elif data[-8:] != MAGIC:
        content.issues.append("the summary (index) after the data is cut: the data section "
                              "is complete; read without the index")
    else:
        _check_summary(data, content)
    # messages of channels never declared cannot be decoded
    orphans = [cid for cid in content.messages if cid not in content.channels]
    for cid in orphans:
        n = len(content.messages.pop(cid))
        content.issues.append(f"{n} messages on undeclared channel {cid}; skipped")
    return content
