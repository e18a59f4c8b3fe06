"""Exceptions raised by fuzzyslide.

Every exception derives from :class:`FuzzySlideError` and from the builtin that
matches its meaning, so ``except ValueError`` keeps working for callers that do
not know fuzzyslide.
"""

from __future__ import annotations

__all__ = [
    "BuildError",
    "EvaluationError",
    "FileError",
    "FuzzySlideError",
    "ParameterError",
    "RuleBaseError",
    "UnknownNameError",
]


class FuzzySlideError(Exception):
    """Base class of every error raised by fuzzyslide.

    Constructed like :class:`Exception`, from a message.

    Examples
    --------
    >>> from fuzzyslide.errors import FuzzySlideError
    >>> from fuzzyslide.membership import Triangle
    >>> try:
    ...     Triangle(1.0, 0.0, 2.0)
    ... except FuzzySlideError as exc:
    ...     print(exc)
    Triangle: expected left <= peak, but got left=1.0 > peak=0.0
    """


class ParameterError(FuzzySlideError, ValueError):
    """A membership function, variable or operator got an invalid parameter.

    The message says which parameter, what was expected and what was found.
    Constructed like :class:`ValueError`, from a message.

    Examples
    --------
    >>> from fuzzyslide.errors import ParameterError
    >>> from fuzzyslide.membership import Gaussian
    >>> try:
    ...     Gaussian(0.0, -1.0)
    ... except ValueError as exc:  # a ParameterError is a ValueError
    ...     print(type(exc).__name__, exc)
    ParameterError Gaussian: expected sigma > 0, but got sigma=-1.0
    """


class UnknownNameError(FuzzySlideError, KeyError):
    """A name (variable, term, operator, shape) is not known to a registry or system.

    Constructed like :class:`KeyError`, from a message, but prints the message
    without quotes.

    Examples
    --------
    >>> from fuzzyslide.errors import UnknownNameError
    >>> from fuzzyslide.membership import membership_from_params
    >>> try:
    ...     membership_from_params("hexagon", [0, 1])
    ... except KeyError as exc:  # an UnknownNameError is a KeyError
    ...     print(str(exc).split(";")[0])
    unknown membership shape 'hexagon'
    """

    def __str__(self) -> str:  # KeyError quotes its argument; we want the plain message.
        return str(self.args[0]) if self.args else ""


class BuildError(FuzzySlideError, ValueError):
    """A fuzzy system cannot be built from its parts.

    Parameters
    ----------
    problems : list of str, or str
        One line per problem found; all of them are reported at once.  Kept as a
        list in the ``problems`` attribute; the message joins them with newlines.

    Examples
    --------
    >>> from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable, Triangle
    >>> from fuzzyslide.errors import BuildError
    >>> x = InputVariable("x", 0, 1, {"low": Triangle(-1, 0, 1)})
    >>> y = OutputVariable("y", 0, 1, {"low": Triangle(-1, 0, 1)})
    >>> try:
    ...     MamdaniSystem([x], [y], ["if x is low then y is low", "if x is high then y is low"])
    ... except BuildError as exc:
    ...     print(exc.problems)
    ["rule 2 ('if x is high then y is low'): variable 'x' has no term 'high'; its terms are: low"]
    >>> BuildError("one problem").problems
    ['one problem']
    """

    def __init__(self, problems: list[str] | str) -> None:
        self.problems = [problems] if isinstance(problems, str) else list(problems)
        super().__init__("\n".join(self.problems))


class EvaluationError(FuzzySlideError, ValueError):
    """Inputs given to ``evaluate`` are invalid (wrong names or shapes, not real numbers, out of range under ``raise``).

    Constructed like :class:`ValueError`, from a message.

    Examples
    --------
    >>> from fuzzyslide import InputVariable, MamdaniSystem, OutputVariable, Triangle
    >>> from fuzzyslide.errors import EvaluationError
    >>> x = InputVariable("x", 0, 1, {"low": Triangle(-1, 0, 1)})
    >>> y = OutputVariable("y", 0, 1, {"low": Triangle(-1, 0, 1)})
    >>> system = MamdaniSystem([x], [y], ["if x is low then y is low"])
    >>> try:
    ...     system.evaluate({"z": 0.0})
    ... except EvaluationError as exc:
    ...     print(exc)
    inputs must be exactly x; missing x; unknown z
    """


class RuleBaseError(FuzzySlideError, ValueError):
    """A rule-base file is malformed.

    Every problem found is reported at once, each as ``file: where: what``, where
    ``where`` is a line number or a key path such as ``inputs[0].terms[2].parameters``.

    Parameters
    ----------
    path : str
        The file; kept as the ``path`` attribute.
    problems : list of (str, str)
        ``(where, message)`` pairs, kept as the ``problems`` attribute; an empty
        ``where`` leaves it out of the message.

    Examples
    --------
    >>> from fuzzyslide.errors import RuleBaseError
    >>> error = RuleBaseError("rules.fis", [("line 3", "expected 'then'"), ("", "no outputs")])
    >>> print(error)
    rules.fis: line 3: expected 'then'
    rules.fis: no outputs
    >>> error.problems[0]
    ('line 3', "expected 'then'")
    """

    def __init__(self, path: str, problems: list[tuple[str, str]]) -> None:
        self.path = path
        self.problems = list(problems)
        super().__init__(
            "\n".join(
                f"{path}: {where}: {message}" if where else f"{path}: {message}" for where, message in self.problems
            )
        )

    def __reduce__(self) -> tuple[type[RuleBaseError], tuple[str, list[tuple[str, str]]]]:
        return (type(self), (self.path, self.problems))  # picklable for worker processes


class FileError(FuzzySlideError, OSError):
    """A file is not read or written as asked: not a regular file, or beyond a size limit.

    fuzzyslide reads only regular files (a FIFO, a device or ``/dev/stdin`` could block
    or never end) and at most a stated number of bytes; it writes only over regular
    files (or new ones).  It is an :class:`OSError`, so ``except OSError`` keeps working.

    Parameters
    ----------
    path : str
        The user's file (never a temporary one); kept as the ``path`` and ``filename``
        attributes.
    message : str
        What was expected and what was found.

    Examples
    --------
    >>> from fuzzyslide.errors import FileError
    >>> print(FileError("pipe.toml", "expected a regular file, but found a FIFO (named pipe)"))
    pipe.toml: expected a regular file, but found a FIFO (named pipe)
    """

    def __init__(self, path: str, message: str) -> None:
        super().__init__(f"{path}: {message}")
        self.path = path
        self.filename = path
        self.message = message

    def __str__(self) -> str:  # OSError would print its filename a second time
        return f"{self.path}: {self.message}"

    def __reduce__(self) -> tuple[type[FileError], tuple[str, str]]:  # picklable for worker processes
        return (type(self), (self.path, self.message))
