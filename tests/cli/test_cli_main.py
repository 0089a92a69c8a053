"""The command dispatcher: every command is mapped to the module that registers it."""

from __future__ import annotations

import argparse
import importlib
import subprocess
import sys

import pytest

from draggn.cli.main import COMMAND_MODULES, build_parser, main


def _registered(module_name: str) -> set[str]:
    parser = argparse.ArgumentParser()
    subparsers = parser.add_subparsers()
    importlib.import_module(module_name).register(subparsers)
    return set(subparsers.choices)


@pytest.mark.parametrize("module_name", sorted(set(COMMAND_MODULES.values())))
def test_map_matches_what_modules_register(module_name: str) -> None:
    mapped = {c for c, m in COMMAND_MODULES.items() if m == module_name}
    assert _registered(module_name) == mapped


@pytest.mark.parametrize("command", sorted(COMMAND_MODULES))
def test_each_command_parses_its_help(command: str, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as stop:
        main([command, "--help"])
    assert stop.value.code == 0
    assert command in capsys.readouterr().out


def test_unknown_command_lists_all(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as stop:
        main(["fly"])
    assert stop.value.code == 2
    err = capsys.readouterr().err
    for command in COMMAND_MODULES:
        assert command in err


def test_world_commands_do_not_import_torch() -> None:
    code = (
        "import sys\n"
        "from draggn.cli.main import main\n"
        "main(['execute', '--actions', 'south'])\n"
        "assert 'torch' not in sys.modules, 'execute imported torch'\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def test_parser_for_help_has_every_command() -> None:
    parser = build_parser(["--help"])
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    assert set(sub.choices) == set(COMMAND_MODULES)


@pytest.mark.parametrize("command", [["show"], ["execute", "--actions", "south"]])
def test_names_with_control_characters_reach_the_terminal_escaped(
    tmp_path, capsys, command
) -> None:
    import json

    from draggn.world import classic_state
    from draggn.world.io import world_to_dict

    document = world_to_dict(classic_state())
    document["name"] = "evil\x1b[2J\u202e"
    layout = tmp_path / "hostile.json"
    layout.write_text(json.dumps(document))
    assert main([*command, "--layout", str(layout)]) == 0
    out, err = capsys.readouterr()
    assert "\x1b" not in out + err and "\u202e" not in out + err
    assert "evil\\x1b[2J\\u202e" in out


def test_an_error_line_naming_a_hostile_path_is_escaped(tmp_path, capsys) -> None:
    assert main(["show", "--layout", str(tmp_path / "no\x1b[2Jsuch.json")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "\x1b" not in err and "\\x1b[2J" in err
