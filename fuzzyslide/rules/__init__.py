"""Rules, rule statements and rule tables.

A rule is an antecedent expression (propositions joined by ``and``, ``or`` and
``not``), one or more consequents and a weight.  Rules can be written as
statements::

    >>> from fuzzyslide.rules import Rule
    >>> rule = Rule.parse("if s is NB and ds is not PS then u is NM with 0.5")
    >>> str(rule)
    'if s is NB and ds is not PS then u is NM with 0.5'

or built from :class:`Proposition` objects with ``&``, ``|`` and ``~``.

A :class:`RuleTable` is the matrix form used for fuzzy PD and sliding-mode
controllers: one output label per (row term, column term) cell.
:func:`skew_symmetric_table` generates the paper's Table 1 from a profile.
"""

from .expressions import Connective, Expression, Negation, Proposition
from .expressions import propositions as propositions
from .problems import MAX_REPORTED_PROBLEMS as MAX_REPORTED_PROBLEMS
from .problems import collapse_similar as collapse_similar
from .problems import locate_build_problems as locate_build_problems
from .problems import merge_repeated as merge_repeated
from .problems import rule_problems as rule_problems
from .rule import MAX_RULE_NESTING as MAX_RULE_NESTING
from .rule import STATEMENT_WORD_RULE as STATEMENT_WORD_RULE
from .rule import Rule, RuleSyntaxError
from .rule import statement_word_problem as statement_word_problem
from .table import RuleTable, skew_symmetric_table

# The file readers import the helpers above from here, as before; they are documented in their modules.
__all__ = [
    "Connective",
    "Expression",
    "Negation",
    "Proposition",
    "Rule",
    "RuleSyntaxError",
    "RuleTable",
    "skew_symmetric_table",
]
