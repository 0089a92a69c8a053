"""Commands taken back in part or in full, blocks told apart by colour or by the room they
stand in, and the voices of batches fifty-seven to sixty (Scots, Jamaican English, Hindi
typed in Latin letters, the legal register, counting out loud; Australians, Swahili and
Sheng, Spanglish, estate agents, knitters)."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from draggn.grounding.references import misplaced_block_problem, resolve_holding
from draggn.language.rephrasing import without_wrappers
from draggn.language.segmentation import segment_command
from draggn.world import State


@pytest.mark.parametrize(
    ("text", "parts"),
    [
        # blocks told apart by their colours where the shape word says nothing
        ("put the red block in the green room and the yellow block in the magenta room", 2),
        ("move the red object to the green room and the yellow object to the magenta room", 2),
        # ... and one block said twice is one goal (the readers of contradictions judge it)
        ("put the red block in the green room and the red block in the magenta room", 1),
        ("put the chair in the blue room and the basket in the green room", 2),
    ],
)
def test_blocks_sent_to_rooms_are_told_apart_by_colour(text: str, parts: int) -> None:
    assert len(segment_command(text)) == parts


@pytest.mark.parametrize(
    ("world", "text", "read"),
    [
        ("classic", "move the basket in the red room to the blue room",
         "move the red basket to the blue room"),
        ("five", "move the chair in the yellow room to the blue room",
         "move the yellow chair to the blue room"),
        # the room a block is put in is its goal, not where it stands
        ("classic", "put the basket in the red room", "put the basket in the red room"),
    ],
)  # fmt: skip
def test_a_block_named_by_its_shape_and_room_is_that_block(
    world: str, text: str, read: str, worlds: dict[str, State]
) -> None:
    words, _ = resolve_holding(text.split(), worlds[world])
    assert " ".join(words) == read


@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("classic", "move the basket in the green room to the blue room",
         "no basket in the green room here; the only block is a red basket, in the red room"),
        ("five", "move the chair in the red room to the blue room",
         "a yellow chair, in the yellow room"),
    ],
)  # fmt: skip
def test_a_block_named_by_a_room_it_is_not_in_is_not_here(
    world: str, text: str, said: str, worlds: dict[str, State]
) -> None:
    problem = misplaced_block_problem(text.split(), worlds[world])
    assert problem is not None and said in problem


@pytest.mark.parametrize(
    ("typed", "read"),
    [
        # a likeness after a comma, however long, asks for nothing
        ("go through the green room and on to the red room , like a bee working one patch "
         "then the next", "go through the green room and on to the red room"),
        ("go to the red room , same as moving a swarm into a new box", "go to the red room"),
        # a count said out loud up to the one meant
        ("go south : 1 , 2 , 3 , 4 , 5 steps", "go south : 5 steps"),
        ("go 1 , 2 , 3 steps west", "go 3 steps west"),
        ("go 1 , 3 , 5 steps west", "go 1 , 3 , 5 steps west"),  # no count up by one
        # a learner's verb last, with no comma before it
        ("the chair red room take", "take the chair red room"),
        # a room called by its colour
        ("move the block to the room designated purple", "move the block to the purple room"),
    ],
)  # fmt: skip
def test_what_asks_for_nothing_more_is_read_away(typed: str, read: str) -> None:
    assert " ".join(without_wrappers(typed.split())) == read


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "meant"),
    [
        # taken back in part, several times, or all but what follows
        ("four", "Five steps, no, four steps south and then one step west",
         "actions:south,south,south,south,west"),
        ("four", "Go eight, no, seven steps south",
         "actions:south,south,south,south,south,south,south"),
        ("five", "Put the bag, I mean the green bag, in the blue room, no, the green room",
         "goal:blockInRoom block2 room2"),
        ("classic", "go to the red room, never mind, go to the green room",
         "goal:agentInRoom agent0 room1"),
        # two blocks by colour, and a block by its shape and room
        ("five", "put the red block in the green room and the yellow block in the magenta room",
         "goal:blockInRoom block0 room2 blockInRoom block1 room4"),
        ("classic", "move the basket in the red room to the blue room",
         "goal:blockInRoom block0 room2"),
        # voices
        ("classic", "Walk one step go east, den one step go south", "actions:east,south"),
        ("classic", "Nuh badda go inna di green room, jus reach di red room",
         "ltl:F red & G !green"),
        ("four", "Shub di chair inna di yellow room", "goal:blockInRoom block0 room1"),
        ("five", "Gan tae the yella room but dinnae go near the magenta room",
         "ltl:F yellow & G !magenta"),
        ("classic", "Teen steps south chalo, phir ek step west",
         "actions:south,south,south,west"),
        ("four", "Yellow room mein jaake ruk jao", "goal:agentInRoom agent0 room1"),
        ("four", "Red room jao but yellow room mein bilkul mat ghusna", "ltl:F red & G !yellow"),
        ("four", "Woh chair ko yellow room mein le jao", "goal:blockInRoom block0 room1"),
        ("five", "Ek step upar jao", "actions:north"),
        ("five", "The robot shall take one (1) step north, followed by one (1) step west, and "
         "shall then halt.", "actions:north,west"),
        ("four", "The robot shall execute precisely two (2) steps south, then one (1) step "
         "west, and no other movement.", "actions:south,south,west"),
        ("four", "steer clear of the yellow room and go to the red room", "ltl:F red & G !yellow"),
        ("five", "Take one step east and then one south, slow, you'll spook the hive",
         "actions:east,south"),
        # "right ," opening a request for a room or a block is no step right
        ("classic", "Right, nip down to the red room, I'll need you there",
         "actions:south,south,south"),
        ("classic", "righto, shove the basket into the green room, no worries",
         "goal:blockInRoom block0 room1"),
        ("five", "right, down, right", "actions:east,south,east"),
        # Australians
        ("classic", "head south three steps mate, she'll be right", "actions:south,south,south"),
        ("four", "go west four steps, easy as", "actions:west,west,west,west"),
        # Swahili and Sheng, Spanglish, a child's spelling
        ("classic", "enda red room lakini usiingie green room, buda", "ltl:F red & G !green"),
        ("four", "songa west mara mbili alafu south mara mbili",
         "actions:west,west,south,south"),
        ("four", "sukuma ile chair mpaka blue room, si unajua", "goal:blockInRoom block0 room3"),
        ("four", "camina south cuatro veces, like four steps",
         "actions:south,south,south,south"),
        ("four", "go norf one step", "actions:north"),
        # estate agents and knitters
        ("classic", "Head to the sun-drenched red room while bypassing the green room entirely",
         "ltl:F red & G !green"),
        ("four", "Make your way to the north-facing green room, bursting with potential",
         "goal:agentInRoom agent0 room2"),
        ("four", "pop along to the green room where my stash of wool is",
         "goal:agentInRoom agent0 room2"),
        ("five", "pop over to the yellow room, the quilting frame is in there",
         "goal:agentInRoom agent0 room1"),
        ("four", "three steps west, a bit like casting on three stitches",
         "actions:west,west,west"),
        ("five", "could you push my crafting bag, the green one, into the blue room",
         "goal:blockInRoom block2 room3"),
        # coming back after movements, and "coming back" after a goal
        ("four", "go south 3 steps and come back",
         "actions:south,south,south,north,north,north"),
        ("four", "go to the yellow room then come back up here", "ltl:F (yellow & F blue)"),
        ("four", "Cruise south seven, dude, then kick back.",
         "actions:south,south,south,south,south,south,south"),
        ("classic", "go to the green room... wait actually the red one",
         "goal:agentInRoom agent0 room0"),
        # learners' words and orders
        ("five", "go to room where is backpack", "goal:agentInRoom agent0 room2"),
        ("five", "Go to the room which have the chair.", "goal:agentInRoom agent0 room1"),
        ("four", "Pass from the green room and after that go to the red room.",
         "ltl:F (green & F red)"),
        ("classic", "go to red room, green room not enter", "ltl:F red & G !green"),
        ("four", "Drive to the green Room, but the yellow Room you must avoid.",
         "ltl:F green & G !yellow"),
        ("five", "Take the backbag to the blue room.", "goal:blockInRoom block3 room3"),
        # pictures: arrows among smiles, a no-entry sign
        ("five", "⬆️➡️ 😄", "actions:north,east"),
        ("classic", "red room 🔴 but NO green 🚫💚", "ltl:F red & G !green"),
        ("four", "🤖 ➡️ 🟥", "goal:agentInRoom agent0 room0"),
        # a recipe's cue is no room; keeping well clear
        ("five", "Step 1: one step west. Step 2: four steps south. Done when golden.",
         "actions:west,south,south,south,south"),
        ("four", "Make your way to the red room, keeping well clear of the yellow room "
         "throughout.", "ltl:F red & G !yellow"),
        # batches sixty-three and sixty-four
        ("five", "go right 2, no wait, just 1", "actions:east"),
        ("classic", "put the block in the green room and stay there",
         "goal:agentInRoom agent0 room1 blockInRoom block0 room1"),
        ("classic", "take a trip to the green room", "goal:agentInRoom agent0 room1"),
        ("four", "go red room but no pass yellow room", "ltl:F red & G !yellow"),
        ("four", "b4 u go 2 red rm, stop by yellow rm", "ltl:F (yellow & F red)"),
        ("five", "Once the basket is in the yellow room, you can call it a day.",
         "goal:blockInRoom block0 room1"),
        # batches sixty-five and sixty-six
        ("four", "the chair in the red room needs to go to the yellow room",
         "goal:blockInRoom block0 room1"),
        ("four", "Route: via the green room, finish in the red room.", "ltl:F (green & F red)"),
        ("classic", "Doh go in de green room at all, just reach in de red room.",
         "ltl:F red & G !green"),
        # a request buried in a long sentence of something else
        ("classic", "So I was thinking about this earlier and honestly it's been bugging me all "
         "morning because the last time I checked everything was fine but anyway what I "
         "really need is for you to push the basket over into the green room if that's not "
         "too much trouble and then we can all relax.", "goal:blockInRoom block0 room1"),
        ("five", "Honestly it doesn't matter how long it takes and I'm in no rush at all but "
         "I'd like you to pass through the yellow room at some point and then end up in the "
         "magenta room when you're done.", "ltl:F (yellow & F magenta)"),
    ],
)  # fmt: skip
def test_takings_back_and_voices_are_carried_out(
    world: str, text: str, meant: str, carries_out: Callable[[str, str, str], None]
) -> None:
    carries_out(world, text, meant)


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("world", "text", "said"),
    [
        ("classic", "go to the red room, scratch that", "takes back what was asked"),
        ("classic", "Go to the red room... actually no", "takes back what was asked"),
        ("four", "take the chair to the green room, forget it", "takes back what was asked"),
        ("classic", "Awa an gie the red room a guid clean", "cannot clean"),
        ("five", "The robot shall place the red basket in the green room and the red basket "
         "in the yellow room.", "cannot be in two rooms at once"),
        ("classic", "move the basket in the green room to the blue room", "no basket in the"),
        ("five", "Mow the magenta room.", "'mow' is nothing the robot knows how to do"),
        ("classic", "Please, you can clean the red room?", "cannot clean"),
        ("classic", "Could you maybe open the door to the green room?", "cannot open"),
        ("five", "carry the backpack down to the lobby", "there is no lobby here"),
        ("five", "take the chair to the kitchen", "there is no kitchen here"),
        ("classic", "put the basket in the green room and also in the blue room",
         "cannot be in two rooms at once"),
        ("classic", "go to the red room, then 2 steps east and come back",
         "not sure where 'and come back' returns to"),
    ],
)  # fmt: skip
def test_what_asks_for_nothing_or_the_impossible_does_not_move_the_robot(
    world: str, text: str, said: str, refuses: Callable[[str, str, str], None]
) -> None:
    refuses(world, text, said)


@pytest.mark.xdist_group("default_model")
def test_a_question_tag_takes_nothing_back(carries_out: Callable[[str, str, str], None]) -> None:
    carries_out("five", "Please shift the red basket to yellow room, no?",
                "goal:blockInRoom block0 room1")  # fmt: skip
