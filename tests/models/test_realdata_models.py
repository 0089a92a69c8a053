"""A short training run on the authors' data (skipped when ../shared/data is absent).

Six epochs at the released code's learning rate already ground nearly all action commands
(96% measured, seed 0) but few goal commands (39%; 125 epochs give about 85%). Read as
characters, as the released code did, actions are learnt more slowly (82.4% and goal 46.5%
after six epochs). The floors sit well below that and far above chance, so the test checks
that training on real data works, not how well it converges.
"""

from __future__ import annotations

import pytest

from draggn.language.readers import load_split
from draggn.models import Architecture, TrainingConfig, evaluate_split, train_model
from draggn.models.config import config_for_action_text
from draggn.models.training import RELEASED_CODE_LEARNING_RATE

FLOORS = {
    "words": {"action": 0.85, "goal": 0.25},
    "characters": {"action": 0.70, "goal": 0.25},
}


@pytest.mark.realdata
@pytest.mark.parametrize("action_text", sorted(FLOORS))
def test_short_i_draggn_run_on_real_data(real_data_dir, action_text):
    split = load_split(real_data_dir, "standard")
    training = TrainingConfig(epochs=6, learning_rate=RELEASED_CODE_LEARNING_RATE)
    config = config_for_action_text(Architecture.I_DRAGGN, action_text)
    model = train_model(
        "i-draggn", split.train, seed=0, config=config, training=training, progress=False
    )
    report = evaluate_split(model, split)
    for column, floor in FLOORS[action_text].items():
        assert report.columns[column].accuracy >= floor, (column, report.columns[column])
    assert report.columns["action"].total == len(split.test_actions)
