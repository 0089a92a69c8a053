"""Shared output helpers: human-readable text by default, JSON with ``--json``.

Names come from files and people: a layout may call a block ``"b\\x1b[2J"`` and a command
may hold a bell or a right-to-left override. Written raw, such characters clear or recolour
the terminal, or make text read differently from what it is, so everything a command prints
for people goes through :func:`terminal_text`, which spells them as escapes (``\\x1b``,
``\\u202e``) and leaves line breaks and every printable character, in any script, alone.
JSON output escapes them too (JSON already escapes C0 controls; DEL, C1 controls and bidi
overrides are escaped here), and stays the same JSON values.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from typing import Any, TextIO

#: characters never written raw: C0 controls but line feed and tab, DEL, C1 controls, the
#: invisible marks that reorder or hide text (bidi embeddings, overrides and isolates,
#: directional marks, the zero-width and BOM characters), and lone surrogates (bytes that
#: were not UTF-8 on the command line, which would end the output in UnicodeEncodeError)
UNSAFE = re.compile(
    "[\x00-\x08\x0b-\x1f\x7f-\x9f\u061c\u200b\u200e\u200f\u2028\u2029\u202a-\u202e"
    "\u2066-\u2069\ufeff\ud800-\udfff]"
)


def _escape(match: re.Match[str]) -> str:
    code = ord(match.group())
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}"


def terminal_text(text: str) -> str:
    """``text`` with every character of :data:`UNSAFE` spelled as an escape."""
    return UNSAFE.sub(_escape, text)


def print_text(text: str, file: TextIO | None = None) -> None:
    """Print human output, control characters escaped (see :func:`terminal_text`)."""
    print(terminal_text(text), file=file or sys.stdout)


def add_json_flag(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print machine-readable JSON")


def print_json(payload: Any) -> None:
    """``payload`` as indented JSON; characters of :data:`UNSAFE` as ``\\uXXXX`` escapes."""
    text = json.dumps(payload, indent=2, ensure_ascii=False)
    # they can only stand inside JSON strings, where \\uXXXX means the same character
    sys.stdout.write(UNSAFE.sub(lambda m: f"\\u{ord(m.group()):04x}", text))
    sys.stdout.write("\n")
