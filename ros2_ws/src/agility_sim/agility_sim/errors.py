"""Errors of the agility core. Each carries a one-line message for the user."""

from __future__ import annotations

#: Longest message of a user-facing error [characters]; a longer one is cut with "..."
MAX_MESSAGE = 600


def one_line(text: str, limit: int = MAX_MESSAGE) -> str:
    """``text`` on one line (line breaks and runs of blanks become one space), at most
    ``limit`` characters: a third-party parser's multi-line report stays one line."""
    flat = " ".join(str(text).split())
    return flat if len(flat) <= limit else flat[:limit - 3] + "..."


class AgilityError(Exception):
    """Base class: a user-facing error reported as one line with exit code 2 (the message
    is made one line here, whatever a wrapped library said)."""

    def __init__(self, *args: object) -> None:
        if args and isinstance(args[0], str):
            args = (one_line(args[0]), *args[1:])
        super().__init__(*args)


class AircraftFileError(AgilityError):
    """A malformed aircraft file: names the file, the field and the allowed range."""

    def __init__(self, source: str, field: str, problem: str) -> None:
        super().__init__(f"{source}: field '{field}': {problem}")
        self.source = source
        self.field = field


class InputRangeError(AgilityError):
    """A condition, parameter or command outside its allowed range."""

    def __init__(self, name: str, value: object, allowed: str) -> None:
        super().__init__(f"{name}={value!r} is out of range; allowed: {allowed}")
        self.name = name


class UnknownNameError(AgilityError):
    """An unknown maneuver, parameter or aircraft name."""

    def __init__(self, kind: str, name: str, known: list[str]) -> None:
        super().__init__(f"unknown {kind} '{name}'; known: {', '.join(sorted(known))}")
