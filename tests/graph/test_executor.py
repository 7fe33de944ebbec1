"""The graph's executor (agility_graph.executor.WaitSetExecutor) on real rclpy and Fast DDS,
in this process: every ready callback per wait, subscriptions in creation order, timers
(also one that destroys itself), raw subscriptions drained by take_pending, a polled
subscription left to its owner, and services (the parameter services, when switched on)."""

from __future__ import annotations

import threading
import time

import pytest

pytestmark = [pytest.mark.graph]


@pytest.fixture()
def ros():
    import rclpy
    from rclpy.context import Context

    ctx = Context()
    rclpy.init(context=ctx)
    yield ctx
    rclpy.try_shutdown(context=ctx)


def _spin_until(executor, condition, timeout_s: float = 10.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        assert time.monotonic() < deadline, "timed out"
        executor.spin_once(timeout_sec=0.05)


def _matched(pub, sub) -> bool:
    return pub.get_subscription_count() >= 1 and sub.get_publisher_count() >= 1


def test_every_ready_subscription_is_served_in_creation_order(ros):
    from agility_graph.executor import WaitSetExecutor
    from agility_graph.qos import reliable
    from std_msgs.msg import UInt64

    node = ros_node(ros, "exec_order")
    ex = WaitSetExecutor(context=ros)
    ex.add_node(node)
    seen: list[tuple[str, int]] = []
    pubs = {n: node.create_publisher(UInt64, f"/exec_test/{n}", reliable(100)) for n in "ab"}
    subs = {n: node.create_subscription(UInt64, f"/exec_test/{n}",
                                        lambda m, n=n: seen.append((n, m.data)), reliable(100))
            for n in "ab"}
    _spin_until(ex, lambda: all(_matched(pubs[n], subs[n]) for n in "ab"))
    for k in range(3):
        pubs["b"].publish(UInt64(data=k))  # b first on the wire, a first in the node
        pubs["a"].publish(UInt64(data=k))
    time.sleep(0.2)  # all six delivered
    ex.spin_once(timeout_sec=1.0)
    assert seen == [("a", 0), ("b", 0)]  # one wait: one message of each ready subscription
    _spin_until(ex, lambda: len(seen) == 6)
    assert seen == [(n, k) for k in range(3) for n in "ab"]
    ex.shutdown()
    node.destroy_node()


def test_timers_fire_and_a_timer_may_destroy_itself(ros):
    from agility_graph.executor import WaitSetExecutor
    from rclpy.clock import Clock, ClockType

    node = ros_node(ros, "exec_timers")
    ex = WaitSetExecutor(context=ros)
    ex.add_node(node)
    steady = Clock(clock_type=ClockType.STEADY_TIME)
    ticks = {"periodic": 0, "once": 0}

    def once():
        ticks["once"] += 1
        node.destroy_timer(holder[0])

    node.create_timer(0.01, lambda: ticks.__setitem__("periodic", ticks["periodic"] + 1),
                      clock=steady)
    holder = [node.create_timer(0.01, once, clock=steady)]
    _spin_until(ex, lambda: ticks["periodic"] >= 10)
    assert ticks["once"] == 1
    ex.shutdown()
    node.destroy_node()


def test_raw_subscription_drained_in_its_callback(ros):
    from agility_graph.drain import take_pending
    from agility_graph.executor import WaitSetExecutor
    from agility_graph.qos import reliable
    from rclpy.serialization import deserialize_message
    from std_msgs.msg import UInt64

    node = ros_node(ros, "exec_raw")
    ex = WaitSetExecutor(context=ros)
    ex.add_node(node)
    got: list[int] = []
    holder: list = []

    def callback(raw, _info):
        for data, _ in [(raw, _info), *take_pending(holder[0], with_info=True)]:
            got.append(deserialize_message(data, UInt64).data)

    pub = node.create_publisher(UInt64, "/exec_test/raw", reliable(1000))
    holder.append(node.create_subscription(UInt64, "/exec_test/raw", callback, reliable(1000),
                                           raw=True))
    _spin_until(ex, lambda: _matched(pub, holder[0]))
    for k in range(500):
        pub.publish(UInt64(data=k))
    _spin_until(ex, lambda: len(got) == 500)
    for _ in range(5):  # nothing left over: the drained messages are not served again
        ex.spin_once(timeout_sec=0.02)
    assert got == list(range(500))
    ex.shutdown()
    node.destroy_node()


def test_a_polled_subscription_is_left_to_its_owner(ros):
    from agility_graph.drain import take_pending
    from agility_graph.executor import WaitSetExecutor
    from agility_graph.qos import reliable
    from std_msgs.msg import UInt64

    node = ros_node(ros, "exec_polled")
    ex = WaitSetExecutor(context=ros)
    ex.add_node(node)
    served: list[int] = []
    pub = node.create_publisher(UInt64, "/exec_test/polled", reliable(10))
    sub = node.create_subscription(UInt64, "/exec_test/polled", lambda m: served.append(m.data),
                                   reliable(10))
    ex.polled.add(sub)
    deadline = time.monotonic() + 10.0
    while not _matched(pub, sub):
        assert time.monotonic() < deadline
        ex.spin_once(timeout_sec=0.05)
    pub.publish(UInt64(data=7))
    time.sleep(0.2)
    for _ in range(3):
        ex.spin_once(timeout_sec=0.05)
    assert served == []  # waiting, but not served
    assert [m.data for m in take_pending(sub)] == [7]
    ex.shutdown()
    node.destroy_node()


def test_parameter_services_answer(ros):
    """With the parameter services on (AGILITY_PARAMETER_SERVICES=1), `ros2 param` works:
    a parameter client in another thread gets the node's parameter."""
    from agility_graph.executor import WaitSetExecutor
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from rclpy.parameter_client import AsyncParameterClient

    node = Node("exec_params", context=ros, start_parameter_services=True)
    node.declare_parameter("dt_s", 0.01)
    ex = WaitSetExecutor(context=ros)
    ex.add_node(node)
    stop = threading.Event()

    def serve():
        while not stop.is_set():
            ex.spin_once(timeout_sec=0.05)

    server = threading.Thread(target=serve)
    server.start()
    try:
        client_node = Node("exec_params_client", context=ros, start_parameter_services=False)
        client_ex = SingleThreadedExecutor(context=ros)
        client_ex.add_node(client_node)
        client = AsyncParameterClient(client_node, "exec_params")
        assert client.wait_for_services(timeout_sec=10.0)
        future = client.get_parameters(["dt_s"])
        client_ex.spin_until_future_complete(future, timeout_sec=10.0)
        assert future.result().values[0].double_value == 0.01
        client_ex.shutdown()
        client_node.destroy_node()
    finally:
        stop.set()
        server.join()
    ex.shutdown()
    node.destroy_node()


def ros_node(ctx, name: str):
    from rclpy.node import Node

    return Node(name, context=ctx, start_parameter_services=False)
