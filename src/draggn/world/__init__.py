"""Cleanup World: the object-oriented MDP that every command is executed in."""

from draggn.world.classic import classic_layout, classic_state
from draggn.world.dynamics import DETERMINISTIC, Dynamics, Outcome, sample, step, transitions
from draggn.world.goals import Goal, Proposition, Relation, true_propositions
from draggn.world.layout import Layout
from draggn.world.objects import Agent, Block, Cell, Door, Region, Room
from draggn.world.state import State

__all__ = [
    "DETERMINISTIC",
    "Agent",
    "Block",
    "Cell",
    "Door",
    "Dynamics",
    "Goal",
    "Layout",
    "Outcome",
    "Proposition",
    "Region",
    "Relation",
    "Room",
    "State",
    "classic_layout",
    "classic_state",
    "sample",
    "step",
    "transitions",
    "true_propositions",
]
