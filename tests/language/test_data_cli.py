"""``draggn data stats`` and ``draggn data synth`` through the argument parser."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

import pytest

from draggn.cli.main import main
from draggn.language.readers import read_tsv


def run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    """Run a ``data`` sub-command through ``draggn``'s entry point."""
    code = main(argv)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


RELEASE_PARTS = {
    "train_actions": [("go up three", "Up 3"), ("west three", "West 3")],
    "train_goals": [(["go", "to", "the", "pink", "room"], "agentInRegion  roomIsRed")],
    "test_actions": [("go down", "Down 1"), ("go sideways", "Left 1")],
    "test_goals": [(["go", "to", "green"], "agentInRegion roomIsGreen")],
}


@pytest.fixture()
def release(tmp_path: Path, write_release: Callable[..., None]) -> Path:
    """A tiny release in both layouts under the returned folder, with a compound file."""
    write_release(tmp_path, RELEASE_PARTS)
    (tmp_path / "tsv" / "compound").mkdir()
    (tmp_path / "tsv" / "compound" / "segmented_commands.tsv").write_text(
        "segmented_text\tsegment_labels\treward_function\n"
        "go down | left two\tDown 1 | Left 2\tagentInRoom agent0 room1\n"
        "oops\tDELETED\tagentInRoom agent0 room1\n",
        encoding="utf-8",
    )
    return tmp_path


def test_stats_json_shape_and_counts(release: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(["data", "stats", "--data", str(release / "tsv"), "--json"], capsys)
    assert code == 0
    stats = json.loads(out)
    assert stats["splits"]["standard"] == {
        "train": {"action": 2, "goal": 1},
        "test": {"action": 2, "goal": 1},
    }
    assert stats["splits"]["compound"] == {"all": 1, "skipped": 1}
    # train words: go up three west to the pink room
    assert stats["vocabulary"] == 8
    # test tokens: go down / go sideways / go to green -> down, sideways, green unseen
    assert stats["oov_rate"]["standard"]["all"] == pytest.approx(3 / 7)
    assert stats["labels"]["Left 3"] == 1 and stats["labels"]["Left 1"] == 1
    assert [row["label"] for row in stats["aliased"]] == ["West 3", "West 3"]
    assert len(stats["skipped"]) == 1 and "segmented_commands.tsv:3" in stats["skipped"][0]


def test_both_layouts_same_counts(release: Path, capsys: pytest.CaptureFixture[str]) -> None:
    results = {}
    for layout in ("tsv", "original"):
        _, out, _ = run(["data", "stats", "--data", str(release / layout), "--json"], capsys)
        results[layout] = json.loads(out)
    assert results["original"]["splits"]["compound"] is None
    for key in ("vocabulary", "oov_rate", "labels"):
        assert results["tsv"][key] == results["original"][key]
    for split in ("standard", "unseen"):
        assert results["tsv"]["splits"][split] == results["original"]["splits"][split]


def test_stats_human_table(release: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(["data", "stats", "--data", str(release / "original")], capsys)
    assert code == 0
    assert "standard" in out and "none in this layout" in out and "West 3" in out


def test_stats_file(release: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pik = release / "original" / "vanilla" / "train_actions.pik"
    code, out, _ = run(["data", "stats", "--file", str(pik), "--json"], capsys)
    stats = json.loads(out)
    assert code == 0 and stats["examples"] == 2 and stats["kinds"]["action"] == 2


def test_stats_bad_input_is_one_line_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, _, err = run(["data", "stats", "--data", str(tmp_path)], capsys)
    assert code == 2 and err.count("\n") == 1 and "not a command data directory" in err
    bad = tmp_path / "bad.tsv"
    bad.write_text("nope\n", encoding="utf-8")
    code, _, err = run(["data", "stats", "--file", str(bad)], capsys)
    assert code == 2 and "bad.tsv:1" in err


def test_synth_writes_readable_tsv(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out_file = tmp_path / "out" / "synth.tsv"
    argv = ["data", "synth", "--n", "120", "--seed", "4", "--out", str(out_file), "--json"]
    code, out, _ = run(argv, capsys)
    assert code == 0
    summary = json.loads(out)
    examples = read_tsv(out_file)
    assert summary["examples"] == len(examples) == 120
    assert sum(summary["kinds"].values()) == 120
    first = out_file.read_bytes()
    run(argv, capsys)
    assert out_file.read_bytes() == first  # same seed, same file
    assert sorted(p.name for p in out_file.parent.iterdir()) == ["synth.tsv"]


def test_synth_segmented_keeps_boundaries(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out_file = tmp_path / "seg.tsv"
    run(
        ["data", "synth", "--n", "200", "--seed", "1", "--out", str(out_file), "--segmented"],
        capsys,
    )
    examples = read_tsv(out_file)
    compound = [e for e in examples if e.task.is_compound]
    assert compound and all(len(e.segments) == len(e.task.steps) for e in compound)


def test_synth_layout_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from draggn.constants import Color
    from draggn.world import Room, State, classic_state
    from draggn.world.io import save_world

    state = classic_state()
    rooms = tuple(
        Room(r.name, top=r.top, left=r.left, bottom=r.bottom, right=r.right, color=c)
        for r, c in zip(state.layout.rooms, (Color.YELLOW, Color.MAGENTA, Color.GREEN), strict=True)
    )
    layout = type(state.layout)(
        "custom", state.layout.width, state.layout.height, rooms, state.layout.doors
    )
    path = save_world(State(layout, state.agent, state.blocks), tmp_path / "world.json")
    out_file = tmp_path / "w.tsv"
    code, _, err = run(
        [
            "data",
            "synth",
            "--n",
            "300",
            "--seed",
            "2",
            "--layout",
            str(path),
            "--out",
            str(out_file),
        ],
        capsys,
    )
    assert code == 0, err
    labels = {e.label for e in read_tsv(out_file)}
    assert any("roomIsYellow" in label for label in labels)
    assert not any("roomIsRed" in label or "roomIsBlue" in label for label in labels)


def test_synth_bad_layout(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run(
        [
            "data",
            "synth",
            "--n",
            "3",
            "--seed",
            "2",
            "--layout",
            str(tmp_path / "no.json"),
            "--out",
            str(tmp_path / "x.tsv"),
        ],
        capsys,
    )
    assert code == 2 and "no such layout" in err
    assert not (tmp_path / "x.tsv").exists()


@pytest.mark.parametrize("argv", [["--n", "0"], ["--n", "x"], ["--n", "5", "--typo-rate", "3"]])
def test_synth_argument_errors(tmp_path: Path, argv: list[str]) -> None:
    with pytest.raises(SystemExit):
        main(["data", "synth", "--seed", "1", "--out", str(tmp_path / "a.tsv"), *argv])


def test_real_stats_both_layouts(real_data_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _, tsv_out, _ = run(["data", "stats", "--data", str(real_data_dir), "--json"], capsys)
    _, pik_out, _ = run(
        ["data", "stats", "--data", str(real_data_dir / "original"), "--json"], capsys
    )
    tsv, pik = json.loads(tsv_out), json.loads(pik_out)
    assert tsv["splits"]["standard"] == {
        "train": {"action": 2660, "goal": 1017},
        "test": {"action": 295, "goal": 114},
    }
    assert tsv["splits"]["unseen"] == {
        "train": {"action": 2889, "goal": 942},
        "test": {"action": 66, "goal": 189},
    }
    assert tsv["splits"]["compound"]["all"] + tsv["splits"]["compound"]["skipped"] == 629
    assert pik["splits"]["compound"] is None
    for key in ("vocabulary", "oov_rate", "labels"):
        assert tsv[key] == pik[key]
