"""Pieces of the readers' rewritten text, shared by the modules that rewrite it.

The readers (:mod:`draggn.language.rephrasing` and the modules it calls) match the normalised
command with regular expressions: rooms by colour, blocks by their words, the two clause
marks normalisation keeps. The pieces are written here once, from the one lexicon, so that
"a block" means the same words wherever a pattern says it.
"""

from __future__ import annotations

import re

from draggn.language import lexicon as lx
from draggn.language.normalize import phrase_alternation

#: the clause marks normalised text keeps (see :mod:`draggn.language.normalize`)
READ_MARKS = frozenset({",", "."})
#: what opens a clause of its own in a route ("go up 2 , then left 1")
CLAUSE_OPENERS = READ_MARKS | {"then", "and"}

#: any colour word, as a regular alternation
COLORS = phrase_alternation(lx.COLOR_NAMES)

#: a room by its colour, with "the" and "room" or without: "the red room", "red"
SOME_ROOM = rf"(?:the )?(?:{COLORS})(?: room)?"

#: any word that names a block ("chair", "basket", "object", "one"), as an alternation
OBJECTS = phrase_alternation(lx.BLOCK_WORDS)

#: a block's word anywhere in a text ("... chair ...")
NAMES_A_BLOCK = re.compile(rf"\b(?:{OBJECTS})\b")

#: a block named, or said again: "the chair", "the yellow chair", "it", "backpack"
A_BLOCK = rf"(?:(?:the |that |this )?(?:[a-z]+ )?(?:{OBJECTS})|it|them|that)"
