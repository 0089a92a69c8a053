"""Training: Adam, batch 16, 125 epochs, learning rate 1e-4 (the paper), seeded and deterministic.

Same seed, same data, same config -> bit-identical weights on CPU. Initialisation and dropout
draw from torch's default generator, so training runs inside ``torch.random.fork_rng`` seeded
with ``seed`` (the caller's global state is untouched); batch order comes from a separate
``torch.Generator`` seeded with the same seed.

Speed matters (the Table 3 reproduction trains 18 models): sequences are padded once into
one tensor, batches are *length-bucketed* (shuffle, cut into pools of 32 batches, sort each
pool by length, cut into batches of 16, shuffle the batches) so little time goes into pads,
and no per-step ``.item()`` synchronisation happens; metrics are summed as tensors.

Ctrl-C during training stops after the current batch and returns the model trained so far
(``metrics["interrupted"]`` is true), so the caller can still save a usable checkpoint.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

import torch
from torch import Tensor, nn
from tqdm import tqdm

from draggn.errors import DataError, ModelError
from draggn.language.readers import Example, explode_segments
from draggn.language.schema import Step
from draggn.language.tokenize import Vocabulary, tokenize
from draggn.models.config import Architecture, GroundingConfig, default_config
from draggn.models.grounding_model import GroundingModel
from draggn.models.layers import IGNORE
from draggn.models.network import pad_batch
from draggn.models.outputs import FactoredSpace, OutputSpace, PairSpace

#: how many batches are sorted together by length (bucketing keeps order random across pools)
POOL_BATCHES = 32


@dataclass(frozen=True)
class TrainingConfig:
    """Optimisation settings; defaults are the paper's."""

    epochs: int = 125
    batch_size: int = 16
    learning_rate: float = 1e-4
    validation_fraction: float = 0.0
    patience: int | None = None
    bucket_by_length: bool = True

    def __post_init__(self) -> None:
        if self.epochs < 1:
            raise ModelError(f"epochs must be at least 1, got {self.epochs}")
        if self.batch_size < 1:
            raise ModelError(f"batch size must be at least 1, got {self.batch_size}")
        if not self.learning_rate > 0:
            raise ModelError(f"learning rate must be positive, got {self.learning_rate}")
        if not 0.0 <= self.validation_fraction < 1.0:
            raise ModelError(
                f"validation fraction must be in [0, 1), got {self.validation_fraction}"
            )
        if self.patience is not None and self.patience < 1:
            raise ModelError(f"patience must be at least 1 epoch, got {self.patience}")
        if self.patience is not None and self.validation_fraction == 0.0:
            raise ModelError("early stopping (patience) needs a validation fraction above 0")


@dataclass
class _Tensors:
    tokens: Tensor  # (N, T) padded ids
    lengths: Tensor  # (N,)
    targets: Tensor  # (N, heads)


def train_model(
    arch: Architecture | str,
    train_examples: Sequence[Example],
    *,
    seed: int,
    config: GroundingConfig | None = None,
    epochs: int | None = None,
    training: TrainingConfig | None = None,
    progress: bool = True,
    description: str = "",
    threads: int | None = 1,
) -> GroundingModel:
    """Train one grounding model on one-step examples (segmented compounds are split first).

    ``epochs`` overrides ``training.epochs``. ``description`` is stored in the metrics to say
    what data the model saw. ``threads`` is torch's intra-op thread count while training
    (restored afterwards; ``None`` leaves it alone): these networks are so small that one
    thread is fastest, and several threads on a busy machine are many times slower.
    """
    arch = Architecture.parse(arch) if isinstance(arch, str) else arch
    config = config or default_config(arch)
    training = training or TrainingConfig()
    if epochs is not None:
        training = TrainingConfig(**{**asdict(training), "epochs": epochs})
    examples = _single_step_examples(train_examples)
    token_lists = [tokenize(e.text, normalize_numbers=config.normalize_numbers) for e in examples]
    vocabulary = Vocabulary.build(token_lists)
    steps = [e.task.steps[0] for e in examples]
    space: OutputSpace = (
        PairSpace.from_steps(steps) if arch is Architecture.SINGLE_RNN else FactoredSpace()
    )
    data = _tensors([vocabulary.encode(t) for t in token_lists], steps, space)
    train_part, validation_part = _carve_validation(data, training.validation_fraction, seed)
    previous_threads = torch.get_num_threads()
    try:
        if threads is not None:
            torch.set_num_threads(threads)
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(seed)
            model = GroundingModel(arch, config, vocabulary, space)
            history = _fit(model.network, train_part, validation_part, training, seed, progress)
    finally:
        torch.set_num_threads(previous_threads)
    history.update(
        arch=arch.value,
        seed=seed,
        data={
            "description": description,
            "examples": len(examples),
            "train": int(train_part.tokens.shape[0]),
            "validation": 0 if validation_part is None else int(validation_part.tokens.shape[0]),
        },
        training=asdict(training),
    )
    model.metrics = history
    return model


def _single_step_examples(examples: Sequence[Example]) -> list[Example]:
    flat = explode_segments(list(examples))
    for example in flat:
        if example.task.is_compound:
            raise DataError(
                f"{example.where}: a compound label without segments cannot train a one-step "
                f"model ({example.label!r})"
            )
    if not flat:
        raise DataError("no training examples")
    return flat


def _tensors(ids: list[list[int]], steps: list[Step], space: OutputSpace) -> _Tensors:
    tokens, lengths = pad_batch(ids)
    targets = torch.tensor([space.encode(step) for step in steps], dtype=torch.long)
    return _Tensors(tokens, lengths, targets)


def _subset(data: _Tensors, index: Tensor) -> _Tensors:
    lengths = data.lengths[index]
    width = int(lengths.max())
    return _Tensors(data.tokens[index, :width], lengths, data.targets[index])


def _carve_validation(
    data: _Tensors, fraction: float, seed: int
) -> tuple[_Tensors, _Tensors | None]:
    if fraction == 0.0:
        return data, None
    count = data.tokens.shape[0]
    held = round(count * fraction)
    if held < 1 or held >= count:
        raise ModelError(
            f"validation fraction {fraction} of {count} examples leaves no validation or no "
            "training examples"
        )
    order = torch.randperm(count, generator=torch.Generator().manual_seed(seed + 7919))
    return _subset(data, order[held:]), _subset(data, order[:held])


def epoch_batches(
    lengths: Tensor, batch_size: int, generator: torch.Generator, bucket: bool
) -> list[Tensor]:
    """Index tensors of one epoch's batches, every example exactly once."""
    count = lengths.shape[0]
    order = torch.randperm(count, generator=generator)
    if not bucket:
        return list(order.split(batch_size))
    batches: list[Tensor] = []
    pool = batch_size * POOL_BATCHES
    for start in range(0, count, pool):
        chunk = order[start : start + pool]
        chunk = chunk[torch.argsort(lengths[chunk], stable=True)]
        batches += list(chunk.split(batch_size))
    shuffle = torch.randperm(len(batches), generator=generator).tolist()
    return [batches[i] for i in shuffle]


def _fit(
    network: nn.Module,
    train: _Tensors,
    validation: _Tensors | None,
    training: TrainingConfig,
    seed: int,
    progress: bool,
) -> dict[str, Any]:
    optimizer = torch.optim.Adam(network.parameters(), lr=training.learning_rate, fused=True)
    generator = torch.Generator().manual_seed(seed)
    lengths_list = train.lengths.tolist()
    history: dict[str, Any] = {"epochs": [], "interrupted": False, "stopped_early": False}
    best: tuple[float, int, dict[str, Tensor]] | None = None
    started = time.perf_counter()
    bar = tqdm(
        range(training.epochs),
        desc="training",
        unit="epoch",
        file=sys.stderr,
        disable=not progress,
        leave=False,
    )
    try:
        for epoch in bar:
            network.train()
            loss_sum = torch.zeros(())
            correct = torch.zeros((), dtype=torch.long)
            for index in epoch_batches(
                train.lengths, training.batch_size, generator, training.bucket_by_length
            ):
                width = max(lengths_list[i] for i in index.tolist())
                targets = train.targets[index]
                logits, loss = network(train.tokens[index, :width], train.lengths[index], targets)
                optimizer.zero_grad(set_to_none=True)
                loss.backward()
                optimizer.step()
                loss_sum += loss.detach() * index.shape[0]
                correct += _exact_matches(logits, targets)
            record: dict[str, Any] = {
                "epoch": epoch + 1,
                "loss": float(loss_sum) / train.tokens.shape[0],
                "train_accuracy": int(correct) / train.tokens.shape[0],
            }
            if validation is not None:
                record["validation_accuracy"] = _accuracy(network, validation)
            history["epochs"].append(record)
            bar.set_postfix(loss=f"{record['loss']:.3f}", acc=f"{record['train_accuracy']:.3f}")
            if validation is not None:
                score = record["validation_accuracy"]
                if best is None or score > best[0]:
                    best = (score, epoch + 1, _copy_state(network))
                elif training.patience is not None and epoch + 1 - best[1] >= training.patience:
                    history["stopped_early"] = True
                    break
    except KeyboardInterrupt:
        history["interrupted"] = True
    finally:
        bar.close()
    if best is not None:
        network.load_state_dict(best[2])
        history["best_epoch"] = best[1]
        history["best_validation_accuracy"] = best[0]
    network.eval()
    history["seconds"] = time.perf_counter() - started
    return history


def _exact_matches(logits: list[Tensor], targets: Tensor) -> Tensor:
    """How many rows have every labelled head's argmax right (unlabelled heads count as right)."""
    ok = torch.ones(targets.shape[0], dtype=torch.bool)
    for head, head_logits in enumerate(logits):
        column = targets[:, head]
        ok &= (head_logits.argmax(dim=1) == column) | (column == IGNORE)
    return ok.sum()


def _accuracy(network: nn.Module, data: _Tensors) -> float:
    """Exact head-wise accuracy without dropout (decoding masks are not needed: gold is valid)."""
    network.eval()
    with torch.inference_mode():
        logits, _ = network(data.tokens, data.lengths)
        correct = int(_exact_matches(logits, data.targets))
    network.train()
    return correct / data.tokens.shape[0]


def _copy_state(network: nn.Module) -> dict[str, Tensor]:
    return {k: v.detach().clone() for k, v in network.state_dict().items()}
