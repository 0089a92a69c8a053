"""Commands that only keep out of rooms, or go to a room and keep out of it, "don't go in" a
room, and the words of batches fifty-one and fifty-two of everyday commands (farmers,
marshals, curators, Nigerian, Singaporean and Dutch English, climbers, film sets, parcel
tracking, checklists)."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from draggn.constants import Color
from draggn.grounding.mentions import only_kept_out, reached_and_kept_out
from draggn.language.rephrasing import without_wrappers

G, R, Y = Color.GREEN, Color.RED, Color.YELLOW


@pytest.mark.parametrize(
    ("text", "kept"),
    [
        ("avoid green room , then avoid red room", (G, R)),
        ("stay out of the yellow and the red room", (Y, R)),
        ("avoid the yellow room , the green room and the red room", (Y, G, R)),
        ("never go into the red room", (R,)),
        ("avoid red , green", (R, G)),
        # a room to go to, or a way, is named too
        ("avoid yellow and go into red", ()),
        ("go to the red room but avoid green", ()),
        ("keep out of the green room while you make your way to the red room", ()),
        ("avoid the red room and go up 2 steps", ()),
        ("keep away from the red room and stay in the blue room", ()),
    ],
)
def test_a_command_that_only_keeps_out_is_found(text: str, kept: tuple[Color, ...]) -> None:
    assert only_kept_out(text.split()) == kept


@pytest.mark.parametrize(
    ("text", "room"),
    [
        ("go to the red room , remain clear of red", R),
        ("go to the red room but don't go through the red room", R),
        ("go to the red room and never leave the red room", None),  # stay there
        ("go to the red room , avoid the green room", None),
        ("avoid the green room", None),  # named once
    ],
)
def test_a_room_both_reached_and_kept_out_of_is_found(text: str, room: Color | None) -> None:
    assert reached_and_kept_out(text.split()) == room


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        # "don't go in" a room keeps out of it; "not in the yellow room" only sets it aside
        ("don't go in the yellow room , go to the red room",
         "don't go in the yellow room , go to the red room"),
        ("don't go to the yellow room , go to the red room", "go to the red room"),
        ("not in the yellow room , put the chair in the green room",
         "put the chair in the green room"),
        ("go and stay for yellow room , i am coming", "go to yellow room"),
        ("wait for green room", "wait in green room"),
        ("wait for the red room to be cleaned", "wait for the red room to be cleaned"),
        ("cleared to red room , hold there", "cleared to red room and wait there"),
        ("proceed west 4 and hold short", "proceed west 4 and wait"),
        ("walk to the red room , hit your mark there", "walk to the red room and wait there"),
        ("go to the red room , just hosed it down", "go to the red room"),
        ("end the scene in yellow", "finish in yellow"),
        ("cross red , then go to yellow", "go through red , then go to yellow"),
        ("go round by the green room then down to red", "go through the green room then to red"),
        ("in transit via yellow room , final stop red room",
         "go through yellow room , go to red room"),
    ],
)  # fmt: skip
def test_crowds_phrasings_are_read_as_the_corpus_says_them(typed: str, read: str) -> None:
    assert " ".join(without_wrappers(typed.split())) == read


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        ("four", "don't go in the yellow room, go to the red room", "ltl:F red & G !yellow"),
        ("four", "get over to the red room but dont go thru the yellow one, just hosed it down",
         "ltl:F red & G !yellow"),
        ("five", "deliver the chair and the basket to the blue room",
         "goal:blockInRoom block1 room3 blockInRoom block0 room3"),
        ("five", "put the bag in with the backpack", "goal:blockInRoom block2 room2"),
        ("five", "go round by the green room then down to red", "ltl:F (green & F red)"),
        ("classic", "taxi to red bay, hold position on arrival", "goal:agentInRoom agent0 room0"),
        ("four", "proceed west four and hold short", "actions:west,west,west,west"),
        ("four", "Please tour the yellow room, then the red room.", "ltl:F (yellow & F red)"),
        ("classic", "Oya move south 4 times sharp sharp", "actions:south,south,south,south"),
        ("four", "Go and stay for yellow room, I am coming", "goal:agentInRoom agent0 room1"),
        ("classic", "downclimb 5 moves straight south",
         "actions:south,south,south,south,south"),
        ("four", "end the scene in yellow, never pass through green", "ltl:F yellow & G !green"),
        ("five", "let's see you cross red, then land in yellow", "ltl:F (red & F yellow)"),
        ("four", "in transit via yellow room, final stop red room", "ltl:F (yellow & F red)"),
    ],
)  # fmt: skip
def test_the_predictor_carries_them_out(
    carries_out: Callable[[str, str, str], None], world: str, text: str, meant: str
) -> None:
    carries_out(world, text, meant)


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("five", "1) avoid green room 2) avoid red room",
         "only says to keep out of the green and the red rooms"),
        ("five", "stay out of the green room", "only says to keep out of the green room"),
        ("four", "the green room is closed", "only says to keep out of the green room"),
        ("five", "taxi to red, remain clear of red",
         "both to go to the red room and to keep out of it"),
    ],
)  # fmt: skip
def test_what_asks_for_nothing_or_against_itself_is_refused_and_said(
    refuses: Callable[[str, str, str], None], world: str, text: str, said: str
) -> None:
    refuses(world, text, said)
