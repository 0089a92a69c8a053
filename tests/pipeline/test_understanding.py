"""The not-understood gate: nonsense is reported, real commands pass."""

from __future__ import annotations

from pathlib import Path

import pytest

from draggn.language.anchors import names_something
from draggn.language.lexicon import KEYWORD_SENSES, KEYWORDS
from draggn.language.readers import load_split
from draggn.language.spelling import SpellingCorrector
from draggn.language.tokenize import tokenize
from draggn.pipeline import Predictor
from draggn.world import classic_state


def test_real_commands_name_something(real_data_dir: Path) -> None:
    """Every real command names something once its typos are read as the words meant."""
    split = load_split(real_data_dir, "standard")
    examples = split.train + split.test
    known = sorted({t for e in split.train for t in tokenize(e.text)})
    corrector = SpellingCorrector(known, KEYWORDS, KEYWORD_SENSES)
    missing = [
        e.text for e in examples if not names_something(corrector.correct(tokenize(e.text))[0])
    ]
    assert len(missing) <= len(examples) // 1000, missing


@pytest.mark.xdist_group("default_model")
@pytest.mark.parametrize(
    ("text", "said"),
    [
        ("the quick brown fox", "not understood"),
        ("what is love", "is a question"),  # asked without its "?"
        ("go", "not understood"),
    ],
)
def test_nonsense_is_not_understood(predictor: Predictor, text: str, said: str) -> None:
    result = predictor.run(text, classic_state())
    assert not result.success
    assert said in (result.message or "")
    assert result.actions == ()
    assert result.final_state == classic_state()
