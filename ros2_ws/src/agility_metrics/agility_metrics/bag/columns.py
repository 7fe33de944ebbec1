"""Columnar CDR decoding: message fields to numpy columns without per-message objects.

A ROS 2 message serialised as CDR has the same byte layout for every message whose
strings and sequences have the same lengths. The decoder walks the type definition over
one message to find the byte offset of every wanted field, checks in one vectorised pass
that the length prefixes of all messages of the same size agree, and then reads each
field of all of them at once with a strided numpy view. Messages that do not fit are
walked one by one; messages that cannot be decoded at all become NaN and are counted.

Type definitions come from a rosbags ``Typestore`` (``fielddefs``), which is filled from
the ``.msg``/IDL text embedded in the bag. Paths are dotted field names with optional
indices, e.g. ``header.stamp``, ``pose.position.x``, ``data[3]``. A path that names a
``builtin_interfaces/msg/Time`` or ``Duration`` yields seconds (float).
"""

from __future__ import annotations

import re
import struct
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from rosbags.interfaces import Nodetype

_PRIM: dict[str, tuple[int, str]] = {
    "bool": (1, "?"), "byte": (1, "u1"), "char": (1, "u1"), "octet": (1, "u1"),
    "int8": (1, "i1"), "uint8": (1, "u1"), "int16": (2, "i2"), "uint16": (2, "u2"),
    "int32": (4, "i4"), "uint32": (4, "u4"), "int64": (8, "i8"), "uint64": (8, "u8"),
    "float32": (4, "f4"), "float64": (8, "f8"),
}
_TIME_TYPES = ("builtin_interfaces/msg/Time", "builtin_interfaces/msg/Duration")
_INDEX = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)$")


class CdrError(Exception):
    """A message that does not match its type definition."""


@dataclass
class Layout:
    """Byte offsets of the leaf fields of one message."""

    size: int
    little: bool
    numbers: dict[str, tuple[int, str]] = field(default_factory=dict)  #: path -> (offset, dtype)
    strings: dict[str, tuple[int, int]] = field(default_factory=dict)  #: path -> (offset, length)
    checks: list[tuple[int, int]] = field(default_factory=list)  #: (offset, u32 value)


class _Walker:
    def __init__(self, fielddefs, data: bytes | memoryview) -> None:
        self.defs = fielddefs
        self.data = data
        if len(data) < 4:
            raise CdrError("message shorter than its CDR header")
        if data[1] not in (0, 1):
            raise CdrError(f"unsupported CDR encapsulation {bytes(data[:2]).hex()}")
        self.little = data[1] == 1
        self.u32 = struct.Struct("<I" if self.little else ">I")
        self.layout = Layout(len(data), self.little)
        self.pos = 4

    def align(self, n: int) -> None:
        r = (self.pos - 4) % n
        if r:
            self.pos += n - r

    def need(self, n: int) -> None:
        if self.pos + n > len(self.data):
            raise CdrError(f"message ends at byte {len(self.data)}, field needs {self.pos + n}")

    def count(self) -> int:
        self.align(4)
        self.need(4)
        (v,) = self.u32.unpack_from(self.data, self.pos)
        self.layout.checks.append((self.pos, v))
        self.pos += 4
        return v

    def node(self, desc, path: str) -> None:
        kind, spec = desc
        if kind == Nodetype.BASE:
            name = spec[0]
            if name == "string":
                n = self.count()
                self.need(n)
                self.layout.strings[path] = (self.pos, max(n - 1, 0))
                self.pos += n
            elif name in _PRIM:
                size, dt = _PRIM[name]
                self.align(size)
                self.need(size)
                self.layout.numbers[path] = (self.pos, dt)
                self.pos += size
            else:
                raise CdrError(f"unsupported primitive {name!r} at {path}")
        elif kind == Nodetype.NAME:
            self.struct(spec, path)
        elif kind == Nodetype.ARRAY:
            sub, n = spec
            for i in range(n):
                self.node(sub, f"{path}[{i}]")
        elif kind == Nodetype.SEQUENCE:
            sub, _ = spec
            n = self.count()
            if n > len(self.data):
                raise CdrError(f"sequence {path} claims {n} elements")
            for i in range(n):
                self.node(sub, f"{path}[{i}]")
        else:
            raise CdrError(f"unsupported field kind {kind!r} at {path}")

    def struct(self, typename: str, prefix: str) -> None:
        try:
            _, fields = self.defs[typename]
        except KeyError:
            raise CdrError(f"unknown type {typename}") from None
        if not fields:  # an empty message carries one placeholder byte
            self.need(1)
            self.pos += 1
            return
        for name, desc in fields:
            self.node(desc, f"{prefix}.{name}" if prefix else name)


def layout_of(fielddefs, typename: str, data: bytes | memoryview) -> Layout:
    """The leaf offsets of message ``data`` of type ``typename``; CdrError if malformed."""
    w = _Walker(fielddefs, data)
    w.struct(typename, "")
    return w.layout


def resolve(fielddefs, typename: str, path: str) -> str | None:
    """What ``path`` names in ``typename``: "number", "time", "string", or None (no such leaf).

    Indices into sequences are accepted whatever their length (a message may lack them).
    """
    t = typename
    desc = None
    for part in path.split("."):
        m = _INDEX.match(part)
        if t is None or not m or t not in fielddefs:
            return None
        desc = dict(fielddefs[t][1]).get(m.group(1))
        if desc is None:
            return None
        for _ in re.findall(r"\[\d+\]", m.group(2)):
            if desc[0] not in (Nodetype.ARRAY, Nodetype.SEQUENCE):
                return None
            desc = desc[1][0]
        t = desc[1] if desc[0] == Nodetype.NAME else None
    if desc is None:
        return None
    if desc[0] == Nodetype.NAME:
        return "time" if desc[1] in _TIME_TYPES else None
    if desc[0] != Nodetype.BASE:
        return None
    name = desc[1][0]
    if name == "string":
        return "string"
    return "number" if name in _PRIM else None


def field_kinds(fielddefs, typename: str, prefix: str = "", depth: int = 0) -> dict[str, str]:
    """Flattened leaf paths of a type (sequences shown as ``name[]``) -> primitive name."""
    out: dict[str, str] = {}
    if depth > 16 or typename not in fielddefs:
        return out
    for name, desc in fielddefs[typename][1]:
        path = f"{prefix}.{name}" if prefix else name
        suffix = ""
        while desc[0] in (Nodetype.ARRAY, Nodetype.SEQUENCE):
            suffix += "[]"
            desc = desc[1][0]
        if desc[0] == Nodetype.NAME:
            out.update(field_kinds(fielddefs, desc[1], path + suffix, depth + 1))
        else:
            out[path + suffix] = desc[1][0]
    return out


@dataclass
class Columns:
    """Decoded columns of one topic: numbers as float64 (NaN = not decoded), strings as lists."""

    numbers: dict[str, np.ndarray]
    strings: dict[str, list[str]]
    failed: int  #: messages that could not be decoded
    missing: list[str]  #: requested paths that the type does not have


def _stack(raws: Sequence[bytes], idx: np.ndarray, size: int) -> np.ndarray:
    buf = b"".join(raws[i] for i in idx)
    return np.frombuffer(buf, dtype=np.uint8).reshape(len(idx), size)


_MAX_GROUPS = 64  #: layouts tried vectorised before falling back to message-by-message


def decode_columns(fielddefs, typename: str, raws: Sequence[bytes], numbers: Sequence[str],
                   strings: Sequence[str] = ()) -> Columns:
    """Decode the fields ``numbers`` (float64) and ``strings`` of every message in ``raws``."""
    n = len(raws)
    kinds = {p: resolve(fielddefs, typename, p) for p in (*numbers, *strings)}
    missing = sorted(p for p in numbers if kinds[p] not in ("number", "time"))
    missing += sorted(p for p in strings if kinds[p] != "string")
    leaves: dict[str, tuple[str, ...]] = {
        p: ((f"{p}.sec", f"{p}.nanosec") if kinds[p] == "time" else (p,))
        for p in numbers if kinds[p] in ("number", "time")}
    strs = [p for p in strings if kinds[p] == "string"]
    num = {p: np.full(n, np.nan) for p in numbers}
    txt: dict[str, list[str]] = {p: [""] * n for p in strings}
    failed = 0
    lengths = np.fromiter((len(r) for r in raws), dtype=np.int64, count=n)
    pending = np.arange(n)
    groups = 0
    while pending.size and groups < _MAX_GROUPS:
        first = int(pending[0])
        try:
            lay = layout_of(fielddefs, typename, raws[first])
        except CdrError:
            failed += 1
            pending = pending[1:]
            continue
        groups += 1
        group = pending[lengths[pending] == lay.size]
        mat = _stack(raws, group, lay.size)
        ok = mat[:, 1] == mat[0, 1]
        u32 = "<u4" if lay.little else ">u4"
        for off, val in lay.checks:
            ok &= mat[:, off:off + 4].copy().view(u32)[:, 0] == val
        good, rows = group[ok], mat[ok]
        end = "<" if lay.little else ">"
        for p, parts in leaves.items():
            if not all(leaf in lay.numbers for leaf in parts):
                continue  # e.g. an index beyond this layout's sequence length
            cols = []
            for leaf in parts:
                off, dt = lay.numbers[leaf]
                size = np.dtype(dt).itemsize
                raw = np.ascontiguousarray(rows[:, off:off + size])
                cols.append(raw.view(end + dt if size > 1 else dt)[:, 0].astype(np.float64))
            num[p][good] = cols[0] if len(cols) == 1 else cols[0] + cols[1] * 1e-9
        for p in strs:
            if p in lay.strings:
                off, ln = lay.strings[p]
                for k, i in enumerate(good):
                    txt[p][i] = bytes(rows[k, off:off + ln]).decode("utf-8", errors="replace")
        done = np.zeros(n, dtype=bool)
        done[good] = True
        done[first] = True
        pending = pending[~done[pending]]
    for i in pending:  # many distinct layouts: walk each message
        try:
            lay = layout_of(fielddefs, typename, raws[i])
        except CdrError:
            failed += 1
            continue
        end = "<" if lay.little else ">"
        for p, parts in leaves.items():
            if all(leaf in lay.numbers for leaf in parts):
                vals = [np.frombuffer(raws[i], dtype=end + lay.numbers[leaf][1], count=1,
                                      offset=lay.numbers[leaf][0])[0] for leaf in parts]
                num[p][i] = float(vals[0]) + (float(vals[1]) * 1e-9 if len(vals) > 1 else 0.0)
        for p in strs:
            if p in lay.strings:
                off, ln = lay.strings[p]
                txt[p][i] = raws[i][off:off + ln].decode("utf-8", errors="replace")
    return Columns(num, txt, failed, missing)
