"""Bags read by other libraries than this project's bag stack: rosbags (AnyReader, the
types from the embedded definitions) and the mcap library (its ROS 2 decoder)."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def states_rosbags(bag: Path) -> list:
    """The AircraftState messages of a bag, by rosbags."""
    from rosbags.highlevel import AnyReader

    with AnyReader([bag]) as r:
        conns = [c for c in r.connections if c.topic == "/agility/state"]
        return [r.deserialize(raw, c.msgtype) for c, _, raw in r.messages(connections=conns)]


def states_mcap(bag: Path) -> list:
    """The AircraftState messages of a bag, by the mcap library."""
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    with next(bag.glob("*.mcap")).open("rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        return [m for _, _, _, m in reader.iter_decoded_messages(topics=["/agility/state"],
                                                                 log_time_order=False)]


def history_of(states, index: int) -> dict:
    """Maneuver ``index``'s history (Outputs channels) of decoded AircraftState messages."""
    from agility_sim.events import as_flown
    from agility_sim.sim import Outputs

    mine = as_flown([s for s in states if s.maneuver_index == index])
    return {f: np.array([getattr(s, f) for s in mine],
                        dtype=np.uint32 if f == "flags" else np.float64)
            for f in Outputs._fields}
