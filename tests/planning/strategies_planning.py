"""Shared by the planning tests: Hypothesis strategies (small seeded worlds and goals) and
the hand-built two-room world."""

from __future__ import annotations

import random

from hypothesis import strategies as st

from draggn.constants import Color, DoorLock
from draggn.world import Agent, Door, Goal, Layout, Room, State, random_world


@st.composite
def small_worlds(draw: st.DrawFn, max_blocks: int = 1, max_rooms: int = 3) -> State:
    """A seeded random world small enough for breadth-first search."""
    seed = draw(st.integers(0, 10_000))
    n_rooms = draw(st.integers(2, max_rooms))
    n_blocks = draw(st.integers(0, max_blocks))
    side = draw(st.sampled_from([7, 9]))
    return random_world(random.Random(seed), n_rooms, n_blocks, side)


@st.composite
def goals_for(draw: st.DrawFn, state: State) -> Goal:
    """A conjunction of one or two relational propositions about ``state``'s objects."""
    layout = state.layout
    options = [f"agentInRoom {state.agent.name} {room.name}" for room in layout.rooms]
    options += [f"agentInDoor {state.agent.name} {door.name}" for door in layout.doors]
    for block in state.blocks:
        options += [f"blockInRoom {block.name} {room.name}" for room in layout.rooms]
        options += [f"blockInDoor {block.name} {door.name}" for door in layout.doors]
    # Propositions already true make trivial problems; keep them only when nothing else is left.
    pending = [text for text in options if not Goal.parse(text).holds(state)] or options
    chosen = draw(st.lists(st.sampled_from(pending), min_size=1, max_size=2, unique=True))
    return Goal.parse(" ".join(chosen))


@st.composite
def world_and_goal(draw: st.DrawFn, max_blocks: int = 1) -> tuple[State, Goal]:
    state = draw(small_worlds(max_blocks=max_blocks))
    return state, draw(goals_for(state))


def two_rooms(doors: tuple[Door, ...]) -> Layout:
    """West and east rooms sharing the wall x = 4 of a 9 x 7 grid."""
    rooms = (
        Room("room0", top=6, left=0, bottom=0, right=4, color=Color.RED),
        Room("room1", top=6, left=4, bottom=0, right=8, color=Color.BLUE),
    )
    return Layout("two-rooms", width=9, height=7, rooms=rooms, doors=doors)


def two_doors(locks: tuple[DoorLock, ...] = ()) -> State:
    """:func:`two_rooms` joined by two doors, (4, 1) near the agent at (2, 1) and (4, 5) far."""
    doors = (Door("door0", 1, 4, 1, 4), Door("door1", 5, 4, 5, 4))
    return State(two_rooms(doors), Agent(2, 1), (), locks)
