"""Loading scales linearly with the number of terms (issue 13: 10,000 terms took 322 s).

No timing assertions (timings belong in ``benchmarks/run.py``).  The tests count work that a
quadratic step multiplies, and check that doubling the terms about doubles it:

* comparisons of term names: finding a name among a variable's terms by a linear search
  (``name in names``, ``names.index(name)``) compares it with every term, a dictionary
  look-up with one.  The names are a ``str`` subclass that counts its ``==``.
* calls of Python functions (cProfile's count): a loop over all pairs of terms, or over all
  terms for each term, runs its body per pair.

A slow-marked test also loads a file of 4000 terms per variable under an alarm, so that a
regression the counts miss fails instead of taking many minutes.
"""

from __future__ import annotations

import cProfile
import pstats
import signal
import tomllib
from types import FrameType
from typing import Any

import pytest

from fuzzyslide.rulebase import loads


class _Name(str):
    """A string that counts the comparisons made with it."""

    comparisons = 0

    def __eq__(self, other: object) -> bool:
        _Name.comparisons += 1
        return str.__eq__(self, other)

    __hash__ = str.__hash__


def _counted(value: Any) -> Any:
    """Parsed TOML with every string a :class:`_Name`."""
    if isinstance(value, str):
        return _Name(value)
    if isinstance(value, list):
        return [_counted(v) for v in value]
    if isinstance(value, dict):
        return {k: _counted(v) for k, v in value.items()}
    return value


def _triangles(prefix: str, n: int) -> list[str]:
    step = 2.0 / (n - 1)
    return [
        f'    {{ name = "{prefix}{k}", shape = "triangle", parameters = '
        f"[{-1.0 + (k - 1) * step!r}, {-1.0 + k * step!r}, {-1.0 + (k + 1) * step!r}] }},"
        for k in range(n)
    ]


def _variable(kind: str, name: str, prefix: str, n: int) -> list[str]:
    return [f"[[{kind}]]", f'name = "{name}"', "range = [-1.0, 1.0]", "terms = [", *_triangles(prefix, n), "]", ""]


def diagonal_file(n: int) -> str:
    """Two inputs and an output of ``n`` terms each, and the ``n`` rules of the diagonal."""
    lines = ["schema_version = 1", 'name = "diagonal"', ""]
    lines += _variable("inputs", "a", "A", n) + _variable("inputs", "b", "B", n) + _variable("outputs", "u", "U", n)
    rules = [f'    "if a is A{i} and b is B{i} then u is U{i}",' for i in range(n)]
    lines += ["[rules]", "statements = [", *rules, "]"]
    return "\n".join(lines) + "\n"


def table_file(n: int) -> str:
    """Two inputs of ``n`` terms, an output of ``2n - 1``, and the full ``n x n`` table (``u = a + b``)."""
    lines = ["schema_version = 1", 'name = "table"', ""]
    lines += _variable("inputs", "a", "A", n) + _variable("inputs", "b", "B", n)
    lines += _variable("outputs", "u", "U", 2 * n - 1)
    lines += [
        "[[tables]]",
        'rows = "a"',
        'columns = "b"',
        'output = "u"',
        f"row_labels = [{', '.join(f'{chr(34)}A{i}{chr(34)}' for i in range(n))}]",
        f"column_labels = [{', '.join(f'{chr(34)}B{j}{chr(34)}' for j in range(n))}]",
        "cells = [",
        *(f"    [{', '.join(f'{chr(34)}U{i + j}{chr(34)}' for j in range(n))}]," for i in range(n)),
        "]",
    ]
    return "\n".join(lines) + "\n"


@pytest.fixture
def counted_names(monkeypatch: pytest.MonkeyPatch) -> None:
    """Make the TOML reader hand out counting strings."""
    parse = tomllib.loads
    monkeypatch.setattr(tomllib, "loads", lambda text, **kw: _counted(parse(text, **kw)))


def _work(text: str) -> tuple[int, int]:
    """(name comparisons, Python function calls) of loading ``text``."""
    _Name.comparisons = 0
    profiler = cProfile.Profile()
    profiler.enable()
    try:
        system = loads(text)
    finally:
        profiler.disable()
    assert isinstance(system.inputs[0].term_names[0], _Name)  # the counting strings got through
    return _Name.comparisons, pstats.Stats(profiler).total_calls  # type: ignore[attr-defined]


@pytest.mark.usefixtures("counted_names")
@pytest.mark.slow
def test_loading_work_grows_linearly_with_the_terms() -> None:
    # 3 variables of n terms and n rules: doubling n doubles the file.  Quadratic steps (a
    # linear search per rule, a plan over all pairs of output terms) quadruple their part.
    small_names, small_calls = _work(diagonal_file(150))
    large_names, large_calls = _work(diagonal_file(300))
    assert large_names <= 2.3 * small_names, (small_names, large_names)
    assert large_calls <= 2.3 * small_calls, (small_calls, large_calls)
    assert large_names <= 20 * 4 * 300  # a few comparisons per name in the file (4 n names, n rules)


@pytest.mark.usefixtures("counted_names")
def test_loading_work_of_a_table_grows_with_its_cells() -> None:
    # n x n cells over 2 n - 1 output terms: the work per cell must not grow with the terms
    # (a linear search of each cell's label among the output's terms would make it n**3).
    small_names, small_calls = _work(table_file(20))
    large_names, large_calls = _work(table_file(40))
    assert large_names <= 4.6 * small_names, (small_names, large_names)
    assert large_calls <= 4.6 * small_calls, (small_calls, large_calls)


@pytest.mark.slow
@pytest.mark.skipif(not hasattr(signal, "SIGALRM"), reason="needs signal.alarm (POSIX)")
def test_a_file_of_4000_terms_per_variable_loads_before_an_alarm() -> None:
    """Seconds when linear; the quadratic loader took minutes (a regression fails, not hangs)."""
    text = diagonal_file(4000)

    def expire(signum: int, frame: FrameType | None) -> None:
        raise TimeoutError("loading 4000 terms per variable took more than 30 s: quadratic again?")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.alarm(30)
    try:
        system = loads(text)
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    assert len(system.rules) == 4000
    assert len(system.outputs[0].terms) == 4000
