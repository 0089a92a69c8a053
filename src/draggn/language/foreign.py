"""Commands typed in another language, or half in one, read word for word as English.

"geh bitte in den roten Raum", "lleva la silla al cuarto azul", "ga naar de gele kamer":
every word is unknown to a model trained on English, and the spelling corrector makes
English words of them ("naar" -> "near", "vai" -> "via"). A reader of this robot's few
errands needs no grammar: the words that carry them are few (go, bring, put, the room,
the colours, the blocks, steps and ways, then and but), so each is put in English, word for
word (:data:`~draggn.language.lexicon.FOREIGN_WORDS`), and what is left of the word order is
the learner's order the rephrasing already reads ("the backpack in the yellow room bring",
"green room go"). Two orders of Hindi and Japanese typed in Latin letters are read as wholes
first: "red room mein jao" (go to it), "magenta mat jana" (never enter it), "midori no heya"
(the green room).

Some foreign words are English words too ("den", "pro", "a"), so a command is read this way
only when two of its words at least are foreign and rare in English (less than
:data:`RARE_IN_ENGLISH` in the English counts), or are colours' and rooms' foreign names
(:data:`~draggn.language.lexicon.FOREIGN_NAMES`). What was read is reported like a
correction.

Older English is read the same way, but always: "hie thee to the crimson chamber", "go thou
east one pace", "prithee bear the basket hither" (:data:`~draggn.language.lexicon.OLDER_ENGLISH`).
No word of today's English is spelled as one of its words, and without this reading the
spelling corrector takes "thee" for "three" and the robot goes three steps.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from draggn.language import lexicon as lx
from draggn.language.english import english_count
from draggn.language.normalize import phrase_alternation
from draggn.language.spelling import Correction

#: a word counted less often than this in English text is no English word for this reader
RARE_IN_ENGLISH = 1_000_000
#: how many foreign words make a command foreign
FOREIGN_ENOUGH = 2
#: "X mat jana" (Hindi: do not go to X) and "X mein jao" (go to X), X a colour and perhaps
#: "room"; read before the words are
_NOT_THERE = re.compile(
    r"\b(?P<place>[a-z]+(?: room| kamre| kamra)?)(?: mein| me)?(?: bilkul)? mat"
    r" (?:jana|jao|jaao|jaiye|ghusna|ghuso|jaana)\b"
)
#: phrases of several words, by their English: Hindi's stopping there, taking along, putting
#: down, going through, "have to go", the "kar do" that makes an English verb Hindi;
#: Swahili's times ("mara mbili": twice) and keeping away ("kaa mbali na")
_PHRASES = {
    "ruk jao": "and stay there", "ruk jaana": "and stay there", "ruko": "and stay there",
    # coming back, bringing, and counts of times ("do baar": twice; "do" alone is English)
    "wapas aa jao": "come back", "wapas aao": "come back", "wapas aa": "come back",
    # ("le" is French's "the" by then)
    "the aao": "bring", "the ao": "bring", "chale jana": "go", "chale jao": "go",
    "ek baar": "1 time", "do baar": "2 times", "teen baar": "3 times", "char baar": "4 times",
    "volta aqui": "come back here", "e espera lá": "and wait there",
    # (the normaliser has read "le" as French's "the" by then)
    "the jao": "take", "the jaao": "take", "the chalo": "take", "rakh do": "put",
    "rakh dena": "put", "rakh dijiye": "put", "daal do": "put", "daal dena": "put",
    "se hoke": "through", "se hokar": "through", "se hote hue": "through",
    "jaana hai": "go", "jana hai": "go", "jaldi se": "", "kar do": "", "kar dena": "",
    "kar dijiye": "",
    "mara moja": "once", "mara mbili": "twice", "mara tatu": "3 times", "mara nne": "4 times",
    "kaa mbali na": "avoid", "si unajua": "", "toka hapo": "",
    # Spanish "este" is "this" too, but not after "al" (read as "to the" by then); "no
    # espera" is a self-correction's "no, wait" (its "no" is no "not")
    "to the este": "to the east", "no espera": "actually",
    # Irish and Welsh thanks and please ("go raibh maith agat": no "go")
    "go raibh maith agat": "", "the do thoil": "please", "le do thoil": "please",
    "diolch yn fawr": "",
}  # fmt: skip
_PHRASE = re.compile(rf"\b(?:{'|'.join(map(re.escape, _PHRASES))})\b")
#: "X no heya" (Japanese: X's room, the X room)
_ROOM_OF = re.compile(r"\b(?P<color>[a-z]+) no heya\b")
#: Portuguese's "no" and "na" (in the) before a room, in a command with a word only
#: Portuguese has: "vai no yellow room mas não entra no red" (elsewhere "no" is "not")
_PORTUGUESE = re.compile(r"\b(?:não|nao|vai|fica|coloca|leva|volta|depois|tá|pfv|beleza|pro|pra)\b")
_PORTUGUESE_NO = re.compile(
    rf"\b(?:no|na) (?=(?:{phrase_alternation(lx.COLOR_NAMES)})(?: room| quarto| sala)?\b)"
)
#: French's "pas" after a count is steps ("trois pas vers l'est"); elsewhere it is "not"
_PACES = re.compile(r"\b(?P<count>\d+) pas\b")
#: Tagalog's "i-" before an English verb ("i-push mo yung chair"), parted from it by the
#: normaliser: no "I" who pushes
_TAGALOG_VERB = re.compile(r"\bi (?=(?:push|move|take|bring|put|drag|carry)\b)")
_GO_THERE = re.compile(
    r"\b(?P<place>[a-z]+(?: room| kamre| kamra)?) (?:mein|me) (?:jao|jaao|jaiye|chalo|jaake"
    r"|chale jana|chale jao)\b"
)


#: going said with the one who goes: "hie thee", "betake thyself", "get thee"
_GO_THYSELF = re.compile(r"\b(?:hie|betake|get|take) (?:thee|thyself|ye|you|yourself)\b")
#: "thou" said after the verb it is the subject of: "go thou east", "fetch ye the bag"
_VERB_THOU = re.compile(r"(?<=[a-z] )(?<!\bto )(?<!\band )(?:thou|thee|ye)\b ?")


def in_english(tokens: Sequence[str]) -> tuple[list[str], list[Correction]]:
    """``tokens`` read as English where the command is foreign or in older English (see the
    module docs), and the reading reported; ``tokens`` unchanged otherwise."""
    tokens, older = _in_todays_english(tokens)
    if not _is_foreign(tokens):
        return _with_names_abroad(tokens, older)
    text = " ".join(tokens)
    text = _NOT_THERE.sub(lambda m: f"never enter {m.group('place')} ,", text)
    text = _PHRASE.sub(lambda m: _PHRASES[m.group(0)], text)
    text = _GO_THERE.sub(lambda m: f"go to {m.group('place')}", text)
    text = _ROOM_OF.sub(lambda m: f"{m.group('color')} room", text)
    text = _TAGALOG_VERB.sub("", text)
    if _PORTUGUESE.search(text):
        text = _PORTUGUESE_NO.sub("in the ", text)
    english = " ".join(lx.FOREIGN_WORDS.get(word, word) for word in text.split())
    read = _PACES.sub(r"\g<count> steps", english).split()
    if read == list(tokens):
        return read, older
    return read, [*older, Correction(" ".join(tokens), " ".join(read))]


#: Caribbean English's "de" (the) before a block's or a room's words, and its "by de" (to
#: the) before a room: "take de backpack and de basket both by de yellow room"; German's,
#: Dutch's and French's "de" stand before words of their own, never these
_BY_DE = re.compile(rf"\bby de (?=(?:{phrase_alternation(lx.COLOR_NAMES)}) room\b)")
_DE = re.compile(
    rf"\bde (?=(?:(?:{phrase_alternation(lx.COLOR_NAMES)}) )?"
    rf"(?:{phrase_alternation(lx.BLOCK_WORDS)}|room)\b)"
)


#: other languages' names of the blocks ("stuhl", "chaise", "korb"), by the English name
_BLOCKS_ABROAD = {
    word: english
    for word, english in lx.FOREIGN_WORDS.items()
    if english in lx.SHAPE_NAMES and english_count(word) < RARE_IN_ENGLISH
}


#: ... all of them, English words too, for where a foreign colour follows
_ANY_BLOCK_ABROAD = {
    word: english for word, english in lx.FOREIGN_WORDS.items() if english in lx.SHAPE_NAMES
}
#: the words after a foreign colour that make it a room's or a block's: "the coch room", "the
#: verde bag"
_NAMED_AFTER_A_COLOR = lx.ROOM_NAMES | lx.BLOCK_WORDS
#: the colours' words, English and foreign
_A_COLOR = frozenset(lx.COLOR_NAMES) | lx.FOREIGN_NAMES


#: ... and of the compass's four ways, where a way stands: "one step to the noord", "three
#: times to the zuid", "2 steps nord"
_WAYS_ABROAD = {
    word: english
    for word, english in lx.FOREIGN_WORDS.items()
    if english in ("north", "south", "east", "west") and english_count(word) < RARE_IN_ENGLISH
}
#: ... and those seen in English text too, as names ("sud"), but far less than "est" or "sur"
#: are: read so beside a word that is foreign only ("go to sud twice and to nord once")
_WAYS_ABROAD_IN_COMPANY = {
    word: english
    for word, english in lx.FOREIGN_WORDS.items()
    if english in ("north", "south", "east", "west") and english_count(word) < 10 * RARE_IN_ENGLISH
}
_BEFORE_A_WAY = frozenset({"the", "to", "towards", "go", "move", "step", "steps", "times"})


#: ... and of the colours, where they are rooms' or blocks' names
_COLORS_ABROAD = {
    word: english
    for word, english in lx.FOREIGN_WORDS.items()
    if english in lx.COLOR_NAMES and word in lx.FOREIGN_NAMES
}


def _with_names_abroad(
    tokens: Sequence[str], corrections: list[Correction]
) -> tuple[list[str], list[Correction]]:
    """An English command's one foreign word for a block, after "the" or "a", or for a
    colour, before "room" or a block's word, in English: "put the chaise in the blue room",
    "don't go through the coch room" (one foreign word does not make the command foreign,
    yet no model knows "chaise"); each reported."""
    read = list(tokens)
    abroad = any(w in lx.FOREIGN_WORDS and english_count(w) < RARE_IN_ENGLISH for w in read)
    ways = _WAYS_ABROAD_IN_COMPANY if abroad else _WAYS_ABROAD
    glossed: set[int] = set()  # where a way read in English is said again in English
    counted: set[int] = set()  # where a foreign count was read, before foreign steps
    for index, word in enumerate(read):
        previous = read[index - 1] if index else ""
        following = read[index + 1] if index + 1 < len(read) else ""
        english = None
        if _counted_abroad(read, index):  # (the first word too: "deux pas to the west")
            english = lx.FOREIGN_WORDS[word]
            counted.add(index)
        elif index and word in _COLORS_ABROAD and following in _NAMED_AFTER_A_COLOR:
            english = _COLORS_ABROAD[word]
        elif word in _BLOCKS_ABROAD and previous in lx.DETERMINERS:
            english = _BLOCKS_ABROAD[word]
        elif word in _ANY_BLOCK_ABROAD and previous in lx.DETERMINERS and following in _A_COLOR:
            english = _ANY_BLOCK_ABROAD[word]  # "the sac vert" ("sac" is English too)
        elif (
            index
            and word in ways
            and (previous in _BEFORE_A_WAY or previous.isdigit() or following.isdigit())
        ):
            english = ways[word]
        elif word in _STEPS_ABROAD and word != "steps" and index - 1 in counted:
            english = "steps"
        if english is not None:
            corrections = [*corrections, Correction(word, english)]
            read[index] = english
            if english in _GLOSSED and following == english:
                glossed.add(index + 1)  # "go to sul (south) three times": glossed by the learner
    return [w for i, w in enumerate(read) if i not in glossed], corrections


#: the English ways a learner glosses a foreign way with
_GLOSSED = frozenset(_WAYS_ABROAD_IN_COMPANY.values())
#: the steps after a foreign count: "deux pas to the west" (French's "pas" is steps there)
_STEPS_ABROAD = frozenset({"pas", "passi", "pasos", "passos", "schritte", "stappen", "steps"})


def _counted_abroad(words: Sequence[str], index: int) -> bool:
    """Whether ``words[index]`` is a foreign count before foreign steps: "deux pas", "drei
    Schritte" (not "dos steps": "dos" is English too)."""
    english = lx.FOREIGN_WORDS.get(words[index], "")
    following = words[index + 1] if index + 1 < len(words) else ""
    return english.isdigit() and following in _STEPS_ABROAD and following != "steps"


def _in_todays_english(tokens: Sequence[str]) -> tuple[list[str], list[Correction]]:
    """``tokens`` with the words of older English put in today's, those of regional English
    in the standard's (:data:`~draggn.language.lexicon.REGIONAL_ENGLISH`), and that reported."""
    older = any(word in lx.OLDER_ENGLISH for word in tokens)
    text = " ".join(tokens)
    if "de" in tokens and not _is_foreign(tokens):
        text = _DE.sub("the ", _BY_DE.sub("to the ", text))
    if not older and not any(word in lx.REGIONAL_ENGLISH for word in tokens):
        read = text.split()
        return read, [] if read == list(tokens) else [Correction(" ".join(tokens), text)]
    if older:
        text = _GO_THYSELF.sub("go", text)
        text = re.sub(r"\bthou art\b", "you are", text)
        text = _VERB_THOU.sub("", text)
    todays = _TODAYS_WORDS if older else _TODAYS_WORDS | lx.REGIONAL_IN_COMPANY
    read = " ".join(todays.get(word, word) for word in text.split()).split()
    while read and read[0] in (",", "."):  # "och , go ...": the mark after a call goes too
        read.pop(0)
    return read, [Correction(" ".join(tokens), " ".join(read))]


_TODAYS_WORDS = {**lx.OLDER_ENGLISH, **lx.REGIONAL_ENGLISH}


def _is_foreign(tokens: Sequence[str]) -> bool:
    foreign = [
        word
        for word in tokens
        if word in lx.FOREIGN_NAMES
        or (word in lx.FOREIGN_WORDS and english_count(word) < RARE_IN_ENGLISH)
    ]
    return len(foreign) >= FOREIGN_ENOUGH
