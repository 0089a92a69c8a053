"""The four-room world: a ring of rooms where a way can go round either side.

Two rooms below (red west, yellow east) and two above (green west, blue east) on an 11 x 11
grid, each joined to its two neighbours by a one-cell door, so every room can be reached two
ways. That is what temporal commands need: "go to the red room but avoid the green room"
has a way round. The agent starts in the blue room facing south; a yellow chair stands in
the red room. ``examples/layouts/four_rooms.json`` is the same world as a file.
"""

from __future__ import annotations

from draggn.constants import Color, Direction, Shape
from draggn.world.layout import Layout
from draggn.world.objects import Agent, Block, Door, Room
from draggn.world.state import State

FOUR_ROOMS_NAME = "four-rooms"


def four_rooms_layout() -> Layout:
    """Rooms and doors: the walls x = 5 and y = 5 split the grid, one door per wall half."""
    rooms = (
        Room("room0", top=5, left=0, bottom=0, right=5, color=Color.RED),
        Room("room1", top=5, left=5, bottom=0, right=10, color=Color.YELLOW),
        Room("room2", top=10, left=0, bottom=5, right=5, color=Color.GREEN),
        Room("room3", top=10, left=5, bottom=5, right=10, color=Color.BLUE),
    )
    doors = (
        Door("door0", top=8, left=5, bottom=8, right=5),  # green - blue
        Door("door1", top=2, left=5, bottom=2, right=5),  # red - yellow
        Door("door2", top=5, left=2, bottom=5, right=2),  # red - green
        Door("door3", top=5, left=8, bottom=5, right=8),  # yellow - blue
    )
    return Layout(FOUR_ROOMS_NAME, width=11, height=11, rooms=rooms, doors=doors)


def four_rooms_state() -> State:
    """The initial state: agent in the blue room, the yellow chair in the red room."""
    return State(
        four_rooms_layout(),
        Agent(8, 8, Direction.SOUTH),
        (Block("block0", 2, 2, Color.YELLOW, Shape.CHAIR),),
    )
