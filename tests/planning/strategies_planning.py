"""Hypothesis strategies shared by the planning tests: small seeded worlds and goals."""

from __future__ import annotations

import random

from hypothesis import strategies as st

from draggn.world import Goal, State, random_world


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
