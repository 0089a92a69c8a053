"""Atomic file writes: readers see the old file or the new one, never half of either.

Everything draggn writes for a user (layouts, pictures, vocabularies, tables, TSV files) goes
through here: the bytes land in a temporary sibling, which is then renamed over the target.
The file gets the permissions an ordinary ``open(..., "w")`` would give it (0666 less the
umask), not the private 0600 of a temporary file.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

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
