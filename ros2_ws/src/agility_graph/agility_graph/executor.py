"""The graph's executor: one wait set, every ready callback served per wait.

rclpy's SingleThreadedExecutor rebuilds its wait set for each callback it runs: it gathers
every entity of the node, enters each handle, allocates a wait set, adds the entities and
each QoS-event handler, waits, and yields one callback through a generator and a Task. That
costs about a hundred microseconds of Python per message, which in the lockstep loop (one
state, one command per step) is more than the step itself.

:class:`WaitSetExecutor` keeps one wait set (reallocated only when the node's entities
change), waits on the node's subscriptions, timers, guard conditions and services, and
then serves every entity that is ready, in a fixed order: timers, then subscriptions in
the order the node created them, then services and guard conditions. One message is taken
per ready subscription and wait (the wait set is level-triggered: what is left makes the
next wait return at once), so consumers that drain a subscription in their callback
(:func:`agility_graph.drain.take_pending`) keep working. The QoS-event handlers (incompatible
QoS, incompatible type: diagnostics that log a warning) are waited on too, but only once
every ``EVENT_POLL_S``: an event waits for that round, nothing is lost.

Single-threaded, plain callbacks (no coroutines, tasks or clients), which is what the
graph's nodes use.
"""

from __future__ import annotations

import time

from rclpy.exceptions import InvalidHandle
from rclpy.executors import Executor
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.subscription import Subscription
from rclpy.waitable import NumberOfEntities

EVENT_POLL_S = 0.1  #: how often the QoS-event handlers are waited on [s]


class WaitSetExecutor(Executor):
    """A single-threaded executor with a persistent wait set (see the module docstring)."""

    def __init__(self, *, context=None) -> None:
        super().__init__(context=context)
        self._wait_set = None
        self._wait_key: tuple[int, ...] | None = None
        self._next_event_poll = 0.0
        #: subscriptions not waited on: their owner takes from them when it looks (a
        #: watchdog that needs the latest message now and then, not each one)
        self.polled: set = set()

    def create_task(self, callback, *args, **kwargs):
        raise NotImplementedError("WaitSetExecutor runs plain callbacks only (no tasks)")

    def spin_once(self, timeout_sec: float | None = None) -> None:
        """Wait up to ``timeout_sec`` (None or negative: forever; 0: not at all) for work,
        then run every callback that is ready."""
        if self._is_shutdown or not self._context.ok():
            return
        nodes = self.get_nodes()
        subs = [s for n in nodes for s in n.subscriptions if s not in self.polled]
        timers = [t for n in nodes for t in n.timers]
        services = [s for n in nodes for s in n.services]
        guards = [g for n in nodes for g in n.guards]
        waitables = []
        now = time.monotonic()
        if now >= self._next_event_poll:
            self._next_event_poll = now + EVENT_POLL_S
            waitables = [w for n in nodes for w in n.waitables]
        count = NumberOfEntities(len(subs), len(guards) + 1, len(timers), 0, len(services))
        for w in waitables:
            count += w.get_num_entities()
        key = (count.num_subscriptions, count.num_guard_conditions, count.num_timers,
               count.num_clients, count.num_services, count.num_events)
        if key != self._wait_key:
            self._wait_set = _rclpy.WaitSet(*key, self._context.handle)
            self._wait_key = key
        ws = self._wait_set
        ws.clear_entities()
        sub_index = [ws.add_subscription(s.handle) for s in subs]
        timer_index = [ws.add_timer(t.handle) for t in timers]
        service_index = [ws.add_service(s.handle) for s in services]
        guard_index = [ws.add_guard_condition(g.handle) for g in guards]
        ws.add_guard_condition(self._guard.handle)  # wake(): entities added or removed
        for w in waitables:
            w.add_to_wait_set(ws)
        timeout_ns = -1 if timeout_sec is None or timeout_sec < 0 else int(timeout_sec * 1e9)
        ws.wait(timeout_ns)
        if self._is_shutdown or not self._context.ok():
            return
        for t, k in zip(timers, timer_index, strict=True):
            if ws.is_ready("timer", k):
                self._run_timer(t)
        for s, k in zip(subs, sub_index, strict=True):
            if ws.is_ready("subscription", k):
                self._run_subscription(s)
        for s, k in zip(services, service_index, strict=True):
            if ws.is_ready("service", k):
                self._run_service(s)
        for g, k in zip(guards, guard_index, strict=True):
            if ws.is_ready("guard_condition", k) and g.callback is not None:
                g.callback()
        for w in waitables:
            if w.is_ready(ws):
                _drive(w.execute(w.take_data()))

    @staticmethod
    def _run_timer(t) -> None:
        try:
            with t.handle:
                if not t.handle.is_timer_ready():  # a cancelled timer
                    return
                t.handle.call_timer()
        except InvalidHandle:  # destroyed by a callback of this round
            return
        t.callback()

    @staticmethod
    def _run_subscription(s) -> None:
        try:
            with s.handle:
                taken = s.handle.take_message(s.msg_type, s.raw)
        except InvalidHandle:
            return
        if taken is None:
            return
        if s._callback_type is Subscription.CallbackType.MessageOnly:
            s.callback(taken[0])
        else:
            s.callback(*taken)

    @staticmethod
    def _run_service(s) -> None:
        try:
            with s.handle:
                request, header = s.handle.service_take_request(s.srv_type.Request)
        except InvalidHandle:
            return
        if header is not None:
            s.send_response(s.callback(request, s.srv_type.Response()), header)


def _drive(coro) -> None:
    """Run a coroutine that does not wait on anything (a QoS-event handler's execute)."""
    try:
        coro.send(None)
    except StopIteration:
        return
    coro.close()
