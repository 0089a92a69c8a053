"""A short training run on the authors' data (skipped when ../shared/data is absent).

A few epochs at the released code's learning rate already ground most action commands;
the floor is far below the 125-epoch numbers (about 96%) so the test checks that training on
real data works, not how well it converges.
"""

from __future__ import annotations

import pytest

from draggn.language.readers import load_split
from draggn.models import TrainingConfig, evaluate_split, train_model
from draggn.models.training import RELEASED_CODE_LEARNING_RATE

FLOORS = {"action": 0.80, "goal": 0.40}


@pytest.mark.realdata
def test_short_i_draggn_run_on_real_data(real_data_dir):
    split = load_split(real_data_dir, "standard")
    training = TrainingConfig(epochs=6, learning_rate=RELEASED_CODE_LEARNING_RATE)
    model = train_model("i-draggn", split.train, seed=0, training=training, progress=False)
    report = evaluate_split(model, split)
    for column, floor in FLOORS.items():
        assert report.columns[column].accuracy >= floor, (column, report.columns[column])
    assert report.columns["action"].total == len(split.test_actions)
