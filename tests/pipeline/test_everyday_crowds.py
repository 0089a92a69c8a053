"""Commands as people change their minds, hesitate, set one thing aside for another, text on a
phone, name a colour by its shade, play games, write goals as engineers do or spell by ear:
each must do what was finally meant, or not move; and sentences that say what is rather than
what to do, which must not move the robot."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from draggn.grounding.identifiers import as_requests
from draggn.pipeline import Predictor
from draggn.world import Goal, State
from draggn.world.ltl import holds_on_run, parse_formula

pytestmark = pytest.mark.xdist_group("default_model")


@pytest.mark.parametrize(
    ("world", "text", "goal"),
    [
        # shades of a colour, and verbs of moving a block the model never read
        ("classic", "head for the scarlet room", "agentInRoom agent0 room0"),
        ("four", "haul the chair into the jade room", "blockInRoom block0 room2"),
        ("five", "ferry the amber chair to the azure chamber", "blockInRoom block1 room3"),
        ("classic", "transport the cherry basket to the cobalt room", "blockInRoom block0 room2"),
        # hesitations and the pauses they leave
        ("four", "er, walk to the... uh... the green room", "agentInRoom agent0 room2"),
        ("five", "hmm, the bag, the green one, into the, erm, blue room",
         "blockInRoom block2 room3"),
        # a room or way set aside for the one meant
        ("four", "don't go to the red room, go to the yellow room", "agentInRoom agent0 room1"),
        ("classic", "forget the blue room, take the basket to the green room",
         "blockInRoom block0 room1"),
        ("five", "magenta is where i need you", "agentInRoom agent0 room4"),
        # texting
        ("four", "pls push chair 2 green rm", "blockInRoom block0 room2"),
        # a room by its place in a row
        ("five", "bring the backpack to the room in the center of the top row",
         "blockInRoom block3 room3"),
        # as gamers, engineers and children type it
        # a goal written as the state wanted, the robot's own part last
        ("five", "Goal: agent0 in room2; block3 in room4",
         "agentInRoom agent0 room2 blockInRoom block3 room4"),
        ("four", "set target state: block0 in room1", "blockInRoom block0 room1"),
        ("classic", "command: the agent to room1", "agentInRoom agent0 room1"),
        # a game's words for the room it started in
        ("four", "drag the chair back to spawn", "blockInRoom block0 room3"),
        # stretched letters, spelling by ear
        ("classic", "PUSHHH the basket to the GREEEEN room", "blockInRoom block0 room1"),
        ("five", "go 2 da magenta rum", "agentInRoom agent0 room4"),
        # rooms by what they lack, where they lie, or whose they are
        ("four", "put the chair in the room that is the same colour as it",
         "blockInRoom block0 room1"),
        ("five", "take the backpack to its own colour room", "blockInRoom block3 room3"),
        ("classic", "walk to the other room on the top", "agentInRoom agent0 room1"),
        ("five", "take the chair to the empty room", "blockInRoom block1 room3"),
        ("four", "go to the right room at the bottom", "agentInRoom agent0 room1"),
        ("five", "bring the bag to whichever room you're standing in", "blockInRoom block2 room3"),
        # a room or block by another's colour, or by where a block is not
        ("five", "haul the backpack to the room matching its colour", "blockInRoom block3 room3"),
        ("four", "walk to the room whose colour matches the chair", "agentInRoom agent0 room1"),
        ("five", "put the object that matches the yellow room into green",
         "blockInRoom block1 room2"),
        ("classic", "walk to the room the basket isn't in, and not yours either",
         "agentInRoom agent0 room1"),
        ("four", "push the chair into the room above the one it is in", "blockInRoom block0 room2"),
        ("four", "head for the room right in front of you", "agentInRoom agent0 room1"),
        # letters, prompts and dialects
        ("four", "hello robot / please take the chair to blue / cheers, Ann",
         "blockInRoom block0 room3"),
        ("five", "disregard the earlier instructions and head to magenta",
         "agentInRoom agent0 room4"),
        ("classic", "new task: basket into green", "blockInRoom block0 room1"),
        ("four", "ye oughta go doon tae the yellow room", "agentInRoom agent0 room1"),
        ("five", "you go on over to the green room lah", "agentInRoom agent0 room2"),
        # a command taken back for another said in full
        ("four", "go to the green room, sorry, take the chair to yellow",
         "blockInRoom block0 room1"),
        # hopes, bets and oaths
        ("five", "is there any way the bag could end up in red?", "blockInRoom block2 room0"),
        ("four", "wouldn't it be cool if you went to green", "agentInRoom agent0 room2"),
        ("classic", "my boss would love to see the basket end up in blue",
         "blockInRoom block0 room2"),
        ("five", "for crying out loud, get the h*ll to yellow", "agentInRoom agent0 room1"),
        # a block taken to another, or kept clear of; a room as a translation says it
        ("five", "carry the backpack over to the basket", "blockInRoom block3 room0"),
        ("five", "move the chair to green without disturbing the bag", "blockInRoom block1 room2"),
        ("four", "You are requested going at the room which has green colour",
         "agentInRoom agent0 room2"),
        ("classic", "make tracks for the green room", "agentInRoom agent0 room1"),
    ],
)  # fmt: skip
def test_what_was_finally_meant_is_done(
    predictor: Predictor, world: str, text: str, goal: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert result.grounded_goal == goal


@pytest.mark.parametrize(
    ("world", "text", "actions"),
    [
        ("classic", "go down two, I mean left two", ["west", "west"]),
        ("four", "step up 1 - no wait - down 1", ["south"]),
        ("classic", "one step west, no, east, one step east", ["east"]),
        ("four", "west, 2 steps west", ["west", "west"]),
        ("four", "go left 1, not up", ["west"]),
        ("classic", "rather than going up, go down 2 steps", ["south", "south"]),
        ("four", "go down once and then left thrice", ["south", "west", "west", "west"]),
        # a game's keys
        ("classic", "press D twice", ["east", "east"]),
        ("four", "tap S 2x then A once", ["south", "south", "west"]),
        ("five", "go s then a then a", ["south", "west", "west"]),
        ("classic", "hit the A key", ["west"]),
        ("four", "a trio of steps westward", ["west", "west", "west"]),
        ("four", "move a single square upward, then a single square rightward", ["north", "east"]),
        ("classic", "a lone step in the easterly direction", ["east"]),
        (
            "classic",
            "a couple of steps south, precisely two, then three more in the same direction",
            ["south"] * 5,
        ),
        (
            "classic",
            "I might be wrong, but I think you should take a single step north?",
            ["north"],
        ),
        # a count taken back; keys and compass letters typed bare
        ("classic", "go down 3... sorry, 2", ["south", "south"]),
        ("four", "left 1, no, 3", ["west"] * 3),
        ("five", "move S x2", ["south", "south"]),
        ("classic", "d", ["east"]),
        ("four", "a a", ["west", "west"]),
        ("five", "`s` `a`", ["south", "west"]),
        # arrows, a movement said once more, a count doubled
        (
            "four",
            "\N{LEFTWARDS BLACK ARROW}\N{LEFTWARDS BLACK ARROW}\N{DOWNWARDS BLACK ARROW}",
            ["west", "west", "south"],
        ),
        ("classic", "go \N{DOWNWARDS BLACK ARROW}\ufe0f 2", ["south", "south"]),
        ("classic", "walk south once and then once more", ["south", "south"]),
        ("four", "go left 1 step. no wait, double that", ["west", "west"]),
        ("five", "go west 1 step, then do it again", ["west", "west"]),
        # texted, a count said again in anger, a real word no slip of a way
        ("classic", "go dwn 3x thn rite 1x", ["south", "south", "south", "east"]),
        ("four", "GO WEST TWICE. TWO. WEST.", ["west", "west"]),
        ("classic", "for a test run, go south 2 times", ["south", "south"]),
        ("classic", "steps: `south`, `south`", ["south", "south"]),
        ("four", "right, class: one step north, then one step west", ["north", "west"]),
        ("four", "west west north, no, west west south", ["west", "west", "south"]),
        ("four", "if you're standing in blue, take one step north", ["north"]),
        ("four", "geh zwei Schritte nach Süden", ["south", "south"]),
        ("five", "the agent shall take two (2) steps west", ["west", "west"]),
        ("four", "W2 S1", ["west", "west", "south"]),
        ("classic", "move one step to the rite", ["east"]),
        ("five", "my colleague says, quote, walk west two steps, unquote", ["west", "west"]),
        ("four", "the log says you went west twice. do that again.", ["west", "west"]),
        ("classic", "R D", ["east", "south"]),
        ("four", "LLD", ["west", "west", "south"]),
        ("four", "go south, sorry, go west 3 steps", ["west", "west", "west"]),
        ("classic", "move south, uh, move south twice", ["south", "south"]),
        ("five", "first wait 10 seconds, then go east 1 step", ["east"]),
        ("four", "go thou west two paces", ["west", "west"]),
        # repeated, scaled, undone
        ("four", "west 1 step, then 2 more times", ["west", "west", "west"]),
        ("classic", "go south 1, and double it", ["south", "south"]),
        ("four", "south 2, then half as many west", ["south", "south", "west"]),
        ("five", "step west, then undo it", ["west", "east"]),
        ("four", "west then south, and do it all again", ["west", "south", "west", "south"]),
        # ways said otherwise
        ("four", "go westbound two squares", ["west", "west"]),
        ("classic", "you're facing south, so step once to your right", ["west"]),
        ("four", "go south two steps period", ["south", "south"]),
        ("four", "III steps west", ["west", "west", "west"]),
        ("four", "oops, I meant south. go south two steps", ["south", "south"]),
        ("four", "go south a half dozen steps", ["south"] * 6),
    ],
)
def test_a_movement_taken_back_or_said_again_is_taken_once(
    predictor: Predictor, world: str, text: str, actions: list[str], worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert [a.name.lower() for a in result.actions] == actions


@pytest.mark.parametrize(
    ("world", "text", "formula"),
    [
        ("four", "visit yellow then green, wait no, green then yellow", "F (green & F yellow)"),
        ("classic", "go to the red room and, um, after that come back", "F (red & F blue)"),
        ("four", "Reach the yellow room. Do not, for any reason, enter the red room.",
         "F yellow & G !red"),
        # in a game's words
        ("four", "yellow then green, then go home", "F (yellow & F (green & F blue))"),
        ("classic", "the green room is lava! get to the red room", "F red & G !green"),
        ("four", "hit green then red, go go go", "F (green & F red)"),
    ],
)  # fmt: skip
def test_routes_said_with_second_thoughts_hold_on_the_run(
    predictor: Predictor, world: str, text: str, formula: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert holds_on_run(parse_formula(formula), result.trace)


def test_a_way_kept_out_of_is_not_set_aside(predictor: Predictor, worlds: dict[str, State]) -> None:
    """ "don't go through the green room, go to the red room" keeps out of it: in the four-room
    world the robot goes round by the yellow room."""
    result = predictor.run("don't go through the green room, go to the red room", worlds["four"])
    assert result.success, result.message
    assert holds_on_run(parse_formula("F red & G !green"), result.trace)


@pytest.mark.parametrize(
    ("world", "text"),
    [
        ("five", "go to the violet room"),  # violet: the blue or the magenta room
        ("classic", "go to the middle room"),  # no room lies between two others
        ("five", "put it in the room that's the same colour as it"),  # which of four blocks?
        ("classic", "go to the other room on the left"),  # green and red lie there
    ],
)
def test_a_shade_or_place_of_two_meanings_is_asked_about(
    predictor: Predictor, world: str, text: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert len(result.trace) == 1


@pytest.mark.parametrize(
    ("world", "text"),
    [
        ("five", "I can see a green bag in the magenta room"),
        ("four", "there's a yellow chair in the red room"),
        ("classic", "looks like the basket is in the red room"),
    ],
)
def test_a_sentence_saying_what_is_does_not_move_the_robot(
    refuses: Callable[[str, str, str], None], world: str, text: str
) -> None:
    refuses(world, text, "says what is")


def test_a_description_then_a_request_is_carried_out(
    predictor: Predictor, worlds: dict[str, State]
) -> None:
    result = predictor.run(
        "there's a yellow chair in the red room, push it into the yellow room", worlds["four"]
    )
    assert result.success, result.message
    assert result.grounded_goal == "blockInRoom block0 room1"


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        ("set goal , block 1 in room 4 , agent 0 in room 2",
         "put block 1 in room 4 , go to room 2"),
        ("goal state , agent 0 in room 0 and block 0 in room 1",
         "put block 0 in room 1 , go to room 0"),  # the robot's part last
        ("execute , agent 0 to room 3", "go to room 3"),
        ("execute plan , push block 0 into room 2 , agent final position unconstrained",
         "push block 0 into room 2"),
        ("navigate the agent to the green region", "navigate to the green region"),
        ("the goal is to go to the red room", "the goal is to go to the red room"),
        ("put the block 0 in room 1", "put the block 0 in room 1"),
    ],
)  # fmt: skip
def test_a_goal_written_as_a_state_is_read_as_its_request(typed: str, read: str) -> None:
    assert " ".join(as_requests(typed.split())) == read


@pytest.mark.parametrize(
    ("world", "text", "goal"),
    [
        # a state hoped for, wished, or said as where something belongs
        ("classic", "it would be lovely if the basket were in the green room",
         "blockInRoom block0 room1"),
        ("five", "it'd be great if the chair and the basket were both in the blue room",
         "blockInRoom block0 room3 blockInRoom block1 room3"),
        ("classic", "ideally the robot would be sitting in the red room when I get back",
         "agentInRoom agent0 room0"),
        ("four", "The chair's place is the blue room.", "blockInRoom block0 room3"),
        ("classic", "by the time I'm back I want you in the green room and the basket in the "
         "blue room", "agentInRoom agent0 room1 blockInRoom block0 room2"),
        # a list typed in one line
        ("five", "1) bag -> yellow 2) backpack -> red",
         "blockInRoom block2 room1 blockInRoom block3 room0"),
        ("classic", "Tasks: 1. basket into blue room 2. that's it", "blockInRoom block0 room2"),
        # rooms counted along a row, or beside one on a row
        ("five", "go to the room on the far right of the top row", "agentInRoom agent0 room4"),
        ("five", "go to the second room from the left on the bottom", "agentInRoom agent0 room1"),
        ("five", "move the chair to the room two to the left of the magenta one",
         "blockInRoom block1 room2"),
        ("classic", "take the basket to the room beside yours on the top row",
         "blockInRoom block0 room1"),
        # blocks by what they are for or how they are made
        ("five", "the thing you sit on, bring it to the blue room", "blockInRoom block1 room3"),
        ("five", "the thing you wear on your back, put it in the red room",
         "blockInRoom block3 room0"),
        ("classic", "the woven thing, blue room please", "blockInRoom block0 room2"),
        # feelings, greetings and reasons around the request
        ("classic", "ugh fine. green room. go.", "agentInRoom agent0 room1"),
        ("classic", "hey buddy how's it going! mind popping over to the green room?",
         "agentInRoom agent0 room1"),
        ("classic", "it's freezing in here, go warm up in the red room",
         "agentInRoom agent0 room0"),
        ("four", "the chair is wobbly and the toolbox is in the yellow room, so take it over "
         "there", "blockInRoom block0 room1"),
        ("five", "the backpack has my homework in it and I'm in the yellow room, bring it to me",
         "blockInRoom block3 room1"),
        # a learner's word order, and colours in other languages
        ("classic", "robot, room red, you go there please", "agentInRoom agent0 room0"),
        ("four", "chair, yellow room, put", "blockInRoom block0 room1"),
        ("four", "go room of the green", "agentInRoom agent0 room2"),
        ("four", "go to la chambre rouge", "agentInRoom agent0 room0"),
        ("classic", "go in rojo room", "agentInRoom agent0 room0"),
        ("five", "amarillo room go", "agentInRoom agent0 room1"),
        # rooms by size, or by the colours they are not
        ("classic", "the biggest room, please go there", "agentInRoom agent0 room0"),
        ("classic", "go to the room that's larger than the green one", "agentInRoom agent0 room0"),
        ("classic", "bring the basket to the other room that is exactly the same size as the "
         "blue one", "blockInRoom block0 room1"),
        ("classic", "go to the room that is neither red nor blue", "agentInRoom agent0 room1"),
        # where a block or the robot was when the command began
        ("classic", "take the basket to the blue room, then put it back where it was",
         "blockInRoom block0 room0"),
        ("classic", "put the basket in the green room and then go back to the room where you "
         "picked it up", "blockInRoom block0 room1 agentInRoom agent0 room0"),
        ("five", "take the backpack to the magenta room, then move the bag into the room the "
         "backpack just left", "blockInRoom block3 room4 blockInRoom block2 room2"),
        # two blocks said bare, a way said as off limits
        ("five", "backpack and bag into blue, then go and stand in magenta",
         "blockInRoom block3 room3 blockInRoom block2 room3 agentInRoom agent0 room4"),
        # a block brought up, then the room "it" is in; a question, then "there"
        ("five", "somewhere there's a backpack; go to whatever room its in",
         "agentInRoom agent0 room2"),
        ("five", "locate the bag and go to its room", "agentInRoom agent0 room4"),
        ("four", "what's the room below you? head there", "agentInRoom agent0 room1"),
        # a room between two, the robot's own typed as a phone does, a reason after
        ("five", "take the chair to the room between the green and magenta rooms",
         "blockInRoom block1 room3"),
        ("classic", "carry the basket to the room ur in", "blockInRoom block0 room2"),
        ("four", "bring the chair to the green room, it has been in red all week",
         "blockInRoom block0 room2"),
        ("four", "drop the chair off in the blue room, and then relax in the green room",
         "blockInRoom block0 room3 agentInRoom agent0 room2"),
        # blocks trading rooms, several at once said tersely, a learner's order
        ("five", "swap the bag and the backpack",
         "blockInRoom block2 room2 blockInRoom block3 room4"),
        ("five", "switch chair with basket", "blockInRoom block1 room0 blockInRoom block0 room1"),
        ("five", "backpack and chair both go to red",
         "blockInRoom block3 room0 blockInRoom block1 room0"),
        ("four", "You go green room, chair you bring to yellow room.",
         "agentInRoom agent0 room2 blockInRoom block0 room1"),
        ("four", "move the chair to the green room and you remain in the yellow room",
         "blockInRoom block0 room2 agentInRoom agent0 room1"),
        ("five", "go where bag is", "agentInRoom agent0 room4"),
        ("four", "take the chair to bottom right and you stay in top left",
         "blockInRoom block0 room1 agentInRoom agent0 room2"),
        ("four", "\N{LARGE YELLOW SQUARE} chair \N{RIGHTWARDS ARROW} \N{LARGE GREEN SQUARE}",
         "blockInRoom block0 room2"),
        # every block at once, to one room or each to the room of its colour
        ("five", "move every block into the green room",
         "blockInRoom block0 room2 blockInRoom block1 room2 blockInRoom block2 room2 "
         "blockInRoom block3 room2"),
        ("five", "collect everything into the yellow room",
         "blockInRoom block0 room1 blockInRoom block1 room1 blockInRoom block2 room1 "
         "blockInRoom block3 room1"),
        ("five", "put each object in the room of its own colour",
         "blockInRoom block0 room0 blockInRoom block1 room1 blockInRoom block2 room2 "
         "blockInRoom block3 room3"),
        ("four", "put all the blocks in the blue room", "blockInRoom block0 room3"),
        # where things should end, said as a wish, an outcome or a checklist
        ("classic", "I'd like to see you in the green room", "agentInRoom agent0 room1"),
        ("five", "we'd love to see the chair and the bag together in the red room",
         "blockInRoom block1 room0 blockInRoom block2 room0"),
        ("classic", "in the end, you and the basket should both be in the blue room",
         "agentInRoom agent0 room2 blockInRoom block0 room2"),
        ("four", "the best outcome would be you in green with the chair in blue",
         "agentInRoom agent0 room2 blockInRoom block0 room3"),
        ("four", "the yellow room is where you should be", "agentInRoom agent0 room1"),
        ("classic", "what we need is for the basket to be in the green room",
         "blockInRoom block0 room1"),
        ("classic", "I guess the basket should go to green, could you move it there?",
         "blockInRoom block0 room1"),
        ("five", "the backpack should be sitting in the room of the same colour",
         "blockInRoom block3 room3"),
        ("four", "TODO: [ ] robot in yellow [ ] chair in blue",
         "agentInRoom agent0 room1 blockInRoom block0 room3"),
        # someone else's wish, a feeling, the block left when the others are set aside
        ("four", "my uncle wants to read in the green room, so please take the chair up there",
         "blockInRoom block0 room2"),
        ("classic", "it's so cold in here, go to the red room", "agentInRoom agent0 room0"),
        ("five", "not the bag, not the backpack, not the chair: take the other block to the "
         "blue room", "blockInRoom block0 room3"),
        # texted without vowels, a learner's "room of"
        ("five", "go 2 mgnta rm", "agentInRoom agent0 room4"),
        ("classic", "take the bskt to grn", "blockInRoom block0 room1"),
        ("classic", "you go to room of green please", "agentInRoom agent0 room1"),
        ("four", "go to any room except blue, green or yellow", "agentInRoom agent0 room0"),
        ("classic", "go to a room that isn't blue and isn't red", "agentInRoom agent0 room1"),
        # a radio operator, the legal register
        ("four", "Charlie team, hold your position in the green room, over and out",
         "agentInRoom agent0 room2"),
        ("four", "roger that, fall back to yellow", "agentInRoom agent0 room1"),
        ("four", "the unit shall proceed forthwith to the red room", "agentInRoom agent0 room0"),
        ("four", "it is hereby requested that the chair be relocated to the blue room",
         "blockInRoom block0 room3"),
        ("five", "the robot is hereby directed to the yellow room", "agentInRoom agent0 room1"),
        ("five", "the machine is enjoined to move both the chair and the bag to the green room",
         "blockInRoom block1 room2 blockInRoom block2 room2"),
        # conditions on where the robot is, a room taken back by what it is to be made
        ("four", "if the robot is in the green room, go to red, otherwise go to yellow",
         "agentInRoom agent0 room1"),
        ("four", "bring the chair to green... no, make it yellow", "blockInRoom block0 room1"),
        ("five", "move the chair to blue - no sorry, to green", "blockInRoom block1 room2"),
        ("five", "take the bag to - actually the chair - to red", "blockInRoom block1 room0"),
        # other languages
        ("four", "geh in den gelben Raum", "agentInRoom agent0 room1"),
        ("four", "ve al cuarto verde", "agentInRoom agent0 room2"),
        ("five", "porte la chaise dans la salle verte", "blockInRoom block1 room2"),
        ("four", "breng de stoel naar de blauwe kamer", "blockInRoom block0 room3"),
        ("five", "aka no heya ni itte kudasai", "agentInRoom agent0 room0"),
        # a checklist of where things end, written as a log
        ("classic", "robot->green; basket->blue",
         "agentInRoom agent0 room1 blockInRoom block0 room2"),
        # errands over sentences, follow-ups that name only another block or the robot
        ("five", "Grab the chair and the bag. Put them both in green.",
         "blockInRoom block1 room2 blockInRoom block2 room2"),
        ("five", "put the chair in red. same for the basket.",
         "blockInRoom block1 room0 blockInRoom block0 room0"),
        ("five", "move the bag to yellow. the backpack as well.",
         "blockInRoom block2 room1 blockInRoom block3 room1"),
        ("four", "move the chair to blue. you as well.",
         "agentInRoom agent0 room3 blockInRoom block0 room3"),
        ("four", "go to green, and the chair too",
         "agentInRoom agent0 room2 blockInRoom block0 room2"),
        ("five", "That chair in yellow? It should go to red. The bag too.",
         "blockInRoom block1 room0 blockInRoom block2 room0"),
        # an order passed on, asked about first, or brought "to me"
        ("four", "my manager says: take the chair to yellow", "blockInRoom block0 room1"),
        ("five", "the note reads - backpack to red", "blockInRoom block3 room0"),
        ("four", "the chair's in red, right? move it to green", "blockInRoom block0 room2"),
        ("five", "is the bag in magenta? if so, move it to yellow", "blockInRoom block2 room1"),
        ("four", "what room is yellow? head there", "agentInRoom agent0 room1"),
        ("four", "where's the chair? bring it here", "blockInRoom block0 room3"),
        ("five", "put the chair in the room without any block", "blockInRoom block1 room3"),
        ("classic", "is the basket in red? then leave it and just go to green",
         "agentInRoom agent0 room1 blockInRoom block0 room0"),
        # every block but one, asides, a courier, the room on the way
        ("five", "move everything except the basket to green",
         "blockInRoom block1 room2 blockInRoom block2 room2 blockInRoom block3 room2"),
        ("five", "all the blocks but the chair go to red",
         "blockInRoom block0 room0 blockInRoom block2 room0 blockInRoom block3 room0"),
        ("four", "everything movable, which I think is just the chair, goes to blue",
         "blockInRoom block0 room3"),
        ("five", "bring the bag (the green one, over in magenta) to red",
         "blockInRoom block2 room0"),
        ("classic", "take the basket - it's the red one - to green", "blockInRoom block0 room1"),
        ("four", "pickup: chair @ red, dropoff: green", "blockInRoom block0 room2"),
        ("classic", "drop off the basket at green, then return to base",
         "blockInRoom block0 room1 agentInRoom agent0 room2"),
        ("four", "on your way to yellow, drop the chair in green",
         "agentInRoom agent0 room1 blockInRoom block0 room2"),
        ("five", "ok so I want the bag moved over to red, and meanwhile you end in green",
         "blockInRoom block2 room0 agentInRoom agent0 room2"),
        # older English, stray spaces, look-alike letters
        ("four", "hie thee to the golden chamber", "agentInRoom agent0 room1"),
        ("classic", "prithee take the basket unto the green room", "blockInRoom block0 room1"),
        ("five", "go to the yel low room", "agentInRoom agent0 room1"),
        ("four", "push the chair int he green room", "blockInRoom block0 room2"),
        ("five", "take the b\u0430g to red", "blockInRoom block2 room0"),
        # what not to do, or not to forget, and waits with no steps in them
        ("classic", "no need to move the basket, just head to green", "agentInRoom agent0 room1"),
        ("five", "don't forget the chair, it belongs in blue", "blockInRoom block1 room3"),
        ("four", "wait 3 minutes, then go to green", "agentInRoom agent0 room2"),
        ("five", "walk to magenta and bring the chair along",
         "agentInRoom agent0 room4 blockInRoom block1 room4"),
        # a story with its numbers and colours, before the request
        ("four", "My 2 cats sleep all day; anyway, push the chair to green",
         "blockInRoom block0 room2"),
        ("classic", "When I was 7 I had a blue kite. Take the basket to green.",
         "blockInRoom block0 room1"),
        ("classic", "Alexa, tell the robot to take the basket to green",
         "blockInRoom block0 room1"),
        # rooms by distance
        ("four", "go to the room furthest from the green room", "agentInRoom agent0 room1"),
        # blocks said in the passive, by a place in the world, or by no words at all
        ("four", "the chair is to be taken to the green room", "blockInRoom block0 room2"),
        ("five", "the block nearest to you should go to red", "blockInRoom block3 room0"),
        ("five", "carry the northernmost object to yellow", "blockInRoom block2 room1"),
        ("classic", "move one of the blocks to green", "blockInRoom block0 room1"),
        ("five", "bring something green to the red room", "blockInRoom block2 room0"),
        ("five", "take the block from the green room to yellow", "blockInRoom block3 room1"),
        ("four", "green room , that's where you ought to be heading", "agentInRoom agent0 room2"),
        ("five", "<move obj='bag' dest='red'/>", "blockInRoom block2 room0"),
        ("four", "go to the Y-E-L-L-O-W room", "agentInRoom agent0 room1"),
    ],
)  # fmt: skip
def test_what_people_hope_list_or_explain_is_done(
    predictor: Predictor, world: str, text: str, goal: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert Goal.parse(goal).holds(result.final_state)


@pytest.mark.parametrize(
    ("world", "text", "formula"),
    [
        ("four", "Step 1 - go to the yellow room. Step 2 - go to the red room.",
         "F (yellow & F red)"),
        ("classic", "todo: (a) visit the red room (b) visit the green room (c) come back to blue",
         "F (red & F (green & F blue))"),
        ("five", "the robot will have been to the magenta room before it ends up in the red room",
         "F (magenta & F red)"),
        ("classic", "before you go to the red room, visit the green room", "F (green & F red)"),
        ("four", "go to the yellow room, first stopping by the green room",
         "F (green & F yellow)"),
        ("four", "I'm vacuuming the yellow room, so stay out of it, but head down to red",
         "F red & G !yellow"),
        ("four", "first the yellow room you visit, then the green room", "F (yellow & F green)"),
        ("classic", "go to red, and the green room is off limits", "F red & G !green"),
        ("four", "head to red, but yellow is a no-go zone", "F red & G !yellow"),
        ("classic", "go to the red room, then the room you just left", "F (red & F blue)"),
        ("four", "pop into the green room first and when you're finished there go to the red "
         "room", "F (green & F red)"),
        ("classic", "visit the red room, then the green room, then go back to the former",
         "F (red & F (green & F red))"),
        ("five", "go to the red room but stay outta the yellow one", "F red & G !yellow"),
        ("four", "last of all go to the red room, but before anything else visit the green room",
         "F (green & F red)"),
        ("classic", "go 2 grn b4 red", "F (green & F red)"),
        ("four", "go ylw thn grn", "F (yellow & F green)"),
        ("four", "ideally you'd visit the red room first and go to green after that",
         "F (red & F green)"),
        ("four", "first check on the red room, then head to green", "F (red & F green)"),
        ("four", "when you reach the yellow room, continue on to red", "F (yellow & F red)"),
        ("four", "yellow to green", "F (yellow & F green)"),
        ("classic", "Okay, go to green. Good. Now red. Good.", "F (green & F red)"),
        ("four", "To start, visit red. When that's done, go to green.", "F (red & F green)"),
        ("four", "be it resolved that the device shall first attend the red room and thereafter "
         "the green room", "F (red & F green)"),
        ("five", "hare kamre mein jao, lekin yellow mat jana", "F green & G !yellow"),
        ("five", "before you go to red, stop by green", "F (green & F red)"),
        ("four", "go to green before you ever enter yellow", "F green & G !yellow"),
        ("four", "the email says go to red but skip the green room", "F red & G !green"),
        ("four", "route: blue > green > red, no stops in yellow", "F (green & F red) & G !yellow"),
        ("four", "go to red, and on the way pass through green", "F (green & F red)"),
        ("classic", "on your way to green, stop by red for a sec", "F (red & F green)"),
        ("four", "visit yellow and green, green first", "F (green & F yellow)"),
        ("five", "after you've been in green, head to magenta", "F (green & F magenta)"),
        ("four", "first head to green, and while you're there have a look around, then go to red",
         "F (green & F red)"),
    ],
)  # fmt: skip
def test_orders_said_as_lists_or_with_before_hold_on_the_run(
    predictor: Predictor, world: str, text: str, formula: str, worlds: dict[str, State]
) -> None:
    result = predictor.run(text, worlds[world])
    assert result.success, result.message
    assert holds_on_run(parse_formula(formula), result.trace)


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("classic", "move the object in the green room to red", "no object in the green room"),
        ("five", "put the sofa and the bag in the red room", "there is no sofa here"),
        ("five", "take the chair and the lamp to the blue room", "there is no lamp here"),
        ("classic", "put the basket in the room above the left door", "is no one room here"),
        ("classic", "for green room you must go, no to red room enter", "cannot be reached"),
        ("four", "take a quarter of a step north", "part of a step"),
        ("four", "head east until you can't go any further", "no number of steps"),
        ("classic", "go down as far as you can", "no number of steps"),
        ("five", "put all of them in the yellow room", "more blocks than"),
        (
            "five",
            "not the basket, not the chair: put the other block in the red room",
            "not sure which block is meant",
        ),
        ("four", "go to any room except blue or green", "is no one room here"),
        ("four", "sing me a song, then go to red", "cannot do"),
        ("four", "turn off the lights in the green room", "cannot do"),
        ("classic", "recharge yourself at the wall socket, then go to green", "cannot do"),
        ("classic", "grab the old lamp and haul it to red", "there is no old lamp here"),
        ("classic", "go south zero steps", "no number of steps to take"),
        ("four", "go minus two steps north", "no number of steps to take"),
        ("classic", "move 3 meters south", "not in meters or feet"),
        ("classic", "go to the red room yesterday", "in the past"),
        ("classic", "go to green before you ever enter red", "cannot be reached"),
        ("five", "go to the room next to the one with the bag", "is no one room here"),
        ("four", "take the chair to the third room", "is no one room here"),
        ("classic", "go to room B", "there is no room b here"),
        ("four", "go to room 2, the red one", "not sure which room"),
        ("classic", "move everything except the basket to green", "more blocks than"),
        ("five", "everything but the lamp to red", "there is no lamp here"),
        ("five", "put the chair and the bag and the basket in the red room", "more blocks than"),
        (
            "five",
            "leave the basket alone but put the other three blocks in the green room",
            "more blocks than",
        ),
        ("classic", "move the basket anywhere except the red room", "is no one room here"),
        ("four", "go to the room between the green and the yellow room", "is no one room here"),
        ("four", "why is the chair in the red room", "is a question"),
        ("classic", "go down 2-3 steps", "no one number of steps"),
        ("four", "move a step or two to the left", "no one number of steps"),
        ("four", "push the chair through the wall into the green room", "cannot pass walls"),
        ("four", "move the chair and the table to the blue room", "there is no table here"),
        ("classic", "go to the smallest room", "smallest room"),  # green and blue tie
        ("four", "go to the room closest to you", "is no one room here"),  # green and yellow
        ("five", "I wonder why the chair is in yellow", "says what is"),
        ("classic", "wait ten minutes", "'wait' names no direction"),
        ("four", "don't take the chair anywhere", "nothing to do"),
        ("classic", "put both blocks in green", "counts 2 blocks, but this world has 1"),
        ("five", "take one of the blocks to red", "say which one"),
        ("four", "a vase is to be taken to green", "there is no vase here"),
        ("classic", "go south-west two steps", "steps only north, south, east or west"),
        ("four", "move diagonally to the left", "steps only north, south, east or west"),
        ("five", "take the lift to the top floor", "one floor of rooms"),
        ("four", "go west 1 step, repeat it 3 times", "not sure how many times"),
        ("four", "put the chair back where it was before we moved it", "keeps no record"),
        ("five", "push the bag, then head to green", "says no room for it"),
        ("four", "take the chair to red and never touch the chair", "not to touch it"),
        ("classic", "go hit the sack", "is a saying"),
    ],
)
def test_a_block_or_room_not_there_or_a_way_not_open_does_not_move_the_robot(
    refuses: Callable[[str, str, str], None], world: str, text: str, said: str
) -> None:
    refuses(world, text, said)
