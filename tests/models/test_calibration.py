"""Calibration: reliability binning, the ECE, temperature scaling fitted on validation data."""

from __future__ import annotations

import json
import math
import random
from dataclasses import replace

import pytest
import torch
from hypothesis import given
from hypothesis import strategies as st

from draggn.cli.main import main
from draggn.errors import ModelError
from draggn.language.schema import UnitKind
from draggn.models import GroundingConfig, load_model, train_model
from draggn.models.calibration import (
    DEFAULT_MIN_CONFIDENCE,
    fit_log_odds_scale,
    reliability,
    scaled_confidence,
)
from draggn.models.decoding import fit_temperature
from draggn.models.outputs import IGNORE

probability = st.floats(min_value=0.0, max_value=1.0, allow_nan=False)


@given(st.lists(st.tuples(probability, st.booleans()), max_size=60), st.integers(1, 20))
def test_bins_partition_the_predictions(pairs, bins):
    confidences = [c for c, _ in pairs]
    correct = [k for _, k in pairs]
    report = reliability(confidences, correct, bins)
    assert sum(b.count for b in report.bins) == len(pairs) == report.count
    assert 0.0 <= report.ece <= 1.0
    for b in report.bins:
        inside = [c for c in confidences if b.lower < c <= b.upper or (b.lower == 0 and c == 0)]
        assert b.count == len(inside)
    # the ECE is at least the gap between overall confidence and accuracy
    assert report.ece >= abs(report.confidence - report.accuracy) - 1e-9


@pytest.mark.parametrize(
    "confidences, correct, ece",
    [
        ([1.0, 1.0, 1.0], [True, True, True], 0.0),
        ([1.0, 1.0], [False, False], 1.0),
        ([0.75, 0.75, 0.75, 0.75], [True, True, True, False], 0.0),
        ([0.95, 0.95], [True, False], 0.45),
        ([], [], 0.0),
    ],
)
def test_ece_of_known_cases(confidences, correct, ece):
    assert reliability(confidences, correct).ece == pytest.approx(ece)


@pytest.mark.parametrize(
    "confidences, correct, bins, message",
    [
        ([0.5], [True, False], 10, "1 confidences but 2"),
        ([1.5], [True], 10, "not a probability"),
        ([0.5], [True], 0, "at least one bin"),
    ],
)
def test_bad_reliability_input_is_refused(confidences, correct, bins, message):
    with pytest.raises(ModelError, match=message):
        reliability(confidences, correct, bins)


@pytest.mark.parametrize("true_temperature", [0.5, 1.0, 2.5])
def test_fit_temperature_recovers_the_temperature_labels_were_drawn_at(true_temperature):
    generator = torch.Generator().manual_seed(7)
    logits = torch.randn(4000, 6, generator=generator) * 3
    labels = torch.multinomial(torch.softmax(logits / true_temperature, 1), 1, generator=generator)
    fitted = fit_temperature([logits], labels)
    assert fitted == pytest.approx(true_temperature, rel=0.1)


def test_fit_temperature_ignores_heads_without_labels():
    generator = torch.Generator().manual_seed(3)
    logits = torch.randn(500, 4, generator=generator)
    labels = torch.multinomial(torch.softmax(logits / 2.0, 1), 1, generator=generator)
    unlabelled = torch.full((500, 1), IGNORE)
    noise = torch.randn(500, 9, generator=generator) * 50  # must not matter
    both = fit_temperature([logits, noise], torch.cat([labels, unlabelled], 1))
    assert both == pytest.approx(fit_temperature([logits], labels))
    with pytest.raises(ModelError, match="at least one labelled example"):
        fit_temperature([logits], torch.full((500, 1), IGNORE))


@pytest.mark.parametrize("value", [0, -1.0, math.nan, math.inf, "2", True])
def test_temperature_must_be_a_positive_number(value):
    with pytest.raises(ModelError, match="temperature must be a positive number"):
        GroundingConfig(temperature=value)  # type: ignore[arg-type]


@pytest.mark.parametrize("arch", ["single-rnn", "j-draggn", "i-draggn"])
def test_temperature_changes_confidence_never_the_prediction(arch, trained, train_examples):
    model = trained[arch]
    texts = [e.text for e in train_examples]
    hot = with_temperature(model, 4.0)
    before, after = model.predict(texts), hot.predict(texts)
    assert [p.task for p in before] == [p.task for p in after]
    assert sum(p.confidence for p in after) < sum(p.confidence for p in before)


def with_temperature(model, temperature):
    from draggn.models.grounding_model import GroundingModel

    config = replace(model.config, temperature=temperature)
    return GroundingModel(model.arch, config, model.vocabulary, model.space, model.network)


@pytest.mark.parametrize("arch", ["single-rnn", "i-draggn"])
def test_training_with_validation_fits_and_saves_a_temperature(
    arch, train_examples, tiny_config, fast, tmp_path
):
    training = replace(fast, validation_fraction=0.25)
    model = train_model(
        arch, train_examples, seed=1, config=tiny_config(arch), training=training, progress=False
    )
    assert model.config.temperature != 1.0
    assert model.metrics["temperature"] == model.config.temperature
    model.save(tmp_path / "m")
    assert load_model(tmp_path / "m").config.temperature == model.config.temperature


def test_training_without_validation_keeps_temperature_one(trained):
    assert all(model.config.temperature == 1.0 for model in trained.values())
    assert all("temperature" not in model.metrics for model in trained.values())


def test_evaluate_reports_calibration_and_draws_the_diagram(
    capsys, trained, tiny_data_dir, tmp_path
):
    trained["i-draggn"].save(tmp_path / "model")
    png = tmp_path / "reliability.png"
    argv = ["evaluate", "--model", str(tmp_path / "model"), "--data", str(tiny_data_dir),
            "--split", "standard"]  # fmt: skip
    assert main([*argv, "--json"]) == 0
    assert "calibration" not in json.loads(capsys.readouterr().out)  # the contract's two keys
    assert main([*argv, "--calibration", str(png), "--json"]) == 0
    calibration = json.loads(capsys.readouterr().out)["calibration"]
    assert set(calibration) == {"ece", "count", "confidence", "accuracy", "bins", "risk_coverage"}
    thresholds = [point["threshold"] for point in calibration["risk_coverage"]]
    assert thresholds == sorted(set(thresholds)) and DEFAULT_MIN_CONFIDENCE in thresholds
    coverages = [point["coverage"] for point in calibration["risk_coverage"]]
    assert coverages == sorted(coverages, reverse=True) and coverages[0] == 1.0
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert main([*argv, "--calibration"]) == 0
    assert "calibration: ECE " in capsys.readouterr().out
    assert main(argv) == 0
    assert "calibration" not in capsys.readouterr().out


def test_train_cli_reports_the_fitted_temperature(capsys, tiny_data_dir, tmp_path):
    argv = ["train", "--arch", "j-draggn", "--data", str(tiny_data_dir), "--seed", "0",
            "--epochs", "3", "--validation", "0.25", "--quiet"]  # fmt: skip
    assert main([*argv, "--out", str(tmp_path / "a"), "--json"]) == 0
    temperature = json.loads(capsys.readouterr().out)["temperature"]
    assert temperature != 1.0
    assert load_model(tmp_path / "a").config.temperature == temperature
    assert main([*argv, "--out", str(tmp_path / "b")]) == 0
    assert f"confidence temperature {temperature:.3f}" in capsys.readouterr().out


@given(
    st.lists(st.tuples(st.floats(0.0, 1.0), st.booleans()), min_size=1, max_size=60),
    st.lists(st.floats(0.0, 1.0), min_size=1, max_size=8),
)
def test_risk_and_coverage_match_a_count(pairs, thresholds) -> None:
    from draggn.models.calibration import risk_coverage

    confidences = [c for c, _ in pairs]
    right = [r for _, r in pairs]
    for point in risk_coverage(confidences, right, thresholds):
        acted = [r for c, r in pairs if c >= point.threshold]
        assert point.coverage == pytest.approx(len(acted) / len(pairs))
        wrong = acted.count(False)
        assert point.risk == pytest.approx(wrong / len(acted) if acted else 0.0)


@given(probability, st.floats(min_value=0.05, max_value=5.0))
def test_a_log_odds_scale_keeps_order_and_the_middle(confidence, scale):
    scaled = scaled_confidence(confidence, scale)
    assert 0.0 <= scaled <= 1.0
    assert (scaled >= 0.5) == (confidence >= 0.5) or abs(confidence - 0.5) < 1e-9
    assert scaled_confidence(confidence, 1.0) == confidence
    higher = min(1.0, confidence + 0.1)
    assert scaled_confidence(higher, scale) >= scaled - 1e-12


@pytest.mark.parametrize("true_scale", [0.4, 1.0, 2.0])
def test_fit_log_odds_scale_recovers_the_scale_outcomes_were_drawn_at(true_scale):
    """Confidences said at one scale, outcomes drawn at another: the fit finds the factor."""
    rng = random.Random(11)
    said = [rng.uniform(0.02, 0.999) for _ in range(4000)]
    right = [rng.random() < scaled_confidence(c, true_scale) for c in said]
    assert fit_log_odds_scale(said, right) == pytest.approx(true_scale, rel=0.12)


def test_fit_log_odds_scale_needs_outcomes():
    with pytest.raises(ModelError, match="needs as many outcomes"):
        fit_log_odds_scale([], [])
    with pytest.raises(ModelError, match="needs as many outcomes"):
        fit_log_odds_scale([0.5], [True, False])


@pytest.mark.parametrize("value", [0, -1.0, math.nan, math.inf, "2", True])
def test_goal_confidence_scale_must_be_a_positive_number(value):
    with pytest.raises(ModelError, match="goal_confidence_scale must be a positive number"):
        GroundingConfig(goal_confidence_scale=value)  # type: ignore[arg-type]


def test_the_goal_scale_changes_goal_confidences_only(trained, train_examples):
    """Movements keep their confidence, goals get theirs on the scale, alternatives too;
    no reading changes, and none crosses 0.5."""
    from draggn.models.grounding_model import GroundingModel

    model = trained["i-draggn"]
    config = replace(model.config, goal_confidence_scale=0.5)
    scaled = GroundingModel(model.arch, config, model.vocabulary, model.space, model.network)
    texts = [e.text for e in train_examples]
    for plain, tempered in zip(model.predict(texts), scaled.predict(texts), strict=True):
        assert plain.task == tempered.task
        goal = plain.task.steps[0].kind is UnitKind.GOAL
        expected = scaled_confidence(plain.confidence, 0.5) if goal else plain.confidence
        assert tempered.confidence == pytest.approx(expected)
        assert (tempered.confidence >= 0.5) == (plain.confidence >= 0.5)
        for a, b in zip(plain.alternatives, tempered.alternatives, strict=True):
            goal = a.task.steps[0].kind is UnitKind.GOAL
            assert b.confidence == pytest.approx(
                scaled_confidence(a.confidence, 0.5) if goal else a.confidence
            )
