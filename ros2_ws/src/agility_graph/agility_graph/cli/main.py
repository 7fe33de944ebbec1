"""Entry point of the ``agility`` command line; subcommands live in ``*_cmd`` modules."""

from __future__ import annotations

import importlib
import pkgutil
import sys

import agility_graph.cli as pkg
from agility_graph.cli.common import OneLineParser, fail, flush_stdout, run_guarded

DESCRIPTION = """agility: a workbench for fighter-aircraft agility metrics (Fox, AFIT 1991).

Fly the thesis's maneuvers on a 3-DOF point-mass model (the F-99A, or JSBSim's F-16, F-15,
T-38, F-4N and A-4 imported by solving and flying JSBSim), through a ROS 2 node graph or
headless; compute
Herbst, Eidetics, Kalviste, Dorn, McAtee and energy-maneuverability metrics live and
offline; record runs to MCAP bags and reduce them; run the thesis's study or design-space
sweeps on Dask."""


def build_parser() -> OneLineParser:
    parser = OneLineParser(prog="agility", description=DESCRIPTION,
                           formatter_class=__import__("argparse").RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=OneLineParser)

    modules = sorted(m.name for m in pkgutil.iter_modules(pkg.__path__) if m.name.endswith("_cmd"))
    for name in modules:
        importlib.import_module(f"agility_graph.cli.{name}").register(sub)
    return parser


def _starts_a_graph(args) -> bool:
    return args.command in ("fly", "demo", "study", "replay") and not getattr(
        args, "headless", False)


def _check_domain_env(args) -> int:
    """An inherited ROS_DOMAIN_ID the DDS layer would refuse is one line, before any node
    (the launcher's own rule, ``domains.check_environment``). Imported here: the launcher
    package loads rclpy, which commands that start no graph do not need."""
    from agility_graph.launcher.domains import DomainError, check_environment

    try:
        check_environment()
    except DomainError as exc:
        fail(str(exc))
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    if _starts_a_graph(args):
        run_guarded(_check_domain_env, args)
    code = run_guarded(args.func, args)
    return flush_stdout() or code


if __name__ == "__main__":
    sys.exit(main())
