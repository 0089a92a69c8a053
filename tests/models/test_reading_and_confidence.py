"""How models read text and how sure they are: normalisation and spelling in training and at
inference, Monte Carlo dropout confidence, alternatives, and the understanding gates."""

from __future__ import annotations

import itertools
from dataclasses import replace

import pytest
import torch
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from draggn.errors import ModelError
from draggn.language.rephrasing import said_again, without_pauses, without_wrappers
from draggn.language.schema import UnitKind, all_steps
from draggn.language.taking_back import taken_back_entirely, taking_back
from draggn.models import GroundingConfig, train_model, understand
from draggn.models.reading import (
    bare_colors,
    read_as_going,
    read_as_names,
    read_tokens,
    training_vocabulary,
)
from draggn.models.understanding import MAX_SEGMENTS

READING = {"normalize_text": True, "correct_spelling": True, "min_word_count": 1}


@pytest.fixture(scope="module")
def reader(train_examples, tiny_config, fast):
    """A small I-DRAGGN that normalises, corrects spelling and uses MC dropout."""
    config = replace(tiny_config("i-draggn"), **READING, mc_samples=8)
    return train_model("i-draggn", train_examples, seed=1, config=config, training=fast,
                       progress=False)  # fmt: skip


def test_training_reads_through_the_corrector() -> None:
    config = GroundingConfig(**READING)
    typed = [["go", "to", "the", "green", "room"]] * 40 + [["go", "to", "the", "gren", "room"]]
    vocabulary, read = training_vocabulary(config, typed)
    assert "gren" not in vocabulary
    assert read[-1] == ["go", "to", "the", "green", "room"]


def test_inference_reads_as_training_did(reader) -> None:
    reading = read_tokens(reader.config, reader.vocabulary, "Go UP three steps!!! xyzzy")
    assert reading.tokens == ("go", "up", "3", "steps")
    assert reading.ignored == ("xyzzy",)


@pytest.mark.parametrize("field", ["normalize_text", "correct_spelling"])
def test_reading_flags_must_be_booleans(field: str) -> None:
    with pytest.raises(ModelError, match=field):
        GroundingConfig(**{field: "yes"})


@pytest.mark.parametrize("samples", [-1, 257, 1.5, True])
def test_mc_samples_must_be_a_small_count(samples) -> None:
    with pytest.raises(ModelError, match="mc_samples"):
        GroundingConfig(mc_samples=samples)


@settings(max_examples=15)
@given(
    st.lists(
        st.sampled_from(
            [
                "go up two steps",
                "go to the red room",
                "move left three",
                "take the block to the green room",
            ]
        ),
        min_size=1,
        max_size=6,
    )
)
def test_a_texts_confidence_does_not_depend_on_its_batch(reader, texts) -> None:
    alone = [reader.predict([text])[0].confidence for text in texts]
    together = [p.confidence for p in reader.predict(texts)]
    assert together == pytest.approx(alone, abs=1e-6)


def test_mc_dropout_keeps_the_callers_random_state(reader) -> None:
    torch.manual_seed(123)
    expected = torch.rand(3)
    torch.manual_seed(123)
    reader.predict(["go up two steps"])
    assert torch.equal(torch.rand(3), expected)


def test_mc_dropout_is_a_probability_and_repeatable(reader) -> None:
    first = reader.predict(["go up two steps", "go to the red room"])
    second = reader.predict(["go up two steps", "go to the red room"])
    assert [p.confidence for p in first] == [p.confidence for p in second]
    assert all(0.0 < p.confidence <= 1.0 for p in first)


def test_alternatives_are_other_valid_readings_in_order(trained) -> None:
    valid = set(all_steps())
    for arch in ("single-rnn", "j-draggn", "i-draggn"):
        (prediction,) = trained[arch].predict(["go up two steps"])
        steps = [a.task.steps[0] for a in prediction.alternatives]
        assert prediction.task.steps[0] not in steps
        assert len(steps) == len(set(steps)) and set(steps) <= valid
        confidences = [a.confidence for a in prediction.alternatives]
        assert confidences == sorted(confidences, reverse=True)
        assert all(c <= prediction.confidence + 1e-9 for c in confidences)


def test_a_command_of_mostly_unknown_words_is_refused(reader) -> None:
    (understood,) = understand(reader, ["the quick brown fox jumps left"])
    assert understood.task is None
    assert "most of its words are unknown" in (understood.refusal or "")


def test_a_command_of_too_many_parts_is_refused(reader) -> None:
    text = ", then ".join(["go up one step"] * (MAX_SEGMENTS + 1))
    (understood,) = understand(reader, [text])
    assert understood.task is None
    assert f"at most {MAX_SEGMENTS}" in (understood.refusal or "")


@given(
    st.sampled_from(["go up two steps", "go to the red room"]),
    st.lists(st.sampled_from(["!", "?", "...", " 🙂", ",", "!!!", " ?!"]), max_size=3),
)
@settings(max_examples=20)
def test_punctuation_that_means_nothing_never_changes_the_answer(reader, text, tail) -> None:
    clean, noisy = understand(reader, [text, text.upper() + "".join(tail)])
    assert noisy.task == clean.task
    assert noisy.confidence == pytest.approx(clean.confidence)


@given(
    st.sampled_from(["up", "down", "left", "right", "north", "west"]),
    st.sampled_from([("2", 2), ("three", 3), ("twice", 2), ("once", 1), ("4", 4)]),
    st.sampled_from(["go {d} {c} steps", "go {c} steps {d}", "go {c} to the {d}", "{c} {d}"]),
)
@settings(max_examples=30)
def test_a_movement_stating_one_count_takes_it(reader, direction, count, form) -> None:
    """Whatever the model makes of the count, the one the words state is the one taken."""
    word, number = count
    (understood,) = understand(reader, [form.format(d=direction, c=word)])
    if understood.task is None or (word not in reader.vocabulary and not word.isdecimal()):
        return  # refused, or "twice" is no word this small model knows (number words are digits)
    for step in understood.task.steps:
        if step.kind is UnitKind.ACTION:
            assert step.arguments == (str(number),)


def test_verbs_of_going_the_vocabulary_lacks_are_read_as_go(reader) -> None:
    words, corrections = read_as_going(["mosey", "to", "the", "hop", "pop"], reader.vocabulary)
    assert words == ["go", "to", "the", "hop", "go"]  # "the hop" is a noun
    assert [(c.typed, c.read_as) for c in corrections] == [("mosey", "go"), ("pop", "go")]
    assert read_as_going(["go", "up"], reader.vocabulary) == (["go", "up"], [])


def test_a_verb_whose_up_makes_it_going_is_read_as_go(reader) -> None:
    """ "end up in the green room" has no way up in it."""
    words, corrections = read_as_going(["end", "up", "in", "the", "room"], reader.vocabulary)
    assert words == ["go", "in", "the", "room"]
    assert [(c.typed, c.read_as) for c in corrections] == [("end up", "go")]


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("go to the red , no wait , the green room", "go to the green room"),
        ("go to the yellow room , sorry , i meant the green 1", "go to the green 1"),
        ("go to the yellow room , no wait , magenta", "go to magenta"),
        ("take it to the red room , no , the blue room , then go up",
         "take it to the blue room , then go up"),
        ("go up , no wait , down", "go down"),  # a way taken back as a room is
        ("head to the green room so i can see you from the window", "head to the green room"),
        ("go to the red room so i can check it , then go up", "go to the red room , then go up"),
        ("i need you in the green room to help me", "go in the green room"),
        ("take it there and stay there with it", "take it there and stay there"),
        ("i'd really love it if you went into the red room", "went into the red room"),
        ("go to green room , sorry i mean red room", "go to red room"),
        ("go to the red room , no , wait , the green room", "go to the green room"),
        ("would you mind going to the red room", "go to the red room"),
        ("go to the red room , the big wide 1 , and wait there",
         "go to the red room and wait there"),
        ("go to the green room , not the red 1", "go to the green room"),
        ("go to the green room , not through the red 1",
         "go to the green room , not through the red 1"),
    ],
)  # fmt: skip
def test_what_a_request_says_besides_what_to_do_is_taken_off(typed: str, read: str) -> None:
    words, _ = taking_back(without_wrappers(typed.split()))
    assert " ".join(words) == read


@pytest.mark.parametrize(
    ("typed", "taken_back", "meant"),
    [
        ("go to the red , no wait , the green room", "the red , no wait , the green room",
         "the green room"),
        ("go to the yellow room , no wait , magenta", "the yellow room , no wait , magenta",
         "magenta"),
        ("go up , no wait , down", "go up , no wait , down", "go down"),
        ("go left 1 , then up 2 , sorry , down 2", "up 2 , sorry , down 2", "down 2"),
        # a command said in full after the mark replaces the one before, whatever it asked
        ("go to red , sorry , go west 2 steps", "go to red , sorry , go west 2 steps",
         "go west 2 steps"),
        ("go north . take the chair to blue , actually , just go to green",
         "take the chair to blue , actually , just go to green", "just go to green"),
    ],
)  # fmt: skip
def test_what_is_taken_back_is_reported(typed: str, taken_back: str, meant: str) -> None:
    _, corrections = taking_back(typed.split())
    assert [(c.typed, c.read_as) for c in corrections] == [(taken_back, meant)]
    assert taking_back(["go", "up", ",", "no", "wait", ",", "there"])[1] == []


@pytest.mark.parametrize(
    "typed",
    [
        "go to red , sorry , and then go north",  # an apology, and the errand goes on
        "push the basket to green , sorry , push it to yellow",  # "it" names the basket
        "the red room , sorry , go west",  # nothing asked before the mark
    ],
)
def test_a_command_is_taken_back_only_by_one_said_in_full(typed: str) -> None:
    assert taking_back(typed.split())[0][:3] == typed.split()[:3]


@pytest.mark.parametrize(
    ("typed", "meant"),
    [
        # several things taken back in one command: each in turn
        ("put the bag , i mean the green bag , in the blue room , no , the green room",
         "put the green bag , in the green room"),
        # a count said again with what it counts
        ("5 steps , no , 4 steps south and then 1 step west",
         "4 steps south and then 1 step west"),
        ("go 8 , no , 7 steps south", "go 7 steps south"),
        ("go south 5 steps , no , 4 steps , then west 1", "go south 4 steps , then west 1"),
        ("move all 5 , no , 6 blocks to the red room", "move all 6 blocks to the red room"),
        # a mark that takes back all that was said before it
        ("go to the red room , then the green , no , scratch that , just stay put",
         "just stay put"),
        ("go to the red room , never mind , go to the green room", "go to the green room"),
        ("go north . forget that , go south 1", "go south 1"),
    ],
)  # fmt: skip
def test_what_is_meant_replaces_what_was_taken_back(typed: str, meant: str) -> None:
    assert " ".join(taking_back(typed.split())[0]) == meant


@pytest.mark.parametrize("typed", ["go north 2 , no , 5 seconds", "go north 2 , sorry , 3 of them"])
def test_a_number_that_counts_no_steps_takes_no_count_back(typed: str) -> None:
    assert "2" in taking_back(typed.split())[0]


@pytest.mark.parametrize(
    ("typed", "mark"),
    [
        ("go to the red room , scratch that", "scratch that"),
        ("go to the red room . never mind", "never mind"),
        ("take the basket to green , forget it , thanks", "forget it"),
        ("go up 2 steps , actually no", "actually no"),
        ("go to the red room , no", "no"),
        ("go to the red room , nevermind .", "nevermind"),
    ],
)
def test_a_command_that_ends_by_taking_all_back_asks_for_nothing(typed: str, mark: str) -> None:
    assert taken_back_entirely(typed.split()) == mark


@pytest.mark.parametrize(
    "typed",
    [
        "go to the red room",
        "go to the red room , no wait , the green room",
        "never mind the basket , go to the red room",  # taken back at the start: nothing
        "go north no",  # no comma: a typo, not a mark
        "no",
    ],
)
def test_a_command_that_asks_for_something_is_not_taken_back_entirely(typed: str) -> None:
    assert taken_back_entirely(typed.split()) is None


@given(
    st.sampled_from(["left", "go up", "walk right", "south"]),
    st.integers(1, 9),
    st.integers(1, 9),
    st.sampled_from(["sorry", "no", "i mean", "no wait", "oops"]),
    st.sampled_from([",", "."]),
)
def test_a_count_taken_back_replaces_the_count_it_follows(
    way: str, said: int, meant: int, mark: str, pause: str
) -> None:
    """ "left 2 ... sorry , 3" moves 3 steps left, whatever the way, counts and mark."""
    typed = f"{way} {said} {pause} {mark} , {meant}".split()
    assert taking_back(typed)[0] == f"{way} {meant}".split()


@given(
    st.lists(
        st.sampled_from(
            [
                "go",
                "to",
                "the",
                "room",
                ",",
                "no",
                "wait",
                "up",
                "so",
                "i",
                "can",
                "see",
                "you",
                "please",
                "thanks",
                "with",
                "it",
            ]
        ),
        max_size=14,
    )
)
def test_taking_wrappers_off_never_adds_words(words: list[str]) -> None:
    """What is left is some of the words typed, in the order typed.

    Only rewrites that restate a command bring in words, and these words cannot make one:
    "I need you in" brings in "go"; every learner's order that is put in the order the models
    know ("room red", "red room go", a bare route "red to green") needs a colour, so there is
    none here; and "wait with it" is the corpus's "wait there", so it is left out (with any
    thanks between its words)."""
    assume("wait with it" not in " ".join(w for w in words if w not in ("please", "thanks")))
    kept = iter(words)
    assert all(word in kept for word in taking_back(without_wrappers(words))[0])


@pytest.mark.parametrize("verb", ["stay", "wait", "hang out", "remain", "sit tight", "chill"])
@pytest.mark.parametrize("where", ["", " there", " here", " in it"])
@pytest.mark.parametrize("tail", ["", " for a bit", " for me until i get back", " for now"])
@pytest.mark.parametrize("joint", [" and", " , and just", " then"])
def test_staying_after_a_goal_is_read_as_waiting_there(verb, where, tail, joint) -> None:
    """However the stay is said after a goal, the model reads the corpus's "and wait there"."""
    typed = f"go to the red room{joint} {verb}{where}{tail}"
    assert " ".join(without_wrappers(typed.split())) == "go to the red room and wait there"


@pytest.mark.parametrize(
    "typed",
    ["wait , go to the red room", "go to the red room and stay out of the green room",
     "go to the red room and wait in the green room", "stay there"],
)  # fmt: skip
def test_staying_that_is_not_after_a_goal_is_left_as_typed(typed: str) -> None:
    assert without_wrappers(typed.split()) == typed.split()


@pytest.mark.parametrize("direction", ["up", "down", "north", "left", "east"])
@pytest.mark.parametrize("to", ["to", "into", "towards"])
def test_a_direction_on_the_way_to_a_room_is_left_to_the_room(direction: str, to: str) -> None:
    typed = f"go {direction} {to} the red room , then {direction} 2 steps"
    assert " ".join(without_wrappers(typed.split())) == (
        f"go {to} the red room , then {direction} 2 steps"
    )


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("visit magenta , then yellow", "visit the magenta room , then the yellow room"),
        ("go to red", "go to the red room"),
        ("go to the red", "go to the red room"),
        ("chair to yellow", "chair to the yellow room"),
        ("red", "the red room"),
        ("avoid red and go to the green room", "avoid the red room and go to the green room"),
        ("take the red basket to the green room", "take the red basket to the green room"),
        ("go to the red 1", "go to the red 1"),
        ("go to the red one", "go to the red one"),
        ("the room with the red floor", "the room with the red floor"),
    ],
)  # fmt: skip
def test_a_colour_alone_after_a_way_there_is_a_room(typed: str, read: str) -> None:
    words, corrections = bare_colors(typed.split())
    assert " ".join(words) == read
    added = read.split().count("room") - typed.split().count("room")
    assert len(corrections) == added
    assert all(c.read_as.startswith("the ") and c.read_as.endswith(" room") for c in corrections)


@given(st.lists(st.sampled_from(["go", "to", "the", "red", "room", "basket", ",", "then", "up"])))
def test_reading_colours_as_rooms_twice_changes_nothing_more(words: list[str]) -> None:
    once, _ = bare_colors(words)
    assert bare_colors(once) == (once, [])


def test_names_of_a_shape_the_vocabulary_lacks_are_read_as_the_shape(reader) -> None:
    """ "rucksack" is the backpack's, "tub" the basket's (the lexicon's shape words); a word
    naming two shapes ("bag": bag or backpack) or none is left for the grounding to judge."""
    vocabulary = reader.vocabulary
    assert "basket" in vocabulary and "tub" not in vocabulary
    words, corrections = read_as_names(["push", "the", "tub", "to", "red"], vocabulary)
    assert words == ["push", "the", "basket", "to", "red"]
    assert [(c.typed, c.read_as) for c in corrections] == [("tub", "basket")]
    assert read_as_names(["the", "lamp"], vocabulary) == (["the", "lamp"], [])


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("head over to the green zone . no wait i meant the red zone",
         "head over to the red zone"),
        ("go to the red room . oops , i meant the yellow room", "go to the yellow room"),
        ("move the backpack to the magenta room no wait , the red room",
         "move the backpack to the red room"),
        ("put the bag in the yellow room . i mean the green bag , the 1 in the magenta room",
         "put the green bag in the yellow room"),
        ("take the basket to the green room . actually no , go to the red room",
         "go to the red room"),
        ("go up 1 , i mean down 1", "go down 1"),
        ("move 2 steps left , no , right", "move 2 steps right"),
        ("go west 1 , then north 2 , sorry , south 2", "go west 1 , then south 2"),
        ("step left , no , right , 1 step right", "1 step right"),
        ("visit red then green , wait no , green then red", "visit green then red"),
        ("go to green , then blue , no , the other way round , blue first , then green",
         "go to blue first , then green"),
        ("go to the red room . wait there", "go to the red room . wait there"),
        # between two rooms, as speech is written with no commas, "no" takes one back
        ("go to the red room no the green room", "go to the green room"),
        ("go to the red room no rush", "go to the red room no rush"),
        ("left 2 , sorry , 3", "left 3"),  # a count taken back
        ("go down 2 , left 1 , no 2", "go down 2 , left 2"),
        ("go up 2 , no , 1 and then left 3", "go up 1 and then left 3"),
        ("go to the red room , no , 2 steps up", "go to the red room , no , 2 steps up"),
    ],
)  # fmt: skip
def test_what_is_taken_back_is_replaced_by_what_was_meant(typed: str, read: str) -> None:
    """A room, a block or a whole sentence; "no" alone takes nothing back without a comma
    or a sentence's end before it, but between two rooms."""
    words, corrections = taking_back(typed.split())
    assert " ".join(words) == read
    assert bool(corrections) == (read != typed)


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("leave the chair where it is and just go to the yellow room",
         "just go to the yellow room"),
        ("leave the chair alone , just go to the yellow room", "just go to the yellow room"),
        ("basket to the green room , backpack stays put , then you go to the magenta room",
         "basket to the green room , then you go to the magenta room"),
        ("go to the red room and don't touch the basket", "go to the red room"),
        ("don't move the chair into the red room", "don't move the chair into the red room"),
        ("take the basket to the red room and leave it there",
         "take the basket to the red room and leave it there"),
        ("i need the chair in the red room for dinner , so please drag it over there",
         "put the chair in the red room for dinner"),
        ("the green bag should be in the green room . please move it",
         "put the green bag in the green room"),
        ("the basket belongs in the blue room", "put the basket in the blue room"),
    ],
)  # fmt: skip
def test_blocks_left_be_and_wishes_for_where_a_block_is(typed: str, read: str) -> None:
    """A block left as it is asks for nothing; a wish for where a block should be is the
    errand, and the request to do it after the wish says nothing more."""
    assert " ".join(without_wrappers(typed.split())) == read


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("don't go up , go down 1 step", "go down 1 step"),
        ("not to the red room , take the chair to the green room",
         "take the chair to the green room"),
        ("instead of going left , just go up 1", "go up 1"),
        ("skip the green room . the red room is where i want you", "go to the red room"),
        ("never mind the basket , go to the blue room", "go to the blue room"),
        # a way kept out of is no room set aside; nor is one with nothing meant after it
        ("don't go through the red room , go to the green room",
         "don't go through the red room , go to the green room"),
        ("don't go into the red room , go to the green room",
         "don't go into the red room , go to the green room"),
        ("not the red room , please", "not the red room"),
        ("go down 2 steps , not up", "go down 2 steps"),
        ("go right twice , then up once", "go right 2 times , then up 1 time"),
        ("the chair , the yellow 1 , in the green room", "the yellow chair in the green room"),
        ("reach red . do not , under any circumstances , enter green",
         "reach red . do not enter green"),
    ],
)  # fmt: skip
def test_what_is_set_aside_for_what_is_meant_asks_for_nothing(typed: str, read: str) -> None:
    assert " ".join(without_wrappers(typed.split())) == read


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("go to the , um , the green room", "go to the green room"),
        ("uh , so , the chair", "so , the chair"),
        ("er , go left . um", "go left"),
        ("take it to the , the red room", "take it to the red room"),
        # a phrase cut off after a leading word and begun again is said once
        ("go to the , uh , go to the red room", "go to the red room"),
        ("go to the , go to the red room", "go to the red room"),
        ("put the , um , put the chair in blue", "put the chair in blue"),
        ("go to the , um , go to the", "go to the go to the"),
        ("go in . take the chair", "go in . take the chair"),
        ("go to the red room , then the blue room", "go to the red room , then the blue room"),
    ],
)
def test_hesitations_and_the_pauses_they_leave_are_dropped(typed: str, read: str) -> None:
    assert " ".join(without_pauses(typed.split())) == read


@given(st.lists(st.sampled_from(["go", "to", "the", "red", "room", "um", "uh", ",", ".", "a"])))
def test_without_pauses_leaves_no_hesitation_and_no_stray_mark(words: list[str]) -> None:
    kept = without_pauses(words)
    assert without_pauses(kept) == kept
    assert not {"um", "uh"} & set(kept)
    assert kept[:1] != [","] and kept[-1:] not in ([","], ["."])
    assert all(not (a in ",." and b in ",.") for a, b in itertools.pairwise(kept))


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("right , 1 square to the right", "1 square to the right"),
        ("go up , 2 steps up", "go up , 2 steps up"),  # "go up" is no direction alone
        ("left , left , left", "left , left , left"),
        ("left , then 2 steps left", "left , then 2 steps left"),
        ("left , 2 steps right", "left , 2 steps right"),
    ],
)
def test_a_direction_said_again_as_a_movement_is_taken_once(typed: str, read: str) -> None:
    assert " ".join(said_again(typed.split())) == read
