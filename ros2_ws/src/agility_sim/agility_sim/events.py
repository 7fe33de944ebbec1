"""The maneuver-event vocabulary, in one place: the kinds, their names and the event dict.

The kinds' values are those of the ``agility_msgs/ManeuverEvent`` constants (a test checks
that they agree), so an event travels as its integer everywhere: in the core's
:class:`~agility_sim.maneuvers.runner.Event`, in a message, in a bag. Its name ("END") is
used only where a person or a JSON file reads it.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from enum import IntEnum


class EventKind(IntEnum):
    """What happened: the maneuver started, changed phase, captured a target, ended, was
    aborted (its time limit, a restart, a bag that ends), or a limit of the core (Mach,
    ground, speed: a state flagged FLAG_ENDED) ended it."""

    START = 0
    PHASE = 1
    CAPTURE = 2
    END = 3
    ABORT = 4
    LIMIT = 5


#: The names of the kinds, indexed by their value.
EVENT_NAMES: tuple[str, ...] = tuple(k.name for k in EventKind)
#: The kinds that close a maneuver.
CLOSING = (EventKind.END, EventKind.ABORT, EventKind.LIMIT)
#: Their names (in event dicts).
CLOSING_NAMES = frozenset(k.name for k in CLOSING)


def event_name(code: int) -> str:
    """The name of an event code; an unknown code as its number (foreign bags)."""
    code = int(code)
    return EVENT_NAMES[code] if 0 <= code < len(EVENT_NAMES) else str(code)


def is_closing(event) -> bool:
    """True for the END, ABORT or LIMIT event of a maneuver (any object with an ``event``
    code)."""
    return int(event.event) in CLOSING


def event_dict(e) -> dict:
    """An event (the core's Event, a ManeuverEvent message or a bag record) as the metrics'
    event dict: time [s], step, phase, kind name, reason."""
    return {"time_s": float(e.time_s), "step": int(e.step), "phase": str(e.phase),
            "event": event_name(e.event), "reason": str(e.reason)}


def event_dicts(events: Iterable) -> list[dict]:
    return [event_dict(e) for e in events]


def ended_by_limit(event) -> bool:
    """True when a limit of the core (Mach, ground, speed) ended the maneuver: its LIMIT
    event. The core then does not take the step, and its flagged last state comes one step
    later with the same time."""
    return int(event.event) == EventKind.LIMIT


def final_step(event) -> int:
    """The step of a maneuver's last state, from its closing (END/ABORT/LIMIT) event."""
    return int(event.step) + (1 if ended_by_limit(event) else 0)


def as_flown(states: Sequence) -> list:
    """The states of one maneuver, in step order, shaped as the headless run's history
    (:meth:`agility_sim.maneuvers.runner.FlightRun.single`): of a last state held twice (a
    limit ended the run) only the flagged one is kept."""
    out = sorted(states, key=lambda m: int(m.step))
    if len(out) >= 2 and float(out[-1].time_s) == float(out[-2].time_s):
        del out[-2]
    return out
