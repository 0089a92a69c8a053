"""One normalisation of command text, shared by training and inference.

People type "Go To The Red Room!!!", "go to the red room ??", "go ➡️ north 3 steps 🙂",
"ｇｏ ｕｐ" or "go to the red room ... then left". To a model that reads its GRU's state
after the last token, a trailing "! ! !" is three more words: it changes the answer. So every
model whose config asks for it (:attr:`GroundingConfig.normalize_text`) reads the text after
this function, in training and at inference alike:

1. Unicode NFKC (full-width letters, ligatures, compatibility digits become plain ones) and
   lower case. A Latin word with Cyrillic or Greek letters that look like Latin ones ("bаg"
   with a Cyrillic "а", as pasted text or a spoofing keyboard has) is read in Latin letters.
   Words typed with their spaces in the wrong place are mended: a keyword split in two
   where one piece is no English word ("yel low", "mag enta"), a keyword spelled out letter
   by letter ("g-r-e-e-n", "G R E E N", "b.a.s.k.e.t"), and "the" that lost its "t" to the
   word before ("int he", "tot he").
2. Emoji, pictographs, control and format characters (zero-width joiners, variation
   selectors), and symbols of every kind are dropped; ``&`` and ``+`` between words read as
   "and", arrows as "to", and the pictures of objects as their words ("🪑" is "chair",
   :data:`~draggn.language.lexicon.OBJECT_EMOJI`).
3. Punctuation that ends or joins clauses (``, ; : . ! ?`` and runs of them, "...", "?!")
   becomes one boundary mark: ``.`` where the run holds a sentence end, else ``,`` (an
   ellipsis, "...", is a pause: ``,``); a dash between words joins clauses too, and a slash
   between spaces ends a line, as a sentence's end does ("hi / go west / thanks"). Any
   other punctuation (quotes, brackets, dashes, slashes, ``*``, ``#``) becomes a space;
   apostrophes inside words stay ("don't").
   Punctuation said aloud, as dictation types it ("period", "comma", "new line", "open
   quote"), is that punctuation.
4. Boundary marks at the start or end of the text carry no meaning and are removed.
5. Shorthand is spelled out (:data:`~draggn.language.lexicon.ABBREVIATIONS`): "w/o" is
   "without", "rm" is "room".
6. A list or checklist typed in one line is its items in turn ("1) ... 2) ...", "[ ] ... [ ]
   ..."), and a heading that opens the command before a ":" ("todo:", "steps:") goes.
7. A way or room shouted again for emphasis ("go west. no, east. EAST!!") goes
   (:mod:`draggn.language.emphasis`), read before case and marks are normalised.
8. A negation typed with a space for its apostrophe ("isn t", as some data sets write
   "isn't") is one word again: read as "isn" and "t", two words no model knows, the "not"
   would be lost.

Number words become digits in the tokeniser (``normalize_numbers``), which normalised models
always use. The function is idempotent: normalising normalised text changes nothing.
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Callable, Iterable, Sequence
from functools import lru_cache

from draggn.language.emphasis import without_shouted_echoes
from draggn.language.english import english_count
from draggn.language.lexicon import (
    ABBREVIATIONS,
    COLOR_CODES,
    COLOR_NAMES,
    COMPASS_LETTERS,
    ELIDED_WORDS,
    HEADING,
    NEGATION_STEMS,
    NUMBER_NAMES,
    OBJECT_EMOJI,
    ROOM_NAMES,
    SHAPE_NAMES,
    SINGULAR_NOUN,
)
from draggn.language.structured import as_sentence

#: clause punctuation that ends a sentence (kept as ".") or only joins clauses (kept as ",")
SENTENCE_ENDS = frozenset(".!?")
CLAUSE_MARKS = frozenset(",;:") | SENTENCE_ENDS
#: symbols that stand for "and" between words
AND_SYMBOLS = frozenset("&+")
#: Unicode categories dropped outright: symbols (emoji, arrows, math, currency, modifiers),
#: control, format, private-use and unassigned characters
_DROPPED_CATEGORIES = frozenset({"So", "Sm", "Sc", "Sk", "Cc", "Cf", "Co", "Cn", "Cs"})
#: symbols that part the words on either side, as a space does
_WORD_PARTING_SYMBOLS = frozenset("=|~^<>")
_APOSTROPHES = frozenset("'’`´")
#: a word with its dropped sound marked at its edge, any apostrophe ("'ere", "int’")
_ELIDED = re.compile(
    r"(?<![\w'’`´])(?:"
    + "|".join(
        re.escape(word).replace("'", "['’`´]")
        for word in sorted(ELIDED_WORDS, key=len, reverse=True)
    )
    + r")(?![\w'’`´])"
)

_BOUNDARY_RUN = re.compile(r"[,.](?:\s*[,.])*")
_SPACES = re.compile(r"\s+")
_A_COUPLE = re.compile(r"\ba coupl(?:e|a)(?: of)?\b")
#: a count in Roman numerals, before what it counts: "II steps west", "go north iii times"
_ROMAN = {"ii": "2", "iii": "3", "iv": "4", "vi": "6", "vii": "7", "viii": "8", "ix": "9"}
_ROMAN_COUNT = re.compile(
    rf"\b({'|'.join(_ROMAN)})\b(?= (?:steps?|squares?|spaces?|cells?|paces?|moves?|times)\b)"
)
#: a slash between spaces, as a message's lines are typed in one: "hi / go west / thanks"
_LINE_BREAK = re.compile(r"\s+/\s+")
#: counts said as words of a group: "a single step", "a pair of steps", "a trio of steps"
_COUNTED = {
    "a single": "one", "a lone": "one", "a pair of": "two", "a trio of": "three",
    "half a dozen": "six", "a half dozen": "six", "a dozen": "twelve",
}  # fmt: skip
_A_GROUP = re.compile(rf"\b(?:{'|'.join(sorted(_COUNTED, key=len, reverse=True))})\b")
#: a colour as a screen codes it: "#00ff00", "#f00", "0x00FF00", "rgb(255, 0, 0)"
_COLOR_CODE = re.compile(
    r"(?:#|\b0x)(?P<hex>[0-9a-f]{6}|[0-9a-f]{3})\b"
    r"|\brgb\s*\(\s*(?P<r>\d{1,3})\s*,\s*(?P<g>\d{1,3})\s*,\s*(?P<b>\d{1,3})\s*\)"
)
#: how far (in the 0-255 cube) a code may lie from a colour's to be read as it
_NEAR_A_COLOR = 128
#: faces and hearts typed in characters: "<3", ":)", ":-(", ";p", "xd", "^_^", "t_t", "-_-"
_EMOTICON = re.compile(
    r"(?<!\S)(?:<3+|</3|[:;=][-'o^]?[()\[\]dpo3/|*]+|xd+|\^_*\^|t_t|o_o|-_-|:3)(?!\S)"
)
#: a word censored with stars, as people type an oath: "(the) h*ll", "f***ing", "b****" (not the
#: stars of markdown's emphasis, "*red*", "**red room**")
_CENSORED = re.compile(r"(?:\bthe )?\b(?:[a-z]+\*+[a-z]+|[a-z]\*{2,})(?![a-z*])")


def phrase_alternation(phrases: Iterable[str]) -> str:
    """A regular-expression alternation of ``phrases`` taken literally, longest first, so the
    longest one that fits is the one matched ("sorry , i meant" before "sorry")."""
    return "|".join(re.escape(p) for p in sorted(phrases, key=len, reverse=True))


#: ... also glued to a number ("rm0", a room named as the world file names it)
_SHORTHAND = re.compile(
    # ("_" parts words as a space does: it becomes one)
    rf"(?<![^\W_]|/)(?:{phrase_alternation(ABBREVIATIONS)})(?![^\W\d_]|/)"
)
#: arrows that point a way: "⬅️⬅️⬇️", "go ⬅️ 4️⃣" (a rightward arrow is "to" between words:
#: "chair → red"; it points right only in a command of arrows and counts)
_WAY_ARROWS = {
    **dict.fromkeys("\u2b05\u2190", "left"),
    **dict.fromkeys("\u2b06\u2191", "up"),
    **dict.fromkeys("\u2b07\u2193", "down"),
}
_RIGHT_ARROWS = "\u27a1\u2192"
#: ... and every arrow's way, where a command is nothing but arrows and counts
_EVERY_ARROW_WAY = {**_WAY_ARROWS, **dict.fromkeys(_RIGHT_ARROWS, "right")}
_ARROWS_ONLY = re.compile(rf"[\s\ufe0f\u20e3\d,x{''.join(_EVERY_ARROW_WAY)}]*")
_ANY_ARROW = re.compile(rf"[{''.join(_EVERY_ARROW_WAY)}]\ufe0f?")
_POINTING_ARROW = re.compile(rf"[{''.join(_WAY_ARROWS)}]\ufe0f?")
#: an arrow says where something goes: "chair -> yellow room" is "chair to yellow room"
_ARROW = re.compile(r"\s*(?:-+>|=+>|[\u2192\u27f6\u27a1\u21d2\u279c\u2794]\ufe0f?)\s*")
#: ... except before a direction, which says the way itself: "go ➡️ north" is "go north"
_DIRECTION = re.compile(rf"(?:{phrase_alternation(HEADING)})\b")
#: compass letters as terse people type a route: "n x3", "w x2 , s x1", "n n e", "n,n,w"
_COMPASS = COMPASS_LETTERS
_COMPASS_ITEM = (
    r"(?<![a-z\d])(?:\d+ ?(?:north|south|east|west|[nsew])(?![a-z\d])"
    r"|(?:north|south|east|west|[nsew])(?: ?x ?\d+(?!\w)| ?\d+(?!\w)|(?![a-z\d])))"
)
#: ... and a compass letter after counted steps, as a chart notes them: "3 steps S , then 1
#: step E", "1 step N" (read before the shorthand, where "n" is "and")
_COUNTED_COMPASS = re.compile(
    rf"(?P<counted>\b(?:\d+|{phrase_alternation(NUMBER_NAMES)}|a|an) "
    rf"(?:{phrase_alternation(SINGULAR_NOUN.keys() | set(SINGULAR_NOUN.values()))}) )"
    r"(?P<letter>[nsew])(?![\w'/])(?!\.[a-z])"
)
#: "n" for "and" between a counted way and a way in words, as texted: "go south 1 n east 3"
#: (among ways in letters, "n" is north: "s 1 n e 3")
_TEXTED_AND = re.compile(r"(?<=\d) n (?=(?:north|south|east|west)\b)")
_COUNT_FIRST = re.compile(r"(?P<count>\d+) ?(?P<direction>[a-z]+)")
_DIRECTION_FIRST = re.compile(r"(?P<direction>[a-z]+)(?: ?x ?| )?(?P<count>\d+)?")
_COMPASS_ROUTE = re.compile(
    rf"^\s*(?:(?:go|move|walk|head|step|run)\s+)?{_COMPASS_ITEM}"
    rf"(?:(?:\s*,\s*|\s+|\s*then\s*){_COMPASS_ITEM})*[\s.!]*$"
)
#: a programmer's loop of one statement: "for i in range(2): robot.move('south')" is that
#: statement twice (a loop of more is left as typed, and the robot asks)
_CODE_LOOP = re.compile(
    r"^\s*for [a-z_]\w* in range ?\( ?(?P<count>\d+) ?\) ?: ?(?P<body>[^;\n:]+?)\s*$"
)
#: compass letters as code and lists write them, read before the case is gone (a capital
#: alone is a way only so): "step(S)", "move('n')", "[W, W, W]", "mv S S S E", "S x3"
#: a plural written as a choice, "3 step(s)", "the box(es)": a plural, no compass letter (a
#: capital one after a word is code's call, "step(S)", read by _COMPASS_CALL first)
_PLURAL_MARK = re.compile(r"(?<=[a-z])\((e?s)\)")
_COMPASS_CALL = re.compile(r"\(\s*(?:([NSEW])|['\"]([nsewNSEW])['\"])\s*\)")
_CAPITAL_RUN = re.compile(
    # (not letters of a word spelled out: "the G R E E N room")
    r"(?<![\w'])(?<!\b[A-Za-z] )[NSEW](?:(?:\s*[,;.]\s*|\s+)[NSEW])+(?![\w'])(?! [A-Za-z]\b)"
)
_CAPITAL_TIMES = re.compile(r"(?<![\w'])([NSEW]) ?[x×*] ?(\d+)(?!\w)")
_VERB_CAPITAL = re.compile(r"(?i:\b(go|move|head|walk|step|run|mv)) ([NSEW])(?![\w'])")
#: a place as a programmer writes it: "robot.room == green", "chair.location = 'yellow'"
_CODE_PLACE = re.compile(
    r"\b(?P<who>[a-z]+)\.(?:room|location|loc|position|pos|place) ?={1,2} ?['\"]?"
    r"(?P<where>[a-z]+)['\"]?"
)
#: "its" and "your" where only "it's" and "you're" make sense: "whatever room its in", "its
#: been sitting there", "the room your in" (never "its colour", "your room")
_ITS = re.compile(r"\bits(?= (?:in|been|at|there|here|sitting|currently|now|still)\b)")
_YOURE = re.compile(
    r"(?:(?<=\broom )|(?<=\bone ))your(?= (?:in|at|standing|sitting|currently|now|inside)\b)"
)
#: a pause between words, which joins clauses and ends no sentence: an ellipsis ("go to
#: the... the green room"), a dash ("the red room — no, the green one", "left - no, right")
_PAUSE = re.compile(r"\.(?:\s*\.)+|\s*[\u2012-\u2015]\s*|\s+-+\s+|--+")
#: a game's movement keys ("press s 3 times", "go s then s then a"), read as directions
_KEYS = {"w": "up", "a": "left", "s": "down", "d": "right"}
_KEY = re.compile(
    r"(?<![\w'/])([wasd])(?![\w'/])(?= ?(?:\d|once|twice|thrice|times|then|and|,|x\b|x ?\d)|$)"
)
#: one key typed as often as it is pressed: "aaa then s", "ddd ss"
_KEY_RUN = re.compile(r"(?<![\w'/])([wasd])\1+(?![\w'/])")
_KEY_CUE = re.compile(r"\b(?:press|pressing|tap|hit|keys?|wasd|spam|spamming|mash)\b")
_PRESS = re.compile(r"\b(?:press|tap|hit|spam|mash)(?: the)?(?: key)? ([wasd])(?: key)?(?![\w'/])")
_COMPASS_ONLY = re.compile(r"(?<![\w'/])[ne](?![\w'/])")
#: a whole command of nothing but keys, quoted or not: "d", "a a a", "`w` `d`", "s, a"
_KEYS_ONLY = re.compile(r"[\W_]*[wasd](?:[\W_]+(?:then |and )?[wasd])*[\W_]*")
_TIMES_X = re.compile(r"\b(\d+) ?x\b")
_SPLIT_NEGATION = re.compile(rf"\b({'|'.join(NEGATION_STEMS)})n t\b")
#: the items of a list typed in one line: "1) go north 2) go west", "1. green room 2. red
#: room", "1/ south 2/ south", "(a) ... (b) ...", "step 1 - ... step 2 - ...", "step one:"
_ITEM_LETTERS = {letter: str(v) for v, letter in enumerate("abcdef", start=1)}
#: ... and by ordinals: "first south , second east", "1st : north 2nd : south", "one - east ,
#: two - north" (a word ordinal only after a mark or before one: "the second room" is none)
_ORDINALS = {
    word: str(place)
    for place, words in enumerate(
        [("first", "firstly", "1st"), ("second", "secondly", "2nd"), ("third", "thirdly", "3rd"),
         ("fourth", "fourthly", "4th"), ("fifth", "fifthly", "5th"), ("sixth", "6th")],
        start=1,
    )
    for word in words
}  # fmt: skip
_ITEM_NUMBERS = {
    **{w: str(v) for v, w in enumerate(["zero", "one", "two", "three", "four", "five"])},
    **_ORDINALS,
}
_NUMERALS = "|".join(w for w in _ORDINALS if w[0].isdigit())  # "1st", "2nd"
_ORDINAL_WORDS = "|".join(sorted((w for w in _ORDINALS if w.isalpha()), key=len, reverse=True))
_PLAIN_ORDINALS = "|".join(w for w in _ORDINALS if w.isalpha() and not w.endswith("ly"))
_ITEM = re.compile(
    r"(?<![^\s,;:>(])(?:\((?P<bracketed>[1-9]|[a-f])\)|(?P<numbered>[1-9]) ?[-).:/]"
    r"|(?P<lettered>[a-f])\)|step (?P<step>[1-9]|one|two|three|four|five) ?[-).:]?"
    r"|(?P<spelled>one|two|three|four|five) [-:]"
    rf"|(?P<numeral>{_NUMERALS}) ?:?"
    rf"|(?:^|(?<=[,.;] ))(?P<ordinal>{_ORDINAL_WORDS}) ?[:,-]?"
    rf"|(?P<ordinal_marked>{_PLAIN_ORDINALS}) ?:)(?=\s)"
)


#: the most passes :func:`normalize_text` makes before its text stops changing
_MOST_PASSES = 4


@lru_cache(maxsize=4096)  # (a command is read whole, then segment by segment: again the same)
def normalize_text(text: str) -> str:
    """The normalised form of ``text`` (see the module docs): one pass of the rules, again
    until nothing changes. One pass is enough for nearly every text; where a mark one rule
    drops parts or joins words another rule has already passed ("¡XD" is "xd", an emoticon
    only once the "¡" is gone; "0/N0" is "0 n0", a texted "and" only once the "/" is), the
    next pass reads them, so normalising a normal form changes nothing.

    >>> normalize_text("Go To The Red Room!!!")
    'go to the red room'
    >>> normalize_text("go up 3 steps , , then LEFT two?! 🙂")
    'go up 3 steps , then left two'
    """
    text = without_shouted_echoes(as_sentence(text) or text)
    for _ in range(_MOST_PASSES):
        normal = _normalized_once(text)
        if normal == text:
            break
        text = normal
    return text


def _normalized_once(text: str) -> str:
    """One pass of the normaliser's rules over ``text``."""
    text = _visible(unicodedata.normalize("NFKC", text))
    text = _PLURAL_MARK.sub(r"\1", _compass_letters(text))
    text = _respaced(_in_latin_letters(text.lower()))
    text = _CODE_LOOP.sub(lambda m: f"{m.group('body')} {m.group('count')} times", text)
    text = _CODE_PLACE.sub(lambda m: f"{m.group('who')} in {m.group('where')}", text)
    text = _SPOKEN_MARK.sub(lambda m: f" {_SPOKEN_MARKS[m.group('mark')]} ", text)
    text = _CENSORED.sub(" ", _EMOTICON.sub(" ", _COLOR_CODE.sub(_color_of_code, text)))
    text = _HEADING.sub("", _checklist(_NUMBER_IN_BRACKETS.sub(r"\1", text)))
    text = _without_asides(text)
    text = _list_items(text)
    text = _compass_route(_TEXTED_AND.sub(" and ", text))
    text = _game_keys(text)
    text = _COUNTED_COMPASS.sub(lambda m: m.group("counted") + _COMPASS[m.group("letter")], text)
    text = _SHORTHAND.sub(lambda m: ABBREVIATIONS[m.group(0)], text)
    text = _ITS.sub("it's", _YOURE.sub("you're", text))
    text = _ELIDED.sub(lambda m: ELIDED_WORDS[re.sub("['’`´]", "'", m.group(0))], text)
    text = _arrow_ways(text)
    text = _ARROW.sub(lambda m: " " if _DIRECTION.match(text, m.end()) else " to ", text)
    text = _GREATER.sub(" to ", text)
    text = _PAUSE.sub(" , ", _LINE_BREAK.sub(" . ", text))
    text = _without_pictures_said(text)
    characters = [_replacement(text, i) for i in range(len(text))]
    text = "".join(characters)
    text = _BOUNDARY_RUN.sub(_one_mark, text)
    text = _SPACES.sub(" ", text).strip()
    text = _SPLIT_NEGATION.sub(r"\1n't", text)
    text = _A_COUPLE.sub("two", text)
    text = _ROMAN_COUNT.sub(lambda m: _ROMAN[m.group(1)], text)
    text = _A_GROUP.sub(lambda m: _COUNTED[m.group(0)], text)
    # again: a symbol dropped may have joined a count to a compass letter ("0<w" is "0w")
    return _udlr(_keys_only(_compass_route(_strip_edge_marks(text))))


#: punctuation said aloud, as dictation software types it: "go to the red room period",
#: "move the chair comma then go to green", "new line go west"
_SPOKEN_MARKS = {
    "comma": ",", "period": ".", "full stop": ".", "fullstop": ".", "question mark": "?",
    "exclamation mark": "!", "exclamation point": "!", "semicolon": ";", "colon": ":",
    "new line": ".", "newline": ".", "new paragraph": ".", "next line": ".",
    "dot dot dot": "...", "open quote": " ", "close quote": " ", "end quote": " ",
    "unquote": " ", "open bracket": " ", "close bracket": " ",
}  # fmt: skip
#: ... not "a short period", "the period of", nor a word used as itself ("the word comma")
_SPOKEN_MARK = re.compile(
    r"(?<!\ba )(?<!\bthe )(?<!\bshort )(?<!\blong )(?<!\bword )"
    rf"\b(?P<mark>{'|'.join(sorted(_SPOKEN_MARKS, key=len, reverse=True))})\b(?! of\b)"
)

#: Cyrillic and Greek letters drawn as Latin ones
_LOOKALIKES = str.maketrans(
    "аеорсухіјѕԁɡοαικνρτυ",
    "aeopcyxijsdgoaikvpty",
)
_MIXED_WORD = re.compile(r"\w*[a-z]\w*")


def _color_of_code(match: re.Match[str]) -> str:
    """The colour word a colour code is nearest to (" green " for "#00ff00", " cyan " for
    "#00ffff"), or a space where it is near none."""
    if match.group("hex"):
        code = match.group("hex")
        if len(code) == 3:
            code = "".join(c * 2 for c in code)
        rgb = tuple(int(code[i : i + 2], 16) for i in (0, 2, 4))
    else:
        rgb = tuple(min(255, int(match.group(c))) for c in "rgb")
    distance, word = min(
        (sum((a - b) ** 2 for a, b in zip(rgb, code, strict=True)) ** 0.5, word)
        for word, codes in COLOR_CODES.items()
        for code in codes
    )
    return f" {word} " if distance <= _NEAR_A_COLOR else " "


def _compass_letters(text: str) -> str:
    """``text`` with the compass letters of code and lists as ways (see :data:`_COMPASS_CALL`):
    " south " for "(S)", "south south east" for "S S E", "south x3" for "S x3". A whole
    command of them is :func:`_compass_route`'s ("N x3" is "north 3")."""
    if _compass_route(text.lower()) != text.lower():
        return text
    way = _COMPASS
    text = _COMPASS_CALL.sub(lambda m: f" {way[(m[1] or m[2]).lower()]} ", text)
    text = _CAPITAL_RUN.sub(lambda m: re.sub(r"[NSEW]", lambda c: way[c[0].lower()], m[0]), text)
    text = _VERB_CAPITAL.sub(lambda m: f"{m[1]} {way[m[2].lower()]}", text)
    return _CAPITAL_TIMES.sub(lambda m: f"{way[m[1].lower()]} x{m[2]}", text)


def _visible(text: str) -> str:
    """``text`` without the characters nothing shows (controls, zero-width and format
    characters; not whitespace), first: a word they split is one word to every rule after
    ("gre\u200ben" is "green"), so normalising twice changes nothing ("a\x1bl" was "al" only
    after the shorthand had read its words, and "to the" the second time)."""
    if text.isprintable():
        return text
    return "".join(c for c in text if c.isspace() or unicodedata.category(c)[0] != "C")


def _in_latin_letters(text: str) -> str:
    """``text`` with look-alike letters read as Latin in words that have Latin letters too
    (a word wholly in Cyrillic or Greek is left as it is)."""
    if text.isascii():
        return text
    return _MIXED_WORD.sub(lambda m: m.group(0).translate(_LOOKALIKES), text)


#: a keyword split in two by a stray space ("yel low", "mag enta", "e ast"), or "the" that
#: lost its "t" to the word before it ("int he", "tot he", "ont he")
_SHIFTED_THE = re.compile(r"\b(in|into|to|onto|on|at|of|from|through|towards?|past|by)t he\b")
#: the keywords spelled out letter by letter when the letters make one: colours, shapes, ways
#: and rooms of three letters or more; and those of four or more, mended when split in two
_SPELLABLE = frozenset(
    word
    for word in (*COLOR_NAMES, *SHAPE_NAMES, *HEADING, *ROOM_NAMES)
    if " " not in word and len(word) >= 3
)
_SPLITTABLE = frozenset(word for word in _SPELLABLE if len(word) >= 4)


#: a word spelled out letter by letter: "g-r-e-e-n", "G R E E N", "b.a.s.k.e.t", "ch-ai-r"
#: (one letter at a time between spaces; one or two between dashes or dots)
_SPELLED_OUT = re.compile(
    r"(?<![\w'])(?:[a-z](?: [a-z]){2,}|[a-z]{1,2}(?:-[a-z]{1,2}){2,}"
    r"|[a-z]{1,2}(?:\.[a-z]{1,2}){2,})(?![\w'-])"
)


def _spelled(match: re.Match[str]) -> str:
    """The keyword spelled out in ``match``, else the match as typed ("r d l", "a-b-c")."""
    word = re.sub(r"[-. ]", "", match.group(0))
    return word if word in _SPELLABLE else match.group(0)


def _respaced(text: str) -> str:
    text = _SPELLED_OUT.sub(_spelled, _SHIFTED_THE.sub(r"\1 the", text))
    words = text.split(" ")
    index = 0
    while index < len(words) - 1:
        first, second = words[index], words[index + 1]
        whole = first + second
        if whole in _SPLITTABLE and not (english_count(first) and english_count(second)):
            words[index : index + 2] = [whole]
        index += 1
    return " ".join(words)


#: a heading the command opens with, before a ":", which names what follows: "todo: ...",
#: "steps: west, south" (read as a count, "steps" would ask how many)
_HEADING = re.compile(
    r"^\s*(?:to ?do|to-do|steps?|plan|tasks?|instructions?|directions?|route|path|moves?"
    r"|goals?|objectives?|mission|orders?|commands?|checklist|list|request|seq|sequence)"
    r"\s*:\s*"
)
_TICK = re.compile(r"[x✓✔☑✅]")
#: the boxes of a checklist typed in one line: "[ ] robot in red [ ] chair in yellow"
_CHECKBOX = re.compile(r"(?:^|\s)-?\s*\[\s*[x✓✔]?\s*\]\s*|[☐☑✅]\s*")


#: a count written out and then in digits, as formal writing does: "one (1) step south"
_NUMBER_IN_BRACKETS = re.compile(
    r"\b(one|two|three|four|five|six|seven|eight|nine|ten) \((?:1|2|3|4|5|6|7|8|9|10)\)"
)


#: an aside in brackets, or between two dashes opened by words that describe: "go to green (the
#: one at the top left)", "take the basket - it's red - to blue"; one that takes something
#: back ("take the chair to - actually the basket - to blue") is what is meant, and stays, as
#: do brackets of one word, or after a word ("(a) visit red", "goto(green)"); a code in
#: brackets is an aside too ("hit red (Q1), then green (Q2)": no count)
_BRACKETED = re.compile(r"\s+\(([^()]*\s[^()]*|not|jk|lol|[a-z]{1,3}\d{1,3})\)")
_DASHED = re.compile(
    r"\s+[-\u2013\u2014]\s+((?:it's|it is|its|the|that's|that is|which|yes|yeah|not|you're|as"
    r"|i think|i guess|i believe)\b[^-\u2013\u2014]*?)\s+[-\u2013\u2014]\s+"
)
_TAKING_BACK = re.compile(r"^\s*(?:no|sorry|actually|i mean|wait|or rather|make that|oops)\b")
#: an aside that says the colour of a room just named, or names a room: "the sky room (blue,
#: where you are now)", "where it's warm (the red room)" (not a block's: "the backpack (the
#: blue one)")
_NAMING_A_COLOR = re.compile(rf"^\s*(?:the )?(?:{'|'.join(sorted(COLOR_NAMES))})\b")
#: a ">" between words, as a route is noted: "blue > green > red"
_GREATER = re.compile(r"(?<=\w)\s*>\s*(?=\w)")
#: a route of the letters U, D, L, R ("R D", "DDDLLLL", "d l l"): with an L, an R or a U,
#: which no game's keys have (there "d" is right, :func:`_game_keys`)
_UDLR_ONLY = re.compile(r"\s*[udlr]+(?:[\s,]+[udlr]+)*\s*")
_UDLR = {"u": "up", "d": "down", "l": "left", "r": "right"}


#: an aside that is a block's name: "(green bag)", "(the chair)"
_NAMING_A_BLOCK = re.compile(
    rf"(?:the |a )?(?:(?:{phrase_alternation(COLOR_NAMES)}) )?(?:{phrase_alternation(SHAPE_NAMES)})"
)


def _without_asides(text: str) -> str:
    """``text`` without its asides (:data:`_BRACKETED`, :data:`_DASHED`), but for those that
    take something back, and those that say a colour, which are said as an apposition
    ("the sky room (blue)" is "the sky room , blue ,")."""

    def aside(match: re.Match[str]) -> str:
        if _TAKING_BACK.match(match.group(1)):
            return match.group(0)
        before = text[: match.start()].split()[-1:]
        of_a_room = ROOM_NAMES.intersection(match.group(1).split()) or ROOM_NAMES.intersection(
            before
        )
        if _NAMING_A_COLOR.match(match.group(1)) and of_a_room:  # "where it's warm (the red room)"
            return f" , {match.group(1)} , "
        named = any(w in SHAPE_NAMES or w in COLOR_NAMES for w in before)  # "the bag (green)"
        if _NAMING_A_BLOCK.fullmatch(match.group(1).strip()) and not named:
            return f" {match.group(1).strip()} "  # "transfer specimen (green bag)": the bag
        return " "

    return _DASHED.sub(aside, _BRACKETED.sub(aside, text))


def _udlr(text: str) -> str:
    """A whole command of U, D, L and R letters spelled out, one step a letter (see
    :data:`_UDLR_ONLY`)."""
    if not _UDLR_ONLY.fullmatch(text) or not re.search("[ulr]", text):
        return text
    if any(len(word) > 1 and english_count(word) for word in re.findall("[udlr]+", text)):
        return text  # "dull" is a word, not down, up, left, left
    return " , ".join(_UDLR[letter] for letter in re.findall("[udlr]", text))


def _checklist(text: str) -> str:
    """A checklist typed in one line read as its items one after the other: "[ ] visit red
    [ ] visit green" is "visit red , then visit green". Where some boxes are ticked and some
    not ("[x] go to magenta [ ] go to red"), a tick may mark what is done or what is chosen:
    the items are read as a choice ("... or ..."), which the robot asks about."""
    boxes = list(_CHECKBOX.finditer(text))
    if len(boxes) < 2:
        return _CHECKBOX.sub(" ", text)
    ticked = {bool(_TICK.search(box.group(0))) for box in boxes}
    if len(ticked) == 2:
        return _in_turn(text, boxes, lambda i, _: " " if not i else " or ")
    return _in_turn(text, boxes, lambda i, _: " " if not i else None)


def _in_turn(
    text: str,
    marks: Sequence[re.Match[str]],
    joined: Callable[[int, re.Match[str]], str | None],
) -> str:
    """``text`` with each of ``marks`` (a list's numbers, a checklist's boxes) replaced by
    what ``joined`` says joins its item to the one before, or by " , then " where it says
    nothing."""
    pieces, end = [], 0
    for index, mark in enumerate(marks):
        pieces += [text[end : mark.start()], joined(index, mark) or " , then "]
        end = mark.end()
    return "".join([*pieces, text[end:]])


def _list_items(text: str) -> str:
    """A list typed in one line read as its items, one after the other: "1) go north 2
    steps 2) then west 1" is "go north 2 steps , then west 1", "todo: (a) visit the red
    room (b) ..." "todo: visit the red room , then ...". Only numbers or letters that count
    on from 1 or "a", the first at the start or after a heading's ":" or "->": elsewhere "2."
    ends "go up 2." and "a)" is a letter in brackets. Read as counts, the numbers were steps."""
    items = list(_ITEM.finditer(text))
    if len(items) < 2 or not re.fullmatch(r"[^,.;!?]*[:>-]\s*|\s*", text[: items[0].start()]):
        return text
    run = [items[0]]
    for item in items[1:]:
        if _item_number(item) == _item_number(run[-1]) + 1:
            run.append(item)
    if _item_number(run[0]) != 1 or len(run) < 2:
        return text
    return _in_turn(
        text,
        run,
        lambda i, item: " , " if not i or _ALREADY_JOINED.match(text, item.end()) else None,
    )


_ALREADY_JOINED = re.compile(r"\s*(?:then|and|next|after|finally|last)\b")


def _item_number(item: re.Match[str]) -> int:
    """Where a list item stands: "2)" and "(b)" and "step two" are second."""
    said = next(group for group in item.groups() if group)
    return int(_ITEM_NUMBERS.get(said) or _ITEM_LETTERS.get(said) or said)


def _game_keys(text: str) -> str:
    """A game's movement keys spelled out as directions: "press s 3 times" is "go down 3
    times", "tap a once then s once" "go left once then down once", "go s then s then a" "go
    down then down then left". Keys are read after a word of pressing ("press", "tap", "hit",
    "key"), or in a route of lone letters with an "a" or a "d" (a compass has none: "s" is
    south either way, but "w" is west on a compass). A lone letter is a key only before a
    count, "then", "and", a mark or the end ("a basket" is no key); "3x" is "3 times". A
    command of nothing but key letters is read at the end (:func:`_keys_only`)."""
    typed = text
    text = _KEY_RUN.sub(lambda m: f"{m[1]} {len(m[0])} times", text)
    keys = list(_KEY.finditer(text))
    cued = bool(keys) and _KEY_CUE.search(text) is not None
    route = (
        len(keys) > 1 and any(k.group(1) in "ad" for k in keys) and not _COMPASS_ONLY.search(text)
    )
    if not (cued or route or _PRESS.search(text)):  # "hit the a key"
        return typed
    text = _PRESS.sub(lambda m: f"go {_KEYS[m.group(1)]}", text)
    text = _KEY.sub(lambda m: _KEYS[m.group(1)], text)
    return _TIMES_X.sub(r"\1 times", text)


def _arrow_ways(text: str) -> str:
    """Arrows that point a way spelled out (:data:`_WAY_ARROWS`): "go ⬅️ 4️⃣" is "go left 4";
    in a command of nothing but arrows and counts each is a movement of its own, a rightward
    one too ("⬅️⬅️⬇️" is "left , left , down")."""
    if not _ANY_ARROW.search(text):
        return text
    if _ARROWS_ONLY.fullmatch(_without_pictures(text)):  # ("⬆️➡️ 😄": a smile is no word)
        return _ANY_ARROW.sub(lambda m: f" , {_EVERY_ARROW_WAY[m.group(0)[0]]} ", text).strip(" ,")
    return _POINTING_ARROW.sub(lambda m: f" {_WAY_ARROWS[m.group(0)[0]]} ", text)


def _without_pictures(text: str) -> str:
    """``text`` without the pictures that are no arrow and no word (a smile, a robot; not
    "🟥", which is red): what is left of a command of arrows is arrows."""
    return "".join(
        c
        for c in text
        if c in _EVERY_ARROW_WAY or c in OBJECT_EMOJI or unicodedata.category(c) != "So"
    )


def _keys_only(text: str) -> str:
    """A command of nothing but game keys spelled out ("a a" is "left , left"), when it has
    an "a" or a "d": "w" alone is up as a key but west on a compass, for the robot to ask."""
    if not _KEYS_ONLY.fullmatch(text) or not re.search("[ad]", text):
        return text
    return " , ".join(_KEYS[key] for key in re.findall("[wasd]", text))


def _compass_route(text: str) -> str:
    """A whole command of compass letters (after a verb of going, or none) spelled out: "n
    x3" and "move n x3" are "north 3", "w x2, s x1" is "west 2 , south 1", "2n 1e" and "n2
    e1" are "north 2 , east 1", "n n e" is "north , north , east". Only a whole command of them,
    with a count or more than one: elsewhere "n" is "and", "e" and "w" anything."""
    if not _COMPASS_ROUTE.match(text):
        return text
    items = re.findall(_COMPASS_ITEM, text)
    letters = any(_compass_parts(item)[0] in _COMPASS for item in items)
    if not letters or (len(items) < 2 and not re.search(r"\d", text)):
        return text
    return " , ".join(_compass_item(item) for item in items)


def _compass_item(item: str) -> str:
    """ "w x2" -> "west 2", "3s" -> "south 3", "north" -> "north"."""
    direction, count = _compass_parts(item)
    direction = _COMPASS.get(direction, direction)
    return f"{direction} {count}" if count else direction


def _compass_parts(item: str) -> tuple[str, str]:
    """An item's direction as typed and its count (or ""), whichever comes first."""
    parts = _COUNT_FIRST.fullmatch(item) or _DIRECTION_FIRST.fullmatch(item)
    return (parts.group("direction"), parts.group("count") or "") if parts else (item, "")


def _without_pictures_said(text: str) -> str:
    """``text`` without the pictures of objects whose word it has said before them: "push
    the chair into blue 🪑" (read as a word, "blue chair", a block the world lacks); the
    first picture of an object stays ("🪑 to the green room")."""
    return _OBJECT_PICTURE.sub(
        lambda m: "" if re.search(rf"\b{OBJECT_EMOJI[m[0]]}\b", text[: m.start()]) else m[0],
        text,
    )


#: a picture of an object (not of a colour, "🟥", which says no word said before)
_OBJECT_PICTURE = re.compile(
    "|".join(re.escape(c) for c, word in OBJECT_EMOJI.items() if word not in COLOR_NAMES)
)


def _replacement(text: str, index: int) -> str:
    """What one character becomes: itself, a space, a boundary mark, or " and "."""
    character = text[index]
    if character.isalnum() or character.isspace():
        return character
    if character in OBJECT_EMOJI:
        return f" {OBJECT_EMOJI[character]} "
    if character in _APOSTROPHES:
        inside_word = 0 < index < len(text) - 1 and (
            text[index - 1].isalpha() and text[index + 1].isalpha()
        )
        return "'" if inside_word else " "
    if character in AND_SYMBOLS:
        return " and "
    if character in _WORD_PARTING_SYMBOLS:  # "destination=green" is two words
        return " "
    if character in CLAUSE_MARKS:
        return " . " if character in SENTENCE_ENDS else " , "
    category = unicodedata.category(character)
    if category in _DROPPED_CATEGORIES or category.startswith("M"):
        return ""  # emoji, symbols, combining marks left over after NFKC
    return " "  # any other punctuation: quotes, brackets, dashes, slashes


def _one_mark(match: re.Match[str]) -> str:
    """A run of boundary marks becomes one: a sentence end if the run holds one."""
    return " . " if "." in match.group(0) else " , "


def _strip_edge_marks(text: str) -> str:
    words = text.split(" ")
    while words and words[0] in (",", "."):
        words.pop(0)
    while words and words[-1] in (",", "."):
        words.pop()
    return " ".join(words)
