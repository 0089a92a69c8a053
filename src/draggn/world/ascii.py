"""A plain-text picture of a state, for ``str(state)``, the CLI and test failure messages.

Legend: ``#`` wall, room floor shows the room colour's initial in lower case (``r`` red,
``g`` green, ``b`` blue, ``m`` magenta, ``y`` yellow), ``.`` floor outside any room,
``_`` an open door (``?`` lock unknown, ``X`` locked), the agent is an arrow ``^ v > <``
for the way it faces, and blocks are their index digit (``0`` is the first block; letters
from ``A`` after ten). North is up.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from draggn.constants import Direction, DoorLock

if TYPE_CHECKING:
    from draggn.world.state import State

AGENT_GLYPH: dict[Direction, str] = {
    Direction.NORTH: "^",
    Direction.SOUTH: "v",
    Direction.EAST: ">",
    Direction.WEST: "<",
}

DOOR_GLYPH: dict[DoorLock, str] = {
    DoorLock.UNLOCKED: "_",
    DoorLock.UNKNOWN: "?",
    DoorLock.LOCKED: "X",
}

BLOCK_GLYPHS = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ"


def block_glyph(index: int) -> str:
    return BLOCK_GLYPHS[index] if index < len(BLOCK_GLYPHS) else "*"


def grid_rows(state: State) -> list[str]:
    """The grid alone, one string per row, north first."""
    layout = state.layout
    cells = [[_floor_glyph(state, x, y) for x in range(layout.width)] for y in range(layout.height)]
    for index, block in enumerate(state.blocks):
        if layout.in_grid(block.x, block.y):
            cells[block.y][block.x] = block_glyph(index)
    agent = state.agent
    if layout.in_grid(agent.x, agent.y):
        cells[agent.y][agent.x] = AGENT_GLYPH[agent.direction]
    return ["".join(row) for row in reversed(cells)]


def legend(state: State) -> list[str]:
    """One line for the agent and one per block, naming where each is."""
    agent = state.agent
    lines = [
        f"{AGENT_GLYPH[agent.direction]} {agent.name} at ({agent.x}, {agent.y}) facing "
        f"{agent.direction.name.lower()}{_where(state, agent.x, agent.y)}"
    ]
    for index, block in enumerate(state.blocks):
        lines.append(
            f"{block_glyph(index)} {block.name} {block.describe()} at ({block.x}, {block.y})"
            f"{_where(state, block.x, block.y)}"
        )
    return lines


def render_ascii(state: State, *, with_legend: bool = True) -> str:
    rows = grid_rows(state)
    if with_legend:
        rows += legend(state)
    return "\n".join(rows)


def _floor_glyph(state: State, x: int, y: int) -> str:
    layout = state.layout
    door = layout.door_at(x, y)
    if door is not None:
        return DOOR_GLYPH[state.lock_of(door.name)]
    if (x, y) in layout.walls:
        return "#"
    room = layout.room_at(x, y)
    return room.color.value[0] if room is not None else "."


def _where(state: State, x: int, y: int) -> str:
    room = state.layout.room_at(x, y)
    if room is not None:
        return f", in {room.name} ({room.color.value})"
    door = state.layout.door_at(x, y)
    if door is not None:
        return f", in {door.name}"
    return ""
