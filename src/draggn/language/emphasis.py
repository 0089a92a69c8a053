"""A way or a room shouted again for emphasis, which asks for nothing more.

An impatient user says again what they want, louder: "go west. no, east. EAST!!", "EAST!!!
go EAST", "red room. no wait, green. GREEN.". Read word for word, the shout is one more
step east, or a second goal. But "left. left." typed calmly is two steps, so only a *shout*
is an echo: a short sentence in capitals where the rest of the command is not (someone who
types everything in capitals shouts nothing), or one ended by two or more "!" or "?". A
shouted sentence whose words all appear in the sentence next to it, and that names a way or
a colour, says that sentence again: it goes. This is read from the text as typed, before
case and the runs of marks are normalised away (:func:`draggn.language.normalize.
normalize_text` calls it first).
"""

from __future__ import annotations

import re

from draggn.language import lexicon as lx

#: a sentence and the marks that end it ("EAST!!!", "no, east.")
_SENTENCE = re.compile(r"[^.!?]+[.!?]*")
#: two or more "!" or "?" in the marks that end a sentence
_LOUD_END = re.compile(r"[!?][!?.]*[!?]")
#: the longest shout read as an echo, in words
_MOST_SHOUTED_WORDS = 3
#: the words that name what a shout may say again: ways and colours
_NAMING = frozenset(lx.HEADING) | frozenset(lx.COLOR_NAMES)


def without_shouted_echoes(text: str) -> str:
    """``text`` without the shouted sentences that only say again the sentence next to
    them (see the module docs); as it is where there are none."""
    sentences = _SENTENCE.findall(text)
    if len(sentences) < 2:  # (most commands: nothing to compare)
        return text
    mixed_case = any(c.islower() for c in text)
    words = [_words(s) for s in sentences]
    kept: list[int] = []
    for i, sentence in enumerate(sentences):
        shouted = _shouted(sentence, mixed_case) and 0 < len(words[i]) <= _MOST_SHOUTED_WORDS
        said = set(words[i])
        if shouted and _NAMING & said and _said_beside(said, i, words, kept):
            continue
        kept.append(i)
    if len(kept) == len(sentences):
        return text
    return " ".join(sentences[i].strip() for i in kept)


def _words(sentence: str) -> list[str]:
    return re.findall(r"[a-z']+", sentence.lower())


def _shouted(sentence: str, mixed_case: bool) -> bool:
    """Whether ``sentence`` is shouted: in capitals in a text that has small letters, or
    ended with two or more "!" or "?"."""
    letters = [c for c in sentence if c.isalpha()]
    in_capitals = mixed_case and bool(letters) and all(c.isupper() for c in letters)
    return in_capitals or bool(_LOUD_END.search(sentence))


#: the words that open a sentence setting something aside ("Not green."), which a shout
#: after it does not say again
_SETTING_ASIDE_OPENINGS = (["not"], ["never"])


def _said_beside(said: set[str], index: int, words: list[list[str]], kept: list[int]) -> bool:
    """Whether the words ``said`` are all in the sentence kept before ``index`` (past any
    that set something aside: "Magenta room. Not green. MAGENTA.") or in the one just after
    it (which, shorter or shouted too, is read on its own turn)."""
    before_index = index - 1
    while before_index in kept and words[before_index][:1] in _SETTING_ASIDE_OPENINGS:
        before_index -= 1  # (a sentence dropped, a shout, ends the looking back)
    before = set(words[before_index]) if before_index in kept else set()
    after = set(words[index + 1]) if index + 1 < len(words) else set()
    return (bool(before) and said <= before) or (len(after) > len(said) and said <= after)
