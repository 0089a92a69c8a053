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

#: module of each sub-command, in the order ``draggn --help`` lists them. Only the module of
#: the command being run is imported, so ``draggn execute`` never pays for loading torch.
COMMAND_MODULES: dict[str, str] = {
    "execute": "draggn.cli.world_commands",
    "show": "draggn.cli.world_commands",
    "random-world": "draggn.cli.world_commands",
    "plan": "draggn.cli.plan_command",
    "run": "draggn.cli.run_command",
    "serve": "draggn.cli.serve_command",
    "data": "draggn.cli.data_commands",
    "train": "draggn.cli.model_commands",
    "evaluate": "draggn.cli.model_commands",
    "reproduce": "draggn.cli.model_commands",
}


def _modules_for(argv: Sequence[str]) -> list[str]:
    """The modules to import: the chosen command's, or all of them for help and errors."""
    command = next((arg for arg in argv if not arg.startswith("-")), None)
    if command in COMMAND_MODULES:
        return [COMMAND_MODULES[command]]
    return list(dict.fromkeys(COMMAND_MODULES.values()))


def build_parser(argv: Sequence[str] = ()) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="draggn",
        description="Command a robot in plain English in Cleanup World (DRAGGN).",
    )
    parser.add_argument("--version", action="version", version=f"draggn {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for module_name in _modules_for(argv):
        importlib.import_module(module_name).register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    arguments = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(arguments)
    args = parser.parse_args(arguments)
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
