"""``draggn plan --ltl``: temporal goals from the command line, and their errors on one line."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from draggn.cli import main as cli
from draggn.grounding.temporal import bind_formula
from draggn.planning import plan
from draggn.world import load_world
from draggn.world.ltl import parse_formula, say


@pytest.fixture(autouse=True)
def _only_plan_command(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(cli, "COMMAND_MODULES", {"plan": "draggn.cli.plan_command"})


def _run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("text", ["& F R G ! C", "F red & G !green"])
@pytest.mark.parametrize("planner", ["astar", "bfs"])
def test_json_has_the_formula_and_the_plan(
    capsys: pytest.CaptureFixture[str], text: str, planner: str
) -> None:
    argv = ("plan", "--ltl", text, "--layout", "four-rooms", "--planner", planner, "--json")
    code, out, _ = _run(capsys, *argv)
    assert code == 0
    payload = json.loads(out)
    assert payload["ltl"] == "& F R G ! C"
    assert payload["ltl_readable"] == "F red & G !green"
    assert payload["status"] == "solved"
    state = load_world("four-rooms")
    expected = plan(state, bind_formula(parse_formula(text), state))
    assert payload["length"] == expected.length == len(payload["actions"])


def test_human_output_says_the_formula_status_and_plan(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = _run(capsys, "plan", "--ltl", "& F R G ! C", "--layout", "four-rooms")
    assert code == 0
    assert f"in words: {say(parse_formula('& F R G ! C'))}" in out
    assert "reach the red room, never entering the green room" in out
    assert "status: solved" in out and "plan (10 actions): south" in out


def test_unsatisfiable_formula_is_an_answer_with_the_reason(
    capsys: pytest.CaptureFixture[str],
) -> None:
    code, out, _ = _run(capsys, "plan", "--ltl", "& F C G ! R")
    assert code == 0
    reason = "no run reaches the green room without entering the red room"
    assert f"status: unsatisfiable ({reason})" in out


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (("--ltl", "& F C"), "ends early"),
        (("--ltl", "F purple"), "purple"),
        (("--ltl", "F Y"), "no yellow room"),  # the classic world has no yellow room
        (("--ltl", "F lamp:red", "--layout", "four-rooms"), "block 'lamp'"),
        (("--ltl", "F X", "--layout", "no/such/file.json"), "no such layout file"),
    ],
)
def test_bad_formulas_are_one_line_errors(
    capsys: pytest.CaptureFixture[str], argv: tuple[str, ...], needle: str
) -> None:
    code, out, err = _run(capsys, "plan", *argv)
    assert code == 2 and out == ""
    assert needle in err and len(err.strip().splitlines()) == 1
    assert err.startswith("error: ") and "Traceback" not in err


def test_a_spent_budget_is_an_answer(capsys: pytest.CaptureFixture[str]) -> None:
    argv = ("plan", "--ltl", "F Z", "--layout", "four-rooms", "--max-nodes", "1", "--json")
    code, out, _ = _run(capsys, *argv)
    assert code == 0 and json.loads(out)["status"] == "budget_exceeded"


def test_goal_and_formula_are_mutually_exclusive(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as stop:
        cli.main(["plan", "--ltl", "F C", "--goal", "agentInRoom agent0 room1"])
    assert stop.value.code == 2
    assert "not allowed with argument" in capsys.readouterr().err
    with pytest.raises(SystemExit) as stop:
        cli.main(["plan"])
    assert stop.value.code == 2
    assert "one of the arguments --goal --ltl is required" in capsys.readouterr().err


def test_gif_of_a_temporal_plan(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    gif = tmp_path / "plan.gif"
    argv = ("plan", "--ltl", "F & C F R", "--layout", "four-rooms", "--gif", str(gif))
    code, out, _ = _run(capsys, *argv)
    assert code == 0 and f"gif: {gif}" in out
    assert gif.read_bytes()[:6] in (b"GIF87a", b"GIF89a")
