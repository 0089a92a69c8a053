"""Execution success: the whole pipeline's behaviour judged against what each label means."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.cli.main import main
from draggn.language.readers import Example
from draggn.language.schema import parse_label
from draggn.pipeline import Predictor
from draggn.pipeline.success import execution_success
from draggn.world import classic_state, load_world

pytestmark = pytest.mark.xdist_group("default_model")

EXAMPLES = {
    "goal right": ("go to the red room", "agentInRegion roomIsRed"),
    "goal wrong": ("go to the red room", "agentInRegion roomIsGreen"),
    "block goal": ("take the basket to the green room", "blockInRegion roomIsGreen"),
    "actions right": ("go up three steps", "Up 3"),
    "actions wrong": ("go up three steps", "Up 2"),
    "refused, goal already holds": ("the quick brown fox", "agentInRegion roomIsBlue"),
}
#: which of EXAMPLES the default model's robot carries out as labelled
EXECUTED = {"goal right", "block goal", "actions right"}


def example(name: str) -> Example:
    text, label = EXAMPLES[name]
    return Example(text, parse_label(label), "test", 1)


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_each_example_is_judged_by_what_its_label_means(predictor: Predictor, name: str) -> None:
    report = execution_success(predictor, [example(name)])
    assert report.executed.correct == (name in EXECUTED)
    assert report.label_executed.correct == 1
    assert len(report.failures) == 1 - report.executed.correct


def test_failures_say_what_was_wanted_and_what_happened(predictor: Predictor) -> None:
    names = ["goal wrong", "actions wrong", "refused, goal already holds"]
    failures = execution_success(predictor, [example(n) for n in names]).failures
    assert [f.expected for f in failures] == [
        "agentInRoom agent0 room1",
        "actions: north, north",
        "agentInRoom agent0 room2",
    ]
    assert "ended with agentInRoom agent0 room0" in failures[0].happened
    assert failures[1].happened.startswith("actions: north, north, north;")
    assert failures[2].happened.startswith("failed: not understood")


def test_a_label_the_world_cannot_carry_out_is_counted(predictor: Predictor) -> None:
    yellow = Example("go to the yellow room", parse_label("agentInRegion roomIsYellow"), "t", 1)
    report = execution_success(predictor, [yellow, example("goal right")], classic_state())
    assert (report.executed.correct, report.label_executed.correct) == (1, 1)
    [failure] = report.failures
    assert failure.expected.startswith("agentInRegion roomIsYellow, which this world cannot")
    assert "no yellow room" in failure.expected


@settings(max_examples=15)
@given(st.lists(st.sampled_from(sorted(EXAMPLES)), max_size=6))
def test_counts_add_up(predictor: Predictor, names: list[str]) -> None:
    report = execution_success(predictor, [example(n) for n in names])
    assert report.executed.total == report.label_executed.total == len(names)
    assert report.executed.correct == sum(n in EXECUTED for n in names)
    assert len(report.failures) == len(names) - report.executed.correct


FIVE_ROOMS = Path(__file__).parents[2] / "examples/layouts/five_rooms.json"


def test_another_world_is_used_when_given(predictor: Predictor) -> None:
    report = execution_success(predictor, [example("actions right")], load_world(str(FIVE_ROOMS)))
    assert report.executed.correct == 1  # the label's actions, executed in that world


@pytest.mark.parametrize(
    "text, label_executes",
    [
        ("take the yellow chair to the green room", True),  # the text says which block
        ("take the block to the green room", False),  # four blocks: the label alone is vague
    ],
)
def test_labels_use_their_text_to_pick_a_block(
    predictor: Predictor, text: str, label_executes: bool
) -> None:
    labelled = Example(text, parse_label("blockInRegion roomIsGreen"), "t", 1)
    report = execution_success(predictor, [labelled], load_world(str(FIVE_ROOMS)))
    assert report.label_executed.correct == label_executes
    if not label_executes:
        assert "several blocks match" in report.failures[0].expected


def _write_tsv(path: Path, names: list[str]) -> Path:
    rows = ["text\tlabel", *(f"{EXAMPLES[n][0]}\t{EXAMPLES[n][1]}" for n in names)]
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return path


def test_cli_execute_json(default_model_dir, tmp_path, capsys) -> None:
    tsv = _write_tsv(tmp_path / "cmds.tsv", ["goal right", "goal wrong", "actions right"])
    argv = ["evaluate", "--model", str(default_model_dir), "--file", str(tsv), "--execute"]
    assert main([*argv, "--json"]) == 0
    payload = json.loads(capsys.readouterr().out)
    assert payload["columns"]["executed"] == {"correct": 2, "total": 3, "accuracy": 2 / 3}
    assert payload["columns"]["label_executed"]["correct"] == 3
    assert {"exact", "primitive"} <= set(payload["columns"])
    assert [f["text"] for f in payload["execution_failures"]] == ["go to the red room"]


def test_cli_execute_human_output_with_the_default_model(default_model_dir, tmp_path, capsys):
    tsv = _write_tsv(tmp_path / "cmds.tsv", ["goal wrong", "block goal"])
    assert main(["evaluate", "--file", str(tsv), "--execute"]) == 0  # no --model: the default
    out = capsys.readouterr().out
    assert "executed         50.0%  (1/2)" in out
    assert "1 not executed as meant" in out
    assert "expected agentInRoom agent0 room1" in out


@pytest.mark.realdata
def test_cli_execute_scores_each_test_set_of_a_split(default_model_dir, real_data_dir, capsys):
    argv = ["evaluate", "--model", str(default_model_dir), "--data", str(real_data_dir)]
    assert main([*argv, "--split", "unseen", "--execute", "--json"]) == 0
    columns = json.loads(capsys.readouterr().out)["columns"]
    assert set(columns) == {
        "unseen", "unseen_goal", "unseen_executed", "unseen_label_executed", "unseen_asked",
        "unseen_goal_executed", "unseen_goal_label_executed", "unseen_goal_asked",
    }  # fmt: skip
    for part in ("unseen", "unseen_goal"):
        assert columns[f"{part}_executed"]["total"] == columns[part]["total"]
        assert columns[f"{part}_label_executed"]["accuracy"] == 1.0  # the classic world's labels
    assert columns["unseen_executed"]["accuracy"] >= 0.8  # measured 97.0%


def test_cli_draws_the_missed_executions(default_model_dir, tmp_path, capsys) -> None:
    tsv = _write_tsv(tmp_path / "cmds.tsv", ["goal wrong", "goal right", "actions wrong"])
    gifs = tmp_path / "gifs"
    argv = ["evaluate", "--model", str(default_model_dir), "--file", str(tsv)]
    assert main([*argv, "--execute", "--failure-gifs", str(gifs)]) == 0
    assert sorted(p.name for p in gifs.iterdir()) == ["missed-01.gif", "missed-02.gif"]
    assert all(p.read_bytes()[:6] == b"GIF89a" for p in gifs.iterdir())
    assert f"{gifs / 'missed-01.gif'}: 'go to the red room'" in capsys.readouterr().err
    assert main([*argv, "--failure-gifs", str(gifs)]) == 2
    assert "--failure-gifs needs --execute" in capsys.readouterr().err
