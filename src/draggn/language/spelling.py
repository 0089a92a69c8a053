"""Spelling correction of the words a model does not know: "gren" -> "green", "redroom" ->
"red room".

A model maps every word outside its vocabulary to one unknown token, so "go to the gren room"
loses the only word that says which room. Before grounding, each unknown word is compared
with the words the reader knows: the model's vocabulary, the lexicon's colour, shape,
direction and room words, and the current world's words. Rules, in order:

1. A known word, a number, or a word shorter than :data:`MIN_LENGTH` is never changed.
   (In a user's command one exception comes first: a word texted without its vowels, but
   perhaps its last letter, is the one keyword or vocabulary word with its first letter and
   consonants: "grn", "ylw", "chr", "mgnta", "sth"; a two-letter one only after a word that
   goes on along a route, "... thn rd".)
2. The closest known word within the allowed edits (optimal string alignment distance:
   insertions, deletions, substitutions and swaps of neighbours) replaces it: one edit for
   words of up to seven letters, two for longer ones. A three-letter word may only become a
   lexicon word with two of its letters swapped or one letter put back ("rde" -> "red",
   "lft" -> "left"; "fox" stays a fox, not a box). Among equally close words a swap of
   neighbours wins (the commonest slip); in a user's command, two lexicon words meaning
   different things are told apart by a key typed beside the one meant ("eest" is west,
   "wast" east: :mod:`draggn.language.keyboard`; the training corpus keeps the reading its
   models learnt from); two lexicon words still tied ("est": east or west) leave the word
   alone; otherwise lexicon words win, in the lexicon's order, then the more
   frequent word of the vocabulary (its ids are in order of frequency).
3. Otherwise, a word that is two or three known words glued together is split
   ("redroom" -> "red room", "gotothe" -> "go to the").
4. Otherwise it stays as typed and the model reads it as unknown.

Two guards keep real words real. Words that only wrap a request ("like", "kindly", "um":
:data:`~draggn.language.lexicon.FILLER_WORDS`) and pronouns ("them" is no slip of "the":
:data:`~draggn.language.lexicon.PRONOUNS`) are never changed. And a word that is itself
common English (:mod:`draggn.language.english`) is only taken for a slip of a word at least
:data:`TYPO_RATIO` times as common in English, or of a keyword at least as common
(:data:`KEYWORD_RATIO`: "tow" -> "two", "rom" -> "room"): "rush" stays "rush", not "push",
"like" not "lime"; nor is a real word split into pieces unless they are all keywords
("greenroom", but not "into").

A word of English where it describes ("it's *cold* in here", "for a *test* run": after "it's",
"so", "a" and the like, with no room or block next) is meant as typed, and never read as a
keyword.

One rule looks at the next word: before "room" a word is almost surely a colour, so even a
two- or three-letter slip ("the rd room", "the ref room") is read as the colour it is one
edit from, when that colour is the only one (and, for an English word of three letters or
more, at least as common: "the link room" is not the pink one, but "the re room" is red).

Then words that *sound* like a keyword, as a speech recogniser writes them ("the read room",
"the blew room", "the grin room", "the cher", "one step rite", "take for steps"). Two words
sound alike when their Metaphone codes (jellyfish's ``metaphone``) are equal. These rules read
a user's command only (``keep_english_words``), and only where a word has no other sense:

5. Before a room or shape word, an unknown word (English or not) that sounds like exactly one
   colour is that colour ("the read room", "the blew backpack"); so are an unknown word and a
   short one after it, joined ("the yell oh room").
6. After a noun that counts steps or a number (or "... step to the"), or before a number, an
   unknown word that sounds like exactly one direction is that direction ("one step rite",
   "rite 2", "one step to the rite"; "red" and "right" sound alike, so only here).
7. "too" before "the" is "to" ("move the basket too the blue room").
8. Anywhere, an unknown word and a short one after it that together sound like exactly one
   shape word it begins are that shape ("the bask it"); a word of four letters or more that
   sounds like exactly one shape word at least :data:`TYPO_RATIO` times as common in English
   is it, where a block is named: after a determiner or a verb, perhaps with a word between
   ("the cher", "move cher", "the yelo chare"; "sudo" opening a command is no "seat"). A
   colour is only heard before a room or a shape: "rd" or "rite" alone could be anything.

Known words are never changed here, so two rules of the same kind that change them are the
reader's: a number heard before "steps" ("take for steps down", in
:mod:`draggn.models.reading`) and a shape word typed as two ("the back pack", in
:func:`draggn.language.rephrasing.without_wrappers`).

Every change is reported as a :class:`Correction`, so the user sees how the robot read them.
The fuzzy search is rapidfuzz's (``process.extract`` with ``OSA.distance``).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache

import jellyfish
from rapidfuzz import process
from rapidfuzz.distance import OSA

from draggn.language.anchors import STEP_NOUN_FORMS
from draggn.language.english import english_count
from draggn.language.keyboard import neighbouring_key_slip
from draggn.language.lexicon import ASK_VERBS, BLOCK_WORDS, DETERMINERS, NUMBER_NAMES

#: shorter words are left alone: one edit turns them into too many other words
MIN_LENGTH = 3
#: words at least this long may be two edits away from what was meant
TWO_EDIT_LENGTH = 8
#: the kinds of :attr:`SpellingCorrector.senses` the corrector itself looks at
COLOR_SENSE = "color"
ROOM_SENSE = "room"
#: a word this many times rarer than a word one edit away is taken for a slip of it: in the
#: training corpus (counts of the corpus, :func:`~draggn.models.reading.likely_typos`) and
#: in English (counts of English text) alike
TYPO_RATIO = 20
#: for a slip into a keyword (a colour, direction, room or shape word), which a command to
#: the robot is full of, the keyword need only be as common as the typed word: "bed" is
#: "red", "rom" "room", "light" "right"; "like" (100 times commoner than "lime") stays
#: "like", "link" is not "pink". Chosen on the real train split (never trained on) with a
#: seeded typo in a key word: a factor of 5 cost 3.2 points of exact match, 1 costs 2.3
#: (``benchmarks/robustness.py --archs '' --on train``)
KEYWORD_RATIO = 1
#: ... and for a slip into a way (only read where a way may stand: after a verb of going, a
#: count, alone), half as common: "go own" and "one step own" are "down", though "own" is 3%
#: commoner in English ("my own" stays, no way stands there). Only "own", "rights" and
#: "upward" are words this lets through that 1 would not. On the real train split with a
#: seeded typo in a key word (``benchmarks/robustness.py --archs '' --on train``) 66 commands
#: read right when clean were lost at 1, 22 at 0.5 (key-word typo -0.6 points): the other 44
#: all said "own", and the 22 left say "est" (east or west?) or "eight" (a number)
HEADING_RATIO = 0.5
#: the most pieces a glued word is split into, and the shortest piece
MAX_PIECES = 5
MIN_PIECE = 2
#: nouns that count steps ("one step rite", "3 squares"); "block" is left out: "to block 0"
STEP_NOUNS = STEP_NOUN_FORMS - {"block", "blocks"}
#: the kinds of keyword a word may sound like in each place (see the module docs)
SHAPE_SENSE, HEADING_SENSE = "shape", "heading"
#: the longest word read as the tail of a word cut in two by a speech recogniser ("bask it")
MAX_TAIL = 3
#: counts a speech recogniser writes as words that sound the same but are spelled apart
#: from them (the metaphone codes differ: "won" is WN, "one" ON), before a step
_COUNTS_HEARD = {"won": "one", "wan": "one", "ate": "eight", "fore": "four"}


@dataclass(frozen=True)
class Correction:
    """One word read differently from how it was typed."""

    typed: str
    read_as: str

    def __str__(self) -> str:
        return f"read '{self.typed}' as '{self.read_as}'"

    def to_json(self) -> dict[str, str]:
        return {"typed": self.typed, "read_as": self.read_as}


class SpellingCorrector:
    """Corrects unknown words against ``vocabulary`` (most frequent first) and ``keywords``.

    ``keywords`` are the words that carry a command's meaning (colours, shapes, directions,
    rooms), most important first: they are always known, and win ties in that order.
    ``senses`` gives keywords a (kind, meaning): a tie between keywords of one kind with
    different meanings is left uncorrected (see :data:`~draggn.language.lexicon.KEYWORD_SENSES`).
    """

    def __init__(
        self,
        vocabulary: Sequence[str],
        keywords: Iterable[str],
        senses: Mapping[str, tuple[str, object]] | None = None,
        protected: Iterable[str] = (),
        *,
        keep_english_words: bool = True,
    ):
        self.senses = dict(senses or {})
        #: words never changed though unknown (see the module docs)
        self.protected = frozenset(protected)
        #: the English-frequency guard (see the module docs); off only where every slip is
        #: known to be one, as in a corpus whose typos were seeded into clean text
        self.keep_english_words = keep_english_words
        self._vocabulary = list(vocabulary)
        ranked = list(dict.fromkeys(keywords))
        self.keywords = frozenset(ranked)
        words = [w for w in vocabulary if w.isalpha() and len(w) >= MIN_PIECE]
        ordered = list(dict.fromkeys([*ranked, *words]))
        self._rank = {word: rank for rank, word in enumerate(ordered)}
        self._choices = ordered
        #: the keywords of each kind a slip or a sound may be of, in order of preference
        self._of_kind: dict[str, list[str]] = {
            kind: [w for w in ordered if self.senses.get(w, ("", None))[0] == kind]
            for kind in (COLOR_SENSE, SHAPE_SENSE, HEADING_SENSE)
        }
        #: the words by first letter and consonants, in order of preference (see _texted)
        self._by_skeleton: dict[tuple[str, str], list[str]] = {}
        for word in ordered:
            self._by_skeleton.setdefault((word[0], _skeleton(word)), []).append(word)
        self.known = frozenset(vocabulary) | self.keywords
        #: known words with an apostrophe, by their letters: "dont" is "don't" typed without
        #: it, a slip that must not drop the word (and with it a negation)
        self._unapostrophed = {
            w.replace("'", ""): w for w in vocabulary if "'" in w and w.replace("'", "").isalpha()
        }

    def with_words(self, first: Iterable[str]) -> SpellingCorrector:
        """The same corrector with ``first`` (a world's own words) as its preferred keywords:
        in a world with a yellow room, "yelow" is yellow before anything else."""
        preferred = list(dict.fromkeys(first))
        if not preferred:
            return self
        keywords = [w for w in self._choices if w in self.keywords]
        return SpellingCorrector(
            self._vocabulary,
            [*preferred, *keywords],
            self.senses,
            self.protected,
            keep_english_words=self.keep_english_words,
        )

    def correct(self, tokens: Sequence[str]) -> tuple[list[str], list[Correction]]:
        """The tokens with unknown words corrected, and the corrections made."""
        result: list[str] = []
        corrections: list[Correction] = []
        index = 0
        while index < len(tokens):
            token = tokens[index]
            following = tokens[index + 1] if index + 1 < len(tokens) else ""
            after = tokens[index + 2] if index + 2 < len(tokens) else ""
            before_room = self._sense(following) == ROOM_SENSE
            previous = tokens[index - 1] if index else ""
            replacement = self.correct_word(
                token, before_room=before_room, in_a_route=previous in _ROUTE_WORDS
            )
            if replacement is not None and (
                self._described(token, previous, following)
                or self._out_of_place(token, replacement, previous, following)
            ):
                replacement = None  # "it's cold in here" is no gold, "a test run" no west
            # a colour or shape heard in two words beats another reading of the first ("the
            # yell oh room" is no "cell", "the bask it" no "back"); a slip of a colour or a
            # shape in one word beats a pair ("the bga to" is a bag)
            named = self._sense(replacement or "") in (COLOR_SENSE, SHAPE_SENSE)
            joined = None if named else self._joined(token, following, after)
            if joined is not None:
                result.append(joined)
                corrections.append(Correction(f"{token} {following}", joined))
                index += 2
                continue
            if replacement is None:
                counted = (  # "move 1 step to the rite"
                    previous == "the" and index >= 3 and tokens[index - 2] == "to"
                ) and tokens[index - 3] in STEP_NOUNS
                # a block is named after a determiner or a verb, perhaps with a word between:
                # "the cher", "move cher", "the yelo chare"; "sudo mv bag" opens with no seat
                naming = previous in DETERMINERS or previous in ASK_VERBS
                naming = naming or (index >= 2 and tokens[index - 2] in DETERMINERS)
                replacement = self._heard(
                    token, previous, following, counted=counted, naming=naming
                )
            index += 1
            if replacement is None:
                result.append(token)
                continue
            result += replacement.split(" ")
            corrections.append(Correction(token, replacement))
        return result, corrections

    def _described(self, word: str, previous: str, following: str) -> bool:
        """Whether an English ``word`` stands where it describes (after "it's", "so", "a"
        ...) with no room or block next, or where it is a verb with its object next ("let it
        be", "let me"): there it is meant as typed, never as a keyword."""
        if not self.keep_english_words or not english_count(word):
            return False
        if following in _OBJECT_PRONOUNS:
            return True
        return previous in _DESCRIBING and self._sense(following) not in (ROOM_SENSE, SHAPE_SENSE)

    def _out_of_place(self, word: str, replacement: str, previous: str, following: str) -> bool:
        """Whether an English ``word`` read as a direction, a colour or a block stands where
        none can ("let it rest", "get past you", "at least once", "then fold in the flour",
        "and clock off"): a slip of a keyword is typed where the keyword goes, so there it
        is meant as typed."""
        if not self.keep_english_words or not english_count(word):
            return False
        kind = self._sense(replacement)
        # a whole clause: "eft", ", dow ,", ", dow once", "red , blue , blur"; but a word
        # not many times rarer than the keyword is meant as typed where it ends a command
        # ("..., easy"; a command of one word, "don", "let", is still the way)
        alone = previous in _CLAUSE_ENDS and (following in _CLAUSE_ENDS or following in _TIMES)
        at_the_end = previous in _CLAUSE_OPENERS and following in _CLAUSE_ENDS
        if at_the_end and english_count(replacement) < TYPO_RATIO * english_count(word):
            return True
        if replacement in NUMBER_NAMES and previous in DETERMINERS:
            return True  # "you'll spook the hive": no count comes after "the"
        if word == "easy" and following in ("as", "peasy", "does"):
            return True  # "go west four steps , easy as": a saying, no way east
        if word == "easy" and previous == "and" and following in _CLAUSE_ENDS:
            return True  # "..., nice and easy": how, not a way after another
        if kind == HEADING_SENSE:
            if following in _DEFINITE:  # "and let the basket settle": a verb, no way
                return True
            if previous in DETERMINERS and following in BLOCK_WORDS:
                return True  # "move the nest box": a block described, no way
            counted = previous.isdigit() or following.isdigit() or following in STEP_NOUNS
            moved = self._sense(previous) == SHAPE_SENSE or previous in _OBJECT_PRONOUNS
            fits = previous in _WAY_AFTER or previous in _ROUTE_WORDS or moved
            return not (alone or counted or fits)
        texted = not _VOWELS.intersection(word[:-1])  # "chr" is the chair wherever it stands
        if replacement in BLOCK_WORDS and not texted:  # "the blok", "red chiar"; "clock off"
            named = previous in DETERMINERS or previous in ASK_VERBS
            return not (named or self._sense(previous) == COLOR_SENSE)
        if kind == COLOR_SENSE:
            named = self._sense(following) in (ROOM_SENSE, SHAPE_SENSE)
            routed = previous in _ROUTE_WORDS and previous not in ("then", "and", ",")
            return not (alone or named or previous in _COLOR_AFTER or routed)
        return False

    def _sense(self, word: str) -> str:
        return self.senses.get(word, ("", None))[0]

    def _heard(
        self,
        word: str,
        previous: str,
        following: str,
        *,
        counted: bool = False,
        naming: bool,
    ) -> str | None:
        """What a word a speech recogniser may have written for a keyword is, where it sits
        (rules 5 to 8 of the module docs), or ``None``."""
        if not self.keep_english_words or not word.isalpha():
            return None
        if word == "too" and following in DETERMINERS:
            return "to"
        if word == "write" and (
            previous in STEP_NOUNS or previous.isdigit() or previous in _GOING_ON_FOOT
        ):
            return "right"  # "take won step write", "go write": no writing after a step
        if word in self.known or word in self.protected:
            return None
        if following in STEP_NOUNS and word in _COUNTS_HEARD:  # "take won step write"
            return _COUNTS_HEARD[word]
        if self._sense(following) in (ROOM_SENSE, SHAPE_SENSE):
            return self._sounding(word, COLOR_SENSE)
        if counted or previous in STEP_NOUNS or previous.isdigit() or following.isdigit():
            return self._sounding(word, HEADING_SENSE)
        heard = self._sounding(word, SHAPE_SENSE) if naming and len(word) > MIN_LENGTH else None
        if heard is not None and english_count(heard) >= TYPO_RATIO * english_count(word):
            return heard
        return None

    def _joined(self, word: str, following: str, after: str) -> str | None:
        """One word heard as two (rule 8: "the bask it"; rule 5: "the yell oh room"), or
        ``None``."""
        if not self.keep_english_words or not (word.isalpha() and following.isalpha()):
            return None
        whole = word + following
        if word in self.known or word in self.protected or len(following) > MAX_TAIL:
            return None
        if len(word) < MIN_LENGTH:  # "p g" is two letters, no "pack" (Hypothesis found it)
            return None
        kind = COLOR_SENSE if self._sense(after) == ROOM_SENSE else SHAPE_SENSE
        heard = self._sounding(whole, kind)
        # the first word begins the keyword ("bask it", "yell oh"): never "bga to" -> "bucket"
        return heard if heard is not None and heard.startswith(word[:MIN_LENGTH]) else None

    def _sounding(self, word: str, kind: str) -> str | None:
        """The one keyword of ``kind`` that ``word`` sounds like, preferring the world's
        words, or ``None`` (none, or several meaning different things)."""
        code = _metaphone(word)
        if not code:
            return None
        alike = [w for w in self._of_kind[kind] if _metaphone(w) == code]
        if not alike or self._at_odds(alike):
            return None
        return min(alike, key=lambda choice: self._rank[choice])

    def correct_word(
        self, word: str, *, before_room: bool = False, in_a_route: bool = False
    ) -> str | None:
        """What an unknown ``word`` should be read as, or ``None`` to leave it as it is.

        ``before_room``: the next word is "room" (or "area"...), so the word is almost surely
        a colour: then even a short one ("rd", "ref", "eed") is read as the one colour it is
        a slip of, if there is exactly one. ``in_a_route``: the word before goes on from one
        place to the next ("then", "to"), so a two-letter texted word is read too ("... thn
        rd").
        """
        if word in self.known or word in self.protected or not word.isalpha():
            return None
        if word in self._unapostrophed:
            return self._unapostrophed[word]
        texted = self._texted(word, short=in_a_route) if self.keep_english_words else None
        if texted is not None:
            return texted
        if before_room and len(word) >= MIN_PIECE:
            colour = self._colour(word) or self._colour_begun(word)
            # two letters before "room" name no kind of room: "the re room" is the red one
            short = len(word) < MIN_LENGTH
            if colour is not None and (short or self._likely_slip(word, colour)):
                return colour
        if len(word) < MIN_LENGTH:
            return None
        closest = self._closest(word)
        if closest is not None:
            return closest if self._likely_slip(word, closest) else None
        split = self._split(word)
        if split and self.keep_english_words and english_count(word):
            # a real word is split only into keywords ("greenroom"), never "into" -> "in to"
            return split if all(piece in self.keywords for piece in split.split(" ")) else None
        return split

    def _likely_slip(self, typed: str, word: str) -> bool:
        """Whether ``typed`` is more likely a slip of ``word`` than a word in its own right:
        it is no English word, or ``word`` is many times as common (see the module docs)."""
        if not self.keep_english_words:
            return True
        typed_count = english_count(typed)
        if self._sense(word) == HEADING_SENSE:
            ratio: float = HEADING_RATIO
        else:
            ratio = KEYWORD_RATIO if word in self.keywords else TYPO_RATIO
        return typed_count == 0 or english_count(word) >= ratio * typed_count

    def _texted(self, word: str, *, short: bool = False) -> str | None:
        """The word a texter wrote without its vowels ("grn", "ylw", "chr", "mgnta", "sth"):
        the one keyword (or, for three letters or more, vocabulary word) with the same first
        letter and the same consonants in order, doubled ones once ("yellow": y-l-w); a
        final vowel may stay ("mgnta"). Two letters are read only where ``short`` says (a
        colour, shape or way alone could be anything: "go rd now"). ``None`` for a word with
        other vowels, one of too few letters, or several such words meaning different
        things."""
        if not word.isalpha() or len(word) < MIN_PIECE or _VOWELS.intersection(word[:-1]):
            return None
        if len(word) < MIN_LENGTH and not short:
            return None
        skeleton = _skeleton(word)
        if len(skeleton) < MIN_PIECE:
            return None
        alike = [
            w
            for w in self._by_skeleton.get((word[0], skeleton), ())
            if len(word) >= MIN_LENGTH or self._sense(w) in _TEXTED_SHORT
        ]
        if not alike or self._at_odds([w for w in alike if w in self.keywords]):
            return None
        best = min(alike, key=lambda choice: (choice not in self.keywords, self._rank[choice]))
        return best if self._likely_slip(word, best) else None

    def _colour(self, word: str) -> str | None:
        return self._one_colour(self._colours_within(word, 1))

    def _colour_begun(self, word: str) -> str | None:
        """The one colour two edits from ``word`` that begins with the same three letters,
        as a phone's autocorrect leaves one before "room" ("the grew room" for green), or
        ``None``."""
        if len(word) < MIN_LENGTH:
            return None
        within = self._colours_within(word, 2)
        return self._one_colour([c for c in within if c[:MIN_LENGTH] == word[:MIN_LENGTH]])

    def _colours_within(self, word: str, edits: int) -> list[str]:
        """The colour words at most ``edits`` edits from ``word``."""
        found = process.extract(
            word, self._of_kind[COLOR_SENSE], scorer=OSA.distance, score_cutoff=edits, limit=None
        )
        return [choice for choice, _, _ in found]

    def _one_colour(self, choices: list[str]) -> str | None:
        """The commonest of ``choices`` where they all mean one colour, else ``None``."""
        if not choices or self._at_odds(choices):
            return None
        return min(choices, key=lambda choice: self._rank[choice])

    def _closest(self, word: str) -> str | None:
        edits = 2 if len(word) >= TWO_EDIT_LENGTH else 1
        found = process.extract(
            word, self._choices, scorer=OSA.distance, score_cutoff=edits, limit=None
        )
        if len(word) == MIN_LENGTH:  # "rde" -> "red", "lft" -> "left", never "fox" -> "box"
            # ... and "teh" -> "the": two letters swapped in what is no English word
            found = [
                f
                for f in found
                if (f[0] in self.keywords and _short_slip(word, f[0]))
                or (_swapped(word, f[0]) and not english_count(word))
            ]
        if not found:
            return None
        best = min(distance for _, distance, _ in found)
        tied = [choice for choice, distance, _ in found if distance == best]
        if any(_swapped(word, choice) for choice in tied):  # the commonest slip wins a tie
            tied = [choice for choice in tied if _swapped(word, choice)]
        keywords = [choice for choice in tied if choice in self.keywords]
        if self._at_odds(keywords):  # "eest": a key beside w, so west; "est": a coin toss
            if not self.keep_english_words:  # the corpus: as its models learnt it
                return None
            keyed = [choice for choice in keywords if neighbouring_key_slip(word, choice)]
            if not keyed or self._at_odds(keyed):
                return None
            tied = keyed
        return min(tied, key=lambda choice: (choice not in self.keywords, self._rank[choice]))

    def _at_odds(self, keywords: list[str]) -> bool:
        """Whether some of these keywords are of one kind and mean different things."""
        meanings: dict[str, set[object]] = {}
        for word in keywords:
            kind, meaning = self.senses.get(word, (word, word))
            meanings.setdefault(kind, set()).add(meaning)
        return any(len(values) > 1 for values in meanings.values())

    def _split(self, word: str) -> str | None:
        pieces = _split_into(word, self.known, MAX_PIECES)
        return " ".join(pieces) if pieces else None


_VOWELS = frozenset("aeiou")
#: verbs after which a way is said, never a verb of writing ("go write too steps")
_GOING_ON_FOOT = frozenset({"go", "turn", "move", "step", "walk", "head", "veer", "bear"})
#: determiners no way stands before ("left a little" is a way, "let the basket" a verb)
_DEFINITE = DETERMINERS - {"a", "an"}
#: pronouns that follow a verb, never a colour or a way: "*let* it be recorded", "*let* me"
_OBJECT_PRONOUNS = frozenset({"it", "me", "us", "them", "him", "her"})
#: words after which an English word describes, as typed: "it's *cold* in here", "so *cold*",
#: "for a *test* run" (a colour or a way there would name a room or block next)
_DESCRIBING = frozenset(
    {"it's", "its", "is", "was", "are", "were", "be", "been", "being", "so", "too", "very",
     "really", "quite", "pretty", "a", "an", "feel", "feels", "felt", "getting", "looks"}
)  # fmt: skip
#: verbs of the robot's that take a place, not a way ("get past you", "find", "reach")
_NO_WAY_AFTER = frozenset(
    {"get", "find", "locate", "hit", "pass", "keep", "reach", "visit", "enter", "exit", "avoid"}
)
#: words after which a direction may stand ("go let 2", "turn rigth", "to the lest", "2
#: steps wst"): only there is a word of English read as one ("let it rest", "get past you",
#: "at least once" name no way), see SpellingCorrector._out_of_place
_WAY_AFTER = (ASK_VERBS - _NO_WAY_AFTER) | STEP_NOUNS | frozenset(
    {"turn", "face", "facing", "to", "the", "then", "and", ",", "towards", "toward", "due",
     "more", "further", "back"}
)  # fmt: skip
#: where a clause ends (a word alone between them is a whole command: "eft", ", dow")
_CLAUSE_ENDS = frozenset({"", ",", "."})
_TIMES = frozenset({"once", "twice", "thrice"})
#: ... and the marks that open one after another ("..., easy")
_CLAUSE_OPENERS = frozenset({",", "."})
#: ... and words after which a colour may stand with no room or shape next ("go to bed")
_COLOR_AFTER = ASK_VERBS | {"to", "into", "the", "in"}
#: words after which a two-letter texted word is read: "go grn thn rd" (see _texted)
_ROUTE_WORDS = frozenset({"then", "thn", "to", "and", ",", "via", "through", "thru", "2"})
#: the kinds of keyword a two-letter texted word may be ("rd": red, "bg": bag)
_TEXTED_SHORT = frozenset({COLOR_SENSE, SHAPE_SENSE, HEADING_SENSE})


@lru_cache(maxsize=65536)
def _skeleton(word: str) -> str:
    """``word``'s consonants in order, a doubled one once: "yellow" -> "ylw", "mgnta" ->
    "mgnt"."""
    consonants = [ch for ch in word if ch not in _VOWELS]
    return "".join(ch for i, ch in enumerate(consonants) if i == 0 or ch != consonants[i - 1])


@lru_cache(maxsize=4096)
def _metaphone(word: str) -> str:
    """How ``word`` sounds, as Metaphone writes it: "read", "reed" and "red" are all "RT"."""
    return jellyfish.metaphone(word)


def _short_slip(typed: str, word: str) -> bool:
    """A slip a three-letter word can be trusted to be: two letters swapped, or one letter
    of a four-letter word dropped ("lft" for "left"); a changed letter ("fox") is not."""
    if len(word) == len(typed) + 1:
        return any(word[:i] + word[i + 1 :] == typed for i in range(len(word)))
    return _swapped(typed, word)


def _swapped(typed: str, word: str) -> bool:
    """Whether ``typed`` is ``word`` with two neighbouring letters swapped."""
    return len(typed) == len(word) and typed != word and sorted(typed) == sorted(word)


def _split_into(word: str, known: frozenset[str], limit: int) -> list[str] | None:
    """The fewest known pieces (each at least :data:`MIN_PIECE` long, at most ``limit`` of
    them, at least two) that make ``word``; among as few, the one whose first piece is the
    shortest, and so on. Dynamic programming from the end of the word: what is left after
    each cut is split once, however many ways lead there ("gotothegreenroom")."""
    size = len(word)
    # rest[i]: the fewest pieces of word[i:] and where its first piece ends
    rest: list[tuple[int, int] | None] = [None] * (size + 1)
    rest[size] = (0, size)
    for start in range(size - MIN_PIECE, -1, -1):
        for end in range(start + MIN_PIECE, size + 1):
            after = rest[end]
            if after is None or word[start:end] not in known:
                continue
            if start == 0 and end == size:
                continue  # the word itself is no split of it
            count, best = after[0] + 1, rest[start]
            if best is None or count < best[0]:
                rest[start] = (count, end)
    found = rest[0]
    if found is None or found[0] > limit:
        return None
    pieces, start = [], 0
    while (step := rest[start]) is not None and start < size:
        pieces.append(word[start : step[1]])
        start = step[1]
    return pieces
