"""The project's launcher: starts the graph as separate processes from the installed
executables (``install/<pkg>/lib/<pkg>/<exe>``, what ``ros2 run`` runs), waits for
discovery, releases the card's maneuvers one at a time, collects the live metrics, and
shuts every process down in order (producers first, so the recorder gets everything, then
the recorder), also on Ctrl-C, SIGTERM and when a node crashes.

Discovery: every node gets, as parameters, how many peers each of its publishers and
subscriptions must match (computed from the graph's composition, :data:`TOPOLOGY`). A node
that has matched them reports ready on the latched ``/agility/ready``; once all are ready
the launcher publishes maneuver *i* on the latched ``/agility/go``. It releases the next
maneuver once the metric nodes have published the previous one's AgilityMetricArray; a
respawned metric node must be ready again first (it resumes with the next maneuver).

Every run gets a ROS domain of its own, with discovery on this host only, so concurrent
runs never see each other; ``domain_id`` joins a given domain on purpose.

Modules, one job each: :mod:`topology` (what the graph is made of), :mod:`domains` (which
ROS domain a run uses), :mod:`supervisor` (the processes and the launcher's node),
:mod:`runs` (the graphs of a flight and of a replay).
"""

from agility_graph.launcher.domains import DomainError, check_environment, parse_domain_id
from agility_graph.launcher.runs import (
    card_graph,
    claim_log_dir,
    default_bag,
    metric_specs,
    project_root,
    replay,
    replayable,
    run_card,
    software_version,
    utc_stamp,
)
from agility_graph.launcher.supervisor import (
    FASTDDS_PROFILE,
    Graph,
    GraphResult,
    LaunchError,
    executable,
)
from agility_graph.launcher.topology import METRIC_FAMILIES, TOPOLOGY, NodeSpec, expected_counts

__all__ = ["FASTDDS_PROFILE", "METRIC_FAMILIES", "TOPOLOGY", "DomainError", "Graph",
           "GraphResult", "LaunchError", "NodeSpec", "card_graph", "check_environment",
           "claim_log_dir", "default_bag", "executable", "expected_counts", "metric_specs",
           "parse_domain_id", "project_root", "replay", "replayable", "run_card",
           "software_version", "utc_stamp"]
