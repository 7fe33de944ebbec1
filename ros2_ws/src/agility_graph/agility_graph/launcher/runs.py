"""Graph runs: the node specifications of a flight (:func:`card_graph`) or a replay, the
run's names (bag, log directory, software version), and the two entry points,
:func:`run_card` and :func:`replay`, which hand the specs to the supervisor."""

from __future__ import annotations

import datetime
import os
import subprocess
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path

from agility_metrics import __version__
from agility_metrics.bag import open_bag, read_run
from agility_sim.card import CardEntry, encode_entry

from agility_graph.launcher.supervisor import Graph, GraphResult, LaunchError
from agility_graph.launcher.topology import (
    METRIC_FAMILIES,
    REALTIME_FIFO_PRIORITY,
    REALTIME_NICENESS,
    NodeSpec,
)
from agility_graph.qos import METRIC, METRICS, RECORDED


def software_version() -> str:
    """agility version, plus the git commit when run from a checkout."""
    v = f"agility {__version__}"
    root = os.environ.get("AGILITY_ROOT")
    if root:
        try:
            sha = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"],
                                 capture_output=True, text=True, timeout=5).stdout.strip()
            if sha:
                v += f" (git {sha})"
        except (OSError, subprocess.SubprocessError):
            pass
    return v



def utc_stamp() -> str:
    """The UTC time to the microsecond, for names (e.g. 20261218T003553.123456Z)."""
    return datetime.datetime.now(datetime.UTC).strftime("%Y%m%dT%H%M%S.%fZ")


def project_root() -> Path:
    return Path(os.environ.get("AGILITY_ROOT") or os.getcwd())


def default_bag(name: str) -> Path:
    """A bag name no other run picks: the time to the microsecond and this process's id."""
    return project_root() / "bags" / f"{name}-{utc_stamp()}-{os.getpid()}"


def claim_log_dir(bag: Path | None) -> Path:
    """The run's own log directory, created here: ``<bag>.log`` beside the bag (created
    atomically, so two runs given the same bag cannot both start), else a new temporary
    one. LaunchError (one line) if the bag or its log directory is taken."""
    if bag is None:
        return Path(tempfile.mkdtemp(prefix="agility-graph-"))
    log = bag.parent / f"{bag.name}.log"
    if bag.exists():
        raise LaunchError(f"{bag}: exists already; give a new bag directory")
    try:
        bag.parent.mkdir(parents=True, exist_ok=True)
        log.mkdir()
    except FileExistsError:
        raise LaunchError(f"{bag}: taken by another run (its log directory {log} exists); "
                          "give a new bag directory") from None
    except OSError as exc:
        raise LaunchError(f"{bag}: cannot create {exc.filename or log}: {exc.strerror}"
                          ) from None
    return log


def metric_specs(families: Sequence[str], respawn: bool = False,
                 herbst_period_s: float = 0.1) -> list[NodeSpec]:
    out = []
    for f in families:
        params = {"family": f}
        if f == "herbst":
            params["herbst_period_s"] = herbst_period_s
        out.append(NodeSpec.of("agility_graph", "metric", params, name=f"metric_{f}",
                               respawn=respawn))
    return out


def card_graph(card: Sequence[CardEntry], aircraft: str, bag: Path | None, dt_s: float = 0.01,
               realtime: bool = False, families: Sequence[str] = METRIC_FAMILIES,
               respawn_metrics: bool = False, record: bool = True,
               extra_fd_params: dict | None = None) -> list[NodeSpec]:
    """The node specs of a graph that flies ``card``."""
    entries = [encode_entry(e) for e in card]
    # in real time the pilot loop gets the CPU first when the two cores are contended
    nice = ({"fifo_priority": REALTIME_FIFO_PRIORITY, "niceness": REALTIME_NICENESS}
            if realtime else {})
    fd = {"aircraft": aircraft, "maneuvers": entries, "dt_s": float(dt_s),
          "mode": "realtime" if realtime else "lockstep",
          "software_version": software_version(), **nice, **(extra_fd_params or {})}
    specs = [NodeSpec.of("agility_graph", "flight_dynamics", fd),
             NodeSpec.of("agility_graph", "maneuver_script",
                         {"maneuvers": entries, "dt_s": float(dt_s), **nice})]
    specs += metric_specs(families, respawn_metrics)
    if record:
        specs.append(NodeSpec.of("agility_graph", "recorder", {"bag": str(bag)}))
    return specs


def run_card(card: Sequence[CardEntry], aircraft: str = "f99a", bag: Path | str | None = None,
             dt_s: float = 0.01, realtime: bool = False,
             families: Sequence[str] = METRIC_FAMILIES, respawn_metrics: bool = False,
             record: bool = True, quiet: bool = True, log_dir: Path | None = None,
             on_event=None, on_metrics=None, graph_hook: Callable[[Graph], None] | None = None,
             extra_fd_params: dict | None = None, domain_id: int | None = None) -> GraphResult:
    """Fly a card through the graph; record it to ``bag`` (a new directory).

    ``aircraft`` is a bundled name or a YAML path (the nodes load it themselves). The run
    gets a private ROS domain, or joins ``domain_id`` on purpose.
    """
    bag = Path(bag) if bag is not None else (default_bag(card[0].name) if record else None)
    if log_dir is None:
        log_dir = claim_log_dir(bag if record else None)
    elif record and bag.exists():
        raise LaunchError(f"{bag}: exists already; give a new bag directory")
    if Path(aircraft).suffix:
        aircraft = str(Path(aircraft).resolve())
    specs = card_graph(card, aircraft, bag, dt_s, realtime, families, respawn_metrics, record,
                       extra_fd_params)
    g = Graph(specs, len(card), log_dir, bag if record else None, quiet, on_event, on_metrics,
              domain_id=domain_id)
    if graph_hook:
        graph_hook(g)
    return g.run()


def replayable(b) -> int:
    """How many maneuvers a replay of bag ``b`` plays: the finished ones, and of a bag read
    with recovery also the one it was cut in (the player ends it where the bag ends)."""
    runs = read_run(b)
    if b.recovered:
        return sum(1 for r in runs if len(r.history["time_s"]))
    return sum(1 for r in runs if r.end_step >= 0)


def replay(bag: Path | str, rate: float = 0.0, recover: bool = False,
           families: Sequence[str] = METRIC_FAMILIES, n_maneuvers: int | None = None,
           quiet: bool = True, log_dir: Path | None = None, on_metrics=None,
           domain_id: int | None = None) -> GraphResult:
    """Replay a bag with the player and recompute its metrics with the metric nodes."""
    bag = Path(bag).resolve()
    b = open_bag(bag, recover=recover)
    if n_maneuvers is None:
        n_maneuvers = replayable(b)
    skip = [METRIC.name, METRICS.name]
    pubs = [t for t in b.topics if t not in skip and t in {x.name for x in RECORDED}]
    player = NodeSpec.of("agility_graph", "player",
                         {"bag": str(bag), "rate": float(rate), "recover": bool(recover),
                          "skip_topics": skip}, pubs=pubs)
    specs = [player, *metric_specs(families)]
    g = Graph(specs, n_maneuvers, log_dir or claim_log_dir(None), None, quiet, None, on_metrics,
              domain_id=domain_id)
    return g.run()
