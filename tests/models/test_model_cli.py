"""The train / evaluate / reproduce commands, end to end on the tiny fixture data."""

from __future__ import annotations

import json

import pytest

from draggn.cli.main import main
from draggn.models import load_model


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def run_evaluate(capsys, model, *argv: str) -> tuple[int, str, str]:
    return run(capsys, "evaluate", "--model", str(model), *argv)


@pytest.fixture(scope="module")
def cli_model(tiny_data_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "model"
    code = main(
        [
            "train",
            "--arch",
            "i-draggn",
            "--data",
            str(tiny_data_dir),
            "--split",
            "standard",
            "--seed",
            "1",
            "--epochs",
            "2",
            "--quiet",
            "--out",
            str(out),
        ]
    )
    assert code == 0
    return out


def test_train_writes_a_loadable_model(cli_model):
    model = load_model(cli_model)
    assert model.arch.value == "i-draggn"
    assert len(model.metrics["epochs"]) == 2
    assert model.metrics["seed"] == 1


def test_train_on_synthetic_commands_json(capsys, tmp_path):
    out = tmp_path / "synthetic"
    code, stdout, _ = run(
        capsys,
        "train",
        "--arch",
        "single-rnn",
        "--synthetic",
        "60",
        "--seed",
        "0",
        "--epochs",
        "1",
        "--quiet",
        "--json",
        "--out",
        str(out),
    )
    assert code == 0
    payload = json.loads(stdout)
    assert payload["epochs"] == 1 and payload["interrupted"] is False
    assert "synthetic" in load_model(out).metrics["data"]["description"]


def test_evaluate_split_json_contract(capsys, cli_model, tiny_data_dir):
    code, stdout, _ = run_evaluate(
        capsys, cli_model, "--data", str(tiny_data_dir), "--split", "unseen", "--json"
    )
    assert code == 0
    payload = json.loads(stdout)
    assert list(payload["columns"]) == ["unseen", "unseen_goal"]
    for column in payload["columns"].values():
        assert column["accuracy"] == pytest.approx(column["correct"] / column["total"])
    assert all(set(e) == {"text", "expected", "predicted"} for e in payload["errors"])


def test_evaluate_file_of_segmented_commands(capsys, cli_model, tmp_path):
    path = tmp_path / "compound.tsv"
    path.write_text(
        "segmented_text\tsegment_labels\treward_function\n"
        "go up two steps | then move three down\tUp 2 | Down 3\tagentInRoom agent0 room1\n"
        "go left one steps\tLeft 1\tagentInRoom agent0 room1\n",
        encoding="utf-8",
    )
    for mode in ("rules", "annotated", "none"):
        code, stdout, _ = run_evaluate(
            capsys, cli_model, "--file", str(path), "--segments", mode, "--json"
        )
        assert code == 0
        columns = json.loads(stdout)["columns"]
        assert list(columns) == ["exact", "primitive"]
        assert columns["exact"]["total"] == 2


def test_evaluate_human_output(capsys, cli_model, tiny_data_dir):
    code, stdout, _ = run_evaluate(
        capsys, cli_model, "--data", str(tiny_data_dir), "--split", "standard"
    )
    assert code == 0
    assert stdout.splitlines()[0].startswith("action")


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--split", "standard"], "--split goes with --data"),
        (["--data", "{data}"], "--data needs --split"),
    ],
)
def test_evaluate_argument_errors(capsys, cli_model, tiny_data_dir, tmp_path, argv, message):
    argv = [a.replace("{data}", str(tiny_data_dir)) for a in argv]
    if "--data" not in argv:
        argv += ["--file", str(tmp_path / "x.tsv")]
    code, _, err = run_evaluate(capsys, cli_model, *argv)
    assert code == 2
    assert message in err


def test_reproduce_writes_tables_and_resumes(capsys, tiny_data_dir, tmp_path):
    out = tmp_path / "repro"
    argv = [
        "reproduce",
        "--data",
        str(tiny_data_dir),
        "--seeds",
        "0,1",
        "--epochs",
        "1",
        "--curve-sizes",
        "20",
        "--quiet",
        "--out",
        str(out),
    ]
    code, stdout, err = run(capsys, *argv)
    assert code == 0
    assert "0 of 15 runs already finished; 15 to go in 9 job(s)" in err
    for name in ("table3.md", "table3.json"):
        assert (out / name).is_file()
    for name in ("table3.png", "learning_curve.png"):
        assert (out / name).read_bytes()[:4] == b"\x89PNG"
    summary = json.loads((out / "table3.json").read_text())
    for arch in ("single-rnn", "j-draggn", "i-draggn"):
        row = summary["table"][arch]
        assert len(row["per_seed"]["overall"]) == 2
        assert row["columns"]["unseen"]["n"] == 2
    assert summary["table"]["single-rnn"]["per_seed"]["unseen"] == [0.0, 0.0]
    assert "| single-rnn |" in stdout
    results = sorted(out.glob("runs/**/result.json"))
    stamps = [p.stat().st_mtime_ns for p in results]
    code, _, err = run(capsys, *argv)
    assert code == 0
    assert "15 of 15 runs already finished; 0 to go" in err
    assert [p.stat().st_mtime_ns for p in results] == stamps


def test_reproduce_overall_is_weighted_by_test_counts(tiny_data_dir, tmp_path):
    from draggn.models.reproduce import reproduce

    summary = reproduce(
        tiny_data_dir, tmp_path / "r", seeds=(0,), epochs=1, curve_sizes=(), progress=False
    )
    counts = summary["test_counts"]
    for row in summary["table"].values():
        per_seed = row["per_seed"]
        weighted = sum(per_seed[c][0] * counts[c] for c in ("action", "goal", "unseen")) / sum(
            counts[c] for c in ("action", "goal", "unseen")
        )
        assert per_seed["overall"][0] == pytest.approx(weighted)
