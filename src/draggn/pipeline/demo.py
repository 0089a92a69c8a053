"""``make demo``: a handful of commands end to end in the classic and four-room worlds, with GIFs.

Run as ``python -m draggn.pipeline.demo [--out DIR]``. It uses the embedded default model
(trained on first use), prints what each command was understood as and what the robot did,
and writes one animated GIF per command.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from draggn.errors import DraggnError
from draggn.pipeline.predictor import Predictor
from draggn.pipeline.report import describe_result
from draggn.planning import Disturbance, replay
from draggn.world.classic import classic_state
from draggn.world.goals import Goal
from draggn.world.io import load_world

DEMO_COMMANDS: tuple[str, ...] = (
    "go to the red room",
    "take the basket to the green room",
    "go up three steps",
    "walk two steps west then go to the blue room",
    "take the basket to the green room and go to the blue room",
    "tkae the baskte to the gren room!!",
    "bring the chair to the red room",
    "go to the yellow room",
)
#: commands that constrain the way, in the four-room world (robot in the blue room), and
#: one the classic world cannot satisfy (its green room opens only from the red room)
TEMPORAL_COMMANDS: tuple[tuple[str, str], ...] = (
    ("four-rooms", "go to the red room but avoid the green room"),
    ("four-rooms", "go to the green room through the yellow room"),
    ("classic", "go to the green room but avoid the red room"),
)


def _wind_demo(predictor: Predictor, out: Path) -> None:
    """The paper's argument: wind moves the basket; the goal-based robot re-plans."""
    text = "take the basket to the green room"
    calm = predictor.run(text, classic_state())
    wind = [Disturbance(before_step=6, block="block0", cell=(7, 3))]
    windy = predictor.run(text, classic_state(), disturbances=wind)
    blind = replay(
        classic_state(), Goal.parse("blockInRoom block0 room1"), calm.actions, disturbances=wind
    )
    print(f"\n=== wind: {text!r}, the basket blown to (7, 3) before action 7")
    print(describe_result(windy))
    print(f"re-planned {windy.replans} time(s) and succeeded: {windy.success}")
    print(
        f"the calm run's {len(calm.actions)} actions replayed blindly: "
        f"{'succeeded' if blind.success else 'failed'}"
    )
    windy.save_gif(out / "wind.gif")
    print(f"animation: {out / 'wind.gif'}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/demo", help="folder for the GIFs")
    args = parser.parse_args(argv)
    out = Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
        predictor = Predictor.default()
        for number, text in enumerate(DEMO_COMMANDS, start=1):
            result = predictor.run(text, classic_state())
            print(f"\n=== {number}. {text}")
            print(describe_result(result))
            gif = out / f"{number:02d}.gif"
            result.save_gif(gif)
            print(f"animation: {gif}")
        for number, (layout, text) in enumerate(TEMPORAL_COMMANDS, start=len(DEMO_COMMANDS) + 1):
            result = predictor.run(text, load_world(layout))
            print(f"\n=== {number}. {text}  (world: {layout})")
            print(describe_result(result))
            gif = out / f"{number:02d}.gif"
            result.save_gif(gif)
            print(f"animation: {gif}")
        _wind_demo(predictor, out)
    except DraggnError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(f"\nGIFs of every run are in {out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
