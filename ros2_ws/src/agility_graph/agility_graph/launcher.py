"""The project's launcher: starts the graph as separate processes from the installed
executables (``install/<pkg>/lib/<pkg>/<exe>``, what ``ros2 run`` runs), waits for
discovery, releases the card's maneuvers one at a time, collects the live metrics, and
shuts every process down in order (producers first, so the recorder gets everything, then
the recorder), also on Ctrl-C and when a node crashes.

Discovery: every node gets, as parameters, how many peers each of its publishers and
subscriptions must match (computed here from the graph's composition, :data:`TOPOLOGY`).
A node that has matched them reports ready on the latched ``/agility/ready``; once all are
ready the launcher publishes maneuver *i* on the latched ``/agility/go``. It releases the next
maneuver once the metric nodes have published the previous one's AgilityMetricArray; a
respawned metric node must be ready again first (it resumes with the next maneuver).

Children inherit the environment, hence ROS_DOMAIN_ID and ROS_AUTOMATIC_DISCOVERY_RANGE:
concurrent graphs need distinct domains.
"""

from __future__ import annotations

import datetime
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import yaml
from agility_metrics.metrics.registry import NODE_FAMILIES
from agility_sim.card import CardEntry, encode_entry
from agility_sim.events import EventKind, is_closing

from agility_graph.qos import (
    CLOCK,
    COMMAND,
    EVENT,
    GO,
    METRIC,
    METRICS,
    PATH,
    POSE,
    READY,
    RECORDED,
    RUN_INFO,
    STATE,
)

METRIC_FAMILIES = NODE_FAMILIES  #: the metric registry's node families
#: real-time mode: scheduling of flight_dynamics and maneuver_script (SCHED_FIFO where the
#: process may, else this niceness)
REALTIME_FIFO_PRIORITY = 10
REALTIME_NICENESS = -10
LAUNCHER = "agility_launcher"

#: (package, executable) -> (published topics, subscribed topics); ``*`` = every recorded one
TOPOLOGY: dict[tuple[str, str], tuple[tuple[str, ...], tuple[str, ...]]] = {
    ("agility_graph", "flight_dynamics"): (
        (STATE.name, CLOCK.name, POSE.name, PATH.name, RUN_INFO.name),
        (COMMAND.name, EVENT.name)),
    ("agility_graph", "maneuver_script"): ((COMMAND.name, EVENT.name), (STATE.name,)),
    ("agility_graph", "metric"): ((METRIC.name, METRICS.name),
                                  (STATE.name, EVENT.name, RUN_INFO.name)),
    ("agility_graph", "recorder"): ((), ("*",)),
    ("agility_graph", "player"): (("*",), ()),
}
LAUNCHER_SUBS = (EVENT.name, METRICS.name)

#: Fast DDS profile for the graph's processes: reliable writers send a heartbeat every
#: 50 ms (default 3 s), so acknowledgements are prompt: a node's flush at shutdown and the
#: player's flow control wait tens of milliseconds, not seconds. QoS policies still come
#: from the code (agility_graph.qos).
FASTDDS_PROFILE = """<?xml version="1.0" encoding="UTF-8" ?>
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <data_writer profile_name="agility_writer" is_default_profile="true">
    <times>
      <heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod>
    </times>
  </data_writer>
</profiles>
"""


def executable(package: str, name: str) -> Path:
    """The installed executable, found through the ament index as ``ros2 run`` does."""
    from ament_index_python.packages import PackageNotFoundError, get_package_prefix

    try:
        path = Path(get_package_prefix(package)) / "lib" / package / name
    except PackageNotFoundError:
        raise LaunchError(f"package {package!r} is not installed; run 'make setup'") from None
    if not os.access(path, os.X_OK):
        raise LaunchError(f"{path} is not installed; run 'make setup'")
    return path


class LaunchError(Exception):
    """The graph could not be started or run (one line for the user)."""


@dataclass
class NodeSpec:
    """One node process: executable, parameters, topics (for the discovery counts)."""

    name: str
    package: str
    executable: str
    params: dict
    pubs: tuple[str, ...] = ()
    subs: tuple[str, ...] = ()
    respawn: bool = False

    @classmethod
    def of(cls, package: str, exe: str, params: dict | None = None, name: str | None = None,
           pubs: Sequence[str] | None = None, respawn: bool = False) -> NodeSpec:
        p, s = TOPOLOGY[(package, exe)]
        return cls(name or exe, package, exe, dict(params or {}),
                   tuple(pubs) if pubs is not None else p, s, respawn)


@dataclass
class Proc:
    spec: NodeSpec
    popen: subprocess.Popen
    log: Path
    started: float
    restarts: int = 0


@dataclass
class GraphResult:
    """What a graph run produced."""

    bag: Path | None
    log_dir: Path
    n_maneuvers: int
    arrays: dict[int, dict[str, list]] = field(default_factory=dict)  #: i -> node -> metrics
    events: dict[int, list] = field(default_factory=dict)  #: i -> ManeuverEvent messages
    crashes: list[str] = field(default_factory=list)
    missing: list[str] = field(default_factory=list)
    interrupted: bool = False
    returncodes: dict[str, int | None] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return not (self.crashes or self.missing or self.interrupted)

    def metrics(self, i: int) -> dict[str, object]:
        """Every live AgilityMetric of maneuver ``i``, by name (all metric nodes merged)."""
        out: dict[str, object] = {}
        for node in sorted(self.arrays.get(i, {})):
            for m in self.arrays[i][node]:
                out[str(m.name)] = m
        return out

    def completed(self, i: int) -> bool:
        return any(int(e.event) == EventKind.END for e in self.events.get(i, []))


def _expected(specs: Sequence[NodeSpec]) -> None:
    """Fill each node's expected_subscribers / expected_publishers parameters."""
    every = tuple(t.name for t in RECORDED)

    def expand(topics):
        return tuple(t for x in topics for t in (every if x == "*" else (x,)))

    pubs = {s.name: expand(s.pubs) for s in specs}
    subs = {s.name: expand(s.subs) for s in specs}
    subs[LAUNCHER] = LAUNCHER_SUBS
    for s in specs:
        es = [f"{t}={sum(t in v for k, v in subs.items() if k != s.name)}"
              for t in pubs[s.name]]
        ep = [f"{t}={sum(t in v for k, v in pubs.items() if k != s.name)}" for t in subs[s.name]]
        s.params["expected_subscribers"] = [e for e in es if not e.endswith("=0")] or [""]
        s.params["expected_publishers"] = [e for e in ep if not e.endswith("=0")] or [""]
        s.params["wait_for_go"] = True


def software_version() -> str:
    """agility version, plus the git commit when run from a checkout."""
    from agility_metrics import __version__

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


class Graph:
    """Start, supervise and stop one graph run (see the module docstring)."""

    def __init__(self, specs: list[NodeSpec], n_maneuvers: int, log_dir: Path,
                 bag: Path | None = None, quiet: bool = False,
                 on_event: Callable[[object], None] | None = None,
                 on_metrics: Callable[[object], None] | None = None,
                 discovery_timeout_s: float = 90.0, collect_timeout_s: float = 120.0,
                 stall_timeout_s: float = 180.0) -> None:
        self.specs = specs
        self.n = n_maneuvers
        self.log_dir = Path(log_dir)
        self.bag = bag
        self.quiet = quiet
        self.on_event = on_event
        self.on_metrics = on_metrics
        self.discovery_timeout_s = discovery_timeout_s
        self.collect_timeout_s = collect_timeout_s
        self.stall_timeout_s = stall_timeout_s
        self.progress = time.monotonic()  #: wall time of the last sign of progress
        self.procs: dict[str, Proc] = {}
        self.ready: dict[str, int] = {}  #: node -> pid that reported ready
        self.result = GraphResult(bag, self.log_dir, n_maneuvers)
        self.responsible: dict[int, set[str]] = {}
        self.stopping = False
        _expected(specs)

    # -- processes -------------------------------------------------------------------------
    def _start(self, spec: NodeSpec, restarts: int = 0) -> Proc:
        self.log_dir.mkdir(parents=True, exist_ok=True)
        params = self.log_dir / f"{spec.name}.params.yaml"
        params.write_text(yaml.safe_dump({f"/{spec.name}": {"ros__parameters": spec.params}}))
        log = self.log_dir / f"{spec.name}.log"
        cmd = [str(executable(spec.package, spec.executable)), "--ros-args",
               "-r", f"__node:={spec.name}", "--params-file", str(params)]
        profile = self.log_dir / "fastdds_profile.xml"
        if not profile.exists():
            profile.write_text(FASTDDS_PROFILE)
        env = dict(os.environ, PYTHONUNBUFFERED="1", RCUTILS_COLORIZED_OUTPUT="0",
                   FASTRTPS_DEFAULT_PROFILES_FILE=str(profile))
        with log.open("a") as f:
            popen = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, env=env,
                                     stdin=subprocess.DEVNULL, start_new_session=True)
        proc = Proc(spec, popen, log, time.monotonic(), restarts)
        self.procs[spec.name] = proc
        return proc

    def kill(self, name: str, sig: int = signal.SIGKILL) -> None:
        """Send ``sig`` to one node (fault injection in tests)."""
        self.procs[name].popen.send_signal(sig)

    def _tail(self, proc: Proc, lines: int = 3) -> str:
        try:
            text = proc.log.read_text(errors="replace").strip().splitlines()
        except OSError:
            return ""
        return " | ".join(x.strip() for x in text[-lines:])

    def _check_procs(self, current: int) -> bool:
        """Handle exited nodes: respawn or report; False when the run must stop."""
        for name, proc in list(self.procs.items()):
            code = proc.popen.poll()
            if code is None:
                continue
            what = f"node '{name}' exited with code {code} (log: {proc.log})"
            tail = self._tail(proc)
            for i, nodes in self.responsible.items():
                if name in nodes and name not in self.result.arrays.get(i, {}):
                    nodes.discard(name)
                    self.result.missing.append(f"{name}: maneuver {i} (node restarted)")
            if proc.spec.respawn and not self.stopping:
                self._say(f"agility: {what}; restarting it")
                self.result.crashes.append(f"{what} (restarted)")
                self.ready.pop(name, None)
                self._start(proc.spec, proc.restarts + 1)
                continue
            self.result.crashes.append(f"{what}{': ' + tail if tail else ''}")
            return False
        return True

    # -- ROS side --------------------------------------------------------------------------
    def _open_ros(self):
        import rclpy
        from agility_msgs.msg import AgilityMetricArray, ManeuverEvent
        from rclpy.context import Context
        from rclpy.signals import SignalHandlerOptions
        from std_msgs.msg import String, UInt32

        self.UInt32 = UInt32
        self.context = Context()
        rclpy.init(context=self.context, signal_handler_options=SignalHandlerOptions.NO)
        self.node = rclpy.create_node(LAUNCHER, context=self.context,
                                      start_parameter_services=False)
        self.go_pub = self.node.create_publisher(UInt32, GO.name, GO.qos)
        self.node.create_subscription(String, READY.name, self._on_ready, READY.qos)
        self.node.create_subscription(ManeuverEvent, EVENT.name, self._on_event, EVENT.qos)
        self.node.create_subscription(AgilityMetricArray, METRICS.name, self._on_array,
                                      METRICS.qos)
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from rosgraph_msgs.msg import Clock

        # progress watchdog: the latest /clock only (best effort, depth 1: cheap)
        self.node.create_subscription(
            Clock, CLOCK.name, self._on_clock,
            QoSProfile(depth=1, reliability=ReliabilityPolicy.BEST_EFFORT))
        from rclpy.executors import SingleThreadedExecutor

        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)

    def _close_ros(self) -> None:
        import rclpy

        try:
            self.executor.remove_node(self.node)
            self.node.destroy_node()
            self.executor.shutdown()
        finally:
            rclpy.try_shutdown(context=self.context)

    def _on_clock(self, msg) -> None:
        self.progress = time.monotonic()

    def _stalled(self, i: int) -> bool:
        if time.monotonic() - self.progress < self.stall_timeout_s:
            return False
        self.result.crashes.append(f"maneuver {i} stalled: no progress for "
                                   f"{self.stall_timeout_s:g} s")
        return True

    def _on_ready(self, msg) -> None:
        d = json.loads(msg.data)
        self.ready[str(d["node"])] = int(d["pid"])

    def _on_event(self, msg) -> None:
        self.progress = time.monotonic()
        self.result.events.setdefault(int(msg.maneuver_index), []).append(msg)
        if self.on_event:
            self.on_event(msg)

    def _on_array(self, msg) -> None:
        self.result.arrays.setdefault(int(msg.maneuver_index), {})[str(msg.node)] = list(
            msg.metrics)
        if self.on_metrics:
            self.on_metrics(msg)

    def _all_ready(self) -> bool:
        return all(self.ready.get(n) == p.popen.pid for n, p in self.procs.items())

    def _say(self, text: str) -> None:
        if not self.quiet:
            sys.stderr.write(text + "\n")
            sys.stderr.flush()

    # -- the run ---------------------------------------------------------------------------
    def run(self) -> GraphResult:
        """Fly the card (or replay the bag): the whole supervised run."""
        self._open_ros()
        try:
            for spec in self.specs:
                self._start(spec)
            self._loop()
        except KeyboardInterrupt:
            self.result.interrupted = True
            self._say("agility: interrupted; stopping the graph (the bag keeps what was "
                      "recorded)")
        finally:
            self.stopping = True
            try:
                self.shutdown()
            finally:
                self._close_ros()
        return self.result

    def _spin(self) -> None:
        self.executor.spin_once(timeout_sec=0.02)

    def _loop(self) -> None:
        metric_nodes = {s.name for s in self.specs if s.executable == "metric"}
        t0 = time.monotonic()
        i = 0
        while i < self.n:
            while not self._all_ready():  # discovery (again after a respawn)
                self._spin()
                if not self._check_procs(i):
                    return
                if time.monotonic() - t0 > self.discovery_timeout_s:
                    late = sorted(n for n, p in self.procs.items()
                                  if self.ready.get(n) != p.popen.pid)
                    for n in late:  # their stacks go to their logs (faulthandler)
                        self.procs[n].popen.send_signal(signal.SIGUSR1)
                    self.result.crashes.append(
                        f"discovery timed out after {self.discovery_timeout_s:g} s; not ready: "
                        + ", ".join(f"{n} (pid {self.procs[n].popen.pid}, reported "
                                    f"{self.ready.get(n)})" for n in late))
                    return
            self.responsible[i] = set(metric_nodes)
            self.go_pub.publish(self.UInt32(data=i))
            self.progress = time.monotonic()
            while not any(is_closing(e) for e in self.result.events.get(i, [])):
                self._spin()
                if not self._check_procs(i) or self._stalled(i):
                    return
            t_end = time.monotonic()
            while not self.responsible[i] <= set(self.result.arrays.get(i, {})):
                self._spin()
                if not self._check_procs(i):
                    return
                if time.monotonic() - t_end > self.collect_timeout_s:
                    for n in sorted(self.responsible[i] - set(self.result.arrays.get(i, {}))):
                        self.result.missing.append(f"{n}: maneuver {i} (timed out)")
                    break
            i += 1
            t0 = time.monotonic()

    def shutdown(self) -> None:
        """SIGINT the producers, wait; then the recorder; SIGKILL whatever hangs."""
        recorders = [n for n, p in self.procs.items() if p.spec.executable == "recorder"]
        first = [n for n in self.procs if n not in recorders]
        for group, timeout in ((first, 15.0), (recorders, 30.0)):
            for n in group:
                if self.procs[n].popen.poll() is None:
                    self.procs[n].popen.send_signal(signal.SIGINT)
            deadline = time.monotonic() + timeout
            for n in group:
                p = self.procs[n].popen
                while p.poll() is None and time.monotonic() < deadline:
                    try:
                        self.executor.spin_once(timeout_sec=0.02)
                    except Exception:  # noqa: BLE001 - keep shutting down
                        time.sleep(0.02)
                if p.poll() is None:
                    p.kill()
                    p.wait()
                    self.result.crashes.append(f"node '{n}' did not stop; killed")
                self.result.returncodes[n] = p.returncode


# ---- building graphs --------------------------------------------------------------------
def utc_stamp() -> str:
    return datetime.datetime.now(datetime.UTC).strftime("%Y%m%dT%H%M%SZ")


def project_root() -> Path:
    return Path(os.environ.get("AGILITY_ROOT") or os.getcwd())


def default_bag(name: str) -> Path:
    return project_root() / "bags" / f"{name}-{utc_stamp()}"


def _log_dir(bag: Path | None) -> Path:
    if bag is not None:
        return bag.parent / f"{bag.name}.log"
    return Path(tempfile.mkdtemp(prefix="agility-graph-"))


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
             extra_fd_params: dict | None = None) -> GraphResult:
    """Fly a card through the graph; record it to ``bag`` (a new directory).

    ``aircraft`` is a bundled name or a YAML path (the nodes load it themselves).
    """
    bag = Path(bag) if bag is not None else (default_bag(card[0].name) if record else None)
    if record and bag.exists():
        raise LaunchError(f"{bag}: exists already; give a new bag directory")
    if Path(aircraft).suffix:
        aircraft = str(Path(aircraft).resolve())
    specs = card_graph(card, aircraft, bag, dt_s, realtime, families, respawn_metrics, record,
                       extra_fd_params)
    g = Graph(specs, len(card), log_dir or _log_dir(bag if record else None),
              bag if record else None, quiet, on_event, on_metrics)
    if graph_hook:
        graph_hook(g)
    return g.run()


def replay(bag: Path | str, rate: float = 0.0, recover: bool = False,
           families: Sequence[str] = METRIC_FAMILIES, n_maneuvers: int | None = None,
           quiet: bool = True, log_dir: Path | None = None, on_metrics=None) -> GraphResult:
    """Replay a bag with the player and recompute its metrics with the metric nodes."""
    from agility_metrics.bag import open_bag, read_run

    bag = Path(bag).resolve()
    b = open_bag(bag, recover=recover)
    if n_maneuvers is None:
        n_maneuvers = sum(1 for r in read_run(b) if r.end_step >= 0)
    skip = [METRIC.name, METRICS.name]
    pubs = [t for t in b.topics if t not in skip and t in {x.name for x in RECORDED}]
    player = NodeSpec.of("agility_graph", "player",
                         {"bag": str(bag), "rate": float(rate), "recover": bool(recover),
                          "skip_topics": skip}, pubs=pubs)
    specs = [player, *metric_specs(families)]
    g = Graph(specs, n_maneuvers, log_dir or _log_dir(None), None, quiet, None, on_metrics)
    return g.run()
