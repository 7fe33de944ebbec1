"""rosbag2's ``metadata.yaml`` (format version 9, as Jazzy writes it) and the QoS entries.

custom_data values are written as single-line YAML strings (no folding), and the file is
read back and compared before it replaces an earlier one, so every value round-trips
exactly whatever characters it holds (an aircraft file's text with backslashes, quotes,
anchors or any comment length).
"""

from __future__ import annotations

import os
from pathlib import Path

import yaml

from agility_metrics.bag.errors import BagError

METADATA = "metadata.yaml"
_NO_WRAP = 2**31 - 1  #: YAML line width: never fold a scalar


def qos_entry(history: str, depth: int, reliability: str, durability: str,
              liveliness: str = "system_default") -> dict:
    """One offered QoS profile in rosbag2's v9 form (names lower case, e.g. 'keep_last');
    durations 0 = the default (unspecified)."""
    zero = {"sec": 0, "nsec": 0}
    return {"history": history, "depth": int(depth), "reliability": reliability,
            "durability": durability, "deadline": dict(zero), "lifespan": dict(zero),
            "liveliness": liveliness, "liveliness_lease_duration": dict(zero),
            "avoid_ros_namespace_conventions": False}


def dump_qos(profiles: list[dict]) -> str:
    """The profiles as the YAML text rosbag2 stores in MCAP channel metadata."""
    return yaml.safe_dump(list(profiles), sort_keys=False, width=_NO_WRAP).strip() \
        if profiles else "[]"


def _dump(doc: dict) -> str:
    return yaml.safe_dump(doc, sort_keys=False, default_flow_style=False, width=_NO_WRAP,
                          allow_unicode=False)


def write_metadata(bag: Path, file_name: str, topics: list, custom: dict[str, str],
                   distro: str) -> str:
    """Write ``bag/metadata.yaml`` for one storage file; return its text. ``topics`` are
    objects with name, msgtype, rihs01, qos, count, first and last (ns)."""
    used = [t for t in topics if t.count]
    start = min((t.first for t in used), default=0)
    end = max((t.last for t in used), default=0)
    total = sum(t.count for t in topics)
    info = {
        "version": 9,
        "storage_identifier": "mcap",
        "duration": {"nanoseconds": end - start},
        "starting_time": {"nanoseconds_since_epoch": start},
        "message_count": total,
        "topics_with_message_count": [
            {"topic_metadata": {"name": t.name, "type": t.msgtype,
                                "serialization_format": "cdr",
                                "offered_qos_profiles": list(t.qos),
                                "type_description_hash": t.rihs01},
             "message_count": t.count} for t in topics],
        "compression_format": "",
        "compression_mode": "",
        "relative_file_paths": [file_name],
        "files": [{"path": file_name, "starting_time": {"nanoseconds_since_epoch": start},
                   "duration": {"nanoseconds": end - start}, "message_count": total}],
        "custom_data": dict(custom),
        "ros_distro": distro,
    }
    doc = {"rosbag2_bagfile_information": info}
    text = _dump(doc)
    if yaml.safe_load(text) != doc:  # never write what would read back different
        raise BagError(bag, "metadata.yaml does not read back as written")
    _replace(bag / METADATA, text)
    return text


def _replace(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def read_metadata(bag: Path) -> dict:
    """The ``rosbag2_bagfile_information`` mapping (BagError if absent or unreadable)."""
    p = Path(bag) / METADATA
    try:
        doc = yaml.safe_load(p.read_text())
        info = doc["rosbag2_bagfile_information"]
        if not isinstance(info, dict):
            raise TypeError("not a mapping")
    except FileNotFoundError:
        raise BagError(bag, "no metadata.yaml") from None
    except Exception as exc:  # noqa: BLE001 - any YAML damage: one line
        raise BagError(bag, f"metadata.yaml unreadable ({type(exc).__name__})") from None
    return info


def update_custom_data(bag: Path, key: str, value: str) -> None:
    """Add one custom_data entry to a closed bag's metadata.yaml (atomic, checked)."""
    info = read_metadata(bag)
    info["custom_data"] = {**(info.get("custom_data") or {}), key: value}
    doc = {"rosbag2_bagfile_information": info}
    text = _dump(doc)
    if yaml.safe_load(text) != doc:
        raise BagError(bag, "metadata.yaml does not read back as written")
    _replace(Path(bag) / METADATA, text)
