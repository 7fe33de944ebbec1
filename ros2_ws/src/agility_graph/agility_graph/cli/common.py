"""Shared pieces of the command line: errors, aircraft loading, units, JSON output."""

from __future__ import annotations

import argparse
import math
import os
import sys

from agility_metrics.jsonio import dumps
from agility_sim.aircraft import Aircraft, load_aircraft
from agility_sim.errors import AgilityError, InputRangeError
from agility_sim.units import FT_M

ALT_FT_RANGE = (0.0, 60000.0)


class OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser whose usage errors are one line with exit code 2."""

    def error(self, message: str) -> None:  # noqa: D401 - argparse API
        sys.stderr.write(f"{self.prog}: error: {message} (see --help)\n")
        raise SystemExit(2)


def fail(message: str) -> None:
    """Print a one-line error and exit with code 2."""
    sys.stderr.write(f"agility: error: {message}\n")
    raise SystemExit(2)


def add_aircraft_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--aircraft", default="f99a",
                   help="bundled aircraft name (f99a) or path to a YAML file (default: f99a)")


def get_aircraft(name: str) -> Aircraft:
    return load_aircraft(name)


def check_altitude_ft(value: float) -> float:
    lo, hi = ALT_FT_RANGE
    if not (math.isfinite(value) and lo <= value <= hi):
        raise InputRangeError("--alt-ft", value, f"{lo:g}..{hi:g} ft")
    return value * FT_M


def check_mach(ac: Aircraft, value: float) -> float:
    if not (math.isfinite(value) and 0.05 <= value < ac.mach_max):
        raise InputRangeError("--mach", value,
                              f"0.05..{ac.mach_max:g} (the aircraft's Mach limit)")
    return value


def print_json(obj) -> None:
    sys.stdout.write(dumps(obj) + "\n")


def run_guarded(func, args) -> int:
    """Run a subcommand; user errors become one line on stderr and exit code 2."""
    try:
        return int(func(args) or 0)
    except AgilityError as exc:
        fail(str(exc))
    except KeyboardInterrupt:
        sys.stderr.write("agility: interrupted\n")
        return 130
    except BrokenPipeError:  # the reader went away (e.g. `| head`): stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 1
    return 0
