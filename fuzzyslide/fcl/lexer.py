"""FCL's tokens and statements: text to tokens, tokens to the statements the reader reads."""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

from .vocabulary import ENDS, STATEMENT_WORDS

__all__ = ["Statement", "Token", "split_statements", "tokenize"]


@dataclass(frozen=True)
class Token:
    """A word, a number or a punctuation mark of FCL text, with its line.

    Parameters
    ----------
    text : str
        As written.
    line : int
        Its line (from 1).
    first : bool
        The first token of its line (a statement without ``;`` ends at the line's end).
    kind : {"word", "number", "punct", "other"}
        ``other`` is any single character that is none of the others.

    Examples
    --------
    >>> Token("if", 3, False, "word").upper
    'IF'
    """

    text: str
    line: int
    first: bool
    kind: str

    @property
    def upper(self) -> str:
        """A word in upper case (keywords are case-insensitive); other tokens as written."""
        return self.text.upper() if self.kind == "word" else self.text


_LEXEME = re.compile(
    r"""
    (?P<space>[ \t\r\f\v]+)
  | (?P<newline>\n)
  | (?P<fcl_comment>\(\*.*?\*\))
  | (?P<c_comment>/\*.*?\*/)
  | (?P<open_comment>\(\*|/\*)
  | (?P<line_comment>(?://|\#)[^\n]*)
  | (?P<number>[-+]?(?:\d+(?:\.\d+)?|\.\d+)(?:[eE][-+]?\d+)?(?!\w))
  | (?P<word>[^\W\d]\w*)
  | (?P<punct>:=|\.\.|[():;,|])
  | (?P<other>.)
    """,
    re.VERBOSE | re.DOTALL,
)


def tokenize(text: str, problems: list[tuple[str, str]]) -> list[Token]:
    """The tokens of FCL text, comments skipped; an unclosed comment ends them with a problem.

    Parameters
    ----------
    text : str
        The file's content.
    problems : list of (str, str)
        ``(where, message)`` of an unclosed comment is appended here.

    Returns
    -------
    list of Token
        In order.

    Examples
    --------
    >>> problems = []
    >>> [t.text for t in tokenize("TERM a := (0, 1) (* note *) (1, 0);", problems)]
    ['TERM', 'a', ':=', '(', '0', ',', '1', ')', '(', '1', ',', '0', ')', ';']
    >>> [t.text for t in tokenize("x (* open", problems)]
    ['x']
    >>> problems
    [('line 1', "expected '*)' to close the comment '(*', but found the end")]
    """
    tokens: list[Token] = []
    line, first = 1, True
    position = 0
    while position < len(text):
        match = _LEXEME.match(text, position)
        assert match is not None  # the last alternative matches any character
        kind = match.lastgroup or "other"
        lexeme = match.group()
        position = match.end()
        if kind == "newline":
            line, first = line + 1, True
            continue
        if kind in ("space", "line_comment"):
            continue
        if kind in ("fcl_comment", "c_comment"):
            line += lexeme.count("\n")
            continue
        if kind == "open_comment":
            closing = "*)" if lexeme == "(*" else "*/"
            problems.append(
                (f"line {line}", f"expected '{closing}' to close the comment '{lexeme}', but found the end")
            )
            break
        if first and lexeme == "%":  # a whole-line comment (fuzzylite)
            end = text.find("\n", position)
            position = len(text) if end < 0 else end
            continue
        tokens.append(Token(lexeme, line, first, kind))
        first = False
    return tokens


@dataclass
class Statement:
    """The tokens of one statement (without its ``;``), or of one block header.

    Parameters
    ----------
    tokens : list of Token
        At least one.

    Examples
    --------
    >>> statement = split_statements(tokenize("RANGE := (0 .. 1);", []))[0]
    >>> statement.head, statement.line, statement.text()
    ('RANGE', 1, 'RANGE := ( 0 .. 1 )')
    """

    tokens: list[Token]

    @property
    def line(self) -> int:
        """The line it starts at."""
        return self.tokens[0].line

    @property
    def head(self) -> str:
        """Its first token, a keyword in upper case."""
        return self.tokens[0].upper

    def text(self) -> str:
        """The tokens joined by spaces (for messages).

        Returns
        -------
        str
            The statement as found.
        """
        return " ".join(t.text for t in self.tokens)


def _starts_statement(tokens: Sequence[Token], k: int) -> bool:
    word = tokens[k].upper
    if tokens[k].kind != "word":
        return False
    if word in STATEMENT_WORDS:
        return True
    return word in ("AND", "OR") and k + 1 < len(tokens) and tokens[k + 1].text == ":"


def split_statements(tokens: list[Token]) -> list[Statement]:
    """Split at ``;`` and at line ends (a rule or term goes on unless a statement keyword starts the line).

    A block header is a statement of its own: ``VAR_INPUT x : REAL`` is two statements,
    ``FUZZIFY x TERM ...`` too.

    Parameters
    ----------
    tokens : list of Token
        The file's tokens (:func:`tokenize`).

    Returns
    -------
    list of Statement
        In order.

    Examples
    --------
    >>> text = "VAR_INPUT x : REAL; END_VAR\\nRULE 1 : IF x IS a\\n  THEN y IS b\\nEND_RULEBLOCK"
    >>> [s.text() for s in split_statements(tokenize(text, []))]
    ['VAR_INPUT', 'x : REAL', 'END_VAR', 'RULE 1 : IF x IS a THEN y IS b', 'END_RULEBLOCK']
    """
    out: list[Statement] = []
    current: list[Token] = []
    for k, token in enumerate(tokens):
        if token.text == ";":
            if current:
                out.append(Statement(current))
            current = []
            continue
        if current and token.first:
            continues = current[0].upper in ("RULE", "TERM") and not _starts_statement(tokens, k)
            if not continues:
                out.append(Statement(current))
                current = []
        current.append(token)
    if current:
        out.append(Statement(current))
    split: list[Statement] = []
    for statement in out:
        split.extend(_split_headers(statement.tokens))
    return split


def _split_headers(tokens: list[Token]) -> Iterator[Statement]:
    """``VAR_INPUT x : REAL`` is two statements; ``FUZZIFY x TERM ...`` too."""
    while tokens:
        head = tokens[0].upper if tokens[0].kind == "word" else ""
        if head in ENDS or head in ("VAR_INPUT", "VAR_OUTPUT", "VAR", "OPTION"):
            size = 1
        elif head in ("FUZZIFY", "DEFUZZIFY"):
            size = 2 if len(tokens) > 1 and tokens[1].kind == "word" else 1
        elif head == "RULEBLOCK":
            named = len(tokens) > 1 and tokens[1].kind == "word" and not _starts_statement(tokens, 1)
            size = 2 if named and tokens[1].line == tokens[0].line else 1
        elif head == "FUNCTION_BLOCK":
            size = 1
            while size < len(tokens) and tokens[size].line == tokens[0].line and not _starts_statement(tokens, size):
                size += 1
        else:
            size = len(tokens)
        yield Statement(tokens[:size])
        tokens = tokens[size:]
