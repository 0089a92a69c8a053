"""A tiny hand-made command corpus and small model settings, so model tests take seconds."""

from __future__ import annotations

import itertools
from dataclasses import replace
from pathlib import Path

import pytest

from draggn.language.readers import Example
from draggn.language.schema import parse_label
from draggn.models import Architecture, GroundingConfig, TrainingConfig, default_config

DIRECTIONS = {"up": "Up", "down": "Down", "left": "Left", "right": "Right"}
COUNTS = {"one": 1, "two": 2, "three": 3, "four": 4}
COLORS = {"red": "roomIsRed", "green": "roomIsGreen", "blue": "roomIsBlue"}
#: left out of the training corpus, to test generalisation and Single-RNN's closed world
HELD_OUT = ("Up 4", "Left 3")

TINY_SIZES = {"embedding_size": 12, "hidden_size": 12, "head_hidden_size": 12, "dropout": 0.0}
FAST = TrainingConfig(epochs=40, batch_size=8, learning_rate=0.01)


def _corpus() -> list[tuple[str, str]]:
    rows: list[tuple[str, str]] = []
    for (word, direction), (count, n) in itertools.product(DIRECTIONS.items(), COUNTS.items()):
        rows.append((f"go {word} {count} steps", f"{direction} {n}"))
        rows.append((f"move {count} {word}", f"{direction} {n}"))
        rows.append((f"please walk {word} for {count}", f"{direction} {n}"))
    for color, room in COLORS.items():
        rows.append((f"go to the {color} room", f"agentInRegion {room}"))
        rows.append((f"walk into the {color} room", f"agentInRegion {room}"))
        rows.append((f"take the basket to the {color} room", f"blockInRegion {room}"))
        rows.append((f"push the basket into the {color} room", f"blockInRegion {room}"))
    for (c1, r1), (c2, r2) in itertools.permutations(COLORS.items(), 2):
        rows.append(
            (
                f"go to the {c1} room and the basket to the {c2} room",
                f"agentInRegion {r1} blockInRegion {r2}",
            )
        )
    return rows


def make_examples(rows: list[tuple[str, str]], source: str = "fixture") -> list[Example]:
    return [
        Example(text, parse_label(label), source, line)
        for line, (text, label) in enumerate(rows, start=2)
    ]


@pytest.fixture(scope="session")
def corpus_rows() -> list[tuple[str, str]]:
    return _corpus()


@pytest.fixture(scope="session")
def train_examples(corpus_rows: list[tuple[str, str]]) -> list[Example]:
    return make_examples([row for row in corpus_rows if row[1] not in HELD_OUT])


@pytest.fixture(scope="session")
def held_out_examples(corpus_rows: list[tuple[str, str]]) -> list[Example]:
    return make_examples([row for row in corpus_rows if row[1] in HELD_OUT])


def _tiny_config(arch: str) -> GroundingConfig:
    return replace(default_config(Architecture(arch)), **TINY_SIZES)


@pytest.fixture(scope="session")
def tiny_config():
    """``tiny_config(arch)``: the architecture's config with small sizes."""
    return _tiny_config


@pytest.fixture(scope="session")
def fast() -> TrainingConfig:
    """Few epochs, a high learning rate: enough for the fixture corpus in well under a second."""
    return FAST


@pytest.fixture(scope="session")
def held_out_labels() -> tuple[str, ...]:
    return HELD_OUT


def write_tsv(path: Path, rows: list[tuple[str, str]]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    lines = ["text\tlabel", *(f"{text}\t{label}" for text, label in rows)]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


@pytest.fixture(scope="session")
def tiny_data_dir(tmp_path_factory: pytest.TempPathFactory, corpus_rows) -> Path:
    """A data directory in the released layout, built from the fixture corpus."""
    root = tmp_path_factory.mktemp("tiny-data")
    actions = [r for r in corpus_rows if not r[1].startswith(("agent", "block"))]
    goals = [r for r in corpus_rows if r[1].startswith(("agent", "block"))]
    seen = [r for r in actions if r[1] not in HELD_OUT]
    unseen = [r for r in actions if r[1] in HELD_OUT]
    for split, train_a, test_a in (("standard", actions, actions[::5]), ("unseen", seen, unseen)):
        write_tsv(root / split / "train_actions.tsv", train_a)
        write_tsv(root / split / "test_actions.tsv", test_a)
        write_tsv(root / split / "train_goals.tsv", goals)
        write_tsv(root / split / "test_goals.tsv", goals[::3])
    return root


@pytest.fixture(scope="session")
def trained(train_examples: list[Example]) -> dict:
    """One small trained model per architecture (trained once per test session)."""
    from draggn.models import train_model

    return {
        arch: train_model(
            arch,
            train_examples,
            seed=3,
            config=_tiny_config(arch),
            training=FAST,
            progress=False,
        )
        for arch in ("single-rnn", "j-draggn", "i-draggn")
    }


@pytest.fixture()
def ctrl_c_at_fifth_step(monkeypatch: pytest.MonkeyPatch) -> None:
    """Ctrl-C arrives during the fifth optimiser step of whatever trains next."""
    import torch

    calls = {"n": 0}
    original = torch.optim.Adam.step

    def step_then_interrupt(self, *args, **kwargs):
        calls["n"] += 1
        if calls["n"] == 5:
            raise KeyboardInterrupt
        return original(self, *args, **kwargs)

    monkeypatch.setattr(torch.optim.Adam, "step", step_then_interrupt)
