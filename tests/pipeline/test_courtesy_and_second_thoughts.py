"""Courteous, long-winded requests ("I'd be ever so grateful if you could ...", "if it's not
too much bother", "sorry to be a pest, but ..."), people who change one piece of what they
said by naming it ("scratch the last west", "make the south a north"), texters, learners who
mix in their own words ("dos pas", "đi đến") and people who name a room by what is in it or
where it is on the map."""

from __future__ import annotations

from collections.abc import Callable

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.language.afterthoughts import (
    without_asides_between,
    without_idle_head,
    without_idle_tail,
)
from draggn.language.named_back import named_taken_back
from draggn.language.politeness import without_courtesy


@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        # the courteous register: gratitude, wonder, hope, kindness, "would you mind ...ing"
        ("four", "I would be most obliged if you'd pop into the green room.",
         "goal:agentInRoom agent0 room2"),
        ("five", "I was just wondering whether you might take the chair to the red room?",
         "goal:blockInRoom block1 room0"),
        ("classic", "I'm rather hoping you could step west twice, thank you.",
         "actions:west,west"),
        ("four", "Could you be good enough to walk three steps north?",
         "actions:north,north,north"),
        ("five", "Would you mind awfully pushing the green bag into the red room?",
         "goal:blockInRoom block2 room0"),
        ("classic", "Might I ask you to head into the green room?",
         "goal:agentInRoom agent0 room1"),
        ("four", "Would it be terribly rude of me to ask you to go to the red room?",
         "goal:agentInRoom agent0 room0"),
        # conditions of courtesy, which are nothing to check
        ("four", "If it isn't too much trouble for you, go to the yellow room.",
         "goal:agentInRoom agent0 room1"),
        ("classic", "If you wouldn't mind too much, take the basket to the green room.",
         "goal:blockInRoom block0 room1"),
        ("five", "If you have a free minute, move the backpack to the red room.",
         "goal:blockInRoom block3 room0"),
        ("four", "go east once, if that's alright with you", "actions:east"),
        ("five", "Whenever you get a chance, go into the magenta room.",
         "goal:agentInRoom agent0 room4"),
        # what is said before the request, about the speaker or in apology
        ("five", "Sorry to be a pest, but would you go to the yellow room?",
         "goal:agentInRoom agent0 room1"),
        ("four", "Hi there. I hope I'm not bothering you, but go to the green room please.",
         "goal:agentInRoom agent0 room2"),
        ("classic", "I'm so sorry to trouble you, but my feet hurt, so bring the basket here.",
         "goal:blockInRoom block0 room2"),
        # ... and between its parts, or after it
        ("five", "go east, I'm hopeless with directions, three steps", "actions:east,east,east"),
        ("four", "walk 2 steps south, I'm checking the floor for the new carpet",
         "actions:south,south"),
        ("five", "take the chair to the blue room. It's for my aunt, she's in there.",
         "goal:blockInRoom block1 room3"),
        # a block said to find its way somewhere, and one brought from a room
        ("five", "make sure the yellow chair finds its way to the red room",
         "goal:blockInRoom block1 room0"),
        ("five", "bring me the green bag from the magenta room", "goal:blockInRoom block2 room3"),
        # one piece taken back, or changed, by naming it
        ("classic", "west, then south, then south again. scratch the last south",
         "actions:west,south"),
        ("five", "north then west, then forget the west, go east", "actions:north,east"),
        ("four", "step west, then south. actually make the south a north",
         "actions:west,north"),
        ("five", "east then south, but not the south, do north instead", "actions:east,north"),
        ("five", "go to the green room, then to yellow, wait, scratch the yellow, then to red",
         "ltl:F (green & F red)"),
        ("five", "put the bag and the basket in the red room. actually, not the basket",
         "goal:blockInRoom block2 room0"),
        ("four", "step south three times. hmm, make it just twice", "actions:south,south"),
        ("five", "green. no actually yellow. no green, final answer",
         "goal:agentInRoom agent0 room2"),
        ("four", "go west, then west again, then south... wait not south, north",
         "actions:west,west,north"),
        # texters and learners
        ("five", "go north 1 n west 2", "actions:north,west,west"),
        ("four", "tres pas to the east please", "actions:east,east,east"),
        ("classic", "đi đến the red room", "goal:agentInRoom agent0 room0"),
        ("five", "go to the amarela room por favor", "goal:agentInRoom agent0 room1"),
        ("five", "bring the basket red here, onegai", "goal:blockInRoom block0 room3"),
        ("five", "go to nord twice and to sud once", "actions:north,north,south"),
        # rooms by what is in them, or where they are on the map
        ("five", "go to the backpack room", "goal:agentInRoom agent0 room2"),
        ("five", "top right", "goal:agentInRoom agent0 room4"),
        ("four", "go to the yellow room, ah you are already there... no, the green room",
         "goal:agentInRoom agent0 room2"),
        ("four", "go to the orange room, oh wait there isn't one, the yellow one then",
         "goal:agentInRoom agent0 room1"),
        ("four", "first the red room, the yellow room after that", "ltl:F (red & F yellow)"),
        ("five", "can i have the yellow chair", "goal:blockInRoom block1 room3"),
        ("four", "fetch chair", "goal:blockInRoom block0 room3"),
        ("four", "bring it into the green room and wait there with it",
         "goal:blockInRoom block0 room2 agentInRoom agent0 room2"),
        ("five", "walk east twice but not north", "actions:east,east"),
        ("four", "go to the green room, and then come back up to me", "ltl:F (green & F blue)"),
    ],
)  # fmt: skip
def test_carried_out(carries_out: Callable[[str, str, str], None], world, text, meant) -> None:
    carries_out(world, text, meant)


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("five", "take the bag to red. wait no dont do anything sorry", "takes back"),
        # a verb the robot cannot obey is no idle opener to drop
        ("four", "water the plants, then go to the green room", "cannot do"),
    ],
)
def test_refused(refuses: Callable[[str, str, str], None], world, text, said) -> None:
    refuses(world, text, said)


_REQUESTS = ["go to the red room", "take the chair to the blue room", "walk 3 steps north"]
_WRAPPERS = [
    "i'd be ever so grateful if you could {}",
    "i was wondering if you'd be kind enough to {}",
    "i was hoping that you might {}",
    "would you be so good as to {}",
    "might i ask you to {}",
    "if it's not too much of an imposition , {}",
    "{} , if that's quite all right with you",
    "if you have a spare moment , {}",
]


@given(st.sampled_from(_REQUESTS), st.sampled_from(_WRAPPERS))
def test_courtesy_leaves_the_request_as_it_was(request: str, wrapper: str) -> None:
    """Taking off any courteous wrapping leaves the request's own words, in order."""
    read = without_courtesy(" " + wrapper.format(request)).split()
    assert [w for w in read if w != ","] == request.split()


@given(st.sampled_from(_REQUESTS))
def test_no_courtesy_no_change(request: str) -> None:
    assert without_courtesy(" " + request) == " " + request


_WAYS = ["north", "south", "east", "west"]


@given(st.lists(st.sampled_from(_WAYS), min_size=2, max_size=5))
def test_scratching_the_last_way_leaves_the_route_before_it(route: list[str]) -> None:
    """ "A , then B , then C . scratch the last C" is the route without its last C."""
    text = " , then ".join(route) + f" . scratch the last {route[-1]}"
    forgotten = named_taken_back(text)
    assert forgotten is not None
    read = [w for w in forgotten.read_as.split() if w in _WAYS]
    last = max(i for i, way in enumerate(route) if way == route[-1])
    assert read == route[:last] + route[last + 1 :]


@given(st.lists(st.sampled_from(_WAYS), min_size=1, max_size=4), st.sampled_from(_WAYS))
def test_making_a_way_another_changes_only_its_last_saying(route: list[str], meant: str) -> None:
    text = " , then ".join(route) + f" . actually make the {route[-1]} a {meant}"
    changed = named_taken_back(text)
    assert changed is not None
    assert [w for w in changed.read_as.split() if w in _WAYS] == [*route[:-1], meant]


def test_a_piece_not_said_is_not_taken_back() -> None:
    assert named_taken_back("go north , then east . scratch the last west") is None


@pytest.mark.parametrize(
    ("words", "kept"),
    [
        ("sorry to be fussy , but go to the red room", "go to the red room"),
        ("hello there . this is a silly request , but go left", "go left"),
        ("i hope i'm not interrupting , so go to green", "go to green"),
        ("recharge your battery , then go to green", "recharge your battery , then go to green"),
        ("right , go to the red room", "right , go to the red room"),
    ],
)
def test_idle_head(words: str, kept: str) -> None:
    assert without_idle_head(words.split()) == kept.split()


@pytest.mark.parametrize(
    ("words", "kept"),
    [
        ("go west , i always mix them up , 2 steps", "go west , 2 steps"),
        ("go west , i mean east , 2 steps", "go west , i mean east , 2 steps"),
        ("i want it , go west , 2 steps", "i want it , go west , 2 steps"),
    ],
)
def test_asides_between(words: str, kept: str) -> None:
    assert without_asides_between(words.split()) == kept.split()


@pytest.mark.parametrize(
    ("words", "kept"),
    [
        ("go south 2 , i'm measuring the room for a rug", "go south 2"),
        ("go to red , my friend says it's lovely in there", "go to red"),
        ("go to red , i'll be in there", "go to red , i'll be in there"),
        ("go to red , i always get those two muddled", "go to red"),
    ],
)
def test_idle_tail_about_the_speaker(words: str, kept: str) -> None:
    assert without_idle_tail(words.split()) == kept.split()
