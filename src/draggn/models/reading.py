"""How a model reads text: its tokens, with misspelt words corrected, the same in training and
at inference.

A model's config says how text becomes tokens (:meth:`GroundingConfig.tokens`: raw, or
normalised). With :attr:`GroundingConfig.correct_spelling` the tokens then go through the
spelling corrector (:mod:`draggn.language.spelling`) against the model's vocabulary and the
lexicon, both when the model trains and when it reads a command. For that to work the
vocabulary must not itself contain the slips: in a corpus with typos, "gren" occurs a dozen
times beside thousands of "green", and a vocabulary of every word seen three times would
know "gren" as a word of its own. So :func:`training_vocabulary` leaves out every word that
is one edit away from a word at least :data:`TYPO_RATIO` times as frequent (and never a
lexicon word), and training reads its texts through the corrector built on that vocabulary.
One difference: the corpus's typos were seeded into clean text, so there a slip that makes a
real word ("let" for "left") is known to be one and is corrected; in a user's command such a
word is kept (the corrector's English guard, :mod:`draggn.language.english`).

Words that stay unknown after correction are dropped from what the model reads, in training
and at inference alike, and reported as ignored: an unknown-word token carries no meaning,
yet at the end of a command ("..., please") it changes the state a GRU ends in.
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache

from rapidfuzz import process
from rapidfuzz.distance import OSA

from draggn.language import lexicon as lx
from draggn.language.afterthoughts import (
    without_asides_between,
    without_idle_head,
    without_idle_tail,
)
from draggn.language.anchors import (
    BLOCK_NAMES,
    BLOCK_PRONOUNS,
    PLURAL_STEP_NOUNS,
)
from draggn.language.foreign import in_english
from draggn.language.normalize import phrase_alternation
from draggn.language.patterns import READ_MARKS
from draggn.language.rephrasing import said_again, without_wrappers
from draggn.language.requests import asking_part
from draggn.language.schema import UnitKind
from draggn.language.spelling import MIN_LENGTH, TYPO_RATIO, Correction, SpellingCorrector
from draggn.language.taking_back import taking_back
from draggn.language.tokenize import Vocabulary, canonical_number
from draggn.models.config import GroundingConfig


@dataclass(frozen=True)
class Reading:
    """A command's tokens as the model reads them, and how they differ from what was typed."""

    tokens: tuple[str, ...]
    corrections: tuple[Correction, ...] = ()
    #: words the model does not know even after correction: they carry no meaning for it
    ignored: tuple[str, ...] = ()
    #: every token as read, corrected, the ignored words still in place: where an unknown
    #: word stood says what it was ("take the *lamp* to ...": an object)
    read_words: tuple[str, ...] = ()
    #: the words of clauses after the request that name nothing ("..., shake it off"), not
    #: read: reported where unknown, never a riddle (:mod:`draggn.language.afterthoughts`)
    idle: tuple[str, ...] = ()
    #: ... and of clauses before the request or between its parts that only greet, apologise
    #: or tell about the speaker ("sorry to be fussy , but ...", "..., i always mix them up ,")
    set_aside: tuple[str, ...] = ()

    @property
    def text(self) -> str:
        return " ".join(self.tokens)


@lru_cache(maxsize=32)
def corrector_for(vocabulary: Vocabulary, world: tuple[str, ...] = ()) -> SpellingCorrector:
    """The spelling corrector of a vocabulary (and a world's words, preferred), cached."""
    return _corrector(vocabulary.tokens[2:]).with_words(world)


#: words never "corrected" in a user's command: fillers, pronouns, colours no room here has
#: ("black" is not "back"), verbs of going, which are read as "go" instead ("went"), and
#: verbs of what the robot cannot do ("hold" is not "gold": the command is refused)
_PROTECTED = (
    lx.FILLER_WORDS
    | lx.PRONOUNS
    | lx.OTHER_COLOR_WORDS
    | lx.GOING_VERBS
    | (lx.MOVING_VERBS - {"tow"})  # "haul" is no "hall"; "move dwn tow steps" is two
    | set(lx.UNABLE_VERBS)
    | lx.NEVER_SLIPS
)


def _corrector(words: Sequence[str], *, keep_english_words: bool = True) -> SpellingCorrector:
    return SpellingCorrector(
        words,
        lx.KEYWORDS,
        lx.KEYWORD_SENSES,
        # where every unknown word is a seeded slip, none is protected either
        _PROTECTED if keep_english_words else (),
        keep_english_words=keep_english_words,
    )


def read_tokens(
    config: GroundingConfig,
    vocabulary: Vocabulary,
    text: str,
    kind: UnitKind | None = None,
    world: Sequence[str] = (),
) -> Reading:
    """``text`` as a model with ``config`` and ``vocabulary`` reads it."""
    tokens = config.tokens(text, kind)
    if not config.correct_spelling or (config.action_characters and kind is UnitKind.ACTION):
        return Reading(tuple(tokens), (), _ignored(tokens, vocabulary), tuple(tokens))
    tokens, unstretched = _unstretched(tokens, vocabulary)
    tokens, translated = in_english(tokens)
    corrected, corrections = _corrected(config, corrector_for(vocabulary, tuple(world)), tokens)
    corrections = [*unstretched, *translated, *corrections]
    unwrapped = without_wrappers(corrected)
    headless = without_asides_between(without_idle_head(unwrapped))
    corrected = without_idle_tail(headless)
    idle = headless[len(corrected) :]  # the tail (its unknown words still reported as ignored)
    set_aside = _dropped(unwrapped, headless)  # ... and what went before and between
    corrected, taken_back = taking_back(corrected)
    corrected = said_again(corrected)
    corrected, going = read_as_going(corrected, vocabulary)
    corrected, asked = asking_part(corrected)
    corrected, shapes = read_as_names(corrected, vocabulary)
    corrected, rooms = bare_colors(corrected)
    corrections = [*corrections, *taken_back, *going, *asked, *shapes, *rooms]
    ignored = _ignored([*corrected, *idle, *set_aside], vocabulary)
    known = tuple(_known(corrected, vocabulary))
    return Reading(
        known, tuple(corrections), ignored, tuple(corrected), tuple(idle), tuple(set_aside)
    )


def _dropped(words: Sequence[str], kept: Sequence[str]) -> list[str]:
    """The words of ``words`` that ``kept`` (``words`` with some left out, in order) lacks."""
    left = Counter(kept)
    dropped = []
    for word in words:
        if left[word]:
            left[word] -= 1
        else:
            dropped.append(word)
    return dropped


#: a letter typed three times or more: "GOOOO to the REEEED room", "MAGENTAAAA ROOOM"
_STRETCHED = re.compile(r"([a-z])\1{2,}")


def _unstretched(
    tokens: Sequence[str], vocabulary: Vocabulary
) -> tuple[list[str], list[Correction]]:
    """``tokens`` with letters stretched for emphasis typed once or twice, whichever makes a
    word the vocabulary has ("rooom" is "room", "reeeed" "red"), else twice for the spelling
    corrector to read; each reported. No English word has a letter three times in a row."""
    read: list[str] = []
    corrections: list[Correction] = []
    for token in tokens:
        if token in vocabulary or not _STRETCHED.search(token):
            read.append(token)
            continue
        twice, once = _STRETCHED.sub(r"\1\1", token), _STRETCHED.sub(r"\1", token)
        meant = next((w for w in (twice, once) if w in vocabulary), twice)
        corrections.append(Correction(token, meant))
        read.append(meant)
    return read, corrections


def rewritten(
    reading: Reading, words: Sequence[str], vocabulary: Vocabulary, rewrites: Sequence[Correction]
) -> Reading:
    """``reading`` with its words (as read, unknown ones still in place) replaced by
    ``words``, as a rewrite of phrases against the world makes them, and the rewrites
    reported after its corrections."""
    return Reading(
        tuple(_known(words, vocabulary)),
        reading.corrections + tuple(rewrites),
        _ignored([*words, *reading.idle, *reading.set_aside], vocabulary),
        tuple(words),
        reading.idle,
        reading.set_aside,
    )


def _corrected(
    config: GroundingConfig, corrector: SpellingCorrector, tokens: Sequence[str]
) -> tuple[list[str], list[Correction]]:
    """Spelling corrected, and number words that corrections brought back made digits again
    for a model that reads numbers as digits ("thre" -> "three" -> "3")."""
    corrected, corrections = corrector.correct(tokens)
    corrected, heard = _heard_numbers(corrected)
    corrections += heard
    if config.normalize_text or config.normalize_numbers:
        corrected = [canonical_number(token) for token in corrected]
    return corrected, corrections


def _heard_numbers(words: Sequence[str]) -> tuple[list[str], list[Correction]]:
    """``words`` with numbers a speech recogniser wrote as other words read as numbers ("take
    for steps down", :data:`_HEARD_NUMBER`), each reported. The spelling corrector never
    changes a known word; "for" and "to" are known, and only here are they "four" and "two"."""
    corrections: list[Correction] = []

    def heard(match: re.Match[str]) -> str:
        corrections.append(Correction(match.group(0), lx.NUMBER_SOUND_ALIKES[match.group(0)]))
        return corrections[-1].read_as

    text = _HEARD_NUMBER.sub(heard, " " + " ".join(words))
    return (text.split(), corrections) if corrections else (list(words), [])


#: a number as a speech recogniser writes it, before a count of steps: "take for steps down",
#: "too steps left" (:data:`~draggn.language.lexicon.NUMBER_SOUND_ALIKES`); plural nouns only
#: ("so kind as to step once" is no two)
_HEARD_NUMBER = re.compile(
    rf"(?<= )(?:{phrase_alternation(lx.NUMBER_SOUND_ALIKES)})"
    rf"(?= (?:{'|'.join(sorted(PLURAL_STEP_NOUNS - {'blocks'}))})\b)"
)


#: words after which a colour alone names a room ("visit magenta", "go to red, then green")
_BEFORE_A_ROOM = frozenset(
    {"to", "into", "visit", "visiting", "reach", "enter", "via", "through", "thru", "past",
     "then", ",", "and", "avoid", "avoiding", "from", "or", "first", "in", "inside", "go",
     "walk", "head", "run", "hit", "now"}
)  # fmt: skip
#: words after a colour that make it a block's, a floor's or a room's own ("red one")
_COLORED_NOUNS = (
    lx.ROOM_NAMES
    | lx.SHAPE_NAMES.keys()
    | lx.OBJECT_NAMES
    | lx.DOOR_NAMES
    | {"1", "floor", "floored", "colored", "coloured", "painted", "wall", "walls", "side"}
)


def bare_colors(words: Sequence[str]) -> tuple[list[str], list[Correction]]:
    """``words`` with a colour that stands alone for a room read as "the C room" ("visit
    magenta , then yellow"), each reported: alone, the models read it less surely than the
    room it names. Only after a word that leads to a place (:data:`_BEFORE_A_ROOM`) or at the
    start, and never before a noun it colours ("the red basket")."""
    read: list[str] = []
    corrections: list[Correction] = []
    skip = False
    for index, word in enumerate(words):
        if skip:  # the word a room's colour and its noun stood around
            skip = False
            continue
        following = words[index + 1] if index + 1 < len(words) else ""
        if word in lx.COLOR_NAMES and _between_color_and_room(words, index):
            read.append(word)  # "the red dungeon room" is the red room
            corrections.append(Correction(f"{word} {following} room", f"{word} room"))
            skip = True
            continue
        after_the = read[-1:] == ["the"]
        lead = read[:-1] if after_the else read
        led = not lead or lead[-1] in _BEFORE_A_ROOM
        if word in lx.COLOR_NAMES and following not in _COLORED_NOUNS and led:
            if after_the:
                read += [word, "room"]
                corrections.append(Correction(f"the {word}", f"the {word} room"))
            else:
                read += ["the", word, "room"]
                corrections.append(Correction(word, f"the {word} room"))
            continue
        read.append(word)
    return read, corrections


#: words that may stand between two colours or a colour and a room's noun, joining them
_JOINING = frozenset({"and", "or", "nor", "then", "to", "but", ",", ".", "room", "rooms"})


def _between_color_and_room(words: Sequence[str], index: int) -> bool:
    """Whether ``words[index]`` is a colour, then one word that is no colour, block or
    joining word, then a room's noun ("red dungeon room", "green storage room")."""
    if index + 2 >= len(words) or words[index + 2] not in lx.ROOM_NAMES:
        return False
    between = words[index + 1]
    return between.isalpha() and not (
        between in lx.COLOR_NAMES or between in lx.BLOCK_WORDS or between in _JOINING
    )


def read_as_going(
    words: Sequence[str], vocabulary: Vocabulary
) -> tuple[list[str], list[Correction]]:
    """``words`` with verbs of going the vocabulary lacks read as "go" ("mosey down to the red
    room", "pop into the yellow room": :data:`~draggn.language.lexicon.GOING_VERBS`; "end up
    in", "hurry up": :data:`~draggn.language.lexicon.GOING_UP_VERBS`), unless a determiner
    makes one a noun; each reported. Dropped as unknown, the verb would leave
    "down to the red room", which reads as a movement. Before a block, such a verb or one of
    moving (:data:`~draggn.language.lexicon.MOVING_VERBS`: "convey", "wheel") is "take":
    "relocate the basket to the blue room" moves the basket, not the robot."""
    read: list[str] = []
    corrections: list[Correction] = []
    skip = False
    for index, word in enumerate(words):
        if skip:
            skip = False
            continue
        noun = index > 0 and words[index - 1] in lx.DETERMINERS  # "the run", "a hop"
        following = words[index + 1] if index + 1 < len(words) else ""
        verb = word in lx.GOING_VERBS or word in lx.MOVING_VERBS
        if word in lx.GOING_UP_VERBS and following == "up" and word not in vocabulary:
            corrections.append(Correction(f"{word} up", "go"))  # "end up in": no way up
            word, skip = "go", True
        elif verb and word not in vocabulary and not noun:
            moves_a_thing = word in lx.MOVING_VERBS and _thing_follows(words, index + 1, vocabulary)
            meant = "take" if _block_follows(words, index + 1) or moves_a_thing else "go"
            if word in _BRINGING and (meant == "take" or following == "me"):
                meant = "bring"  # "fetch the chair", "fetch me the bag": to whoever asks
            corrections.append(Correction(word, meant))
            word = meant
        read.append(word)
    return read, corrections


#: verbs of moving a thing that bring it to whoever asks (the robot's room, where no room is
#: said): read as "bring", not "take"
_BRINGING = frozenset({"fetch"})


def _thing_follows(words: Sequence[str], start: int, vocabulary: Vocabulary) -> bool:
    """Whether a verb of moving things has a noun the model does not know after it
    ("transfer specimen from magenta to red": then the unknown thing is looked for, and is
    not here; a block's own word, "relocate chair", is :func:`_block_follows`')."""
    following = words[start] if start < len(words) else ""
    return following.isalpha() and following not in vocabulary and following not in _NO_THING


#: words after a verb of moving that name no thing moved: "transfer yourself to red"
_NO_THING = frozenset({"yourself", "urself", "itself", "robot", "bot", "over", "across"})


def _block_follows(words: Sequence[str], start: int) -> bool:
    """Whether a block is named at ``start``: "it", or a determiner, at most two more words
    (its colour) and an object or shape word ("the navy backpack", "the ruby coloured
    basket")."""
    ahead = list(words[start : start + 4])
    if ahead[:1] and (ahead[0] in BLOCK_PRONOUNS or ahead[0] in BLOCK_NAMES):  # "relocate chair"
        return True
    if not ahead or ahead[0] not in lx.DETERMINERS:
        return False
    return any(w in BLOCK_NAMES for w in ahead[1:])


#: the word each shape, colour and room noun the models may lack stands for: "the rucksack"
#: is "the backpack", "the crimson room" "the red room", "the emerald chamber" "the green
#: room" (:data:`~draggn.language.lexicon.SHAPE_WORDS`, ``COLOR_WORDS``, ``ROOM_NOUNS``); a
#: word of two meanings ("purple": blue or magenta) is left to the world to decide
_OWN_NAMES: dict[str, str] = (
    {
        word: next(iter(meanings)).value
        for names in (lx.SHAPE_NAMES, lx.COLOR_NAMES)
        for word, meanings in names.items()
        if len(meanings) == 1
    }
    | dict.fromkeys(lx.ROOM_NAMES - {"rooms"}, "room")
    | {
        word: bank[0][0]  # "rightward", "easterly": the direction's own word
        for bank in lx.DIRECTION_WORDS.values()
        for word, weight in bank
        if weight == 0
    }
)


def read_as_names(
    words: Sequence[str], vocabulary: Vocabulary
) -> tuple[list[str], list[Correction]]:
    """``words`` with names of a shape, a colour or a room the vocabulary lacks (or knows
    only as a slip: :data:`~draggn.language.lexicon.UNWRITTEN_NAMES`) read as the one word
    the models know for it (:data:`_OWN_NAMES`), each reported. Dropped as
    unknown, the word would leave a goal that names no block or room, or one the world is
    said to lack."""
    read: list[str] = []
    corrections: list[Correction] = []
    for word in words:
        meant = _OWN_NAMES.get(word)
        unread = word not in vocabulary or word in lx.UNWRITTEN_NAMES
        if unread and meant is not None and meant != word and meant in vocabulary:
            corrections.append(Correction(word, meant))
            word = meant
        read.append(word)
    return read, corrections


def _ignored(tokens: Sequence[str], vocabulary: Vocabulary) -> tuple[str, ...]:
    return tuple(dict.fromkeys(t for t in tokens if t.isalpha() and t not in vocabulary))


def training_vocabulary(
    config: GroundingConfig, token_lists: Sequence[Sequence[str]]
) -> tuple[Vocabulary, list[list[str]]]:
    """The vocabulary of training texts and the tokens training reads (see module docs)."""
    if not config.correct_spelling:
        return Vocabulary.build(token_lists, config.min_word_count), [list(t) for t in token_lists]
    counts: Counter[str] = Counter(token for tokens in token_lists for token in tokens)
    slips = likely_typos(counts)
    clean = [[t for t in tokens if t not in slips] for tokens in token_lists]
    first = Vocabulary.build(clean, config.min_word_count)
    # the corpus's typos were seeded into clean text, so even one that makes a real word
    # ("let" for "left") is known to be a slip: corrected, not learnt as a word
    corrector = _corrector(first.tokens[2:], keep_english_words=False)
    read = [_corrected(config, corrector, tokens)[0] for tokens in token_lists]
    vocabulary = Vocabulary.build(read, config.min_word_count)
    return vocabulary, [_known(tokens, vocabulary) for tokens in read]


def _known(tokens: Sequence[str], vocabulary: Vocabulary) -> list[str]:
    """The tokens without the words the vocabulary lacks: they would only be unknown-word
    tokens whose presence, not meaning, sways the encoder ("go to the red room please").
    Clause marks left at an end or doubled by a dropped word go too ("steps . xyzzy")."""
    kept = [t for t in tokens if t in vocabulary or not t.isalpha()]
    tidy: list[str] = []
    for token in kept:
        if token in READ_MARKS and (not tidy or tidy[-1] in READ_MARKS):
            continue
        tidy.append(token)
    while tidy and tidy[-1] in READ_MARKS:
        tidy.pop()
    return tidy


def likely_typos(counts: Counter[str], ratio: int = TYPO_RATIO) -> frozenset[str]:
    """Words one edit away from a word at least ``ratio`` times as frequent (slips of it)."""
    keywords = frozenset(lx.KEYWORDS)
    words = [w for w in counts if w.isalpha() and len(w) >= MIN_LENGTH and w not in keywords]
    frequent = [w for w in counts if w.isalpha() and len(w) >= MIN_LENGTH - 1]
    if not words or not frequent:
        return frozenset()
    distances = process.cdist(words, frequent, scorer=OSA.distance, score_cutoff=1, workers=1)
    slips = set()
    for row, column in zip(*(distances == 1).nonzero(), strict=True):
        word, other = words[row], frequent[column]
        if counts[other] >= ratio * counts[word] and (len(word) > MIN_LENGTH or other in keywords):
            slips.add(word)
    return frozenset(slips)
