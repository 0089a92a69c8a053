"""Commands typed in another language: read word for word, and only when they are foreign."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.language import lexicon as lx
from draggn.language.english import english_count
from draggn.language.foreign import FOREIGN_ENOUGH, RARE_IN_ENGLISH, in_english

#: words of the glossary that are common English words too ("den", "pro", "a")
ENGLISH_TOO = sorted(w for w in lx.FOREIGN_WORDS if english_count(w) >= RARE_IN_ENGLISH)
FOREIGN_ONLY = sorted(
    w for w in lx.FOREIGN_WORDS if english_count(w) < RARE_IN_ENGLISH and w not in lx.KEYWORDS
)
ENGLISH = ["go", "to", "the", "red", "room", "take", "basket", "then", "two", "steps", "left"]


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("geh in den roten raum", "go in the red room"),
        ("ga naar de gele kamer", "go to the yellow room"),
        ("geh 2 schritte nach süden", "go 2 steps south"),
        ("lleva la silla al cuarto azul", "take the chair to the cuarto azul"),
        (
            "red room mein jao , lekin magenta mat jana",
            "go to red room , but never enter magenta ,",
        ),
        ("midori no heya ni itte kudasai", "green room go"),
    ],
)
def test_a_foreign_command_is_read_word_for_word(typed: str, read: str) -> None:
    words, corrections = in_english(typed.split())
    assert " ".join(words) == read
    assert [(c.typed, c.read_as) for c in corrections] == [(typed, read)]


#: ... but "de", which before a block's or a room's word is Caribbean English's "the" (below)
_ENGLISH_TOO_ALONE = [w for w in ENGLISH_TOO if w != "de"]


@given(st.lists(st.sampled_from(ENGLISH + _ENGLISH_TOO_ALONE), max_size=12))
def test_english_words_alone_are_never_translated(words: list[str]) -> None:
    """However many glossary words that are English too ("den", "pro", "a") a command has,
    it is English unless two of its words are foreign only."""
    assert in_english(words) == (words, [])


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("take de basket to de red room", "take the basket to the red room"),
        ("push de chair by de blue room", "push the chair to the blue room"),
        ("go to de room", "go to the room"),
        # "de" before no block's or room's word stays, as a name or another tongue's word
        ("go to the red room , de luca said", "go to the red room , de luca said"),
    ],
)
def test_caribbean_de_is_the_before_a_block_or_a_room(typed: str, read: str) -> None:
    words, _ = in_english(typed.split())
    assert " ".join(words) == read


@given(
    st.lists(st.sampled_from(ENGLISH), max_size=8),
    st.lists(st.sampled_from(FOREIGN_ONLY), min_size=0, max_size=4),
)
def test_two_foreign_words_make_a_command_foreign(english: list[str], foreign: list[str]) -> None:
    words = english + foreign
    read, corrections = in_english(words)
    if len(foreign) < FOREIGN_ENOUGH:
        # one foreign word alone is read only as a way of the compass where a way stands
        # ("go oeste"), and reported so; every other word is as typed
        assert len(read) == len(words)
        changed = [(typed, said) for typed, said in zip(words, read, strict=True) if typed != said]
        assert all(lx.FOREIGN_WORDS[typed] == said for typed, said in changed)
        assert all(said in ("north", "south", "east", "west") for _, said in changed)
        assert [(c.typed, c.read_as) for c in corrections] == changed
    else:
        assert not set(foreign) & set(read) - set(lx.FOREIGN_WORDS.values())


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("hie thee to the crimson chamber", "go to the crimson chamber"),
        ("go thou east one pace", "go east one pace"),
        ("prithee bear the basket hither", "please bear the basket here"),
        ("betake thyself unto yon green room", "go unto that green room"),
        ("thou art in blue , go to red", "you are in blue , go to red"),
        ("avast , two paces south", "two paces south"),  # the call goes, and its comma
        # regional English, read as the standard's
        ("och , awa doon tae the red room , wee robot", "go down to the red room , robot"),
        ("nuh badda go inna di green room", "don't go into the green room"),
        ("dinnae gan near the magenta room", "don't go near the magenta room"),
        ("you oughta go to red , y'all", "you ought to go to red ,"),
        ("lah , push the basket to blue", "push the basket to blue"),
        ("ye gonna go intae the green room", "you going to go into the green room"),
    ],
)
def test_older_english_is_read_as_todays(typed: str, read: str) -> None:
    words, corrections = in_english(typed.split())
    assert " ".join(words) == read
    assert [(c.typed, c.read_as) for c in corrections] == [(typed, read)]


@given(
    st.lists(
        st.sampled_from(sorted({*lx.OLDER_ENGLISH, *lx.REGIONAL_ENGLISH})), min_size=1, max_size=6
    )
)
def test_no_word_of_older_or_regional_english_is_left_unread(words: list[str]) -> None:
    read, corrections = in_english(["go", *words, "north"])
    assert not set(read) & {*lx.OLDER_ENGLISH, *lx.REGIONAL_ENGLISH}
    assert len(corrections) == 1


@pytest.mark.parametrize("word", sorted(lx.REGIONAL_ENGLISH))
def test_no_word_of_regional_english_is_a_keyword(word: str) -> None:
    """Read wherever they stand, so none may be a word the robot reads a meaning from."""
    assert word not in set(lx.KEYWORDS)
