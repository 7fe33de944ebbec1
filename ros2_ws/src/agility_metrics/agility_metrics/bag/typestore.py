"""The one typestore of the bag stack: ROS 2 Jazzy's standard types plus agility_msgs,
registered from the .msg text of the installed agility_msgs package (its share directory,
found through the ament index), and the registration of the definitions a bag embeds
(``ros2msg`` or ``ros2idl``)."""

from __future__ import annotations

import functools
import os
import pathlib

from agility_sim.errors import AgilityError
from ament_index_python.packages import PackageNotFoundError, get_package_share_directory
from rosbags.interfaces import Nodetype
from rosbags.typesys import Stores, get_types_from_idl, get_types_from_msg, get_typestore
from rosbags.typesys.store import Typestore

AGILITY_MSGS = ("AircraftState", "PilotCommand", "ManeuverEvent", "AgilityMetric",
                "AgilityMetricArray")
SEP = "=" * 80 + "\n"
#: types whose first field is a time stamp (directly, or as a std_msgs/Header)
_STAMP_TYPES = ("builtin_interfaces/msg/Time", "std_msgs/msg/Header")


class MessagesNotInstalledError(AgilityError):
    """The agility_msgs package (its .msg files) is not installed where the ament index
    looks (``AMENT_PREFIX_PATH``)."""


def msg_dir() -> pathlib.Path:
    """The installed agility_msgs package's ``share/agility_msgs/msg`` directory, found
    through the ament index (MessagesNotInstalledError if it is not there)."""
    try:
        d = pathlib.Path(get_package_share_directory("agility_msgs")) / "msg"
    except (PackageNotFoundError, OSError):  # OSError: AMENT_PREFIX_PATH not set
        prefix = os.environ.get("AMENT_PREFIX_PATH")
        where = f"not found in AMENT_PREFIX_PATH={prefix}" if prefix else \
            "AMENT_PREFIX_PATH is not set"
        raise MessagesNotInstalledError(
            f"the agility_msgs package is not installed ({where}); build the workspace "
            "('make setup') and run through it ('./agility', 'tools/env.sh')"
        ) from None
    missing = [n for n in AGILITY_MSGS if not (d / f"{n}.msg").is_file()]
    if missing:
        raise MessagesNotInstalledError(f"{d}: no {', '.join(n + '.msg' for n in missing)} "
                                        "(an incomplete agility_msgs install); run 'make "
                                        "setup'")
    return d


@functools.lru_cache(maxsize=1)
def typestore() -> Typestore:
    """Jazzy's standard types plus the agility messages."""
    store = get_typestore(Stores.ROS2_JAZZY)
    d = msg_dir()
    types = {}
    for name in AGILITY_MSGS:
        types.update(get_types_from_msg((d / f"{name}.msg").read_text(),
                                        f"agility_msgs/msg/{name}"))
    store.register(types)
    return store


def standard_store() -> Typestore:
    """A fresh store with Jazzy's standard types only (bags register their own into it)."""
    return get_typestore(Stores.ROS2_JAZZY)


def parse_definition(name: str, encoding: str, text: str) -> dict:
    """The types of one embedded definition (rosbag2's concatenated ros2msg or ros2idl)."""
    if encoding in ("ros2msg", "msg"):
        return get_types_from_msg(text, name)
    parsed: dict = {}
    parts = text.split(SEP)[1:] if text.startswith(SEP + "IDL: ") else [text]
    for part in parts:
        parsed.update(get_types_from_idl(part.split("\n", 1)[1]
                                         if part.startswith("IDL: ") else part))
    return parsed


def missing_type(fielddefs, typename: str, depth: int = 0) -> str | None:
    """The first type ``typename`` needs (itself or nested) that is not defined, or None."""
    if typename not in fielddefs:
        return typename
    if depth > 16:
        return None
    for _, desc in fielddefs[typename][1]:
        while desc[0] in (Nodetype.ARRAY, Nodetype.SEQUENCE):
            desc = desc[1][0]
        if desc[0] == Nodetype.NAME:
            miss = missing_type(fielddefs, desc[1], depth + 1)
            if miss:
                return miss
    return None


def leading_stamp(fielddefs, typename: str) -> bool:
    """True if the type's first field is a stamp (Time, or a Header): its CDR bytes 4..12
    are then (int32 sec, uint32 nanosec) of that stamp."""
    fields = fielddefs.get(typename, (None, []))[1]
    if not fields:
        return typename == "builtin_interfaces/msg/Time"
    desc = fields[0][1]
    return desc[0] == Nodetype.NAME and desc[1] in _STAMP_TYPES


def stamp_ns(raw: bytes) -> int:
    """The leading stamp of a CDR message (see :func:`leading_stamp`) in nanoseconds."""
    order = "little" if raw[1] == 1 else "big"
    sec = int.from_bytes(raw[4:8], order, signed=True)
    return sec * 1_000_000_000 + int.from_bytes(raw[8:12], order)


def msgdef(msgtype: str, store: Typestore | None = None) -> tuple[str, str]:
    """(definition, RIHS01 hash) to embed for ``msgtype`` (from ``store``, default the
    project's): the rosbag2 concatenated format, with the original .msg text (comments and
    units included) for the agility types."""
    store = store or typestore()
    generated, _ = store.generate_msgdef(msgtype, ros_version=2)
    parts = generated.split(SEP)
    d = msg_dir()

    def original(name: str, text: str) -> str:
        pkg, _, short = name.rpartition("/")
        if pkg.startswith("agility_msgs") and short in AGILITY_MSGS:
            return (d / f"{short}.msg").read_text().rstrip("\n") + "\n"
        return text

    out = [original(msgtype, parts[0])]
    for part in parts[1:]:
        head, _, body = part.partition("\n")
        out.append(f"{head}\n{original(head.removeprefix('MSG: '), body)}")
    return SEP.join(out), store.hash_rihs01(msgtype)
