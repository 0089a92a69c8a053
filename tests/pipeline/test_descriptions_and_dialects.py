"""The world described before the request, a room left but not for another, and the words of
the American South and the North of England: what batch fifty-six of everyday commands
missed."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from draggn.language.rephrasing import without_wrappers
from draggn.language.requests import asking_part


@pytest.mark.parametrize(
    ("words", "kept"),
    [
        ("you are at the right side of the blue room , and the west door is 3 cells to your "
         "left . go west 3 times", "go west 3 times"),
        ("the bag is in magenta . put the bag in the yellow room",
         "put the bag in the yellow room"),
        # what is wanted, said as what is, stays
        ("the red room is where i want you . go", None),
        ("green is your destination . go there", None),
    ],
)  # fmt: skip
def test_sentences_that_say_what_is_are_not_read_as_asked(words: str, kept: str | None) -> None:
    result, corrections = asking_part(words.split())
    assert " ".join(result) == (kept if kept is not None else words)
    assert bool(corrections) == (kept is not None)


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("go on , nip down t' red room", "nip to the red room"),
        ("carry yourself down to that yellow room and then on over to the red 1",
         "go to that yellow room and then go to the red 1"),
        ("go down the red room", "go to the red room"),
        ("go down 2 steps", "go down 2 steps"),
        ("get the basket out of the red room , and not into the green room",
         "get the basket out of the red room , and not into the green room"),
        ("go to the green room , not the red one", "go to the green room"),
        ("jus move the block 2 the yellow rm", "jus move the block to the yellow rm"),
        ("push block 2 into the red room", "push block 2 into the red room"),
        ("put the basket in the green room with you",
         "take the basket in the green room , then go in the green room"),
    ],
)  # fmt: skip
def test_dialect_phrasings_are_read_as_the_corpus_says_them(typed: str, read: str) -> None:
    assert " ".join(without_wrappers(typed.split())) == read


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        ("classic", "Get the basket out of the red room, and not into the green room.",
         "goal:blockInRoom block0 room2"),
        ("four", "You are at the right side of the blue room, and the west door is three cells "
         "to your left. Go west three times and then one more.", "actions:west,west,west,west"),
        ("five", "You are in the middle of the blue room; the south door is one cell left and "
         "three cells down. Go one step west, then four steps south.",
         "actions:west,south,south,south,south"),
        ("classic", "Go on, nip down t' red room", "goal:agentInRoom agent0 room0"),
        ("classic", "Go on down yonder to the red room, sugar", "goal:agentInRoom agent0 room0"),
        ("four", "Carry yourself down to that yellow room and then on over to the red one, "
         "y'hear", "ltl:F (yellow & F red)"),
        ("five", "Y'all fetch that chair on over to the magenta room for me",
         "goal:blockInRoom block1 room4"),
        ("classic", "Right now the basket is in the red room and you're in blue. I'd like the "
         "basket to end up in the blue room with you.",
         "goal:agentInRoom agent0 room2 blockInRoom block0 room2"),
    ],
)  # fmt: skip
def test_the_predictor_carries_them_out(
    carries_out: Callable[[str, str, str], None], world: str, text: str, meant: str
) -> None:
    carries_out(world, text, meant)


@pytest.mark.xdist_group("default_model")
def test_the_block_with_a_texted_to_is_asked_about_where_four_blocks_fit(
    refuses: Callable[[str, str, str], None],
) -> None:
    refuses("five", "jus move the block 2 the yellow rm", "several blocks match")
