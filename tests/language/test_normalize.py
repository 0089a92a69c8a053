"""One normalisation of text: what it removes, what it keeps, and that it is idempotent."""

from __future__ import annotations

import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from draggn.language.english import english_count
from draggn.language.normalize import normalize_text
from draggn.language.tokenize import tokenize

COMMAND = st.text(
    alphabet=st.sampled_from(list("go up left to the red room 3 ,.!?;:-'\"()&+ÄéＧ🙂➡️\u200d\t")),
    max_size=60,
)


@given(st.text(max_size=80))
@example("A\x1bL")  # a control character joined "a l" into "al" after the shorthand had run
def test_normalising_twice_changes_nothing(text: str) -> None:
    once = normalize_text(text)
    assert normalize_text(once) == once


@given(st.text(max_size=80))
def test_normal_text_has_no_symbols_and_no_edge_marks(text: str) -> None:
    normal = normalize_text(text)
    assert normal == normal.strip()
    assert "  " not in normal
    assert not normal.startswith((",", ".")) and not normal.endswith((",", "."))
    for character in normal:
        assert character.isalnum() or character in " ,.'", (text, normal)


@given(COMMAND)
def test_tokens_of_normal_text_survive_a_round_trip(text: str) -> None:
    """The segmenter joins tokens with spaces and tokenises again: nothing may change."""
    tokens = tokenize(normalize_text(text))
    assert tokenize(" ".join(tokens)) == tokens


@pytest.mark.parametrize(
    ("typed", "normal"),
    [
        ("Go To The Red Room!!!", "go to the red room"),
        ("go to the red room ??", "go to the red room"),
        ("GO UP 3 STEPS.", "go up 3 steps"),
        ("go up 3 steps,, then left", "go up 3 steps , then left"),
        ("go up... then left?!", "go up , then left"),  # an ellipsis is a pause
        ("go to the red room — no, the green one", "go to the red room , no , the green one"),
        ("left - no wait - right", "left , no wait , right"),
        ("yellow room pls–oh wait", "yellow room please , oh wait"),
        ("the top-left room", "the top left room"),  # a hyphen inside a word joins nothing
        ("press S 3 times", "go down 3 times"),  # a game's keys
        ("tap A once then W once", "go left once then up once"),
        ("go s then s then d", "go down then down then right"),
        ("press the D key", "go right"),
        ("press a 3x", "go left 3 times"),
        ("take a basket to a room", "take a basket to a room"),  # "a" is no key unpressed
        ("d", "right"),  # a command of nothing but keys, with an "a" or a "d"
        ("a a a", "left , left , left"),
        ("`s` `a`", "down , left"),
        ("w", "w"),  # up as a key, west on a compass: left for the robot to ask about
        ("thats the room", "that's the room"),  # contractions typed without the apostrophe
        ("the room ur in", "the room you're in"),
        ("whatever room its in", "whatever room it's in"),
        ("go to its room", "go to its room"),
        ("stay outta green", "stay out of green"),
        ("\u2b05\ufe0f\u2b05\ufe0f\u2b07\ufe0f", "left , left , down"),  # arrows that point a way
        ("go \u2b05\ufe0f 4\ufe0f\u20e3", "go left 4"),
        ("\u27a1\ufe0f\u27a1\ufe0f", "right , right"),  # alone, a rightward arrow points
        ("\U0001f7e8 chair \u2192 \U0001f7e5", "yellow chair to red"),  # ... else it is "to"
        ("w x2 , s", "west 2 , south"),  # a compass route has no "a" or "d"
        ("ｇｏ ｕｐ ３", "go up 3"),
        ("go ➡️ north 🙂", "go north"),
        ("don't go 'left'", "don't go left"),
        ("push the chair & go back", "push the chair and go back"),
        ('go to the "red" room (please)', "go to the red room please"),
        ("go\u200b up\ttwo", "go up two"),
        ("go to the room that isn t red", "go to the room that isn't red"),
        ("you can t enter the green room", "you can't enter the green room"),
        ("go to the chin t room", "go to the chin t room"),
        ("go down a couple of steps", "go down two steps"),
        ("turn left a couple times", "turn left two times"),
        ("get to red rm w/o going thru green", "get to red room without going thru green"),
        ("go w/ the basket to the blue rm.", "go with the basket to the blue room"),
        ("go to the farm room", "go to the farm room"),  # only whole words
        ("go south a coupla steps", "go south two steps"),
        ("II steps west", "2 steps west"),  # a count in Roman numerals, before what it counts
        ("go north iii times", "go north 3 times"),
        ("i go west", "i go west"),
        # punctuation said aloud, as dictation types it
        ("go to the red room period", "go to the red room"),
        ("move the chair comma then go to green", "move the chair , then go to green"),
        ("new line go west one step", "go west one step"),
        ("open quote go to the red room close quote", "go to the red room"),
        ("go west three steps question mark", "go west three steps"),
        ("wait for a short period", "wait for a short period"),
        ("the period of the red room", "the period of the red room"),
        # a slash between spaces ends a line; one inside a word does not
        ("hi / go west / thanks", "hi . go west . thanks"),
        ("the red/green room", "the red green room"),
        # oaths censored with stars go; markdown's stars stay only as emphasis
        ("go the h*ll to magenta", "go to magenta"),
        ("just f***ing move the chair", "just move the chair"),
        ("son of a b****, go", "son of a , go"),
        ("*go to red*", "go to red"),
        ("**red room** now", "red room now"),
        ("go south half a dozen steps", "go south six steps"),
        ("a dozen steps", "twelve steps"),
    ],
)
def test_examples(typed: str, normal: str) -> None:
    assert normalize_text(typed) == normal


@given(
    st.sampled_from(["go to the red room", "take the basket to the green room"]),
    st.lists(st.sampled_from(["!", "?", ".", "!!!", " ?", "🙂", "..."]), max_size=4),
)
def test_trailing_punctuation_never_changes_the_text(command: str, tail: list[str]) -> None:
    assert normalize_text(command + "".join(tail)) == command


@pytest.mark.parametrize(
    ("typed", "normal"),
    [
        ("N x3", "north 3"),
        ("W x2, S x1", "west 2 , south 1"),
        ("n n e", "north , north , east"),
        ("n,n,w", "north , north , west"),
        ("e 2 then n", "east 2 , north"),
        ("move S x3", "south 3"),  # after a verb of going
        ("go w x2, n", "west 2 , north"),
    ],
)
def test_a_route_of_compass_letters_is_spelled_out(typed: str, normal: str) -> None:
    assert normalize_text(typed) == normal


@given(
    st.lists(st.sampled_from(["n", "s", "e", "w", "x2", "3", ","]), min_size=1, max_size=6),
    st.sampled_from(["the", "red", "room", "and", "please", "push"]),
)
def test_compass_letters_among_other_words_are_left_to_the_reader(
    letters: list[str], word: str
) -> None:
    """Only a whole command of compass letters is a route (a verb of going may open it): with
    any other word in it, "n" stays the shorthand it is elsewhere ("go up n then right"), and
    "e" or "w" stay as typed."""
    text = " ".join([word, *letters])
    assert not {"north", "south", "east", "west"} & set(normalize_text(text).split())


@pytest.mark.parametrize(
    ("typed", "normal"),
    [
        ("🪑➡️ green room", "chair to green room"),
        ("🧺 to blue pls 🙏", "basket to blue please"),
        ("🎒 → magenta 😊", "backpack to magenta"),
        ("go ➡️ north 🙂", "go north"),
        ("chair => yellow", "chair to yellow"),
    ],
)
def test_pictures_of_objects_are_their_words_and_arrows_say_to(typed: str, normal: str) -> None:
    assert normalize_text(typed) == normal


@pytest.mark.parametrize(
    ("typed", "normal"),
    [
        ("1. green room 2. red room", "green room , then red room"),
        ("1) go north 2 steps 2) then west 1", "go north 2 steps , then west 1"),
        ("1/ south 2/ south 3/ south", "south , then south , then south"),
        ("todo: (a) visit red (b) visit green", "visit red , then visit green"),
        ("Step 1 - go up. Step 2 - go left.", "go up . then go left"),
        ("step one: go up; step two: go left", "go up , then go left"),
    ],
)
def test_a_list_typed_in_one_line_is_its_items_in_turn(typed: str, normal: str) -> None:
    assert normalize_text(typed) == normal


@pytest.mark.parametrize(
    "typed",
    ["go left 1. then up 2.", "go up 2) then left", "put it in room 1. then room 2.",
     "2) go up 3) go left", "go up 1 then go right 2 steps"],
)  # fmt: skip
def test_numbers_that_count_no_list_from_the_start_stay_counts(typed: str) -> None:
    """A list counts on from 1 (or "a") and starts the command (or follows a heading's ":"):
    elsewhere "1." ends "go left 1." and "2)" is a count in brackets."""
    assert "then then" not in normalize_text(typed)
    assert [w for w in normalize_text(typed).split() if w.isdigit()] == [
        w
        for w in tokenize(normalize_text(typed.replace(")", " ").replace(".", " ")))
        if w.isdigit()
    ]


@given(
    st.lists(
        st.sampled_from(["go up", "go left 2", "green room", "take it to red"]),
        min_size=2,
        max_size=4,
    )
)
def test_every_item_of_a_numbered_list_is_kept_in_its_order(items: list[str]) -> None:
    typed = " ".join(f"{n}) {item}" for n, item in enumerate(items, start=1))
    assert normalize_text(typed).split(" , then ") == items


@pytest.mark.parametrize(
    ("typed", "normal"),
    [
        ("[ ] visit red [ ] visit green", "visit red , then visit green"),
        # a tick may mark what is done or what is chosen: a choice, which the robot asks about
        ("- [x] go up 1 - [ ] go left 2", "go up 1 or go left 2"),
        ("- [x] go up 1 - [x] go left 2", "go up 1 , then go left 2"),
        ("TODO: [ ] robot in red [ ] chair in yellow", "robot in red , then chair in yellow"),
        ("steps: west, south", "west , south"),
        ("Plan: go to the red room", "go to the red room"),
        ("go to [the] red room", "go to the red room"),
    ],
)
def test_a_checklist_and_a_heading_are_read_as_what_they_list(typed: str, normal: str) -> None:
    assert normalize_text(typed) == normal


@pytest.mark.parametrize(
    ("typed", "normal"),
    [
        ("go to green (the one at the top left) and wait", "go to green and wait"),
        ("take the basket - it's red - to blue", "take the basket to blue"),
        ("take the chair to - actually the basket - to blue",
         "take the chair to , actually the basket , to blue"),
        ("todo: (a) visit red (b) visit green", "visit red , then visit green"),
        ("goto(green)", "goto green"),
        ("go left - then right - then up", "go left , then right , then up"),
        ("R D", "right , down"),
        ("DDDLL", "down , down , down , left , left"),
        ("dull", "dull"),
        ("blue > green > red", "blue to green to red"),
    ],
)  # fmt: skip
def test_asides_letters_and_arrows_are_read_as_meant(typed: str, normal: str) -> None:
    assert normalize_text(typed) == normal


@pytest.mark.parametrize(
    ("typed", "normal"),
    [
        ("goto yel low", "goto yellow"),
        ("take the backpack to the mag enta room", "take the backpack to the magenta room"),
        ("step e ast once", "step east once"),
        ("push the ch air north", "push the chair north"),
        ("walk int he yellow room", "walk in the yellow room"),
        ("go tot he red room", "go to the red room"),
        ("take the b\u0430g to the blu\u0435 room", "take the bag to the blue room"),
        # spelled out letter by letter
        ("go to the g-r-e-e-n room", "go to the green room"),
        ("move the B A C K P A C K to the R E D room", "move the backpack to the red room"),
        ("take the c.h.a.i.r to blue", "take the chair to blue"),
        ("bring the ch-ai-r here", "bring the chair here"),
        ("go r d l", "go r d l"),
        ("go to the gr\u0435\u0435n room", "go to the green room"),
        # two English words stay two, and a word wholly in another alphabet stays in it
        ("go back pack your things", "go back pack your things"),
        ("the red dish", "the red dish"),
        ("\u0438\u0434\u0438 \u0432 \u0437\u0435\u043b\u0451\u043d\u0443\u044e",
         "\u0438\u0434\u0438 \u0432 \u0437\u0435\u043b\u0451\u043d\u0443\u044e"),
    ],
)  # fmt: skip
def test_words_with_stray_spaces_or_look_alike_letters_are_mended(typed: str, normal: str) -> None:
    assert normalize_text(typed) == normal


@given(
    st.sampled_from(
        sorted(
            {
                "green",
                "yellow",
                "magenta",
                "basket",
                "chair",
                "backpack",
                "north",
                "south",
                "east",
                "west",
            }
        )
    ),
    st.integers(1, 7),
)
def test_a_keyword_split_by_a_stray_space_is_one_word_again(word: str, cut: int) -> None:
    """Split anywhere, a keyword is mended unless both pieces are English words themselves
    ("back pack" may be meant so)."""
    first, second = word[: cut % (len(word) - 1) + 1], word[cut % (len(word) - 1) + 1 :]
    typed = f"go to the {first} {second} now"
    both_english = bool(english_count(first)) and bool(english_count(second))
    assert (word in normalize_text(typed).split()) != both_english
