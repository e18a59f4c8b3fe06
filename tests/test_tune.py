"""Fitting rule bases to data (fuzzyslide.tune.fit, fuzzyslide fit): recovery, constraints, Table 2.

Recovery tests generate noise-free data from a rule base with perturbed terms and fit it back from the
unperturbed one.  A parameter is *identifiable* when the data determine it: the part of a term that
matters is the part inside its variable's range that some data point activates.  With random points
over the whole input square every term fires at many levels, so every output-term parameter of the
small system below is identifiable (all its output terms lie inside the output range).  Of the input
terms, the outer side of each end term is not: the inputs are clipped to the range and the end terms
peak at its ends, so their outer feet are never evaluated.
"""

from __future__ import annotations

import itertools
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

import fuzzyslide
from fuzzyslide import (
    Gaussian,
    InputVariable,
    MamdaniSystem,
    OutputVariable,
    Trapezoid,
    Triangle,
    skew_symmetric_table,
    triangular_partition,
)
from fuzzyslide.cli import main
from fuzzyslide.errors import FuzzySlideError, ParameterError
from fuzzyslide.lookup import compile_lookup
from fuzzyslide.paper import PAPER_PROFILE, PAPER_TERMS
from fuzzyslide.tune import fit, read_data

OUTPUT_NAMES = ("NB", "NS", "ZE", "PS", "PB")
SPAN = 2.0  # every variable below is on [-1, 1]


def small_system(
    out_terms: dict[str, Triangle] | None = None,
    s_terms: dict[str, Triangle] | None = None,
    ds_terms: dict[str, Triangle] | None = None,
) -> MamdaniSystem:
    """A 3 x 3 skew-symmetric table (9 rules) onto five output triangles inside [-1, 1]."""
    partition = {"N": Triangle(-2, -1, 0), "Z": Triangle(-1, 0, 1), "P": Triangle(0, 1, 2)}
    if out_terms is None:
        out_terms = {
            n: Triangle(p - 0.3, p, p + 0.3) for n, p in zip(OUTPUT_NAMES, (-0.6, -0.3, 0.0, 0.3, 0.6), strict=True)
        }
    table = skew_symmetric_table(["N", "Z", "P"], ["ZE", "PS", "PB"], output_terms=list(OUTPUT_NAMES))
    return MamdaniSystem(
        [InputVariable("s", -1, 1, s_terms or partition), InputVariable("ds", -1, 1, ds_terms or partition)],
        [OutputVariable("u", -1, 1, out_terms)],
        [table],
    )


@pytest.fixture(scope="module")
def points() -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(1)
    return rng.uniform(-1, 1, (150, 2)), rng.uniform(-1, 1, (200, 2))


def _parameters(variable: InputVariable | OutputVariable) -> np.ndarray:
    return np.array([mf.parameters for _, mf in variable.terms])


@pytest.mark.slow
def test_output_terms_are_recovered(points: tuple[np.ndarray, np.ndarray]) -> None:
    train, held_out = points
    shifted = (-0.65, -0.27, 0.02, 0.33, 0.58)
    widths = ((0.25, 0.35), (0.32, 0.28), (0.3, 0.27), (0.26, 0.31), (0.34, 0.29))
    truth = small_system(
        {n: Triangle(p - a, p, p + b) for n, p, (a, b) in zip(OUTPUT_NAMES, shifted, widths, strict=True)}
    )
    result = fit(small_system(), train, truth.evaluate(train)["u"])
    assert result.parameters.size == 15 and result.points == 150
    error = np.abs(_parameters(result.system.outputs[0]) - _parameters(truth.outputs[0]))
    assert error.max() <= 1e-6 * SPAN, error
    assert result.rms_before["u"] > 0.01 and result.max_after["u"] <= 1e-6 * SPAN
    held = np.abs(result.system.evaluate(held_out)["u"] - truth.evaluate(held_out)["u"])
    assert held.max() <= 1e-6 * SPAN


@pytest.mark.slow
def test_input_terms_are_recovered_where_identifiable(points: tuple[np.ndarray, np.ndarray]) -> None:
    train, held_out = points
    s_terms = {"N": Triangle(-1.9, -1, 0.1), "Z": Triangle(-0.95, 0.05, 1.0), "P": Triangle(-0.1, 1, 2.3)}
    ds_terms = {"N": Triangle(-2.2, -1, -0.05), "Z": Triangle(-1.1, -0.04, 0.9), "P": Triangle(0.05, 1, 1.8)}
    truth = small_system(s_terms=s_terms, ds_terms=ds_terms)
    # A tight tolerance: P's peak sits on the range's end (a bound), which trf approaches slowly.
    result = fit(small_system(), train, truth.evaluate(train)["u"], tune="input-terms", tolerance=1e-14)
    assert result.variables == ("s", "ds") and result.parameters.size == 18
    for fitted, true in zip(result.system.inputs, truth.inputs, strict=True):
        error = np.abs(_parameters(fitted) - _parameters(true))
        identifiable = np.ones_like(error, dtype=bool)
        identifiable[0, 0] = identifiable[2, 2] = False  # N's left foot, P's right foot: never evaluated
        assert error[identifiable].max() <= 1e-6 * SPAN, (fitted.name, error)
        assert error[~identifiable].min() > 0.05  # not recovered, and it does not matter:
    held = np.abs(result.system.evaluate(held_out)["u"] - truth.evaluate(held_out)["u"])
    assert held.max() <= 1e-6 * SPAN


def _one_input(low: Trapezoid | Triangle, mid: Gaussian | Triangle) -> MamdaniSystem:
    x = InputVariable("x", 0, 1, triangular_partition(["low", "mid", "high"], 0, 1))
    rules = ["if x is low then y is low", "if x is mid then y is mid", "if x is high then y is high"]
    terms = {"low": low, "mid": mid, "high": Triangle(0.6, 0.9, 1.0)}
    return MamdaniSystem([x], [OutputVariable("y", 0, 1, terms)], rules)


@pytest.mark.slow  # seconds: ~200 optimizer steps to reach 1e-6
def test_trapezoid_terms_are_recovered() -> None:
    start = _one_input(Trapezoid(0.0, 0.1, 0.2, 0.4), Triangle(0.3, 0.5, 0.7))
    truth = _one_input(Trapezoid(0.02, 0.12, 0.15, 0.38), Triangle(0.33, 0.46, 0.72))
    data = np.linspace(0, 1, 61)
    result = fit(start, {"x": data}, truth.evaluate({"x": data}))
    names = [n for n in result.parameter_names if n.startswith("y.low.")]
    assert names == ["y.low.position", "y.low.top_half_width", "y.low.left_width", "y.low.right_width"]
    for name in ("low", "mid", "high"):
        fitted = np.array(result.system.outputs[0].term(name).parameters)
        assert np.abs(fitted - np.array(truth.outputs[0].term(name).parameters)).max() <= 1e-6


@pytest.mark.slow  # seconds: Gaussians integrate by adaptive quadrature
def test_gaussian_terms_are_tuned() -> None:
    # Gaussians integrate by adaptive quadrature (slower): a few iterations only.
    start = _one_input(Triangle(-0.3, 0.1, 0.4), Gaussian(0.5, 0.1))
    truth = _one_input(Triangle(-0.3, 0.1, 0.4), Gaussian(0.46, 0.12))
    data = np.linspace(0, 1, 21)
    result = fit(start, {"x": data}, truth.evaluate({"x": data}), max_evaluations=8)
    assert [n for n in result.parameter_names if n.startswith("y.mid.")] == ["y.mid.position", "y.mid.sigma"]
    mid = result.system.outputs[0].term("mid")
    assert isinstance(mid, Gaussian) and mid.mean == pytest.approx(0.46, abs=0.01)
    assert result.rms_after["y"] < result.rms_before["y"] / 20


@pytest.mark.slow  # seconds: two full fits (with and without symmetry)
def test_keep_symmetry_keeps_the_surface_odd(points: tuple[np.ndarray, np.ndarray]) -> None:
    train, held_out = points
    lopsided = {
        n: Triangle(p - 0.3, p, p + 0.2) for n, p in zip(OUTPUT_NAMES, (-0.7, -0.35, 0.05, 0.25, 0.5), strict=True)
    }
    targets = small_system(lopsided).evaluate(train)["u"]
    result = fit(small_system(), train, targets, tune="output-terms,input-terms", keep_symmetry=True)
    assert result.parameters.size == 7 + 4 + 4  # per variable: the middle term's width, the upper half's
    surface = result.system.evaluate(held_out)["u"]
    assert np.abs(surface + result.system.evaluate(-held_out)["u"]).max() <= 1e-12
    for variable in (*result.system.inputs, *result.system.outputs):
        for (_, a), (_, b) in zip(variable.terms, reversed(variable.terms), strict=True):
            assert a.parameters == tuple(-p for p in reversed(b.parameters))
    free = fit(small_system(), train, targets)
    assert np.abs(free.system.evaluate(held_out)["u"] + free.system.evaluate(-held_out)["u"]).max() > 1e-3
    assert free.rms_after["u"] < result.rms_after["u"]  # the data are lopsided: symmetry costs accuracy


def test_keep_symmetry_needs_mirror_rules_and_symmetric_untuned_variables(
    points: tuple[np.ndarray, np.ndarray],
) -> None:
    train, _ = points
    system = small_system()
    rules = [r for r in system.rules if str(r) != "if s is P and ds is P then u is PB"]
    lopsided = MamdaniSystem(system.inputs, system.outputs, [*rules, "if s is P and ds is P then u is PS"])
    with pytest.raises(ParameterError, match="mirror image of 'if s is N and ds is N then u is NB'"):
        fit(lopsided, train, np.zeros(len(train)), keep_symmetry=True)
    shifted = small_system(s_terms={"N": Triangle(-2, -1, 0), "Z": Triangle(-1, 0.1, 1), "P": Triangle(0, 1, 2)})
    with pytest.raises(ParameterError, match="input 's' is not tuned"):
        fit(shifted, train, np.zeros(len(train)), keep_symmetry=True)


@pytest.mark.slow
def test_peaks_stay_in_range_and_in_order(points: tuple[np.ndarray, np.ndarray]) -> None:
    train, _ = points
    # Targets that pull the terms across one another: the order holds anyway.
    targets = -0.5 * small_system().evaluate(train)["u"]
    result = fit(small_system(), train, targets, tune="output-terms,input-terms", max_evaluations=10)
    for variable in (*result.system.inputs, *result.system.outputs):
        peaks = [mf.parameters[1] for _, mf in variable.terms]
        assert peaks == sorted(peaks) and variable.low <= peaks[0] and peaks[-1] <= variable.high
        for _, mf in variable.terms:
            left, _, right = mf.parameters
            assert right - left >= 1e-3 * SPAN
    assert result.rms_after["u"] < result.rms_before["u"]


@pytest.mark.slow
def test_table2_at_the_nodes_reaches_the_closed_form_and_no_better() -> None:
    """The paper's Table 2 from Table 1's labels: the best residual any output terms can reach.

    At a node exactly one input term per input is 1, so one rule fires at strength 1 and the output
    is the centroid of that rule's output term.  The label depends on |k| = |i + j| only (the profile
    ZE, PI, PS, PM, PM, PB, PB, PB, PH, PH, PH), so the printed values of index sums that share a label
    must share one value.  The least-squares value of a label is the node-count-weighted mean of its
    printed values; PH's 1 is reachable only as the term's width goes to 0 (centroid 1 - W/3 with W
    the smallest width allowed).
    """
    table2 = fuzzyslide.load_shipped("paper-table2")
    system = fuzzyslide.load_shipped("hdfsmc-table1")
    s, ds = (a.ravel() for a in np.meshgrid(table2.row_breakpoints, table2.column_breakpoints, indexing="ij"))
    firing = system.inference({"s": s, "ds": ds}).firing
    assert ((firing > 0).sum(axis=1) == 1).all() and (firing.max(axis=1) == 1.0).all()  # one rule, fully

    printed = [Fraction(v).limit_denominator(100) for v in (0, 0.05, 0.2, 0.5, 0.7, 0.8, 0.9, 0.95, 1, 1, 1)]
    nodes = [11 if m == 0 else 2 * (11 - m) for m in range(11)]  # nodes with |i + j| = m on the 11 x 11 grid
    sse = Fraction(0)
    for label in dict.fromkeys(PAPER_PROFILE):
        sums = [m for m in range(11) if PAPER_PROFILE[m] == label]
        mean = sum(nodes[m] * printed[m] for m in sums) / sum(nodes[m] for m in sums)
        sse += sum(nodes[m] * (printed[m] - mean) ** 2 for m in sums)
    assert sse == Fraction(313, 750)  # PM: 112/375, PB: 89/750, the others 0
    width = 1e-3 * SPAN  # the default min_width, in the units of u
    closed = np.sqrt((float(sse) + 12 * (width / 3) ** 2) / 121)  # + PH and NH at 12 nodes, each W/3 short
    assert abs(closed - np.sqrt(313 / 90750)) < 1e-5

    result = fit(system, {"s": s, "ds": ds}, {"u": table2.values.ravel()})
    assert result.rms_after["u"] == pytest.approx(closed, abs=1e-9)
    assert result.max_after["u"] == pytest.approx(0.7 - 89 / 150, abs=1e-6)  # at |k| = 4 (PM, printed 0.7)
    assert result.rms_before["u"] > 0.12 and result.max_before["u"] == pytest.approx(0.2)


def exact_table2_system() -> MamdaniSystem:
    """Table 1's inputs and table structure, one output label per distinct printed value of Table 2."""
    values = {"ZE": 0.0, "P05": 0.05, "P20": 0.2, "P50": 0.5, "P70": 0.7, "P80": 0.8, "P90": 0.9, "P95": 0.95}
    values["P100"] = 1.0
    upper = [n for n in values if n != "ZE"]
    labels = ["N" + n[1:] for n in reversed(upper)] + ["ZE", *upper]
    centres = [values[n] if n[0] != "N" else -values["P" + n[1:]] for n in labels]
    # Symmetric triangles inside the range [-1.2, 1.2]: each centroid is its peak, the printed value.
    terms = {n: Triangle(round(c - 0.2, 12), c, round(c + 0.2, 12)) for n, c in zip(labels, centres, strict=True)}
    profile = ["ZE", "P05", "P20", "P50", "P70", "P80", "P90", "P95", "P100", "P100", "P100"]
    partition = triangular_partition(PAPER_TERMS, -1, 1)
    return MamdaniSystem(
        [InputVariable("s", -1, 1, partition), InputVariable("ds", -1, 1, partition)],
        [OutputVariable("u", -1.2, 1.2, terms)],
        [skew_symmetric_table(PAPER_TERMS, profile, output_terms=labels)],
        name="table2-exact",
    )


def test_a_rule_base_that_reproduces_table2_at_the_nodes(tmp_path: Path) -> None:
    path = fuzzyslide.save(exact_table2_system(), tmp_path / "table2-exact.toml")
    loaded = fuzzyslide.load(path)
    assert isinstance(loaded, MamdaniSystem)
    compiled = compile_lookup(loaded)
    table2 = fuzzyslide.load_shipped("paper-table2")
    np.testing.assert_array_equal(compiled.row_breakpoints, table2.row_breakpoints)
    np.testing.assert_array_equal(compiled.column_breakpoints, table2.column_breakpoints)
    assert np.abs(compiled.values - table2.values).max() <= 1e-12


def _write(path: Path, text: str) -> str:
    path.write_text(text)
    return str(path)


@pytest.fixture
def table_files(tmp_path: Path) -> tuple[str, str]:
    """A small rule base and a CSV of points generated from a perturbed copy of it."""
    rulebase = str(fuzzyslide.save(small_system(), tmp_path / "small.toml"))
    truth = small_system(
        {n: Triangle(p - 0.25, p, p + 0.3) for n, p in zip(OUTPUT_NAMES, (-0.7, -0.3, 0, 0.3, 0.7), strict=True)}
    )
    grid = np.array(list(itertools.product(np.linspace(-1, 1, 7), repeat=2)))
    u = truth.evaluate(grid)["u"]
    rows = "".join(f"{float(ds)!r},{float(value)!r},{float(s)!r}\n" for (s, ds), value in zip(grid, u, strict=True))
    return rulebase, _write(tmp_path / "data.csv", "ds,u,s\n" + rows)


@pytest.mark.slow
def test_cli_fit_writes_an_editable_rule_base_with_a_header(
    table_files: tuple[str, str], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    rulebase, data = table_files
    target = tmp_path / "tuned.toml"
    assert main(["fit", rulebase, data, "-o", str(target), "--keep-symmetry"]) == 0
    out = capsys.readouterr().out
    assert "fitted the output terms of u (7 parameters, mirror symmetry kept) to" in out and "(49 points)" in out
    assert "u: RMS residual" in out and f"wrote {target}" in out
    header = [line for line in target.read_text().splitlines() if line.startswith("#")]
    assert header[0].startswith(f"# Fitted by: fuzzyslide fit {rulebase} {data} -o {target} --tune output-terms")
    assert "data.csv (49 points)" in header[1] and header[2].startswith("# u: RMS residual")
    tuned = fuzzyslide.load(target)
    assert isinstance(tuned, MamdaniSystem) and len(tuned.rule_tables) == 1
    assert tuned.outputs[0].term("PB").peak == pytest.approx(0.7, abs=1e-3)  # the data came from PB at 0.7
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # written atomically: no temporary left


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", "empty file; expected a header row naming the inputs s, ds and the outputs u"),
        ("s,ds\n0,0\n", "line 1: missing column 'u' (output)"),
        ("s,ds,u,x\n0,0,0,0\n", "line 1: unknown column 'x'"),
        ("s,ds,u,u\n0,0,0,0\n", "line 1: column 'u' appears more than once"),
        ("s,ds,u\n0,0\n", "line 2: expected 3 fields, found 2"),
        ("s,ds,u\n0,zero,0\n", "line 2, column 'ds': expected a number, found 'zero'"),
        ("s,ds,u\n0,0,0\n0,inf,0\n", "line 3, column 'ds': expected a finite number, found inf"),
        ("s,ds,u\n", "no data rows"),
        ("s,ds,u\n0,0,0\n0.5,0.5,0.1\n", "2 data points but 15 parameters to fit"),
    ],
)
@pytest.mark.slow
def test_cli_fit_refuses_bad_csvs(
    text: str, message: str, table_files: tuple[str, str], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    rulebase, _ = table_files
    data = _write(tmp_path / "bad.csv", text)
    target = tmp_path / "tuned.toml"
    assert main(["fit", rulebase, data, "-o", str(target)]) == 2
    err = capsys.readouterr().err
    assert f"fuzzyslide fit: error: {data}: " in err and message in err, err
    assert "Traceback" not in err and not target.exists()


def test_cli_fit_refuses_bad_options(
    table_files: tuple[str, str], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    rulebase, data = table_files
    assert main(["fit", rulebase, data, "-o", str(tmp_path / "tuned.fis")]) == 2
    assert "fit writes the native .toml format" in capsys.readouterr().err
    assert main(["fit", rulebase, data, "-o", str(tmp_path / "t.toml"), "--tune", "consequents"]) == 2
    assert "no Takagi–Sugeno systems yet" in capsys.readouterr().err
    assert main(["fit", rulebase, data, "-o", str(tmp_path / "t.toml"), "--tune", "rules"]) == 2
    assert "unknown group 'rules'; expected one or more of output-terms, input-terms" in capsys.readouterr().err


def test_read_data_accepts_any_column_order(table_files: tuple[str, str]) -> None:
    _, data = table_files
    inputs, targets = read_data(data, small_system())
    assert list(inputs) == ["s", "ds"] and list(targets) == ["u"]
    assert inputs["s"].shape == (49,) and inputs["s"][0] == -1.0 and inputs["ds"][1] == pytest.approx(-2 / 3)


def test_fit_refuses_bad_data_and_unsupported_terms() -> None:
    system = small_system()
    x = np.zeros((20, 2))
    with pytest.raises(ParameterError, match="targets must be exactly u; missing u; unknown v"):
        fit(system, x, {"v": np.zeros(20)})
    with pytest.raises(ParameterError, match="input 'ds' must be finite, but point 3 is nan"):
        fit(system, {"s": np.zeros(20), "ds": np.r_[0, 0, 0, np.nan, np.zeros(16)]}, np.zeros(20))
    with pytest.raises(ParameterError, match="20 input points but 19 target points"):
        fit(system, x, np.zeros(19))
    with pytest.raises(ParameterError, match="min_width must be a number in"):
        fit(system, x, np.zeros(20), min_width=0)
    gap = small_system(s_terms={"N": Triangle(-2, -1, -0.5), "Z": Triangle(-0.4, 0, 0.4), "P": Triangle(0.5, 1, 2)})
    with pytest.raises(ParameterError, match=r"gives no output 'u' at 20 of the 20 points .first: s=0.45"):
        fit(gap, np.full((20, 2), 0.45), np.zeros(20))
    bell = MamdaniSystem(
        system.inputs,
        [
            OutputVariable(
                "u",
                -1,
                1,
                {n: fuzzyslide.Bell(c, 0.2, 2) for n, c in zip(OUTPUT_NAMES, (-1, -0.5, 0, 0.5, 1), strict=True)},
            )
        ],
        system.rule_tables,
    )
    with pytest.raises(ParameterError, match="term 'NB' of 'u' is a bell; fit tunes triangle, trapezoid and gaussian"):
        fit(bell, x, np.zeros(20))
    outside = small_system(
        {n: Triangle(p - 0.3, p, p + 0.3) for n, p in zip(OUTPUT_NAMES, (-1.1, -0.5, 0, 0.5, 1), strict=True)}
    )
    with pytest.raises(ParameterError, match=r"'NB' of output 'u' has its peak at -1.1, outside the range"):
        fit(outside, x, np.zeros(20))


def test_unordered_terms_need_keep_order_false(points: tuple[np.ndarray, np.ndarray]) -> None:
    train, _ = points
    swapped = {n: Triangle(p - 0.3, p, p + 0.3) for n, p in zip(OUTPUT_NAMES, (-0.6, 0.0, -0.3, 0.3, 0.6), strict=True)}
    system = small_system(swapped)
    targets = small_system().evaluate(train)["u"]
    with pytest.raises(ParameterError, match=r"not in ascending order of their peaks .'NS' at 0 before 'ZE' at -0.3"):
        fit(system, train, targets)
    result = fit(system, train, targets, keep_order=False, max_evaluations=3)  # a few steps suffice
    assert not result.keep_order and "order not kept" in result.summary()
    assert result.rms_after["u"] < result.rms_before["u"]


def test_errors_are_fuzzyslide_errors() -> None:
    with pytest.raises(FuzzySlideError, match="no Takagi–Sugeno systems yet"):
        fit(small_system(), np.zeros((20, 2)), np.zeros(20), tune=["output-terms", "consequents"])
