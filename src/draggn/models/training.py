"""Training: Adam, batch 16, 125 epochs (the paper), seeded and deterministic on CPU.

Same seed, same data, same config -> bit-identical weights. Initialisation draws from torch's
default generator inside ``torch.random.fork_rng`` seeded with the seed (the caller's global
state is untouched); batch order and dropout masks come from two ``torch.Generator`` objects
seeded from it.

**The plain path** (the default, every architecture, :func:`_fit_plain`) trains the network
module itself: its own ``forward`` and loss, its own parameters, seeds one after another. An
edit to a network's ``forward`` is what training runs. For networks with a
:class:`~draggn.models.layers.Layout` (Single-RNN, J-, I-DRAGGN) the trainer draws each
step's dropout masks itself (:func:`~draggn.models.stacked.draw_member_masks`) and hands them
to the layout's :class:`~draggn.models.layers.Dropout` modules; any other dropout draws from
torch's default generator, seeded per run inside ``fork_rng``.

**The stacked path** (opt-in, ``TrainingConfig(stack_seeds=True)``, :func:`_fit`) trains
several seeds of Single-RNN, J- or I-DRAGGN as one batched computation
(:mod:`draggn.models.stacked`): the same batches, the same masks, the same loss and Adam, so
member *s* follows the trajectory of seed *s* on the plain path; the hand-written batched
GRU rounds differently from ``torch.nn.GRU`` (about 1e-7 per step), so the two agree to float
precision, not bit for bit (tested). It exists for speed: three seeds cost about one. A
network of another class (H-DRAGGN, or any subclass, whose ``forward`` the stacked layout
cannot know) trains on the plain path even when stacking is asked for.

Speed: sequences are padded once into one tensor; batches are *length-bucketed* (shuffle,
cut into pools of 32 batches, sort each pool by length, cut into batches, shuffle the
batches), so little time goes into padding; a short batch is filled up with label-less rows
that the loss ignores; metrics are summed as tensors, without a per-step ``.item()``.

Ctrl-C during training stops and returns the models as they were at the end of the last
*completed* epoch (or at their best validation epoch), never the half-updated weights of the
batch it interrupted: each epoch's end is snapshotted, and the history is cut back to it.
``metrics["interrupted"]`` is then true, and ``metrics["epochs"]`` says how far it got; with
no completed epoch it is empty and the caller should not save the model at all.

Both paths give the same guarantees: seeded and deterministic, the same length-bucketed
batches, validation, patience, temperature, Ctrl-C, progress bar, history (whose ``path``
says which ran).
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, replace
from functools import partial
from typing import Any

import torch
from torch import Tensor
from tqdm import tqdm

from draggn.errors import DataError, ModelError
from draggn.language.readers import Example, explode_segments
from draggn.language.schema import Step
from draggn.models.config import Architecture, GroundingConfig, default_config
from draggn.models.decoding import fit_temperature
from draggn.models.grounding_model import GroundingModel
from draggn.models.layers import IGNORE, Dropout, layout_modules
from draggn.models.network import NetworkInput, build_network, network_input, run_network
from draggn.models.outputs import FactoredSpace, OutputSpace, PairSpace
from draggn.models.reading import training_vocabulary
from draggn.models.stacked import (
    MaskShape,
    StackedNetwork,
    can_stack,
    draw_member_masks,
    stacked_exact_matches,
    stacked_loss,
)

#: how many batches are sorted together by length (bucketing keeps order random across pools)
POOL_BATCHES = 32
#: the learning rate the paper states; see :data:`RELEASED_CODE_LEARNING_RATE`
PAPER_LEARNING_RATE = 1e-4
#: the rate the authors' released code actually trained with: it builds
#: ``tf.train.AdamOptimizer()`` without arguments, whose default is 1e-3
RELEASED_CODE_LEARNING_RATE = 1e-3
#: offsets that derive the dropout and validation generators' seeds from the run's seed
_DROPOUT_SEED_OFFSET = 1_000_003
_VALIDATION_SEED_OFFSET = 7_919


@dataclass(frozen=True)
class TrainingConfig:
    """Optimisation settings; defaults are the reproduction's recipe.

    The paper's epochs and batch; the learning rate its authors' released code trained with
    (1e-3, :data:`RELEASED_CODE_LEARNING_RATE`), as ``draggn reproduce`` uses: at the paper's
    stated 1e-4 (:data:`PAPER_LEARNING_RATE`) 125 epochs underfit goal commands.
    ``stack_seeds`` trains several seeds as one batched network (``stacked.py``): an opt-in
    speed-up, equal to the plain path to float precision (see the module docstring).
    """

    epochs: int = 125
    batch_size: int = 16
    learning_rate: float = RELEASED_CODE_LEARNING_RATE
    validation_fraction: float = 0.0
    patience: int | None = None
    bucket_by_length: bool = True
    stack_seeds: bool = False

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
    chars: Tensor | None = None  # (N, T, C) character ids, for networks that read them

    @property
    def inputs(self) -> NetworkInput:
        return NetworkInput(self.tokens, self.lengths, self.chars)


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
    (model,) = train_models(
        arch, train_examples, seeds=[seed], config=config, epochs=epochs, training=training,
        progress=progress, description=description, threads=threads,
    )  # fmt: skip
    return model


def train_models(
    arch: Architecture | str,
    train_examples: Sequence[Example],
    *,
    seeds: Sequence[int],
    config: GroundingConfig | None = None,
    epochs: int | None = None,
    training: TrainingConfig | None = None,
    progress: bool = True,
    description: str = "",
    threads: int | None = 1,
) -> list[GroundingModel]:
    """Train one model per seed; each equals its :func:`train_model`.

    Seeds train one after another on the plain path, or as one batched network when
    ``training.stack_seeds`` is set and the networks are of a class the stacked layout
    knows (:func:`~draggn.models.stacked.can_stack`).
    """
    arch = Architecture.parse(arch) if isinstance(arch, str) else arch
    if not seeds:
        raise ModelError("train_models needs at least one seed")
    if len(set(seeds)) != len(seeds):
        raise ModelError(f"seeds must be distinct, got {list(seeds)}")
    config = config or default_config(arch)
    training = training or TrainingConfig()
    if epochs is not None:
        training = replace(training, epochs=epochs)
    examples = _single_step_examples(train_examples)
    typed = [config.tokens(e.text, e.task.steps[0].kind) for e in examples]
    vocabulary, token_lists = training_vocabulary(config, typed)
    steps = [e.task.steps[0] for e in examples]
    space: OutputSpace = (
        PairSpace.from_steps(steps)
        if arch is Architecture.SINGLE_RNN
        else FactoredSpace.for_steps(steps)
    )
    ids = [vocabulary.encode(t) for t in token_lists]
    data = _tensors(network_input(arch, ids, token_lists), steps, space)
    parts = [_carve_validation(data, training.validation_fraction, seed) for seed in seeds]
    previous_threads = torch.get_num_threads()
    try:
        if threads is not None:
            torch.set_num_threads(threads)
        networks = []
        for seed in seeds:
            with torch.random.fork_rng(devices=[]):
                torch.manual_seed(seed)
                networks.append(build_network(arch, config, len(vocabulary), space.head_sizes))
        if training.stack_seeds and all(can_stack(network) for network in networks):
            histories = _fit(networks, parts, training, seeds, config.dropout, progress)
        else:
            histories = [
                _fit_plain(network, part, training, seed, config.dropout, progress)
                for network, part, seed in zip(networks, parts, seeds, strict=True)
            ]
    finally:
        torch.set_num_threads(previous_threads)
    models = []
    for seed, network, history, (train_part, validation_part) in zip(
        seeds, networks, histories, parts, strict=True
    ):
        held = 0 if validation_part is None else int(validation_part.tokens.shape[0])
        history.update(
            arch=arch.value,
            seed=seed,
            data={
                "description": description,
                "examples": len(examples),
                "train": int(train_part.tokens.shape[0]),
                "validation": held,
            },
            training=asdict(training),
        )
        member_config = config
        if validation_part is not None:  # calibrate confidences on data training never saw
            logits = _network_logits(network, validation_part)
            temperature = fit_temperature(logits, validation_part.targets)
            member_config = replace(config, temperature=temperature)
            history["temperature"] = temperature
        models.append(GroundingModel(arch, member_config, vocabulary, space, network, history))
    return models


def drop_aliased_rows(examples: Sequence[Example]) -> tuple[list[Example], list[Example]]:
    """``(kept, dropped)``: the rows whose label was read as written, and those the reader
    mapped through the alias table (``Example.aliased_from``).

    Every command that trains on the real data leaves the aliased rows out: the one such
    training row, ``West 3`` read as ``Left 3``, is a pair the unseen split holds out of
    training (kept, Single-RNN scores 9.1% on unseen pairs instead of 0).
    """
    kept = [example for example in examples if example.aliased_from is None]
    dropped = [example for example in examples if example.aliased_from is not None]
    return kept, dropped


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


def _tensors(inputs: NetworkInput, steps: list[Step], space: OutputSpace) -> _Tensors:
    targets = torch.tensor([space.encode(step) for step in steps], dtype=torch.long)
    return _Tensors(inputs.tokens, inputs.lengths, targets, inputs.chars)


def _subset(data: _Tensors, index: Tensor) -> _Tensors:
    """Rows ``index``, cut to their widest text (and, for characters, their longest token)."""
    lengths = data.lengths[index]
    width = int(lengths.max())
    chars = None
    if data.chars is not None:
        chars = data.chars[index, :width]
        longest = max(1, int((chars != 0).sum(dim=2).max()))
        chars = chars[:, :, :longest]
    return _Tensors(data.tokens[index, :width], lengths, data.targets[index], chars)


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
    generator = torch.Generator().manual_seed(seed + _VALIDATION_SEED_OFFSET)
    order = torch.randperm(count, generator=generator)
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


def _with_blank_row(data: _Tensors) -> _Tensors:
    """Append one label-less row (a single pad token) used to fill up short batches."""
    blank_targets = torch.full((1, data.targets.shape[1]), IGNORE, dtype=torch.long)
    return _Tensors(
        torch.cat([data.tokens, data.tokens.new_zeros(1, data.tokens.shape[1])]),
        torch.cat([data.lengths, data.lengths.new_ones(1)]),
        torch.cat([data.targets, blank_targets]),
    )


@dataclass
class _Epoch:
    """One epoch of every member's batches, stacked: index [step, member, row]."""

    tokens: Tensor  # (S, E, B, T)
    lengths: Tensor  # (S, E, B)
    targets: Tensor  # (S, E, B, heads)
    member_widths: list[list[int]]  # [S][E] widest real row of each member's batch
    rows: Tensor  # (S, E) real rows per batch


def _stack_epoch(
    members: Sequence[_Tensors], generators: Sequence[torch.Generator], training: TrainingConfig
) -> _Epoch:
    size = training.batch_size
    tokens, lengths, targets, rows = [], [], [], []
    for data, generator in zip(members, generators, strict=True):
        real = data.tokens.shape[0] - 1  # the last row is the blank filler
        batches = epoch_batches(data.lengths[:real], size, generator, training.bucket_by_length)
        index = torch.full((len(batches), size), real, dtype=torch.long)
        for step, batch in enumerate(batches):
            index[step, : batch.shape[0]] = batch
        tokens.append(data.tokens[index])  # (S, B, T)
        lengths.append(data.lengths[index])
        targets.append(data.targets[index])
        rows.append(torch.tensor([b.shape[0] for b in batches]))
    stacked_lengths = torch.stack(lengths, dim=1)  # (S, E, B)
    widths = stacked_lengths.amax(dim=2).tolist()  # (S, E)
    return _Epoch(
        torch.stack(tokens, dim=1), stacked_lengths, torch.stack(targets, dim=1), widths,
        torch.stack(rows, dim=1),
    )  # fmt: skip


@dataclass
class _MemberState:
    history: dict[str, Any]
    best: tuple[float, int, dict[str, Tensor]] | None = None
    stopped: bool = False
    #: (epochs completed, weights at the end of the last of them): what an interrupt keeps
    last_good: tuple[int, dict[str, Tensor]] | None = None

    def remember_epoch(self, weights: dict[str, Tensor]) -> None:
        self.last_good = (len(self.history["epochs"]), weights)

    def rewind(self) -> dict[str, Tensor] | None:
        """Mark the run interrupted and cut it back to the last completed epoch; that
        epoch's weights (None when no epoch completed)."""
        self.history["interrupted"] = True
        kept = self.last_good[0] if self.last_good is not None else 0
        del self.history["epochs"][kept:]
        if self.best is not None and self.best[1] > kept:
            self.best = None  # interrupted between recording the best and keeping it
        return self.last_good[1] if self.last_good is not None else None


def _fit(
    networks: list[torch.nn.Module],
    parts: list[tuple[_Tensors, _Tensors | None]],
    training: TrainingConfig,
    seeds: Sequence[int],
    dropout: float,
    progress: bool,
) -> list[dict[str, Any]]:
    stacked = StackedNetwork(networks, dropout)
    optimizer = torch.optim.Adam(stacked.parameters(), lr=training.learning_rate, fused=True)
    order_generators = [torch.Generator().manual_seed(seed) for seed in seeds]
    dropout_generators = [
        torch.Generator().manual_seed(seed + _DROPOUT_SEED_OFFSET) for seed in seeds
    ]
    train_parts = [_with_blank_row(train) for train, _ in parts]
    sizes = torch.tensor([train.tokens.shape[0] for train, _ in parts], dtype=torch.float)
    validation = _stack_validation([v for _, v in parts])
    states = [_MemberState(_new_history("stacked")) for _ in seeds]
    started = time.perf_counter()
    bar = _epoch_bar(training, progress)
    try:
        for epoch in bar:
            stacked.train()
            batches = _stack_epoch(train_parts, order_generators, training)
            loss_sum = torch.zeros(len(seeds))
            correct = torch.zeros(len(seeds), dtype=torch.long)
            for step in range(batches.tokens.shape[0]):
                own = batches.member_widths[step]
                width = max(own)
                masks = stacked.draw_masks(dropout_generators, training.batch_size, own, width)
                targets = batches.targets[step]
                logits = stacked(batches.tokens[step, :, :, :width], batches.lengths[step], masks)
                member_loss = stacked_loss(logits, targets)
                optimizer.zero_grad(set_to_none=True)
                member_loss.sum().backward()
                optimizer.step()
                loss_sum += member_loss.detach() * batches.rows[step]
                correct += stacked_exact_matches(logits, targets)
            losses = loss_sum / sizes
            _record_epoch(stacked, states, epoch, losses, correct / sizes, validation, training)
            for member, state in enumerate(states):
                state.remember_epoch(stacked.member_state(member))
            bar.set_postfix(loss=f"{float(losses.mean()):.3f}")
            if all(state.stopped for state in states):
                break
    except KeyboardInterrupt:
        kept = [state.rewind() for state in states]
    else:
        kept = [None for _ in states]
    finally:
        bar.close()
    seconds = time.perf_counter() - started
    for member, (network, state) in enumerate(zip(networks, states, strict=True)):
        last = kept[member] if kept[member] is not None else stacked.member_state(member)
        _finish(network, state, seconds, len(seeds), last=last)
    return [state.history for state in states]


def _new_history(path: str) -> dict[str, Any]:
    return {"epochs": [], "interrupted": False, "stopped_early": False, "path": path}


def _epoch_bar(training: TrainingConfig, progress: bool) -> tqdm:
    return tqdm(
        range(training.epochs), desc="training", unit="epoch", file=sys.stderr,
        disable=not progress, leave=False,
    )  # fmt: skip


def _finish(
    network: torch.nn.Module,
    state: _MemberState,
    seconds: float,
    ensemble: int,
    last: dict[str, Tensor] | None = None,
) -> None:
    """Load the best epoch's weights (else ``last``, the final ones if given) and record how
    the run went."""
    if state.best is not None:
        network.load_state_dict(state.best[2])
        state.history["best_epoch"] = state.best[1]
        state.history["best_validation_accuracy"] = state.best[0]
    elif last is not None:
        network.load_state_dict(last)
    network.eval()
    state.history["seconds"] = seconds
    state.history["ensemble_size"] = ensemble


def _record_epoch(
    stacked: StackedNetwork,
    states: list[_MemberState],
    epoch: int,
    losses: Tensor,
    accuracies: Tensor,
    validation: _Tensors | None,
    training: TrainingConfig,
) -> None:
    scores = None if validation is None else _validation_accuracy(stacked, validation)
    for member, state in enumerate(states):
        if state.stopped:
            continue
        score = None if scores is None else scores[member]
        _record_member_epoch(
            state, epoch, float(losses[member]), float(accuracies[member]), score, training,
            partial(stacked.member_state, member),
        )  # fmt: skip


def _record_member_epoch(
    state: _MemberState,
    epoch: int,
    loss: float,
    accuracy: float,
    score: float | None,
    training: TrainingConfig,
    snapshot: Callable[[], dict[str, Tensor]],
) -> None:
    """Append one epoch to the history; keep the best epoch's weights; stop on patience."""
    record: dict[str, Any] = {"epoch": epoch + 1, "loss": loss, "train_accuracy": accuracy}
    state.history["epochs"].append(record)
    if score is None:
        return
    record["validation_accuracy"] = score
    if state.best is None or score > state.best[0]:
        state.best = (score, epoch + 1, snapshot())
    elif training.patience is not None and epoch + 1 - state.best[1] >= training.patience:
        state.stopped = True
        state.history["stopped_early"] = True


def _stack_validation(parts: list[_Tensors | None]) -> _Tensors | None:
    if parts[0] is None:
        return None
    present = [p for p in parts if p is not None]
    width = max(p.tokens.shape[1] for p in present)
    tokens = [torch.nn.functional.pad(p.tokens, (0, width - p.tokens.shape[1])) for p in present]
    return _Tensors(
        torch.stack(tokens),
        torch.stack([p.lengths for p in present]),
        torch.stack([p.targets for p in present]),
    )


def _validation_accuracy(stacked: StackedNetwork, validation: _Tensors) -> list[float]:
    """Per member, exact head-wise accuracy on its validation rows, without dropout."""
    stacked.eval()
    with torch.inference_mode():
        logits = stacked(validation.tokens, validation.lengths, None)
        correct = stacked_exact_matches(logits, validation.targets)
    stacked.train()
    return (correct.float() / validation.tokens.shape[1]).tolist()


# -- the plain path: one network module, its own forward and loss ---------------------------


def _fit_plain(
    network: torch.nn.Module,
    part: tuple[_Tensors, _Tensors | None],
    training: TrainingConfig,
    seed: int,
    dropout: float,
    progress: bool,
) -> dict[str, Any]:
    """Train one network as written; the history :func:`_fit` gives.

    Batches are :func:`epoch_batches` from a generator seeded with ``seed``, dropout masks of
    the layout's modules come from a generator seeded with the run's dropout seed (both as on
    the stacked path, see :class:`_LayoutMasks`); any other dropout draws from torch's default
    generator, seeded with the dropout seed inside ``fork_rng`` so the caller's random state
    is untouched.
    """
    train, validation = part
    optimizer = torch.optim.Adam(network.parameters(), lr=training.learning_rate, fused=True)
    order_generator = torch.Generator().manual_seed(seed)
    masks = _LayoutMasks.for_network(network, dropout, training.batch_size, seed)
    state = _MemberState(_new_history("plain"))
    snapshot = partial(_copy_state, network)
    started = time.perf_counter()
    bar = _epoch_bar(training, progress)
    try:
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(seed + _DROPOUT_SEED_OFFSET)
            for epoch in bar:
                loss, accuracy = _plain_epoch(
                    network, optimizer, train, training, order_generator, masks
                )
                score = None if validation is None else _plain_accuracy(network, validation)
                _record_member_epoch(state, epoch, loss, accuracy, score, training, snapshot)
                state.remember_epoch(snapshot())
                bar.set_postfix(loss=f"{loss:.3f}")
                if state.stopped:
                    break
    except KeyboardInterrupt:
        kept = state.rewind()
    else:
        kept = None
    finally:
        bar.close()
        if masks is not None:
            masks.clear()
    _finish(network, state, time.perf_counter() - started, 1, last=kept)
    return state.history


@dataclass
class _LayoutMasks:
    """The dropout masks of one plain run, drawn as the stacked path draws them.

    For a network with a :class:`~draggn.models.layers.Layout`, each step's masks come in one
    draw from the run's own generator (:func:`~draggn.models.stacked.draw_member_masks`, the
    stacked path's draw for one member) and are handed to the layout's
    :class:`~draggn.models.layers.Dropout` modules: each encoder's embedding dropout, each
    head's hidden-layer dropout. That makes the plain and the stacked path see the same
    masks. The forward pass stays the network's own; the masks only say which units drop.
    """

    generator: torch.Generator
    keep: float
    shape: MaskShape
    encoders: list[Dropout]
    heads: list[Dropout]

    @classmethod
    def for_network(
        cls, network: torch.nn.Module, dropout: float, batch: int, seed: int
    ) -> _LayoutMasks | None:
        """None when there is nothing to draw (no dropout) or no layout to draw it for."""
        modules = layout_modules(network)
        if dropout == 0.0 or modules is None:
            return None
        encoders, heads = modules
        head_sizes = [h.hidden.out_features for h in heads]
        dim = encoders[0].embedding.embedding_dim
        return cls(
            torch.Generator().manual_seed(seed + _DROPOUT_SEED_OFFSET),
            1.0 - dropout,
            MaskShape(len(encoders), batch, dim, head_sizes),
            [e.dropout for e in encoders],
            [h.dropout for h in heads],
        )

    def draw(self, width: int) -> None:
        """This step's masks, for a batch whose widest text has ``width`` tokens."""
        embedding, heads = draw_member_masks(self.generator, self.keep, self.shape, width)
        scale = 1.0 / self.keep
        for module, mask in zip(self.encoders, embedding, strict=True):
            module.mask = mask * scale
        head_masks = (heads * scale).split(self.shape.head_sizes, dim=-1)
        for module, mask in zip(self.heads, head_masks, strict=True):
            module.mask = mask

    def clear(self) -> None:
        """Back to plain ``nn.Dropout`` (inference, Monte Carlo dropout)."""
        for module in (*self.encoders, *self.heads):
            module.mask = None


def _plain_epoch(
    network: torch.nn.Module,
    optimizer: torch.optim.Optimizer,
    train: _Tensors,
    training: TrainingConfig,
    generator: torch.Generator,
    masks: _LayoutMasks | None,
) -> tuple[float, float]:
    """One pass over the length-bucketed batches; (mean loss, exact-match accuracy)."""
    network.train()
    loss_sum = torch.zeros(())
    correct = torch.zeros((), dtype=torch.long)
    size, bucket = training.batch_size, training.bucket_by_length
    for index in epoch_batches(train.lengths, size, generator, bucket):
        batch = _subset(train, index)
        if masks is not None:
            masks.draw(batch.tokens.shape[1])
        logits, loss = run_network(network, batch.inputs, batch.targets)
        assert loss is not None
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()
        loss_sum += loss.detach() * index.shape[0]
        correct += _exact_matches([head.detach() for head in logits], batch.targets)
    count = train.tokens.shape[0]
    return float(loss_sum / count), float(correct) / count


def _copy_state(network: torch.nn.Module) -> dict[str, Tensor]:
    return {name: value.detach().clone() for name, value in network.state_dict().items()}


def _exact_matches(logits: list[Tensor], targets: Tensor) -> Tensor:
    """How many rows have every labelled head right (a 0-dim tensor: no ``.item()``): the
    stacked count of a one-member stack."""
    return stacked_exact_matches([h.unsqueeze(0) for h in logits], targets.unsqueeze(0))[0]


def _network_logits(network: torch.nn.Module, data: _Tensors) -> list[Tensor]:
    """Every head's logits for ``data``, without dropout or gradients (any network kind)."""
    network.eval()
    with torch.inference_mode():
        logits, _ = run_network(network, data.inputs)
    return list(logits)


def _plain_accuracy(network: torch.nn.Module, validation: _Tensors) -> float:
    """Exact head-wise accuracy on the validation rows, without dropout."""
    logits = _network_logits(network, validation)
    return float(_exact_matches(logits, validation.targets)) / validation.tokens.shape[0]
