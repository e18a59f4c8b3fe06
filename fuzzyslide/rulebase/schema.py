"""The native TOML format's schema: its keys, and the checks that report every problem with its key path.

:class:`Checker` collects ``(key path, message)`` problems while the stages of
:func:`~fuzzyslide.rulebase.loads` read the parsed TOML, so that every problem of a file is
reported at once (:class:`~fuzzyslide.errors.RuleBaseError`).
"""

from __future__ import annotations

from typing import Any, get_args

from ..variable import OutOfRange

__all__ = ["OPERATOR_KEYS", "POLICIES", "SCHEMA_VERSION", "TOP_KEYS", "Checker", "type_name"]

SCHEMA_VERSION = 1
OPERATOR_KEYS = ("conjunction", "disjunction", "implication", "aggregation", "defuzzifier", "integration")
POLICIES: tuple[str, ...] = get_args(OutOfRange)
TOP_KEYS = {"schema_version", "name", "description", "operators", "inputs", "outputs", "tables", "rules"}


def type_name(value: object) -> str:
    """The TOML type of a parsed value, for messages.

    Parameters
    ----------
    value : object
        A value :mod:`tomllib` returned.

    Returns
    -------
    str
        ``"a string"``, ``"an integer"``, ``"a number"``, ``"a boolean"``, ``"an array"``,
        ``"a table"``, or the Python type's name (a date, ...).

    Examples
    --------
    >>> type_name([1, 2]), type_name(True), type_name(1.5)
    ('an array', 'a boolean', 'a number')
    """
    return {
        str: "a string",
        int: "an integer",
        float: "a number",
        bool: "a boolean",
        list: "an array",
        dict: "a table",
    }.get(type(value), type(value).__name__)


class Checker:
    """Collects problems while turning parsed TOML into a system.

    Parameters
    ----------
    source : str
        The file's name (for the error).

    Attributes
    ----------
    problems : list of (str, str)
        ``(key path, message)`` of every problem found.
    inputs, outputs : dict of str to (tuple of str or None)
        The variables by name: their term names, or None if those are unknown (a broken term).
    defined : dict of str to str
        The key path of each variable name.
    all_named : bool
        False if some variable's name could not be read (a name not found may be its).

    Examples
    --------
    >>> checker = Checker("dimmer.toml")
    >>> checker.get({"name": 3}, "name", "inputs[0]", str) is None
    True
    >>> checker.number_pair({"range": [0, 1, 2]}, "range", "inputs[0]") is None
    True
    >>> for where, message in checker.problems:
    ...     print(where, message)
    inputs[0].name expected a string, but found an integer 3
    inputs[0].range expected [low, high] (two numbers), but found [0, 1, 2]
    """

    def __init__(self, source: str) -> None:
        self.source = source
        self.problems: list[tuple[str, str]] = []
        self.inputs: dict[str, tuple[str, ...] | None] = {}
        self.outputs: dict[str, tuple[str, ...] | None] = {}
        self.defined: dict[str, str] = {}
        self.all_named = True

    def problem(self, where: str, message: str) -> None:
        """Report a problem.

        Parameters
        ----------
        where : str
            Its key path (``inputs[0].range``); ``""`` for the file as a whole.
        message : str
            What is wrong.
        """
        self.problems.append((where, message))

    def get(
        self,
        table: dict[str, Any],
        key: str,
        where: str,
        kind: type | tuple[type, ...],
        *,
        required: bool = True,
        default: Any = None,
    ) -> Any:
        """``table[key]`` if it is of the type ``kind``; else ``default``, with the problem reported.

        Parameters
        ----------
        table : dict
            A parsed TOML table.
        key : str
            The key.
        where : str
            The table's key path.
        kind : type or tuple of types
            What the value must be (a boolean is not taken for a number).
        required : bool, default True
            Report a missing key; keyword-only.
        default : object, default None
            What a missing or wrong value gives; keyword-only.

        Returns
        -------
        object
            The value, or ``default``.
        """
        path = f"{where}.{key}" if where else key
        if key not in table:
            if required:
                self.problem(path, f"missing key '{key}'")
            return default
        value = table[key]
        kinds = kind if isinstance(kind, tuple) else (kind,)
        if (isinstance(value, bool) and bool not in kinds) or not isinstance(value, kinds):
            expected = " or ".join(type_name(k()) if k is not type(None) else "nothing" for k in kinds)
            self.problem(path, f"expected {expected}, but found {type_name(value)} {value!r}")
            return default
        return value

    def number_pair(self, table: dict[str, Any], key: str, where: str) -> tuple[float, float] | None:
        """``table[key]`` as two numbers ``[low, high]``, or None with the problem reported.

        Parameters
        ----------
        table : dict
            A parsed TOML table.
        key : str
            The key (required).
        where : str
            The table's key path.

        Returns
        -------
        (float, float) or None
            The two numbers as floats.
        """
        value = self.get(table, key, where, list)
        if value is None:
            return None
        if len(value) != 2 or not all(isinstance(v, int | float) and not isinstance(v, bool) for v in value):
            self.problem(f"{where}.{key}", f"expected [low, high] (two numbers), but found {value!r}")
            return None
        return float(value[0]), float(value[1])

    def register(self, name: Any, where: str, terms: tuple[str, ...] | None, *, output: bool) -> None:
        """Make a variable known by name to the checks of tables and rules.

        Parameters
        ----------
        name : object
            The variable's name as read (not a string: names are then not all known).
        where : str
            The variable's key path.
        terms : tuple of str or None
            Its term names; None if they are unknown (its problem is reported).
        output : bool
            An output variable; keyword-only.
        """
        if not isinstance(name, str):
            self.all_named = False  # a rule naming it cannot be told from a typo: such checks are skipped
            return
        first = self.defined.get(name)
        if first is not None:
            self.problem(f"{where}.name", f"variable name '{name}' is used more than once (also {first})")
            return
        self.defined[name] = where
        (self.outputs if output else self.inputs)[name] = terms
