"""A short training run on the authors' data (skipped when ../shared/data is absent).

Six epochs at the released code's learning rate already ground nearly all action commands
(96% measured, seed 0) but few goal commands (39%; 125 epochs give about 85%). The floors sit
well below that and far above chance, so the test checks that training on real data works,
not how well it converges.
"""

from __future__ import annotations

import pytest

from draggn.language.readers import load_split
from draggn.models import TrainingConfig, evaluate_split, train_model
from draggn.models.training import RELEASED_CODE_LEARNING_RATE

FLOORS = {"action": 0.85, "goal": 0.25}


@pytest.mark.realdata
def test_short_i_draggn_run_on_real_data(real_data_dir):
    split = load_split(real_data_dir, "standard")
    training = TrainingConfig(epochs=6, learning_rate=RELEASED_CODE_LEARNING_RATE)
    model = train_model("i-draggn", split.train, seed=0, training=training, progress=False)
    report = evaluate_split(model, split)
    for column, floor in FLOORS.items():
        assert report.columns[column].accuracy >= floor, (column, report.columns[column])
    assert report.columns["action"].total == len(split.test_actions)
