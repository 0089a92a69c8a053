"""Cleanup World: the object-oriented MDP that every command is executed in."""

from draggn.world.classic import classic_layout, classic_state
from draggn.world.dynamics import DETERMINISTIC, Dynamics, Outcome, sample, step, transitions
from draggn.world.generate import random_world
from draggn.world.goals import Goal, Proposition, Relation, true_propositions
from draggn.world.io import load_world, save_world, world_from_dict, world_to_dict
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
    "load_world",
    "random_world",
    "sample",
    "save_world",
    "step",
    "transitions",
    "true_propositions",
    "world_from_dict",
    "world_to_dict",
]
