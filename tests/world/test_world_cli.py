"""``draggn execute`` / ``show`` / ``random-world``: JSON contract, exit codes, one-line errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from PIL import Image

from draggn.cli.main import main
from draggn.world import load_world, world_to_dict

FIVE_ROOMS = Path(__file__).resolve().parents[2] / "examples" / "layouts" / "five_rooms.json"


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_execute_json_contract(capsys: pytest.CaptureFixture[str]) -> None:
    # From (6, 6) facing south: south -> (6, 5); west -> (5, 5); pull faces no block.
    code, out, _ = run(
        capsys, "execute", "--layout", "classic", "--actions", "south,west,pull", "--json"
    )
    assert code == 0
    payload = json.loads(out)
    assert list(payload) == ["actions", "final_state", "true_propositions"]
    assert payload["actions"] == ["south", "west", "pull"]
    assert payload["final_state"] == {
        "agent": {"x": 5, "y": 5, "direction": "west"},
        "blocks": [{"name": "block0", "x": 2, "y": 2, "color": "red", "shape": "basket"}],
    }
    assert payload["true_propositions"] == ["agentInRoom agent0 room2", "blockInRoom block0 room0"]


def test_execute_through_a_door_into_the_red_room(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "execute", "--actions", "south,south,south", "--json")
    assert code == 0
    payload = json.loads(out)
    assert payload["final_state"]["agent"] == {"x": 6, "y": 3, "direction": "south"}
    assert payload["true_propositions"][0] == "agentInRoom agent0 room0"


def test_execute_human_output_shows_world_and_propositions(
    capsys: pytest.CaptureFixture[str],
) -> None:
    code, out, _ = run(capsys, "execute", "--actions", "south,south")
    assert code == 0
    assert "true propositions:" in out and "agentInDoor agent0 door0" in out
    assert "#########" in out  # the ASCII grid
    assert "agent0 at (6, 4) facing south" in out


def test_execute_writes_a_gif_with_one_frame_per_state(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    gif = tmp_path / "run.gif"
    code, out, err = run(
        capsys,
        "execute",
        "--actions",
        "south,west,west",
        "--gif",
        str(gif),
        "--cell",
        "8",
        "--json",
    )
    assert code == 0 and json.loads(out)["actions"] == ["south", "west", "west"]
    assert str(gif) in err
    with Image.open(gif) as image:
        assert image.n_frames == 4


def test_execute_on_a_layout_file(capsys: pytest.CaptureFixture[str]) -> None:
    # five_rooms: agent at (6, 8) facing south in the blue room; east x2 stops at the wall x = 8
    # except through door5 at (8, 7): one south first, then east twice enters the door.
    code, out, _ = run(
        capsys, "execute", "--layout", str(FIVE_ROOMS), "--actions", "south,east,east", "--json"
    )
    assert code == 0
    payload = json.loads(out)
    assert payload["final_state"]["agent"] == {"x": 8, "y": 7, "direction": "east"}
    assert "agentInDoor agent0 door5" in payload["true_propositions"]


def test_execute_with_locking_doors_is_seeded(capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["execute", "--actions", "south,south,south", "--lock", "1", "--json"]
    code, out, _ = run(capsys, *argv)
    assert code == 0
    # door0 locks when first entered: the agent stays north of it.
    assert json.loads(out)["final_state"]["agent"]["y"] == 5
    argv = ["execute", "--actions", "south," * 20, "--slip", "0.5", "--seed", "4", "--json"]
    first = run(capsys, *argv)[1]
    assert run(capsys, *argv)[1] == first


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["execute", "--actions", "south,jump"], "action 2: unknown action 'jump'"),
        (["execute", "--layout", "nowhere.json", "--actions", "south"], "no such layout file"),
        (["show", "--layout", "nowhere.json"], "no such layout file"),
        (["show", "--png", "/nonexistent-dir/x.png"], "directory /nonexistent-dir does not exist"),
        (["random-world", "--seed", "1", "--rooms", "40", "--side", "9"], "could not fit 40"),
    ],
)
def test_bad_input_exits_non_zero_with_one_line(
    capsys: pytest.CaptureFixture[str], argv: list[str], message: str
) -> None:
    code, out, err = run(capsys, *argv)
    assert code != 0 and out == ""
    assert err.startswith("error: ") and err.count("\n") == 1, err
    assert message in err and "Traceback" not in err


def test_bad_layout_file_error_names_the_object(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    d = world_to_dict(load_world("classic"))
    d["rooms"][1]["color"] = "purple"
    path = tmp_path / "layout.json"
    path.write_text(json.dumps(d), encoding="utf-8")
    code, _, err = run(capsys, "execute", "--layout", str(path), "--actions", "south")
    assert code == 2
    assert err.strip() == (
        f'error: {path}: rooms[1] \'room1\': field "color": unknown colour "purple"; '
        "allowed: blue, green, magenta, red, yellow"
    )


def test_show_json_is_a_loadable_layout(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "show", "--layout", str(FIVE_ROOMS), "--json")
    assert code == 0
    payload = json.loads(out)
    assert payload["world"] == json.loads(FIVE_ROOMS.read_text(encoding="utf-8"))
    assert "agentInRoom agent0 room3" in payload["true_propositions"]


def test_show_png(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    png = tmp_path / "classic.png"
    code, out, _ = run(capsys, "show", "--png", str(png), "--cell", "10")
    assert code == 0 and "room2 (blue)" in out
    with Image.open(png) as image:
        assert image.format == "PNG" and image.width == 90 and image.height > 90  # title band


def test_random_world_is_seeded_and_saved(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out_file = tmp_path / "r.json"
    argv = ["random-world", "--seed", "5", "--rooms", "4", "--blocks", "2", "--side", "11"]
    code, out, _ = run(capsys, *argv, "--out", str(out_file), "--json")
    assert code == 0
    assert json.loads(out) == world_to_dict(load_world(out_file))
    assert run(capsys, *argv, "--json")[1] == out
    assert len(json.loads(out)["rooms"]) == 4
