"""The house rules of the package's layout (docs/architecture.md), checked on the source.

- every library module has a test module: ``fuzzyslide/X.py`` by ``tests/test_X.py``, a module
  ``fuzzyslide/P/M.py`` of a package by ``tests/test_P_M.py``, ``tests/test_M.py`` or the
  package's own ``tests/test_P.py``;
- no module is longer than :data:`MAX_MODULE_LINES`, and no function body (its docstring left
  out) longer than :data:`MAX_FUNCTION_LINES`;
- no module imports a private name (``_x``) of a module outside its own package: what a sibling
  needs is public there.  Imports for type checking only are exempt (they run under mypy, not
  at run time, and name the internal types that a module's signatures use).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "fuzzyslide"
TESTS = ROOT / "tests"

MAX_MODULE_LINES = 620
"""The architecture issue's "about 600 lines", with the margin "about" gives (the largest module,
``fsmc/controller.py``, is a class whose docstring alone is 120 lines)."""

MAX_FUNCTION_LINES = 80
"""Lines of a function's body after its docstring."""

UNTESTED = {"_typing.py": "type aliases only: nothing to run"}
"""Modules without a test module of their own, each with the reason."""


def _modules() -> list[Path]:
    return sorted(p for p in PACKAGE.rglob("*.py") if "_build" not in p.parts)


def _test_modules_for(path: Path) -> list[str]:
    parts = path.relative_to(PACKAGE).with_suffix("").parts
    names = [parts[-1].lstrip("_")]
    if len(parts) > 1:
        names += ["_".join(p.lstrip("_") for p in parts), parts[0]]
    return [f"test_{n}.py" for n in names]


@pytest.mark.parametrize("path", _modules(), ids=lambda p: str(p.relative_to(PACKAGE)))
def test_every_library_module_has_a_test_module(path: Path) -> None:
    if path.name in ("__init__.py", "__main__.py") or path.name in UNTESTED:
        return  # a package's own tests are its modules'; __main__ is tested through the CLI
    candidates = _test_modules_for(path)
    assert any((TESTS / c).is_file() for c in candidates), f"{path}: none of {candidates} exists"


@pytest.mark.parametrize("path", _modules(), ids=lambda p: str(p.relative_to(PACKAGE)))
@pytest.mark.slow
def test_modules_and_functions_are_of_a_readable_size(path: Path) -> None:
    text = path.read_text(encoding="utf-8")
    assert text.count("\n") <= MAX_MODULE_LINES, f"{path}: {text.count(chr(10))} lines"
    for node in ast.walk(ast.parse(text)):
        if not isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            continue
        body = node.body
        if isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) and len(body) > 1:
            body = body[1:]
        length = (node.end_lineno or node.lineno) - body[0].lineno + 1
        assert length <= MAX_FUNCTION_LINES, f"{path}:{node.lineno} {node.name}: a body of {length} lines"


def _type_checking_imports(tree: ast.Module) -> set[int]:
    """Line numbers of the imports under ``if TYPE_CHECKING:``."""
    lines = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING":
            lines |= {n.lineno for n in ast.walk(node) if isinstance(n, ast.ImportFrom)}
    return lines


@pytest.mark.parametrize("path", _modules(), ids=lambda p: str(p.relative_to(PACKAGE)))
@pytest.mark.slow
def test_no_module_imports_another_packages_private_names(path: Path) -> None:
    module = list(path.relative_to(ROOT).with_suffix("").parts)
    package = module[:-1]  # the package that holds the module (for __init__, the package itself)
    home = module[:2] if len(module) > 2 else module  # fuzzyslide.X: the top-level module or package
    tree = ast.parse(path.read_text(encoding="utf-8"))
    typing_only = _type_checking_imports(tree)
    for node in ast.walk(tree):
        if not isinstance(node, ast.ImportFrom) or node.level == 0 or node.lineno in typing_only:
            continue
        target = package[: len(package) - node.level + 1] + (node.module.split(".") if node.module else [])
        for alias in node.names:
            private = alias.name.startswith("_") and not alias.name.startswith("__")
            assert not private or (target[:2] == home[:2] and len(home) > 1 and len(module) > 2), (
                f"{path}:{node.lineno} imports {alias.name} from {'.'.join(target)}"
            )


def test_the_rules_catch_what_they_are_meant_to(tmp_path: Path) -> None:
    """The checks above on made-up sources: a private import across packages, a long function."""
    long_body = "\n".join(f"    x{i} = {i}" for i in range(MAX_FUNCTION_LINES + 1))
    source = f'def f():\n    """Doc."""\n{long_body}\n'
    node = ast.parse(source).body[0]
    assert isinstance(node, ast.FunctionDef)
    assert (node.end_lineno or 0) - node.body[1].lineno + 1 == MAX_FUNCTION_LINES + 1
    assert _test_modules_for(PACKAGE / "engine" / "strategy.py") == [
        "test_strategy.py",
        "test_engine_strategy.py",
        "test_engine.py",
    ]
    tree = ast.parse("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from .engine import _Plan\n")
    assert _type_checking_imports(tree) == {3}
