"""``draggn run``: the JSON contract, exit codes and the GIF, through cli.main."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from PIL import Image

from draggn.cli.main import main

pytestmark = pytest.mark.xdist_group("default_model")

RUN_KEYS = {
    "text",
    "kind",
    "steps",
    "lifted_goal",
    "grounded_goal",
    "actions",
    "success",
    "final_state",
}


def _run_json(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, dict]:
    code = main(["run", *args, "--json"])
    return code, json.loads(capsys.readouterr().out)


def test_goal_command_json(default_model_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, payload = _run_json(capsys, "take the basket to the green room")
    assert code == 0
    assert set(payload) >= RUN_KEYS
    assert payload["kind"] == "goal"
    assert payload["grounded_goal"] == "blockInRoom block0 room1"
    assert payload["lifted_goal"] == "blockInRegion roomIsGreen"
    step = payload["steps"][0]
    assert {"callable_unit", "arguments", "confidence"} <= set(step)
    assert step["callable_unit"] == "blockInRoom"
    assert 0.0 <= step["confidence"] <= 1.0
    assert set(payload["final_state"]) == {"agent", "blocks"}


def test_action_command_json(default_model_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, payload = _run_json(capsys, "go up three steps")
    assert code == 0
    assert payload["kind"] == "action"
    assert payload["grounded_goal"] is None
    assert payload["actions"] == ["north", "north", "north"]
    assert payload["final_state"]["agent"]["y"] == 7  # (6, 6) -> (6, 7): the wall stops it


def test_ungroundable_exits_nonzero(
    default_model_dir: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, payload = _run_json(capsys, "go to the yellow room")
    assert code != 0
    assert payload["success"] is False
    assert "yellow" in payload["message"]


def test_human_output_and_gif(
    default_model_dir: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    gif = tmp_path / "run.gif"
    code = main(["run", "go to the red room", "--gif", str(gif)])
    out = capsys.readouterr().out
    assert code == 0
    assert "agentInRoom agent0 room0" in out
    assert "#########" in out  # the final world in ASCII
    with Image.open(gif) as image:
        assert image.n_frames == 4  # start + three moves south


def test_bad_layout_is_one_line_error(
    default_model_dir: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    broken = tmp_path / "broken.json"
    broken.write_text("{not json")
    code = main(["run", "go up", "--layout", str(broken)])
    err = capsys.readouterr().err
    assert code != 0
    assert err.startswith("error:") and err.count("\n") == 1
