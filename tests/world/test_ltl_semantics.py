"""Finite-trace semantics of temporal goals: progression and equivalence against brute force.

:func:`holds_on` (the direct recursion) is the reference. Progression, which the temporal
planner searches with, must agree with it on every formula and trace; :func:`equivalent`
(a search over pairs of residuals) must agree with trying every run of a few states.
"""

from __future__ import annotations

from itertools import product

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from draggn.constants import Color
from draggn.world.ltl import (
    FALSE,
    TRUE,
    Formula,
    RoomAtom,
    accepts_empty,
    always,
    atom,
    conj,
    disj,
    equivalent,
    eventually,
    holds_by_progression,
    holds_on,
    neg,
    parse_formula,
    progress,
    simplify,
    valuations,
)

#: two robot rooms and a block room: enough for every connective to matter
ATOMS = (RoomAtom(Color.RED), RoomAtom(Color.GREEN), RoomAtom(Color.BLUE, "block0"))
#: the longest runs tried by brute force
MAX_RUN = 5


def formulas(max_leaves: int) -> st.SearchStrategy[Formula]:
    """Random formulas of the fragment (``! & | F G`` over :data:`ATOMS` and constants)."""
    leaves = st.sampled_from([atom(item) for item in ATOMS] + [TRUE, FALSE])

    def extend(children: st.SearchStrategy[Formula]) -> st.SearchStrategy[Formula]:
        pairs = st.tuples(children, children)
        return st.one_of(
            children.map(neg),
            children.map(eventually),
            children.map(always),
            pairs.map(lambda pair: conj(*pair)),
            pairs.map(lambda pair: disj(*pair)),
        )

    return st.recursive(leaves, extend, max_leaves=max_leaves)


#: any sets of atoms, even ones rooms cannot make (both robot rooms at once)
free_traces = st.lists(st.frozensets(st.sampled_from(ATOMS)), min_size=1, max_size=7)
#: the states rooms can make: each subject in at most one room
world_traces = st.lists(st.sampled_from(valuations(ATOMS)), min_size=1, max_size=7)


def _all_runs(atoms: frozenset[RoomAtom], longest: int) -> list[tuple[frozenset[RoomAtom], ...]]:
    letters = valuations(atoms)
    return [run for n in range(1, longest + 1) for run in product(letters, repeat=n)]


def _agree_on_short_runs(first: Formula, second: Formula) -> bool:
    runs = _all_runs(first.atoms() | second.atoms(), MAX_RUN)
    return all(holds_on(first, run) == holds_on(second, run) for run in runs)


@settings(max_examples=400)
@given(formula=formulas(max_leaves=8), trace=free_traces)
def test_progression_agrees_with_the_recursive_semantics(
    formula: Formula, trace: list[frozenset[RoomAtom]]
) -> None:
    assert holds_by_progression(formula, trace) == holds_on(formula, trace)


@settings(max_examples=300)
@given(formula=formulas(max_leaves=8), trace=free_traces)
def test_the_normal_form_means_the_same(formula: Formula, trace: list[frozenset[RoomAtom]]) -> None:
    assert holds_on(simplify(formula), trace) == holds_on(formula, trace)


@settings(max_examples=300)
@given(formula=formulas(max_leaves=8), trace=world_traces)
def test_progressing_one_state_leaves_what_the_rest_must_satisfy(
    formula: Formula, trace: list[frozenset[RoomAtom]]
) -> None:
    """``formula`` holds on ``s0 s1 .. sn`` iff its progression through ``s0`` holds on
    ``s1 .. sn`` (or accepts the empty run when ``s0`` was the last state)."""
    after = progress(simplify(formula), trace[0])
    rest = holds_on(after, trace[1:]) if len(trace) > 1 else accepts_empty(after)
    assert rest == holds_on(formula, trace)


@settings(max_examples=300)
@given(first=formulas(max_leaves=4), second=formulas(max_leaves=4))
def test_equivalence_agrees_with_every_short_run(first: Formula, second: Formula) -> None:
    assert equivalent(first, second) == _agree_on_short_runs(first, second)


@settings(max_examples=200)
@given(formula=formulas(max_leaves=5))
def test_a_formula_is_equivalent_to_its_normal_form_and_rewrites(formula: Formula) -> None:
    rewrites = [simplify(formula), neg(neg(formula)), conj(formula, formula), disj(formula, FALSE)]
    for other in rewrites:
        assert equivalent(formula, other)
        assert _agree_on_short_runs(formula, other)


@pytest.mark.parametrize(
    ("first", "second", "same"),
    [
        ("& F C G ! R", "& G ! R F C", True),
        ("F & B F C", "F & C F B", False),
        ("F & | R Y F C", "F & | Y R F C", True),
        ("! F R", "G ! R", True),
        ("F G R", "G F R", True),  # on finite runs both say: the last state is red
        ("F C", "F & C F C", True),
        ("G ! R", "F ! R", False),
    ],
)
def test_known_pairs(first: str, second: str, same: bool) -> None:
    one, other = parse_formula(first), parse_formula(second)
    assert equivalent(one, other) is same
    assert _agree_on_short_runs(one, other) is same
