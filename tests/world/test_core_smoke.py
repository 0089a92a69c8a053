"""The classic world as the spec describes it (spec §2)."""

from draggn.constants import Action, Color, Direction
from draggn.world import Goal, State, true_propositions


def test_classic_instance_matches_spec(classic: State) -> None:
    layout = classic.layout
    assert [(r.name, r.top, r.left, r.bottom, r.right, r.color) for r in layout.rooms] == [
        ("room0", 4, 0, 0, 8, Color.RED),
        ("room1", 8, 0, 4, 4, Color.GREEN),
        ("room2", 8, 4, 4, 8, Color.BLUE),
    ]
    assert [d.cells() for d in layout.doors] == [[(6, 4)], [(2, 4)]]
    assert (classic.agent.x, classic.agent.y, classic.agent.direction) == (6, 6, Direction.SOUTH)
    assert true_propositions(classic) == ["agentInRoom agent0 room2", "blockInRoom block0 room0"]


def test_walk_through_door_into_red_room(classic: State) -> None:
    final = classic.run([Action.SOUTH] * 4)[-1]
    assert final.agent.cell == (6, 2), str(final)
    assert Goal.parse("agentInRoom agent0 room0").holds(final)
