"""Layout files: Cleanup World as JSON, validated so that every mistake names its object.

A world file is one JSON object::

    {"name": "classic", "width": 9, "height": 9,
     "rooms": [{"name": "room0", "top": 4, "left": 0, "bottom": 0, "right": 8, "color": "red"}],
     "doors": [{"name": "door0", "top": 4, "left": 6, "bottom": 4, "right": 6}],
     "agent": {"x": 6, "y": 6, "direction": "south"},
     "blocks": [{"name": "block0", "x": 2, "y": 2, "color": "red", "shape": "basket"}]}

``width``/``height`` default to the bounding box of the rooms. ``lockable_doors: true``
starts every door's lock unknown (BURLAP's lockable doors); ``door_locks`` (door name to
``"unknown"``/``"unlocked"``/``"locked"``) records locks already resolved, so a mid-episode
state round-trips too. Unknown fields are errors rather than silently ignored, so a typo
(``"colour"``) cannot turn into a default.

Every problem raises :class:`~draggn.errors.LayoutError` whose message starts with the source
(file name or ``<dict>``) and the offending object, e.g.
``layout.json: rooms[1] 'room1': field "color": unknown colour "purple"; allowed: ...``.

Size limits hold before any work: a layout of more than :data:`MAX_CELLS` grid cells or more
than :data:`MAX_OBJECTS` rooms, doors and blocks together is refused from its numbers alone,
before a single per-cell structure (cell lists, wall sets, compiled grids) is built, so a
400-byte file cannot ask for ten billion cells. The region checks are arithmetic on the
rectangles' bounds for the same reason. Callers that need bigger worlds pass their own
:class:`LayoutLimits` (the CLI's ``--max-cells``/``--max-objects``).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from draggn.constants import Color, Direction, DoorLock, Shape
from draggn.errors import LayoutError
from draggn.fileio import parse_json, read_text_bounded, write_text_atomic
from draggn.world.classic import CLASSIC_NAME, classic_state
from draggn.world.four_rooms import FOUR_ROOMS_NAME, four_rooms_state
from draggn.world.layout import Layout
from draggn.world.objects import Agent, Block, Cell, Door, Region, Room
from draggn.world.state import State

#: built-in worlds that :func:`load_world` accepts by name instead of a path, and their makers
BUILTIN_STATES: dict[str, Callable[[], State]] = {
    CLASSIC_NAME: classic_state,
    FOUR_ROOMS_NAME: four_rooms_state,
}
BUILTIN_WORLDS: tuple[str, ...] = tuple(BUILTIN_STATES)

TOP_FIELDS = ("name", "width", "height", "rooms", "doors", "agent", "blocks")
OPTIONAL_TOP_FIELDS = ("width", "height", "doors", "blocks", "lockable_doors", "door_locks")
ROOM_FIELDS = ("name", "top", "left", "bottom", "right", "color")
DOOR_FIELDS = ("name", "top", "left", "bottom", "right")
AGENT_FIELDS = ("x", "y", "direction")
OPTIONAL_AGENT_FIELDS = ("name",)
BLOCK_FIELDS = ("name", "x", "y", "color", "shape")
DEFAULT_AGENT_NAME = Agent(0, 0).name

#: most grid cells (width x height) a layout may have: 100 x 100, sixteen times the largest
#: world the benchmarks plan in. Measured on the 2-core machine: a 100 x 100 world with 199
#: objects loads in 0.1 s and ``draggn plan --timeout 2`` ends in about 3 s under 350 MB; at
#: 200 x 200 the planner's heuristic set-up alone took 10 s, before its timeout applies
MAX_CELLS = 10_000
#: most rooms, doors and blocks together: validation compares rooms pairwise, and every block
#: multiplies the planner's state space
MAX_OBJECTS = 200
#: largest layout file read: a world at both limits above is under 50 kB as JSON
MAX_LAYOUT_BYTES = 4 * 1024 * 1024


@dataclass(frozen=True, slots=True)
class LayoutLimits:
    """How big a layout may be; checked before any per-cell structure is built."""

    max_cells: int = MAX_CELLS
    max_objects: int = MAX_OBJECTS

    def check_cells(self, source: str, width: int, height: int) -> None:
        """Refuse a ``width`` x ``height`` grid over :attr:`max_cells`, by arithmetic only."""
        cells = width * height
        if cells > self.max_cells:
            raise LayoutError(
                f"{source}: grid {width} x {height} has {cells} cells; at most "
                f"{self.max_cells} allowed (--max-cells raises the limit on the command line)"
            )

    def check_objects(self, source: str, rooms: int, doors: int, blocks: int) -> None:
        """Refuse more than :attr:`max_objects` rooms, doors and blocks together."""
        total = rooms + doors + blocks
        if total > self.max_objects:
            raise LayoutError(
                f"{source}: {rooms} room(s), {doors} door(s) and {blocks} block(s) make "
                f"{total} objects; at most {self.max_objects} allowed "
                "(--max-objects raises the limit on the command line)"
            )


DEFAULT_LIMITS = LayoutLimits()


# -- public API ---------------------------------------------------------------------------------


def load_world(spec: str | Path, limits: LayoutLimits = DEFAULT_LIMITS) -> State:
    """The world named by ``spec``: a built-in name (``"classic"``, ``"four-rooms"``) or a
    JSON file's path, no bigger than ``limits``."""
    if isinstance(spec, str) and spec in BUILTIN_STATES:
        return BUILTIN_STATES[spec]()
    path = Path(spec)
    if not path.is_file():
        builtins = ", ".join(repr(name) for name in BUILTIN_WORLDS)
        raise LayoutError(
            f"{spec}: no such layout file (built-in layouts: {builtins}; or a path to a .json file)"
        )
    try:
        text = read_text_bounded(path, MAX_LAYOUT_BYTES, "a layout file")
    except (OSError, UnicodeDecodeError) as error:
        raise LayoutError(f"{path}: cannot read layout file: {error}") from None
    try:
        data = parse_json(text)
    except json.JSONDecodeError as error:
        raise LayoutError(
            f"{path}: invalid JSON at line {error.lineno}, column {error.colno}: {error.msg}"
        ) from None
    return world_from_dict(data, source=str(path), limits=limits)


def world_from_dict(d: Any, source: str = "<dict>", limits: LayoutLimits = DEFAULT_LIMITS) -> State:
    """Validate a parsed world file and build its initial state, refusing one over ``limits``
    before any per-cell work."""
    return _Reader(source, limits).world(d)


def world_to_dict(state: State) -> dict[str, Any]:
    """The JSON form of ``state`` and its layout; :func:`world_from_dict` inverts it exactly."""
    layout = state.layout
    data: dict[str, Any] = {
        "name": layout.name,
        "width": layout.width,
        "height": layout.height,
        "rooms": [{**_region_dict(room), "color": room.color.value} for room in layout.rooms],
        "doors": [_region_dict(door) for door in layout.doors],
        **state.to_dict(),  # "agent" and "blocks"
    }
    if state.agent.name != DEFAULT_AGENT_NAME:
        data["agent"]["name"] = state.agent.name
    if state.locks:
        data["lockable_doors"] = True
        resolved = {
            door.name: lock.name.lower()
            for door, lock in zip(layout.doors, state.locks, strict=True)
            if lock is not DoorLock.UNKNOWN
        }
        if resolved:
            data["door_locks"] = resolved
    return data


def save_world(state: State, path: str | Path) -> Path:
    """Write ``state`` as a world file atomically (temp file in the same directory, then
    ``os.replace``), so a crash never leaves a half-written layout behind."""
    target = Path(path)
    write_text_atomic(target, format_world(world_to_dict(state)))
    return target


def format_world(data: dict[str, Any]) -> str:
    """JSON text with one object per line: short enough to read, easy to edit by hand."""
    lines = ["{"]
    items = list(data.items())
    for position, (key, value) in enumerate(items):
        comma = "," if position < len(items) - 1 else ""
        if isinstance(value, list) and value:
            inner = ",\n".join(f"    {json.dumps(element)}" for element in value)
            lines.append(f"  {json.dumps(key)}: [\n{inner}\n  ]{comma}")
        else:
            lines.append(f"  {json.dumps(key)}: {json.dumps(value)}{comma}")
    lines.append("}")
    return "\n".join(lines) + "\n"


def validate_state(
    state: State, source: str = "<state>", limits: LayoutLimits = DEFAULT_LIMITS
) -> None:
    """Raise :class:`LayoutError` if ``state`` would not pass :func:`world_from_dict`.

    Generators and editors call this so that every world they hand out is loadable.
    """
    world_from_dict(world_to_dict(state), source=source, limits=limits)


# -- reading ---------------------------------------------------------------------------------


def _region_dict(region: Region) -> dict[str, Any]:
    return {
        "name": region.name,
        "top": region.top,
        "left": region.left,
        "bottom": region.bottom,
        "right": region.right,
    }


class _Reader:
    """Checks one world dictionary; every error message starts with ``source``."""

    def __init__(self, source: str, limits: LayoutLimits = DEFAULT_LIMITS) -> None:
        self.source = source
        self.limits = limits

    def fail(self, where: str, message: str) -> LayoutError:
        prefix = f"{self.source}: {where}: " if where else f"{self.source}: "
        return LayoutError(prefix + message)

    # -- top level ------------------------------------------------------------------------

    def world(self, d: Any) -> State:
        if not isinstance(d, Mapping):
            raise self.fail("", f"a world must be a JSON object, got {_type_name(d)}")
        self.check_fields(
            "", d, required=_required(TOP_FIELDS, OPTIONAL_TOP_FIELDS), optional=OPTIONAL_TOP_FIELDS
        )
        name = self.string("", d, "name", word=False)
        room_items, door_items = self.array("", d, "rooms"), self.array("", d, "doors", True)
        block_items = self.array("", d, "blocks", True)
        self.limits.check_objects(self.source, len(room_items), len(door_items), len(block_items))
        rooms = [self.room(i, item) for i, item in enumerate(room_items)]
        doors = [self.door(i, item) for i, item in enumerate(door_items)]
        width, height = self.grid_size(d, rooms)
        self.limits.check_cells(self.source, width, height)
        lockable = self.boolean("", d, "lockable_doors") if "lockable_doors" in d else False
        layout_where = {room.name: f"rooms[{i}] {room.name!r}" for i, room in enumerate(rooms)}
        layout_where |= {door.name: f"doors[{i}] {door.name!r}" for i, door in enumerate(doors)}
        self.check_regions(rooms, doors, width, height, layout_where)
        layout = Layout(name, width=width, height=height, rooms=tuple(rooms), doors=tuple(doors))
        agent = self.agent(d.get("agent"))
        blocks = [self.block(i, item) for i, item in enumerate(block_items)]
        self.check_movers(layout, agent, blocks)
        self.check_unique_names(rooms, doors, agent, blocks)
        locks = self.locks(d, layout, lockable)
        return State(layout, agent, tuple(blocks), locks)

    def grid_size(self, d: Mapping[str, Any], rooms: list[Room]) -> tuple[int, int]:
        sizes = []
        for key, extent in (("width", "right"), ("height", "top")):
            if key in d:
                value = self.integer("", d, key)
                if value < 1:
                    raise self.fail("", f'field "{key}": must be at least 1, got {value}')
            elif rooms:
                value = max(getattr(room, extent) for room in rooms) + 1
            else:
                raise self.fail("", f'field "{key}": required when there are no rooms')
            sizes.append(value)
        return sizes[0], sizes[1]

    def locks(self, d: Mapping[str, Any], layout: Layout, lockable: bool) -> tuple[DoorLock, ...]:
        if "door_locks" not in d:
            return tuple(DoorLock.UNKNOWN for _ in layout.doors) if lockable else ()
        if not lockable:
            raise self.fail("", 'field "door_locks": only allowed with "lockable_doors": true')
        table = d["door_locks"]
        if not isinstance(table, Mapping):
            raise self.fail("", f'field "door_locks": expected an object, got {_type_name(table)}')
        names = [door.name for door in layout.doors]
        allowed = ", ".join(lock.name.lower() for lock in DoorLock)
        locks = [DoorLock.UNKNOWN] * len(names)
        for door_name, value in table.items():
            where = f'field "door_locks": door {door_name!r}'
            if door_name not in names:
                raise self.fail("", f"{where}: no such door; doors: {', '.join(names) or 'none'}")
            if not isinstance(value, str) or value.upper() not in DoorLock.__members__:
                raise self.fail(
                    "", f"{where}: unknown lock state {json.dumps(value)}; allowed: {allowed}"
                )
            locks[names.index(door_name)] = DoorLock[value.upper()]
        return tuple(locks)

    # -- objects -------------------------------------------------------------------------

    def room(self, index: int, item: Any) -> Room:
        where = self.object_where("rooms", index, item)
        self.check_fields(where, item, required=ROOM_FIELDS)
        bounds = self.bounds(where, item)
        color = self.enum(where, item, "color", Color, "colour")
        room = Room(self.string(where, item, "name"), *bounds, color=color)
        if room.top - room.bottom < 2 or room.right - room.left < 2:
            raise self.fail(
                where,
                "a room needs at least one interior cell (top - bottom >= 2 and right - left >= 2)",
            )
        return room

    def door(self, index: int, item: Any) -> Door:
        where = self.object_where("doors", index, item)
        self.check_fields(where, item, required=DOOR_FIELDS)
        bounds = self.bounds(where, item)
        return Door(self.string(where, item, "name"), *bounds)

    def agent(self, item: Any) -> Agent:
        where = "agent"
        if not isinstance(item, Mapping):
            raise self.fail(where, f"expected an object, got {_type_name(item)}")
        self.check_fields(where, item, required=AGENT_FIELDS, optional=OPTIONAL_AGENT_FIELDS)
        x, y = self.integer(where, item, "x"), self.integer(where, item, "y")
        direction_text = self.string(where, item, "direction")
        if direction_text not in {d.name.lower() for d in Direction}:
            allowed = ", ".join(d.name.lower() for d in Direction)
            raise self.fail(
                where,
                f'field "direction": unknown direction '
                f"{json.dumps(direction_text)}; allowed: {allowed}",
            )
        name = self.string(where, item, "name") if "name" in item else DEFAULT_AGENT_NAME
        return Agent(x, y, Direction[direction_text.upper()], name=name)

    def block(self, index: int, item: Any) -> Block:
        where = self.object_where("blocks", index, item)
        self.check_fields(where, item, required=BLOCK_FIELDS)
        x, y = self.integer(where, item, "x"), self.integer(where, item, "y")
        color = self.enum(where, item, "color", Color, "colour")
        shape = self.enum(where, item, "shape", Shape, "shape")
        return Block(self.string(where, item, "name"), x, y, color, shape)

    def bounds(self, where: str, item: Mapping[str, Any]) -> tuple[int, int, int, int]:
        top, left, bottom, right = (self.integer(where, item, k) for k in DOOR_FIELDS[1:])
        if top < bottom:
            raise self.fail(where, f'field "top": {top} is below "bottom" {bottom} (y grows north)')
        if right < left:
            raise self.fail(where, f'field "right": {right} is left of "left" {left}')
        return top, left, bottom, right

    # -- cross-object checks -------------------------------------------------------------

    def check_regions(
        self,
        rooms: list[Room],
        doors: list[Door],
        width: int,
        height: int,
        where: dict[str, str],
    ) -> None:
        for region in [*rooms, *doors]:
            outside = _first_outside(region, width, height)
            if outside is not None:
                raise self.fail(
                    where[region.name],
                    f"cell {_cell(outside)} lies outside the {width} x {height} grid",
                )
        for i, room in enumerate(rooms):
            inside = _interior(room)
            for other in rooms[i + 1 :]:
                shared = _intersection(inside, _interior(other))
                if shared is not None:
                    raise self.fail(
                        where[other.name],
                        f"interior overlaps {room.name}'s interior "
                        f"at {_cell(shared)} (rooms may only share walls)",
                    )
            for other in rooms:
                # interiors are disjoint by now, so any overlap with the other's rectangle
                # lies on its walls
                crossing = _intersection(inside, _rectangle(other)) if other is not room else None
                if crossing is not None:
                    raise self.fail(
                        where[other.name],
                        f"wall runs through {room.name}'s interior at {_cell(crossing)}",
                    )
        wall_cells = {cell for room in rooms for cell in room.boundary_cells()}
        seen: dict[Cell, str] = {}
        for door in doors:
            cells = door.cells()
            if not wall_cells.intersection(cells):
                raise self.fail(
                    where[door.name],
                    "pierces no wall (a door must cover at least one boundary cell of a room)",
                )
            for cell in cells:
                if cell in seen:
                    raise self.fail(where[door.name], f"overlaps {seen[cell]} at {_cell(cell)}")
                seen[cell] = door.name

    def check_movers(self, layout: Layout, agent: Agent, blocks: list[Block]) -> None:
        movers: list[tuple[str, Cell]] = [("agent", agent.cell)]
        movers += [(f"blocks[{i}] {b.name!r}", b.cell) for i, b in enumerate(blocks)]
        occupant: dict[Cell, str] = {}
        for where, cell in movers:
            if not layout.in_grid(*cell):
                raise self.fail(
                    where,
                    f"position {_cell(cell)} lies outside the "
                    f"{layout.width} x {layout.height} grid",
                )
            if layout.is_wall(*cell):
                raise self.fail(where, f"position {_cell(cell)} is inside a wall")
            if cell in occupant:
                raise self.fail(
                    where, f"position {_cell(cell)} is already taken by {occupant[cell]}"
                )
            occupant[cell] = where

    def check_unique_names(
        self, rooms: list[Room], doors: list[Door], agent: Agent, blocks: list[Block]
    ) -> None:
        named: list[tuple[str, str]] = [("agent", agent.name)]
        named += [(f"rooms[{i}]", r.name) for i, r in enumerate(rooms)]
        named += [(f"doors[{i}]", d.name) for i, d in enumerate(doors)]
        named += [(f"blocks[{i}]", b.name) for i, b in enumerate(blocks)]
        first: dict[str, str] = {}
        for where, name in named:
            if name in first:
                raise self.fail(
                    f"{where} {name!r}",
                    f'field "name": duplicate name, already used by {first[name]}',
                )
            first[name] = where

    # -- fields --------------------------------------------------------------------------

    def object_where(self, array: str, index: int, item: Any) -> str:
        where = f"{array}[{index}]"
        if not isinstance(item, Mapping):
            raise self.fail(where, f"expected an object, got {_type_name(item)}")
        name = item.get("name")
        return f"{where} {name!r}" if isinstance(name, str) else where

    def check_fields(
        self,
        where: str,
        item: Mapping[str, Any],
        required: tuple[str, ...],
        optional: tuple[str, ...] = (),
    ) -> None:
        for key in required:
            if key not in item:
                raise self.fail(where, f'field "{key}": missing')
        allowed = (*required, *optional)
        for key in item:
            if key not in allowed:
                raise self.fail(
                    where, f"unknown field {json.dumps(key)}; allowed: {', '.join(allowed)}"
                )

    def array(self, where: str, item: Mapping[str, Any], key: str, optional: bool = False) -> list:
        if optional and key not in item:
            return []
        value = item[key]
        if not isinstance(value, list):
            raise self.fail(where, f'field "{key}": expected an array, got {_type_name(value)}')
        return value

    def string(self, where: str, item: Mapping[str, Any], key: str, word: bool = True) -> str:
        """A string field; object names must be single words, as goals are space-separated."""
        value = item[key]
        if not isinstance(value, str):
            raise self.fail(where, f'field "{key}": expected a string, got {_type_name(value)}')
        if not value.strip():
            raise self.fail(where, f'field "{key}": must not be empty')
        if word and (value != value.strip() or any(ch.isspace() for ch in value)):
            raise self.fail(
                where, f'field "{key}": {json.dumps(value)} must be one word without spaces'
            )
        return value

    def integer(self, where: str, item: Mapping[str, Any], key: str) -> int:
        value = item[key]
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(where, f'field "{key}": expected an integer, got {_type_name(value)}')
        return value

    def boolean(self, where: str, item: Mapping[str, Any], key: str) -> bool:
        value = item[key]
        if not isinstance(value, bool):
            raise self.fail(
                where, f'field "{key}": expected true or false, got {_type_name(value)}'
            )
        return value

    def enum(self, where: str, item: Mapping[str, Any], key: str, kind: Any, noun: str) -> Any:
        value = item[key]
        allowed = ", ".join(member.value for member in kind)
        if not isinstance(value, str) or value not in {member.value for member in kind}:
            shown = json.dumps(value) if isinstance(value, str) else _type_name(value)
            raise self.fail(where, f'field "{key}": unknown {noun} {shown}; allowed: {allowed}')
        return kind(value)


def _required(fields: tuple[str, ...], optional: tuple[str, ...]) -> tuple[str, ...]:
    return tuple(field for field in fields if field not in optional)


#: a rectangle of cells as inclusive bounds (left, bottom, right, top); may be empty
_Rectangle = tuple[int, int, int, int]


def _rectangle(region: Region) -> _Rectangle:
    return (region.left, region.bottom, region.right, region.top)


def _interior(region: Region) -> _Rectangle:
    return (region.left + 1, region.bottom + 1, region.right - 1, region.top - 1)


def _intersection(a: _Rectangle, b: _Rectangle) -> Cell | None:
    """The smallest cell (as ``min`` orders them) that both rectangles hold, or None.

    Arithmetic on the bounds: comparing rooms never enumerates their cells.
    """
    left, bottom = max(a[0], b[0]), max(a[1], b[1])
    right, top = min(a[2], b[2]), min(a[3], b[3])
    return (left, bottom) if left <= right and bottom <= top else None


def _first_outside(region: Region, width: int, height: int) -> Cell | None:
    """The first cell of ``region.cells()`` outside the grid, found without listing them."""
    if region.left < 0 or region.bottom < 0 or region.bottom >= height:
        return (region.left, region.bottom)
    if region.right >= width:
        return (max(region.left, width), region.bottom)
    if region.top >= height:
        return (region.left, height)
    return None


def _cell(cell: Cell) -> str:
    return f"({cell[0]}, {cell[1]})"


def _type_name(value: Any) -> str:
    """The JSON name of a value's type, for messages (``a number``, ``null``, ...)."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return f"a boolean ({json.dumps(value)})"
    if isinstance(value, int | float):
        return f"a number ({value!r})"
    if isinstance(value, str):
        return f"a string ({json.dumps(value)})"
    if isinstance(value, list):
        return "an array"
    if isinstance(value, Mapping):
        return "an object"
    return type(value).__name__
