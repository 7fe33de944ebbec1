"""Maneuvers as data: segments of pilot-input laws, each ended by a trigger condition."""

from agility_sim.maneuvers.library import MANEUVERS, build_maneuver, maneuver_names
from agility_sim.maneuvers.runner import FlightRun, ManeuverRunner, fly

__all__ = ["MANEUVERS", "FlightRun", "ManeuverRunner", "build_maneuver", "fly", "maneuver_names"]
