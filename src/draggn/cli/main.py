"""Entry point of the ``draggn`` command: argument parsing and error reporting.

Each sub-command lives in its own module of this package and exposes
``register(subparsers)``, which adds its parser and sets ``handler`` to a function taking
the parsed arguments and returning an exit code. Handlers talk to the public Python API only.
"""

from __future__ import annotations

import argparse
import importlib
import sys
import warnings
from collections.abc import Sequence
from typing import TextIO

from draggn import __version__
from draggn.cli.output import print_text
from draggn.errors import DraggnError, DraggnWarning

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
    "sweep": "draggn.cli.sweep_command",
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
    """Run one command; every way it can end is an exit code and at most one line on stderr.

    Ctrl-C is caught around everything, parsing and the imports it triggers included (the
    first import of torch takes seconds), so it never prints a traceback.
    """
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("always", DraggnWarning)
            warnings.showwarning = _show_warning
            return _run(list(sys.argv[1:] if argv is None else argv))
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


def _run(arguments: list[str]) -> int:
    parser = build_parser(arguments)
    args = parser.parse_args(arguments)
    try:
        return int(args.handler(args) or 0)
    except DraggnError as error:
        print_text(f"error: {error}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        return 0


_default_showwarning = warnings.showwarning


def _show_warning(
    message: Warning | str,
    category: type[Warning],
    filename: str,
    lineno: int,
    file: TextIO | None = None,
    line: str | None = None,
) -> None:
    """draggn's own warnings as one ``warning:`` line; any other as Python shows it."""
    if issubclass(category, DraggnWarning):
        print_text(f"warning: {message}", file=sys.stderr)
    else:
        _default_showwarning(message, category, filename, lineno, file, line)


if __name__ == "__main__":
    sys.exit(main())
