"""Goal rules: a small expression language that says when a transition reaches a goal.

A Gymnasium environment has no notion of a goal; its entry in the catalog (or ``--goal`` on the
command line) names one or more goal events, each with a rule over one transition
``state --action--> next_state`` with its ``reward`` and whether the episode ``terminated``::

    terminated and reward > 0                               # FrozenLake: the gift, not a hole
    action == dropoff and terminated                        # Taxi: the delivery
    action == pickup and passenger != 4 and next.passenger == 4   # Taxi: the pickup

The grammar, loosest first::

    rule    := and ("or" and)*
    and     := not ("and" not)*
    not     := "not" not | compare
    compare := value [("==" | "!=" | "<" | "<=" | ">" | ">=") value]
    value   := NUMBER | "-" NUMBER | 'TEXT' | "TEXT" | true | false | NAME | next.NAME | "(" rule ")"

Names: ``reward`` (a number), ``terminated`` (true or false), ``action`` (the action's name), a
state variable of the environment (its value before the step, e.g. ``row``; ``next.row`` after
it); any other bare word must be an action name and stands for that name (``action == pickup``).
A rule is parsed here into a tree of Python closures, never evaluated as Python: nothing but
these names, numbers, names of actions and the operators above can appear in it.
"""

from __future__ import annotations

import operator
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from autocop_cli.errors import AutocopError

# A transition as a rule reads it: (state, action name, reward, next_state, terminated)
Transition = tuple[tuple, str, float, tuple, bool]
Evaluate = Callable[[Transition], Any]

_TOKEN = re.compile(
    r"\s*(?:(?P<number>\d+(?:\.\d*)?|\.\d+)|(?P<text>'[^']*'|\"[^\"]*\")"
    r"|(?P<name>[A-Za-z_][A-Za-z0-9_]*(?:\.[A-Za-z_][A-Za-z0-9_]*)?)"
    r"|(?P<op>==|!=|<=|>=|<|>|\(|\)|-))"
)
_COMPARE = {"==": operator.eq, "!=": operator.ne, "<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge}
_KEYWORDS = {"and", "or", "not", "true", "false"}


@dataclass(frozen=True)
class Rule:
    """A parsed goal rule: ``fires(transition)``; ``needs_outcome`` when it reads the reward or
    the termination (which a transition named by its states alone does not know)."""

    text: str
    fires: Evaluate
    needs_outcome: bool


def parse_rule(text: str, state_names: Sequence[str], actions: Sequence[str], where: str = "goal rule") -> Rule:
    """Parse ``text`` (module docstring) for an environment whose states are tuples named
    ``state_names`` and whose actions are ``actions``; an error names the column."""
    if not isinstance(text, str) or not text.strip():
        raise AutocopError(f"{where}: expected a rule such as 'terminated and reward > 0', got {text!r}")
    tokens = _tokens(text, where)
    parser = _Parser(text, tokens, list(state_names), list(actions), where)
    fires = parser.truth(parser.rule)
    if parser.position < len(tokens):
        parser.fail("expected the end of the rule")
    return Rule(text, fires, parser.needs_outcome)


def _tokens(text: str, where: str) -> list[tuple[str, str, int]]:
    tokens, position = [], 0
    while position < len(text):
        if text[position:].strip() == "":
            break
        match = _TOKEN.match(text, position)
        if match is None:
            column = len(text) - len(text[position:].lstrip()) + 1
            raise AutocopError(f"{where} {text!r}: unexpected character at column {column}")
        kind = match.lastgroup
        tokens.append((kind, match.group(kind), match.start(kind) + 1))
        position = match.end()
    return tokens


class _Parser:
    """Recursive descent over the tokens. Each method returns ``(closure over a transition,
    kind)``, the kind being ``truth``, ``number`` or ``text``, so that a rule that compares a
    name with a number, or joins numbers with ``and``, is refused before it runs."""

    def __init__(self, text: str, tokens: list, state_names: list[str], actions: list[str], where: str) -> None:
        self.text, self.tokens, self.where = text, tokens, where
        self.state_names, self.actions = state_names, actions
        self.position = 0
        self.needs_outcome = False
        self.constants: dict[Evaluate, Any] = {}  # the closures that return a constant, and it

    def constant(self, value: Any, kind: str) -> tuple[Evaluate, str]:
        closure = lambda t: value  # noqa: E731
        self.constants[closure] = value
        return closure, kind

    def fail(self, expected: str, at: int | None = None) -> None:
        at = self.position if at is None else at
        column = self.tokens[at][2] if at < len(self.tokens) else len(self.text) + 1
        raise AutocopError(f"{self.where} {self.text!r}: {expected} at column {column}")

    def peek(self) -> str | None:
        return self.tokens[self.position][1] if self.position < len(self.tokens) else None

    def take(self) -> tuple[str, str, int]:
        if self.position >= len(self.tokens):
            self.fail("expected a value")
        token = self.tokens[self.position]
        self.position += 1
        return token

    def truth(self, parse: Callable[[], tuple[Evaluate, str]]) -> Evaluate:
        at = self.position
        closure, kind = parse()
        if kind != "truth":
            self.fail(f"expected true or false (a comparison, terminated), not a {kind}", at)
        return closure

    def rule(self) -> tuple[Evaluate, str]:
        return self.joined("or", self.conjunction, _any_of)

    def conjunction(self) -> tuple[Evaluate, str]:
        return self.joined("and", self.negation, _all_of)

    def joined(self, word: str, parse: Callable[[], tuple[Evaluate, str]],
               combine: Callable[[list[Evaluate]], Evaluate]) -> tuple[Evaluate, str]:
        """``parse (word parse)*``: one term as it is, several joined by ``combine``."""
        first = self.position
        closure, kind = parse()
        if self.peek() != word:
            return closure, kind
        self.position = first
        terms = [self.truth(parse)]
        while self.peek() == word:
            self.position += 1
            terms.append(self.truth(parse))
        return combine(terms), "truth"

    def negation(self) -> tuple[Evaluate, str]:
        if self.peek() == "not":
            self.position += 1
            inner = self.truth(self.negation)
            return (lambda t: not inner(t)), "truth"
        return self.comparison()

    def comparison(self) -> tuple[Evaluate, str]:
        left, left_kind = self.value()
        op = self.peek()
        if op not in _COMPARE:
            return left, left_kind
        at = self.position
        self.position += 1
        right, right_kind = self.value()
        if left_kind != right_kind or (op not in ("==", "!=") and left_kind != "number"):
            self.fail(f"cannot compare a {left_kind} with a {right_kind} by '{op}'", at)
        compare = _COMPARE[op]
        if right in self.constants:  # the usual case, 'action == pickup': one call a tick
            constant = self.constants[right]
            return (lambda t: compare(left(t), constant)), "truth"
        return (lambda t: compare(left(t), right(t))), "truth"

    def value(self) -> tuple[Evaluate, str]:
        kind, token, _ = self.take()
        if token == "-":
            kind, token, _ = self.take()
            if kind != "number":
                self.fail("expected a number after '-'", self.position - 1)
            token = "-" + token
        if kind == "number":
            return self.constant(float(token), "number")
        if kind == "text":
            return self.constant(token[1:-1], "text")
        if token == "(":
            inner = self.rule()
            if self.peek() != ")":
                self.fail("expected ')'")
            self.position += 1
            return inner
        if kind == "name":
            return self.name(token)
        self.fail("expected a value", self.position - 1)
        raise AssertionError  # fail raised

    def name(self, token: str) -> tuple[Evaluate, str]:
        at = self.position - 1
        if token in ("true", "false"):
            return self.constant(token == "true", "truth")
        if token in _KEYWORDS:
            self.fail(f"expected a value, not '{token}'", at)
        if token == "action":
            return operator.itemgetter(1), "text"
        if token in ("reward", "terminated"):
            self.needs_outcome = True
            return operator.itemgetter(2 if token == "reward" else 4), "number" if token == "reward" else "truth"
        before, dot, variable = token.partition(".")
        if dot and before == "next" and variable in self.state_names:
            index = self.state_names.index(variable)
            return (lambda t: t[3][index]), "number"
        if not dot and token in self.state_names:
            index = self.state_names.index(token)
            return (lambda t: t[0][index]), "number"
        if not dot and token in self.actions:
            return self.constant(token, "text")
        known = ["reward", "terminated", "action", *self.state_names, *(f"next.{n}" for n in self.state_names)]
        self.fail(f"unknown name '{token}': expected {', '.join(known)} or an action name ({', '.join(self.actions)})", at)
        raise AssertionError  # fail raised


def _any_of(terms: list[Evaluate]) -> Evaluate:
    def any_of(t: Transition) -> bool:  # a loop, not any(generator): this runs every tick
        for term in terms:
            if term(t):
                return True
        return False

    return any_of


def _all_of(terms: list[Evaluate]) -> Evaluate:
    def all_of(t: Transition) -> bool:
        for term in terms:
            if not term(t):
                return False
        return True

    return all_of


def parse_goal(text: str) -> tuple[str, str]:
    """``"pickup=action == pickup and next.passenger == 4"`` -> ``("pickup", "action == ...")``
    (a ``--goal`` flag: the event's name, then its rule)."""
    name, equals, rule = text.partition("=")
    name = name.strip()
    if not equals or not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", name) or not rule.strip() or rule.startswith("="):
        raise AutocopError(f"--goal '{text}': expected EVENT=RULE, like 'goal=terminated and reward > 0'")
    return name, rule.strip()
