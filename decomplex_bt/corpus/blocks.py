"""Stretches of instruction: sequences, and conditions with their branches in the arrangements people use.

A condition is a searching or check_state task ("if you find the keys", "if
the tv is on", "check whether the door is open", "I think the milk is in the
fridge"); its branches are dependent tasks that suit it (bring what was
found, switch off what is on, search elsewhere). The arrangements cover the
condition first, the dependent first, a lead-in search or check with "if so"
or a restatement that merges, hedged statements, the negative branch first,
and "unless" (docs/interpretation.md).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from decomplex_bt.corpus import vocabulary as V
from decomplex_bt.corpus.clauses import WRAPPERS, Composer, Wrapper
from decomplex_bt.corpus.composition import QUESTION, SENTENCE_END, Clause, Item, Mention, Piece, TaskSpec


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


def _copula(c: Composer, spec: TaskSpec, thing: V.Thing, after_pronoun: bool) -> Piece:
    """The copula as the lexical unit; after a pronoun often contracted ("it's", "they're": LU "'s" / "'re")."""
    if after_pronoun and c.chance(0.3):
        return c.lu(spec, "'re" if thing.plural else "'s")
    return c.lu(spec, thing.copula)


def _negation(c: Composer, negated: bool) -> list[str]:
    """'not' or "n't" after the copula of a negated condition (nothing otherwise)."""
    if not negated:
        return []
    return ["not"] if c.chance(0.5) else ["n't"]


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
        lead = c.weighted(
            (
                (("if",), 12),
                (("when",), 2),
                (("in", "case"), 2),
                (("as", "long", "as"), 1),
                (("provided",), 1),
                (("once",), 1),
                (("should",), 1),
                (("if", "by", "any", "chance"), 1),
                (("assuming",), 1),
            )
        )
        if negated:
            lead = c.weighted(((("if",), 8), (("in", "case"), 1), (("when",), 1)))
    if kind != "search" and lead in (("once",), ("should",)):
        lead = ("if",)
    if kind == "search" and lead == ("assuming",):
        lead = ("when",)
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
        elif lead == ("should",):
            modal = ()  # "should you find the keys, ..."
        else:
            modal = c.pick(((), ("can",), ("can",), ("manage", "to"), ("are", "able", "to"), ("happen", "to")))
        items: list[Item] = [*lead_items, "you", *modal, c.lu(spec, "find"), theme]
        place = None
        if c.chance(0.4):
            pt = c.place_for(thing)
            loc = Piece(c.place_phrase(pt), spec, "location")
            items.append(loc)
            place = Mention(pt, loc)
        return items, Condition(spec, kind, m, place)
    spec.type = "check_state"
    if kind == "device":
        thing = ref.thing if ref else c.pick(V.APPLIANCES)
        theme, m = _subject(c, spec, thing, ref, indefinite=False)
        state = state if state in thing.states else c.pick(thing.states)
        copula = _copula(c, spec, thing, ref is not None)
        neg = ["not"] if negated and copula.text.startswith("'") else _negation(c, negated)
        still = ["still"] if not negated and state == "on" and c.chance(0.2) else []
        items = [*lead_items, theme, copula, *neg, *still, Piece(state, spec, "state")]
        return items, Condition(spec, kind, m, state=state)
    if kind in ("object_state", "openable"):
        pool = [t for t in (V.OBJECTS if kind == "object_state" else V.OPENABLES) if t.states]
        thing = ref.thing if ref and ref.thing.states else c.pick(pool)
        own = ref if ref and ref.thing is thing else None
        theme, m = _subject(c, spec, thing, own, indefinite=False)
        state = state if state in thing.states else c.pick(thing.states)
        copula = _copula(c, spec, thing, own is not None)
        neg = ["not"] if negated and copula.text.startswith("'") else _negation(c, negated)
        items = [*lead_items, theme, copula, *neg, Piece(state, spec, "state")]
        return items, Condition(spec, kind, m, state=state)
    if kind == "exists":
        thing = c.pick([t for t in V.OBJECTS])
        text, _ = c.noun_phrase(thing, indefinite=True)
        if negated:
            text = text.replace("some ", "any ", 1) if text.startswith("some ") else text
        m = Mention(thing, Piece(text, spec, "theme"), True)
        pt = c.place_for(thing, V.CONTAINERS + V.SURFACES)
        loc = Piece(c.place_phrase(pt), spec, "location")
        neg = ["n't"] if negated else []
        items = [*lead_items, "there", c.lu(spec, thing.copula), *neg, m.piece, loc]
        return items, Condition(spec, kind, m, Mention(pt, loc))
    # located: the thing is on / in a place
    thing = ref.thing if ref else c.pick(V.OBJECTS)
    theme, m = _subject(c, spec, thing, ref, indefinite=False)
    pt = c.place_for(thing)
    loc = Piece(c.place_phrase(pt), spec, "location")
    if not negated and ref is None and c.chance(0.1):
        # "if the keys happen to be in the car": the lexical unit is "be".
        items = [*lead_items, theme, "happen" if thing.plural else "happens", "to", c.lu(spec, "be"), loc]
        return items, Condition(spec, kind, m, Mention(pt, loc))
    copula = _copula(c, spec, thing, ref is not None)
    neg = ["not"] if negated and copula.text.startswith("'") else _negation(c, negated)
    still = ["still"] if not negated and c.chance(0.1) else []
    items = [*lead_items, theme, copula, *neg, *still, loc]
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
    copula = _copula(c, spec, cond.theme.thing, after_pronoun=negated)  # "if it's" cannot end a clause
    items = ["if", c.pronoun(cond.theme, spec, subject=True), copula]
    if negated:
        items += ["not"] if copula.text.startswith("'") else c.pick((["not"], ["n't"]))
    if cond.place is not None and c.chance(0.5):
        items.append(c.there(cond.place, spec))
    return items


@dataclass
class Block:
    """A stretch of instruction (one or more sentences, no final punctuation).

    ``lead_ok`` is False where no connective may come before it ("Then, the
    keys might be ..." reads wrong): the block then starts a sentence.
    """

    items: list[Item]
    lead_ok: bool = True


def count_tasks(items: list[Item]) -> int:
    """How many tasks (lexical units) the items hold."""
    return sum(1 for i in items if isinstance(i, Piece) and i.role is None)


def wrap(
    c: Composer, clause_fn: Callable[[str], Clause], wrappers: Sequence[tuple[Wrapper, int]] = WRAPPERS, allowed: bool | None = None
) -> tuple[list[Item], Clause, str]:
    """Build a clause inside a politeness frame, if frames are allowed here.

    Returns the items, the clause and the verb form the frame asked for
    ("would you mind" takes "bringing"), which later clauses of the same
    sentence must use too.
    """
    w = c.weighted(wrappers) if (c.frames_allowed if allowed is None else allowed) else Wrapper(())
    clause = clause_fn(w.form)
    return [*((QUESTION,) if w.end == "?" else ()), *w.before, *clause.items, *w.after], clause, w.form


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
    form = "base"  # the verb form of the current sentence's frame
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
            if any(j in SENTENCE_END for j in join):
                form = "base"
        build = _follow_up(c, spec, previous)
        if first and i == 0:
            clause = build("base")
            items += ["first", *clause.items]
        elif i == 0 or join == (".",):
            part, clause, form = wrap(c, build, allowed=None if i == 0 else True)
            items.extend(part)
        else:
            clause = build(form)
            items += [*(["please"] if form == "base" and c.chance(0.06) else []), *clause.items]
        previous = clause
    return Block(items)


def dependents(c: Composer, cond: Condition, positive: bool, n: int, suited: bool = False) -> list[Item]:
    """n dependent tasks of one branch, the first usually acting on the condition's thing.

    ``suited``: the first always does. A hedged statement followed by a request
    on something else ("I think the tv is on. Close the gate.") reads as two
    unrelated things, not as a condition and its branch.
    """
    items: list[Item] = []
    for i in range(n):
        spec = TaskSpec("motion", "dependent_positive" if positive else "dependent_negative", host=cond.spec)
        if i > 0:
            items.extend(c.weighted(((("and",), 5), (("and", "then"), 3), ((",", "then"), 2), (("then",), 1))))
        items.extend(_branch_clause(c, spec, cond, positive, i, suited=suited).items)
    return items


def _branch_clause(c: Composer, spec: TaskSpec, cond: Condition, positive: bool, i: int, form: str = "base", suited: bool = False) -> Clause:
    """A task that suits its branch: bring what was found, search elsewhere, switch off what is on."""
    m = cond.theme
    if i > 0 or (not suited and c.chance(0.1)):
        return c.action(spec, form)
    if cond.kind == "search":
        if positive:
            return c.action_on(spec, m, form)
        if c.chance(0.25):
            return c.bringing(spec, form)
        return c.searching(spec, form, ref=m if c.chance(0.7) else None, area=c.chance(0.4), elsewhere=True)
    if cond.kind == "device" and c.chance(0.75):
        opposite = {"on": "off", "off": "on"}[cond.state or "on"]
        return c.switching(spec, form, ref=m, state=opposite if positive else cond.state)
    if cond.kind == "openable":
        if positive == (cond.state == "open"):
            return c.closing(spec, form, ref=m)
        return c.opening(spec, form, ref=m)
    if cond.kind in ("located", "exists", "object_state") and positive:
        return c.action_on(spec, m, form)
    if cond.kind == "located":
        return c.searching(spec, form, ref=m, area=c.chance(0.4), elsewhere=True)
    return c.action(spec, form)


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
"""Bare ways into the negative branch; they carry no task (docs/interpretation.md)."""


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


NOTHING_TO_DO: tuple[tuple[str, ...], ...] = (
    ("never", "mind"),
    ("don't", "bother"),
    ("do", "not", "bother"),
    ("forget", "about", "it"),
    ("that's", "fine"),
    ("don't", "worry", "about", "it"),
    ("no", "problem"),
)
"""Endings of a negative branch in which the robot has nothing to do (no task)."""


def _negative_tail(c: Composer, cond: Condition, n_neg: int, restate: float = 0.4) -> list[Item]:
    """', otherwise search the drawer' or '. If you can't find it there, ...' (a restatement that merges).

    With no negative task, the branch is sometimes still spoken: "otherwise never mind".
    """
    nothing = n_neg == 0
    if nothing and not c.chance(0.15):
        return []
    if cond.kind != "exists" and c.chance(restate):
        join = c.pick(((".",), (";",), (",",), (",", "but")))
        items = [*join, *restatement(c, TaskSpec(cond.spec.type, "conditional"), cond, negated=True), ","]
    else:
        intros = NEG_INTROS + (((".", "if", "you", "can't", ","), 1),) if cond.kind == "search" else NEG_INTROS
        items = list(c.weighted(intros))
    if nothing:
        return [*items, *c.pick(NOTHING_TO_DO)]
    return items + dependents(c, cond, positive=False, n=n_neg)


def arrange_cond_first(c: Composer, kind: str, n_pos: int, n_neg: int) -> Block:
    """'If the tv is on, turn it off[, otherwise ...]'."""
    cond_items, cond = condition_clause(c, TaskSpec("searching", "conditional"), kind, negated=False)
    sep = [","] if c.chance(0.8) else []
    please = c.weighted(((["please"], 2), (["then"], 1), ([], 12)))
    return Block([*cond_items, *sep, *please, *dependents(c, cond, True, n_pos), *_negative_tail(c, cond, n_neg)])


def _dependent_first_clause(c: Composer, kind: str, spec: TaskSpec) -> Callable[[str], Clause]:
    """The first dependent of a dependent-first arrangement, of a type that suits the condition."""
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
    first, clause, form = wrap(c, _dependent_first_clause(c, kind, dep))
    if kind in ("device", "openable", "object_state") and not (clause.theme and fits(kind, clause.theme)):
        kind = "located"
    # With a second dependent in between, "it" would read as that one's theme: name the thing again.
    ref = clause.theme if clause.theme is not None and kind != "exists" and fits(kind, clause.theme) and n_pos == 1 else None
    extra: list[Item] = []
    for _ in range(n_pos - 1):
        more = TaskSpec("motion", "dependent_positive", host=spec)
        extra += [c.pick(("and", "and then")), *c.action(more, form).items]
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


def fits(kind: str, m: Mention) -> bool:
    """Whether a condition of ``kind`` can be about ``m`` (a tv can be on; a pen can be found)."""
    if kind == "device":
        return m.thing in V.APPLIANCES
    if kind == "openable":
        return m.thing in V.OPENABLES and bool(m.thing.states)
    if kind == "object_state":
        return bool(m.thing.states) and m.thing in V.OBJECTS
    return m.thing in V.OBJECTS


def _check_head(c: Composer, spec: TaskSpec, kind: str) -> tuple[list[Item], Condition]:
    """'Check whether the tv is on' (the check verb is the lexical unit) or 'Is the tv on?' (the copula is)."""
    if c.chance(0.25):
        items, cond = condition_clause(c, spec, kind, negated=False, lead=())
        if len(items) == 3 and isinstance(items[1], Piece) and items[1].text in ("is", "are"):
            return [QUESTION, items[1], items[0], items[2]], cond
    spec.type = "check_state"
    check = c.pick(V.CHECK_VERBS)
    conj = c.pick(("whether", "if", "that")) if check.base == "verify" else c.pick(("whether", "if"))
    sub_items, cond = condition_clause(c, TaskSpec("check_state", "conditional"), kind, negated=False, lead=(conj,))
    # The check verb is the lexical unit; the copula under it is no task (docs/interpretation.md).
    sub_items = [i.text if isinstance(i, Piece) and i.role is None else i for i in sub_items]
    for i in sub_items:
        if isinstance(i, Piece):
            i.task = spec
    cond.spec = spec
    head, _, _ = wrap(c, lambda form: Clause([c.lu(spec, c.verb_word(check, form)), *sub_items]), WRAPPERS[:12])
    return head, cond


def arrange_lead_in(c: Composer, kind: str, n_pos: int, n_neg: int) -> Block:
    """'Look for the pen in the study. If you find it, ...' / 'Check whether the tv is on; if so, ...'."""
    spec = TaskSpec("searching", "conditional")
    form = "base"
    if kind == "search":
        head, clause, form = wrap(c, lambda form: c.searching(spec, form, area=False))
        assert clause.theme is not None
        cond = Condition(spec, kind, clause.theme, clause.place)
    else:
        head, cond = _check_head(c, spec, kind)
    items: list[Item] = list(head)
    if kind == "search" and form == "base" and c.chance(0.35):
        # "Find my keys and give them to Tom. If you cannot find them, ...": with a failure
        # clause the find is conditional and what follows it dependent_positive (docs/interpretation.md).
        items += c.pick((["and"], ["and", "then"], [",", "then"]))
        return Block([*items, *dependents(c, cond, True, n_pos), *_negative_tail(c, cond, max(1, n_neg), restate=0.6)])
    if c.chance(0.5):
        items += [c.pick((".", ".", ";", ",")), *restatement(c, TaskSpec(spec.type, "conditional"), cond, negated=False), ","]
    else:
        items += list(c.weighted(SEARCH_POS_INTROS if kind == "search" else POS_INTROS))
    return Block([*items, *dependents(c, cond, True, n_pos), *_negative_tail(c, cond, n_neg, restate=0.6)])


HEDGES: tuple[str, ...] = ("think", "believe", "guess", "might", "should", "could", "may", "probably", "maybe")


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
        pt = c.place_for(thing)
        pred = Piece(c.place_phrase(pt), spec, "location")
        place = Mention(pt, pred)
    else:
        state = c.pick(thing.states)
        pred = Piece(state, spec, "state")
    frame = c.pick(HEDGES)
    body: list[Item]
    if frame in ("might", "should", "could", "may"):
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
    return Block([*body, *join, *dependents(c, cond, True, n_pos, suited=True), *_negative_tail(c, cond, n_neg, restate=0.5)], lead_ok=False)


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
    first, clause, form = wrap(c, lambda form: c.action(dep, form))
    if n_pos > 1:
        # "Grab the towel and give it to Anna unless ...": unless governs both.
        follow = TaskSpec("bringing", "dependent_negative", host=spec)
        first += [c.pick(("and", "and then")), *_follow_up(c, follow, clause)(form).items]
    ref = clause.theme if clause.theme is not None and fits(kind, clause.theme) and n_pos == 1 else None
    if ref is None and kind == "device":
        kind = "openable"
    cond_items, _ = condition_clause(c, spec, kind, negated=False, ref=ref, lead=("unless",), state=_state_for(clause, when_done=False))
    if ref is not None and kind == "device" and c.chance(0.5):
        at = next(k for k, i in enumerate(cond_items) if isinstance(i, Piece) and i.role is None)
        cond_items.insert(at + 1, "already")
    sep = [","] if c.chance(0.3) else []
    return Block([*first, *sep, *cond_items])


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


def join_blocks(blocks: list[Block], joins: list[tuple[Item, ...]]) -> list[Item]:
    """The blocks joined (``joins[k]`` goes before block k; ``joins[0]`` is unused)."""
    items: list[Item] = []
    for k, block in enumerate(blocks):
        if k > 0:
            items.extend(joins[k])
        items.extend(block.items)
    return [*items, "."]
