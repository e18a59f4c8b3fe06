"""The error classes (fuzzyslide.errors): their builtin bases, message formats, attributes, pickling.

The contract is the module's: every error is a :class:`FuzzySlideError` and an instance of the
builtin matching its meaning (so ``except ValueError`` / ``except KeyError`` / ``except OSError``
keep working), messages are plain text (a ``KeyError`` does not quote), and the structured errors
keep their parts as attributes.  Errors cross process boundaries (the DDMR Monte Carlo runs in a
process pool), so each one must survive :mod:`pickle` with its message and attributes.
"""

from __future__ import annotations

import inspect
import pickle

import pytest

from fuzzyslide import errors
from fuzzyslide.errors import (
    BuildError,
    EvaluationError,
    FileError,
    FuzzySlideError,
    ParameterError,
    RuleBaseError,
    UnknownNameError,
)

BUILTIN_BASE: dict[type[FuzzySlideError], type[Exception]] = {
    ParameterError: ValueError,
    UnknownNameError: KeyError,
    BuildError: ValueError,
    EvaluationError: ValueError,
    RuleBaseError: ValueError,
    FileError: OSError,
}

EXAMPLES: list[FuzzySlideError] = [
    FuzzySlideError("base message"),
    ParameterError("Triangle: expected left <= peak"),
    UnknownNameError("unknown membership shape 'hexagon'"),
    BuildError(["first problem", "second problem"]),
    EvaluationError("inputs must be exactly x"),
    RuleBaseError("rules.fis", [("line 3", "expected 'then'"), ("", "no outputs")]),
    FileError("pipe.toml", "expected a regular file, but found a FIFO (named pipe)"),
]


def test_all_names_every_error_class_of_the_module() -> None:
    defined = {name for name, obj in vars(errors).items() if inspect.isclass(obj) and obj.__module__ == errors.__name__}
    assert set(errors.__all__) == defined
    assert {FuzzySlideError, *BUILTIN_BASE} == {getattr(errors, name) for name in errors.__all__}


@pytest.mark.parametrize(("cls", "builtin"), BUILTIN_BASE.items(), ids=[c.__name__ for c in BUILTIN_BASE])
def test_each_error_is_a_fuzzyslide_error_and_its_builtin(cls: type[FuzzySlideError], builtin: type) -> None:
    assert issubclass(cls, FuzzySlideError) and issubclass(cls, builtin)
    error = next(e for e in EXAMPLES if type(e) is cls)
    with pytest.raises(builtin):
        raise error


def test_the_base_is_an_exception_and_no_builtin_subclass() -> None:
    assert FuzzySlideError.__bases__ == (Exception,)
    assert str(FuzzySlideError("plain")) == "plain"


def test_unknown_name_error_prints_its_message_without_quotes() -> None:
    message = "variable 'x' has no term 'high'; its terms are: low"
    assert str(KeyError(message)) == repr(message)  # what a plain KeyError would print
    assert str(UnknownNameError(message)) == message
    assert str(UnknownNameError()) == ""
    assert UnknownNameError(message).args == (message,)


def test_build_error_keeps_its_problems_and_joins_them_by_lines() -> None:
    error = BuildError(["rule 1: a", "rule 2: b"])
    assert error.problems == ["rule 1: a", "rule 2: b"] and str(error) == "rule 1: a\nrule 2: b"
    single = BuildError("one problem")
    assert single.problems == ["one problem"] and str(single) == "one problem"
    given = ["x"]
    copied = BuildError(given)
    given.append("y")
    assert copied.problems == ["x"]  # a copy, not the caller's list
    assert BuildError(iter(["p", "q"])).problems == ["p", "q"]  # type: ignore[arg-type]


def test_rule_base_error_formats_file_where_and_what_one_problem_a_line() -> None:
    error = RuleBaseError("rules.fis", [("line 3", "expected 'then'"), ("", "no outputs")])
    assert str(error) == "rules.fis: line 3: expected 'then'\nrules.fis: no outputs"
    assert error.path == "rules.fis"
    assert error.problems == [("line 3", "expected 'then'"), ("", "no outputs")]
    keyed = RuleBaseError("a.toml", [("inputs[0].terms[2].parameters", "expected 3 numbers")])
    assert str(keyed) == "a.toml: inputs[0].terms[2].parameters: expected 3 numbers"
    assert str(RuleBaseError("empty.toml", [])) == ""


def test_file_error_names_the_file_once_and_is_an_os_error_without_errno() -> None:
    error = FileError("data.csv", "expected at most 3 bytes, but the file has 5")
    assert str(error) == "data.csv: expected at most 3 bytes, but the file has 5"
    assert (error.path, error.filename, error.message) == ("data.csv", "data.csv", error.message)
    assert error.errno is None and error.strerror is None
    assert isinstance(error, OSError) and not isinstance(error, FileNotFoundError)


@pytest.mark.parametrize(
    "error",
    EXAMPLES,
    ids=[type(e).__name__ for e in EXAMPLES],
)
def test_every_error_survives_pickling(error: FuzzySlideError) -> None:
    copy = pickle.loads(pickle.dumps(error))
    assert type(copy) is type(error) and str(copy) == str(error)
    assert vars(copy) == vars(error)
    if isinstance(error, FileError):
        assert (copy.path, copy.filename, copy.message) == (error.path, error.filename, error.message)
