"""Atomic file writes and bounded JSON reads.

Atomic writes: readers see the old file or the new one, never half of either.

Everything draggn writes for a user (layouts, pictures, vocabularies, tables, TSV files) goes
through here: the bytes land in a temporary sibling, which is then renamed over the target.
The file gets the permissions an ordinary ``open(..., "w")`` would give it (0666 less the
umask), not the private 0600 of a temporary file.

Every JSON file draggn reads (layouts, model ``config.json``/``vocabulary.json``/
``metrics.json``) goes through :func:`parse_json`: nesting deeper than :data:`MAX_JSON_DEPTH`
is refused before the parser recurses (3000 nested brackets would otherwise end in a
``RecursionError``), and an object that repeats a key is refused instead of silently keeping
the last value. Both are reported as :class:`json.JSONDecodeError`, with line and column, so
callers handle them like any other malformed JSON.
"""

from __future__ import annotations

import json
import os
import re
import tempfile
from pathlib import Path
from typing import Any

from draggn.errors import DraggnError


def _current_umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_bytes_atomic(target: str | os.PathLike[str], data: bytes) -> None:
    """Write ``data`` to ``target`` through a temporary sibling and ``os.replace``.

    A missing or unwritable directory is a :class:`DraggnError` naming the file.
    """
    path = Path(target)
    directory = path.parent
    if not directory.is_dir():
        raise DraggnError(f"{path}: cannot write: directory {directory} does not exist")
    try:
        handle, temp_name = tempfile.mkstemp(prefix=f".{path.name}.", dir=directory)
    except OSError as error:
        raise DraggnError(f"{path}: cannot write: {error.strerror}") from None
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
        os.chmod(temp_name, 0o666 & ~_current_umask())
        os.replace(temp_name, path)
    except OSError as error:
        Path(temp_name).unlink(missing_ok=True)
        raise DraggnError(f"{path}: cannot write: {error.strerror}") from None
    except BaseException:
        Path(temp_name).unlink(missing_ok=True)
        raise


def write_text_atomic(target: str | os.PathLike[str], text: str) -> None:
    """Write ``text`` as UTF-8 (newlines as given) through :func:`write_bytes_atomic`."""
    write_bytes_atomic(target, text.encode("utf-8"))


#: deepest nesting of arrays and objects a JSON file may have; draggn's own files need 5
MAX_JSON_DEPTH = 64


class FileTooLargeError(OSError):
    """A file over the size its reader allows; an ``OSError`` so that every reader's
    "cannot read" handling reports it with the file's name."""


def read_text_bounded(path: str | os.PathLike[str], max_bytes: int, what: str) -> str:
    """The UTF-8 text of ``path``, refusing a file over ``max_bytes`` after reading at most
    one byte more (a huge or endless file costs no more than the limit).

    Raises :class:`FileTooLargeError` naming ``what`` the file is, :class:`OSError` if it
    cannot be read and :class:`UnicodeDecodeError` if it is not UTF-8.
    """
    with open(path, "rb") as stream:
        raw = stream.read(max_bytes + 1)
    if len(raw) > max_bytes:
        raise FileTooLargeError(f"larger than {max_bytes} bytes, the most allowed for {what}")
    return raw.decode("utf-8")


# a JSON string (skipped whole, so brackets inside it do not count) or a bracket. The
# possessive ``*+`` and the optional closing quote make an unterminated string match to where
# it stops instead of failing: failing would make the scan retry from every later quote,
# quadratic in a text of many unclosed quotes.
_STRING_OR_BRACKET = re.compile(r'"(?:[^"\\]|\\.)*+"?|[\[\]{}]')


def parse_json(text: str, max_depth: int = MAX_JSON_DEPTH) -> Any:
    """``json.loads`` with a depth limit and no duplicate keys.

    Raises :class:`json.JSONDecodeError` naming the line and column of the first bracket
    deeper than ``max_depth``, or of the repeated key's second appearance in the text (the
    parser does not say where the object it rejects starts; when a key is written twice in
    the whole file, which is the usual mistake, that is exactly the repeat).
    """
    _check_depth(text, max_depth)
    try:
        return json.loads(text, object_pairs_hook=_unique_keys)
    except _DuplicateKeyError as error:
        message = f"duplicate key {json.dumps(error.key)} in an object (each key may appear once)"
        raise json.JSONDecodeError(message, text, _repeat_position(text, error.key)) from None


def _check_depth(text: str, max_depth: int) -> None:
    """Refuse nesting over ``max_depth`` by counting brackets, without recursing.

    The scan stops at the first bracket too deep, so even a megabyte of ``[`` costs only
    ``max_depth`` steps of Python; strings are skipped by the regular expression in C.
    """
    depth = 0
    for match in _STRING_OR_BRACKET.finditer(text):
        token = match.group()
        if token in "[{":
            depth += 1
            if depth > max_depth:
                message = f"nested deeper than {max_depth} levels of arrays and objects"
                raise json.JSONDecodeError(message, text, match.start())
        elif token in "]}":
            depth -= 1


class _DuplicateKeyError(ValueError):
    def __init__(self, key: str) -> None:
        super().__init__(key)
        self.key = key


def _unique_keys(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    result: dict[str, Any] = {}
    for key, value in pairs:
        if key in result:
            raise _DuplicateKeyError(key)
        result[key] = value
    return result


def _repeat_position(text: str, key: str) -> int:
    """Where ``key`` appears as an object key for the second time (0 if it cannot be found:
    the key was written with escapes)."""
    pattern = re.compile(re.escape(json.dumps(key, ensure_ascii=False)) + r"\s*:")
    positions = [match.start() for match in pattern.finditer(text)]
    return positions[1] if len(positions) > 1 else 0
