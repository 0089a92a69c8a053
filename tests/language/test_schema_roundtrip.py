"""Label <-> task conversion is loss-free, for generated tasks and every real label."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.language.readers import load_split, read_compound
from draggn.language.schema import (
    LABEL_ALIASES,
    CallableUnit,
    Step,
    Task,
    all_steps,
    format_label,
    parse_label,
)

steps = st.sampled_from(all_steps())
tasks = st.lists(steps, min_size=1, max_size=6).map(lambda s: Task(tuple(s)))


@given(tasks)
def test_task_label_round_trip(task: Task) -> None:
    assert parse_label(format_label(task)) == task


@pytest.mark.parametrize("step", all_steps(), ids=str)
def test_every_step_round_trips(step: Step) -> None:
    assert parse_label(step.label()) == Task((step,))


def test_all_steps_covers_every_unit() -> None:
    assert {step.unit for step in all_steps()} == set(CallableUnit)


@pytest.mark.parametrize("alias", sorted(LABEL_ALIASES))
def test_aliases_map_onto_schema_words(alias: str) -> None:
    task = parse_label(f"{alias} 2")
    assert task.label() == f"{LABEL_ALIASES[alias]} 2"
    with pytest.raises(ValueError, match="outside the schema"):
        parse_label(f"{alias} 2", aliases={})


@pytest.mark.parametrize(
    "label",
    ["", "Up", "Up three", "Sideways 2", "agentInRegion roomIsPink", "agentInRegion", "Up 0"],
)
def test_bad_labels_are_rejected(label: str) -> None:
    with pytest.raises(ValueError):
        parse_label(label)


def _raw_labels(path: Path) -> list[str]:
    """The label cells of a real TSV file exactly as written (second column)."""
    rows = path.read_text(encoding="utf-8").splitlines()[1:]
    return [row.split("\t")[1] for row in rows if row.strip()]


def test_every_real_label_round_trips(real_data_dir: Path) -> None:
    files = sorted(real_data_dir.glob("*/*.tsv"))
    assert len(files) == 9
    checked = 0
    for path in files:
        for cell in _raw_labels(path):
            try:
                task = parse_label(cell, aliases={})
            except ValueError:
                continue  # the few alias/noise rows are covered by the reader tests
            assert format_label(task) == " | ".join(p.strip() for p in cell.split("|"))
            checked += 1
    assert checked > 8000


def test_real_examples_carry_the_parsed_task(real_data_dir: Path) -> None:
    for split in ("standard", "unseen"):
        for example in load_split(real_data_dir, split).train:
            assert parse_label(example.label) == example.task
    for example in read_compound(real_data_dir, skipped=[]):
        assert len(example.segments or (example.text,)) == len(example.task.steps)
