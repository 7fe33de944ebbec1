"""The common base of the graph's nodes: topics from the registry, the discovery handshake,
and the Jazzy rclpy main-loop idiom with an orderly shutdown on SIGINT/SIGTERM.

Discovery handshake: a node is *ready* when each of its publishers has matched the number of
subscribers given in ``expected_subscribers`` (entries "TOPIC=COUNT") and each subscription
the number of publishers in ``expected_publishers``. It then publishes
``{"node", "pid", "ready": true}`` on the latched ``/agility/ready``. The launcher starts
maneuver *i* by publishing *i* on the latched ``/agility/go`` once every node is ready;
sources (flight_dynamics, player) with ``wait_for_go`` wait for it.
"""

from __future__ import annotations

import faulthandler
import json
import os
import signal
import threading
import time
from collections.abc import Callable

import rclpy
from rclpy.clock import Clock, ClockType
from rclpy.executors import Executor, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions
from std_msgs.msg import String, UInt32

from agility_graph.executor import WaitSetExecutor
from agility_graph.qos import GO, READY, Topic, message_class

READY_POLL_S = 0.01
LIVENESS_PERIOD_S = 0.5  #: how often a launched node checks that its launcher lives
EXIT_GRACE_S = 2.0  #: how long a stopped node may take to tear down DDS before it exits


def parse_counts(items: list[str]) -> dict[str, int]:
    """{"TOPIC": COUNT} from ["TOPIC=COUNT", ...] (empty entries ignored)."""
    out: dict[str, int] = {}
    for item in items:
        if item.strip():
            name, _, count = item.rpartition("=")
            out[name.strip()] = int(count)
    return out


class GraphNode(Node):
    """A node of the agility graph (see the module docstring for the handshake)."""

    def __init__(self, name: str, default_subscribers: dict[str, int] | None = None,
                 default_publishers: dict[str, int] | None = None,
                 batch_period_s: float = 0.0, **kwargs) -> None:
        # The nodes read their parameters once, at start. Without the six parameter services
        # each executor round is a few hundred microseconds shorter (the lockstep's critical
        # path); AGILITY_PARAMETER_SERVICES=1 brings them back for `ros2 param`.
        kwargs.setdefault("start_parameter_services",
                          os.environ.get("AGILITY_PARAMETER_SERVICES", "0") == "1")
        super().__init__(name, **kwargs)
        ds = [f"{k}={v}" for k, v in (default_subscribers or {}).items()] or [""]
        dp = [f"{k}={v}" for k, v in (default_publishers or {}).items()] or [""]
        self.expected_subscribers = parse_counts(self.param("expected_subscribers", ds))
        self.expected_publishers = parse_counts(self.param("expected_publishers", dp))
        self.wait_for_go = bool(self.param("wait_for_go", False))
        self.batch_period_s = float(self.param("batch_period_s", batch_period_s))
        self.set_priority(int(self.param("fifo_priority", 0)), int(self.param("niceness", 0)))
        self.stop_requested = False
        self.ready = False
        self.go_index = -1  #: highest maneuver index the launcher has released
        self.steady = Clock(clock_type=ClockType.STEADY_TIME)
        self._publishers_by_topic: dict[str, object] = {}
        self._subscriptions_by_topic: dict[str, object] = {}
        self._ready_pub = self.create_publisher(String, READY.name, READY.qos)
        self._go_sub = self.create_subscription(UInt32, GO.name, self._on_go, GO.qos)
        self._waiting_since = time.monotonic()
        self._ready_timer = self.create_timer(READY_POLL_S, self._check_ready, clock=self.steady)
        # started by the launcher: stop when it is gone (the parent-death signal's backup)
        self.launcher_pid = int(self.param("launcher_pid", 0))
        if self.launcher_pid:
            self.create_timer(LIVENESS_PERIOD_S, self._check_launcher, clock=self.steady)

    def set_priority(self, fifo_priority: int, niceness: int) -> None:
        """Scheduling for the real-time loop: SCHED_FIFO at ``fifo_priority`` (1..99) if
        the process may (CAP_SYS_NICE), else ``niceness`` (negative = more CPU when the cores
        are contended), else the normal priority; the node logs what it got. 0, 0 = normal.
        The real-time nodes sleep most of each period, so they cannot starve the machine,
        and the kernel's real-time throttling still bounds them."""
        if fifo_priority > 0:
            try:
                os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(fifo_priority))
                self.get_logger().info(f"scheduling: SCHED_FIFO priority {fifo_priority}")
                return
            except (OSError, AttributeError) as exc:
                self.get_logger().warning(f"no SCHED_FIFO ({getattr(exc, 'strerror', exc)}); "
                                          f"trying niceness {niceness}")
        if niceness != 0:
            try:
                os.setpriority(os.PRIO_PROCESS, 0, niceness)
                self.get_logger().info(f"scheduling: niceness {niceness}")
            except OSError as exc:
                self.get_logger().warning(f"could not set niceness {niceness}: {exc.strerror}")

    # -- parameters and endpoints --------------------------------------------------------
    def param(self, name: str, default):
        """Declare a parameter with its default and return its value."""
        return self.declare_parameter(name, default).value

    def pub(self, topic: Topic):
        p = self.create_publisher(message_class(topic.type), topic.name, topic.qos)
        self._publishers_by_topic[topic.name] = p
        return p

    def sub(self, topic: Topic, callback: Callable, raw: bool = False):
        s = self.create_subscription(message_class(topic.type), topic.name, callback,
                                     topic.qos, raw=raw)
        self._subscriptions_by_topic[topic.name] = s
        return s

    # -- handshake ---------------------------------------------------------------------------
    def unmatched(self) -> list[str]:
        """The endpoints that have not yet matched their expected peers."""
        out = []
        for name, n in self.expected_subscribers.items():
            p = self._publishers_by_topic.get(name)
            if p is not None and (c := p.get_subscription_count()) < n:
                out.append(f"{name} subscribers {c}/{n}")
        for name, n in self.expected_publishers.items():
            s = self._subscriptions_by_topic.get(name)
            if s is not None and (c := s.get_publisher_count()) < n:
                out.append(f"{name} publishers {c}/{n}")
        return out

    def _check_ready(self) -> None:
        if self.ready:
            return
        missing = self.unmatched()
        if not missing and (own := self.waiting_for()):
            missing = [own]
        if missing:
            now = time.monotonic()
            if now - self._waiting_since > 5.0:
                self._waiting_since = now
                self.get_logger().info("waiting for discovery: " + ", ".join(missing))
            return
        self.ready = True
        self.destroy_timer(self._ready_timer)  # out of the wait set for good
        self._ready_pub.publish(String(data=json.dumps(
            {"node": self.get_name(), "pid": os.getpid(), "ready": True})))
        self.get_logger().info("ready: every endpoint matched its expected peers")
        self.on_ready()

    def _check_launcher(self) -> None:
        if os.getppid() != self.launcher_pid and not self.stop_requested:
            self.get_logger().warning(f"the launcher (pid {self.launcher_pid}) is gone: "
                                      "stopping")
            self.stop_requested = True

    def _on_go(self, msg: UInt32) -> None:
        if int(msg.data) > self.go_index:
            self.go_index = int(msg.data)
            self.on_go(self.go_index)

    def released(self, maneuver_index: int) -> bool:
        """May maneuver ``maneuver_index`` start (handshake done, or no launcher)?"""
        return self.ready and (not self.wait_for_go or self.go_index >= maneuver_index)

    def waiting_for(self) -> str:
        """What else the node needs before it reports ready ('' = nothing)."""
        return ""

    def on_ready(self) -> None:
        """Called once when the node becomes ready."""

    def on_go(self, maneuver_index: int) -> None:
        """Called when the launcher releases maneuver ``maneuver_index``."""

    # -- main loop -----------------------------------------------------------------------
    def spin_step(self, executor: Executor) -> None:
        """One turn of the main loop (nodes with their own schedule override it).

        With ``batch_period_s`` > 0 (consumers off the critical path: recorder, metric
        nodes) the node serves what is waiting, then sleeps that long, so that messages
        pile up and are taken many per callback (see take_pending) instead of one per
        executor round."""
        executor.spin_once(timeout_sec=0.1)
        if self.batch_period_s > 0:
            for _ in range(8):
                executor.spin_once(timeout_sec=0.0)
            time.sleep(self.batch_period_s)

    def on_crash(self) -> None:
        """Called when the node fails with an exception (the recorder closes its bag)."""

    def flush(self, timeout_s: float = 2.0) -> None:
        """Wait (at most ``timeout_s`` in all) until every reliable subscriber has
        acknowledged what this node published, so nothing is lost when it exits."""
        from rclpy.duration import Duration

        deadline = time.monotonic() + timeout_s
        for p in self._publishers_by_topic.values():
            left = deadline - time.monotonic()
            if left <= 0:
                break
            try:
                p.wait_for_all_acked(Duration(nanoseconds=int(left * 1e9)))
            except Exception:  # noqa: BLE001 - best effort at shutdown
                pass

    def on_shutdown(self, executor: Executor) -> None:
        """Called after a stop request, before the node is destroyed (default: flush)."""
        self.flush()




def make_executor() -> Executor:
    """The nodes' executor: :class:`agility_graph.executor.WaitSetExecutor`, or rclpy's
    SingleThreadedExecutor with ``AGILITY_EXECUTOR=rclpy`` (to compare the two)."""
    if os.environ.get("AGILITY_EXECUTOR", "") == "rclpy":
        return SingleThreadedExecutor()
    return WaitSetExecutor()


def run_node(factory: Callable[[], GraphNode], args: list[str] | None = None) -> int:
    """rclpy.init, spin in try (the graph's executor: make_executor), and in finally
    destroy_node and try_shutdown.

    SIGINT and SIGTERM request an orderly stop: the loop ends, the node flushes (the recorder
    drains and closes its bag), then it is destroyed.
    """
    try:  # `kill -USR1 <pid>` dumps the stacks to the log (for nodes that never get ready)
        faulthandler.register(signal.SIGUSR1, all_threads=True)
    except (OSError, ValueError, AttributeError):
        pass
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    node: GraphNode | None = None
    code = 0
    early: list[int] = []  #: a stop requested while the node was still being built

    def request_stop(signum, _frame) -> None:
        if node is not None:
            node.stop_requested = True
        else:
            early.append(signum)

    signal.signal(signal.SIGINT, request_stop)
    signal.signal(signal.SIGTERM, request_stop)
    executor = make_executor()
    try:
        node = factory()
        node.stop_requested = node.stop_requested or bool(early)
        executor.add_node(node)
        while rclpy.ok() and not node.stop_requested:
            node.spin_step(executor)
        node.on_shutdown(executor)
    except KeyboardInterrupt:
        pass
    except Exception as exc:  # a crash: one line to the log, non-zero exit for the launcher
        import traceback

        traceback.print_exc()
        print(f"agility: node crashed: {exc}", flush=True)
        code = 1
        if node is not None:
            try:
                node.on_crash()
            except Exception:  # noqa: BLE001 - already failing
                pass
    finally:
        # the node's work is done (the recorder has closed its bag): if tearing down DDS
        # hangs (peers that vanished at once), exit anyway
        reaper = threading.Timer(EXIT_GRACE_S, os._exit, args=(code,))
        reaper.daemon = True
        reaper.start()
        if node is not None:
            executor.remove_node(node)
            node.destroy_node()
        executor.shutdown()
        rclpy.try_shutdown()
    return code
