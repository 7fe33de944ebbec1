"""rosbag2 (MCAP, CDR) bags of graph runs: a crash-tolerant writer and ROS-free readers.

The message definitions are embedded in every bag (MCAP schema records), so any reader with
no ROS install (rosbags, the mcap library, Foxglove) can decode them.
"""

from agility_metrics.bag.errors import BagError, NotABagError, TruncatedBagError, UnknownTypeError
from agility_metrics.bag.reader import Bag, BagMessage, ManeuverRecord, open_bag, read_run
from agility_metrics.bag.writer import BagWriter

__all__ = ["Bag", "BagError", "BagMessage", "BagWriter", "ManeuverRecord", "NotABagError",
           "TruncatedBagError", "UnknownTypeError", "open_bag", "read_run"]
