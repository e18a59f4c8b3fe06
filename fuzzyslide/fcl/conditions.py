"""FCL rules: ``IF condition THEN conclusions [WITH w]`` to a :class:`~fuzzyslide.rules.Rule`."""

from __future__ import annotations

from ..errors import FuzzySlideError
from ..hedges import HEDGES
from ..rules import MAX_RULE_NESTING, Connective, Expression, Negation, Proposition, Rule
from ..variable import InputVariable
from .lexer import Token
from .values import Refused, _found, _number
from .vocabulary import RULE_WORDS

__all__ = ["rule_from_tokens"]


_ANY_TERM = ""
"""The term of fuzzylite's ``x is any`` until the variable's first term stands in for it."""


def _resolve_any(expression: Expression, inputs: dict[str, InputVariable]) -> Expression:
    """``x is any`` names no term; the 'any' hedge gives 1 whatever the term: use the first one."""
    if isinstance(expression, Proposition):
        variable = inputs.get(expression.variable)
        if expression.term != _ANY_TERM or variable is None or not variable.term_names:
            return expression
        return Proposition(expression.variable, variable.term_names[0], expression.hedges)
    if isinstance(expression, Negation):
        return Negation(_resolve_any(expression.operand, inputs))
    return Connective(expression.operator, tuple(_resolve_any(o, inputs) for o in expression.operands))


class _RuleParser:
    """``IF condition THEN conclusions [WITH w]`` over the tokens after ``RULE n :``."""

    def __init__(self, tokens: list[Token]) -> None:
        self.tokens = tokens
        self.k = 0
        self.depth = 0

    def peek(self) -> str:
        return self.tokens[self.k].upper if self.k < len(self.tokens) else ""

    def expect(self, word: str, what: str) -> None:
        if self.peek() != word:
            raise Refused(f"expected {what}, but found {_found(self.tokens, self.k)}")
        self.k += 1

    def rule(self) -> Rule:
        self.expect("IF", "IF")
        antecedent = self.condition()
        self.expect("THEN", "AND, OR or THEN")
        consequents = [self.conclusion()]
        while self.peek() in (",", "AND"):
            self.k += 1
            consequents.append(self.conclusion())
        weight = 1.0
        if self.peek() == "WITH":
            self.k += 1
            if self.k >= len(self.tokens):
                raise Refused("expected a weight after WITH, but found the end of the statement")
            weight = _number(self.tokens[self.k], "WITH")
            self.k += 1
        if self.k < len(self.tokens):
            raise Refused(f"expected ',' or WITH or the end of the rule (';'), but found {_found(self.tokens, self.k)}")
        try:
            return Rule(antecedent, tuple(consequents), weight)
        except FuzzySlideError as exc:
            raise Refused(str(exc)) from None

    def condition(self) -> Expression:
        operands = [self.operand()]
        operators: set[str] = set()
        while self.peek() in ("AND", "OR"):
            operators.add(self.peek().lower())
            self.k += 1
            operands.append(self.operand())
        if len(operators) > 1:
            raise Refused(
                "a condition that mixes AND and OR without parentheses is ambiguous (fuzzylite applies AND "
                "first, jFuzzyLogic reads left to right): add parentheses"
            )
        if len(operands) == 1:
            return operands[0]
        return Connective("and" if operators == {"and"} else "or", tuple(operands))

    def operand(self) -> Expression:
        if self.peek() == "NOT":
            self.k += 1
            inner = self.parenthesized() if self.peek() == "(" else self.subcondition()
            if isinstance(inner, Proposition):
                return Proposition(inner.variable, inner.term, ("not", *inner.hedges))
            return Negation(inner)
        if self.peek() == "(":
            return self.parenthesized()
        return self.subcondition()

    def parenthesized(self) -> Expression:
        if self.depth >= MAX_RULE_NESTING:
            raise Refused(f"expected parentheses nested at most {MAX_RULE_NESTING} deep, but found deeper ones")
        self.k += 1
        self.depth += 1
        inner = self.condition()
        self.expect(")", "')'")
        self.depth -= 1
        return inner

    def words(self) -> tuple[str, list[str]]:
        """``variable IS [words] term``: the variable and the words after IS."""
        if self.k >= len(self.tokens) or self.tokens[self.k].kind != "word" or self.peek() in RULE_WORDS:
            raise Refused(f"expected a variable name, but found {_found(self.tokens, self.k)}")
        variable = self.tokens[self.k].text
        self.k += 1
        if self.peek() != "IS":
            raise Refused(
                f"expected IS after '{variable}', but found {_found(self.tokens, self.k)} "
                "(a variable used as a degree, without IS, is not supported)"
            )
        self.k += 1
        words: list[str] = []
        while (
            self.k < len(self.tokens)
            and self.tokens[self.k].kind == "word"
            and self.peek() not in ("AND", "OR", "THEN", "WITH")
        ):
            words.append(self.tokens[self.k].text)
            self.k += 1
        if not words:
            raise Refused(f"expected a term name after '{variable} IS', but found {_found(self.tokens, self.k)}")
        return variable, words

    def subcondition(self) -> Proposition:
        variable, words = self.words()
        if words[-1].lower() == "any":  # fuzzylite's 'x is any': degree 1 whatever the term (resolved later)
            words = [*words, _ANY_TERM]
        hedges = [w.lower() for w in words[:-1]]
        for hedge in hedges:
            if hedge not in HEDGES:
                raise Refused(
                    f"unknown hedge '{hedge}' in '{variable} IS {' '.join(words)}'; known: {', '.join(HEDGES)}"
                )
        return Proposition(variable, words[-1], tuple(hedges))

    def conclusion(self) -> Proposition:
        variable, words = self.words()
        if len(words) > 1:
            raise Refused(
                f"hedges after THEN ('{variable} is {' '.join(words)}') are not supported: they would turn "
                "the output term into another curve"
            )
        return Proposition(variable, words[0])


def rule_from_tokens(tokens: list[Token]) -> Rule:
    """The rule of the tokens after ``RULE n :`` (``IF condition THEN conclusions [WITH w]``).

    Parameters
    ----------
    tokens : list of Token
        From ``IF`` to the end of the statement (without its ``;``).

    Returns
    -------
    Rule
        A conclusion ``x IS any`` (fuzzylite) names the term ``""`` until the assembler
        gives it the variable's first term.

    Raises
    ------
    Refused
        Naming what was expected and what was found.

    Examples
    --------
    >>> from fuzzyslide.fcl.lexer import tokenize
    >>> str(rule_from_tokens(tokenize("IF x IS NOT very a AND z IS b THEN y IS c WITH 0.5", [])))
    'if x is not very a and z is b then y is c with 0.5'
    >>> try:
    ...     rule_from_tokens(tokenize("IF x IS a OR z IS b AND w IS c THEN y IS c", []))
    ... except Refused as exc:
    ...     print(str(exc).split(" (")[0])
    a condition that mixes AND and OR without parentheses is ambiguous
    """
    return _RuleParser(tokens).rule()
