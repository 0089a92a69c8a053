"""A route through one room kept out of another, the asides and afterthoughts of a busy
office, Taglish, and rooms described by a clause nobody can resolve: what batches fifty-three
and fifty-four of everyday commands missed."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from draggn.grounding.mentions import route_kept_out
from draggn.grounding.references import unresolved_room_clauses
from draggn.language.rephrasing import without_wrappers


@pytest.mark.parametrize(
    ("text", "rest", "kept"),
    [
        ("go to the red room via the yellow room , and don't go in the green room at all",
         "go to the red room via the yellow room", ["green"]),
        ("go to yellow room through the red room but stay out of magenta",
         "go to yellow room through the red room", ["magenta"]),
        ("avoiding green , go to red via yellow", "go to red via yellow", ["green"]),
        ("go through yellow to red , and avoid green", "go through yellow to red", ["green"]),
        # no way through, or the room kept out of is on the way: not a route's clause
        ("go to the red room but avoid the green room", None, None),
        ("go to red through green but avoid green", None, None),
        ("go through the red room and not the green room", None, None),
    ],
)  # fmt: skip
def test_a_routes_keep_out_clause_is_found(
    text: str, rest: str | None, kept: list[str] | None
) -> None:
    words = text.split()
    clause = route_kept_out(words)
    if rest is None:
        assert clause is None
        return
    assert clause is not None
    start, end, colours = clause
    assert " ".join([*words[:start], *words[end:]]) == rest
    assert [c.value for c in colours] == kept


@pytest.mark.parametrize(
    ("tokens", "unresolved"),
    [
        ("get the basket into the room that with", ("the room that with",)),
        ("push the chair to the room of", ("the room of",)),
        ("go to the room that is green", ()),
        ("take the basket to the green room", ()),
        ("go to the room of the red basket , then stop", ()),  # a colour: resolved or not
    ],
)
def test_a_room_described_by_a_clause_that_names_no_colour_is_unresolved(
    tokens: str, unresolved: tuple[str, ...]
) -> None:
    assert unresolved_room_clauses(tokens.split()) == unresolved


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("get to the green room , swing by the red room on the way",
         "go to the red room , then get to the green room"),
        ("proceed to green room , route via red", "go to red , then proceed to green room"),
        ("chair to yellow room then wait in blue room",
         "chair to yellow room then go to blue room"),
        ("go wait in the yellow room , im in a meeting in green", "go wait in the yellow room"),
        ("come to me , i'm in the green room", "come to me , i'm in the green room"),
        ("put the chair in the green room , the client needs a seat there",
         "put the chair in the green room"),
        ("put the basket in green , the chair needs to go to yellow",
         "put the basket in green , put the chair to yellow"),  # an errand, not an aside
        ("head south 3 and stop , thats your drop point", "head south 3 and stop"),
        ("go north 1 step , like a woodpecker hopping up a trunk", "go north 1 step"),
        ("go down , down , down , down - that's 4 down", "go down , down , down , down"),
        ("back it up 1 north and hold", "go 1 north and wait"),
        ("take a step south , then another 1 , then stop there", "take 2 steps south"),
        ("go down 3 , wait no , make it 2", "go down 3 , wait no , make that 2"),
    ],
)  # fmt: skip
def test_office_and_crowd_phrasings_are_read_as_the_corpus_says_them(typed: str, read: str) -> None:
    assert " ".join(without_wrappers(typed.split())) == read


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        ("four", "go to red via yellow, and dont go in green at all",
         "ltl:F (yellow & F red) & G !green"),
        ("five", "go to yellow room thru red but stay out of magneta",
         "ltl:F (red & F yellow) & G !magenta"),
        ("classic", "go to red room, on 2nd thought go to green", "goal:agentInRoom agent0 room1"),
        ("five", "push the 2nd closest block to red", "goal:blockInRoom block2 room0"),
        ("classic", "get to the green room, swing by the red room on the way",
         "ltl:F (red & F green)"),
        ("classic", "go down 3, wait no, make it 2", "actions:south,south"),
        ("four", "put the chair in the green room, the client needs a seat there",
         "goal:blockInRoom block0 room2"),
        ("four", "chair to yellow room then wait in blue room",
         "goal:blockInRoom block0 room1 agentInRoom agent0 room3"),
        ("four", "go wait in the yellow room, im in a meeting in green",
         "goal:agentInRoom agent0 room1"),
        ("five", "head to the green room when you get a sec", "goal:agentInRoom agent0 room2"),
        ("classic", "punta ka sa red room lang, thanks po", "goal:agentInRoom agent0 room0"),
        ("classic", "south ka muna 4 steps tapos west 2",
         "actions:south,south,south,south,west,west"),
        ("four", "punta ka sa red room pero wag kang papasok sa green ha",
         "ltl:F red & G !green"),
        ("five", "i-push mo yung chair sa green room, tapos balik ka sa blue",
         "goal:blockInRoom block1 room2 agentInRoom agent0 room3"),
        ("five", "back it up one north and hold", "actions:north"),
        ("four", "Go down, down, down, down - that's 4 down", "actions:south,south,south,south"),
        ("classic", "Be advised, move the basket to the blue room and stage there",
         "goal:blockInRoom block0 room2 agentInRoom agent0 room2"),
        ("classic", "Proceed to green room, route via red, copy", "ltl:F (red & F green)"),
        ("five", "one step east, then one step south, and hold for a count of five",
         "actions:east,south"),
        ("five", "Go to the green room, the blue backpack's in there with my binoculars",
         "goal:agentInRoom agent0 room2"),
        ("four", "Get to the red room but keep out of the green, there's a nest in there",
         "ltl:F red & G !green"),
        ("five", "Evacuate the blue backpack to the red room", "goal:blockInRoom block3 room0"),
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
        ("classic", "pakilinis naman yung red room pls", "'pakilinis' is nothing the robot"),
        ("four", "pakibuksan yung door sa green room", "'pakibuksan' is nothing the robot"),
        ("classic", "Basket case! Get the basket into the room that rhymes with 'seen'",
         "'the room that with' is no one room here"),
        ("four", "The seat needs a new home: push the chair to the room of envy",
         "'the room of' is no one room here"),
    ],
)  # fmt: skip
def test_what_no_reading_can_carry_out_is_refused_and_said(
    refuses: Callable[[str, str, str], None], world: str, text: str, said: str
) -> None:
    refuses(world, text, said)
