"""Temporal goals: formulas of linear temporal logic read on the finite run the robot makes.

A command such as "go to the green room but avoid the red room" constrains the *way* to a
goal, which a conjunction of propositions about the last state cannot say. Gopalan et al.
(RSS 2018) labelled such Cleanup World commands with LTL formulas over room propositions;
this module is that fragment -- ``F`` (eventually), ``G`` (always), ``!``, ``&``, ``|`` over
:class:`RoomAtom` -- as a value type:

* parsed from the data's prefix syntax (``& F C G ! R``) or a readable infix one
  (``F green & G !red``) by :func:`parse_formula`, printed back by :meth:`Formula.prefix` and
  :meth:`Formula.readable`, said in words by :func:`say`;
* with finite-trace semantics (LTLf): :func:`holds_on` checks a formula against the run the
  robot made, state by state -- the reference the planner's automaton is tested against;
* with *progression* (:func:`progress`, :func:`accepts_empty`): what remains to be satisfied
  after one state, the construction the planner's automaton states come from.

Today's conjunctive goals are the special case ``F (p & q)``.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from enum import StrEnum
from functools import cached_property

from draggn.constants import Color
from draggn.errors import GoalError
from draggn.world.state import State


class Op(StrEnum):
    """The connectives of the fragment, written as the data writes them."""

    TRUE = "true"
    FALSE = "false"
    ATOM = "atom"
    NOT = "!"
    AND = "&"
    OR = "|"
    EVENTUALLY = "F"
    ALWAYS = "G"


#: the subject of a robot proposition; anything else is a block ("block" before grounding)
ROBOT = "robot"
#: the subject of a block proposition before grounding: "the block" of the command
THE_BLOCK = "block"


@dataclass(frozen=True, order=True)
class RoomAtom:
    """A proposition: the robot (or a block) is inside a room of ``color``.

    ``subject`` is :data:`ROBOT`, :data:`THE_BLOCK` (the block a command speaks of, resolved
    against the world by :func:`draggn.grounding.temporal.bind_formula`), or a block's name.
    """

    color: Color
    subject: str = ROBOT

    @property
    def is_robot(self) -> bool:
        return self.subject == ROBOT

    @property
    def name(self) -> str:
        """The readable form: ``green`` for the robot, ``block:blue`` for a block."""
        return self.color.value if self.is_robot else f"{self.subject}:{self.color.value}"

    @property
    def letter(self) -> str | None:
        """The data's one-letter proposition, where it has one (``C``, ``X``)."""
        return ATOM_LETTER.get(self)

    def __str__(self) -> str:
        return self.name


#: the propositions of the Gopalan et al. data (its README): R, B, C, Y the robot in the red,
#: blue, green, yellow room; X, Z the chair (the world's one block) in the blue, green room
LETTER_ATOM: dict[str, RoomAtom] = {
    "R": RoomAtom(Color.RED),
    "B": RoomAtom(Color.BLUE),
    "C": RoomAtom(Color.GREEN),
    "Y": RoomAtom(Color.YELLOW),
    "X": RoomAtom(Color.BLUE, THE_BLOCK),
    "Z": RoomAtom(Color.GREEN, THE_BLOCK),
}
ATOM_LETTER: dict[RoomAtom, str] = {atom: letter for letter, atom in LETTER_ATOM.items()}

_UNARY = {Op.NOT, Op.EVENTUALLY, Op.ALWAYS}
_BINARY = {Op.AND, Op.OR}


@dataclass(frozen=True)
class Formula:
    """One node of a formula: a constant, an atom, or a connective over ``args``.

    ``&`` and ``|`` are binary as parsed; :func:`simplify` flattens them into sorted,
    duplicate-free n-ary nodes, the normal form progression and equivalence work in.
    """

    op: Op
    args: tuple[Formula, ...] = ()
    atom: RoomAtom | None = None

    def __post_init__(self) -> None:
        if (self.op is Op.ATOM) != (self.atom is not None):
            raise ValueError("an atom node carries exactly its atom")
        arity = len(self.args)
        if self.op in _UNARY and arity != 1:
            raise ValueError(f"{self.op.value} takes one operand, got {arity}")
        if self.op in _BINARY and arity < 2:
            raise ValueError(f"{self.op.value} takes at least two operands, got {arity}")
        if self.op in (Op.TRUE, Op.FALSE, Op.ATOM) and arity:
            raise ValueError(f"{self.op.value} takes no operands")

    @cached_property
    def key(self) -> str:
        """A total order on formulas (their prefix text), for the normal form."""
        return self.prefix()

    def prefix(self) -> str:
        """The data's prefix syntax: ``& F C G ! R`` (atoms by letter where there is one)."""
        if self.op is Op.ATOM:
            assert self.atom is not None
            return self.atom.letter or self.atom.name
        if self.op in (Op.TRUE, Op.FALSE):
            return self.op.value
        if self.op in _UNARY:
            return f"{self.op.value} {self.args[0].prefix()}"
        # an n-ary node prints as nested binary ones: & a & b c
        head, *rest = self.args
        tail = rest[0] if len(rest) == 1 else Formula(self.op, tuple(rest))
        return f"{self.op.value} {head.prefix()} {tail.prefix()}"

    def readable(self) -> str:
        """Infix with the fewest parentheses: ``F green & G !red``, ``F (blue & F green)``."""
        return _readable(self, parent=None)

    def atoms(self) -> frozenset[RoomAtom]:
        if self.atom is not None:
            return frozenset((self.atom,))
        return frozenset().union(*(arg.atoms() for arg in self.args))

    def map_atoms(self, change: Callable[[RoomAtom], RoomAtom]) -> Formula:
        """The same formula with every atom replaced by ``change(atom)``."""
        if self.atom is not None:
            return atom(change(self.atom))
        return Formula(self.op, tuple(arg.map_atoms(change) for arg in self.args))

    def __str__(self) -> str:
        return self.prefix()


TRUE = Formula(Op.TRUE)
FALSE = Formula(Op.FALSE)


def atom(value: RoomAtom) -> Formula:
    return Formula(Op.ATOM, atom=value)


def neg(operand: Formula) -> Formula:
    return Formula(Op.NOT, (operand,))


def eventually(operand: Formula) -> Formula:
    return Formula(Op.EVENTUALLY, (operand,))


def always(operand: Formula) -> Formula:
    return Formula(Op.ALWAYS, (operand,))


def conj(first: Formula, second: Formula) -> Formula:
    return Formula(Op.AND, (first, second))


def disj(first: Formula, second: Formula) -> Formula:
    return Formula(Op.OR, (first, second))


def keeping_out(formula: Formula, colors: Iterable[Color]) -> Formula:
    """``formula`` on a run that never enters a room of any of ``colors``: "put the chair in
    the green room but stay out of the yellow room" is ``F X & G !yellow``."""
    for color in colors:
        formula = conj(formula, always(neg(atom(RoomAtom(color)))))
    return formula


# ---------------------------------------------------------------------------------- parsing

#: readable-form words accepted for the connectives
_WORD_OPS = {
    "not": Op.NOT,
    "and": Op.AND,
    "or": Op.OR,
    "eventually": Op.EVENTUALLY,
    "always": Op.ALWAYS,
    "globally": Op.ALWAYS,
}
_INFIX_TOKEN = re.compile(r"\s*(?:(\()|(\))|(!|&|\|)|([A-Za-z_][A-Za-z0-9_]*(?::[A-Za-z]+)?))")
#: the longest formula text read (the data's longest formula is 11 tokens)
MAX_FORMULA_CHARS = 2000


def parse_formula(text: str) -> Formula:
    """Read a formula in the data's prefix syntax or the readable infix one.

    ``& F C G ! R`` and ``F green & G !red`` are the same formula. Atoms are the data's
    letters (``R B C Y X Z``), colour words for the robot (``green``) and ``subject:colour``
    for a block (``block:blue``). Raises :class:`GoalError` saying what is wrong, and where.
    """
    if not isinstance(text, str) or not text.strip():
        raise GoalError("empty formula; expected e.g. '& F C G ! R' or 'F green & G !red'")
    if len(text) > MAX_FORMULA_CHARS:
        raise GoalError(f"formula of {len(text)} characters; at most {MAX_FORMULA_CHARS}")
    try:
        return _PrefixParser(text).parse()
    except GoalError as prefix_error:
        try:
            return _InfixParser(text).parse()
        except GoalError as infix_error:
            if not any(symbol in text for symbol in "()") and _looks_prefix(text):
                raise prefix_error from None
            raise infix_error from None


def _looks_prefix(text: str) -> bool:
    """Whether ``text`` starts with a binary connective, as only prefix formulas do."""
    first = text.split()[0]
    return first in ("&", "|")


def parse_atom(token: str) -> RoomAtom:
    """One atom: a data letter, a colour word (the robot) or ``subject:colour`` (a block)."""
    if token in LETTER_ATOM:
        return LETTER_ATOM[token]
    subject, _, color_word = token.rpartition(":")
    try:
        color = Color(color_word.lower())
    except ValueError:
        letters = ", ".join(LETTER_ATOM)
        colors = ", ".join(c.value for c in Color)
        raise GoalError(
            f"unknown proposition {token!r}; allowed: the letters {letters}, a room colour "
            f"({colors}) for the robot, or 'block:<colour>' for the block"
        ) from None
    if subject in ("", ROBOT):
        return RoomAtom(color)
    if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", subject):
        raise GoalError(f"proposition {token!r}: {subject!r} is not an object name")
    return RoomAtom(color, subject)


#: the tokens a formula in prefix syntax can start with (besides an atom)
PREFIX_OPERATORS = frozenset({"!", "&", "|", "F", "G"})


def parse_prefix_tokens(tokens: Sequence[str], start: int = 0) -> tuple[Formula, int]:
    """The one prefix formula that starts at ``tokens[start]``, and where it ends: a label
    can hold a formula and more (``Left 2 | F & B F C``)."""
    parser = _PrefixParser(" ".join(tokens[start:]))
    formula = parser.formula()
    return formula, start + parser.position


class _PrefixParser:
    """Polish notation, one token per symbol, as the data writes formulas."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.tokens = text.split()
        self.position = 0

    def parse(self) -> Formula:
        formula = self.formula()
        if self.position != len(self.tokens):
            extra = " ".join(self.tokens[self.position :])
            raise GoalError(
                f"formula {self.text!r} is complete after token {self.position}; "
                f"left over: {extra!r}"
            )
        return formula

    def formula(self) -> Formula:
        if self.position >= len(self.tokens):
            raise GoalError(f"formula {self.text!r} ends early: an operand is missing")
        token = self.tokens[self.position]
        self.position += 1
        op = _symbol_op(token)
        if op in _UNARY:
            return Formula(op, (self.formula(),))
        if op in _BINARY:
            first = self.formula()
            return Formula(op, (first, self.formula()))
        if op in (Op.TRUE, Op.FALSE):
            return TRUE if op is Op.TRUE else FALSE
        return atom(parse_atom(token))


def _symbol_op(token: str) -> Op | None:
    if token in ("!", "&", "|", "F", "G"):
        return Op(token)
    lowered = token.lower()
    if lowered in ("true", "false"):
        return Op(lowered)
    return _WORD_OPS.get(lowered)


class _InfixParser:
    """``or := and ('|' and)*``, ``and := unary ('&' unary)*``, ``unary := (F|G|!) unary |
    '(' or ')' | atom``: unary connectives bind tightest, ``&`` before ``|``."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.tokens = self._tokenize(text)
        self.position = 0

    def _tokenize(self, text: str) -> list[str]:
        tokens, index = [], 0
        while index < len(text):
            if text[index:].strip() == "":
                break
            match = _INFIX_TOKEN.match(text, index)
            if match is None:
                raise GoalError(
                    f"unexpected character {text[index:].lstrip()[0]!r} at position "
                    f"{index + 1} of formula {text!r}"
                )
            tokens.append(match.group(match.lastindex or 0))
            index = match.end()
        return tokens

    def parse(self) -> Formula:
        formula = self.disjunction()
        if self.position != len(self.tokens):
            raise GoalError(
                f"unexpected {self.tokens[self.position]!r} in formula {self.text!r} "
                f"(token {self.position + 1})"
            )
        return formula

    def peek(self) -> Op | str | None:
        if self.position >= len(self.tokens):
            return None
        token = self.tokens[self.position]
        return _symbol_op(token) or token

    def disjunction(self) -> Formula:
        formula = self.conjunction()
        while self.peek() is Op.OR:
            self.position += 1
            formula = disj(formula, self.conjunction())
        return formula

    def conjunction(self) -> Formula:
        formula = self.unary()
        while self.peek() is Op.AND:
            self.position += 1
            formula = conj(formula, self.unary())
        return formula

    def unary(self) -> Formula:
        token = self.peek()
        if token is None:
            raise GoalError(f"formula {self.text!r} ends early: an operand is missing")
        self.position += 1
        if token in _UNARY:
            return Formula(Op(token), (self.unary(),))
        if token in (Op.TRUE, Op.FALSE):
            return TRUE if token is Op.TRUE else FALSE
        if token == "(":
            inner = self.disjunction()
            if self.peek() != ")":
                raise GoalError(f"formula {self.text!r}: a '(' is never closed")
            self.position += 1
            return inner
        if token in (")", Op.AND, Op.OR):
            raise GoalError(
                f"unexpected {self.tokens[self.position - 1]!r} in formula {self.text!r} "
                f"(token {self.position}): an operand is missing"
            )
        return atom(parse_atom(self.tokens[self.position - 1]))


_PRECEDENCE = {Op.OR: 1, Op.AND: 2}


def _readable(formula: Formula, parent: Op | None) -> str:
    if formula.op is Op.ATOM:
        assert formula.atom is not None
        return formula.atom.name
    if formula.op in (Op.TRUE, Op.FALSE):
        return formula.op.value
    if formula.op in _UNARY:
        inner = _readable(formula.args[0], formula.op)
        separator = "" if formula.op is Op.NOT and formula.args[0].op is Op.ATOM else " "
        return f"{formula.op.value}{separator}{inner}"
    joined = f" {formula.op.value} ".join(_readable(arg, formula.op) for arg in formula.args)
    needs_parentheses = parent in _UNARY or (
        parent in _PRECEDENCE and _PRECEDENCE[parent] > _PRECEDENCE[formula.op]
    )
    return f"({joined})" if needs_parentheses else joined


# -------------------------------------------------------------------------------- semantics


def holds_on(formula: Formula, trace: Sequence[frozenset[RoomAtom]]) -> bool:
    """Whether ``formula`` holds on a finite, non-empty run (LTLf, read at its first state).

    ``trace[i]`` is the set of atoms true in the ``i``-th state. ``F p`` holds when ``p`` holds
    at some state from here to the end, ``G p`` when at every one. This direct recursion is
    the reference that progression (and the planner built on it) is tested against.
    """
    if not trace:
        raise ValueError("a run has at least its start state")
    return _holds_at(formula, trace, 0)


def _holds_at(formula: Formula, trace: Sequence[frozenset[RoomAtom]], i: int) -> bool:
    op = formula.op
    if op is Op.TRUE:
        return True
    if op is Op.FALSE:
        return False
    if op is Op.ATOM:
        return formula.atom in trace[i]
    if op is Op.NOT:
        return not _holds_at(formula.args[0], trace, i)
    if op is Op.AND:
        return all(_holds_at(arg, trace, i) for arg in formula.args)
    if op is Op.OR:
        return any(_holds_at(arg, trace, i) for arg in formula.args)
    later = range(i, len(trace))
    if op is Op.EVENTUALLY:
        return any(_holds_at(formula.args[0], trace, j) for j in later)
    return all(_holds_at(formula.args[0], trace, j) for j in later)


def simplify(formula: Formula) -> Formula:
    """The normal form: constants folded, ``!`` pushed to atoms, ``&``/``|`` flattened,
    sorted and without repeats. Equal normal forms mean equal formulas (not conversely)."""
    op = formula.op
    if op in (Op.TRUE, Op.FALSE, Op.ATOM):
        return formula
    if op is Op.NOT:
        return _negate(simplify(formula.args[0]))
    if op is Op.AND:
        return make_and(simplify(arg) for arg in formula.args)
    if op is Op.OR:
        return make_or(simplify(arg) for arg in formula.args)
    inner = simplify(formula.args[0])
    if inner.op in (Op.TRUE, Op.FALSE) or inner.op is op:
        return inner  # F true = true, F F p = F p, G G p = G p
    return Formula(op, (inner,))


def _negate(formula: Formula) -> Formula:
    """``!formula`` in negation normal form (``formula`` already simplified).

    On finite traces ``!F p = G !p`` and ``!G p = F !p``, since both read the same suffixes.
    """
    op = formula.op
    if op is Op.TRUE:
        return FALSE
    if op is Op.FALSE:
        return TRUE
    if op is Op.ATOM:
        return neg(formula)
    if op is Op.NOT:
        return formula.args[0]
    if op is Op.AND:
        return make_or(_negate(arg) for arg in formula.args)
    if op is Op.OR:
        return make_and(_negate(arg) for arg in formula.args)
    dual = Op.ALWAYS if op is Op.EVENTUALLY else Op.EVENTUALLY
    return simplify(Formula(dual, (_negate(formula.args[0]),)))


def make_and(parts: Iterable[Formula]) -> Formula:
    """A conjunction in normal form (parts already simplified)."""
    return _junction(Op.AND, parts, unit=TRUE, zero=FALSE)


def make_or(parts: Iterable[Formula]) -> Formula:
    """A disjunction in normal form (parts already simplified)."""
    return _junction(Op.OR, parts, unit=FALSE, zero=TRUE)


def _junction(op: Op, parts: Iterable[Formula], *, unit: Formula, zero: Formula) -> Formula:
    flat: dict[str, Formula] = {}
    for part in parts:
        for piece in part.args if part.op is op else (part,):
            if piece.op is zero.op:
                return zero
            if piece.op is not unit.op:
                flat.setdefault(piece.key, piece)
    if not flat:
        return unit
    if len(flat) == 1:
        return next(iter(flat.values()))
    return Formula(op, tuple(flat[key] for key in sorted(flat)))


def progress(formula: Formula, true_atoms: frozenset[RoomAtom]) -> Formula:
    """What must hold on the rest of the run after a state where exactly ``true_atoms`` hold.

    ``formula`` holds on ``s0 s1 ... sn`` iff ``progress(formula, s0)`` holds on ``s1 ... sn``
    (read on the empty run by :func:`accepts_empty` when ``s0`` was the last state). The
    result is in normal form, so a formula has finitely many progressions: they are the
    states of its automaton.
    """
    op = formula.op
    if op in (Op.TRUE, Op.FALSE):
        return formula
    if op is Op.ATOM:
        return TRUE if formula.atom in true_atoms else FALSE
    if op is Op.NOT:
        return _negate(progress(formula.args[0], true_atoms))
    if op is Op.AND:
        return make_and(progress(arg, true_atoms) for arg in formula.args)
    if op is Op.OR:
        return make_or(progress(arg, true_atoms) for arg in formula.args)
    now = progress(formula.args[0], true_atoms)
    if op is Op.EVENTUALLY:
        return make_or((now, formula))
    return make_and((now, formula))


def accepts_empty(formula: Formula) -> bool:
    """Whether what remains is met by a run that has ended: obligations to reach something
    (``F``) are not, and constraints (``G``) are, as nothing more can break them."""
    op = formula.op
    if op is Op.TRUE:
        return True
    if op in (Op.FALSE, Op.ATOM, Op.EVENTUALLY):
        return False
    if op is Op.NOT:
        return not accepts_empty(formula.args[0])
    if op is Op.AND:
        return all(accepts_empty(arg) for arg in formula.args)
    if op is Op.OR:
        return any(accepts_empty(arg) for arg in formula.args)
    return True


def holds_by_progression(formula: Formula, trace: Sequence[frozenset[RoomAtom]]) -> bool:
    """:func:`holds_on` computed by progressing through the run (what the planner does)."""
    if not trace:
        raise ValueError("a run has at least its start state")
    remaining = simplify(formula)
    for true_atoms in trace:
        remaining = progress(remaining, true_atoms)
    return accepts_empty(remaining)


def valuations(atoms: Iterable[RoomAtom]) -> list[frozenset[RoomAtom]]:
    """Every set of ``atoms`` a state can make true: each subject (the robot, a block) is in
    at most one room, so at most one of its colours holds (rooms do not overlap)."""
    by_subject: dict[str, list[RoomAtom]] = {}
    for item in sorted(set(atoms)):
        by_subject.setdefault(item.subject, []).append(item)
    result: list[frozenset[RoomAtom]] = [frozenset()]
    for choices in by_subject.values():
        result = [chosen | {pick} for chosen in result for pick in choices] + result
    return result


def equivalent(first: Formula, second: Formula) -> bool:
    """Whether two formulas hold on exactly the same runs (of states rooms can make).

    Explores the product of their progressions over every valuation of their atoms: a pair
    reached where one accepts the ended run and the other does not is a run that tells them
    apart. ``& F C G ! R`` and ``& G ! R F C`` are equivalent; ``F & B F C`` and
    ``F & C F B`` are not.
    """
    letters = valuations(first.atoms() | second.atoms())
    start = (simplify(first), simplify(second))
    seen: set[tuple[str, str]] = set()
    frontier = [start]
    while frontier:
        one, other = frontier.pop()
        for letter in letters:
            pair = (progress(one, letter), progress(other, letter))
            key = (pair[0].key, pair[1].key)
            if key in seen:
                continue
            if accepts_empty(pair[0]) != accepts_empty(pair[1]):
                return False
            seen.add(key)
            frontier.append(pair)
    return True


# ----------------------------------------------------------------------------------- words


def say(formula: Formula) -> str:
    """The formula in words, as the robot reports what it understood.

    ``& F C G ! R`` -> "reach the green room, never entering the red room";
    ``F & B F C`` -> "reach the blue room, then the green room".
    """
    return _say(formula)


def _room(item: RoomAtom) -> str:
    return f"the {item.color.value} room"


def _whose(item: RoomAtom) -> str:
    return "the block" if item.subject == THE_BLOCK else item.subject


def _say_reach(target: Formula) -> str | None:
    """Words for what ``F target`` asks, when ``target`` is a plain place (or a choice)."""
    if target.op is Op.ATOM:
        assert target.atom is not None
        if target.atom.is_robot:
            return f"reach {_room(target.atom)}"
        return f"get {_whose(target.atom)} into {_room(target.atom)}"
    if target.op is Op.OR and all(arg.op is Op.ATOM for arg in target.args):
        atoms = [arg.atom for arg in target.args if arg.atom is not None]
        if all(item.is_robot for item in atoms):
            colors = " or the ".join(item.color.value for item in atoms)
            return f"reach the {colors} room"
    return None


def _say(formula: Formula) -> str:
    op = formula.op
    if op in (Op.TRUE, Op.FALSE):
        return "anything" if op is Op.TRUE else "nothing (impossible)"
    if op is Op.ATOM:
        assert formula.atom is not None
        subject = "be" if formula.atom.is_robot else f"have {_whose(formula.atom)}"
        return f"{subject} in {_room(formula.atom)} now"
    if op is Op.EVENTUALLY:
        return _say_eventually(formula.args[0])
    if op is Op.ALWAYS:
        return _say_always(formula.args[0]).replace("never entering", "never enter")
    if op is Op.NOT:
        return f"not ({_say(formula.args[0])})"
    members = _flattened(formula)
    if op is Op.AND:
        goals = [_say(arg) for arg in members if arg.op is not Op.ALWAYS]
        constraints = [_say_always(arg.args[0]) for arg in members if arg.op is Op.ALWAYS]
        if not goals:
            return " and ".join(c.replace("never entering", "never enter") for c in constraints)
        return ", ".join([" and ".join(goals), " and ".join(constraints)] if constraints else goals)
    return "either " + ", or ".join(_say(arg) for arg in members)


def _flattened(formula: Formula) -> list[Formula]:
    """The members of nested ``&`` (or ``|``) nodes, in their written order."""
    members: list[Formula] = []
    for arg in formula.args:
        members += _flattened(arg) if arg.op is formula.op else [arg]
    return members


def _say_eventually(target: Formula) -> str:
    plain = _say_reach(target)
    if plain is not None:
        return plain
    if target.op is Op.AND and len(target.args) == 2:
        now, later = sorted(target.args, key=lambda arg: arg.op is Op.EVENTUALLY)
        first = _say_reach(now)
        if later.op is Op.EVENTUALLY and first is not None:
            return f"{first}, then {_then(later.args[0])}"
        if first is not None and (second := _say_reach(later)) is not None:
            return f"{first} and {second.removeprefix('reach ')} at once"
    return f"eventually ({_say(target)})"


def _then(target: Formula) -> str:
    words = _say_eventually(target)
    return words.removeprefix("reach ")


def _say_always(target: Formula) -> str:
    """Words for ``G target`` as a constraint on the way (the caller joins it to a goal)."""
    if target.op is Op.NOT and target.args[0].op is Op.ATOM:
        inner = target.args[0].atom
        assert inner is not None
        if inner.is_robot:
            return f"never entering {_room(inner)}"
        return f"never letting {_whose(inner)} into {_room(inner)}"
    if target.op is Op.ATOM and target.atom is not None and target.atom.is_robot:
        return f"staying in {_room(target.atom)} throughout"
    return f"always ({_say(target)})"


# ------------------------------------------------------------------------------ world runs


def atom_holds(item: RoomAtom, state: State) -> bool:
    """Whether the robot (or the named block) stands strictly inside a room of the atom's
    colour: a doorway belongs to no room, as for the goal propositions ``agentInRoom``."""
    if item.subject == THE_BLOCK:
        raise GoalError("bind the formula to a world before reading it on a run ('block')")
    x, y = state.agent.cell if item.is_robot else state.block(item.subject).cell
    room = state.layout.room_at(x, y)
    return room is not None and room.color is item.color


def true_atoms(state: State, atoms: Iterable[RoomAtom]) -> frozenset[RoomAtom]:
    """Which of ``atoms`` hold in ``state``."""
    return frozenset(item for item in atoms if atom_holds(item, state))


def holds_on_run(formula: Formula, states: Sequence[State]) -> bool:
    """Whether a bound formula held on the run through ``states`` (start state first)."""
    atoms = formula.atoms()
    return holds_on(formula, [true_atoms(state, atoms) for state in states])
