"""A generator of annotated instructions, composed freely from clauses, conditions and connectives.

An instruction is built as a list of items: plain strings, and :class:`Piece`
objects that are a task's lexical unit or one of its arguments. Character
offsets are counted while the items are joined, so every span is exact by
construction (no string is searched afterwards). Each task records the
structure it was composed for (which conditional a dependent belongs to,
which conditional a restatement merges into); an example is kept only if
:func:`decomplex_bt.graph.build_graph` yields that same structure from the
labels and the validator finds no problem, so the labels follow CONTRACT §1b.

Run ``python -m decomplex_bt.corpus.generator [N]`` to print N samples.
"""

from __future__ import annotations

import random
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from spacy.tokens import Doc

from decomplex_bt.corpus import Example
from decomplex_bt.corpus import vocabulary as V
from decomplex_bt.corpus.gold import gold_graph
from decomplex_bt.corpus.language import load_nlp, parse, sentence_index
from decomplex_bt.corpus.validate import validate_example
from decomplex_bt.interpretation import Argument, ControlFlowGraph, GraphNode, Span, Task

SEED = 20261213


@dataclass(eq=False)
class TaskSpec:
    """A task being composed: its labels and the graph structure it is meant to have."""

    type: str
    dependency: str = "sequential"
    host: "TaskSpec | None" = None  # the conditional a dependent task belongs to
    merges_into: "TaskSpec | None" = None  # the conditional a restatement folds into


@dataclass(eq=False)
class Piece:
    """A span of the instruction that belongs to a task: its lexical unit (role None) or an argument."""

    text: str
    task: TaskSpec
    role: str | None = None
    antecedent: "Piece | None" = None


@dataclass(eq=False)
class Mention:
    """Something named in the instruction that a later pronoun ("it", "them", "one", "there") can refer to."""

    thing: V.Thing
    piece: Piece
    indefinite: bool = False


Item = str | Piece
_ATTACHED = (",", ".", ";", "?", "!", "'s", "n't", "'ve", "'d", "'m", "'re", "'ll")
_SENTENCE_END = (".", "?", "!")


@dataclass
class Clause:
    """Items of one clause plus what it names (for later co-reference)."""

    items: list[Item]
    theme: Mention | None = None
    place: Mention | None = None

    @property
    def task(self) -> TaskSpec:
        """The task whose lexical unit this clause holds."""
        return next(p.task for p in self.items if isinstance(p, Piece) and p.role is None)


@dataclass
class Wrapper:
    """A politeness frame around an imperative: words before, verb form, sentence end."""

    before: tuple[str, ...]
    form: str = "base"
    end: str = "."
    after: tuple[str, ...] = ()


WRAPPERS: tuple[tuple[Wrapper, int], ...] = (
    (Wrapper(()), 30),
    (Wrapper(("please",)), 8),
    (Wrapper(("could", "you"), end="?"), 6),
    (Wrapper(("can", "you"), end="?"), 5),
    (Wrapper(("would", "you"), end="?"), 2),
    (Wrapper(("could", "you", "please"), end="?"), 3),
    (Wrapper(("can", "you", "please"), end="?"), 2),
    (Wrapper(("I'd", "like", "you", "to")), 3),
    (Wrapper(("I", "need", "you", "to")), 3),
    (Wrapper(("I", "want", "you", "to")), 2),
    (Wrapper(("would", "you", "mind"), form="ing", end="?"), 3),
    (Wrapper(("do", "me", "a", "favour", "and")), 1),
    (Wrapper(("hey", "robot", ",")), 2),
    (Wrapper(("robot", ",")), 1),
    (Wrapper(("I'd", "be", "grateful", "if", "you", "could")), 1),
    (Wrapper((), after=(",", "please")), 3),
    (Wrapper(("go", "ahead", "and")), 1),
    (Wrapper(("be", "a", "dear", "and")), 1),
    (Wrapper(("when", "you", "have", "a", "moment", ",")), 1),
)

SEQ_JOINS: tuple[tuple[tuple[str, ...], int], ...] = (
    (("and",), 10),
    (("then",), 3),
    (("and", "then"), 6),
    ((",", "then"), 4),
    ((",",), 3),
    ((",", "and"), 3),
    ((",", "and", "after", "that", ","), 1),
    (("and", "afterwards"), 1),
    ((".",), 6),
    ((".", "then"), 4),
    ((".", "after", "that", ","), 3),
    ((".", "once", "you've", "done", "that", ","), 2),
    ((".", "next", ","), 1),
    ((".", "also", ","), 2),
    ((".", "and", "then"), 1),
    ((".", "when", "you're", "done", ","), 1),
    ((";", "then"), 1),
)


class Composer:
    """Draws words and builds clauses from one random generator (so a seed fixes the corpus)."""

    def __init__(self, rng: random.Random) -> None:
        self.rng = rng
        #: whether a politeness frame may open the next clause (not after "..., and then")
        self.frames_allowed = True

    # ------------------------------------------------------------------ choices
    def chance(self, p: float) -> bool:
        return self.rng.random() < p

    def pick(self, options: Sequence):
        return self.rng.choice(list(options))

    def weighted(self, options: Sequence[tuple[object, int]]):
        return self.rng.choices([o for o, _ in options], weights=[w for _, w in options])[0]

    # ---------------------------------------------------------------- phrases
    def noun_phrase(self, thing: V.Thing, indefinite: bool | None = None, avoid: Sequence[str] = ()) -> tuple[str, bool]:
        """'the red mug', 'a pen', 'some milk', "Anna's phone": the text and whether it is indefinite."""
        adjectives = [a for a in thing.adjectives if a not in avoid]
        adjective = self.pick(adjectives) + " " if adjectives and self.chance(0.3) else ""
        if indefinite is None:
            indefinite = thing in V.OBJECTS and self.chance(0.25)
        if indefinite:
            if thing.mass or thing.plural:
                det = "some" if not thing.plural or self.chance(0.8) else "two"
            else:
                det = "an" if (adjective or thing.noun)[0] in "aeiou" else "a"
        elif self.chance(0.18):
            det = self.pick(V.POSSESSORS)
        else:
            det = "the"
        return f"{det} {adjective}{thing.noun}", indefinite

    def place_phrase(self, place: V.Thing, prep: str | None = None) -> str:
        """'on the desk', 'in the top drawer', "in Tom's bedroom"."""
        adjective = self.pick(place.adjectives) + " " if place.adjectives and self.chance(0.25) else ""
        personal = place.noun.endswith(("bedroom", "desk", "room", "office", "study", "wardrobe", "bed", "drawer"))
        det = self.pick(("my", "Anna's", "Tom's", "our")) if personal and self.chance(0.15) else "the"
        return f"{prep or place.prep} {det} {adjective}{place.noun}"

    def any_place(self) -> V.Thing:
        return self.pick(self.weighted(((V.SURFACES, 5), (V.CONTAINERS, 3), (V.ROOMS, 3))))

    def person(self) -> str:
        return self.pick(V.PEOPLE)

    def new_theme(self, spec: TaskSpec, things: Sequence[V.Thing], indefinite: bool | None = None) -> Mention:
        thing = self.pick(things)
        text, indef = self.noun_phrase(thing, indefinite)
        return Mention(thing, Piece(text, spec, "theme"), indef)

    # ---------------------------------------------------------------- pronouns
    @staticmethod
    def pronoun(m: Mention, spec: TaskSpec, role: str = "theme", one: bool = False, subject: bool = False) -> Piece:
        """A pro-form for ``m`` in ``role`` of ``spec``, resolved to the first mention."""
        if one and m.indefinite and not m.thing.plural and not m.thing.mass:
            word = "one"
        elif subject and m.thing.plural:
            word = "they"
        else:
            word = m.thing.pronoun
        return Piece(word, spec, role, antecedent=m.piece)

    @staticmethod
    def there(m: Mention, spec: TaskSpec, role: str = "location") -> Piece:
        return Piece("there", spec, role, antecedent=m.piece)

    def theme_of(self, spec: TaskSpec, ref: Mention | None, things: Sequence[V.Thing]) -> tuple[Piece, Mention]:
        """The theme piece: a pronoun for ``ref`` if given, else a fresh noun phrase."""
        if ref is not None:
            return self.pronoun(ref, spec), ref
        m = self.new_theme(spec, things)
        return m.piece, m

    @staticmethod
    def lu(spec: TaskSpec, word: str) -> Piece:
        return Piece(word, spec)

    def verb_word(self, v: V.Verb, form: str) -> str:
        return v.ing if form == "ing" else v.base

    # --------------------------------------------------------------- clauses
    def motion(self, spec: TaskSpec, form: str = "base", ref: Mention | None = None) -> Clause:
        spec.type = "motion"
        if self.chance(0.08):
            turn = self.lu(spec, self.verb_word(self.pick((V.verb("turn"), V.verb("go", "going"))), form))
            return Clause([turn, Piece(self.pick(V.DIRECTIONS), spec, "direction")])
        v = self.pick(V.MOTION_VERBS)
        word = self.lu(spec, self.verb_word(v, form))
        if ref is not None and ref.piece.role in ("location", "goal"):
            return Clause([word, *(["back"] if self.chance(0.3) else []), self.there(ref, spec, "goal")])
        if self.chance(0.08):
            come = self.lu(spec, self.verb_word(V.verb("come", "coming"), form))
            return Clause([come, "back", Piece("to me", spec, "goal")])
        room = self.pick(V.ROOMS)
        prep = "out to" if room.prep == "on" and v.base in ("go", "head", "walk") else "to"
        if prep == "to" and self.chance(0.2) and v.base in ("go", "walk", "come", "head", "move"):
            prep = "into"
        goal = Piece(self.place_phrase(room, prep), spec, "goal")
        extra = ["back"] if v.base in ("go", "come", "head") and self.chance(0.15) else []
        return Clause([word, *extra, goal], place=Mention(room, goal))

    def bringing(self, spec: TaskSpec, form: str = "base", ref: Mention | None = None) -> Clause:
        spec.type = "bringing"
        theme, m = self.theme_of(spec, ref, V.OBJECTS)
        # A thing referred back to was found or seen somewhere: no new source for it.
        style = self.pick(("me", "me", "to_person", "for_me", "to_place") + (("from",) if ref is None else ()))
        if style == "me" and ref is None:
            v = self.pick(V.BRINGING_VERBS + (V.verb("hand"), V.verb("pass"), V.verb("give", "giving")))
            ben = Piece(self.pick(("me", "me", "me", self.person())), spec, "beneficiary")
            return Clause([self.lu(spec, self.verb_word(v, form)), ben, theme], theme=m)
        if style in ("me", "to_person"):
            v = self.pick(V.GIVING_VERBS)
            ben = Piece("to " + self.pick(("me", "me", self.person())), spec, "beneficiary")
            over = ["over"] if v.base == "bring" and self.chance(0.2) else []
            return Clause([self.lu(spec, self.verb_word(v, form)), theme, *over, ben], theme=m)
        if style == "for_me":
            v = self.pick(V.BRINGING_VERBS)
            ben = Piece("for " + self.pick(("me", "me", self.person())), spec, "beneficiary")
            return Clause([self.lu(spec, self.verb_word(v, form)), theme, ben], theme=m)
        if style == "from":
            v = self.pick(V.BRINGING_VERBS)
            place = self.pick(V.SURFACES + V.CONTAINERS + V.ROOMS)
            src = Piece(self.place_phrase(place, "from"), spec, "source")
            items: list[Item] = [self.lu(spec, self.verb_word(v, form)), theme, src]
            if self.chance(0.4):
                items.append(Piece("for me", spec, "beneficiary"))
            return Clause(items, theme=m, place=Mention(place, src))
        v = self.pick(V.CARRYING_VERBS)
        place = self.pick(V.ROOMS + V.DESTINATIONS)
        goal = Piece(self.place_phrase(place, "to"), spec, "goal")
        return Clause([self.lu(spec, self.verb_word(v, form)), theme, goal], theme=m, place=Mention(place, goal))

    def taking(self, spec: TaskSpec, form: str = "base", ref: Mention | None = None) -> Clause:
        spec.type = "taking"
        v = self.pick(V.TAKING_VERBS)
        theme, m = self.theme_of(spec, ref, V.OBJECTS)
        word = self.lu(spec, self.verb_word(v, form))
        items: list[Item]
        if v.particle:
            items = [word, theme, v.particle] if ref is not None or self.chance(0.3) else [word, v.particle, theme]
        else:
            items = [word, theme]
        place = None
        if self.chance(0.45 if ref is None else 0.05):
            place_thing = self.pick(V.SURFACES + V.CONTAINERS)
            prep = "from" if place_thing.prep == "in" or self.chance(0.6) else "off"
            if place_thing.prep == "in" and self.chance(0.3):
                prep = "out of"
            src = Piece(self.place_phrase(place_thing, prep), spec, "source")
            items.append(src)
            place = Mention(place_thing, src)
        return Clause(items, theme=m, place=place)

    def placing(self, spec: TaskSpec, form: str = "base", ref: Mention | None = None, goal_ref: Mention | None = None) -> Clause:
        spec.type = "placing"
        v = self.pick(V.PLACING_VERBS)
        theme, m = self.theme_of(spec, ref, V.OBJECTS)
        items: list[Item] = [self.lu(spec, self.verb_word(v, form)), theme]
        if v.base in ("put", "place", "set") and self.chance(0.15):
            items.append("back")
        if goal_ref is not None:
            items.append(self.there(goal_ref, spec, "goal"))
            return Clause(items, theme=m)
        place = self.pick(V.SURFACES + V.CONTAINERS)
        prep = place.prep
        if v.base in ("put", "place", "drop") and self.chance(0.2):
            prep = "into" if place.prep == "in" else "onto"
        goal = Piece(self.place_phrase(place, prep), spec, "goal")
        items.append(goal)
        return Clause(items, theme=m, place=Mention(place, goal))

    def searching(
        self,
        spec: TaskSpec,
        form: str = "base",
        ref: Mention | None = None,
        area: bool | None = None,
        place_ref: Mention | None = None,
        elsewhere: bool = False,
    ) -> Clause:
        """'find the keys', 'look for them in the bedroom', 'search the drawer'.

        ``elsewhere``: the search always names a place (a negative branch that
        searches again must say where).
        """
        spec.type = "searching"
        if area is None:
            area = ref is not None and self.chance(0.35)
        if area:
            v = self.pick(V.AREA_SEARCH_VERBS)
            place = self.pick(V.CONTAINERS + V.ROOMS + V.SURFACES)
            # "look in the drawer" keeps the preposition; "search the drawer" has none.
            text = self.place_phrase(place) if v.particle else self.place_phrase(place)[len(place.prep) + 1 :]
            loc = Piece(text, spec, "location")
            items: list[Item] = [self.lu(spec, self.verb_word(v, form)), loc]
            if v.base == "check" or (v.base == "search" and self.chance(0.3)):
                if ref is not None:
                    items += ["for", self.pronoun(ref, spec)]
            return Clause(items, place=Mention(place, loc))
        v = self.pick(V.SEARCHING_VERBS)
        theme, m = self.theme_of(spec, ref, V.OBJECTS)
        pre = ["try", "to"] if v.base == "find" and form == "base" and self.chance(0.25) else []
        items = [*pre, self.lu(spec, self.verb_word(v, form)), *([v.particle] if v.particle else []), theme]
        place = None
        if place_ref is not None:
            items.append(self.there(place_ref, spec))
        elif elsewhere or self.chance(0.55):
            place_thing = self.any_place()
            loc = Piece(self.place_phrase(place_thing), spec, "location")
            items.append(loc)
            place = Mention(place_thing, loc)
        return Clause(items, theme=m, place=place)

    def switching(self, spec: TaskSpec, form: str = "base", ref: Mention | None = None, state: str | None = None) -> Clause:
        spec.type = "switching"
        if state is None and ref is None and self.chance(0.12):
            theme, m = self.theme_of(spec, None, [a for a in V.APPLIANCES if a.noun in V.STARTABLE])
            v = self.pick(V.START_STOP_VERBS)
            return Clause([self.lu(spec, self.verb_word(v, form)), theme], theme=m)
        theme, m = self.theme_of(spec, ref, V.APPLIANCES)
        v = self.pick(V.SWITCHING_VERBS)
        st = Piece(state or self.pick(("on", "off")), spec, "state")
        word = self.lu(spec, self.verb_word(v, form))
        if ref is not None or self.chance(0.4):
            items: list[Item] = [word, theme, st]
        else:
            items = [word, st, theme]
        return Clause(items, theme=m)

    def opening(self, spec: TaskSpec, form: str = "base", ref: Mention | None = None) -> Clause:
        spec.type = "opening"
        theme, m = self.theme_of(spec, ref, V.OPENABLES)
        items: list[Item] = [self.lu(spec, self.verb_word(V.OPENING_VERBS[0], form)), theme]
        if ref is None and self.chance(0.1):
            items.append(Piece("for " + self.pick(("me", self.person())), spec, "beneficiary"))
        return Clause(items, theme=m)

    def closing(self, spec: TaskSpec, form: str = "base", ref: Mention | None = None) -> Clause:
        spec.type = "closing"
        theme, m = self.theme_of(spec, ref, V.OPENABLES)
        items: list[Item] = [self.lu(spec, self.verb_word(self.pick(V.CLOSING_VERBS), form)), theme]
        if ref is not None and self.chance(0.3):
            items.append("again")
        return Clause(items, theme=m)

    def action(self, spec: TaskSpec, form: str = "base") -> Clause:
        """Any imperative task clause, types drawn with the mix of everyday requests."""
        builder = self.weighted(
            (
                (self.motion, 4),
                (self.bringing, 6),
                (self.taking, 4),
                (self.placing, 4),
                (self.searching, 3),
                (self.switching, 5),
                (self.opening, 3),
                (self.closing, 3),
            )
        )
        return builder(spec, form)

    def action_on(self, spec: TaskSpec, m: Mention, form: str = "base") -> Clause:
        """A task that acts on something named before ("it", "them"), chosen to suit what it is."""
        thing = m.thing
        if thing in V.APPLIANCES:
            return self.switching(spec, form, ref=m)
        if thing in V.OPENABLES and thing not in V.OBJECTS:
            return self.pick((self.opening, self.closing))(spec, form, ref=m)
        return self.weighted(((self.bringing, 6), (self.taking, 2), (self.placing, 3)))(spec, form, ref=m)


# ----------------------------------------------------------------------- conditions
@dataclass
class Condition:
    """A conditional task under construction and what its dependents can refer to."""

    spec: TaskSpec
    kind: str  # "search", "device", "located", "object_state", "openable", "exists"
    theme: Mention
    place: Mention | None = None
    state: str | None = None


def _subject(c: Composer, spec: TaskSpec, thing: V.Thing, ref: Mention | None, indefinite: bool | None = None, subject: bool = True) -> tuple[Piece, Mention]:
    """The theme of a condition: a pronoun for ``ref``, else a noun phrase (no adjective that is a state)."""
    if ref is not None:
        return c.pronoun(ref, spec, subject=subject), ref
    text, indef = c.noun_phrase(thing, indefinite, avoid=thing.states)
    m = Mention(thing, Piece(text, spec, "theme"), indef)
    return m.piece, m


def condition_clause(
    c: Composer,
    spec: TaskSpec,
    kind: str,
    negated: bool,
    ref: Mention | None = None,
    lead: tuple[str, ...] | None = None,
    state: str | None = None,
) -> tuple[list[Item], Condition]:
    """'if you find the keys in the hall', 'if the tv is not on', 'in case there is milk in the fridge'.

    ``state`` asks for a particular state word where the thing has it (so that
    "turn off the tv if it is on" reads sensibly).
    """
    if lead is None:
        lead = c.weighted(((("if",), 12), (("when",), 2), (("in", "case"), 2), (("as", "long", "as"), 1), (("provided",), 1), (("once",), 1)))
        if negated:
            lead = c.weighted(((("if",), 8), (("in", "case"), 1), (("when",), 1)))
    if kind != "search" and lead == ("once",):
        lead = ("if",)
    lead_items = list(lead)
    if kind == "search":
        spec.type = "searching"
        thing = ref.thing if ref else c.pick(V.OBJECTS)
        if ref is not None:
            theme, m = c.pronoun(ref, spec, one=True), ref
        else:
            theme, m = _subject(c, spec, thing, None, subject=False)
        if negated:
            modal = c.pick((("can't",), ("cannot",), ("don't",), ("can", "not"), ("are", "unable", "to"), ("do", "not")))
        else:
            modal = c.pick(((), ("can",), ("can",), ("manage", "to"), ("are", "able", "to")))
        items: list[Item] = [*lead_items, "you", *modal, c.lu(spec, "find"), theme]
        place = None
        if c.chance(0.4):
            pt = c.any_place()
            loc = Piece(c.place_phrase(pt), spec, "location")
            items.append(loc)
            place = Mention(pt, loc)
        return items, Condition(spec, kind, m, place)
    spec.type = "check_state"
    if kind == "device":
        thing = ref.thing if ref else c.pick(V.APPLIANCES)
        theme, m = _subject(c, spec, thing, ref, indefinite=False)
        state = state if state in thing.states else c.pick(thing.states)
        neg = ["not"] if negated and c.chance(0.5) else (["n't"] if negated else [])
        still = ["still"] if not negated and state == "on" and c.chance(0.2) else []
        items = [*lead_items, theme, c.lu(spec, thing.copula), *neg, *still, Piece(state, spec, "state")]
        return items, Condition(spec, kind, m, state=state)
    if kind in ("object_state", "openable"):
        pool = [t for t in (V.OBJECTS if kind == "object_state" else V.OPENABLES) if t.states]
        thing = ref.thing if ref and ref.thing.states else c.pick(pool)
        theme, m = _subject(c, spec, thing, ref if ref and ref.thing is thing else None, indefinite=False)
        state = state if state in thing.states else c.pick(thing.states)
        neg = ["not"] if negated and c.chance(0.5) else (["n't"] if negated else [])
        items = [*lead_items, theme, c.lu(spec, thing.copula), *neg, Piece(state, spec, "state")]
        return items, Condition(spec, kind, m, state=state)
    if kind == "exists":
        thing = c.pick([t for t in V.OBJECTS])
        text, _ = c.noun_phrase(thing, indefinite=True)
        if negated:
            text = text.replace("some ", "any ", 1) if text.startswith("some ") else text
        m = Mention(thing, Piece(text, spec, "theme"), True)
        pt = c.pick(V.CONTAINERS + V.SURFACES)
        loc = Piece(c.place_phrase(pt), spec, "location")
        copula = thing.copula
        neg = ["n't"] if negated else []
        items = [*lead_items, "there", c.lu(spec, copula), *neg, m.piece, loc]
        return items, Condition(spec, kind, m, Mention(pt, loc))
    # located: the thing is on / in a place
    thing = ref.thing if ref else c.pick(V.OBJECTS)
    theme, m = _subject(c, spec, thing, ref, indefinite=False)
    pt = c.any_place()
    loc = Piece(c.place_phrase(pt), spec, "location")
    neg = ["not"] if negated and c.chance(0.5) else (["n't"] if negated else [])
    still = ["still"] if not negated and c.chance(0.1) else []
    items = [*lead_items, theme, c.lu(spec, thing.copula), *neg, *still, loc]
    return items, Condition(spec, kind, m, Mention(pt, loc))


def restatement(c: Composer, spec: TaskSpec, cond: Condition, negated: bool) -> list[Item]:
    """A restated condition that merges into ``cond``: 'if you can't find it there', 'if it is not'."""
    spec.dependency = "conditional"
    spec.merges_into = cond.spec
    spec.type = cond.spec.type
    if cond.spec.type == "searching":
        lead = c.pick((("if",), ("if",), ("in", "case"), ("when",))) if not negated else c.pick((("if",), ("if",), ("in", "case")))
        modal = c.pick((("can't",), ("cannot",), ("don't",), ("do", "not"))) if negated else c.pick(((), ("can",), ("do",)))
        items: list[Item] = [*lead, "you", *modal, c.lu(spec, "find"), c.pronoun(cond.theme, spec, one=True)]
        if cond.place is not None and c.chance(0.6):
            items.append(c.there(cond.place, spec))
        return items
    copula = cond.theme.thing.copula
    pron = c.pronoun(cond.theme, spec, subject=True)
    items = ["if", pron, c.lu(spec, copula)]
    if negated:
        items += c.pick((["not"], ["n't"]))
    if cond.place is not None and c.chance(0.5):
        items.append(c.there(cond.place, spec))
    return items


# ----------------------------------------------------------------------- blocks
QUESTION = "\x00?"
"""Marker put where a question frame ("could you ...") starts: its sentence ends in '?'."""


@dataclass
class Block:
    """A stretch of instruction (one or more sentences, no final punctuation).

    ``lead_ok`` is False where no connective may come before it ("Then, the
    keys might be ..." reads wrong): the block then starts a sentence.
    """

    items: list[Item]
    lead_ok: bool = True


def count_tasks(items: list[Item]) -> int:
    return sum(1 for i in items if isinstance(i, Piece) and i.role is None)


def wrap(
    c: Composer, clause_fn: Callable[[str], Clause], wrappers: Sequence[tuple[Wrapper, int]] = WRAPPERS, allowed: bool | None = None
) -> tuple[list[Item], Clause]:
    """Build a clause inside a politeness frame (the frame fixes the verb form), if frames are allowed here."""
    w = c.weighted(wrappers) if (c.frames_allowed if allowed is None else allowed) else Wrapper(())
    clause = clause_fn(w.form)
    return [*((QUESTION,) if w.end == "?" else ()), *w.before, *clause.items, *w.after], clause


def _follow_up(c: Composer, spec: TaskSpec, previous: Clause | None) -> Callable[[str], Clause]:
    """The next task of a sequence: often it acts on what the previous one named."""
    if previous is not None and previous.task.type in ("taking", "searching") and previous.theme is not None and c.chance(0.55):
        m = previous.theme
        return lambda form: c.weighted(((c.placing, 4), (c.bringing, 3)))(spec, form, ref=m)
    if previous is not None and previous.task.type == "motion" and previous.place is not None and c.chance(0.35):
        pm = previous.place
        return lambda form: c.searching(spec, form, place_ref=pm)
    return lambda form: c.action(spec, form)


def sequence(c: Composer, n: int, opening: bool = True) -> Block:
    """n sequential tasks joined by connectives, chaining references where it reads naturally.

    ``opening``: the sequence starts the instruction (only then may it say "first").
    """
    items: list[Item] = []
    first = opening and n > 1 and c.chance(0.12)
    previous: Clause | None = None
    for i in range(n):
        spec = TaskSpec("motion")
        join: tuple[str, ...] = ()
        if i > 0:
            join = c.weighted(SEQ_JOINS)
            if first and i == 1:
                join = c.pick(((",", "then"), (".", "then"), ("and", "then"), (",", "and", "then")))
            elif i == n - 1 and n > 2 and join[0] == "." and c.chance(0.3):
                join = (".", "finally", ",")
            items.extend(join)
        build = _follow_up(c, spec, previous)
        if first and i == 0:
            clause = build("base")
            items += ["first", *clause.items]
        elif i == 0 or join == (".",):
            part, clause = wrap(c, build, allowed=None if i == 0 else True)
            items.extend(part)
        else:
            clause = build("base")
            items += [*(["please"] if c.chance(0.06) else []), *clause.items]
        previous = clause
    return Block(items)


def dependents(c: Composer, cond: Condition, positive: bool, n: int, start: int = 0) -> list[Item]:
    """n dependent tasks of one branch, the first usually acting on the condition's thing."""
    items: list[Item] = []
    for i in range(start, start + n):
        spec = TaskSpec("motion", "dependent_positive" if positive else "dependent_negative", host=cond.spec)
        if i > start:
            items.extend(c.weighted(((("and",), 5), (("and", "then"), 3), ((",", "then"), 2), (("then",), 1))))
        items.extend(_branch_clause(c, spec, cond, positive, i).items)
    return items


def _branch_clause(c: Composer, spec: TaskSpec, cond: Condition, positive: bool, i: int) -> Clause:
    """A task that suits its branch: bring what was found, search elsewhere, switch off what is on."""
    m = cond.theme
    if i > 0 or c.chance(0.1):
        return c.action(spec, "base")
    if cond.kind == "search":
        if positive:
            return c.action_on(spec, m)
        if c.chance(0.25):
            return c.bringing(spec)
        return c.searching(spec, ref=m if c.chance(0.7) else None, area=c.chance(0.4), elsewhere=True)
    if cond.kind == "device" and c.chance(0.75):
        opposite = {"on": "off", "off": "on"}[cond.state or "on"]
        return c.switching(spec, ref=m, state=opposite if positive else cond.state)
    if cond.kind == "openable":
        if positive == (cond.state == "open"):
            return c.closing(spec, ref=m)
        return c.opening(spec, ref=m)
    if cond.kind in ("located", "exists", "object_state") and positive:
        return c.action_on(spec, m)
    if cond.kind == "located":
        return c.searching(spec, ref=m, area=c.chance(0.4), elsewhere=True)
    return c.action(spec)


NEG_INTROS: tuple[tuple[tuple[str, ...], int], ...] = (
    ((",", "otherwise"), 5),
    ((";", "otherwise"), 3),
    ((".", "otherwise", ","), 4),
    ((",", "if", "not", ","), 3),
    ((".", "if", "not", ","), 4),
    ((";", "if", "not", ","), 2),
    ((",", "or", "else"), 1),
    ((".", "else"), 1),
    ((",", "else"), 1),
    ((".", "if", "that", "does", "not", "work", ","), 1),
    ((".", "failing", "that", ","), 1),
)
"""Bare ways into the negative branch; they carry no task (CONTRACT §1b)."""

POS_INTROS: tuple[tuple[tuple[str, ...], int], ...] = (
    ((".", "if", "so", ","), 4),
    ((";", "if", "so", ","), 2),
    ((",", "and", "if", "so", ","), 1),
    ((".", "if", "yes", ","), 1),
    ((".", "in", "that", "case", ","), 1),
)
"""Bare ways into the positive branch after a check."""

SEARCH_POS_INTROS: tuple[tuple[tuple[str, ...], int], ...] = (
    ((".", "if", "you", "do", ","), 3),
    ((";", "if", "you", "do", ","), 1),
    ((".", "if", "you", "succeed", ","), 1),
    ((",", "and", "if", "you", "do", ","), 1),
)
"""Bare ways into the positive branch after a search ("if you do" restates no task)."""


def conditional_block(c: Composer, max_tasks: int) -> Block:
    """One condition with its branches, in one of the arrangements people use."""
    kind = c.weighted((("search", 6), ("device", 3), ("located", 3), ("object_state", 2), ("openable", 2), ("exists", 1)))
    arrangement = c.weighted(
        (
            (arrange_cond_first, 6),
            (arrange_dep_first, 5),
            (arrange_lead_in, 4 if kind != "exists" else 0),
            (arrange_hedge, 3 if kind in ("located", "device", "object_state", "openable") else 0),
            (arrange_negated_first, 2),
            (arrange_unless, 2 if kind in ("device", "located", "openable", "object_state") else 0),
        )
    )
    budget = max(1, max_tasks - 2)  # the condition, and room for a restatement
    n_pos = 1 if budget < 2 or c.chance(0.7) else 2
    n_neg = 0 if budget - n_pos < 1 else c.weighted(((0, 3), (1, 5), (2, 1 if budget - n_pos >= 2 else 0)))
    return arrangement(c, kind, n_pos, n_neg)


def _negative_tail(c: Composer, cond: Condition, n_neg: int, restate: float = 0.4) -> list[Item]:
    """', otherwise search the drawer' or '. If you can't find it there, ...' (a restatement that merges)."""
    if n_neg == 0:
        return []
    if cond.kind != "exists" and c.chance(restate):
        join = c.pick(((".",), (";",), (",",), (",", "but")))
        items = [*join, *restatement(c, TaskSpec(cond.spec.type, "conditional"), cond, negated=True), ","]
    else:
        intros = NEG_INTROS + (((".", "if", "you", "can't", ","), 1),) if cond.kind == "search" else NEG_INTROS
        items = list(c.weighted(intros))
    return items + dependents(c, cond, positive=False, n=n_neg)


def arrange_cond_first(c: Composer, kind: str, n_pos: int, n_neg: int) -> Block:
    """'If the tv is on, turn it off[, otherwise ...]'."""
    cond_items, cond = condition_clause(c, TaskSpec("searching", "conditional"), kind, negated=False)
    sep = [","] if c.chance(0.8) else []
    please = c.weighted(((["please"], 2), (["then"], 1), ([], 12)))
    return Block([*cond_items, *sep, *please, *dependents(c, cond, True, n_pos), *_negative_tail(c, cond, n_neg)])


def _dependent_first_clause(c: Composer, kind: str, spec: TaskSpec) -> Callable[[str], Clause]:
    if kind == "device":
        return lambda form: c.switching(spec, form)
    if kind == "openable":
        return lambda form: c.pick((c.opening, c.closing))(spec, form)
    if kind == "exists":
        return lambda form: c.action(spec, form)
    return lambda form: c.weighted(((c.bringing, 5), (c.taking, 2), (c.placing, 1)))(spec, form)


def arrange_dep_first(c: Composer, kind: str, n_pos: int, n_neg: int) -> Block:
    """'Bring me the keys if you can find them[, otherwise ...]' - the dependent before its condition."""
    spec = TaskSpec("searching", "conditional")
    dep = TaskSpec("bringing", "dependent_positive", host=spec)
    first, clause = wrap(c, _dependent_first_clause(c, kind, dep))
    if kind in ("device", "openable", "object_state") and not (clause.theme and _fits(kind, clause.theme)):
        kind = "located"
    # With a second dependent in between, "it" would read as that one's theme: name the thing again.
    ref = clause.theme if clause.theme is not None and kind != "exists" and _fits(kind, clause.theme) and n_pos == 1 else None
    stub = Condition(spec, kind, clause.theme or Mention(V.OBJECTS[0], Piece("", spec)))
    extra = [c.pick(("and", "and then")), *dependents(c, stub, True, n_pos - 1, start=1)] if n_pos > 1 else []
    cond_items, cond = condition_clause(c, spec, kind, negated=False, ref=ref, state=_state_for(clause, when_done=True))
    sep = [","] if c.chance(0.2) else []
    return Block([*first, *extra, *sep, *cond_items, *_negative_tail(c, cond, n_neg)])


def _state_for(clause: Clause, when_done: bool) -> str | None:
    """The state a condition should test so that ``clause`` makes sense.

    ``when_done`` True: the state in which the action is wanted ("turn off the
    tv if it is *on*"); False: the state that makes it unnecessary ("turn on the
    lamp unless it is already *on*").
    """
    task = clause.task
    state = next((p.text for p in clause.items if isinstance(p, Piece) and p.role == "state"), None)
    if task.type == "switching" and state in ("on", "off"):
        return ({"on": "off", "off": "on"}[state]) if when_done else state
    if task.type in ("opening", "closing"):
        return {("opening", True): "closed", ("opening", False): "open", ("closing", True): "open", ("closing", False): "closed"}[(task.type, when_done)]
    return None


def _fits(kind: str, m: Mention) -> bool:
    """Whether a condition of ``kind`` can be about ``m`` (a tv can be on; a pen can be found)."""
    if kind == "device":
        return m.thing in V.APPLIANCES
    if kind == "openable":
        return m.thing in V.OPENABLES and bool(m.thing.states)
    if kind == "object_state":
        return bool(m.thing.states) and m.thing in V.OBJECTS
    return m.thing in V.OBJECTS


def arrange_lead_in(c: Composer, kind: str, n_pos: int, n_neg: int) -> Block:
    """'Look for the pen in the study. If you find it, ...' / 'Check whether the tv is on; if so, ...'."""
    spec = TaskSpec("searching", "conditional")
    if kind == "search":
        head, clause = wrap(c, lambda form: c.searching(spec, form, area=False))
        assert clause.theme is not None
        cond = Condition(spec, kind, clause.theme, clause.place)
    else:
        check = c.pick(V.CHECK_VERBS)
        conj = c.pick(("whether", "if", "that")) if check.base == "verify" else c.pick(("whether", "if"))
        sub_items, cond = condition_clause(c, TaskSpec("check_state", "conditional"), kind, negated=False, lead=(conj,))
        # The check verb is the lexical unit; the copula under it is no task (CONTRACT §1b).
        sub_items = [i.text if isinstance(i, Piece) and i.role is None else i for i in sub_items]
        for i in sub_items:
            if isinstance(i, Piece):
                i.task = spec
        spec.type = "check_state"
        cond.spec = spec
        head, _ = wrap(c, lambda form: Clause([c.lu(spec, c.verb_word(check, form)), *sub_items]), WRAPPERS[:12])
    items: list[Item] = list(head)
    if c.chance(0.5):
        items += [c.pick((".", ".", ";", ",")), *restatement(c, TaskSpec(spec.type, "conditional"), cond, negated=False), ","]
    else:
        items += list(c.weighted(SEARCH_POS_INTROS if kind == "search" else POS_INTROS))
    return Block([*items, *dependents(c, cond, True, n_pos), *_negative_tail(c, cond, n_neg, restate=0.6)])


HEDGES: tuple[str, ...] = ("think", "believe", "guess", "might", "should", "could", "probably", "maybe")


def arrange_hedge(c: Composer, kind: str, n_pos: int, n_neg: int) -> Block:
    """'I think the keys are on the shoe rack; bring them to me' - a hedged statement is a condition."""
    spec = TaskSpec("check_state", "conditional")
    pool = {
        "device": V.APPLIANCES,
        "openable": [t for t in V.OPENABLES if t.states],
        "object_state": [t for t in V.OBJECTS if t.states],
    }.get(kind, V.OBJECTS)
    thing = c.pick(pool)
    subj, m = _subject(c, spec, thing, None, indefinite=False)
    place, state = None, None
    if kind == "located":
        pt = c.any_place()
        pred = Piece(c.place_phrase(pt), spec, "location")
        place = Mention(pt, pred)
    else:
        state = c.pick(thing.states)
        pred = Piece(state, spec, "state")
    frame = c.pick(HEDGES)
    if frame in ("might", "should", "could"):
        body = [subj, frame, *(["still"] if c.chance(0.3) else []), c.lu(spec, "be"), pred]
    elif frame == "probably":
        body = [subj, c.lu(spec, thing.copula), "probably", pred]
    elif frame == "maybe":
        body = ["maybe", subj, c.lu(spec, thing.copula), pred]
    else:
        body = ["I", frame, subj, c.lu(spec, thing.copula), pred]
    cond = Condition(spec, kind, m, place, state)
    join = c.pick(((".",), (";",), (",", "so"), (".", "if", "so", ","), (",", "could", "you"), (".", "please")))
    if join[-1] == "you":
        join = (",", QUESTION, "could", "you")
    return Block([*body, *join, *dependents(c, cond, True, n_pos), *_negative_tail(c, cond, n_neg, restate=0.5)], lead_ok=False)


def arrange_negated_first(c: Composer, kind: str, n_pos: int, n_neg: int) -> Block:
    """'If you can't find the keys, search the car; otherwise bring them here' - negative branch first."""
    cond_items, cond = condition_clause(c, TaskSpec("searching", "conditional"), kind, negated=True)
    items: list[Item] = [*cond_items, ",", *dependents(c, cond, False, max(1, n_neg))]
    if n_pos and c.chance(0.5):
        intros = [((",", "otherwise"), 3), ((".", "otherwise", ","), 2), ((";", "otherwise"), 1)]
        if kind == "search":
            intros.append(((".", "if", "you", "do", ","), 1))
        items += [*c.weighted(intros), *dependents(c, cond, True, n_pos)]
    return Block(items)


def arrange_unless(c: Composer, kind: str, n_pos: int, n_neg: int) -> Block:
    """'Turn on the lamp unless it is already on' - unless makes the governed task dependent_negative."""
    spec = TaskSpec("check_state", "conditional")
    dep = TaskSpec("switching", "dependent_negative", host=spec)
    if c.chance(0.4):
        cond_items, cond = condition_clause(c, spec, kind, negated=False, lead=("unless",))
        return Block([*cond_items, ",", *_branch_clause(c, dep, cond, positive=False, i=0).items])
    first, clause = wrap(c, lambda form: c.action(dep, form))
    ref = clause.theme if clause.theme is not None and _fits(kind, clause.theme) else None
    if ref is None and kind == "device":
        kind = "openable"
    cond_items, _ = condition_clause(c, spec, kind, negated=False, ref=ref, lead=("unless",), state=_state_for(clause, when_done=False))
    if ref is not None and kind == "device" and c.chance(0.5):
        at = next(k for k, i in enumerate(cond_items) if isinstance(i, Piece) and i.role is None)
        cond_items.insert(at + 1, "already")
    sep = [","] if c.chance(0.3) else []
    return Block([*first, *sep, *cond_items])


# ----------------------------------------------------------------------- assembly
BLOCK_JOINS: tuple[tuple[tuple[str, ...], int], ...] = (
    ((".",), 6),
    ((".", "then"), 2),
    ((".", "after", "that", ","), 2),
    ((".", "also", ","), 1),
    ((".", "once", "you've", "done", "that", ","), 1),
    ((".", "and", "then"), 1),
    ((",", "and", "then"), 2),
    ((";", "then"), 1),
)


def _join_blocks(blocks: list[Block], joins: list[tuple[str, ...]]) -> list[Item]:
    """The blocks joined (``joins[k]`` goes before block k; ``joins[0]`` is unused)."""
    items: list[Item] = []
    for k, block in enumerate(blocks):
        if k > 0:
            items.extend(joins[k])
        items.extend(block.items)
    return [*items, "."]


def _questions(items: list[Item]) -> list[Item]:
    """End every sentence that a question frame opened with '?', and drop the markers."""
    out: list[Item] = []
    open_question = False
    for item in items:
        if item == QUESTION:
            open_question = True
            continue
        if item in _SENTENCE_END and open_question:
            item, open_question = "?", False
        out.append(item)
    return out


def _capitalise(items: list[Item]) -> None:
    start = True
    for k, item in enumerate(items):
        text = item.text if isinstance(item, Piece) else item
        if text in _SENTENCE_END:
            start = True
            continue
        if text in _ATTACHED:
            continue
        if start:
            cap = text[:1].upper() + text[1:]
            if isinstance(item, Piece):
                item.text = cap
            else:
                items[k] = cap
            start = False


def _style(c: Composer, items: list[Item]) -> list[Item]:
    """Sloppy typing variants: all lower case, no final punctuation, no commas."""
    if c.chance(0.1):
        items = [i for i in items if i != ","]
    if c.chance(0.12):
        for k, item in enumerate(items):
            if isinstance(item, Piece):
                item.text = item.text.lower()
            else:
                items[k] = item.lower()
    if c.chance(0.12) and items and items[-1] in _SENTENCE_END:
        items = items[:-1]
    return items


def render(items: list[Item]) -> tuple[str, dict[int, tuple[int, int]]]:
    """The text and the character span of every Piece (by id), counted while joining."""
    text = ""
    spans: dict[int, tuple[int, int]] = {}
    for item in items:
        s = item.text if isinstance(item, Piece) else item
        if text and not (s in _ATTACHED or s.startswith(("'", "n'"))):
            text += " "
        start = len(text)
        text += s
        if isinstance(item, Piece):
            spans[id(item)] = (start, len(text))
    return text, spans


def expected_graph(specs: list[TaskSpec], ids: dict[int, str]) -> ControlFlowGraph:
    """The graph the instruction was composed to mean (specs in textual order)."""
    nodes: dict[int, GraphNode] = {}
    top: list[GraphNode] = []
    for s in specs:
        if s.dependency == "conditional" and s.merges_into is not None:
            nodes[id(s.merges_into)].merged.append(ids[id(s)])
        elif s.dependency == "conditional":
            nodes[id(s)] = GraphNode(ids[id(s)], then=[], else_=[])
            top.append(nodes[id(s)])
        elif s.dependency == "sequential":
            top.append(GraphNode(ids[id(s)]))
    for s in specs:
        if s.dependency in ("dependent_positive", "dependent_negative"):
            host = nodes[id(s.host)]
            (host.then if s.dependency == "dependent_positive" else host.else_).append(GraphNode(ids[id(s)]))  # type: ignore[union-attr]
    return ControlFlowGraph(top)


def assemble(items: list[Item], doc_of: Callable[[str], Doc]) -> Example:
    """Turn composed items into an Example: offsets, resolved co-reference, ids in textual order.

    ``doc_of`` parses the text (for sentence indices).
    """
    text, spans = render(items)
    doc = doc_of(text)
    pieces = [i for i in items if isinstance(i, Piece)]
    by_spec: dict[int, list[Piece]] = {}
    for p in pieces:
        by_spec.setdefault(id(p.task), []).append(p)
    lus = sorted((p for p in pieces if p.role is None), key=lambda p: spans[id(p)][0])
    ids = {id(p.task): f"t{i}" for i, p in enumerate(lus)}
    tasks = []
    for p in lus:
        start, end = spans[id(p)]
        arguments = []
        for a in by_spec[id(p.task)]:
            if a.role is None:
                continue
            resolved = None
            if a.antecedent is not None:
                resolved = a.antecedent.text
            s, e = spans[id(a)]
            arguments.append(Argument(a.role, a.text, s, e, resolved))
        arguments.sort(key=lambda a: a.start)
        tasks.append(Task(ids[id(p.task)], p.task.type, Span(p.text, start, end), arguments, p.task.dependency, sentence_index(doc, start)))
    example = Example(id="", text=text, tasks=tasks, source="generated")
    example.graph = expected_graph([p.task for p in lus], ids)
    return example


# ----------------------------------------------------------------------- examples
def single(c: Composer) -> list[Item]:
    """One task, in any phrasing, sometimes after or before a context sentence."""
    items = [*sequence(c, 1).items, "."]
    if c.chance(0.12):
        items = [*_context(c), *items]
    elif c.chance(0.05):
        items = [*items, *_context(c)]
    return items


def _context(c: Composer) -> list[Item]:
    sentence = c.pick(V.CONTEXT_SENTENCES)
    return [*sentence[:-1].split(" "), sentence[-1]]


def complex_(c: Composer) -> list[Item]:
    """2-7 tasks: sequences and conditional blocks in a varied order."""
    shape = c.weighted(
        (
            (("cond",), 8),
            (("seq",), 3),
            (("seq", "cond"), 4),
            (("cond", "seq"), 4),
            (("cond", "cond"), 2),
            (("seq", "cond", "seq"), 1),
        )
    )
    blocks = []
    joins = [c.weighted(BLOCK_JOINS) for _ in shape]
    budget = 7
    for k, kind in enumerate(shape):
        c.frames_allowed = k == 0 or joins[k] == (".",)
        left = len(shape) - k - 1
        if kind == "seq":
            n = c.weighted(((1, 4), (2, 3), (3, 1))) if len(shape) > 1 else c.weighted(((2, 5), (3, 3), (4, 1)))
            n = max(1, min(n, budget - left * 2 - 0))
            blocks.append(sequence(c, n, opening=k == 0))
        else:
            blocks.append(conditional_block(c, max(2, budget - left * 2)))
        budget -= count_tasks(blocks[-1].items)
        if not blocks[-1].lead_ok:
            joins[k] = (".",)
    c.frames_allowed = True
    items = _join_blocks(blocks, joins)
    if c.chance(0.1):
        items = [*_context(c), *items]
    return items


def no_task(c: Composer) -> list[Item]:
    """A context-only utterance (one or two sentences, no task)."""
    first = _context(c)
    return first if c.chance(0.6) else [*first, *_context(c)]


def generate(nlp, n_single: int = 250, n_complex: int = 450, n_context: int = 15, seed: int = SEED) -> list[Example]:
    """The generated corpus: deterministic for a seed; every example passes the validator."""
    c = Composer(random.Random(seed))
    wanted = [(single, n_single, lambda k: k == 1), (complex_, n_complex, lambda k: 2 <= k <= 7), (no_task, n_context, lambda k: k == 0)]
    examples: list[Example] = []
    seen: set[str] = set()
    for build, n, ok in wanted:
        made = 0
        attempts = 0
        while made < n:
            attempts += 1
            if attempts > 20 * n:
                raise RuntimeError(f"generator: only {made} of {n} {build.__name__} examples came out valid")
            items = _style(c, _finish(build(c)))
            text, _ = render(items)
            if text in seen:
                continue
            doc = parse(nlp, text)
            example = assemble(items, lambda _: doc)
            if not ok(len(example.tasks)):
                continue
            if gold_graph(example.tasks).to_list() != example.graph.to_list():
                continue  # the graph rules read it differently from how it was composed
            if validate_example(example, nlp, doc=doc):
                continue
            seen.add(example.text)
            examples.append(example)
            made += 1
    for k, ex in enumerate(examples, 1):
        ex.id = f"g-{k:05d}"
    return examples


def _finish(items: list[Item]) -> list[Item]:
    items = _tidy(_questions(items))
    _capitalise(items)
    return items


_STRENGTH = {",": 1, ";": 2, ".": 3, "?": 4, "!": 4}


def _tidy(items: list[Item]) -> list[Item]:
    """Where two punctuation marks meet (', .' or ', ,'), keep only the stronger one."""
    out: list[Item] = []
    for item in items:
        if isinstance(item, str) and item in _STRENGTH and out and isinstance(out[-1], str) and out[-1] in _STRENGTH:
            if _STRENGTH[item] > _STRENGTH[out[-1]]:
                out[-1] = item
            continue
        out.append(item)
    return out


def main(argv: list[str] | None = None) -> int:
    """Print sample generated instructions (for reading, not for the build)."""
    args = list(sys.argv[1:] if argv is None else argv)
    n = int(args[0]) if args else 20
    for ex in generate(load_nlp(), n_single=n // 3, n_complex=n - n // 3, n_context=1)[:n]:
        print(ex.text)
        for t in ex.tasks:
            args_ = ", ".join(f"{a.role}={a.text}" + (f"->{a.resolved}" if a.resolved else "") for a in t.arguments)
            print(f"    {t.id} {t.type} {t.lexical_unit.text!r} {t.dependency} [{args_}]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
