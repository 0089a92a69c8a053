"""Entry point of the ``draggn`` command: argument parsing and error reporting.

Each sub-command lives in its own module of this package and exposes
``register(subparsers)``, which adds its parser and sets ``handler`` to a function taking
the parsed arguments and returning an exit code. Handlers talk to the public Python API only.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from draggn import __version__
from draggn.errors import DraggnError

#: modules that contribute sub-commands, in the order ``draggn --help`` lists them
COMMAND_MODULES: tuple[str, ...] = (
    "draggn.cli.world_commands",
    "draggn.cli.data_commands",
    "draggn.cli.model_commands",
    "draggn.cli.run_command",
    "draggn.cli.plan_command",
)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="draggn",
        description="Command a robot in plain English in Cleanup World (DRAGGN).",
    )
    parser.add_argument("--version", action="version", version=f"draggn {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for module_name in COMMAND_MODULES:
        importlib.import_module(module_name).register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.handler(args) or 0)
    except DraggnError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
