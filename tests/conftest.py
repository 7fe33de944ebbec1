"""Test-session setup: DDS isolation for every run of the suite.

Each pytest run gets its own ROS_DOMAIN_ID (unless one is set) and discovery is kept on
localhost, so concurrent runs on one machine never cross-talk. Child processes that the
tests start (graph nodes) inherit both.
"""

from __future__ import annotations

import os
import pathlib
import random

os.environ.setdefault("ROS_DOMAIN_ID", str(random.Random(os.getpid()).randint(1, 100)))
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
os.environ.setdefault("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")

ROOT = pathlib.Path(__file__).resolve().parents[1]
AGILITY = ROOT / "agility"
