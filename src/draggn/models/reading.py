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

import itertools
import re
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import TypeVar

from rapidfuzz import process
from rapidfuzz.distance import OSA

from draggn.language import lexicon as lx
from draggn.language.anchors import (
    BLOCK_PRONOUNS,
    PLURAL_STEP_NOUNS,
    STEP_NOUN_FORMS,
    says_where,
)
from draggn.language.normalize import phrase_alternation
from draggn.language.requests import asking_part
from draggn.language.schema import UnitKind
from draggn.language.spelling import MIN_LENGTH, TYPO_RATIO, Correction, SpellingCorrector
from draggn.language.tokenize import Vocabulary, canonical_number
from draggn.models.config import GroundingConfig

T = TypeVar("T")

#: the clause marks normalised text keeps (see :mod:`draggn.language.normalize`)
CLAUSE_MARKS = frozenset({",", "."})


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
    lx.FILLER_WORDS | lx.PRONOUNS | lx.OTHER_COLOR_WORDS | lx.GOING_VERBS | set(lx.UNABLE_VERBS)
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
    corrected, corrections = _corrected(config, corrector_for(vocabulary, tuple(world)), tokens)
    corrections = [*unstretched, *corrections]
    corrected, taken_back = taking_back(without_wrappers(corrected))
    corrected = said_again(corrected)
    corrected, going = read_as_going(corrected, vocabulary)
    corrected, asked = asking_part(corrected)
    corrected, shapes = read_as_names(corrected, vocabulary)
    corrected, rooms = bare_colors(corrected)
    corrections = [*corrections, *taken_back, *going, *asked, *shapes, *rooms]
    ignored = _ignored(corrected, vocabulary)
    known = tuple(_known(corrected, vocabulary))
    return Reading(known, tuple(corrections), ignored, tuple(corrected))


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
        _ignored(words, vocabulary),
        tuple(words),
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


_COURTESY = re.compile(rf"(?:(?:^| )(?:,|and))? (?:{phrase_alternation(lx.COURTESIES)})(?= |$)")
_REQUEST_FRAME = re.compile(rf"(?<= )(?:{phrase_alternation(lx.REQUEST_FRAMES)})(?= |$)")
#: "stay there with it": the block is there already, "with it" says nothing more
_THERE_WITH = re.compile(r"(?<= there) with (?:it|them)(?= |$)")
#: why the user asks, which asks for nothing more: "... so I can see you", "... to help me"
_PURPOSE = re.compile(
    r" (?:so (?:that )?(?:i|we) (?:can|could|know|see)|to help (?:me|us)|because|since)\b"
    r"[^,.]*?(?= ,| \.|$)"
)
#: where the robot ends up, said after a movement that says it already: "move seven steps
#: west , so that you end up against the wall" (after "move the basket", it is the goal)
_SO_THAT_YOU = re.compile(r"(?: ,)? so (?:that )?(?:you|it)\b[^,.]*?(?= ,| \.|$)")
#: "I need you in the green room", "I want that you are in green room": go there
_NEED_YOU_IN = re.compile(
    r"(?<= )(?:i|we) (?:need|want) (?:that )?(?:you|u) (?:are |be |to be )?(?=in |at |inside )"
)
#: a block "on" a room, as people new to English say it: "put chair on blue room" is in it
_ON_A_ROOM = re.compile(rf"(?<= )on (?=(?:the )?(?:{phrase_alternation(lx.COLOR_NAMES)}) room\b)")
#: ", no wait , the green room": a mark taking back what was said, then what was meant
#: (each mark with or without commas between its words: "sorry , i mean"; several in a row:
#: "no wait , i meant"); after a comma or a sentence's end, or, for a mark of several words,
#: after nothing ("the magenta room no wait , the red room")
_MARKS = sorted(lx.SELF_CORRECTIONS, key=len, reverse=True)
_MARK = "|".join(r"(?: ,)? ".join(map(re.escape, m.split(" "))) for m in _MARKS)
_CORRECTION_MARK = re.compile(
    rf"(?P<end> ,| \.)?(?P<marks> (?:{_MARK})(?:(?: ,)? (?:{_MARK}))*)(?: ,)?"
    r" (?P<meant>(?:the )?[a-z]+(?: (?:room|1|one))?)(?= |$)"
)
_COLORS = phrase_alternation(lx.COLOR_NAMES)
_ANY_COLOR = re.compile(rf"\b(?:{_COLORS})\b")
#: how a robot stays where a goal left it, said more ways than the corpus has: "..., and
#: just hang out there for a bit" is "... and wait there"
_STAYING = re.compile(
    rf"(?<= )(?:, )?(?:and |then |and then )(?:just )?(?:{phrase_alternation(lx.STAYING_VERBS)})"
    r"(?: (?:there|here|in it|in there|inside))?"
    rf"(?: (?:{phrase_alternation(lx.STAYING_FOR)}))*(?= ,| \.|$)"
)
#: a room set against the one meant, which asks for nothing: "go to the green room , not the
#: red one" (with a verb, "not going into the red room" keeps out of it, and stays)
_CONTRAST = re.compile(
    rf" , (?:and )?not (?:to |into )?the (?:{_COLORS}) (?:room|1|one)(?: one)?(?= ,| \.|$)"
)
#: people's ways of saying "never" and "enter" that the corpus lacks ("set foot in")
_SAYINGS = re.compile(rf"(?<= )(?:{phrase_alternation(lx.SAYINGS)})(?= |$)")
#: what a room is like, said after it is named: "the red room , which is the wide room along
#: the bottom" (the colour has said which room)
_WHICH_IS = re.compile(r"(?<= room) , which (?:is|lies|sits)\b[^,.]*?(?= ,| \.|$)")
#: "2" for "to", as phones type it: "drag it up 2 the blue room", "chair 2 grn" (never
#: before a count of steps, nor after a name's kind: "push block 2 into ...")
_TWO_AS_TO = re.compile(
    r"(?<= )(?<!block )(?<!object )(?<!room )2"  # "block 2" is a name
    rf"(?= (?:the )?(?:[a-z]+ ){{0,2}}?(?:room|{_COLORS})\b)"
    rf"(?! (?:{phrase_alternation(STEP_NOUN_FORMS)})\b)"
)
#: a room set aside before the one meant, which asks for nothing: "not to the blue room ,
#: put the basket in the green room", "don't go up , go down one step", "instead of going
#: left , just go up", "skip the red room ; ..." (not a way kept out of: "don't go through
#: the red room , ..." keeps out of it, and stays)
_SET_ASIDE = re.compile(
    r"^ (?:not|don't|dont|do not|instead of|rather than|skip|forget about|forget"
    r"|never mind)\b(?P<aside>[^,.]{0,40}?) (?:,|\.)(?= )"
)
_A_WAY_THROUGH = frozenset(
    {"through", "thru", "via", "pass", "passing", "past", "enter", "entering", "cross",
     "crossing", "into", "by", "anywhere", "near"}
)  # fmt: skip
#: a direction set against the one meant: "go down one step , not up"
_NOT_THAT_WAY = re.compile(rf" , (?:and )?not (?:{phrase_alternation(lx.HEADING)})(?= ,| \.|$)")
#: a count said as how many times, after the way it counts: "left twice" is "left 2 times"
#: (which the models read far more surely)
_TIMES_SAID = {
    word: f"{n} time" if n == 1 else f"{n} times"
    for n, words in lx.MULTIPLIERS.items()
    for word in words
}
_TIMES = re.compile(
    rf"(?<= )(?:{phrase_alternation(lx.HEADING)}) (?P<times>{'|'.join(_TIMES_SAID)})(?= |$)"
)
#: "yellow is where I want you", "the red room is where you should be": go there
_WHERE_I_WANT = re.compile(
    rf"(?<= )(?:the )?(?P<color>{_COLORS})(?: room| 1| one)? is where (?:i|we) "
    r"(?:want|need|'d like|would like) (?:you|u)(?: to (?:be|go|end up))?(?= ,| \.|$)"
)
#: a room as the floor a game says is lava: "green is lava , don't touch it" keeps out of it
_LAVA = re.compile(
    rf"(?<= )(?:the )?(?P<color>{_COLORS})(?: room)? is lava(?: ,)?"
    r"(?: (?:so )?(?:don't|dont|do not|never) (?:touch|enter|step in|go in)(?: it| there)?)?"
    r"(?= ,| \.|$)"
)
#: what ends a short forbidding word's phrase of emphasis ("do not , under any
#: circumstances , pass through green"): its marks, once the phrase is gone
_BARE_NEGATION_MARK = re.compile(r"(?<= )(not|never|don't|dont)\s+,(?:\s+,)*(?= )")
#: a number as a speech recogniser writes it, before a count of steps: "take for steps down",
#: "too steps left" (:data:`~draggn.language.lexicon.NUMBER_SOUND_ALIKES`); plural nouns only
#: ("so kind as to step once" is no two)
_HEARD_NUMBER = re.compile(
    rf"(?<= )(?:{phrase_alternation(lx.NUMBER_SOUND_ALIKES)})"
    rf"(?= (?:{'|'.join(sorted(PLURAL_STEP_NOUNS - {'blocks'}))})\b)"
)
#: a shape word typed as two words, the second a shape word itself: "the back pack", "the
#: hand bag" (never "be in" as "bin")
_SHAPE_IN_TWO = re.compile(
    r"(?<= )(?:"
    + "|".join(
        rf"{re.escape(word[:cut])} {re.escape(word[cut:])}"
        for word in lx.SHAPE_NAMES
        for cut in range(2, len(word) - 1)
        if word[cut:] in lx.SHAPE_NAMES
    )
    + r")(?= |$)"
)
#: a room said again in other words: "the bottom room , the big wide one , and ..."
_APPOSITION = re.compile(r"(?<= room) , the (?:[a-z']+ ){0,3}?(?:1|one)(?= ,| and| \.|$)")
#: a block said again by its colour: "the chair , the yellow one , in the green room" is
#: "the yellow chair in the green room"
_BLOCK_APPOSITION = re.compile(
    rf"\bthe (?P<shape>{phrase_alternation(lx.SHAPE_NAMES)}) , the (?P<color>{_COLORS}) 1"
    r"(?: ,)?(?= )"
)
#: a direction on the way to a room, which the room says better: "go *down* to the red
#: room", "then *up* into the green room" (read as a movement, it wins over the room)
_WAY_TO_ROOM = re.compile(
    r"(?<= )(?:up|down|north|south|east|west|left|right|upstairs|downstairs) "
    rf"(?=(?:to|into|towards?) (?:the )?(?:[a-z]+ )?(?:{_COLORS})\b)"
)


_OBJECT = phrase_alternation(lx.SHAPE_NAMES.keys() | lx.OBJECT_NAMES)
#: a block named, or said again: "the chair", "the yellow chair", "it", "backpack"
_A_BLOCK = rf"(?:(?:the |that |this )?(?:[a-z]+ )?(?:{_OBJECT})|it|them|that)"
#: a block left as it is, which asks for nothing: "leave the chair where it is", "the
#: backpack stays put", "don't touch the basket" (not "don't move the chair into ...",
#: nor "... and leave it there", which ends an errand)
_LEAVE_BE = re.compile(
    r"(?:(?:^| )(?:,|and|but|then|\.))? (?:just )?"
    rf"(?:(?:leave|let) {_A_BLOCK} (?:be|alone|where it is|where it's|as it is|in place"
    r"|in peace|where they are)"
    rf"|{_A_BLOCK} (?:stays?|remains?|can stay|should stay) (?:put|where it is|in place)"
    rf"|(?:don't|dont|do not) (?:touch|move|bother with) {_A_BLOCK})(?= ,| and| then| \.|$)"
)


#: where a block should be, said as a wish: "i need the chair in the red room", "the bag
#: should be in the green room", "the basket belongs in the blue room": put it there
_WISH = re.compile(
    rf"(?<= )(?:(?:i|we) (?:need|want|'d like|would like|d like) (?P<wished>{_A_BLOCK})"
    r"(?: (?:moved|put|taken|brought))?"
    rf"|(?P<owed>the (?:[a-z]+ )?(?:{_OBJECT}))"
    r" (?:(?:should|must|needs to|has to|ought to) (?:be|go|end up)|belongs))"
    r" (?=(?:in|into|inside|to) )"
)
#: "make the basket be in the green room": put it there
_MAKE_BE = re.compile(
    rf"(?<= )make (?P<made>{_A_BLOCK}) (?:be|go|end up|stay) (?=(?:in|into|inside|to) )"
)
#: the request after a wish, which asks for what the wish said: "..., so please drag it
#: over there", "... . could you move it"
_DO_IT = re.compile(
    r" (?:,|\.)(?: so)?(?: please)? (?:move|put|take|bring|shove|drag|push|get|carry|do)"
    r" (?:it|that|them)(?: over)?(?: there)?(?: for me)?(?= ,| \.|$)"
)


def _granting(match: re.Match[str]) -> str:
    return f"put {match.group('wished') or match.group('owed')} "


#: words a pause may part from the words they lead ("go to the , um , the green room"): a
#: mark after one of them is a pause, and the word said again after it is said once
_LEADING_WORDS = frozenset({"the", "a", "an", "to", "into", "onto"})  # not "go in ."
_MARKS_OF_CLAUSES = frozenset({",", "."})


def without_pauses(words: Sequence[str]) -> list[str]:
    """``words`` without hesitations (:data:`~draggn.language.lexicon.HESITATIONS`) and the
    pauses they leave: "in the , um , the green room" is "in the green room", "uh , so ,
    the chair" is "so , the chair". A mark after a mark is one mark (a sentence's end if
    either ends one); none is left at the start or the end."""
    kept: list[str] = []
    for word in words:
        if word in lx.HESITATIONS:
            continue
        if word in _MARKS_OF_CLAUSES:
            if kept and kept[-1] in _MARKS_OF_CLAUSES:
                kept[-1] = "." if "." in (word, kept[-1]) else ","
            elif kept and kept[-1] not in _LEADING_WORDS:
                kept.append(word)
            continue
        if kept[-1:] == [word] and word in _LEADING_WORDS:
            continue  # "the the green room"
        kept.append(word)
    while kept and kept[-1] in _MARKS_OF_CLAUSES:
        kept.pop()
    return kept


def said_again(words: list[str]) -> list[str]:
    """``words`` without a direction said alone and then again as a movement of its own:
    "right , 1 square to the right" is "1 square to the right" (read as two, the robot would
    go right twice); "left , then 2 steps left" goes on, and stays."""
    for index, word in enumerate(words):
        alone = (index == 0 or words[index - 1] in _MARKS_OF_CLAUSES) and word in lx.HEADING
        if not alone or words[index + 1 : index + 2] != [","]:
            continue
        clause = list(itertools.takewhile(lambda w: w not in _MARKS_OF_CLAUSES, words[index + 2 :]))
        counted = any(w.isdigit() or w in STEP_NOUN_FORMS for w in clause)
        if clause and clause[0] not in _CLAUSE_OPENERS and word in clause and counted:
            return words[:index] + words[index + 2 :]
    return words


def _set_aside(text: str) -> str:
    """``text`` without a leading clause that sets a room or way aside for the one meant
    (:data:`_SET_ASIDE`), when what follows says where to go and the clause keeps out of no
    way through."""
    match = _SET_ASIDE.match(text)
    if match is None or _A_WAY_THROUGH.intersection(match.group("aside").split()):
        return text
    rest = re.sub(r"^ (?:just |but |instead )+", " ", text[match.end() :])
    return rest if says_where(rest.split()) else text


def without_wrappers(words: Sequence[str]) -> list[str]:
    """``words`` without the thanks and conditions a request is wrapped in
    (:data:`~draggn.language.lexicon.COURTESIES`, with the "and" or comma joining them) and
    without the frames it opens with (:data:`~draggn.language.lexicon.REQUEST_FRAMES`). Their
    words ask for nothing, yet the ones the models do know are read: "red room , please & thank
    you" is "red room , please and you", and "you" sways the reading to another room."""
    text = _COURTESY.sub("", " " + " ".join(without_pauses(words)))
    text = _set_aside(text)
    text = _WHERE_I_WANT.sub(lambda m: f"go to the {m.group('color')} room", text)
    text = _LAVA.sub(lambda m: f"avoid the {m.group('color')} room", text)
    left_be = _LEAVE_BE.sub("", text)
    if left_be != text:  # and what joined it to the rest: "leave it be | and go ..."
        text = re.sub(r"^ (?:,|and|but|then|\.)(?= )", "", left_be)
    text = _NEED_YOU_IN.sub("go ", text)
    text = _ON_A_ROOM.sub("in ", text)
    text = _MAKE_BE.sub(lambda m: f"put {m.group('made')} ", text)
    wished = _WISH.sub(_granting, text)
    text = wished if wished == text else _DO_IT.sub("", wished)
    text = _REQUEST_FRAME.sub("", text)
    text = _THERE_WITH.sub("", text)
    text = _PURPOSE.sub("", text)
    text = _SO_THAT_YOU.sub(
        lambda m: "" if says_where(text[: m.start()].split()) else m.group(0), text
    )
    text = _SAYINGS.sub(lambda m: lx.SAYINGS[m.group(0)], text)
    text = _WHICH_IS.sub("", text)
    text = _APPOSITION.sub("", text)
    text = _BLOCK_APPOSITION.sub(lambda m: f"the {m.group('color')} {m.group('shape')}", text)
    text = _CONTRAST.sub("", text)
    text = _NOT_THAT_WAY.sub("", text)
    text = _TIMES.sub(
        lambda m: m.group(0)[: m.start("times") - m.start()] + _TIMES_SAID[m.group("times")], text
    )
    text = _BARE_NEGATION_MARK.sub(r"\1", re.sub(r" ,(?:\s+,)+", " ,", text))
    text = _TWO_AS_TO.sub("to", text)
    text = _SHAPE_IN_TWO.sub(lambda m: m.group(0).replace(" ", ""), text)
    text = _WAY_TO_ROOM.sub("", text)
    if _ANY_COLOR.search(text):  # after a goal: the robot stays there
        text = _STAYING.sub(lambda m: "and wait there" if m.start() > 1 else m.group(0), text)
    words = text.split()
    while words and words[-1] in _MARKS_OF_CLAUSES:  # what ended there is gone
        words.pop()
    return words


def taking_back(words: Sequence[str]) -> tuple[list[str], list[Correction]]:
    """What was said and taken back, replaced by what was meant, reported:

    - a room: "go to the red , no wait , the green room" is "go to the green room" (the one
      taken back named by colour in the words just before the mark);
    - a block: "put the bag in the yellow room . i mean the green bag , the one in the
      magenta room" is "put the green bag in the yellow room" (what follows the block meant,
      which only said again which block, goes too);
    - a whole sentence: "take the basket to the green room . actually no , just go to the
      green room" is "just go to the green room".
    """
    text = " ".join(words)
    for match in _CORRECTION_MARK.finditer(text):
        if match.group("end") is None and " " not in match.group("marks").strip():
            continue  # "no", "sorry" alone take nothing back without a comma before
        taken = (
            _block_taken_back(text, match)
            or _room_taken_back(text, match)
            or _way_taken_back(text, match)
        )
        if taken is None and match.group("end") == " .":
            kept = re.sub(r"^(?:(?:,|and|then) )+", "", text[match.end("marks") :].lstrip())
            taken = kept, Correction(text, kept)
        if taken is not None:
            kept, correction = taken
            return kept.split(" "), [correction]
    return list(words), []


def _room_taken_back(text: str, match: re.Match[str]) -> tuple[str, Correction] | None:
    meant = match.group("meant")
    if not lx.COLOR_NAMES.keys() & meant.split():
        return None
    before = text[: match.start()].split(" ")
    colors = [i for i, w in enumerate(before) if w in lx.COLOR_NAMES]
    if not colors or len(before) - colors[-1] > 3:  # "the red room" at most, just before
        return None
    said = text[match.start("meant") :].split(" . ")[0]
    sentence = 1 + max((i for i, w in enumerate(before) if w == "."), default=-1)
    route = [i for i in colors if i >= sentence]
    if len(route) > 1 and len([w for w in said.split(" ") if w in lx.COLOR_NAMES]) > 1:
        # a route taken back: "go to red then green , no , green then red"
        start = route[0] - (before[route[0] - 1] == "the")
        typed = " ".join(before[start:]) + text[match.start() : match.end()] + said[len(meant) :]
        kept = " ".join([*before[:start], said]) + text[match.start("meant") + len(said) :]
        return kept, Correction(typed, said)
    start = colors[-1] - (colors[-1] > 0 and before[colors[-1] - 1] == "the")
    typed = " ".join(before[start:]) + text[match.start() : match.end()]
    kept = " ".join([*before[:start], meant]) + text[match.end() :]
    return kept, Correction(typed, meant)


#: what opens a clause of its own in a route ("go up 2 , then left 1")
_CLAUSE_OPENERS = frozenset({",", ".", "then", "and"})


def _way_taken_back(text: str, match: re.Match[str]) -> tuple[str, Correction] | None:
    """ "go up 1 , i mean down 1" is "go down 1", "move 1 step left , no , right" "move 1
    step right": the direction in the clause just before the mark is replaced by the one
    meant, with its count if it says one; when the one meant is said again as a movement of
    its own ("..., no , right , 1 step right"), that movement replaces the clause."""
    meant = match.group("meant").split(" ")
    if meant[0] not in lx.HEADING:
        return None
    before = text[: match.start()].split(" ")
    start = 1 + max((i for i, w in enumerate(before) if w in _CLAUSE_OPENERS), default=-1)
    ways = [i for i in range(start, len(before)) if before[i] in lx.HEADING]
    if not ways:
        return None
    rest = text[match.end() :]
    count = re.match(r"^ (\d+)(?= |$)", rest)  # "..., sorry , south 2"
    counted = ""
    if count and len(meant) == 1:
        meant, counted, rest = [*meant, count.group(1)], count.group(0), rest[count.end() :]
    again = re.match(rf"^ , ([^,.]*\b{meant[0]}\b[^,.]*)", rest)
    if again and any(w.isdigit() or w in STEP_NOUN_FORMS for w in again.group(1).split()):
        clause = again.group(1).split(" ")
        consumed, rest = rest[: again.end()], rest[again.end() :]
    else:
        consumed = ""
        clause = [*before[start : ways[-1]], *meant]
        if len(meant) == 1:  # "right" alone: the clause's count stays
            clause += before[ways[-1] + 1 :]
    kept = " ".join([*before[:start], *clause]) + rest
    typed = " ".join(before[start:]) + text[match.start() : match.end()] + counted + consumed
    return kept, Correction(typed, " ".join(clause))


_SHAPE_WORDS = phrase_alternation(lx.SHAPE_NAMES)
#: a block named by its colour and shape: "the green bag" (after a mark, "the" may be left
#: out: "i mean green bag")
_BLOCK_PHRASE = re.compile(rf"\bthe (?:(?:{_COLORS}) )?(?:{_SHAPE_WORDS})\b")
_BLOCK_MEANT = re.compile(rf"(?:the )?((?:(?:{_COLORS}) )?(?:{_SHAPE_WORDS}))\b")
#: what only says again which block was meant: ", the one in the magenta room"
_BLOCK_AGAIN = re.compile(r"^ , the 1 [^,.]*")


def _block_taken_back(text: str, match: re.Match[str]) -> tuple[str, Correction] | None:
    """ "put the bag in the yellow room . i mean the green bag": the block said before the
    mark is replaced by the one after it."""
    meant = _BLOCK_MEANT.match(text, match.start("meant"))
    said = list(_BLOCK_PHRASE.finditer(text, 0, match.start()))
    if meant is None or not said:
        return None
    block = f"the {meant.group(1)}"
    rest = _BLOCK_AGAIN.sub("", text[meant.end() :])
    last = said[-1]
    kept = text[: last.start()] + block + text[last.end() : match.start()] + rest
    return kept, Correction(text[last.start() : meant.end()], block)


#: words after which a colour alone names a room ("visit magenta", "go to red, then green")
_BEFORE_A_ROOM = frozenset(
    {"to", "into", "visit", "visiting", "reach", "enter", "via", "through", "thru", "past",
     "then", ",", "and", "avoid", "avoiding", "from", "or", "first", "in", "inside", "go",
     "walk", "head", "run", "hit"}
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
    for index, word in enumerate(words):
        following = words[index + 1] if index + 1 < len(words) else ""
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
            meant = "take" if _block_follows(words, index + 1) else "go"
            corrections.append(Correction(word, meant))
            word = meant
        read.append(word)
    return read, corrections


def _block_follows(words: Sequence[str], start: int) -> bool:
    """Whether a block is named at ``start``: "it", or a determiner, at most two more words
    (its colour) and an object or shape word ("the navy backpack", "the ruby coloured
    basket")."""
    ahead = list(words[start : start + 4])
    if ahead[:1] and ahead[0] in BLOCK_PRONOUNS:
        return True
    if not ahead or ahead[0] not in lx.DETERMINERS:
        return False
    return any(w in lx.SHAPE_NAMES or w in lx.OBJECT_NAMES - {"one"} for w in ahead[1:])


def _singles(names: dict[str, frozenset[T]]) -> list[tuple[str, tuple[T, ...]]]:
    """The words of ``names`` with one meaning, each with it."""
    return [(word, tuple(meanings)) for word, meanings in names.items() if len(meanings) == 1]


#: the word each shape, colour and room noun the models may lack stands for: "the rucksack"
#: is "the backpack", "the crimson room" "the red room", "the emerald chamber" "the green
#: room" (:data:`~draggn.language.lexicon.SHAPE_WORDS`, ``COLOR_WORDS``, ``ROOM_NOUNS``); a
#: word of two meanings ("purple": blue or magenta) is left to the world to decide
_OWN_NAMES: dict[str, str] = {
    **{word: shape.value for word, (shape,) in _singles(lx.SHAPE_NAMES)},
    **{word: color.value for word, (color,) in _singles(lx.COLOR_NAMES)},
    **dict.fromkeys(lx.ROOM_NAMES - {"rooms"}, "room"),
}


def read_as_names(
    words: Sequence[str], vocabulary: Vocabulary
) -> tuple[list[str], list[Correction]]:
    """``words`` with names of a shape, a colour or a room the vocabulary lacks read as the
    one word the models know for it (:data:`_OWN_NAMES`), each reported. Dropped as
    unknown, the word would leave a goal that names no block or room, or one the world is
    said to lack."""
    read: list[str] = []
    corrections: list[Correction] = []
    for word in words:
        meant = _OWN_NAMES.get(word)
        if word not in vocabulary and meant is not None and meant in vocabulary:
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
        if token in CLAUSE_MARKS and (not tidy or tidy[-1] in CLAUSE_MARKS):
            continue
        tidy.append(token)
    while tidy and tidy[-1] in CLAUSE_MARKS:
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
