"""The worlds the page offers: built-ins, the example layout files, seeded random worlds,
and pasted layout JSON (read and validated exactly as the CLI reads a layout file).

:data:`LayoutSpec` is a request's ``layout``: the OpenAPI schema says it is a name or a
:class:`~draggn.world.io.LayoutDocument`, while the request itself keeps the object as sent, so
that :func:`resolve_world` checks it with :func:`~draggn.world.io.world_from_dict` and a bad
layout gets the CLI's message (``request layout: rooms[1] 'room1': field "color": ...``), not a
second wording of the same mistake.
"""

from __future__ import annotations

import json
import random
import re
from importlib.resources import files
from importlib.resources.abc import Traversable
from typing import Annotated, Any

from pydantic import PlainValidator
from pydantic_core import PydanticCustomError

from draggn.errors import DraggnError, LayoutError
from draggn.fileio import parse_json
from draggn.world.generate import random_world
from draggn.world.io import (
    BUILTIN_WORLDS,
    MAX_LAYOUT_BYTES,
    LayoutDocument,
    load_world,
    world_from_dict,
)
from draggn.world.state import State

#: the example layouts, installed with the package (``examples/layouts`` of a source checkout
#: links to the same directory)
EXAMPLES_DIR: Traversable = files("draggn.world").joinpath("examples")
#: ``random:SEED`` or ``random:SEED:ROOMS:BLOCKS``
RANDOM = re.compile(r"random:(\d{1,9})(?::(\d{1,2}):(\d{1,2}))?")
RANDOM_ROOMS = (1, 8)
RANDOM_BLOCKS = (0, 6)
DEFAULT_RANDOM = (3, 1)  # rooms, blocks
EXAMPLE_NAME = re.compile(r"[A-Za-z0-9_-]{1,64}")


def _name_or_document(value: Any) -> str | dict[str, Any]:
    """A layout as sent: its checks are :func:`resolve_world`'s, which are the CLI's."""
    if isinstance(value, str | dict):
        return value
    raise PydanticCustomError(
        "layout_type",
        "expected a layout name (a string) or a layout document (an object)",
    )


#: a request's layout: a name (built-in, ``example:NAME``, ``random:SEED``) or a document
LayoutSpec = Annotated[
    str | dict[str, Any],
    PlainValidator(_name_or_document, json_schema_input_type=str | LayoutDocument),
]


def example_layouts(directory: Traversable | None) -> dict[str, Traversable]:
    """The ``*.json`` files of ``directory`` by name (``five_rooms``), sorted."""
    if directory is None or not directory.is_dir():
        return {}
    found = {
        entry.name.removesuffix(".json"): entry
        for entry in directory.iterdir()
        if entry.name.endswith(".json") and entry.is_file()
    }
    return {name: found[name] for name in sorted(found) if EXAMPLE_NAME.fullmatch(name)}


def load_example(entry: Traversable) -> State:
    """An example layout, read from the package as ``draggn`` reads a layout file."""
    return world_from_text(entry.read_text(encoding="utf-8"), source=entry.name)


def layout_listing(directory: Traversable | None) -> dict[str, Any]:
    """What ``GET /api/layouts`` answers: the names a request's ``layout`` may take."""
    examples: list[dict[str, Any]] = []
    for name, path in example_layouts(directory).items():
        try:
            state = load_example(path)
        except DraggnError as error:  # listed, with why it cannot be used
            examples.append({"id": f"example:{name}", "file": path.name, "error": str(error)})
            continue
        examples.append(
            {
                "id": f"example:{name}",
                "file": path.name,
                "rooms": [room.color.value for room in state.layout.rooms],
                "blocks": len(state.blocks),
                "size": [state.layout.width, state.layout.height],
            }
        )
    return {
        "builtin": list(BUILTIN_WORLDS),
        "examples": examples,
        "random": {
            "form": "random:SEED or random:SEED:ROOMS:BLOCKS",
            "rooms": list(RANDOM_ROOMS),
            "blocks": list(RANDOM_BLOCKS),
            "default": {"rooms": DEFAULT_RANDOM[0], "blocks": DEFAULT_RANDOM[1]},
        },
    }


def resolve_world(layout: str | dict[str, Any], directory: Traversable | None) -> State:
    """A world from a request's ``layout``: a built-in name, ``example:NAME``,
    ``random:SEED[:ROOMS:BLOCKS]`` or a layout document (no file paths from the network)."""
    if isinstance(layout, dict):
        return world_from_dict(layout, source="request layout")
    if layout in BUILTIN_WORLDS:
        return load_world(layout)
    if layout.startswith("example:"):
        examples = example_layouts(directory)
        name = layout.removeprefix("example:")
        if name not in examples:
            known = ", ".join(f"example:{n}" for n in examples) or "none here"
            raise DraggnError(f"unknown example layout {layout!r} (there are: {known})")
        return load_example(examples[name])
    match = RANDOM.fullmatch(layout)
    if match:
        seed = int(match.group(1))
        rooms = int(match.group(2)) if match.group(2) else DEFAULT_RANDOM[0]
        blocks = int(match.group(3)) if match.group(3) else DEFAULT_RANDOM[1]
        if not RANDOM_ROOMS[0] <= rooms <= RANDOM_ROOMS[1]:
            raise DraggnError(f"a random world has {RANDOM_ROOMS[0]} to {RANDOM_ROOMS[1]} rooms")
        if not RANDOM_BLOCKS[0] <= blocks <= RANDOM_BLOCKS[1]:
            raise DraggnError(f"a random world has {RANDOM_BLOCKS[0]} to {RANDOM_BLOCKS[1]} blocks")
        return random_world(random.Random(seed), rooms, blocks)
    names = " or ".join(repr(name) for name in BUILTIN_WORLDS)
    raise DraggnError(
        f"unknown built-in layout {layout!r}; send {names}, 'example:NAME', "
        "'random:SEED' or a layout JSON"
    )


def world_from_text(text: str, source: str = "pasted layout") -> State:
    """A layout JSON's text read as ``draggn`` reads a layout file, with the same messages."""
    if len(text.encode("utf-8")) > MAX_LAYOUT_BYTES:
        raise LayoutError(f"{source}: larger than {MAX_LAYOUT_BYTES} bytes")
    try:
        data = parse_json(text)
    except json.JSONDecodeError as error:
        raise LayoutError(
            f"{source}: invalid JSON at line {error.lineno}, column {error.colno}: {error.msg}"
        ) from None
    return world_from_dict(data, source=source)
