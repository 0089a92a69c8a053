"""The static part of a world: grid size, rooms and doors, and the walls they imply.

A layout is built once and shared by every state of an episode, so the derived lookups
(which cells are walls, which room or door a cell belongs to) are computed here, up front.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from draggn.constants import Color
from draggn.world.objects import Cell, Door, Room


@dataclass(frozen=True, eq=False)
class Layout:
    """Grid, rooms and doors. Walls are room boundary cells that no door covers.

    Cells outside the ``width`` x ``height`` grid count as walls too, so an agent can never
    leave the grid even in a layout whose rooms do not enclose it.
    """

    name: str
    width: int
    height: int
    rooms: tuple[Room, ...]
    doors: tuple[Door, ...] = ()
    walls: frozenset[Cell] = field(init=False)
    _room_of_cell: dict[Cell, Room] = field(init=False, repr=False)
    _door_of_cell: dict[Cell, Door] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        door_cells: dict[Cell, Door] = {}
        for door in self.doors:
            for cell in door.cells():
                door_cells.setdefault(cell, door)
        walls = {
            cell for room in self.rooms for cell in room.boundary_cells() if cell not in door_cells
        }
        room_of_cell: dict[Cell, Room] = {}
        for room in self.rooms:
            for cell in room.interior_cells():
                room_of_cell.setdefault(cell, room)
        object.__setattr__(self, "walls", frozenset(walls))
        object.__setattr__(self, "_room_of_cell", room_of_cell)
        object.__setattr__(self, "_door_of_cell", door_cells)

    # -- look-ups -------------------------------------------------------------------------

    def in_grid(self, x: int, y: int) -> bool:
        return 0 <= x < self.width and 0 <= y < self.height

    def is_wall(self, x: int, y: int) -> bool:
        """Whether the agent or a block is stopped by cell (x, y)."""
        return (x, y) in self.walls or not self.in_grid(x, y)

    def room_at(self, x: int, y: int) -> Room | None:
        """The room that strictly contains (x, y), if any."""
        return self._room_of_cell.get((x, y))

    def door_at(self, x: int, y: int) -> Door | None:
        """The door that contains (x, y), boundary included, if any."""
        return self._door_of_cell.get((x, y))

    def room(self, name: str) -> Room:
        for room in self.rooms:
            if room.name == name:
                return room
        raise KeyError(name)

    def door(self, name: str) -> Door:
        for door in self.doors:
            if door.name == name:
                return door
        raise KeyError(name)

    def door_index(self, name: str) -> int:
        for index, door in enumerate(self.doors):
            if door.name == name:
                return index
        raise KeyError(name)

    def colors(self) -> tuple[Color, ...]:
        """The rooms' colours, each once, in the rooms' order (what a message lists)."""
        return tuple(dict.fromkeys(room.color for room in self.rooms))

    def rooms_with_color(self, color: Color) -> tuple[Room, ...]:
        return tuple(room for room in self.rooms if room.color is color)

    def color_names_one_room(self, color: Color) -> bool:
        """Whether ``color`` names one room alone here, so that "the C room" says which."""
        return len(self.rooms_with_color(color)) == 1

    def free_cells(self) -> list[Cell]:
        """Every grid cell that is not a wall, in row-major order from the bottom left."""
        return [
            (x, y) for y in range(self.height) for x in range(self.width) if not self.is_wall(x, y)
        ]

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Layout):
            return NotImplemented
        return (self.width, self.height, self.rooms, self.doors) == (
            other.width,
            other.height,
            other.rooms,
            other.doors,
        )

    def __hash__(self) -> int:
        return hash((self.width, self.height, self.rooms, self.doors))
