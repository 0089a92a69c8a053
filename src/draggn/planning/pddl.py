"""Cleanup World and a grounded goal as PDDL (STRIPS with types), for external planners.

The encoding mirrors the deterministic dynamics exactly, facing direction included:

* ``move``: into a free cell with no block; ``push``: the block ahead goes one further;
* ``turn-*``: a move that is stopped (by a wall, or by a block that cannot be pushed) only
  turns the agent, as in the reference;
* ``pull``: swap with the block ahead, then face it.

Locked doors are left out of the cell graph: nothing can enter them and a move towards one
changes nothing, which is what the reference does. Unknown locks count as open.

Goals ("block0 somewhere in room1") are disjunctions over cells; to stay in plain STRIPS the
problem adds ``mark-agent`` and ``mark-block`` actions that certify an object in one of its
target cells and end the movement phase (no move is possible after the first mark). An optimal
plan of the PDDL problem is therefore an optimal Cleanup plan followed by exactly one mark per
goal object: :func:`strip_marks` removes them. The goal itself is a conjunction of atoms.
"""

from __future__ import annotations

from dataclasses import dataclass

from draggn.constants import Action, Direction
from draggn.errors import DraggnError
from draggn.planning.compiled import compile_layout
from draggn.planning.goal_model import compile_goal
from draggn.world.goals import Goal
from draggn.world.state import State

DOMAIN_NAME = "cleanup-world"

DOMAIN = f"""(define (domain {DOMAIN_NAME})
  (:requirements :strips :typing)
  (:types cell dir block)
  (:predicates
    (agent-at ?c - cell) (block-at ?b - block ?c - cell) (clear ?c - cell)
    (adj ?c1 - cell ?c2 - cell ?d - dir) (wall ?c - cell ?d - dir)
    (facing ?d - dir) (opposite ?d1 - dir ?d2 - dir) (moving)
    (agent-target ?c - cell) (block-target ?b - block ?c - cell)
    (agent-ok) (placed ?b - block) (never))
  (:action move
    :parameters (?from - cell ?to - cell ?d - dir ?old - dir)
    :precondition (and (moving) (agent-at ?from) (adj ?from ?to ?d) (clear ?to) (facing ?old))
    :effect (and (not (agent-at ?from)) (agent-at ?to) (not (facing ?old)) (facing ?d)))
  (:action turn-at-wall
    :parameters (?c - cell ?d - dir ?old - dir)
    :precondition (and (moving) (agent-at ?c) (wall ?c ?d) (facing ?old))
    :effect (and (not (facing ?old)) (facing ?d)))
  (:action turn-at-block-by-wall
    :parameters (?c - cell ?n - cell ?b - block ?d - dir ?old - dir)
    :precondition (and (moving) (agent-at ?c) (adj ?c ?n ?d) (block-at ?b ?n) (wall ?n ?d)
                       (facing ?old))
    :effect (and (not (facing ?old)) (facing ?d)))
  (:action turn-at-block-by-block
    :parameters (?c - cell ?n - cell ?nn - cell ?b - block ?b2 - block ?d - dir ?old - dir)
    :precondition (and (moving) (agent-at ?c) (adj ?c ?n ?d) (block-at ?b ?n) (adj ?n ?nn ?d)
                       (block-at ?b2 ?nn) (facing ?old))
    :effect (and (not (facing ?old)) (facing ?d)))
  (:action push
    :parameters (?c - cell ?n - cell ?nn - cell ?b - block ?d - dir ?old - dir)
    :precondition (and (moving) (agent-at ?c) (adj ?c ?n ?d) (block-at ?b ?n) (adj ?n ?nn ?d)
                       (clear ?nn) (facing ?old))
    :effect (and (not (agent-at ?c)) (agent-at ?n) (not (block-at ?b ?n)) (block-at ?b ?nn)
                 (clear ?n) (not (clear ?nn)) (not (facing ?old)) (facing ?d)))
  (:action pull
    :parameters (?c - cell ?n - cell ?b - block ?d - dir ?back - dir)
    :precondition (and (moving) (agent-at ?c) (facing ?d) (adj ?c ?n ?d) (block-at ?b ?n)
                       (opposite ?d ?back))
    :effect (and (not (agent-at ?c)) (agent-at ?n) (not (block-at ?b ?n)) (block-at ?b ?c)
                 (clear ?n) (not (clear ?c)) (not (facing ?d)) (facing ?back)))
  (:action mark-agent
    :parameters (?c - cell)
    :precondition (and (agent-at ?c) (agent-target ?c))
    :effect (and (agent-ok) (not (moving))))
  (:action mark-block
    :parameters (?b - block ?c - cell)
    :precondition (and (block-at ?b ?c) (block-target ?b ?c))
    :effect (and (placed ?b) (not (moving)))))
"""

_DIRECTION_NAMES = {d: d.name.lower() for d in Direction}


@dataclass(frozen=True)
class PddlTask:
    """A domain and a problem text; ``marks`` is how many mark actions a plan ends with."""

    domain: str
    problem: str
    marks: int


def _cell_name(x: int, y: int) -> str:
    return f"c{x}_{y}"


def to_pddl(state: State, goal: Goal, problem_name: str = "cleanup") -> PddlTask:
    """The domain and problem for ``goal`` from ``state`` (objects are checked first)."""
    goal.check_objects(state)
    compiled = compile_layout(state.layout)
    locked = compiled.locked_cells(state.locks)
    model = compile_goal(goal, state, compiled)
    free = [
        compiled.cell(i) for i in range(compiled.n_cells) if compiled.free(i) and i not in locked
    ]
    free_set = set(free)
    init: list[str] = ["(moving)"]
    for d in Direction:
        init.append(f"(opposite {_DIRECTION_NAMES[d]} {_DIRECTION_NAMES[d.opposite]})")
    block_cells = {b.cell for b in state.blocks}
    for x, y in free:
        name = _cell_name(x, y)
        if (x, y) not in block_cells:
            init.append(f"(clear {name})")
        for d in Direction:
            dx, dy = d.delta
            other = (x + dx, y + dy)
            if other in free_set:
                init.append(f"(adj {name} {_cell_name(*other)} {_DIRECTION_NAMES[d]})")
            elif compiled.layout.is_wall(*other):
                init.append(f"(wall {name} {_DIRECTION_NAMES[d]})")
    agent = state.agent
    init.append(f"(agent-at {_cell_name(agent.x, agent.y)})")
    init.append(f"(facing {_DIRECTION_NAMES[agent.direction]})")
    for block in state.blocks:
        init.append(f"(block-at {block.name} {_cell_name(block.x, block.y)})")
    goals: list[str] = []
    marks = 0
    if model.impossible is not None:
        goals.append("(never)")  # nothing achieves it: the goal is statically false
    else:
        if model.agent_target is not None:
            marks += 1
            goals.append("(agent-ok)")
            init += [
                f"(agent-target {_cell_name(*compiled.cell(c))})"
                for c in sorted(model.agent_target)
                if c not in locked
            ]
        for index, cells in model.block_targets:
            name = state.blocks[index].name
            marks += 1
            goals.append(f"(placed {name})")
            init += [
                f"(block-target {name} {_cell_name(*compiled.cell(c))})"
                for c in sorted(cells)
                if c not in locked
            ]
    cells_line = " ".join(_cell_name(x, y) for x, y in free)
    blocks_line = " ".join(b.name for b in state.blocks)
    objects = [f"    {cells_line} - cell", "    north south east west - dir"]
    if blocks_line:
        objects.append(f"    {blocks_line} - block")
    problem = "\n".join(
        [
            f"(define (problem {problem_name})",
            f"  (:domain {DOMAIN_NAME})",
            "  (:objects",
            *objects,
            "  )",
            "  (:init",
            *(f"    {fact}" for fact in init),
            "  )",
            f"  (:goal (and {' '.join(goals)}))",
            ")",
            "",
        ]
    )
    return PddlTask(DOMAIN, problem, marks)


def strip_marks(steps: list[str]) -> tuple[Action, ...]:
    """Cleanup actions from a PDDL plan's steps, marks dropped.

    Each step is ``"(name arg1 arg2)"`` as planners print it, or ``"name(arg1, arg2)"`` as
    unified-planning does.
    """
    actions: list[Action] = []
    for step in steps:
        parts = step.replace("(", " ").replace(")", " ").replace(",", " ").lower().split()
        name, args = parts[0], parts[1:]
        if name.startswith("mark-"):
            continue
        if name == "pull":
            actions.append(Action.PULL)
            continue
        actions.append(Action.parse(args[_DIRECTION_ARGUMENT[name]]))
    return tuple(actions)


#: which argument of each moving schema is the direction the agent moves or turns to
_DIRECTION_ARGUMENT = {
    "move": 2,
    "turn-at-wall": 1,
    "turn-at-block-by-wall": 3,
    "turn-at-block-by-block": 5,
    "push": 4,
}


@dataclass(frozen=True)
class ExternalPlan:
    """What an external planner returned: its status text, the Cleanup actions, wall time."""

    engine: str
    status: str
    actions: tuple[Action, ...] | None
    seconds: float


def fast_downward_available() -> str | None:
    """``None`` when Fast Downward can be run through unified-planning, else the reason."""
    try:
        import unified_planning  # noqa: F401
        import up_fast_downward  # noqa: F401
    except ImportError as error:
        return (
            f"{error.name} is not installed (pip install 'draggn[planning-pddl]' adds "
            "unified-planning and up-fast-downward)"
        )
    return None


def solve_with_fast_downward(
    state: State, goal: Goal, *, optimal: bool = True, timeout: float | None = None
) -> ExternalPlan:
    """Plan with Fast Downward through unified-planning; the time includes its start-up.

    ``optimal`` selects unified-planning's ``fast-downward-opt`` engine, otherwise
    ``fast-downward``. Raises :class:`DraggnError` when the packages are missing. The call
    changes the process's working directory while the planner runs (not thread-safe).
    """
    import contextlib
    import tempfile
    import time
    from pathlib import Path

    reason = fast_downward_available()
    if reason is not None:
        raise DraggnError(f"cannot run Fast Downward: {reason}")
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import OneshotPlanner, get_environment

    get_environment().credits_stream = None
    engine = "fast-downward-opt" if optimal else "fast-downward"
    task = to_pddl(state, goal)
    started = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="draggn-pddl-") as folder:
        domain_path = Path(folder) / "domain.pddl"
        problem_path = Path(folder) / "problem.pddl"
        domain_path.write_text(task.domain, encoding="utf-8")
        problem_path.write_text(task.problem, encoding="utf-8")
        problem = PDDLReader().parse_problem(str(domain_path), str(problem_path))
        # Fast Downward's driver writes its translation (output.sas) to the working
        # directory: run it in the private folder so concurrent runs cannot clobber it.
        with contextlib.chdir(folder), OneshotPlanner(name=engine) as planner:
            result = planner.solve(problem, timeout=timeout)
    seconds = time.perf_counter() - started
    actions = None
    if result.plan is not None:
        actions = strip_marks([str(step) for step in result.plan.actions])
    return ExternalPlan(engine, result.status.name.lower(), actions, seconds)
