"""Shared pieces of the command line: errors, aircraft loading, units, JSON output."""

from __future__ import annotations

import argparse
import math
import os
import re
import sys
import tempfile
from pathlib import Path

from agility_metrics.jsonio import dumps
from agility_sim.aircraft import BUNDLED_DIR, Aircraft, load_aircraft
from agility_sim.errors import AgilityError, InputRangeError
from agility_sim.input_files import refuse_overwrite
from agility_sim.units import FT_M

ALT_FT_RANGE = (0.0, 60000.0)


#: What argparse must take as a negative number (a value), not an option: any float
#: literal with a minus sign, exponents and -inf/-nan included (argparse's own pattern
#: misses ``-1e6``, so ``--alt-ft -1e6`` would fail as "expected one argument").
NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|infinity|nan)$",
                             re.IGNORECASE)


class OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser whose usage errors are one line with exit code 2, and which takes
    every negative number as a value."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = NEGATIVE_NUMBER

    def error(self, message: str) -> None:  # noqa: D401 - argparse API
        sys.stderr.write(f"{self.prog}: error: {message} (see --help)\n")
        raise SystemExit(2)


def fail(message: str) -> None:
    """Print a one-line error and exit with code 2."""
    sys.stderr.write(f"agility: error: {message}\n")
    raise SystemExit(2)


def add_aircraft_arg(p: argparse.ArgumentParser) -> None:
    names = ", ".join(sorted(f.stem for f in BUNDLED_DIR.glob("*.yaml")))
    p.add_argument("--aircraft", default="f99a",
                   help=f"bundled aircraft name ({names}; 'agility aircraft list') or path "
                        "to a YAML file (default: f99a)")


def add_domain_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--domain-id", metavar="N", default=None,
                   help="graph mode: join ROS domain N (0..232) on purpose; by default every "
                        "run gets a private domain of its own, discovery on this host only")


def graph_domain(args) -> int | None:
    """The graph run's domain: --domain-id N, or None for a private one. The inherited
    ROS_DOMAIN_ID is checked too; either bad value is a one-line error, exit 2."""
    from agility_graph.launcher.domains import DomainError, check_environment, parse_domain_id

    try:
        check_environment()
        value = getattr(args, "domain_id", None)
        return None if value is None else parse_domain_id(value)
    except DomainError as exc:
        fail(str(exc))
    return None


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
    text = dumps(obj) + "\n"
    try:
        sys.stdout.write(text)
        sys.stdout.flush()
    except BrokenPipeError:
        raise
    except OSError as exc:
        _silence_stdout()
        raise AgilityError(f"cannot write the JSON output: {exc.strerror}") from None


def _silence_stdout() -> None:
    """Point stdout at /dev/null: after a failed write, the exit's flush must not fail too."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())
    os.close(devnull)


def flush_stdout() -> int:
    """Flush stdout at the end of a command: 0, or 2 with one line if the device refused."""
    try:
        sys.stdout.flush()
    except BrokenPipeError:
        _silence_stdout()
        return 1
    except OSError as exc:
        _silence_stdout()
        sys.stderr.write(f"agility: error: cannot write the output: {exc.strerror}\n")
        return 2
    return 0


def check_output_path(path: str, option: str, inputs=()) -> None:
    """Fail (one line) unless ``path`` can be created as an output: not one of ``inputs``,
    under a directory (the nearest existing ancestor) that this process can write in."""
    refuse_overwrite(path, inputs, option)
    p = Path(os.path.abspath(path))
    anc = p.parent
    while not anc.exists() and anc != anc.parent:
        anc = anc.parent
    if not anc.is_dir():
        fail(f"{option} {path}: {anc} is not a directory")
    try:
        tempfile.TemporaryDirectory(dir=anc, prefix=".agility-probe-").cleanup()
    except OSError as exc:
        fail(f"{option} {path}: cannot create anything in {anc}: {exc.strerror}")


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
        _silence_stdout()
        return 1
    except OSError as exc:  # an output the system refused (full device, gone directory)
        if exc.filename is None:
            _silence_stdout()
        where = f"{exc.filename}: cannot write" if exc.filename else "cannot write the output"
        fail(f"{where}: {exc.strerror or exc}")
    return 0
