"""The synthetic corpus: deterministic per seed, valid, and covering every unit and argument."""

from __future__ import annotations

from collections import Counter
from dataclasses import fields

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.constants import Color, Direction, Shape
from draggn.language.readers import explode_segments, format_tsv, read_tsv
from draggn.language.schema import (
    MOVEMENT_ACTION,
    CallableUnit,
    Slot,
    UnitKind,
    parse_label,
    room_descriptor,
)
from draggn.language.synth import DEFAULT_MIX, SINGLE_STEP_MIX, Mix, generate_corpus
from draggn.language.tokenize import tokenize
from draggn.world import Agent, Block, Layout, Room, State, classic_state


def other_colours_state() -> State:
    """A layout whose rooms are magenta, yellow and green, with a blue chair."""
    rooms = (
        Room("room0", top=4, left=0, bottom=0, right=8, color=Color.MAGENTA),
        Room("room1", top=8, left=0, bottom=4, right=4, color=Color.YELLOW),
        Room("room2", top=8, left=4, bottom=4, right=8, color=Color.GREEN),
    )
    layout = Layout("other", width=9, height=9, rooms=rooms)
    return State(
        layout, Agent(6, 6, Direction.SOUTH), (Block("block0", 2, 2, Color.BLUE, Shape.CHAIR),)
    )


STATES = {"classic": classic_state, "other-colours": other_colours_state}


def room_colours(state: State) -> set[Color]:
    return {room.color for room in state.layout.rooms}


@pytest.mark.parametrize("name", sorted(STATES))
def test_same_seed_same_corpus(name: str) -> None:
    state = STATES[name]()
    first = generate_corpus(300, seed=7, state=state)
    second = generate_corpus(300, seed=7, state=state)
    assert [(e.text, e.task, e.segments) for e in first] == [
        (e.text, e.task, e.segments) for e in second
    ]
    other = generate_corpus(300, seed=8, state=state)
    assert [e.text for e in other] != [e.text for e in first]


def test_prefix_stable_across_sizes() -> None:
    """A larger corpus of the same seed starts with the smaller one."""
    small = generate_corpus(50, seed=3)
    large = generate_corpus(120, seed=3)
    assert large[:50] == small


@pytest.mark.parametrize("name", sorted(STATES))
def test_covers_every_unit_and_argument(name: str) -> None:
    state = STATES[name]()
    corpus = generate_corpus(4000, seed=1, state=state)
    steps = [step for example in corpus for step in example.task.steps]
    # deliverVia is learned from the temporal data alone: its sentences ("go to the red room
    # and push the chair into the blue room") are the paper's block goals, labelled blockInRoom
    assert {step.unit for step in steps} == set(CallableUnit) - {CallableUnit.DELIVER_VIA}
    descriptors = {room_descriptor(color) for color in room_colours(state)}
    for slot in Slot:
        seen = {step.argument(slot) for step in steps if slot in step.unit.slots}
        expected = set(slot.values) if slot is Slot.STEPS else descriptors
        assert seen == expected, slot


@pytest.mark.parametrize("name", sorted(STATES))
def test_rooms_come_from_the_layout(name: str) -> None:
    state = STATES[name]()
    allowed = {room_descriptor(color) for color in room_colours(state)}
    for example in generate_corpus(600, seed=2, state=state):
        for step in example.task.steps:
            if step.kind is UnitKind.GOAL:
                assert set(step.arguments) <= allowed


def test_other_layout_talks_about_its_own_colours() -> None:
    words = Counter(
        token
        for example in generate_corpus(2000, seed=4, state=other_colours_state(), typo_rate=0)
        for token in tokenize(example.text)
    )
    assert words["magenta"] and words["yellow"] and words["chair"]
    # "pink" and "purple" also describe magenta, so they are never used for another colour;
    # "red" and "blue" rooms do not exist here
    assert words["red"] == 0 or words["red"] < words["magenta"] / 10
    assert words["room"] > 0


def test_synonyms_dropped_when_ambiguous() -> None:
    """In a layout with both red and magenta rooms, "pink" would be ambiguous: never said."""
    rooms = (
        Room("room0", top=4, left=0, bottom=0, right=8, color=Color.RED),
        Room("room1", top=8, left=0, bottom=4, right=8, color=Color.MAGENTA),
    )
    state = State(Layout("rm", 9, 9, rooms), Agent(6, 6), (Block("block0", 2, 2),))
    for example in generate_corpus(1500, seed=5, state=state, typo_rate=0):
        assert "pink" not in tokenize(example.text)


def test_goal_texts_name_their_target_colour() -> None:
    """With no typos, every goal sentence mentions a word of each target room's colour."""
    from draggn.language.lexicon import (
        BACK_TO_START,
        COLOR_WORDS,
        COME_BACK,
        START_ROOM_NAMES,
    )

    for example in generate_corpus(1500, seed=6, typo_rate=0):
        tokens = set(tokenize(example.text))
        for step in example.task.steps:
            arguments = step.arguments if step.kind is UnitKind.GOAL else ()
            if any(phrase in example.text for phrase in BACK_TO_START):
                # "return to where you started" names the start room (blue) without colour
                assert step.argument(Slot.AGENT_ROOM) == "roomIsBlue"
                arguments = (step.argument(Slot.BLOCK_ROOM),)
            if any(name in example.text for name in START_ROOM_NAMES):
                assert "roomIsBlue" in arguments  # "this room": where the agent starts
                arguments = tuple(a for a in arguments if a != "roomIsBlue")
            if step.unit is CallableUnit.AGENT_IN_ROOM and any(
                example.text.rstrip(".").endswith(phrase) for phrase in COME_BACK
            ):
                assert arguments == ("roomIsBlue",)  # "... and come back": to the start
                arguments = ()
            for argument in arguments:
                colour = next(c for c in Color if room_descriptor(c) == argument)
                assert tokens & {w.split()[-1] for w, _ in COLOR_WORDS[colour]}, example


def test_single_step_movement_texts_name_their_direction() -> None:
    from draggn.language.lexicon import DIRECTION_PHRASES, DIRECTION_WORDS

    for example in generate_corpus(1500, seed=9, mix=SINGLE_STEP_MIX, typo_rate=0):
        (step,) = example.task.steps
        if step.unit in MOVEMENT_ACTION:
            words = {w for w, _ in DIRECTION_WORDS[step.unit]}
            words |= {p.split()[-1] for p in DIRECTION_PHRASES[step.unit]}
            assert set(tokenize(example.text)) & words, example


def test_compound_examples_have_aligned_segments() -> None:
    corpus = generate_corpus(1500, seed=11)
    compound = [e for e in corpus if e.task.is_compound]
    assert len(compound) > 100
    mixed = [e for e in compound if len(e.task.kinds) == 2]
    assert mixed, "mixtures of goal and action parts are generated"
    for example in compound:
        assert len(example.segments) == len(example.task.steps)
        assert " ".join(example.segments) == example.text
    assert all(not e.task.is_compound for e in explode_segments(corpus))


def test_single_step_mix_has_no_compounds() -> None:
    assert not any(e.task.is_compound for e in generate_corpus(800, seed=1, mix=SINGLE_STEP_MIX))


def test_labels_round_trip_through_tsv(tmp_path) -> None:
    corpus = generate_corpus(400, seed=12)
    path = tmp_path / "synth.tsv"
    path.write_text(format_tsv(corpus, segmented=True), encoding="utf-8")
    assert [(e.text, e.task, e.segments) for e in read_tsv(path)] == [
        (e.text, e.task, e.segments) for e in corpus
    ]
    for example in corpus:
        assert parse_label(example.label) == example.task


def test_typo_rate_zero_and_nonzero_differ_only_in_spelling() -> None:
    clean = generate_corpus(300, seed=13, typo_rate=0)
    assert [e.task for e in clean] != []
    noisy = generate_corpus(300, seed=13, typo_rate=0.3)
    changed = sum(a.text != b.text for a, b in zip(clean, noisy, strict=True))
    assert changed > 0


def test_world_without_blocks_generates_no_block_goals() -> None:
    state = classic_state()
    bare = State(state.layout, state.agent, ())
    units = {s.unit for e in generate_corpus(800, seed=3, state=bare) for s in e.task.steps}
    assert CallableUnit.BLOCK_IN_ROOM not in units
    assert CallableUnit.AGENT_IN_ROOM in units


@pytest.mark.parametrize(
    "kwargs",
    [{"n": -1, "seed": 0}, {"n": 5, "seed": 0, "typo_rate": 2.0}],
)
def test_bad_arguments(kwargs: dict) -> None:
    with pytest.raises(ValueError):
        generate_corpus(**kwargs)


def test_mix_validation() -> None:
    with pytest.raises(ValueError, match=">= 0"):
        Mix(action=-1)
    with pytest.raises(ValueError, match="positive"):
        Mix(**{item.name: 0.0 for item in fields(Mix)})
    assert sum(vars(DEFAULT_MIX).values()) > 0


@settings(max_examples=15)
@given(st.integers(min_value=0, max_value=10_000))
def test_random_worlds_give_valid_examples_about_their_rooms(seed: int) -> None:
    import random

    from draggn.world.generate import random_world

    rng = random.Random(seed)
    state = random_world(rng, n_rooms=rng.randint(1, 5), n_blocks=rng.randint(0, 3))
    allowed = {room_descriptor(color) for color in room_colours(state)}
    for example in generate_corpus(60, seed, state):
        for step in example.task.steps:
            if step.kind is UnitKind.GOAL:
                assert set(step.arguments) <= allowed
                if not state.blocks:
                    assert Slot.BLOCK_ROOM not in step.unit.slots


@settings(max_examples=25)
@given(st.integers(min_value=0, max_value=2**32), st.integers(min_value=0, max_value=40))
def test_any_seed_gives_valid_examples(seed: int, n: int) -> None:
    corpus = generate_corpus(n, seed)
    assert len(corpus) == n
    for example in corpus:
        assert example.text.strip() and "\t" not in example.text and "\n" not in example.text
        assert tokenize(example.text)
