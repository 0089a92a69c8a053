"""Layout files: every validation error names its object and field; JSON round-trips exactly."""

from __future__ import annotations

import copy
import json
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from draggn.constants import Action, Color, Direction, DoorLock, Shape
from draggn.errors import LayoutError
from draggn.world import (
    State,
    classic_state,
    load_world,
    save_world,
    world_from_dict,
    world_to_dict,
)

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "layouts"


def valid() -> dict[str, Any]:
    """A hand-written valid world: the classic rooms plus a second, yellow block."""
    return {
        "name": "test",
        "rooms": [
            {"name": "room0", "top": 4, "left": 0, "bottom": 0, "right": 8, "color": "red"},
            {"name": "room1", "top": 8, "left": 0, "bottom": 4, "right": 4, "color": "green"},
            {"name": "room2", "top": 8, "left": 4, "bottom": 4, "right": 8, "color": "blue"},
        ],
        "doors": [
            {"name": "door0", "top": 4, "left": 6, "bottom": 4, "right": 6},
            {"name": "door1", "top": 4, "left": 2, "bottom": 4, "right": 2},
        ],
        "agent": {"x": 6, "y": 6, "direction": "south"},
        "blocks": [
            {"name": "block0", "x": 2, "y": 2, "color": "red", "shape": "basket"},
            {"name": "block1", "x": 2, "y": 6, "color": "yellow", "shape": "chair"},
        ],
    }


def test_valid_dict_builds_the_described_state() -> None:
    state = world_from_dict(valid())
    assert (state.layout.width, state.layout.height) == (9, 9)  # bounding box of the rooms
    assert state.layout.rooms[1].color is Color.GREEN
    assert state.agent.cell == (6, 6) and state.agent.direction is Direction.SOUTH
    assert state.block("block1").shape is Shape.CHAIR
    assert state.locks == ()


Mutation = Callable[[dict[str, Any]], None]


def _set(path: tuple[Any, ...], value: Any) -> Mutation:
    def mutate(d: dict[str, Any]) -> None:
        target: Any = d
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = value

    return mutate


def _delete(path: tuple[Any, ...]) -> Mutation:
    def mutate(d: dict[str, Any]) -> None:
        target: Any = d
        for key in path[:-1]:
            target = target[key]
        del target[path[-1]]

    return mutate


def _append(key: str, item: dict[str, Any]) -> Mutation:
    return lambda d: d[key].append(item)


BROKEN: list[tuple[str, Mutation, list[str]]] = [
    (
        "unknown room colour",
        _set(("rooms", 1, "color"), "purple"),
        ["rooms[1] 'room1'", 'field "color"', 'unknown colour "purple"', "allowed: blue, green"],
    ),
    (
        "unknown block colour",
        _set(("blocks", 0, "color"), "black"),
        ["blocks[0] 'block0'", 'field "color"', '"black"'],
    ),
    (
        "unknown shape",
        _set(("blocks", 1, "shape"), "table"),
        ["blocks[1] 'block1'", 'field "shape"', 'unknown shape "table"', "basket"],
    ),
    (
        "unknown direction",
        _set(("agent", "direction"), "up"),
        ["agent", 'field "direction"', '"up"', "north"],
    ),
    (
        "overlapping rooms",
        _append(
            "rooms",
            {"name": "room3", "top": 3, "left": 1, "bottom": 1, "right": 3, "color": "yellow"},
        ),
        ["rooms[3] 'room3'", "room0", "overlaps"],
    ),
    (
        "wall through another room",
        _append(
            "rooms",
            {"name": "room3", "top": 5, "left": 1, "bottom": 3, "right": 3, "color": "yellow"},
        ),
        ["rooms[3] 'room3'", "wall runs through room0's interior at (1, 3)"],
    ),
    (
        "door that pierces no wall",
        _set(("doors", 0), {"name": "door0", "top": 2, "left": 6, "bottom": 2, "right": 6}),
        ["doors[0] 'door0'", "pierces no wall"],
    ),
    (
        "overlapping doors",
        _append("doors", {"name": "door2", "top": 4, "left": 6, "bottom": 4, "right": 7}),
        ["doors[2] 'door2'", "overlaps door0"],
    ),
    (
        "agent in a wall",
        _set(("agent", "x"), 8),
        ["agent", "(8, 6)", "wall"],
    ),
    (
        "block in a wall",
        _set(("blocks", 0, "y"), 0),
        ["blocks[0] 'block0'", "(2, 0)", "wall"],
    ),
    (
        "block outside the grid",
        _set(("blocks", 1, "x"), 12),
        ["blocks[1] 'block1'", "(12, 6)", "outside the 9 x 9 grid"],
    ),
    (
        "agent outside the grid",
        _set(("agent", "y"), -1),
        ["agent", "outside"],
    ),
    (
        "room outside a given grid",
        _set(("width",), 7),
        ["rooms[0] 'room0'", "outside the 7 x 9 grid"],
    ),
    (
        "two blocks in one cell",
        _set(("blocks", 1, "y"), 2),
        ["blocks[1] 'block1'", "(2, 2)", "already taken by blocks[0] 'block0'"],
    ),
    (
        "block on the agent",
        _set(("blocks", 0), {"name": "block0", "x": 6, "y": 6, "color": "red", "shape": "bag"}),
        ["blocks[0] 'block0'", "(6, 6)", "agent"],
    ),
    (
        "duplicate block names",
        _set(("blocks", 1, "name"), "block0"),
        ["blocks[1] 'block0'", "duplicate name", "blocks[0]"],
    ),
    (
        "room named like a door",
        _set(("rooms", 2, "name"), "door0"),
        ["doors[0] 'door0'", "duplicate name", "rooms[2]"],
    ),
    (
        "missing room field",
        _delete(("rooms", 0, "right")),
        ["rooms[0] 'room0'", 'field "right": missing'],
    ),
    (
        "missing block name",
        _delete(("blocks", 1, "name")),
        ["blocks[1]", 'field "name": missing'],
    ),
    (
        "missing agent",
        _delete(("agent",)),
        ['field "agent": missing'],
    ),
    (
        "missing rooms",
        _delete(("rooms",)),
        ['field "rooms": missing'],
    ),
    (
        "mistyped coordinate",
        _set(("blocks", 0, "x"), "2"),
        ["blocks[0] 'block0'", 'field "x"', "expected an integer", 'a string ("2")'],
    ),
    (
        "boolean coordinate",
        _set(("agent", "y"), True),
        ["agent", 'field "y"', "expected an integer", "boolean"],
    ),
    (
        "float bound",
        _set(("doors", 1, "top"), 4.0),
        ["doors[1] 'door1'", 'field "top"', "expected an integer"],
    ),
    (
        "rooms not an array",
        _set(("rooms",), {"room0": {}}),
        ['field "rooms"', "expected an array", "an object"],
    ),
    (
        "room not an object",
        _set(("rooms", 2), "room2"),
        ["rooms[2]", "expected an object"],
    ),
    (
        "misspelt field",
        _set(("rooms", 0, "colour"), "red"),
        ["rooms[0] 'room0'", 'unknown field "colour"', "allowed: name, top"],
    ),
    (
        "unknown top-level field",
        _set(("robots",), []),
        ['unknown field "robots"'],
    ),
    (
        "upside-down room",
        _set(("rooms", 1, "bottom"), 9),
        ["rooms[1] 'room1'", 'field "top"', "below"],
    ),
    (
        "room without interior",
        _append(
            "rooms",
            {"name": "room3", "top": 10, "left": 0, "bottom": 9, "right": 4, "color": "red"},
        ),
        ["rooms[3] 'room3'", "interior"],
    ),
    (
        "name with a space",
        _set(("blocks", 0, "name"), "red basket"),
        ['field "name"', "one word"],
    ),
    (
        "empty layout name",
        _set(("name",), ""),
        ['field "name"', "empty"],
    ),
    (
        "non-boolean lockable_doors",
        _set(("lockable_doors",), "yes"),
        ['field "lockable_doors"', "true or false"],
    ),
    (
        "door_locks without lockable doors",
        _set(("door_locks",), {"door0": "locked"}),
        ['"door_locks"', "lockable_doors"],
    ),
    (
        "zero width",
        _set(("width",), 0),
        ['field "width"', "at least 1"],
    ),
    (
        "null width",
        _set(("width",), None),
        ['field "width"', "expected an integer, got null"],
    ),
    (
        "direction as a number",
        _set(("agent", "direction"), 0),
        ["agent", 'field "direction"', "a number (0)", "allowed: north, south, east, west"],
    ),
    (
        "unknown lock state",
        lambda d: d.update(lockable_doors=True, door_locks={"door1": "ajar"}),
        ["field \"door_locks\": door 'door1'", 'unknown lock state "ajar"', "allowed: unknown"],
    ),
    (
        "agent not an object",
        _set(("agent",), None),
        ["agent: expected an object, got null"],
    ),
]


@pytest.mark.parametrize(
    ("mutate", "expected"), [b[1:] for b in BROKEN], ids=[b[0] for b in BROKEN]
)
def test_broken_variant_is_rejected_with_a_precise_message(
    mutate: Mutation, expected: list[str]
) -> None:
    broken = copy.deepcopy(valid())
    mutate(broken)
    with pytest.raises(LayoutError) as caught:
        world_from_dict(broken, source="layout.json")
    message = str(caught.value)
    assert message.startswith("layout.json: "), message
    assert "\n" not in message
    for part in expected:
        assert part in message, f"{part!r} not in {message!r}"


def test_unknown_door_lock_names_the_door() -> None:
    d = valid() | {"lockable_doors": True, "door_locks": {"door9": "locked"}}
    with pytest.raises(LayoutError, match=r"door 'door9': no such door; doors: door0, door1"):
        world_from_dict(d)


def test_lock_states_are_read_in_any_case() -> None:
    d = valid() | {"lockable_doors": True, "door_locks": {"door1": "Locked"}}
    assert world_from_dict(d).locks == (DoorLock.UNKNOWN, DoorLock.LOCKED)


def test_non_object_world_is_rejected() -> None:
    with pytest.raises(LayoutError, match=r"must be a JSON object, got an array"):
        world_from_dict([1, 2])


def test_rooms_sharing_a_wall_are_valid() -> None:
    # room1 and room2 share the wall x = 4; both share y = 4 with room0.
    assert len(world_from_dict(valid()).layout.rooms) == 3


def test_world_without_rooms_needs_a_size() -> None:
    d = {"name": "open", "rooms": [], "agent": {"x": 0, "y": 0, "direction": "north"}}
    with pytest.raises(LayoutError, match=r'field "width": required'):
        world_from_dict(d)
    state = world_from_dict(d | {"width": 3, "height": 2})
    assert state.step(Action.NORTH).agent.cell == (0, 1)


def test_invalid_json_reports_line_and_column(tmp_path: Path) -> None:
    path = tmp_path / "broken.json"
    path.write_text('{\n  "name": "x",\n  "rooms": [,]\n}\n', encoding="utf-8")
    with pytest.raises(LayoutError, match=r"broken\.json: invalid JSON at line 3, column 13"):
        load_world(path)


def test_missing_file_mentions_the_builtin_layouts(tmp_path: Path) -> None:
    with pytest.raises(LayoutError, match=r"no such layout file.*'classic'"):
        load_world(tmp_path / "nope.json")


def test_errors_from_a_file_name_the_file(tmp_path: Path) -> None:
    d = valid()
    d["rooms"][1]["color"] = "purple"
    path = tmp_path / "layout.json"
    path.write_text(json.dumps(d), encoding="utf-8")
    with pytest.raises(LayoutError) as caught:
        load_world(path)
    assert str(caught.value).startswith(f"{path}: rooms[1] 'room1': field \"color\"")


def test_classic_builtin_is_the_classic_state() -> None:
    state = load_world("classic")
    assert state == classic_state() and state.layout == classic_state().layout


def _same_world(a: State, b: State) -> bool:
    return a == b and a.layout == b.layout and a.layout.name == b.layout.name


def test_dict_round_trip_is_exact() -> None:
    canonical = world_to_dict(world_from_dict(valid()))
    assert world_to_dict(world_from_dict(canonical)) == canonical
    assert canonical["width"] == 9 and canonical["height"] == 9


def test_save_and_load_round_trip(tmp_path: Path) -> None:
    state = world_from_dict(valid())
    path = save_world(state, tmp_path / "world.json")
    assert _same_world(load_world(path), state)
    assert json.loads(path.read_text(encoding="utf-8")) == world_to_dict(state)
    assert [p.name for p in tmp_path.iterdir()] == ["world.json"]  # no temp file left behind


def test_save_replaces_an_existing_file_atomically(tmp_path: Path) -> None:
    path = tmp_path / "world.json"
    save_world(classic_state(), path)
    inode_before = os.stat(path).st_ino
    save_world(world_from_dict(valid()), path)
    assert load_world(path).block("block1").color is Color.YELLOW
    assert os.stat(path).st_ino != inode_before  # a new file was renamed over the old one


def test_lock_states_round_trip(tmp_path: Path) -> None:
    d = valid() | {"lockable_doors": True, "door_locks": {"door1": "locked"}}
    state = world_from_dict(d)
    assert state.locks == (DoorLock.UNKNOWN, DoorLock.LOCKED)
    assert _same_world(load_world(save_world(state, tmp_path / "w.json")), state)
    fresh = world_from_dict(valid() | {"lockable_doors": True})
    assert fresh.locks == (DoorLock.UNKNOWN, DoorLock.UNKNOWN)
    assert "door_locks" not in world_to_dict(fresh)


def test_custom_agent_name_round_trips() -> None:
    d = valid()
    d["agent"]["name"] = "robot"
    state = world_from_dict(d)
    assert state.agent.name == "robot"
    assert world_to_dict(state)["agent"]["name"] == "robot"


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.json")), ids=lambda p: p.name)
def test_example_layouts_load_and_are_saved_canonically(path: Path) -> None:
    state = load_world(path)
    assert json.loads(path.read_text(encoding="utf-8")) == world_to_dict(state)


def test_classic_example_file_is_the_builtin() -> None:
    assert _same_world(load_world(EXAMPLES / "classic.json"), classic_state())


def test_rich_example_has_several_rooms_colours_and_shapes() -> None:
    state = load_world(EXAMPLES / "five_rooms.json")
    assert len(state.layout.rooms) >= 4
    assert len({b.color for b in state.blocks}) >= 3
    assert len({b.shape for b in state.blocks}) == len(Shape)
