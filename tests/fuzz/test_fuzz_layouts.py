"""Layouts as attackers and clumsy users write them: any JSON, almost-right documents, text
cut short or nested thousands deep, random bytes in a file. Each is a world or a
:class:`LayoutError`; a world then plans within its budget."""

from __future__ import annotations

import tempfile
from pathlib import Path

from fuzzing import fuzz, time_bound
from hypothesis import given
from hypothesis import strategies as st
from strategies_fuzz import json_values, layout_documents, layout_texts

from draggn.errors import DraggnError, GoalError, LayoutError
from draggn.planning import PlanResult, plan
from draggn.server.layouts import world_from_text
from draggn.world import Goal, State, load_world, world_from_dict


def _plans_within_budget(state: State) -> None:
    """A world that loaded plans a goal about its own objects within a small budget."""
    if not state.layout.rooms:
        return
    goal = Goal.parse(f"agentInRoom {state.agent.name} {state.layout.rooms[-1].name}")
    try:
        result = plan(state, goal, timeout=5, max_nodes=5_000)
    except GoalError:  # names the goal cannot use are refused by name, not a traceback
        return
    assert isinstance(result, PlanResult)


@fuzz(150)
@given(document=st.one_of(layout_documents(), json_values))
def test_a_layout_document_is_a_world_or_a_layout_error(document: object) -> None:
    with time_bound():
        try:
            state = world_from_dict(document, source="fuzz")
        except LayoutError as error:
            assert str(error).startswith("fuzz"), error  # it names the source
            return
        assert isinstance(state, State)
        _plans_within_budget(state)


@fuzz(80)
@given(text=layout_texts())
def test_layout_text_is_a_world_or_a_layout_error(text: str) -> None:
    """What ``POST /api/world`` does with ``layout_text``: the CLI's reading of a file."""
    with time_bound():
        try:
            state = world_from_text(text)
        except LayoutError as error:
            assert "pasted layout" in str(error)
            return
        _plans_within_budget(state)


@fuzz(40)
@given(
    data=st.one_of(
        st.binary(max_size=300),
        layout_texts().map(lambda t: t.encode("utf-8", "surrogatepass")),
        st.sampled_from([b"\xff\xfe{}", b"\xef\xbb\xbf{}", b"{" * 100_000, b"[]" * 70_000]),
    )
)
def test_a_layout_file_of_any_bytes_is_a_world_or_a_draggn_error(data: bytes) -> None:
    with tempfile.TemporaryDirectory() as scratch, time_bound():
        path = Path(scratch) / "world.json"
        path.write_bytes(data)
        try:
            state = load_world(path)
        except DraggnError as error:
            assert str(error)
            return
        _plans_within_budget(state)
