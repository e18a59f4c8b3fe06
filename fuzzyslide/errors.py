"""Exceptions raised by fuzzyslide.

Every exception derives from :class:`FuzzySlideError` and from the builtin that
matches its meaning, so ``except ValueError`` keeps working for callers that do
not know fuzzyslide.
"""

from __future__ import annotations

__all__ = [
    "BuildError",
    "EvaluationError",
    "FuzzySlideError",
    "ParameterError",
    "RuleBaseError",
    "UnknownNameError",
]


class FuzzySlideError(Exception):
    """Base class of every error raised by fuzzyslide."""


class ParameterError(FuzzySlideError, ValueError):
    """A membership function, variable or operator got an invalid parameter.

    The message says which parameter, what was expected and what was found.
    """


class UnknownNameError(FuzzySlideError, KeyError):
    """A name (variable, term, operator, shape) is not known to a registry or system."""

    def __str__(self) -> str:  # KeyError quotes its argument; we want the plain message.
        return str(self.args[0]) if self.args else ""


class BuildError(FuzzySlideError, ValueError):
    """A fuzzy system cannot be built from its parts.

    Parameters
    ----------
    problems
        One line per problem found; all of them are reported at once.
    """

    def __init__(self, problems: list[str] | str) -> None:
        self.problems = [problems] if isinstance(problems, str) else list(problems)
        super().__init__("\n".join(self.problems))


class EvaluationError(FuzzySlideError, ValueError):
    """Inputs given to ``evaluate`` are invalid (wrong names, shapes, or out of range under ``raise``)."""


class RuleBaseError(FuzzySlideError, ValueError):
    """A rule-base file is malformed.

    Every problem found is reported at once, each as ``file: where: what``, where
    ``where`` is a line number or a key path such as ``inputs[0].terms[2].parameters``.

    Attributes
    ----------
    path
        The file.
    problems
        ``(where, message)`` pairs.
    """

    def __init__(self, path: str, problems: list[tuple[str, str]]) -> None:
        self.path = path
        self.problems = list(problems)
        super().__init__(
            "\n".join(
                f"{path}: {where}: {message}" if where else f"{path}: {message}" for where, message in self.problems
            )
        )
