"""No module binds a top-level name twice.

The language modules hold hundreds of module-level patterns; a second ``_VIA_FIRST`` or
``_MAKE_IT`` written for a new rule silently replaces the first, and the old rule keeps its
call sites but runs with the new pattern (it happened twice). Python does not warn, and
neither does ruff for plain assignments, so this test reads every module of the package.
"""

from __future__ import annotations

import ast
from collections import Counter
from pathlib import Path

import pytest

import draggn

PACKAGE = Path(draggn.__file__).resolve().parent
MODULES = sorted(PACKAGE.rglob("*.py"))


def _top_level_names(tree: ast.Module) -> list[str]:
    """The names a module's own statements bind: assignments, functions and classes."""
    names: list[str] = []
    for node in tree.body:
        if isinstance(node, ast.Assign):
            names += [t.id for t in node.targets if isinstance(t, ast.Name)]
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.append(node.target.id)
        elif isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            names.append(node.name)
    return names


@pytest.mark.parametrize("module", MODULES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_no_module_binds_a_top_level_name_twice(module: Path) -> None:
    names = Counter(_top_level_names(ast.parse(module.read_text(encoding="utf-8"))))
    assert [name for name, count in names.items() if count > 1] == []


def test_a_name_bound_twice_is_found() -> None:
    tree = ast.parse("A = 1\ndef f(): pass\nA = 2\nclass f: pass\n")
    assert Counter(_top_level_names(tree)) == {"A": 2, "f": 2}
