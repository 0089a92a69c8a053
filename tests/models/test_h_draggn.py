"""H-DRAGGN: shapes, masking, characters of unknown words, training, storage, CLI, reproduce."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest
import torch
from hypothesis import given, settings
from hypothesis import strategies as st
from safetensors.torch import load_file, save_file

from draggn.cli.main import main
from draggn.errors import ModelError
from draggn.language.schema import UnitKind
from draggn.models import Architecture, load_model, train_model
from draggn.models.config import HDraggnConfig
from draggn.models.h_draggn import CHAR_PAD, CHAR_UNK, HDraggn, char_ids, pad_characters
from draggn.models.network import network_input, run_network
from draggn.models.outputs import FactoredSpace
from draggn.models.training import train_models

TINY = HDraggnConfig(
    embedding_size=8, hidden_size=8, head_hidden_size=8, dropout=0.0, char_embedding_size=4,
    char_features=8, attention_size=8,
)  # fmt: skip
HEADS = FactoredSpace().head_sizes
WORDS = ["go", "up", "three", "steps", "to", "the", "green", "room", "gren", ",", "3"]


@pytest.fixture(scope="module")
def model(train_examples, fast):
    """Trained once per module, a little wider than TINY so that it fits the fixture."""
    config = replace(
        TINY, embedding_size=12, hidden_size=12, head_hidden_size=12, char_embedding_size=8
    )
    return train_model(
        "h-draggn", train_examples, seed=0, config=config, training=fast, progress=False
    )


def _network(seed: int = 0, vocab: int = 20) -> HDraggn:
    torch.manual_seed(seed)
    network = HDraggn(TINY, vocab, HEADS)
    return network.eval()


def _inputs(token_lists: list[list[str]], vocab: int = 20):
    ids = [[2 + WORDS.index(t) % (vocab - 2) for t in tokens] for tokens in token_lists]
    return network_input(Architecture.H_DRAGGN, ids, token_lists)


@pytest.mark.parametrize(
    "variant",
    [{}, {"shared_encoder": True}, {"pool_features": True}, {"arguments_read_features": True}],
)
def test_forward_shapes_and_loss(variant):
    torch.manual_seed(0)
    network = HDraggn(replace(TINY, **variant), 20, HEADS).eval()
    inputs = _inputs([["go", "up", "three"], ["go", "to", "the", "green", "room"]])
    assert inputs.tokens.shape == (2, 5) and inputs.chars is not None
    assert inputs.chars.shape == (2, 5, 5)  # the longest token: "three", "green"
    targets = torch.tensor([[0, 2, -100, -100], [4, -100, 1, -100]])
    logits, loss = run_network(network, inputs, targets)
    assert [tuple(head.shape) for head in logits] == [(2, size) for size in HEADS]
    assert loss is not None and loss.ndim == 0 and torch.isfinite(loss)


def test_forward_without_characters_is_refused():
    network = _network()
    inputs = _inputs([["go", "up"]])
    with pytest.raises(ModelError, match="reads characters"):
        network(inputs.tokens, inputs.lengths)


texts = st.lists(st.sampled_from(WORDS), min_size=1, max_size=7)


@settings(max_examples=25, deadline=None)
@given(batch=st.lists(texts, min_size=1, max_size=4), extra=st.integers(1, 4))
def test_padding_never_changes_the_output(batch, extra):
    """Wider padding (more pad tokens, longer character axis) gives the same logits."""
    network = _network()
    inputs = _inputs(batch)
    assert inputs.chars is not None
    wide_tokens = torch.nn.functional.pad(inputs.tokens, (0, extra))
    wide_chars = torch.nn.functional.pad(inputs.chars, (0, extra, 0, extra), value=CHAR_PAD)
    with torch.inference_mode():
        narrow, _ = run_network(network, inputs)
        wide, _ = network(wide_tokens, inputs.lengths, chars=wide_chars)
    for a, b in zip(narrow, wide, strict=True):
        torch.testing.assert_close(a, b, rtol=1e-5, atol=1e-6)


@settings(max_examples=20, deadline=None)
@given(text=texts, other=texts)
def test_a_text_grounds_the_same_alone_and_in_a_batch(text, other):
    network = _network()
    with torch.inference_mode():
        alone, _ = run_network(network, _inputs([text]))
        together, _ = run_network(network, _inputs([other + other, text]))
    for a, b in zip(alone, together, strict=True):
        torch.testing.assert_close(a[0], b[1], rtol=1e-5, atol=1e-6)


def test_character_ids_come_from_the_string():
    assert char_ids("Gren") == char_ids("gren")
    assert CHAR_UNK not in char_ids("gren,3")
    assert char_ids("é") == [CHAR_UNK]
    chars = pad_characters([["go", "gren"], ["up"]], 3)
    assert chars.shape == (2, 3, 4)
    assert chars[1, 1:].eq(CHAR_PAD).all()  # pad tokens have no characters


def test_unknown_words_keep_their_characters(model):
    """Two out-of-vocabulary words share the unknown word id but not their characters."""
    assert "gren" not in model.vocabulary and "grene" not in model.vocabulary
    a = model.network_input([["go", "to", "the", "gren", "room"]])
    b = model.network_input([["go", "to", "the", "grene", "room"]])
    assert torch.equal(a.tokens, b.tokens)  # the word ids alone cannot tell them apart
    assert a.chars is not None and b.chars is not None
    assert not torch.equal(a.chars, b.chars)
    with torch.inference_mode():
        logits_a, _ = run_network(model.network, a)
        logits_b, _ = run_network(model.network, b)
    assert not torch.equal(logits_a[0], logits_b[0])


def test_fits_the_fixture_and_composes_held_out_pairs(model, train_examples, held_out_examples):
    predictions = model.predict([e.text for e in train_examples])
    right = sum(p.task == e.task for p, e in zip(predictions, train_examples, strict=True))
    assert right / len(train_examples) >= 0.95
    held = model.predict([e.text for e in held_out_examples])
    assert sum(p.task == e.task for p, e in zip(held, held_out_examples, strict=True)) >= 3


def _weights(m) -> dict[str, torch.Tensor]:
    return m.network.state_dict()


def test_training_is_deterministic_and_seeded(train_examples, fast):
    config = replace(TINY, dropout=0.2)  # dropout draws must be seeded too
    short = replace(fast, epochs=4)
    runs = [
        train_model("h-draggn", train_examples, seed=s, config=config, training=short,
                    progress=False)
        for s in (7, 7, 8)
    ]  # fmt: skip
    first, again, other = (_weights(m) for m in runs)
    assert all(torch.equal(first[k], again[k]) for k in first)
    assert not all(torch.equal(first[k], other[k]) for k in first)
    ensemble = train_models(
        "h-draggn", train_examples, seeds=[8, 7], config=config, training=short, progress=False
    )
    assert all(torch.equal(first[k], _weights(ensemble[1])[k]) for k in first)
    assert [len(m.metrics["epochs"]) for m in runs] == [4, 4, 4]
    assert runs[0].metrics["seed"] == 7 and runs[0].metrics["ensemble_size"] == 1


def test_validation_patience_and_temperature(train_examples, fast):
    training = replace(fast, epochs=30, validation_fraction=0.2, patience=3)
    trained = train_model(
        "h-draggn", train_examples, seed=1, config=TINY, training=training, progress=False
    )
    metrics = trained.metrics
    assert metrics["data"]["validation"] == round(0.2 * len(train_examples))
    assert 1 <= metrics["best_epoch"] <= len(metrics["epochs"])
    assert all("validation_accuracy" in e for e in metrics["epochs"])
    assert trained.config.temperature == metrics["temperature"] > 0


def test_ctrl_c_returns_a_usable_model(train_examples, fast, ctrl_c_at_fifth_step):
    trained = train_model("h-draggn", train_examples, seed=0, config=TINY, training=fast,
                          progress=False)  # fmt: skip
    assert trained.metrics["interrupted"] is True
    assert trained.metrics["epochs"] == []
    assert len(trained.predict(["go up two steps"])) == 1


def test_save_load_round_trip_predicts_identically(model, tmp_path):
    model.save(tmp_path / "h")
    loaded = load_model(tmp_path / "h")
    assert loaded.arch is Architecture.H_DRAGGN and loaded.config == model.config
    texts = ["go up three steps", "go to the gren room", "tkae the basket to teh red room"]
    assert loaded.predict(texts) == model.predict(texts)


def _damage_weights(directory, change) -> None:
    path = directory / "weights.safetensors"
    tensors = load_file(str(path))
    change(tensors)
    save_file(tensors, str(path))


@pytest.mark.parametrize(
    "damage, message",
    [
        (lambda d: (d / "weights.safetensors").write_bytes(b"\x00garbage"), "safetensors"),
        (lambda d: _damage_weights(d, lambda t: t.pop("chars.conv.weight")), "missing"),
        (
            lambda d: _damage_weights(
                d, lambda t: t.update({"chars.conv.weight": torch.zeros(3, 4, 3)})
            ),
            "shape",
        ),
        (
            lambda d: _damage_weights(
                d, lambda t: t.update({"unit_pool.query": torch.full((8,), float("nan"))})
            ),
            "NaN",
        ),
    ],
)
def test_damaged_weights_are_refused(model, tmp_path, damage, message):
    model.save(tmp_path / "h")
    damage(tmp_path / "h")
    with pytest.raises(ModelError, match=message):
        load_model(tmp_path / "h")


def test_weights_of_another_config_are_refused(model, train_examples, fast, tmp_path):
    model.save(tmp_path / "h")
    other = train_model(
        "h-draggn", train_examples, seed=0, config=replace(TINY, shared_encoder=True),
        training=replace(fast, epochs=1), progress=False,
    )  # fmt: skip
    other.save(tmp_path / "shared")
    (tmp_path / "h" / "weights.safetensors").write_bytes(
        (tmp_path / "shared" / "weights.safetensors").read_bytes()
    )
    with pytest.raises(ModelError, match="shape"):
        load_model(tmp_path / "h")


@pytest.mark.parametrize(
    "field, value", [("char_features", 0), ("char_kernel", 2), ("shared_encoder", "yes")]
)
def test_bad_config_values_are_refused(field, value):
    with pytest.raises(ModelError, match=field):
        HDraggnConfig(**{field: value})


def test_bad_config_in_a_model_directory_is_refused(model, tmp_path):
    model.save(tmp_path / "h")
    path = tmp_path / "h" / "config.json"
    header = json.loads(path.read_text())
    header["config"]["char_kernel"] = 4
    path.write_text(json.dumps(header))
    with pytest.raises(ModelError, match="char_kernel must be odd"):
        load_model(tmp_path / "h")


def test_reads_action_commands_as_characters_when_asked(train_examples, fast):
    """Supported rather than refused: each character is then a token with its own features."""
    config = replace(TINY, action_characters=True)
    trained = train_model(
        "h-draggn", train_examples, seed=0, config=config, training=replace(fast, epochs=3),
        progress=False,
    )  # fmt: skip
    assert trained.needs_kind
    assert {"g", "o", " ", "room"} <= set(trained.vocabulary.tokens)
    assert len(trained.predict(["go up two steps"], kind=UnitKind.ACTION)) == 1
    with pytest.raises(ModelError, match="character by character"):
        trained.predict(["go up two steps"])


def test_cli_train_and_evaluate(capsys, tiny_data_dir, tmp_path):
    out = tmp_path / "model"
    code = main(
        ["train", "--arch", "h-draggn", "--data", str(tiny_data_dir), "--seed", "0",
         "--epochs", "2", "--learning-rate", "0.01", "--quiet", "--out", str(out)]
    )  # fmt: skip
    assert code == 0
    assert "trained h-draggn for 2 epoch(s)" in capsys.readouterr().out
    code = main(
        ["evaluate", "--model", str(out), "--data", str(tiny_data_dir), "--split", "standard",
         "--json"]
    )  # fmt: skip
    assert code == 0
    payload = json.loads(capsys.readouterr().out)
    assert set(payload["columns"]) >= {"action", "goal"}


def test_reproduce_with_an_architecture_the_paper_lacks(capsys, tiny_data_dir, tmp_path):
    out = tmp_path / "repro"
    code = main(
        ["reproduce", "--data", str(tiny_data_dir), "--archs", "i-draggn,h-draggn",
         "--seeds", "0", "--epochs", "1", "--curve-sizes", "", "--action-text", "words",
         "--quiet", "--out", str(out)]
    )  # fmt: skip
    captured = capsys.readouterr()
    assert code == 0
    assert "0 of 4 runs already finished; 4 to go" in captured.err
    summary = json.loads((out / "table3.json").read_text())
    assert list(summary["table"]) == ["i-draggn", "h-draggn"]
    row = summary["table"]["h-draggn"]
    assert row["paper"] == {} and row["within_target"] == {}
    assert len(row["per_seed"]["overall"]) == 1
    table = (out / "table3.md").read_text()
    [line] = [line for line in table.splitlines() if line.startswith("| h-draggn |")]
    assert "(" not in line and "✓" not in line and "✗" not in line
    assert "Not in the paper (no bracket, no verdict): h-draggn." in table
    assert (out / "table3.png").read_bytes()[:4] == b"\x89PNG"


def test_reproduce_refuses_an_unknown_architecture(capsys, tiny_data_dir, tmp_path):
    argv = ["reproduce", "--data", str(tiny_data_dir), "--archs", "k-draggn", "--out",
            str(tmp_path / "r")]  # fmt: skip
    assert main(argv) != 0
    assert "unknown architecture 'k-draggn'" in capsys.readouterr().err
