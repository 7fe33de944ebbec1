"""Errors of the agility core. Each carries a one-line message for the user."""

from __future__ import annotations


class AgilityError(Exception):
    """Base class: a user-facing error reported as one line with exit code 2."""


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
