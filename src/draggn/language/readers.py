"""Readers: turn command-data files into :class:`Example` values.

Three file formats hold the same kind of data:

- TSV with a header: ``text<TAB>label`` (one command per row), or the compound header
  ``segmented_text<TAB>segment_labels<TAB>reward_function`` where the segments of one
  command are joined by ``|`` and so are their labels;
- the authors' original release: Python 2 pickles of lists of ``(text, label)`` tuples (goal
  texts are token lists), read through a restricted unpickler that can build nothing but
  lists, tuples, strings and numbers, so a hostile file cannot run code;
- line-aligned pairs ``x.en`` (text) and ``x.ml`` (labels).

Text is kept as written except that runs of white space collapse to one space (the TSV
conversion of the release did the same, so both layouts give identical examples). Labels
are parsed into :class:`~draggn.language.schema.Task` values; a label outside the schema is
mapped through :data:`~draggn.language.schema.LABEL_ALIASES` and the example records the
original (``aliased_from``), or the reader stops with a :class:`~draggn.errors.DataError`
naming file and line.

Readers bound their work by the file, not by what it claims: a text file over
:data:`MAX_TEXT_FILE_BYTES` or a pickle over :data:`MAX_PICKLE_BYTES` is refused before it is
read whole, and the texts and labels a pickle yields may total at most
:data:`MAX_PICKLE_CHARACTERS` characters, counted before any token list is joined (a pickle
can reference one long string thousands of times at a few bytes each, so its size alone
does not bound the text it spells out).
"""

from __future__ import annotations

import io
import os
import pickle
import reprlib
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from draggn.errors import DataError
from draggn.fileio import write_text_atomic
from draggn.language.schema import LABEL_ALIASES, Task, UnitKind, parse_label

PathLike = str | os.PathLike[str]

SIMPLE_HEADER = ("text", "label")
#: commands labelled with temporal formulas (the Gopalan et al. 2018 data): ``& F C G ! R``
LTL_HEADER = ("text", "ltl")
#: the one file of a temporal data directory
TEMPORAL_FILE = "train.tsv"
COMPOUND_HEADER = ("segmented_text", "segment_labels", "reward_function")
SPLIT_NAMES = ("standard", "unseen")
SPLIT_PARTS = ("train_actions", "train_goals", "test_actions", "test_goals")
COMPOUND_FILE = "segmented_commands.tsv"

#: largest TSV or .en/.ml file read: 64 MiB, about a million commands (the release is 0.3 MB)
MAX_TEXT_FILE_BYTES = 64 * 1024 * 1024
#: largest release pickle read: 16 MiB (the release's largest is well under 1 MB)
MAX_PICKLE_BYTES = 16 * 1024 * 1024
#: most characters of text and labels one pickle may spell out, shared references included
MAX_PICKLE_CHARACTERS = 32 * 1024 * 1024
#: longest label read (the longest compound label of the release is under 200): a longer one
#: is refused before parsing, so its error message does not quote a megabyte
MAX_LABEL_CHARACTERS = 1000

#: folder and file-name prefix of each split in the original release layout
ORIGINAL_FOLDERS: dict[str, tuple[str, str]] = {
    "standard": ("vanilla", ""),
    "unseen": ("unseen", "unseen_"),
}


@dataclass(frozen=True)
class Example:
    """One command with its label.

    ``source`` and ``line`` say where it came from and do not take part in comparison, so the
    same command read from two layouts compares equal. ``segments`` holds the annotated
    segment texts of a compound command (joined by spaces they give ``text``);
    ``reward_function`` the grounded goal its demonstration reached, when the data has one;
    ``aliased_from`` the original label when it went through the alias table.
    """

    text: str
    task: Task
    source: str = field(default="", compare=False)
    line: int = field(default=0, compare=False)
    segments: tuple[str, ...] = ()
    reward_function: str | None = None
    aliased_from: str | None = None

    @property
    def label(self) -> str:
        return self.task.label()

    @property
    def kind(self) -> UnitKind | Literal["compound"]:
        """The unit kind of a one-step task, or ``"compound"`` for several steps."""
        if self.task.is_compound:
            return "compound"
        return self.task.steps[0].kind

    @property
    def where(self) -> str:
        return f"{self.source}:{self.line}"


@dataclass
class Split:
    """One train/test split, actions and goals kept apart as the paper evaluates them."""

    name: str
    train_actions: list[Example]
    train_goals: list[Example]
    test_actions: list[Example]
    test_goals: list[Example]

    @property
    def train(self) -> list[Example]:
        return [*self.train_actions, *self.train_goals]

    @property
    def test(self) -> list[Example]:
        return [*self.test_actions, *self.test_goals]

    def parts(self) -> dict[str, list[Example]]:
        """The four lists by file stem (``train_actions`` ...)."""
        return {part: getattr(self, part) for part in SPLIT_PARTS}


# -- labels and text -----------------------------------------------------------------------


def collapse_space(text: str) -> str:
    return " ".join(text.split())


def parse_label_with_alias(label: str, where: str) -> tuple[Task, str | None]:
    """Parse a label; if only the alias table makes it valid, also return the original."""
    if len(label) > MAX_LABEL_CHARACTERS:
        raise DataError(
            f"{where}: label is {len(label)} characters long; at most {MAX_LABEL_CHARACTERS} "
            "allowed (a label is a unit and its arguments)"
        )
    label = collapse_space(label)
    try:
        return parse_label(label, aliases={}), None
    except ValueError as strict_error:
        try:
            return parse_label(label, aliases=LABEL_ALIASES), label
        except ValueError:
            raise DataError(f"{where}: {strict_error}") from None


def _make_example(
    text: str, label: str, source: str, line: int, *, label_source: str | None = None, **extra: Any
) -> Example:
    """An example from raw cells; ``label_source`` names the label's file when it differs."""
    where = f"{source}:{line}"
    text = collapse_space(text)
    if not text:
        raise DataError(f"{where}: empty command text")
    task, aliased_from = parse_label_with_alias(label, f"{label_source or source}:{line}")
    return Example(text, task, source, line, aliased_from=aliased_from, **extra)


# -- TSV -----------------------------------------------------------------------------------


def _read_bytes(path: Path, limit: int, what: str) -> bytes:
    """The file's bytes; a missing, unreadable or over-``limit`` file is a ``DataError``
    naming it. At most ``limit + 1`` bytes are read, so even an endless file costs little."""
    try:
        with path.open("rb") as stream:
            raw = stream.read(limit + 1)
    except FileNotFoundError:
        raise DataError(f"{path}: file not found") from None
    except IsADirectoryError:
        raise DataError(f"{path}: is a directory, expected a file") from None
    except OSError as error:
        raise DataError(f"{path}: cannot read: {error.strerror}") from None
    if len(raw) > limit:
        raise DataError(f"{path}: larger than {limit} bytes, the most allowed for {what}")
    return raw


def _read_text_lines(path: Path) -> list[str]:
    """The file's lines, decoded as UTF-8; a bad byte is reported with its line number."""
    raw = _read_bytes(path, MAX_TEXT_FILE_BYTES, "a text data file")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as error:
        line = raw.count(b"\n", 0, error.start) + 1
        raise DataError(
            f"{path}:{line}: not valid UTF-8 (byte 0x{raw[error.start]:02x} at offset "
            f"{error.start})"
        ) from None
    if text.startswith("\ufeff"):
        text = text[1:]
    return text.splitlines()


def read_tsv(path: PathLike, *, skipped: list[DataError] | None = None) -> list[Example]:
    """Read a ``text/label`` TSV or a compound ``segmented_text/...`` TSV (header required).

    A bad row stops the reader with a ``DataError`` naming file and line, unless ``skipped``
    is given: then the row's error is appended there and reading goes on, so a caller can
    use a noisy file and still report every row it left out. A bad header always stops.
    """
    source = Path(path)
    lines = _read_text_lines(source)
    if not lines:
        raise DataError(f"{source}:1: empty file, expected a header row")
    header = tuple(cell.strip() for cell in lines[0].split("\t"))
    if header in (SIMPLE_HEADER, LTL_HEADER):
        parse_row = _simple_row
    elif header == COMPOUND_HEADER:
        parse_row = _compound_row
    else:
        raise DataError(
            f"{source}:1: unexpected header {lines[0]!r}; expected "
            f"{chr(9).join(SIMPLE_HEADER)!r}, {chr(9).join(LTL_HEADER)!r} or "
            f"{chr(9).join(COMPOUND_HEADER)!r} (tab-separated)"
        )
    examples = []
    for number, row in enumerate(lines[1:], start=2):
        if not row.strip():
            continue  # blank lines (e.g. at the end of the file) carry nothing
        try:
            examples.append(_parse_cells(row, header, parse_row, str(source), number))
        except DataError as error:
            if skipped is None:
                raise
            skipped.append(error)
    return examples


def _parse_cells(
    row: str,
    header: tuple[str, ...],
    parse_row: Callable[[list[str], str, int], Example],
    source: str,
    number: int,
) -> Example:
    cells = row.split("\t")
    if len(cells) != len(header):
        raise DataError(
            f"{source}:{number}: expected {len(header)} tab-separated columns "
            f"({', '.join(header)}), found {len(cells)}"
        )
    return parse_row(cells, source, number)


def _simple_row(cells: list[str], source: str, line: int) -> Example:
    text, label = cells
    return _make_example(text, label, source, line)


def _compound_row(cells: list[str], source: str, line: int) -> Example:
    segmented, labels, reward = cells
    where = f"{source}:{line}"
    segments = [collapse_space(part) for part in segmented.split("|")]
    label_text = collapse_space(labels)
    if len(segments) > 1 and not segments[-1] and label_text.endswith("|"):
        segments, label_text = segments[:-1], label_text[:-1].strip()  # a trailing "|" on both
    if not all(segments):
        raise DataError(f"{where}: empty segment in {segmented!r}")
    # the labels are parsed before they are counted: a formula's "|" (or) separates nothing
    example = _make_example(
        " ".join(segments),
        label_text,
        source,
        line,
        segments=tuple(segments) if len(segments) > 1 else (),
        reward_function=collapse_space(reward) or None,
    )
    if len(example.task.steps) != len(segments):
        raise DataError(
            f"{where}: {len(segments)} text segment(s) but "
            f"{len(example.task.steps)} segment label(s)"
        )
    return example


# -- original release pickles --------------------------------------------------------------


class _RestrictedUnpickler(pickle.Unpickler):
    """An unpickler that can only build built-in containers, strings and numbers.

    Every way a pickle can reach a callable (GLOBAL, STACK_GLOBAL, INST, OBJ, NEWOBJ,
    REDUCE, EXT*) goes through :meth:`find_class` first, and that always refuses; persistent
    ids are refused as well. So loading never imports or calls anything.
    """

    def find_class(self, module: str, name: str) -> Any:
        raise DataError(f"refused to load global {module}.{name} (only plain data is allowed)")

    def persistent_load(self, pid: Any) -> Any:
        raise DataError("refused a persistent reference (only plain data is allowed)")


def load_plain_pickle(path: PathLike) -> Any:
    """Unpickle ``path`` admitting only plain data; Python 2 strings decode as latin-1."""
    source = Path(path)
    raw = _read_bytes(source, MAX_PICKLE_BYTES, "a pickle")
    try:
        return _RestrictedUnpickler(io.BytesIO(raw), encoding="latin1").load()
    except DataError as error:
        raise DataError(f"{source}: {error}") from None
    except Exception as error:  # a corrupt pickle can fail in many ways; all are bad data
        raise DataError(f"{source}: not a readable pickle: {error}") from None


class _CharacterBudget:
    """Characters a pickle may still spell out; charged before any text is built."""

    def __init__(self, limit: int) -> None:
        self.limit = limit
        self.left = limit

    def charge(self, where: str, characters: int) -> None:
        self.left -= characters
        if self.left < 0:
            raise DataError(
                f"{where}: the texts and labels add up to more than {self.limit} characters, "
                "the most one pickle may hold (is one string referenced over and over?)"
            )


def _as_text(value: Any, where: str, what: str, budget: _CharacterBudget) -> str:
    if isinstance(value, bytes | str):
        budget.charge(where, len(value))
        return _decoded(value)
    if isinstance(value, list | tuple) and all(isinstance(v, str | bytes) for v in value):
        budget.charge(where, sum(len(v) + 1 for v in value))
        return " ".join(_decoded(v) for v in value)
    raise DataError(
        f"{where}: {what} must be a string or a list of tokens, got {type(value).__name__}"
    )


def _decoded(value: str | bytes) -> str:
    if isinstance(value, str):
        return value
    try:
        return value.decode("utf-8")
    except UnicodeDecodeError:
        return value.decode("latin1")


def read_pickle(path: PathLike) -> list[Example]:
    """Read an original-release ``.pik`` file: a list of ``(text, label)`` pairs.

    ``line`` of each example is its 1-based position in the list.
    """
    source = str(path)
    data = load_plain_pickle(path)
    if not isinstance(data, list | tuple):
        raise DataError(
            f"{source}: expected a list of (text, label) pairs, got {type(data).__name__}"
        )
    budget = _CharacterBudget(MAX_PICKLE_CHARACTERS)
    examples = []
    for number, record in enumerate(data, start=1):
        where = f"{source}:{number}"
        if not isinstance(record, list | tuple) or len(record) != 2:
            raise DataError(f"{where}: expected a (text, label) pair, got {_short(record)}")
        text = _as_text(record[0], where, "text", budget)
        label = _as_text(record[1], where, "label", budget)
        examples.append(_make_example(text, label, source, number))
    return examples


def _short(value: Any) -> str:
    """At most 80 characters of ``repr(value)``, without building the whole repr of a huge
    or deeply nested value."""
    if isinstance(value, list | tuple | dict | set):
        return f"a {type(value).__name__} of {len(value)} item(s)"
    return f"{reprlib.repr(value):.80}"


# -- line-aligned .en/.ml ------------------------------------------------------------------


def read_parallel(en_path: PathLike, ml_path: PathLike | None = None) -> list[Example]:
    """Read ``x.en`` (one command per line) with ``x.ml`` (its label per line)."""
    en = Path(en_path)
    ml = Path(ml_path) if ml_path is not None else en.with_suffix(".ml")
    texts = _read_text_lines(en)
    labels = _read_text_lines(ml)
    if len(texts) != len(labels):
        raise DataError(
            f"{en} has {len(texts)} line(s) but {ml} has {len(labels)}; they must be line-aligned"
        )
    examples = []
    for number, (text, label) in enumerate(zip(texts, labels, strict=True), start=1):
        if not text.strip() and not label.strip():
            continue
        examples.append(_make_example(text, label, str(en), number, label_source=str(ml)))
    return examples


# -- whole releases ------------------------------------------------------------------------

Layout = Literal["tsv", "original", "temporal"]


def detect_layout(data_dir: PathLike) -> Layout:
    """``"tsv"`` for ``standard/ unseen/ compound/`` folders, ``"original"`` for ``vanilla/``,
    ``"temporal"`` for one ``train.tsv`` of ``text<TAB>ltl`` rows (Gopalan et al. 2018)."""
    root = Path(data_dir)
    if not root.is_dir():
        raise DataError(f"{root}: data directory not found")
    if (root / "standard").is_dir():
        return "tsv"
    if (root / "vanilla").is_dir():
        return "original"
    if (root / TEMPORAL_FILE).is_file() and not (root / "unseen").is_dir():
        return "temporal"
    raise DataError(
        f"{root}: not a command data directory; expected TSV folders (standard/, unseen/, "
        f"compound/), the original release (vanilla/, unseen/ with .pik), or a temporal "
        f"{TEMPORAL_FILE} (text<TAB>ltl)"
    )


def split_files(data_dir: PathLike, split: str) -> dict[str, Path]:
    """The four files of ``split`` by part name, in whichever layout ``data_dir`` uses."""
    if split not in SPLIT_NAMES:
        raise DataError(f"unknown split {split!r}; allowed: {', '.join(SPLIT_NAMES)}")
    root = Path(data_dir)
    if detect_layout(root) == "tsv":
        return {part: root / split / f"{part}.tsv" for part in SPLIT_PARTS}
    folder, prefix = ORIGINAL_FOLDERS[split]
    return {part: root / folder / f"{prefix}{part}.pik" for part in SPLIT_PARTS}


def read_file(path: PathLike, *, skipped: list[DataError] | None = None) -> list[Example]:
    """Read one data file, choosing the reader by extension (``.tsv``, ``.pik``, ``.en``).

    ``skipped`` collects the bad rows of a TSV file instead of stopping (see :func:`read_tsv`).
    """
    source = Path(path)
    suffix = source.suffix.lower()
    if suffix == ".tsv":
        return read_tsv(source, skipped=skipped)
    if suffix in (".pik", ".pkl", ".pickle"):
        return read_pickle(source)
    if suffix == ".en":
        return read_parallel(source)
    raise DataError(f"{source}: unknown data file type {suffix!r}; expected .tsv, .pik or .en")


def load_split(data_dir: PathLike, split: str) -> Split:
    """Load the ``standard`` or ``unseen`` split from a TSV or original-release directory.

    A temporal directory has one file and no test part (its test sentences are held back):
    every row is a training goal, whichever split is asked for; a row whose formula has no
    callable unit stops the reader with the line that holds it.
    """
    if split not in SPLIT_NAMES:
        raise DataError(f"unknown split {split!r}; allowed: {', '.join(SPLIT_NAMES)}")
    if detect_layout(data_dir) == "temporal":
        rows = read_tsv(Path(data_dir) / TEMPORAL_FILE)
        return Split(split, [], rows, [], [])
    files = split_files(data_dir, split)
    return Split(split, **{part: read_file(path) for part, path in files.items()})


def compound_file(data_dir: PathLike) -> Path | None:
    """The compound-commands file of a data directory, or ``None`` if the layout has none."""
    root = Path(data_dir)
    for candidate in (root / "compound" / COMPOUND_FILE, root / COMPOUND_FILE):
        if candidate.is_file():
            return candidate
    return None


def read_compound(
    data_dir_or_file: PathLike, *, skipped: list[DataError] | None = None
) -> list[Example]:
    """Read the segmented compound commands from a data directory or the file itself.

    The released compound file has a few unusable rows (segment and label counts that
    differ, a ``DELETED`` label); pass ``skipped`` to collect them instead of stopping.
    """
    path = Path(data_dir_or_file)
    if path.is_dir():
        found = compound_file(path)
        if found is None:
            raise DataError(
                f"{path}: no compound commands here (expected compound/{COMPOUND_FILE}; "
                "the original release layout has none)"
            )
        path = found
    return read_tsv(path, skipped=skipped)


def explode_segments(examples: list[Example]) -> list[Example]:
    """Replace each segmented compound example by one single-step example per segment.

    Models that ground one callable unit per command train on the segments; examples
    without segments pass through unchanged.
    """
    result: list[Example] = []
    for example in examples:
        if not example.segments:
            result.append(example)
            continue
        for segment, step in zip(example.segments, example.task.steps, strict=True):
            result.append(Example(segment, Task((step,)), example.source, example.line))
    return result


# -- writing -------------------------------------------------------------------------------


def format_tsv(examples: list[Example], *, segmented: bool = False) -> str:
    """Examples as TSV text in the dataset syntax, header included.

    Plain (``text``, ``label``) by default; with ``segmented`` the compound header, so that
    segment boundaries survive a round trip through :func:`read_tsv`.
    """
    rows = ["\t".join(COMPOUND_HEADER if segmented else SIMPLE_HEADER)]
    for number, example in enumerate(examples, start=1):
        if not segmented:
            _check_cell(example.text, number, forbidden="\t\n\r")
            rows.append(f"{example.text}\t{example.label}")
            continue
        segments = example.segments or (() if example.task.is_compound else (example.text,))
        if not segments:
            raise DataError(
                f"example {number}: a compound command without segment boundaries "
                "cannot be written segmented"
            )
        for segment in segments:
            _check_cell(segment, number, forbidden="\t\n\r|")
        cells = (" | ".join(segments), example.label, example.reward_function or "")
        rows.append("\t".join(cells))
    return "\n".join(rows) + "\n"


def _check_cell(text: str, number: int, *, forbidden: str) -> None:
    bad = sorted({char for char in text if char in forbidden})
    if bad:
        raise DataError(
            f"example {number}: text {text!r} contains {', '.join(map(repr, bad))}, "
            "which this TSV format cannot hold"
        )


def write_tsv(examples: list[Example], path: PathLike, *, segmented: bool = False) -> Path:
    """Write examples as TSV atomically (temporary file beside ``path``, then rename)."""
    target = Path(path)
    text = format_tsv(examples, segmented=segmented)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise DataError(f"{target}: cannot create its folder: {error.strerror}") from None
    write_text_atomic(target, text)
    return target
