"""The embedded default model: trained on the synthetic corpus on first use, then cached.

draggn ships no weights; it ships the recipe. The first ``draggn run`` without ``--model``
trains an I-DRAGGN on the seeded synthetic corpus (about a minute and a half on two cores, with a
progress bar) and stores it under the user cache directory, or under ``$DRAGGN_HOME`` when
that is set. The directory name carries a fingerprint of the recipe, so a new release with a
different recipe trains a fresh model instead of reusing a stale one.

Two processes starting at once do not both train: a lock file serialises them, and the model
directory appears atomically (it is written elsewhere and renamed into place).
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import os
import random
import re
import sys
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from platformdirs import user_cache_dir

from draggn import __version__
from draggn.errors import ModelError

if TYPE_CHECKING:
    from collections.abc import Mapping

    from draggn.language.readers import Example

HOME_VARIABLE = "DRAGGN_HOME"


@dataclass(frozen=True)
class DefaultRecipe:
    """How the default model is made. Faster than the paper's schedule (it is not a
    reproduction): a larger learning rate and batch need 30 epochs, not 125. Measured on the
    real standard test split (never trained on): action 97.3%, goal 78.9%; on the temporal
    data's 2,572 commands (never trained on either) 78.5% of the formulas; at 15 epochs goal
    accuracy was 61-67% and varied by seed.
    """

    arch: str = "i-draggn"
    corpus_size: int = 6000
    corpus_seed: int = 0
    #: extra random worlds (3-5 rooms, 1-3 blocks) so every colour, shape and several-block
    #: descriptions are seen too, not only the classic world's three rooms and one basket
    extra_worlds: int = 6
    extra_per_world: int = 600
    #: temporal commands ("... but avoid the red room", "through the blue room to ..."),
    #: drawn in a stream of their own so that the corpus of the paper's kinds of command is
    #: exactly what it was before they came: in the classic world, in each random world, and
    #: (with the paper's kinds too) in the crowd's four-room world of the temporal data
    temporal_size: int = 1200
    temporal_per_world: int = 150
    four_rooms: int = 1500
    #: chosen among 0, 1, 2 on development data (the paper's *train* goals, which the default
    #: model never trains on): goal accuracy 79.2 / 79.4 / 81.5 standard, 79.5 / 78.5 / 81.4
    #: unseen; seeds move these scores by about two points
    train_seed: int = 2
    epochs: int = 30
    #: network sizes (I-DRAGGN's defaults are 30 / 30 / 32): eleven callable units and six
    #: slots since temporal commands came, and at the old sizes the paper's goals of the real
    #: train split (never trained on) lost 1.5-2.5 points; at these they lose 0.3-1.2
    embedding_size: int = 40
    hidden_size: int = 48
    head_hidden_size: int = 48
    learning_rate: float = 1e-3
    batch_size: int = 32
    normalize_numbers: bool = True
    #: one normalisation of text (Unicode, case, punctuation runs, emoji) in training and use
    normalize_text: bool = True
    #: the corpus's seeded typos stay out of the vocabulary, so the spelling corrector fixes
    #: them at inference instead of the model knowing "gren" as a word of its own
    min_word_count: int = 3
    #: spelling correction against the vocabulary, in training and at inference
    correct_spelling: bool = True
    #: confidence by Monte Carlo dropout over this many seeded masks. With 16 the mask seed
    #: alone moved the ECE on the real train split (never trained on) from 0.4 to 2.1%; with
    #: 32, 0.7-1.6% over four seeds, and 64 or 128 spread no less (1.0-1.8%) for up to twice
    #: the time of a command (the plain softmax: 6.0%); see docs/language.md
    mc_samples: int = 32
    #: the log-odds factor of goal readings' confidence, fit by maximum likelihood on the
    #: paper's *train* split (never trained on) by ``benchmarks/calibrate_goals.py``: 0.54
    #: over its 1,005 commands read as goals (their ECE 7.4% -> 4.5%). Movements are as
    #: sure as they should be there (factor 0.97, ECE 0.5%), so they keep 1.
    goal_confidence_scale: float = 0.54
    #: trained on the stacked path (``TrainingConfig.stack_seeds``), as every default model
    #: measured in the docs was: the plain path agrees with it only to float precision, and
    #: 30 epochs of that drift would move the documented numbers
    stack_seeds: bool = True

    def fingerprint(self) -> str:
        """Identifies the recipe *and* the code that carries it out (corpus generator, the
        worlds it describes, tokeniser, models, training: :func:`recipe_sources`), so that
        changed code never reuses a stale model."""
        digest = hashlib.sha256()
        payload = json.dumps({**asdict(self), "version": __version__}, sort_keys=True)
        digest.update(payload.encode())
        package = Path(__file__).resolve().parent.parent
        for source in recipe_sources():
            digest.update(source.relative_to(package).as_posix().encode())
            digest.update(source.read_bytes())
        return digest.hexdigest()[:12]


#: the modules whose code makes the default model: :func:`default_corpus` and
#: :func:`_train_default` import them (and, through them, everything :func:`recipe_sources`
#: finds)
RECIPE_MODULES = (
    "draggn.pipeline.default_model",
    "draggn.language.synth",
    "draggn.world.classic",
    "draggn.world.four_rooms",
    "draggn.world.generate",
    "draggn.models.config",
    "draggn.models.training",
)


def recipe_sources() -> list[Path]:
    """Every source file the default model's making can run: :data:`RECIPE_MODULES` and,
    transitively, every ``draggn`` module they import (at the top or inside a function).

    Found by reading the import statements, not by importing, so the answer depends on the
    code only; the package ``__init__`` of a module imported as ``draggn.a.b`` is included
    only when it is imported by name (``from draggn.world import State`` reads
    ``world/__init__.py``). Over-approximating costs a retraining; missing a module would
    reuse a stale model.
    """
    package = Path(__file__).resolve().parent.parent
    seen: set[Path] = set()
    pending = [_module_file(package, name) for name in RECIPE_MODULES]
    while pending:
        path = pending.pop()
        if path is None or path in seen:
            continue
        seen.add(path)
        pending += [_module_file(package, name) for name in _imported_modules(path)]
    return sorted(seen, key=lambda path: path.as_posix())


def _module_file(package: Path, name: str) -> Path | None:
    """The file of module ``draggn.x.y`` (``x/y.py`` or ``x/y/__init__.py``); None for a
    name that is not a module (an attribute: ``from draggn.world import State``)."""
    parts = name.split(".")[1:]
    base = package.joinpath(*parts)
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if parts and candidate.is_file():
            return candidate
    return package / "__init__.py" if not parts else None


#: ``import draggn.x`` and ``from draggn.x import a, b`` (parenthesised over several lines
#: too), at any indentation: imports inside functions count as much as those at the top
_IMPORT = re.compile(
    r"^[ \t]*(?:import[ \t]+(draggn[\w.]*)|from[ \t]+(draggn[\w.]*)[ \t]+import[ \t]+"
    r"(\([^)]*\)|[^\n]*))",
    re.MULTILINE,
)


def _imported_modules(path: Path) -> list[str]:
    """Every ``draggn`` module ``path`` imports; for ``from M import a, b``, M and M.a, M.b
    (whichever of those are modules is decided by :func:`_module_file`).

    A regular expression, not ``ast``: parsing the forty-odd files took seconds, and this
    runs at every start of ``draggn run``. It may also match an import written in a
    docstring, which only over-approximates.
    """
    names: list[str] = []
    for match in _IMPORT.finditer(path.read_text(encoding="utf-8")):
        imported, module, listed = match.groups()
        if imported:
            names.append(imported)
            continue
        names.append(module)
        for item in listed.strip("()").split(","):
            name = item.split("#")[0].split(" as ")[0].strip()
            if name.isidentifier():
                names.append(f"{module}.{name}")
    return names


DEFAULT_RECIPE = DefaultRecipe()


def draggn_home() -> Path:
    """Where draggn keeps what it builds: ``$DRAGGN_HOME`` or the user cache directory."""
    override = os.environ.get(HOME_VARIABLE)
    return Path(override).expanduser() if override else Path(user_cache_dir("draggn"))


def default_model_dir(recipe: DefaultRecipe = DEFAULT_RECIPE) -> Path:
    return draggn_home() / "models" / f"default-{recipe.fingerprint()}"


def ensure_default_model(recipe: DefaultRecipe = DEFAULT_RECIPE, *, progress: bool = True) -> Path:
    """The default model's directory, training the model first if it is not cached yet."""
    target = default_model_dir(recipe)
    if _is_complete(target):
        return target
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise ModelError(
            f"cannot create the model cache {target.parent}: {error.strerror}; "
            f"set {HOME_VARIABLE} to a writable directory"
        ) from None
    lock_path = target.parent / f".{target.name}.lock"
    with open(lock_path, "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not _is_complete(target):
            _train_default(recipe, target, progress=progress)
    return target


def _is_complete(directory: Path) -> bool:
    return (directory / "config.json").is_file() and (directory / "weights.safetensors").is_file()


def default_corpus(recipe: DefaultRecipe = DEFAULT_RECIPE) -> list[Example]:
    """The default model's training data: the classic world, a few random worlds and the
    four-room world."""
    from draggn.language.synth import PAPER_MIX, TEMPORAL_ONLY_MIX, generate_corpus
    from draggn.world.classic import classic_state
    from draggn.world.four_rooms import four_rooms_state
    from draggn.world.generate import random_world

    rng = random.Random(recipe.corpus_seed)
    seed = recipe.corpus_seed
    examples = generate_corpus(recipe.corpus_size, seed, mix=PAPER_MIX)
    worlds = [classic_state()]
    for index in range(recipe.extra_worlds):
        world = random_world(rng, n_rooms=rng.randint(3, 5), n_blocks=rng.randint(1, 3))
        examples += generate_corpus(recipe.extra_per_world, seed + 1 + index, world, mix=PAPER_MIX)
        worlds.append(world)
    temporal = TEMPORAL_ONLY_MIX
    sizes = [recipe.temporal_size] + [recipe.temporal_per_world] * recipe.extra_worlds
    for index, (world, size) in enumerate(zip(worlds, sizes, strict=True)):
        examples += generate_corpus(size, seed + 1000 + index, world, mix=temporal)
    return examples + generate_corpus(recipe.four_rooms, seed + 2000, four_rooms_state())


def _train_default(
    recipe: DefaultRecipe,
    target: Path,
    *,
    progress: bool,
    config_overrides: Mapping[str, Any] | None = None,
) -> None:
    """Train ``recipe``'s model into ``target``; ``config_overrides`` set fields of the
    architecture's config the recipe does not (``arguments_read_features`` for H-DRAGGN), as
    ``benchmarks/default_recipe.py`` does to try another architecture in the recipe."""
    from draggn.models.config import Architecture, default_config
    from draggn.models.training import TrainingConfig, train_model

    examples = default_corpus(recipe)
    if progress:
        print(
            f"draggn: training the default model on {len(examples)} synthetic commands "
            f"(first use only; cached in {target.parent})",
            file=sys.stderr,
        )
    arch = Architecture.parse(recipe.arch)
    config = replace(
        default_config(arch),
        normalize_numbers=recipe.normalize_numbers,
        normalize_text=recipe.normalize_text,
        min_word_count=recipe.min_word_count,
        correct_spelling=recipe.correct_spelling,
        mc_samples=recipe.mc_samples,
        goal_confidence_scale=recipe.goal_confidence_scale,
        embedding_size=recipe.embedding_size,
        hidden_size=recipe.hidden_size,
        head_hidden_size=recipe.head_hidden_size,
    )
    config = replace(config, **(config_overrides or {}))
    training = TrainingConfig(
        epochs=recipe.epochs,
        learning_rate=recipe.learning_rate,
        batch_size=recipe.batch_size,
        stack_seeds=recipe.stack_seeds,
    )
    model = train_model(
        arch,
        examples,
        seed=recipe.train_seed,
        config=config,
        training=training,
        progress=progress,
        description=f"default model: synthetic corpus of {len(examples)} commands "
        f"(classic world + {recipe.extra_worlds} random worlds + four rooms, "
        f"seed {recipe.corpus_seed})",
    )
    if model.metrics.get("interrupted"):
        raise ModelError("training of the default model was interrupted; nothing was cached")
    model.save(target)
