"""CDR bytes of flat messages, laid out from their own definitions.

A ROS 2 message travels (and is recorded) as CDR: a 4-byte encapsulation header (plain
CDR, little endian), then the fields in order, each aligned to its size counted from the
end of that header; a string is a uint32 length (with its NUL) and the bytes. rclpy turns
a message object into those bytes, and back, field by field in Python and C: for the
lockstep loop's messages that costs tens of microseconds each way, more than a step of the
core. :class:`FlatCodec` packs and unpacks them with one ``struct`` call instead.

Flat means primitive fields, strings and nested messages of those (no arrays or
sequences): AircraftState, PilotCommand, rosgraph_msgs/Clock, geometry_msgs/PoseStamped.
The layout is computed from the message class's ``get_fields_and_field_types()``, so it
follows the definition; the bytes equal rclpy's except the alignment padding, which is
zero here (rclpy leaves it uninitialised). ``tests/graph/test_graph_convert.py`` checks
both directions against rclpy's serialisation.
"""

from __future__ import annotations

import importlib
import struct
from collections.abc import Sequence

#: CDR little-endian encapsulation (the only representation the graph writes)
ENCAPSULATION = b"\x00\x01\x00\x00"
#: rosidl field type -> struct code (size = alignment)
PRIMITIVES = {"boolean": "?", "octet": "B", "char": "B", "uint8": "B", "int8": "b",
              "int16": "h", "uint16": "H", "int32": "i", "uint32": "I", "int64": "q",
              "uint64": "Q", "float": "f", "double": "d"}


def flat_fields(msg_class, prefix: str = "") -> list[tuple[str, str]]:
    """The (dotted name, rosidl type) of every primitive or string field, in wire order.
    TypeError for a field that is neither (arrays, sequences, bounded strings)."""
    out: list[tuple[str, str]] = []
    for name, typ in msg_class.get_fields_and_field_types().items():
        if typ in PRIMITIVES or typ == "string":
            out.append((prefix + name, typ))
        elif typ.count("/") == 1 and not any(c in typ for c in "<[]"):
            pkg, cls = typ.split("/")
            nested = getattr(importlib.import_module(f"{pkg}.msg"), cls)
            out += flat_fields(nested, f"{prefix}{name}.")
        else:
            raise TypeError(f"{msg_class.__name__}.{prefix}{name}: type {typ!r} is not "
                            "flat (primitives, strings and nested messages only)")
    return out


def _segment_format(types: Sequence[str], start: int) -> tuple[str, int]:
    """struct format (padding as 'x') of primitive ``types`` from wire offset ``start``
    (counted after the encapsulation header); (format, end offset)."""
    fmt, offset = "", start
    for typ in types:
        code = PRIMITIVES[typ]
        size = struct.calcsize(code)
        pad = -offset % size
        fmt += "x" * pad + code
        offset += pad + size
    return fmt, offset


class FlatCodec:
    """Pack and unpack one flat message type (see the module docstring).

    ``names`` are the numeric fields (dotted), ``string_names`` the strings, each in wire
    order; values are passed and returned in those orders."""

    def __init__(self, msg_class) -> None:
        self.msg_class = msg_class
        fields = flat_fields(msg_class)
        self.names = tuple(n for n, t in fields if t != "string")
        self.string_names = tuple(n for n, t in fields if t == "string")
        # runs of primitives between the strings
        self._runs: list[list[str]] = [[]]
        for _, t in fields:
            if t == "string":
                self._runs.append([])
            else:
                self._runs[-1].append(t)
        self._packers: dict[tuple[bytes, ...], tuple[struct.Struct, list[int]]] = {}
        self._unpackers: dict[tuple[int, int], tuple[struct.Struct, int]] = {}

    # -- encoding --------------------------------------------------------------------------
    def packer(self, strings: Sequence[str] = ()) -> struct.Struct:
        """The Struct of this type with the given strings: its ``pack`` takes the numeric
        values in ``names`` order (see :meth:`pack`)."""
        return self._packer(tuple(s.encode() + b"\x00" for s in strings))[0]

    def _packer(self, strings: tuple[bytes, ...]) -> tuple[struct.Struct, list[int]]:
        got = self._packers.get(strings)
        if got is not None:
            return got
        if len(strings) != len(self.string_names):
            raise ValueError(f"{self.msg_class.__name__}: {len(self.string_names)} strings "
                             f"({', '.join(self.string_names)}), got {len(strings)}")
        fmt, offset = "<4s", 0
        for k, run in enumerate(self._runs):
            f, offset = _segment_format(run, offset)
            fmt += f
            if k < len(strings):
                pad = -offset % 4
                fmt += "x" * pad + f"I{len(strings[k])}s"
                offset += pad + 4 + len(strings[k])
        # where the strings' (length, bytes) go among the numeric values
        slots, at = [], 0
        for k, run in enumerate(self._runs[:-1]):
            at += len(run)
            slots.append(at + 2 * k)
        got = (struct.Struct(fmt), slots)
        self._packers[strings] = got
        return got

    def pack(self, values: Sequence, strings: Sequence[str] = ()) -> bytes:
        """The CDR bytes of a message with these numeric values and strings."""
        encoded = tuple(x.encode() + b"\x00" for x in strings)
        s, slots = self._packer(encoded)
        args = list(values)
        for at, b in zip(slots, encoded, strict=True):  # in order: the slots count earlier ones
            args[at:at] = [len(b), b]
        return s.pack(ENCAPSULATION, *args)

    def fixed(self, strings: Sequence[str] = ()):
        """A function of the numeric values (in ``names`` order) that gives the CDR bytes
        of a message with these fixed strings: the quick path for a publisher whose
        strings never change (a header's frame_id)."""
        encoded = tuple(x.encode() + b"\x00" for x in strings)
        s, slots = self._packer(encoded)
        pack = s.pack
        if not slots:
            return lambda *values: pack(ENCAPSULATION, *values)
        if len(slots) == 1:
            at, b = slots[0], encoded[0]
            n = len(b)
            return lambda *values: pack(ENCAPSULATION, *values[:at], n, b, *values[at:])
        return lambda *values: self.pack(values, strings)

    # -- decoding --------------------------------------------------------------------------
    def unpack(self, raw: bytes) -> tuple[tuple, tuple[str, ...]]:
        """(numeric values in ``names`` order, strings) of CDR bytes. ValueError when the
        bytes are not little-endian CDR of this type's length."""
        if raw[:2] != ENCAPSULATION[:2]:
            raise ValueError(f"{self.msg_class.__name__}: not little-endian CDR "
                             f"(encapsulation {bytes(raw[:4]).hex()})")
        values: tuple = ()
        strings: list[str] = []
        offset = 0  # after the encapsulation header
        try:
            for k, run in enumerate(self._runs):
                key = (k, offset % 8)
                got = self._unpackers.get(key)
                if got is None:
                    fmt, end = _segment_format(run, offset)
                    got = self._unpackers[key] = (struct.Struct("<" + fmt), end - offset)
                s, size = got
                values += s.unpack_from(raw, 4 + offset)
                offset += size
                if k < len(self.string_names):
                    offset += -offset % 4
                    (n,) = struct.unpack_from("<I", raw, 4 + offset)
                    strings.append(bytes(raw[8 + offset:8 + offset + n - 1]).decode())
                    offset += 4 + n
        except struct.error as exc:
            raise ValueError(f"{self.msg_class.__name__}: {len(raw)} bytes is too short "
                             f"({exc})") from None
        return values, tuple(strings)
