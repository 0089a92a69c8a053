"""Decoding: only valid arguments, restrictions honoured, probabilities consistent.

Property tests feed random logits straight into the output spaces, so they cover every
unit and slot without training anything.
"""

from __future__ import annotations

import itertools
import math

import pytest
import torch
from hypothesis import given
from hypothesis import strategies as st

from draggn.errors import DataError, GroundingError, ModelError
from draggn.language.schema import (
    ALL_SLOTS,
    PAPER_SLOTS,
    PAPER_UNITS,
    ROOM_DESCRIPTORS,
    CallableUnit,
    Slot,
    UnitKind,
    all_steps,
)
from draggn.models import Allowed
from draggn.models.outputs import FactoredSpace, PairSpace
from draggn.world import classic_state

#: every unit (the paper's space is a part of it: see test_output_spaces_round_trip)
SPACE = FactoredSpace(tuple(CallableUnit), ALL_SLOTS)
seeds = st.integers(min_value=0, max_value=2**31 - 1)
unit_sets = st.frozensets(st.sampled_from(list(CallableUnit)), min_size=1)
room_sets = st.frozensets(st.sampled_from(ROOM_DESCRIPTORS), min_size=1)


def random_logits(seed: int, sizes: tuple[int, ...], rows: int = 8) -> list[torch.Tensor]:
    generator = torch.Generator().manual_seed(seed)
    return [torch.randn(rows, size, generator=generator) * 4 for size in sizes]


@given(seed=seeds)
def test_factored_decoding_gives_each_unit_its_own_kind_of_argument(seed):
    for prediction in SPACE.decode(random_logits(seed, SPACE.head_sizes), Allowed()):
        (step,) = prediction.task.steps
        for slot, value in zip(step.unit.slots, step.arguments, strict=True):
            assert value in slot.values
            if step.kind is UnitKind.ACTION:
                assert value.isdigit()
            else:
                assert value in ROOM_DESCRIPTORS


@given(seed=seeds)
def test_factored_decoding_picks_the_best_unit_then_best_valid_value(seed):
    logits = random_logits(seed, SPACE.head_sizes)
    for row, prediction in enumerate(SPACE.decode(logits, Allowed())):
        (step,) = prediction.task.steps
        assert SPACE.units[int(logits[0][row].argmax())] is step.unit
        heads = [logits[1 + SPACE.slots.index(slot)][row] for slot in step.unit.slots]
        assert [
            s.values.index(v) for s, v in zip(step.unit.slots, step.arguments, strict=True)
        ] == (best_assignment(step.unit, heads))
        if step.unit.is_temporal:
            assert len(set(step.arguments)) == len(step.arguments)


def best_assignment(unit: CallableUnit, heads: list[torch.Tensor]) -> list[int]:
    """Reference: each head's argmax, or for a temporal unit the most probable assignment of
    distinct rooms, by brute force over every assignment."""
    if not unit.is_temporal:
        return [int(head.argmax()) for head in heads]
    tables = [torch.softmax(head, dim=0) for head in heads]
    candidates = [
        values
        for values in itertools.product(*(range(len(t)) for t in tables))
        if len(set(values)) == len(values)
    ]
    return list(
        max(
            candidates,
            key=lambda vs: math.prod(float(t[v]) for t, v in zip(tables, vs, strict=True)),
        )
    )


@given(seed=seeds, units=unit_sets, rooms=room_sets)
def test_restrictions_are_honoured_and_probabilities_multiply(seed, units, rooms):
    allowed = Allowed(units=units, rooms=rooms)
    if all(unit.is_temporal and len(rooms) < len(unit.slots) for unit in units):
        # a temporal unit's rooms differ, so too few rooms leave nothing to predict
        with pytest.raises(GroundingError, match="no callable unit is allowed"):
            SPACE.decode(random_logits(seed, SPACE.head_sizes), allowed)
        return
    for prediction in SPACE.decode(random_logits(seed, SPACE.head_sizes), allowed):
        (step,) = prediction.task.steps
        assert step.unit in units
        assert all(
            value in rooms
            for slot, value in zip(step.unit.slots, step.arguments, strict=True)
            if slot is not Slot.STEPS
        )
        product = prediction.unit_probability * math.prod(prediction.argument_probabilities)
        assert math.isclose(prediction.confidence, product, rel_tol=1e-6)
        assert 0 < prediction.confidence <= 1
        assert len(prediction.argument_probabilities) == len(step.unit.slots)


def test_allowed_for_state_lists_the_world_room_colours(classic):
    allowed = Allowed.for_state(classic)
    assert allowed.rooms == {"roomIsRed", "roomIsGreen", "roomIsBlue"}


def test_a_room_colour_absent_from_the_world_is_never_output():
    allowed = Allowed.for_state(classic_state())
    logits = random_logits(0, SPACE.head_sizes, rows=64)
    logits[2][:, SPACE.slots[1].values.index("roomIsYellow")] = 100.0  # strongly prefer yellow
    for prediction in SPACE.decode(logits, allowed):
        assert "roomIsYellow" not in prediction.task.steps[0].arguments


def test_nothing_allowed_is_a_clear_error():
    logits = random_logits(0, SPACE.head_sizes)
    only_goals = Allowed(units=frozenset({CallableUnit.AGENT_IN_ROOM}), rooms=frozenset())
    try:
        SPACE.decode(logits, only_goals)
    except GroundingError as error:
        assert "no callable unit is allowed" in str(error)
    else:
        raise AssertionError("expected a GroundingError")


def test_unknown_room_descriptor_in_restriction_is_refused():
    try:
        Allowed(rooms=frozenset({"roomIsPlaid"}))
    except GroundingError as error:
        assert "roomIsPlaid" in str(error)
    else:
        raise AssertionError("expected a GroundingError")


@given(seed=seeds, chosen=st.sets(st.sampled_from(all_steps()), min_size=1, max_size=30))
def test_pair_space_only_ever_emits_its_pairs(seed, chosen):
    space = PairSpace.from_steps(chosen)
    for prediction in space.decode(random_logits(seed, space.head_sizes), Allowed()):
        (step,) = prediction.task.steps
        assert step in chosen
        assert 0 < prediction.confidence <= prediction.unit_probability + 1e-9


@given(
    seed=seeds,
    chosen=st.sets(st.sampled_from(all_steps()), min_size=1, max_size=30),
    units=unit_sets,
)
def test_pair_space_restricted_to_allowed_units(seed, chosen, units):
    space = PairSpace.from_steps(chosen)
    if not any(step.unit in units for step in chosen):
        return
    for prediction in space.decode(random_logits(seed, space.head_sizes), Allowed(units=units)):
        assert prediction.task.steps[0].unit in units


def test_single_rnn_never_emits_an_unseen_pair(trained, held_out_examples, held_out_labels):
    model = trained["single-rnn"]
    seen = set(model.space.pairs)
    texts = [e.text for e in held_out_examples] + ["go up four steps", "left three please"]
    for prediction in model.predict(texts):
        assert prediction.task.steps[0] in seen
        assert prediction.task.label() not in held_out_labels


WORDS = [
    "go",
    "up",
    "down",
    "left",
    "right",
    "one",
    "two",
    "three",
    "four",
    "five",
    "room",
    "red",
    "blue",
    "green",
    "basket",
    "to",
    "the",
]


@given(words=st.lists(st.sampled_from(WORDS), min_size=1, max_size=8))
def test_single_rnn_outputs_are_training_pairs_for_any_text(trained, words):
    model = trained["single-rnn"]
    (prediction,) = model.predict([" ".join(words)])
    assert prediction.task.steps[0] in set(model.space.pairs)


def test_predict_refuses_a_bare_string_and_empty_commands(trained):
    model = trained["j-draggn"]
    for bad, error in (("go up", TypeError), (["go up", "  "], GroundingError)):
        try:
            model.predict(bad)
        except error:
            pass
        else:
            raise AssertionError(f"expected {error.__name__} for {bad!r}")


@given(seed=seeds, chosen=st.sets(st.sampled_from(all_steps()), min_size=1, max_size=30))
def test_pair_space_marginals_match_brute_force(seed, chosen):
    space = PairSpace.from_steps(chosen)
    logits = random_logits(seed, space.head_sizes)
    probs = torch.softmax(logits[0], dim=1)
    for row, prediction in enumerate(space.decode(logits, Allowed())):
        (step,) = prediction.task.steps
        same_unit = [i for i, s in enumerate(space.pairs) if s.unit is step.unit]
        unit_p = float(probs[row, same_unit].sum())
        assert math.isclose(prediction.unit_probability, unit_p, rel_tol=1e-5)
        assert math.isclose(prediction.confidence, float(probs[row].max()), rel_tol=1e-5)
        for k, value in enumerate(step.arguments):
            with_value = [i for i in same_unit if space.pairs[i].arguments[k] == value]
            expected = float(probs[row, with_value].sum()) / unit_p
            assert math.isclose(prediction.argument_probabilities[k], expected, rel_tol=1e-4)


@pytest.mark.parametrize(
    "space",
    [FactoredSpace(), SPACE, FactoredSpace((CallableUnit.REACH_AVOIDING,), ALL_SLOTS)],
    ids=["paper", "every-unit", "one-unit"],
)
def test_output_spaces_round_trip(space: FactoredSpace) -> None:
    """A model's output space is saved with it; the paper's is the default of older models."""
    again = FactoredSpace.from_json(space.to_json())
    assert (again.units, again.slots, again.head_sizes) == (
        space.units,
        space.slots,
        space.head_sizes,
    )
    assert FactoredSpace.from_json({"kind": "factored"}).units == PAPER_UNITS


def test_paper_space_is_the_papers_and_temporal_steps_widen_it() -> None:
    paper = FactoredSpace.for_steps(step for step in all_steps() if not step.unit.is_temporal)
    assert (paper.units, paper.slots) == (PAPER_UNITS, PAPER_SLOTS)
    assert FactoredSpace.for_steps(all_steps()).units == tuple(CallableUnit)
    temporal = next(step for step in all_steps() if step.unit.is_temporal)
    with pytest.raises(DataError, match="outside this model's output space"):
        paper.encode(temporal)


def test_space_without_the_slots_its_units_take_is_refused() -> None:
    with pytest.raises(ModelError, match="lacks the slots"):
        FactoredSpace((CallableUnit.REACH_THROUGH_EITHER,), PAPER_SLOTS)
    with pytest.raises(ModelError, match=r"outputs\.units"):
        FactoredSpace.from_json({"kind": "factored", "units": "goUp", "slots": ["steps"]})
    with pytest.raises(ModelError, match="outputs"):
        FactoredSpace.from_json({"kind": "factored", "units": ["flyAway"], "slots": ["steps"]})
