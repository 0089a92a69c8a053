"""draggn sweep: the grid, the training data of a run, resuming, Ctrl-C, the report, presets."""

from __future__ import annotations

import json
import re
from dataclasses import replace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.cli.main import main
from draggn.errors import DataError
from draggn.language.readers import load_split
from draggn.models.config import Architecture
from draggn.models.sweep import (
    Grid,
    RunSpec,
    data_points,
    held_out_steps,
    plan_jobs,
    synthetic_examples,
    training_data,
)

#: two architectures, two seeds, two data points, one epoch: 8 runs in 4 jobs, a few seconds
TINY = ["--archs", "single-rnn,i-draggn", "--seeds", "0,1", "--fractions", "0.5,1",
        "--epochs", "1", "--quiet"]  # fmt: skip


def sweep_cli(capsys, data, out, *extra):
    code = main(["sweep", "--data", str(data), "--out", str(out), *extra])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_grid_is_the_product_of_its_axes():
    grid = Grid(
        splits=("standard", "unseen"), seeds=(0, 1, 2), action_texts=("words", "characters"),
        data=tuple(data_points((0.25, 1.0), (0, 100))),
    )  # fmt: skip
    runs = grid.runs()
    assert len(runs) == 3 * 2 * 3 * 2 * 4
    assert len(set(runs)) == len(runs)
    assert {run.data_label for run in runs} == {"f0.25", "f0.25+s100", "all", "all+s100"}
    jobs = plan_jobs(runs)
    assert len(jobs) == len(runs) // 3  # the seeds of one setting train together
    assert all({run.seed for run in job.runs} == {0, 1, 2} for job in jobs)


@pytest.mark.parametrize(
    ("fractions", "synthetic", "message"),
    [
        ((1.5,), (0,), "within [0, 1]"),
        ((-0.1,), (0,), "within [0, 1]"),
        ((0.0,), (0,), "nothing to train"),
        ((0.5,), (-3,), ">= 0"),
    ],
)
def test_bad_data_points_are_refused(fractions, synthetic, message):
    with pytest.raises(DataError, match=re.escape(message)):
        data_points(fractions, synthetic)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"seeds": ()}, "at least one value of seeds"),
        ({"seeds": (1, 1)}, "distinct"),
        ({"splits": ("dev",)}, "unknown split"),
        ({"epochs": 0}, "epochs must be at least 1"),
        ({"learning_rate": 0.0}, "positive"),
    ],
)
def test_bad_grids_are_refused(change, message):
    with pytest.raises(DataError, match=re.escape(message)):
        replace(Grid(), **change)


def test_two_runs_never_share_a_folder(tiny_data_dir, tmp_path):
    from draggn.models.backends import ProcessPoolBackend
    from draggn.models.sweep import sweep

    grids = [Grid(seeds=(0,), epochs=1), Grid(seeds=(0,), epochs=2)]
    with pytest.raises(DataError, match="would share runs/single-rnn/standard/characters/all"):
        sweep(tiny_data_dir, tmp_path, grids, backend=ProcessPoolBackend(1), progress=False)
    assert not list(tmp_path.glob("runs/**/result.json"))


def test_a_table3_spec_writes_the_json_reproduce_always_wrote():
    plain = RunSpec("i-draggn", "standard", 0, 125, 1e-3, 400, "characters")
    assert plain.to_json() == {
        "arch": "i-draggn", "split": "standard", "seed": 0, "epochs": 125,
        "learning_rate": 1e-3, "train_size": 400, "action_text": "characters",
    }  # fmt: skip
    mixed = replace(plain, train_size=None, train_fraction=0.5, synthetic=200)
    assert mixed.to_json()["train_fraction"] == 0.5
    assert mixed.to_json()["synthetic"] == 200


def test_subsets_are_nested_and_the_same_for_every_seed(tiny_data_dir):
    split = load_split(tiny_data_dir, "standard")
    spec = RunSpec("i-draggn", "standard", 0, 1, 1e-3, train_fraction=0.25)
    quarter, dropped, synthetic = training_data(spec, split)
    half, _, _ = training_data(replace(spec, train_fraction=0.5, seed=2), split)
    assert len(quarter) == round(0.25 * len(split.train)) and dropped == synthetic == 0
    assert half[: len(quarter)] == quarter
    assert training_data(replace(spec, seed=1), split)[0] == quarter


@settings(max_examples=5, deadline=None)
@given(count=st.integers(min_value=1, max_value=150), more=st.integers(min_value=1, max_value=150))
def test_synthetic_commands_never_hold_a_held_out_pair(tiny_data_dir, count, more):
    split = load_split(tiny_data_dir, "unseen")
    banned = held_out_steps(split)
    assert banned  # the fixture's unseen split holds out Up 4 and Left 3
    commands = synthetic_examples(count, split)
    assert len(commands) == count
    assert not any(banned.intersection(e.task.steps) for e in commands)
    assert synthetic_examples(count + more, split)[:count] == commands


def test_synthetic_only_training_data(tiny_data_dir):
    split = load_split(tiny_data_dir, "standard")
    spec = RunSpec("j-draggn", "standard", 0, 1, 1e-3, train_fraction=0.0, synthetic=50)
    examples, _, synthetic = training_data(spec, split)
    assert synthetic == len(examples) == 50
    assert {e.source for e in examples} == {"synthetic"}


def test_sweep_writes_its_report_and_resumes(capsys, tiny_data_dir, tmp_path):
    out = tmp_path / "sweep"
    code, stdout, err = sweep_cli(capsys, tiny_data_dir, out, *TINY)
    assert code == 0, err
    assert "0 of 8 runs already finished; 8 to go in 4 job(s), 1 at a time" in err
    summary = json.loads((out / "sweep.json").read_text())
    assert summary["preset"] == "data-efficiency"
    assert len(summary["runs"]) == 8 and len(summary["groups"]) == 4
    for group in summary["groups"]:
        assert group["seeds"] == [0, 1] and group["accuracy"]["action"]["n"] == 2
        assert len(group["loss"]) == 1  # one epoch: one point of the learning curve
    sizes = {g["data"]: g["train_commands"] for g in summary["groups"]}
    assert sizes["f0.5"] < sizes["all"]
    for name in ("data_efficiency.png", "learning_curves.png"):
        assert (out / name).read_bytes()[:4] == b"\x89PNG"
    assert "| i-draggn | characters | f0.5 |" in (out / "sweep.md").read_text()
    assert "| single-rnn |" in stdout
    results = sorted(out.glob("runs/*/standard/characters/*/seed*/result.json"))
    assert len(results) == 8
    assert all((path.parent / "model" / "config.json").is_file() for path in results)
    stamps = [path.stat().st_mtime_ns for path in results]
    results[0].unlink()
    code, _, err = sweep_cli(capsys, tiny_data_dir, out, *TINY)
    assert code == 0
    assert "7 of 8 runs already finished; 1 to go in 1 job(s)" in err
    assert [path.stat().st_mtime_ns for path in results[1:]] == stamps[1:]


def test_ctrl_c_keeps_finished_runs_and_the_rerun_trains_the_rest(
    capsys, monkeypatch, tiny_data_dir, tmp_path
):
    import draggn.models.backends as backends

    real = backends.execute_job
    calls = {"n": 0}

    def interrupted_second_job(*args, **kwargs):
        calls["n"] += 1
        if calls["n"] == 2:
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    monkeypatch.setattr(backends, "execute_job", interrupted_second_job)
    out = tmp_path / "sweep"
    code, _, err = sweep_cli(capsys, tiny_data_dir, out, *TINY)
    assert code == 130
    assert "interrupted: 2 of 8 runs are finished and kept" in err
    assert len(list(out.glob("runs/**/result.json"))) == 2
    assert not list(out.glob("runs/**/.result.json.*"))  # no half-written result
    monkeypatch.setattr(backends, "execute_job", real)
    code, _, err = sweep_cli(capsys, tiny_data_dir, out, *TINY)
    assert code == 0
    assert "2 of 8 runs already finished; 6 to go in 3 job(s)" in err


def test_without_stacking_every_run_is_a_job_of_its_own(capsys, tiny_data_dir, tmp_path):
    code, _, err = sweep_cli(capsys, tiny_data_dir, tmp_path / "s", *TINY, "--no-stack-seeds")
    assert code == 0, err
    assert "0 of 8 runs already finished; 8 to go in 8 job(s)" in err
    summary = json.loads((tmp_path / "s" / "sweep.json").read_text())
    assert summary["stack_seeds"] is False
    results = [json.loads(p.read_text()) for p in (tmp_path / "s").glob("runs/**/result.json")]
    assert {r["ensemble_size"] for r in results} == {1}


def test_synthetic_mix_on_the_command_line(capsys, tiny_data_dir, tmp_path):
    argv = ["--archs", "j-draggn", "--seeds", "0", "--fractions", "0,1", "--synthetic", "40",
            "--epochs", "1", "--quiet", "--json"]  # fmt: skip
    code, stdout, err = sweep_cli(capsys, tiny_data_dir, tmp_path / "s", *argv)
    assert code == 0, err
    rows = {row["data"]: row for row in json.loads(stdout)["runs"]}
    assert set(rows) == {"f0+s40", "all+s40"}
    assert rows["f0+s40"]["train_commands"] == rows["f0+s40"]["synthetic_commands"] == 40
    real = len(load_split(tiny_data_dir, "standard").train)
    assert rows["all+s40"]["train_commands"] == real + 40


def test_the_table3_preset_is_reproduce(capsys, tiny_data_dir, tmp_path):
    common = ["--archs", "single-rnn,i-draggn", "--seeds", "0,1", "--epochs", "1",
              "--curve-sizes", "20", "--quiet"]  # fmt: skip
    code, _, err = sweep_cli(capsys, tiny_data_dir, tmp_path / "s", "--preset", "table3", *common)
    assert code == 0, err
    assert "0 of 10 runs already finished; 10 to go in 6 job(s)" in err
    code = main(["reproduce", "--data", str(tiny_data_dir), "--out", str(tmp_path / "r"), *common])
    assert code == 0
    swept, reproduced = (
        json.loads((tmp_path / name / "table3.json").read_text()) for name in ("s", "r")
    )
    for summary in (swept, reproduced):  # timings aside, the same summary
        del summary["seconds_this_invocation"]
        for row in summary["table"].values():
            del row["train_seconds"]
    assert swept == reproduced
    assert (tmp_path / "s" / "sweep.json").is_file() and (tmp_path / "s" / "table3.png").is_file()
    capsys.readouterr()
    code = main(["reproduce", "--data", str(tiny_data_dir), "--out", str(tmp_path / "s"), *common])
    assert code == 0
    assert "10 of 10 runs already finished" in capsys.readouterr().err  # the same folders


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--preset", "table3", "--fractions", "0.5"], "drop --fractions"),
        (["--preset", "table3", "--no-stack-seeds"], "drop --no-stack-seeds"),
        (["--preset", "table3", "--action-text", "words,characters"], "one --action-text"),
        (["--curve-sizes", "20"], "--curve-sizes goes with --preset table3"),
        (["--fractions", "half"], "--fractions must be comma-separated numbers"),
        (["--splits", "dev"], "unknown split 'dev'"),
        (["--action-text", "letters"], "unknown action text reading 'letters'"),
        (["--jobs", "0"], "--jobs must be at least 1"),
    ],
)
def test_sweep_argument_errors(capsys, tiny_data_dir, tmp_path, argv, message):
    code, _, err = sweep_cli(capsys, tiny_data_dir, tmp_path / "s", *argv)
    assert code == 2
    assert message in err
    assert not (tmp_path / "s" / "runs").exists()


def test_ray_missing_is_one_line_saying_what_to_install(
    capsys, monkeypatch, tiny_data_dir, tmp_path
):
    import sys

    monkeypatch.setitem(sys.modules, "ray", None)  # import ray raises ImportError
    code, _, err = sweep_cli(capsys, tiny_data_dir, tmp_path / "s", *TINY, "--ray")
    assert code == 2
    assert "pip install 'draggn[ray]'" in err


CRASH_ONCE = '''
import os
from pathlib import Path

from draggn.models.sweep import execute_job

MARKER = Path({marker!r})


def crash_once(job, split, source=""):
    """The first job to start kills its worker process outright, as the OOM killer would."""
    try:
        MARKER.touch(exist_ok=False)
    except FileExistsError:
        return execute_job(job, split, source)
    os._exit(1)
'''


def test_a_dead_pool_worker_costs_only_the_jobs_in_flight(monkeypatch, tiny_data_dir, tmp_path):
    import draggn.models.backends as backends
    from draggn.models.backends import ProcessPoolBackend
    from draggn.models.sweep import numbers_of, sweep

    helper = tmp_path / "helper"
    helper.mkdir()
    (helper / "crashy_jobs.py").write_text(CRASH_ONCE.format(marker=str(tmp_path / "crashed")))
    monkeypatch.syspath_prepend(str(helper))  # spawned workers get the parent's sys.path
    import crashy_jobs

    grid = Grid(archs=(Architecture.SINGLE_RNN,), seeds=(0,), epochs=1,
                data=tuple(data_points((0.5, 1.0))))  # fmt: skip
    monkeypatch.setattr(backends, "execute_job", crashy_jobs.crash_once)
    crashed = sweep(tiny_data_dir, tmp_path / "a", [grid], backend=ProcessPoolBackend(2),
                    progress=False)  # fmt: skip
    assert (tmp_path / "crashed").exists()  # a worker really died
    monkeypatch.setattr(backends, "execute_job", crashy_jobs.execute_job)
    calm = sweep(tiny_data_dir, tmp_path / "b", [grid], backend=ProcessPoolBackend(1),
                 progress=False)  # fmt: skip
    assert len(crashed["runs"]) == 2
    assert numbers_of(crashed) == numbers_of(calm)
