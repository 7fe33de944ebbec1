"""Errors of data reduction. Each is a one-line user-facing message (exit code 2)."""

from __future__ import annotations

from agility_sim.errors import AgilityError


class ReductionError(AgilityError):
    """Base class of the reduction errors."""


class ChannelMapError(ReductionError):
    """A malformed channel-map file: names the file, the entry and what is allowed."""


class UnreadableError(ReductionError):
    """Nothing could be read from an input (not a bag or CSV, or no usable channel)."""
