"""The bag stack: rosbag2 bags (MCAP storage, CDR) of graph runs, ROS-free.

One writer (:mod:`writer`, with :mod:`metadata`), one salvage reader underneath every
reader (:mod:`storage` over the MCAP scanner :mod:`scan`), the fast columnar CDR decode
(:mod:`columns`), messages in recorded order decoded on demand (:mod:`reader`), runs
(:mod:`runs`) and one typestore (:mod:`typestore`). The recorder, the player, ``replay``,
``reduce`` and the study all use these.

The message definitions are embedded in every bag (MCAP schema records), so any reader with
no ROS install (rosbags, the mcap library, Foxglove) can decode them.
"""

from agility_metrics.bag.errors import (
    BagError,
    DamagedBagError,
    NotABagError,
    TruncatedBagError,
    UnknownTypeError,
)
from agility_metrics.bag.reader import Bag, BagMessage, open_bag
from agility_metrics.bag.runs import ManeuverRecord, read_run, write_run
from agility_metrics.bag.storage import BagContent, read_bag
from agility_metrics.bag.writer import BagWriter

__all__ = ["Bag", "BagContent", "BagError", "BagMessage", "BagWriter", "DamagedBagError",
           "ManeuverRecord", "NotABagError", "TruncatedBagError", "UnknownTypeError",
           "open_bag", "read_bag", "read_run", "write_run"]
