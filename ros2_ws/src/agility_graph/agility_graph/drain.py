"""Take every message already waiting on a subscription, in one callback.

An executor hands over one message per subscription and wait-set round
(:mod:`agility_graph.executor`), and a round costs tens of microseconds of Python. A
consumer that is not on the lockstep's critical path (recorder, metric nodes) calls
:func:`take_pending` in its callback, so a backlog is worked off at the cost of a take per
message instead of a round per message.
"""

from __future__ import annotations


def take_pending(sub, with_info: bool = False, limit: int = 10000) -> list:
    """Messages (or (message, info) pairs) waiting on ``sub`` now, oldest first."""
    out = []
    handle = sub.handle
    with handle:
        for _ in range(limit):
            taken = handle.take_message(sub.msg_type, sub.raw)
            if taken is None:
                break
            out.append(taken if with_info else taken[0])
    return out
