"""Reading action commands as characters: the released code's input, used to reproduce Table 3."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest
from hypothesis import given
from hypothesis import strategies as st

from draggn.cli.main import main
from draggn.errors import ModelError
from draggn.language.readers import load_split
from draggn.language.schema import UnitKind
from draggn.language.tokenize import characters, tokenize
from draggn.models import GroundingConfig, evaluate_split, load_model, train_model
from draggn.models.config import NEEDS_KIND, config_for_action_text
from draggn.models.config import Architecture as Arch
from draggn.pipeline import Predictor

ARCHS = ("single-rnn", "j-draggn", "i-draggn")


@given(st.text(max_size=60))
def test_characters_are_the_text_with_whitespace_collapsed(text):
    tokens = characters(text)
    assert "".join(tokens) == " ".join(text.split())
    assert all(len(token) == 1 for token in tokens)


@given(st.text(min_size=1, max_size=40), st.sampled_from([*UnitKind, None]))
def test_word_models_read_every_kind_as_words(text, kind):
    assert GroundingConfig().tokens(text, kind) == tokenize(text)


@given(st.text(min_size=1, max_size=40))
def test_character_models_read_actions_as_characters_and_goals_as_words(text):
    config = GroundingConfig(action_characters=True)
    assert config.tokens(text, UnitKind.ACTION) == characters(text)
    assert config.tokens(text, UnitKind.GOAL) == tokenize(text)


def test_character_models_refuse_text_of_unknown_kind():
    with pytest.raises(ModelError, match="character by character"):
        GroundingConfig(action_characters=True).tokens("go up", None)


@pytest.mark.parametrize("value", ["yes", 1, None])
def test_action_characters_must_be_a_boolean(value):
    with pytest.raises(ModelError, match="action_characters must be true or false"):
        GroundingConfig(action_characters=value)  # type: ignore[arg-type]


def test_configs_saved_before_the_field_existed_still_load():
    config = GroundingConfig.from_json({"embedding_size": 8, "normalize_numbers": True})
    assert config.action_characters is False


@pytest.mark.parametrize("text, expected", [("words", False), ("characters", True)])
@pytest.mark.parametrize("arch", list(Arch))
def test_config_for_action_text(arch, text, expected):
    assert config_for_action_text(arch, text).action_characters is expected


def test_unknown_action_text_lists_the_choices():
    with pytest.raises(ModelError, match="allowed: words, characters"):
        config_for_action_text(Arch.J_DRAGGN, "letters")


@pytest.fixture(scope="module")
def character_models(train_examples, tiny_config, fast):
    return {
        arch: train_model(
            arch,
            train_examples,
            seed=5,
            config=replace(tiny_config(arch), hidden_size=24, action_characters=True),
            training=replace(fast, epochs=100),
            progress=False,
        )
        for arch in ARCHS
    }


@pytest.mark.parametrize("arch", ARCHS)
def test_vocabulary_holds_characters_and_goal_words(arch, character_models):
    vocabulary = character_models[arch].vocabulary
    assert {"g", "o", " ", "u", "p"} <= set(vocabulary.tokens)
    assert {"room", "basket", "green"} <= set(vocabulary.tokens)
    assert "steps" not in vocabulary  # only goal sentences contribute words


@pytest.mark.parametrize("arch", ARCHS)
def test_character_model_fits_its_training_data(arch, character_models, train_examples):
    model = character_models[arch]
    for kind in UnitKind:
        examples = [e for e in train_examples if e.kind is kind]
        predictions = model.predict([e.text for e in examples], kind=kind)
        correct = sum(p.task == e.task for p, e in zip(predictions, examples, strict=True))
        assert correct / len(examples) >= 0.9, kind


@pytest.mark.parametrize("arch", ARCHS)
def test_character_model_needs_the_kind(arch, character_models):
    model = character_models[arch]
    assert model.needs_kind
    with pytest.raises(ModelError, match="character by character"):
        model.predict(["go up two steps"])


@pytest.mark.parametrize("arch", ARCHS)
def test_character_model_round_trips(arch, character_models, train_examples, tmp_path):
    model = character_models[arch]
    model.save(tmp_path / "model")
    loaded = load_model(tmp_path / "model")
    assert loaded.config.action_characters
    texts = [e.text for e in train_examples if e.kind is UnitKind.ACTION] + ["go nowhere"]
    kind = UnitKind.ACTION
    assert loaded.predict(texts, kind=kind) == model.predict(texts, kind=kind)


def test_split_evaluation_tells_the_model_each_kind(character_models, tiny_data_dir):
    report = evaluate_split(character_models["i-draggn"], load_split(tiny_data_dir, "standard"))
    assert set(report.columns) == {"action", "goal"}
    assert report.columns["action"].accuracy >= 0.9


def test_predictor_refuses_a_character_model(character_models):
    with pytest.raises(ModelError) as error:
        Predictor(character_models["j-draggn"])
    assert str(error.value) == NEEDS_KIND


def test_cli_trains_and_evaluates_a_character_model(capsys, tiny_data_dir, tmp_path):
    out = tmp_path / "model"
    common = ["--arch", "j-draggn", "--data", str(tiny_data_dir), "--seed", "0"]
    assert main(["train", *common, "--epochs", "1", "--action-text", "characters",
                 "--quiet", "--out", str(out)]) == 0  # fmt: skip
    assert json.loads((out / "config.json").read_text())["config"]["action_characters"] is True
    capsys.readouterr()
    data = ["--data", str(tiny_data_dir), "--split", "standard", "--json"]
    assert main(["evaluate", "--model", str(out), *data]) == 0
    assert set(json.loads(capsys.readouterr().out)["columns"]) == {"action", "goal"}
    file = tiny_data_dir / "standard" / "test_actions.tsv"
    assert main(["evaluate", "--model", str(out), "--file", str(file)]) == 2
    assert "character by character" in capsys.readouterr().err


def test_reproduce_records_the_reading_and_retrains_when_it_changes(
    capsys, tiny_data_dir, tmp_path
):
    out = tmp_path / "repro"
    argv = ["reproduce", "--data", str(tiny_data_dir), "--seeds", "0", "--epochs", "1",
            "--curve-sizes", "", "--quiet", "--out", str(out)]  # fmt: skip
    assert main(argv) == 0
    summary = json.loads((out / "table3.json").read_text())
    assert summary["action_text"] == "characters"
    assert "character by character" in (out / "table3.md").read_text()
    model = load_model(out / "runs" / "j-draggn" / "standard" / "seed0" / "model")
    assert model.config.action_characters
    capsys.readouterr()
    assert main([*argv, "--action-text", "words"]) == 0
    assert "0 of 6 runs already finished" in capsys.readouterr().err
    model = load_model(out / "runs" / "j-draggn" / "standard" / "seed0" / "model")
    assert not model.config.action_characters
    assert json.loads((out / "table3.json").read_text())["action_text"] == "words"
