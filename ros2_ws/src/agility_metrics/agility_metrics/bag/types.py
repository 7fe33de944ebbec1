"""The rosbags typestore of the graph: ROS 2 Jazzy standard types plus agility_msgs,
registered from the .msg text (installed share directory, or the source tree)."""

from __future__ import annotations

import functools
import pathlib

from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosbags.typesys.store import Typestore

AGILITY_MSGS = ("AircraftState", "PilotCommand", "ManeuverEvent", "AgilityMetric",
                "AgilityMetricArray")


def msg_dir() -> pathlib.Path:
    """Where the agility_msgs .msg files are: the ament share dir, else the source tree."""
    try:
        from ament_index_python.packages import get_package_share_directory

        d = pathlib.Path(get_package_share_directory("agility_msgs")) / "msg"
        if d.is_dir():
            return d
    except Exception:  # noqa: BLE001 - no ROS environment: fall back to the sources
        pass
    return pathlib.Path(__file__).resolve().parents[3] / "agility_msgs" / "msg"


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


SEP = "=" * 80 + "\n"


def msgdef(msgtype: str) -> tuple[str, str]:
    """(definition, RIHS01 hash) to embed for ``msgtype``: the rosbag2 concatenated format,
    with the original .msg text (comments and units included) for the agility types."""
    store = typestore()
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
