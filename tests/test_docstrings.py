"""Every public class and function has a doctest example, and every public callable documents its parameters.

The public API is what each module names in ``__all__`` and defines itself
(``obj.__module__ == module.__name__``; re-exports are checked where they are defined),
over every module of the package except ``fuzzyslide.__main__`` and private modules
(a name component starting with ``_``).  Docstrings are parsed as numpydoc:

- a public class or function has an ``Examples`` section with a doctest (``>>>``);
- a public function, class (its ``__init__`` signature, which for a dataclass is its
  fields) or public method (including class and static methods) of a public class lists
  every parameter of its signature in ``Parameters`` (``self``/``cls`` excepted;
  ``*args``/``**kwargs`` by their names, with or without the stars), and no name that is
  not a parameter.  A class documents its parameters in the class docstring (what the
  documentation renders); a method's docstring may be inherited (:func:`inspect.getdoc`).
  Properties need no ``Parameters``; a :class:`typing.Protocol` (never constructed) documents
  its methods, not a constructor.

One test case per object, so that a failure names it.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import warnings
from collections.abc import Callable, Iterator
from types import ModuleType
from typing import Any

import pytest
from numpydoc.docscrape import NumpyDocString

import fuzzyslide


def _modules() -> Iterator[ModuleType]:
    yield fuzzyslide
    for info in pkgutil.walk_packages(fuzzyslide.__path__, prefix="fuzzyslide."):
        if info.name == "fuzzyslide.__main__" or any(part.startswith("_") for part in info.name.split(".")[1:]):
            continue
        yield importlib.import_module(info.name)


def _public_objects() -> list[tuple[str, Any]]:
    """``(qualified name, object)`` of every public class and function, module by module."""
    found = []
    for module in _modules():
        for name in getattr(module, "__all__", ()):
            obj = getattr(module, name)
            if (inspect.isclass(obj) or inspect.isfunction(obj)) and obj.__module__ == module.__name__:
                found.append((f"{module.__name__}.{name}", obj))
    return found


def _public_methods(cls: type) -> Iterator[tuple[str, Callable[..., Any], bool]]:
    """``(name, function, drops_first)`` of the public methods defined on ``cls`` itself."""
    for name, member in vars(cls).items():
        if name.startswith("_"):
            continue
        if isinstance(member, staticmethod):
            yield name, member.__func__, False
        elif isinstance(member, classmethod):
            yield name, member.__func__, True
        elif inspect.isfunction(member):
            yield name, member, True


PUBLIC = _public_objects()
CALLABLES: list[tuple[str, Any]] = []
for _qualname, _obj in PUBLIC:
    CALLABLES.append((_qualname, _obj))
    if inspect.isclass(_obj):
        CALLABLES += [(f"{_qualname}.{name}", (_obj, name)) for name, _, _ in _public_methods(_obj)]


def _parse(doc: str | None) -> tuple[NumpyDocString | None, list[str]]:
    """The parsed docstring and the problems numpydoc reports (unknown sections, ...)."""
    if not doc:
        return None, ["no docstring"]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            parsed = NumpyDocString(doc)
        except Exception as exc:  # numpydoc raises ValueError on, e.g., a repeated section
            return None, [f"numpydoc cannot parse the docstring: {exc}"]
    return parsed, [f"numpydoc: {w.message}" for w in caught]


def _own_doc(obj: Any) -> str | None:
    """A class's or function's own docstring (a class does not inherit its base's)."""
    doc = obj.__doc__
    return inspect.cleandoc(doc) if isinstance(doc, str) else None


def _init(cls: type) -> Callable[..., Any] | None:
    """The first ``__init__`` written in Python along the MRO (None: the builtin's, no parameters)."""
    for base in cls.__mro__:
        if base is object:
            break
        init = vars(base).get("__init__")
        if inspect.isfunction(init):
            return init
    return None


def _parameters(function: Callable[..., Any] | None, drops_first: bool) -> list[str]:
    """Parameter names as they are documented: ``*args``, ``**kwargs``, ``name``."""
    if function is None:
        return []
    names = []
    for k, p in enumerate(inspect.signature(function).parameters.values()):
        if k == 0 and drops_first:
            continue
        prefix = {p.VAR_POSITIONAL: "*", p.VAR_KEYWORD: "**"}.get(p.kind, "")
        names.append(prefix + p.name)
    return names


def _documented(parsed: NumpyDocString) -> list[str]:
    """Names in ``Parameters`` (``a, b : type`` documents both)."""
    return [name.strip() for item in parsed["Parameters"] for name in item.name.split(",") if name.strip()]


@pytest.mark.parametrize(("qualname", "obj"), PUBLIC, ids=[q for q, _ in PUBLIC])
def test_examples_section_has_a_doctest(qualname: str, obj: Any) -> None:
    parsed, problems = _parse(_own_doc(obj))
    if parsed is not None and not any(">>>" in line for line in parsed["Examples"]):
        problems.append("no Examples section with a doctest (>>>)")
    if problems:
        pytest.fail(f"{qualname}: " + "; ".join(problems), pytrace=False)


@pytest.mark.parametrize(("qualname", "target"), CALLABLES, ids=[q for q, _ in CALLABLES])
def test_every_parameter_is_documented(qualname: str, target: Any) -> None:
    if isinstance(target, tuple):  # a method: (class, name)
        cls, name = target
        function, drops_first = next((f, d) for n, f, d in _public_methods(cls) if n == name)
        doc = inspect.getdoc(getattr(cls, name))
    elif inspect.isclass(target) and getattr(target, "_is_protocol", False):
        return  # a typing.Protocol is not constructed: it has no parameters of its own
    elif inspect.isclass(target):
        function, drops_first, doc = _init(target), True, _own_doc(target)
    else:
        function, drops_first, doc = target, False, _own_doc(target)
    expected = _parameters(function, drops_first)
    parsed, problems = _parse(doc)
    if parsed is not None:
        documented = _documented(parsed)
        bare = {n.lstrip("*") for n in documented}
        missing = [n for n in expected if n.lstrip("*") not in bare]
        known = {n.lstrip("*") for n in expected}
        unknown = [n for n in documented if n.lstrip("*") not in known]
        repeated = sorted({n for n in documented if documented.count(n) > 1})
        if missing:
            problems.append(f"parameters not documented: {', '.join(missing)}")
        if unknown:
            problems.append(f"documented but not parameters: {', '.join(unknown)}")
        if repeated:
            problems.append(f"documented more than once: {', '.join(repeated)}")
    elif not expected:
        problems = []  # nothing to document (the Examples test asks for the docstring itself)
    if problems:
        pytest.fail(f"{qualname}({', '.join(expected)}): " + "; ".join(problems), pytrace=False)
