"""The process supervisor: starts one graph run's nodes as processes, each bound to the
launcher's life, runs the launcher's own node (the go/ready handshake, the events and
metrics it collects, the foreign-node watch), and stops everything in order.

Lifecycle: every node runs in its own session (a terminal's Ctrl-C goes to the launcher,
which stops the producers first and the recorder last), but the kernel sends it SIGTERM
when the launcher dies, whatever killed it (PR_SET_PDEATHSIG), and each node also watches
that its parent is still the launcher (:mod:`agility_graph.graph_node`). A node stops in
order on SIGTERM: the recorder closes its bag. SIGTERM to the launcher itself is an
orderly stop, as Ctrl-C is.

Isolation: the run leases a ROS domain of its own (:mod:`agility_graph.launcher.domains`)
and every node gets it, with discovery on this host only. A node in that domain that is
not the run's (another name, the same name twice, or a ready report from a process that is
not one of the run's) makes the result not ok.
"""

from __future__ import annotations

import ctypes
import functools
import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import yaml
from agility_msgs.msg import AgilityMetricArray, ManeuverEvent
from agility_sim.events import EventKind, is_closing

from agility_graph.drain import take_pending
from agility_graph.executor import WaitSetExecutor
from agility_graph.launcher.domains import DomainLease, child_environment, lease
from agility_graph.launcher.topology import LAUNCHER, NodeSpec, expected_counts
from agility_graph.qos import CLOCK, EVENT, GO, METRICS, READY

FOREIGN_CHECK_S = 0.5  #: how often the launcher looks for nodes that are not the run's
PROBE_S = 0.5  #: how long it listens in a new private domain before using it
_PR_SET_PDEATHSIG = 1


class Terminated(KeyboardInterrupt):
    """SIGTERM reached the launcher: stop the graph in order, as on Ctrl-C."""


def _terminate(signum, frame) -> None:
    raise Terminated()


def _on_sigterm(handler):
    """Install ``handler`` for SIGTERM (main thread only); the previous one."""
    try:
        return signal.signal(signal.SIGTERM, handler)
    except (ValueError, TypeError):  # not the main thread, or no handler to restore
        return None


def _bind_to_parent(parent_pid: int) -> None:
    """In the child, before exec: SIGTERM when the launcher dies (kept across exec), and
    exit at once if it is already gone."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0)
    except (OSError, AttributeError):
        pass
    if os.getppid() != parent_pid:
        os._exit(1)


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
    domain_id: int | None = None  #: the ROS domain the run used
    foreign: list[str] = field(default_factory=list)  #: nodes seen that were not the run's
    signal: int = 0  #: the signal that interrupted the run (SIGINT, SIGTERM), 0 = none

    @property
    def ok(self) -> bool:
        return not (self.crashes or self.missing or self.interrupted or self.foreign)

    def metrics(self, i: int) -> dict[str, object]:
        """Every live AgilityMetric of maneuver ``i``, by name (all metric nodes merged)."""
        out: dict[str, object] = {}
        for node in sorted(self.arrays.get(i, {})):
            for m in self.arrays[i][node]:
                out[str(m.name)] = m
        return out

    def completed(self, i: int) -> bool:
        return any(int(e.event) == EventKind.END for e in self.events.get(i, []))


class Graph:
    """Start, supervise and stop one graph run (see the module docstring)."""

    def __init__(self, specs: list[NodeSpec], n_maneuvers: int, log_dir: Path,
                 bag: Path | None = None, quiet: bool = False,
                 on_event: Callable[[object], None] | None = None,
                 on_metrics: Callable[[object], None] | None = None,
                 discovery_timeout_s: float = 90.0, collect_timeout_s: float = 120.0,
                 stall_timeout_s: float = 180.0, domain_id: int | None = None) -> None:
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
        self.domain_id = domain_id  #: the user's domain (None: a private one is chosen)
        self.lease: DomainLease | None = None
        self.released = False  #: the first maneuver was released (go published)
        self._old_pids: dict[str, set[int]] = {}  #: node -> pids of its earlier processes
        expected_counts(specs)

    # -- processes -------------------------------------------------------------------------
    def _start(self, spec: NodeSpec, restarts: int = 0) -> Proc:
        self.log_dir.mkdir(parents=True, exist_ok=True)
        params = self.log_dir / f"{spec.name}.params.yaml"
        values = {**spec.params, "launcher_pid": os.getpid()}
        params.write_text(yaml.safe_dump({f"/{spec.name}": {"ros__parameters": values}}))
        log = self.log_dir / f"{spec.name}.log"
        cmd = [str(executable(spec.package, spec.executable)), "--ros-args",
               "-r", f"__node:={spec.name}", "--params-file", str(params)]
        profile = self.log_dir / "fastdds_profile.xml"
        if not profile.exists():
            profile.write_text(FASTDDS_PROFILE)
        env = dict(os.environ, PYTHONUNBUFFERED="1", RCUTILS_COLORIZED_OUTPUT="0",
                   FASTRTPS_DEFAULT_PROFILES_FILE=str(profile),
                   **child_environment(self.lease.domain_id))
        # own session (a terminal's Ctrl-C reaches the launcher only, which stops the nodes
        # in order), but bound to the launcher's life: see _bind_to_parent
        with log.open("a") as f:
            popen = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, env=env,
                                     stdin=subprocess.DEVNULL, start_new_session=True,
                                     preexec_fn=functools.partial(_bind_to_parent,
                                                                  os.getpid()))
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
                self._old_pids.setdefault(name, set()).add(proc.popen.pid)
                self._start(proc.spec, proc.restarts + 1)
                continue
            self.result.crashes.append(f"{what}{': ' + tail if tail else ''}")
            return False
        return True

    # -- ROS side --------------------------------------------------------------------------
    def _open_ros(self):
        import rclpy
        from rclpy.context import Context
        from rclpy.signals import SignalHandlerOptions
        from std_msgs.msg import String, UInt32

        self.UInt32 = UInt32
        self.context = Context()
        rclpy.init(context=self.context, signal_handler_options=SignalHandlerOptions.NO,
                   domain_id=self.lease.domain_id)
        self.node = rclpy.create_node(LAUNCHER, context=self.context,
                                      start_parameter_services=False)
        self.go_pub = self.node.create_publisher(UInt32, GO.name, GO.qos)
        self.node.create_subscription(String, READY.name, self._on_ready, READY.qos)
        self.node.create_subscription(ManeuverEvent, EVENT.name, self._on_event, EVENT.qos)
        self.node.create_subscription(AgilityMetricArray, METRICS.name, self._on_array,
                                      METRICS.qos)
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from rosgraph_msgs.msg import Clock

        # progress watchdog: the latest /clock only (best effort, depth 1), taken when the
        # watchdog looks (_stalled), not waited on: /clock comes every step
        self.clock_sub = self.node.create_subscription(
            Clock, CLOCK.name, lambda _msg: None,
            QoSProfile(depth=1, reliability=ReliabilityPolicy.BEST_EFFORT))

        self.executor = WaitSetExecutor(context=self.context)
        self.executor.polled.add(self.clock_sub)
        self.executor.add_node(self.node)
        self.node.create_timer(FOREIGN_CHECK_S, self._check_foreign)

    def _close_ros(self) -> None:
        import rclpy

        try:
            self.executor.remove_node(self.node)
            self.node.destroy_node()
            self.executor.shutdown()
        finally:
            rclpy.try_shutdown(context=self.context)

    def _stalled(self, i: int) -> bool:
        if take_pending(self.clock_sub, limit=1):
            self.progress = time.monotonic()
        if time.monotonic() - self.progress < self.stall_timeout_s:
            return False
        self.result.crashes.append(f"maneuver {i} stalled: no progress for "
                                   f"{self.stall_timeout_s:g} s")
        return True

    def _on_ready(self, msg) -> None:
        d = json.loads(msg.data)
        name, pid = str(d.get("node")), int(d.get("pid", -1))
        proc = self.procs.get(name)
        if proc is None or proc.popen.pid != pid and pid not in self._old_pids.get(name, ()):
            self._foreign(f"{name} (pid {pid}, ready on /agility/ready)")
            return
        self.ready[name] = pid

    # -- isolation -------------------------------------------------------------------------
    def _peers(self) -> list[str]:
        """Nodes in the domain that are not this run's (names not ours, or ours twice)."""
        ours = {s.name for s in self.specs} | {LAUNCHER}
        names = [n for n, _ in self.node.get_node_names_and_namespaces()]
        out = sorted({n for n in names if n not in ours})
        out += sorted({n for n in names if n in ours and names.count(n) > 1
                       and n not in self._old_pids})  # a respawned node's old self may linger
        return out

    def _foreign(self, what: str) -> None:
        if what not in self.result.foreign:
            self.result.foreign.append(what)
            self._say(f"agility: a ROS node that is not this run's is in domain "
                      f"{self.lease.domain_id}: {what}; this run's results are not trusted")

    def _check_foreign(self) -> None:
        for n in self._peers():
            self._foreign(n)

    def _probe(self, wait_s: float = PROBE_S) -> list[str]:
        """Listen before starting anything: the nodes already in the domain."""
        deadline = time.monotonic() + wait_s
        while time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.05)
        return [n for n, _ in self.node.get_node_names_and_namespaces() if n != LAUNCHER]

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
    def _open_domain(self) -> None:
        """Lease a domain and open the launcher's node in it: a private one that is empty
        (the user's, as it is, with ``domain_id``)."""
        busy: set[int] = set()
        while True:
            try:
                self.lease = lease(self.domain_id, busy)
            except RuntimeError as exc:
                raise LaunchError(str(exc)) from None
            self._open_ros()
            others = self._probe() if self.lease.chosen else []
            if not others:
                break
            busy.add(self.lease.domain_id)  # another graph lives there: take the next one
            self._close_ros()
            self.lease.release()
        self.result.domain_id = self.lease.domain_id

    def run(self) -> GraphResult:
        """Fly the card (or replay the bag): the whole supervised run."""
        self._open_domain()
        previous = _on_sigterm(_terminate)
        try:
            for spec in self.specs:
                self._start(spec)
            self._loop()
        except KeyboardInterrupt as exc:
            self.result.interrupted = True
            self.result.signal = signal.SIGTERM if isinstance(exc, Terminated) \
                else signal.SIGINT
            self._say("agility: interrupted; stopping the graph (the bag keeps what was "
                      "recorded)")
        finally:
            self.stopping = True
            _on_sigterm(signal.SIG_IGN)  # the stop is under way: let it finish
            try:
                self.shutdown()
            finally:
                self._close_ros()
                self.lease.release()
                _on_sigterm(previous)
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
            self.released = True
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
