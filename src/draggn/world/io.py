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

The document's shape is the pydantic model :class:`LayoutDocument` (rooms, doors, agent,
blocks), which the HTTP API publishes in its OpenAPI schema: the field checks (required and
unknown fields, JSON types, colours, shapes, directions, one-word names, a region's bounds)
are pydantic's, read strictly (``"2"`` is not an integer, ``true`` not a number). The checks
that need the whole world (regions inside the grid, overlaps, doors through walls, free cells,
unique names, door locks) follow in :class:`_Reader`.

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
from enum import StrEnum
from pathlib import Path
from typing import Annotated, Any, Self

from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    StrictBool,
    StrictInt,
    StrictStr,
    ValidationError,
    WithJsonSchema,
    field_validator,
    model_validator,
)
from pydantic_core import ErrorDetails, PydanticCustomError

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


# -- the schema: what a layout document is ------------------------------------------------------
#
# The field checks (required and unknown fields, JSON types, colours, shapes, directions, names,
# a region's bounds) are pydantic's; ``_Reader`` turns its first error into a message in the
# form every other layout error has, then runs the checks that need the whole world.


class Facing(StrEnum):
    """The direction the robot faces, as a layout spells it (:class:`Direction` by name)."""

    NORTH = "north"
    SOUTH = "south"
    EAST = "east"
    WEST = "west"


class LockState(StrEnum):
    """A lockable door's lock, as a layout spells it (:class:`DoorLock` by name)."""

    UNKNOWN = "unknown"
    UNLOCKED = "unlocked"
    LOCKED = "locked"


def _invalid(message: str) -> PydanticCustomError:
    """A schema error whose text is ``message`` verbatim (braces in it are not a template)."""
    return PydanticCustomError("layout", "{message}", {"message": message})


def _any_case(value: Any) -> Any:
    """Lock states are read in any case (``"LOCKED"``), as they always were."""
    if isinstance(value, str) and value.lower() in LockState.__members__.values():
        return value.lower()
    return value


def _nonempty(value: str) -> str:
    if not value.strip():
        raise _invalid("must not be empty")
    return value


def _one_word(value: str) -> str:
    """Object names are single words: goals such as ``blockInRoom block0 room1`` are split on
    spaces, so a name with a space could never be grounded."""
    _nonempty(value)
    if value != value.strip() or any(ch.isspace() for ch in value):
        raise _invalid(f"{json.dumps(value)} must be one word without spaces")
    return value


ObjectName = Annotated[
    StrictStr,
    AfterValidator(_one_word),
    Field(
        description="one word, unique among the rooms, doors, blocks and agent",
        json_schema_extra={"pattern": r"^\S+$"},
    ),
]
Coordinate = Annotated[StrictInt, Field(description="a cell coordinate; x grows east, y north")]
#: a grid's width or height: when given, an integer of at least 1 (null is not "absent")
GridSize = Annotated[
    StrictInt | None, Field(ge=1), WithJsonSchema({"type": "integer", "minimum": 1})
]

_FORBID = ConfigDict(extra="forbid")


def _no_default(schema: dict[str, Any]) -> None:
    """A left-out size is computed, not null: the schema shows no default."""
    schema.pop("default", None)


class _Region(BaseModel):
    """A rectangle of cells given by inclusive bounds; y grows north, so ``top >= bottom``."""

    model_config = _FORBID

    name: ObjectName
    top: StrictInt = Field(description="the northmost row (largest y)")
    left: StrictInt = Field(description="the westmost column (smallest x)")
    bottom: StrictInt = Field(description="the southmost row (smallest y)")
    right: StrictInt = Field(description="the eastmost column (largest x)")

    @model_validator(mode="after")
    def _ordered(self) -> Self:
        if self.top < self.bottom:
            raise _invalid(
                f'field "top": {self.top} is below "bottom" {self.bottom} (y grows north)'
            )
        if self.right < self.left:
            raise _invalid(f'field "right": {self.right} is left of "left" {self.left}')
        return self


class RoomSpec(_Region):
    """A room: its walls are the rectangle's border, its floor the cells inside."""

    model_config = ConfigDict(title="Room", extra="forbid")

    color: Color = Field(description="the floor's colour, by which commands name the room")

    @model_validator(mode="after")
    def _has_interior(self) -> Self:
        if self.top - self.bottom < 2 or self.right - self.left < 2:
            raise _invalid(
                "a room needs at least one interior cell (top - bottom >= 2 and right - left >= 2)"
            )
        return self


class DoorSpec(_Region):
    """A door: an opening through the wall cells it covers (at least one room wall cell)."""

    model_config = ConfigDict(title="Door", extra="forbid")


class AgentSpec(BaseModel):
    """The robot: where it stands and which way it faces."""

    model_config = ConfigDict(title="Agent", extra="forbid")

    x: Coordinate
    y: Coordinate
    direction: Facing
    name: ObjectName = DEFAULT_AGENT_NAME


class BlockSpec(BaseModel):
    """A block the robot can push and pull, named in commands by colour and shape."""

    model_config = ConfigDict(title="Block", extra="forbid")

    name: ObjectName
    x: Coordinate
    y: Coordinate
    color: Color
    shape: Shape


class LayoutDocument(BaseModel):
    """A Cleanup World layout and its start state: the JSON of a layout file, of
    ``draggn random-world --out`` and of the HTTP API's ``world`` and ``final_world``.

    Besides its fields, a layout is checked as a whole: every region lies in the grid, room
    interiors do not overlap and no wall runs through one, every door pierces a wall and
    doors do not overlap, the agent and blocks stand on free floor or door cells, one object
    per cell, and names are unique.
    """

    model_config = ConfigDict(title="Layout", extra="forbid")

    name: Annotated[StrictStr, AfterValidator(_nonempty)] = Field(
        description="the layout's name (any non-empty text)"
    )
    width: GridSize = Field(
        default=None,
        description="columns of the grid; default: the rooms' bounding box",
        json_schema_extra=_no_default,
    )
    height: GridSize = Field(
        default=None,
        description="rows of the grid; default: the rooms' bounding box",
        json_schema_extra=_no_default,
    )
    rooms: list[RoomSpec]
    doors: list[DoorSpec] = Field(default_factory=list)
    agent: AgentSpec
    blocks: list[BlockSpec] = Field(default_factory=list)
    lockable_doors: StrictBool = Field(
        default=False, description="every door's lock starts unknown (BURLAP's lockable doors)"
    )
    door_locks: dict[str, Annotated[LockState, BeforeValidator(_any_case)]] = Field(
        default_factory=dict,
        description="locks already resolved, by door name; only with lockable_doors",
    )

    @field_validator("width", "height", mode="before")
    @classmethod
    def _given(cls, value: Any) -> Any:
        """Left out, a size defaults to the rooms' bounding box; null is a mistake, not that."""
        if value is None:
            raise _invalid("expected an integer, got null")
        return value


#: the model of each kind of object, for the fields a message lists as allowed
_MODELS: dict[str, type[BaseModel]] = {
    "rooms": RoomSpec,
    "doors": DoorSpec,
    "agent": AgentSpec,
    "blocks": BlockSpec,
}
#: what a message calls a value of each enumerated field
_ENUM_NOUNS: dict[str, tuple[str, type[StrEnum]]] = {
    "color": ("colour", Color),
    "shape": ("shape", Shape),
    "direction": ("direction", Facing),
    "door_locks": ("lock state", LockState),
}
#: pydantic's type errors, as the JSON type they expected
_EXPECTED = {
    "int_type": "an integer",
    "string_type": "a string",
    "bool_type": "true or false",
    "list_type": "an array",
    "dict_type": "an object",
    "model_type": "an object",
    "model_attributes_type": "an object",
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
        self.check_counts(d)
        try:
            document = LayoutDocument.model_validate(dict(d))
        except ValidationError as error:
            raise self.schema_error(error.errors(include_url=False)[0], d) from None
        rooms = [
            Room(r.name, r.top, r.left, r.bottom, r.right, color=r.color) for r in document.rooms
        ]
        doors = [Door(r.name, r.top, r.left, r.bottom, r.right) for r in document.doors]
        width, height = self.grid_size(document, rooms)
        self.limits.check_cells(self.source, width, height)
        layout_where = {room.name: f"rooms[{i}] {room.name!r}" for i, room in enumerate(rooms)}
        layout_where |= {door.name: f"doors[{i}] {door.name!r}" for i, door in enumerate(doors)}
        self.check_regions(rooms, doors, width, height, layout_where)
        layout = Layout(
            document.name, width=width, height=height, rooms=tuple(rooms), doors=tuple(doors)
        )
        spec = document.agent
        agent = Agent(spec.x, spec.y, Direction[spec.direction.name], name=spec.name)
        blocks = [Block(b.name, b.x, b.y, b.color, b.shape) for b in document.blocks]
        self.check_movers(layout, agent, blocks)
        self.check_unique_names(rooms, doors, agent, blocks)
        return State(layout, agent, tuple(blocks), self.locks(document, layout))

    def check_counts(self, d: Mapping[str, Any]) -> None:
        """The object limit, from the arrays' lengths before any object in them is read."""
        counts = [d.get(key) for key in ("rooms", "doors", "blocks")]
        rooms, doors, blocks = (len(v) if isinstance(v, list) else 0 for v in counts)
        self.limits.check_objects(self.source, rooms, doors, blocks)

    def grid_size(self, document: LayoutDocument, rooms: list[Room]) -> tuple[int, int]:
        sizes = []
        for key, extent in (("width", "right"), ("height", "top")):
            value = getattr(document, key)
            if value is None and rooms:
                value = max(getattr(room, extent) for room in rooms) + 1
            elif value is None:
                raise self.fail("", f'field "{key}": required when there are no rooms')
            sizes.append(value)
        return sizes[0], sizes[1]

    def locks(self, document: LayoutDocument, layout: Layout) -> tuple[DoorLock, ...]:
        if "door_locks" not in document.model_fields_set:
            return tuple(DoorLock.UNKNOWN for _ in layout.doors) if document.lockable_doors else ()
        if not document.lockable_doors:
            raise self.fail("", 'field "door_locks": only allowed with "lockable_doors": true')
        names = [door.name for door in layout.doors]
        locks = [DoorLock.UNKNOWN] * len(names)
        for door_name, state in document.door_locks.items():
            if door_name not in names:
                raise self.fail(
                    "",
                    f'field "door_locks": door {door_name!r}: no such door; '
                    f"doors: {', '.join(names) or 'none'}",
                )
            locks[names.index(door_name)] = DoorLock[state.name]
        return tuple(locks)

    # -- the schema's errors, in the form of the others ---------------------------------

    def schema_error(self, error: ErrorDetails, d: Mapping[str, Any]) -> LayoutError:
        """``error`` (pydantic's) as ``source: object: field "key": what is wrong``."""
        loc = error["loc"]
        where, rest = "", loc
        if loc[0] in ("rooms", "doors", "blocks") and len(loc) > 1:
            where, rest = _object_where(loc[0], int(loc[1]), d[loc[0]][loc[1]]), loc[2:]
        elif loc[0] == "agent" and (len(loc) > 1 or error["type"] in _EXPECTED):
            where, rest = "agent", loc[1:]
        prefix = "" if error["type"] == "extra_forbidden" else _field_prefix(rest)
        return self.fail(where, prefix + _describe(error, loc, rest))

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


def _object_where(array: str, index: int, item: Any) -> str:
    """``rooms[1] 'room1'``: the object's place and, when it has one, its name."""
    where = f"{array}[{index}]"
    name = item.get("name") if isinstance(item, Mapping) else None
    return f"{where} {name!r}" if isinstance(name, str) else where


def _field_prefix(rest: tuple[int | str, ...]) -> str:
    """``field "color": `` for an error inside an object's field, nothing for the object."""
    if not rest:
        return ""
    if rest[0] == "door_locks" and len(rest) > 1:
        return f'field "door_locks": door {rest[1]!r}: '
    return f'field "{rest[0]}": '


def _describe(error: ErrorDetails, loc: tuple[int | str, ...], rest: tuple[int | str, ...]) -> str:
    """What is wrong, saying what was found and what is allowed."""
    kind, value = error["type"], error.get("input")
    if kind == "missing":
        return "missing"
    if kind == "extra_forbidden":
        model = _MODELS.get(str(loc[0]), LayoutDocument) if len(loc) > 1 else LayoutDocument
        return f"unknown field {json.dumps(rest[-1])}; allowed: {', '.join(model.model_fields)}"
    if kind in _EXPECTED:
        return f"expected {_EXPECTED[kind]}, got {_type_name(value)}"
    if kind == "enum" and rest:
        noun, values = _ENUM_NOUNS[str(rest[0])]
        shown = json.dumps(value) if isinstance(value, str) else _type_name(value)
        return f"unknown {noun} {shown}; allowed: {', '.join(member.value for member in values)}"
    if kind == "greater_than_equal":
        return f"must be at least {(error.get('ctx') or {}).get('ge')}, got {value!r}"
    message = error["msg"]
    return message if kind == "layout" else message[:1].lower() + message[1:]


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
