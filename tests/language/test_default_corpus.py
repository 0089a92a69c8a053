"""The default model's corpus: temporal commands come in a stream of their own."""

from __future__ import annotations

from dataclasses import replace

from draggn.language.schema import CallableUnit
from draggn.pipeline.default_model import DEFAULT_RECIPE, default_corpus

SMALL = replace(
    DEFAULT_RECIPE,
    corpus_size=300,
    extra_worlds=2,
    extra_per_world=50,
    temporal_size=80,
    temporal_per_world=20,
    four_rooms=60,
)


def test_temporal_commands_leave_the_papers_kinds_of_command_as_they_were() -> None:
    """Adding (or resizing) the temporal part changes no command of the paper's kinds."""
    without = replace(SMALL, temporal_size=0, temporal_per_world=0, four_rooms=0)
    paper_part = default_corpus(without)
    for recipe in (SMALL, replace(SMALL, temporal_size=200, four_rooms=10)):
        assert default_corpus(recipe)[: len(paper_part)] == paper_part
    assert not any(step.unit.is_temporal for e in paper_part for step in e.task.steps)


def test_the_temporal_part_covers_every_temporal_unit_the_corpus_says() -> None:
    without = replace(SMALL, temporal_size=0, temporal_per_world=0, four_rooms=0)
    extra = default_corpus(SMALL)[len(default_corpus(without)) :]
    units = {step.unit for example in extra for step in example.task.steps}
    assert {
        CallableUnit.REACH_AVOIDING,
        CallableUnit.REACH_THROUGH,
        CallableUnit.REACH_THROUGH_EITHER,
    } <= units
    assert len(extra) == 80 + 2 * 20 + 60
