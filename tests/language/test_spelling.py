"""Spelling correction of unknown words: known words stay, slips become the word meant."""

from __future__ import annotations

from collections import Counter

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.language.english import english_count
from draggn.language.lexicon import FILLER_WORDS, KEYWORD_SENSES, KEYWORDS
from draggn.language.noise import typo
from draggn.language.spelling import (
    KEYWORD_RATIO,
    MAX_PIECES,
    MIN_PIECE,
    Correction,
    SpellingCorrector,
    _split_into,
)
from draggn.models.reading import likely_typos

VOCABULARY = ["the", "go", "to", "room", "take", "push", "into", "steps", "then", "goto", "it"]
CORRECTOR = SpellingCorrector(VOCABULARY, KEYWORDS, KEYWORD_SENSES)
KNOWN = sorted(CORRECTOR.known)


@given(st.lists(st.sampled_from(KNOWN), max_size=12))
def test_known_words_are_never_changed(tokens: list[str]) -> None:
    corrected, corrections = CORRECTOR.correct(tokens)
    assert corrected == tokens
    assert corrections == []


@given(st.lists(st.text(alphabet="abcdefghijklmnopqrstuvwxyz0123456789,", max_size=10)))
def test_corrections_only_touch_unknown_words(tokens: list[str]) -> None:
    corrected, corrections = CORRECTOR.correct(tokens)
    # (a word heard as two, "the bask it", is corrected as the pair it begins)
    assert {c.typed.split(" ")[0] for c in corrections} <= set(tokens) - CORRECTOR.known
    for correction in corrections:
        assert all(piece in CORRECTOR.known for piece in correction.read_as.split(" "))
    touched = {word for c in corrections for word in c.typed.split(" ")}
    unchanged = [t for t in tokens if t not in touched]
    assert all(t in corrected for t in unchanged)


@given(
    st.sampled_from(["green", "yellow", "basket", "chair", "right", "north", "magenta"]),
    st.randoms(use_true_random=False),
)
def test_one_slip_of_a_long_keyword_is_read_as_a_keyword_one_edit_away(word, rng) -> None:
    """...unless the slip is itself a word of English not many times rarer ("chai", "hair")."""
    slipped = typo(rng, word)
    read = CORRECTOR.correct_word(slipped)
    real_word = english_count(slipped) * KEYWORD_RATIO > english_count(word)
    if slipped == word or slipped in CORRECTOR.known or real_word:
        assert read is None or (
            real_word and english_count(read) >= KEYWORD_RATIO * english_count(slipped)
        )
    else:
        assert read is not None and read in CORRECTOR.keywords


@pytest.mark.parametrize(
    ("typed", "meant"),
    [("rush", "push"), ("like", "lime"), ("hair", "chair"), ("link", "pink"), ("moves", "move")],
)
def test_a_common_english_word_is_not_taken_for_a_slip_of_a_rarer_one(typed, meant) -> None:
    """ "rush over to the yellow room" has no typo; "like" is no slip of "lime"."""
    corrector = SpellingCorrector([*VOCABULARY, "move"], KEYWORDS, KEYWORD_SENSES)
    assert corrector.correct_word(typed) is None
    assert corrector.correct_word(typed, before_room=True) in (None, typed)
    seeded = SpellingCorrector(
        [*VOCABULARY, "move"], KEYWORDS, KEYWORD_SENSES, keep_english_words=False
    )
    assert seeded.correct_word(typed, before_room=typed == "link") == meant


@pytest.mark.parametrize(
    ("typed", "read"), [("tow", "two"), ("rom", "room"), ("thee", "three"), ("light", "right")]
)
def test_a_rare_english_word_next_to_a_much_commoner_keyword_is_a_slip(typed, read) -> None:
    assert english_count(typed) > 0
    assert CORRECTOR.correct_word(typed) == read


@given(st.sampled_from(sorted(FILLER_WORDS)))
def test_filler_words_are_never_changed(word: str) -> None:
    corrector = SpellingCorrector(VOCABULARY, KEYWORDS, KEYWORD_SENSES, FILLER_WORDS)
    assert corrector.correct_word(word) is None
    assert corrector.correct_word(word, before_room=True) is None


def test_a_real_word_is_split_only_into_keywords() -> None:
    assert english_count("greenroom") > 0
    assert CORRECTOR.correct_word("greenroom") == "green room"
    assert english_count("within") > 0
    corrector = SpellingCorrector(["with", "in", "the"], KEYWORDS, KEYWORD_SENSES)
    assert corrector.correct_word("within") is None
    assert corrector.correct_word("withthe") == "with the"


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("gren", "green"),
        ("rigth", "right"),
        ("rde", "red"),
        ("baskte", "basket"),
        ("gotoo", "goto"),
        ("redroom", "red room"),
        ("gotothe", "goto the"),  # the fewest known pieces
        ("intothe", "into the"),
        ("lft", "left"),
        ("dwn", "down"),
        ("ewst", "west"),  # a swap beats a changed letter ("east")
        ("chairr", "chair"),  # chair or chairs: the same thing
        ("tight", "right"),  # right or eight: of different kinds, the lexicon's order
    ],
)
def test_examples(typed: str, read: str) -> None:
    assert CORRECTOR.correct_word(typed) == read


@pytest.mark.parametrize("typed", ["xyzzy", "qqqq", "ab", "3", "2x", "fox", "too", "est", "eset"])
def test_words_far_from_anything_stay_as_typed(typed: str) -> None:
    assert CORRECTOR.correct_word(typed) is None


@pytest.mark.parametrize(
    ("typed", "read"),
    [("rd", "red"), ("ref", "red"), ("eed", "red"), ("bleu", "blue"), ("gren", "green")],
)
def test_before_room_a_short_slip_is_read_as_its_colour(typed: str, read: str) -> None:
    corrected, _ = CORRECTOR.correct(["go", "to", "the", typed, "room"])
    assert corrected == ["go", "to", "the", read, "room"]


@pytest.mark.parametrize("typed", ["rd", "ref", "eed"])
def test_elsewhere_a_short_slip_is_left_alone(typed: str) -> None:
    assert CORRECTOR.correct(["go", typed, "now"])[0] == ["go", typed, "now"]


def test_the_world_words_win_ties() -> None:
    assert CORRECTOR.with_words(["yellow"]).correct_word("yelow") == "yellow"
    assert CORRECTOR.with_words(["yellow"]).keywords >= {"yellow"}


def test_corrections_say_what_was_read() -> None:
    _, corrections = CORRECTOR.correct(["go", "to", "the", "gren", "room"])
    assert corrections == [Correction("gren", "green")]
    assert str(corrections[0]) == "read 'gren' as 'green'"
    assert corrections[0].to_json() == {"typed": "gren", "read_as": "green"}


def test_slips_of_frequent_words_are_found_and_rare_real_words_kept() -> None:
    counts = Counter({"green": 500, "gren": 4, "room": 800, "rooom": 2, "zone": 3, "bin": 5})
    assert likely_typos(counts) == {"gren", "rooom"}


@pytest.mark.parametrize(
    ("typed", "read"), [("dont", "don't"), ("isnt", "isn't"), ("cant", "can't")]
)
def test_a_known_word_typed_without_its_apostrophe_is_that_word(typed: str, read: str) -> None:
    """Dropping "dont" as unknown would turn "don't go into the green room" into its opposite."""
    vocabulary = [*VOCABULARY, "don't", "isn't", "can't"]
    for corrector in (
        SpellingCorrector(vocabulary, KEYWORDS, KEYWORD_SENSES),
        SpellingCorrector(vocabulary, KEYWORDS, KEYWORD_SENSES).with_words(["green"]),
    ):
        corrected = corrector.correct(["go", typed, "go"])
        assert corrected == (["go", read, "go"], [Correction(typed, read)])


def test_without_the_apostrophe_word_in_the_vocabulary_nothing_is_invented() -> None:
    assert CORRECTOR.correct_word("dont") != "don't"


def _split_reference(word: str, known: frozenset[str], limit: int) -> list[str] | None:
    """The plain recursion the dynamic programme replaced: the first cut, shortest head
    first, that leaves a split with the fewest pieces."""
    if limit == 0:
        return None
    if word in known and limit < MAX_PIECES:
        return [word]
    best: list[str] | None = None
    for cut in range(MIN_PIECE, len(word) - MIN_PIECE + 1):
        if word[:cut] not in known:
            continue
        rest = _split_reference(word[cut:], known, limit - 1)
        if rest is not None and (best is None or 1 + len(rest) < len(best)):
            best = [word[:cut], *rest]
    return best


PIECES = ["go", "to", "the", "green", "room", "gr", "een", "ro", "om", "goto", "he", "it"]


@given(
    st.lists(st.sampled_from(PIECES), min_size=1, max_size=7),
    st.sets(st.sampled_from(PIECES), min_size=1),
)
def test_glued_words_split_as_the_plain_recursion_splits_them(pieces, known) -> None:
    """As the corrector asks: a word it does not know, at most :data:`MAX_PIECES` pieces."""
    word = "".join(pieces)
    words = frozenset(known) - {word}
    assert _split_into(word, words, MAX_PIECES) == _split_reference(word, words, MAX_PIECES)


def test_a_whole_command_typed_without_spaces_is_split() -> None:
    corrector = SpellingCorrector(["go", "to", "the", "green", "room"], KEYWORDS, KEYWORD_SENSES)
    assert corrector.correct_word("gotothegreenroom") == "go to the green room"


@pytest.mark.parametrize(("typed", "read"), [("teh", "the"), ("hte", "the"), ("ot", None)])
def test_two_swapped_letters_of_a_short_word_are_a_slip(typed: str, read: str | None) -> None:
    """ "teh" is no English word and "the" with two letters swapped; a two-letter word is
    too short to tell."""
    assert CORRECTOR.correct_word(typed) == read


HEARD = SpellingCorrector(
    [*VOCABULARY, "one", "step", "move", "basket"], KEYWORDS, KEYWORD_SENSES
).with_words(("red", "green", "blue", "yellow", "basket", "chair"))


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("go to the read room", "go to the red room"),
        ("go to the blew room", "go to the blue room"),
        ("go to the grin room", "go to the green room"),
        ("take the bask it to the yell oh room", "take the basket to the yellow room"),
        ("move the cher to the red room", "move the chair to the red room"),
        ("go one step rite", "go one step right"),
        ("move the basket too the red room", "move the basket to the red room"),
    ],
)
def test_words_that_sound_like_a_keyword_where_it_belongs_are_read_as_it(
    typed: str, read: str
) -> None:
    corrected, corrections = HEARD.correct(typed.split())
    assert " ".join(corrected) == read
    assert corrections


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("go to the right room", "go to the right room"),  # known, though it sounds like red
        ("go to the reading room", "go to the reading room"),
        ("the bga to the red room", "the bag to the red room"),  # one slip, not "bucket"
        ("go rite", "go rite"),  # "right" or "red"? a direction only after a step
    ],
)
def test_a_sound_alike_is_no_guess(typed: str, read: str) -> None:
    assert " ".join(HEARD.correct(typed.split())[0]) == read


def test_sounds_are_only_heard_in_a_users_command() -> None:
    """A corpus whose slips were seeded (``keep_english_words=False``) is read as before."""
    corpus = SpellingCorrector(VOCABULARY, KEYWORDS, KEYWORD_SENSES, keep_english_words=False)
    words = ["go", "to", "the", "blew", "room"]
    assert corpus.correct(words)[0] == words


def _texted_by_scan(corrector: SpellingCorrector, word: str) -> list[str]:
    """The reference for texted words: every known word scanned for the same first letter
    and consonants (doubled ones once), most preferred first."""
    vowels = set("aeiou")

    def consonants(w: str) -> str:
        kept = [c for c in w if c not in vowels]
        return "".join(c for i, c in enumerate(kept) if not i or c != kept[i - 1])

    if len(word) < 3 or vowels & set(word[:-1]) or len(consonants(word)) < 2:
        return []
    alike = [w for w in corrector.known if w[0] == word[0] and consonants(w) == consonants(word)]
    return sorted(alike, key=lambda w: (w not in corrector.keywords, corrector._rank[w]))


@given(st.text(alphabet="bcdfghlmnprstwyae", min_size=1, max_size=7))
def test_a_texted_word_is_the_first_known_word_of_its_consonants(word: str) -> None:
    """The texted-word lookup agrees with a plain scan of every known word: nothing where
    the scan finds nothing, else the scan's first word (or nothing, where words of different
    meaning tie or the typed word is the commoner English word)."""
    if word in CORRECTOR.known:
        return
    texted = CORRECTOR._texted(word)
    found = _texted_by_scan(CORRECTOR, word)
    if not found:
        assert texted is None
    else:
        assert texted in (None, found[0])


@pytest.mark.parametrize(
    ("typed", "read"),
    [("grn", "green"), ("ylw", "yellow"), ("mgnta", "magenta"), ("chr", "chair"),
     ("bskt", "basket"), ("sth", "south"), ("nrth", "north"), ("bckpck", "backpack")],
)  # fmt: skip
def test_words_texted_without_vowels_are_read(typed: str, read: str) -> None:
    assert CORRECTOR.correct_word(typed) == read


def test_two_texted_letters_are_read_only_along_a_route() -> None:
    assert CORRECTOR.correct(["go", "green", "then", "rd"])[0] == ["go", "green", "then", "red"]
    assert CORRECTOR.correct(["go", "rd", "now"])[0] == ["go", "rd", "now"]


@pytest.mark.parametrize(
    "tokens",
    [["it's", "cold", "in", "here"], ["for", "a", "test", "run"], ["so", "cold", "today"]],
)
def test_an_english_word_that_describes_is_no_keyword(tokens: list[str]) -> None:
    assert CORRECTOR.correct(tokens) == (tokens, [])
