"""futurex-sumo command line (SPEC §2): a thin table of the subcommands in ``harness.commands``.

Each command module has ``NAME``, ``HELP``, ``add_arguments(parser)`` and ``main(args) -> exit code``;
this file only builds the parser from them and maps bad input to exit code 2.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from harness.commands import bench, bev, build_networks, collect, compare, replay, report, run, suites, train
from harness.commands.args import EXIT_BAD_INPUT
from harness.suite import SuiteError

#: the subcommands, in the order ``--help`` lists them
COMMANDS = (run, bev, build_networks, collect, compare, report, replay, suites, train, bench)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="futurex-sumo", description="Closed-loop driving evaluation on SUMO.")
    sub = p.add_subparsers(dest="command", required=True)
    for command in COMMANDS:
        command.add_arguments(sub.add_parser(command.NAME, help=command.HELP))
    return p


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    command = next(c for c in COMMANDS if c.NAME == args.command)
    try:
        return int(command.main(args))
    except (SuiteError, FileNotFoundError) as exc:
        print(f"futurex-sumo: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
