"""Hypothesis strategies for hostile and clumsy input: JSON of any shape, layouts that are
almost right, text with every kind of character."""

from __future__ import annotations

import copy
import json
from typing import Any

from hypothesis import strategies as st

from draggn.world import classic_state
from draggn.world.four_rooms import four_rooms_state
from draggn.world.io import world_to_dict

#: characters people and attackers send: controls, bidi overrides, combining marks, emoji
ODD_CHARACTERS = "\x00\x07\x1b\x7f\x85\x9b\u202e\u2066\u200b\ufeff\udcff\u0301\U0001f600\n\t\r"

odd_text = st.text(
    alphabet=st.one_of(st.characters(), st.sampled_from(ODD_CHARACTERS)), max_size=80
)

#: scalars JSON can hold, and a few it cannot in Python's hands (huge ints, -0.0)
json_scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**20), 10**20),
    st.sampled_from([0, 1, -1, 8, 9, 100, 101, 10_000, 2**31, 2**63, 10**12]),
    st.floats(allow_nan=False, allow_infinity=False),
    odd_text,
)

json_values = st.recursive(
    json_scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=5), st.dictionaries(odd_text, inner, max_size=5)
    ),
    max_leaves=20,
)


def _base_worlds() -> list[dict[str, Any]]:
    return [world_to_dict(classic_state()), world_to_dict(four_rooms_state())]


BASES = _base_worlds()

#: where a mutation lands in a layout document
PATHS: list[tuple[Any, ...]] = [
    ("name",), ("width",), ("height",), ("agent",), ("agent", "x"), ("agent", "y"),
    ("agent", "direction"), ("agent", "name"), ("rooms",), ("rooms", 0), ("rooms", 0, "top"),
    ("rooms", 0, "right"), ("rooms", 1, "color"), ("rooms", 0, "name"), ("doors",),
    ("doors", 0), ("doors", 0, "left"), ("doors", 0, "bottom"), ("blocks",), ("blocks", 0),
    ("blocks", 0, "x"), ("blocks", 0, "shape"), ("blocks", 0, "color"), ("blocks", 0, "name"),
    ("lockable_doors",), ("door_locks",), ("unknown_field",),
]  # fmt: skip


def _set(document: Any, path: tuple[Any, ...], value: Any) -> None:
    """Set ``path`` in ``document`` to ``value`` where the path exists (else do nothing)."""
    target = document
    for step in path[:-1]:
        try:
            target = target[step]
        except (KeyError, IndexError, TypeError):
            return
    last = path[-1]
    in_list = isinstance(target, list) and isinstance(last, int) and last < len(target)
    if isinstance(target, dict) or in_list:
        target[last] = value


def _delete(document: Any, path: tuple[Any, ...]) -> None:
    target = document
    for step in path[:-1]:
        try:
            target = target[step]
        except (KeyError, IndexError, TypeError):
            return
    if isinstance(target, dict):
        target.pop(path[-1], None)
    elif isinstance(target, list) and isinstance(path[-1], int) and path[-1] < len(target):
        del target[path[-1]]


@st.composite
def layout_documents(draw: st.DrawFn) -> Any:
    """A built-in world's document after a few mutations: values replaced by any JSON,
    fields deleted, lists of objects copied many times over, sizes made huge."""
    document = copy.deepcopy(draw(st.sampled_from(BASES)))
    for _ in range(draw(st.integers(0, 4))):
        path = draw(st.sampled_from(PATHS))
        action = draw(st.sampled_from(["set", "delete", "repeat", "grow"]))
        if action == "set":
            _set(document, path, draw(json_values))
        elif action == "delete":
            _delete(document, path)
        elif action == "repeat":
            key = draw(st.sampled_from(["rooms", "doors", "blocks"]))
            items = document.get(key) if isinstance(document, dict) else None
            if isinstance(items, list) and items:
                document[key] = items * draw(st.sampled_from([2, 50, 250]))
        else:
            size = draw(st.sampled_from([10, 99, 100, 101, 1000, 10**6, 10**12]))
            _set(
                document,
                draw(st.sampled_from([("width",), ("height",), ("rooms", 0, "top")])),
                size,
            )
    return document


@st.composite
def layout_texts(draw: st.DrawFn) -> str:
    """Layout JSON as text: a mutated document, cut short, nested deep, keys repeated."""
    text = json.dumps(draw(layout_documents()))
    form = draw(st.sampled_from(["whole", "cut", "deep", "repeat", "garbage"]))
    if form == "cut":
        return text[: draw(st.integers(0, len(text)))]
    if form == "deep":
        depth = draw(st.integers(10, 5000))
        return "[" * depth + text + "]" * draw(st.integers(0, depth))
    if form == "repeat":
        return text[:-1] + ', "name": "again", "name": "twice"}'
    if form == "garbage":
        return draw(odd_text)
    return text


WORDS = (
    "go walk take bring put push the a to into room red green blue yellow basket chair "
    "north south east west up down left right three 3 twenty 100 steps step and then but "
    "avoid through first after never it there back"
)
command_words = st.sampled_from(WORDS.split())

#: commands: word salad from the commands' words, or any text at all
commands = st.one_of(
    st.lists(command_words, min_size=0, max_size=25).map(" ".join),
    odd_text,
    st.text(max_size=10).map(lambda t: t * 40),
)
