"""``draggn plan``: JSON contract, unsatisfiable answers, errors on one line, GIF output."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from draggn.cli import main as cli
from draggn.planning import plan
from draggn.world import Goal, save_world


@pytest.fixture(autouse=True)
def _only_plan_command(monkeypatch: pytest.MonkeyPatch) -> None:
    """Run the real entry point with just this command (others are tested elsewhere)."""
    monkeypatch.setattr(cli, "COMMAND_MODULES", {"plan": "draggn.cli.plan_command"})


def _run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("planner", ["astar", "bfs"])
def test_json_output_has_the_contract(
    capsys: pytest.CaptureFixture[str], classic, planner: str
) -> None:
    goal = "blockInRoom block0 room1"
    code, out, _ = _run(capsys, "plan", "--goal", goal, "--json", "--planner", planner)
    assert code == 0
    payload = json.loads(out)
    assert {"goal", "status", "actions", "length", "expanded", "seconds"} <= payload.keys()
    assert payload["status"] == "solved"
    expected = plan(classic, Goal.parse(goal))
    assert payload["length"] == expected.length == len(payload["actions"])
    assert all(a == a.lower() for a in payload["actions"])


def test_unsatisfiable_is_an_answer(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = _run(capsys, "plan", "--goal", "roomIsBlue room0", "--json")
    assert code == 0
    assert json.loads(out)["status"] == "unsatisfiable"


def test_budget_is_reported(capsys: pytest.CaptureFixture[str]) -> None:
    argv = ("plan", "--goal", "blockInRoom block0 room2", "--max-nodes", "2", "--json")
    code, out, _ = _run(capsys, *argv)
    assert code == 0
    assert json.loads(out)["status"] == "budget_exceeded"


def test_unknown_object_is_a_one_line_error(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _run(capsys, "plan", "--goal", "blockInRoom block3 room1")
    assert code != 0
    assert out == ""
    assert "block3" in err and len(err.strip().splitlines()) == 1


def test_human_output_shows_status_plan_and_final_world(
    capsys: pytest.CaptureFixture[str],
) -> None:
    code, out, _ = _run(capsys, "plan", "--goal", "agentInRoom agent0 room0")
    assert code == 0
    assert "status: solved" in out
    assert "south, south, south" in out
    assert "#########" in out and "agentInRoom agent0 room0" in out


def test_layout_file_and_gif(capsys: pytest.CaptureFixture[str], tmp_path: Path, classic) -> None:
    layout_file = save_world(classic, tmp_path / "world.json")
    gif = tmp_path / "plan.gif"
    argv = ("plan", "--layout", str(layout_file), "--goal", "agentInRoom agent0 room0")
    code, out, _ = _run(capsys, *argv, "--gif", str(gif), "--json")
    assert code == 0
    assert json.loads(out)["gif"] == str(gif)
    assert gif.read_bytes()[:6] in (b"GIF87a", b"GIF89a")
