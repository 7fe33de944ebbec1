"""Errors of the bag readers and writer: one line each, naming the bag (exit code 2)."""

from __future__ import annotations

from agility_sim.errors import AgilityError


class BagError(AgilityError):
    """A bag that cannot be used; the message names the path and what is wrong."""

    def __init__(self, path: object, problem: str) -> None:
        super().__init__(f"{path}: {problem}")
        self.path = str(path)


class NotABagError(BagError):
    """The path is not a rosbag2 directory or MCAP file (or is unreadable)."""


class TruncatedBagError(BagError):
    """The MCAP file ends early (the recorder was killed): read it with ``recover=True``."""


class UnknownTypeError(BagError):
    """The bag holds a message type whose definition is neither embedded nor known."""


class DamagedBagError(BagError):
    """Part of the bag fails its checks (a CRC): read the rest with ``recover=True``."""
