"""A Sphinx directive that lists the names a package re-exports, with links to their descriptions.

Usage::

    .. reexports:: fuzzyslide

It reads the package's ``__all__`` at build time, finds the module that documents each name (the
outermost module on the way to its ``__module__`` whose ``__all__`` lists it, or for data such as a
registry dict the submodule whose ``__all__`` holds the same object) and renders a table: the
name, linked to its one description on that module's page, the module, and the first line of the
docstring. The list therefore follows ``__all__`` without being
edited by hand, and no object is described twice.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
from types import ModuleType
from typing import Any

from docutils import nodes
from docutils.statemachine import StringList
from sphinx.application import Sphinx
from sphinx.errors import PycodeError
from sphinx.pycode import ModuleAnalyzer
from sphinx.util.docutils import SphinxDirective


def _submodules(package: ModuleType) -> list[ModuleType]:
    found = []
    for info in pkgutil.iter_modules(package.__path__, package.__name__ + "."):
        if info.name.rsplit(".", 1)[-1].startswith("_"):
            continue
        found.append(importlib.import_module(info.name))
    return found


def _home(package: ModuleType, name: str, value: Any, modules: list[ModuleType]) -> str | None:
    """The module that defines ``value`` (exported from ``package`` as ``name``), or None."""
    module = getattr(value, "__module__", None)
    if (inspect.isclass(value) or inspect.isfunction(value)) and module and module != package.__name__:
        # A package split into submodules documents what its __all__ lists on its own page: the home
        # is the outermost module below ``package`` that lists the name (fuzzyslide.membership, not
        # fuzzyslide.membership.linear, for Triangle).
        parts = str(module).split(".")
        for depth in range(len(package.__name__.split(".")) + 1, len(parts) + 1):
            candidate = importlib.import_module(".".join(parts[:depth]))
            if name in getattr(candidate, "__all__", ()) and getattr(candidate, name, None) is value:
                return candidate.__name__
        return str(module)
    for candidate in modules:
        if name in getattr(candidate, "__all__", ()) and getattr(candidate, name, None) is value:
            return candidate.__name__
    return None


def _summary(home: str, name: str, value: Any) -> str:
    """The first paragraph of the docstring: the object's own, or for data the string literal that
    follows its assignment in the source (what autodoc shows)."""
    if inspect.isclass(value) or inspect.isroutine(value):
        doc = inspect.getdoc(value) or ""
    else:
        try:
            lines = ModuleAnalyzer.for_module(home).find_attr_docs().get(("", name), [])
        except PycodeError:
            lines = []
        doc = "\n".join(lines)
    return doc.strip().split("\n\n", 1)[0].replace("\n", " ")


class Reexports(SphinxDirective):
    """``.. reexports:: PACKAGE``"""

    required_arguments = 1
    has_content = False

    def run(self) -> list[nodes.Node]:
        package = importlib.import_module(self.arguments[0])
        modules = _submodules(package)
        lines = [
            ".. list-table::",
            "   :header-rows: 1",
            "   :widths: 25 25 50",
            "",
            "   * - name",
            "     - defined in",
            "     - summary",
        ]
        for name in getattr(package, "__all__", ()):
            if name.startswith("__"):
                continue
            value = getattr(package, name)
            home = _home(package, name, value, modules)
            if home is None:
                raise self.error(f"reexports: cannot tell which module of {package.__name__} defines '{name}'")
            summary = _summary(home, name, value)
            lines += [
                f"   * - :py:obj:`{name} <{home}.{name}>`",
                f"     - :py:mod:`{home}`",
                f"     - {summary}" if summary else "     -",
            ]
        container = nodes.container()
        self.state.nested_parse(StringList(lines, source=self.get_source_info()[0]), self.content_offset, container)
        return container.children


def _all_submodules(package: ModuleType) -> list[ModuleType]:
    found = []
    for module in _submodules(package):
        found.append(module)
        if hasattr(module, "__path__"):
            found += _all_submodules(module)
    return found


_analyze = ModuleAnalyzer.analyze


def _analyze_with_submodule_attributes(self: ModuleAnalyzer) -> None:
    """Source analysis of a module, plus, for a package of fuzzyslide's, the documentation of the
    data (constants, registries) that its ``__all__`` re-exports from its submodules.

    A module that grew into a package keeps its page (its classes and functions are documented
    there through ``__all__``), but the string under a constant lives in the submodule's source,
    which autodoc does not read for the package: without this, ``MEMBERSHIP_FUNCTIONS`` or
    ``GRID_CHUNK_POINTS`` would silently drop off the pages they were documented on.
    """
    first = not self._analyzed
    _analyze(self)
    if not first or not self.modname.startswith("fuzzyslide."):
        return
    try:
        module = importlib.import_module(self.modname)
    except ImportError:
        return
    if not hasattr(module, "__path__"):
        return
    submodules = _all_submodules(module)
    for name in getattr(module, "__all__", ()):
        value = getattr(module, name, None)
        if ("", name) in self.attr_docs or inspect.isclass(value) or inspect.isroutine(value):
            continue
        for sub in submodules:
            if name in getattr(sub, "__all__", ()) and getattr(sub, name, None) is value:
                docs = ModuleAnalyzer.for_module(sub.__name__).find_attr_docs().get(("", name))
                if docs:
                    self.attr_docs["", name] = docs
                break


def setup(app: Sphinx) -> dict[str, Any]:
    ModuleAnalyzer.analyze = _analyze_with_submodule_attributes  # type: ignore[method-assign]
    app.add_directive("reexports", Reexports)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
