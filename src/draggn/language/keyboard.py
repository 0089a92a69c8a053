"""Which keys sit beside which on a QWERTY keyboard: where a slip of the finger comes from.

A finger that lands one key off types the key beside the one it meant: "wast" for "east"
(w is beside e), "eest" for "west". The noise the synthetic corpus and the robustness
benchmark add types such slips (:func:`draggn.language.noise.typo`), and the spelling
corrector reads them back (:mod:`draggn.language.spelling`): a word one edit from two
keywords, "eest" from "east" and from "west", is the one it is a neighbouring key from.
The map is the one the noise has always typed: the keys beside a key on its row, and for
"a" the "q" above it; other keys above or below are rarer slips.
"""

from __future__ import annotations

#: each letter's neighbours on a QWERTY keyboard, mostly on its row
NEIGHBOURS: dict[str, str] = {
    "a": "qs", "b": "vn", "c": "xv", "d": "sf", "e": "wr", "f": "dg", "g": "fh", "h": "gj",
    "i": "uo", "j": "hk", "k": "jl", "l": "k", "m": "n", "n": "bm", "o": "ip", "p": "o",
    "q": "w", "r": "et", "s": "ad", "t": "ry", "u": "yi", "v": "cb", "w": "qe", "x": "zc",
    "y": "tu", "z": "x",
}  # fmt: skip


def neighbouring_key_slip(typed: str, word: str) -> bool:
    """Whether ``typed`` is ``word`` with one letter typed as a key beside it ("wast" for
    "east"), or with a key beside one of its letters, or that letter again, pressed as well
    ("wesdt", "weest" for "west")."""
    if len(typed) == len(word):
        changed = [i for i, (a, b) in enumerate(zip(typed, word, strict=True)) if a != b]
        return len(changed) == 1 and typed[changed[0]] in NEIGHBOURS.get(word[changed[0]], "")
    if len(typed) != len(word) + 1:
        return False
    for extra in range(len(typed)):
        if typed[:extra] + typed[extra + 1 :] == word:
            beside = typed[extra - 1 : extra] + typed[extra + 1 : extra + 2]
            key = typed[extra]
            if any(key == letter or key in NEIGHBOURS.get(letter, "") for letter in beside):
                return True
    return False
