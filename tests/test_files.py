"""Rule-base files: native TOML, fuzzylite FLL and MATLAB FIS; round trips and conformance."""

from __future__ import annotations

import glob
import importlib.util
import os
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzyslide import MamdaniSystem
from fuzzyslide.files import load, save
from fuzzyslide.fis import dumps_fis, loads_fis
from fuzzyslide.fll import dumps_fll, loads_fll
from fuzzyslide.paper import paper_system
from fuzzyslide.rulebase import dumps, loads
from tests.peers import PEERS_ENVIRONMENT, require_peer
from tests.strategies import two_input_systems

ROOT = Path(__file__).resolve().parents[1]
DATA = Path(__file__).parent / "data"
ROUND_TRIP = 1e-12
"""A round trip keeps every number (repr is exact), so evaluations agree to rounding."""
FLD_TOLERANCE = 1e-6
"""fuzzylite's .fld tables print 9 decimals; the issue's bar is 1e-6 of the output range."""
MATLAB_DECIMALS = 4
"""MATLAB's documentation prints evalfis results to 4 decimals."""


def _same_numbers(a: MamdaniSystem, b: MamdaniSystem) -> None:
    assert a.input_names == b.input_names and a.output_names == b.output_names
    for va, vb in zip((*a.inputs, *a.outputs), (*b.inputs, *b.outputs), strict=True):
        assert (va.low, va.high) == (vb.low, vb.high)
        assert va.term_names == vb.term_names
        for (_, fa), (_, fb) in zip(va.terms, vb.terms, strict=True):
            assert type(fa) is type(fb) and fa.parameters == fb.parameters and fa.height == fb.height
    assert [str(r) for r in a.rules] == [str(r) for r in b.rules]


def _agree(a: MamdaniSystem, b: MamdaniSystem, seed: int = 0) -> None:
    points = np.random.default_rng(seed).uniform(-1, 1, (200, 2))
    for name in a.output_names:
        np.testing.assert_allclose(a.evaluate(points)[name], b.evaluate(points)[name], atol=ROUND_TRIP, equal_nan=True)


@given(two_input_systems())
@pytest.mark.slow
def test_native_round_trip(system: MamdaniSystem) -> None:
    back = loads(dumps(system))
    _same_numbers(system, back)
    assert back.settings == system.settings
    _agree(system, back)


@given(two_input_systems(implication="minimum", aggregation="maximum"))
@pytest.mark.slow
def test_fll_round_trip(system: MamdaniSystem) -> None:
    back = loads(dumps(loads_fll(dumps_fll(system))))
    _same_numbers(system, back)
    _agree(system, back)


@given(two_input_systems(implication="minimum", aggregation="maximum"))
@pytest.mark.slow
def test_fis_round_trip(system: MamdaniSystem) -> None:
    back = loads(dumps(loads_fis(dumps_fis(system))))
    _same_numbers(system, back)
    _agree(system, back)


def test_table1_file_is_the_paper_system() -> None:
    from_file = load(ROOT / "rulebases" / "hdfsmc-table1.toml")
    built = paper_system()
    assert from_file.rule_tables[0].cells == built.rule_tables[0].cells
    assert from_file.rule_tables[0].column_labels == built.rule_tables[0].column_labels
    _agree(from_file, built)
    assert float(from_file.evaluate({"s": -1.0, "ds": -1.0})["u"]) == pytest.approx(-14 / 15, abs=1e-12)


def test_seven_term_file_is_skew_symmetric_and_odd() -> None:
    from fuzzyslide.checks import is_skew_symmetric

    system = load(ROOT / "rulebases" / "hdfsmc-table1-7terms.toml")
    assert is_skew_symmetric(system.rule_tables[0], system)
    points = np.random.default_rng(1).uniform(-1, 1, (500, 2))
    np.testing.assert_allclose(system.evaluate(-points)["u"], -system.evaluate(points)["u"], atol=1e-12)


# ---- fuzzylite conformance: every Mamdani example pyfuzzylite ships, read from the installed package.


def _examples() -> list[str]:
    spec = importlib.util.find_spec("fuzzylite")
    if spec is None or spec.origin is None:
        return []
    root = os.path.join(os.path.dirname(spec.origin), "examples", "mamdani")
    return sorted(glob.glob(os.path.join(root, "**", "*.fll"), recursive=True))


def _example_params() -> list[Any]:
    """Each example as a case, or one case skipped with the reason when pyfuzzylite is absent."""
    found = _examples()
    if found:
        return found
    return [pytest.param("(pyfuzzylite's examples)", marks=pytest.mark.skip(reason=f"fuzzylite {PEERS_ENVIRONMENT}"))]


CHAINED = {"laundry.fll", "simple_dimmer_chained.fll", "simple_dimmer_inverse.fll"}
"""Examples whose rules use an output variable as a condition (chained inference): not supported yet."""


@pytest.mark.peer
@pytest.mark.parametrize("path", _example_params(), ids=os.path.basename)
def test_fuzzylite_examples_match_their_fld_tables(path: str) -> None:
    if os.path.basename(path) in CHAINED:
        pytest.skip("chained inference (an output used in a rule's condition) is not supported")
    system = load(path, integration="midpoint:1000")
    data = np.genfromtxt(path[:-4] + ".fld", names=True, dtype=float, deletechars="")
    out = system.evaluate({name: data[name] for name in system.input_names})
    for variable in system.outputs:
        ours, theirs = out[variable.name], data[variable.name]
        np.testing.assert_array_equal(np.isnan(ours), np.isnan(theirs), err_msg=f"{variable.name}: nan rows")
        error = np.nanmax(np.abs(ours - theirs)) / (variable.high - variable.low)
        assert error < FLD_TOLERANCE, f"{variable.name}: {error:.2e} of the range"


def test_the_chained_skip_list_is_accurate() -> None:
    """Each skipped example really uses an output in a condition (so the skip reason stays true)."""
    from fuzzyslide.errors import RuleBaseError

    require_peer("fuzzylite")
    for path in _examples():
        if os.path.basename(path) in CHAINED:
            with pytest.raises(RuleBaseError, match="in the condition is an output variable"):
                load(path)


# ---- MATLAB: the documented evalfis results of the tipper example.


@pytest.mark.parametrize(
    ("service", "food", "tip"),
    [(2, 1, 7.0169), (4, 5, 14.4585), (7, 8, 20.3414), (1, 2, 5.5586)],
)
def test_fis_reproduces_matlab_evalfis(service: float, food: float, tip: float) -> None:
    system = load(DATA / "tipper.fis", integration="linspace:101")
    assert round(float(system.evaluate({"service": service, "food": food})["tip"]), MATLAB_DECIMALS) == tip
    exact = float(load(DATA / "tipper.fis").evaluate({"service": service, "food": food})["tip"])
    assert exact == pytest.approx(tip, abs=0.02)  # the true centroid, close to MATLAB's 101-sample one


@given(st.sampled_from(["toml", "fll", "fis"]), st.sampled_from(["toml", "fll", "fis"]))
@pytest.mark.slow
def test_save_load_any_pair_of_formats(first: str, second: str) -> None:
    import tempfile

    system = paper_system()
    with tempfile.TemporaryDirectory() as folder:
        a = save(system, Path(folder) / f"a.{first}")
        b = save(load(a), Path(folder) / f"b.{second}")
        _agree(system, load(b))


def test_the_format_reference_example_is_a_valid_rule_base() -> None:
    """The format reference's complete example of the native format loads and evaluates (the docs stay true)."""
    import fuzzyslide

    page = ROOT / "docs" / "user-guide" / "file-format.md"
    example = page.read_text(encoding="utf-8").split("```toml\n", 1)[1].split("```", 1)[0]
    system = loads(example, source=str(page))
    assert system.input_names == ("e", "de")
    assert len(system.rules) == 9  # eight cells and one statement
    assert fuzzyslide.load is load
    assert -1.0 <= float(system.evaluate({"e": 0.5, "de": -0.2})["u"]) <= 1.0
