"""The classic Cleanup World of the paper's Figure 1, in which the command data was collected.

Three rooms on a 9 x 9 grid: red below, green top-left, blue top-right, joined to the red room
by two one-cell doors in the wall y = 4. The agent starts in the blue room facing south; one
red basket stands in the red room.
"""

from __future__ import annotations

from draggn.constants import Color, Direction, Shape
from draggn.world.layout import Layout
from draggn.world.objects import Agent, Block, Door, Room
from draggn.world.state import State

CLASSIC_NAME = "classic"


def classic_layout() -> Layout:
    """Rooms and doors of the classic instance (spec §2)."""
    rooms = (
        Room("room0", top=4, left=0, bottom=0, right=8, color=Color.RED),
        Room("room1", top=8, left=0, bottom=4, right=4, color=Color.GREEN),
        Room("room2", top=8, left=4, bottom=4, right=8, color=Color.BLUE),
    )
    doors = (
        Door("door0", top=4, left=6, bottom=4, right=6),
        Door("door1", top=4, left=2, bottom=4, right=2),
    )
    return Layout(CLASSIC_NAME, width=9, height=9, rooms=rooms, doors=doors)


def classic_state() -> State:
    """The classic instance's initial state: agent in the blue room, basket in the red room."""
    return State(
        classic_layout(),
        Agent(6, 6, Direction.SOUTH),
        (Block("block0", 2, 2, Color.RED, Shape.BASKET),),
    )
