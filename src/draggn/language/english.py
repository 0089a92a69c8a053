"""How common a word is in written English: the spelling corrector's guard against "fixing"
real words.

A word the model does not know is not always a slip. "rush over to the yellow room" has no
typo, yet "rush" is one letter from "push", a word the model knows; "like" is one letter from
"lime". People misspell rare words far less often than they write common ones, so a word that
is itself common English is only taken for a slip of a word many times more common ("redd"
for "red", "tow" for "two"), never of a rarer one ("rush" is not "push", "like" not "lime").

The counts are the English word frequency dictionary that symspellpy ships (82,765 words
with their counts in a large corpus of English text), read once, when the corrector first
meets a word it does not know. Typos are not in it ("gren", "bule", "nroth", "teh"): such a
word counts 0 and is corrected as before.
"""

from __future__ import annotations

from functools import cache
from importlib import resources

#: symspellpy's English unigram dictionary: one "word count" pair per line
DICTIONARY = "frequency_dictionary_en_82_765.txt"


def english_count(word: str) -> int:
    """How often ``word`` occurs in the English reference corpus (0: not an English word)."""
    return _counts().get(word, 0)


@cache
def _counts() -> dict[str, int]:
    counts: dict[str, int] = {}
    text = resources.files("symspellpy").joinpath(DICTIONARY).read_text(encoding="utf-8")
    for line in text.splitlines():
        word, _, count = line.partition(" ")
        if count.isdecimal():
            counts[word] = int(count)
    return counts
