"""Test-session setup: DDS isolation for every run of the suite, and its split over
pytest-xdist workers.

Each pytest process gets a ROS_DOMAIN_ID of its own (unless the user set one): a private
domain leased as the launcher leases one (a lock held for the session), so neither another
test session, nor another xdist worker of this one, nor a graph run that a test starts
can share it. Discovery is kept on localhost. Child processes that the tests start (graph
nodes) inherit both.

With ``-n N --dist loadscope`` (``make test``) the tests of one module stay on one worker,
so a module's fixtures are built once; a session-wide expensive fixture (the card run of
``support.graph``) is used by one module only.
"""

from __future__ import annotations

import os
import pathlib

from agility_graph.launcher.domains import lease

ROOT = pathlib.Path(__file__).resolve().parents[1]
AGILITY = ROOT / "agility"

#: the domain this process leased (kept locked for the session), if it chose one
_SUITE = "AGILITY_TEST_SUITE_DOMAIN"
if "ROS_DOMAIN_ID" not in os.environ or os.environ.get(_SUITE) == os.environ["ROS_DOMAIN_ID"]:
    # unset, or inherited from the xdist controller: this process's own
    DOMAIN_LEASE = lease()
    os.environ["ROS_DOMAIN_ID"] = os.environ[_SUITE] = str(DOMAIN_LEASE.domain_id)
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
os.environ.setdefault("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")

