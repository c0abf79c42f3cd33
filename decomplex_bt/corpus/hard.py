"""The hard kinds of dependency, composed in many wordings (issue 16: the per-phenomenon figures).

Each arrangement here is one kind that the structure of an instruction hinges on:

- an implicit negative after a plain command ("Open the shed. If that fails, ..."):
  the command is the conditional, what follows the failure clause ``dependent_negative``;
- "try to X, otherwise Y": the same, with "try to" and a bare alternative;
- a later condition that turns an earlier request into its else-branch
  ("Bring me the juice, but if it is warm, bring me water instead");
- "X if C, or Y if not" / "or Y if it is not": Y is ``dependent_negative``;
- the end of a branch ("either way", "in any case", "whatever happens",
  "afterwards", "then, regardless"): the tasks after it are ``sequential``;
- a hedged "there may be X" or a check, restated in the next sentence
  ("If there is, ...", "If it is not, ..."): the restatement merges;
- narrative context with a task verb ("Someone left the shed open. Close it,
  please."): the context carries no task.

The labels follow docs/annotation.md. :func:`hard_case` draws one of them,
sometimes next to a plain sequence; the generator keeps an example only when
the graph rules read its labels as composed.
"""

from __future__ import annotations

from collections.abc import Callable

from decomplex_bt.corpus import vocabulary as V
from decomplex_bt.corpus.blocks import (
    Block,
    Condition,
    _branch_clause,
    _check_head,
    _dependent_first_clause,
    _state_for,
    condition_clause,
    conditional_block,
    fits,
    restatement,
    sequence,
    wrap,
)
from decomplex_bt.corpus.clauses import Composer
from decomplex_bt.corpus.composition import QUESTION, Clause, Item, Mention, Piece, TaskSpec
from decomplex_bt.graph import TRAILING_BRANCH_ENDS

FAILURES: tuple[tuple[tuple[str, ...], int], ...] = (
    ((".", "if", "that", "fails", ","), 4),
    ((".", "if", "it", "doesn't", "work", ","), 3),
    ((".", "if", "that", "doesn't", "work", ","), 3),
    ((".", "if", "you", "can't", ","), 4),
    ((".", "if", "you", "cannot", ","), 2),
    ((",", "and", "if", "that", "fails", ","), 2),
    ((",", "and", "if", "you", "can't", ","), 2),
    ((";", "if", "not", ","), 2),
    ((".", "if", "not", ","), 2),
    ((",", "but", "if", "that", "doesn't", "work", ","), 2),
    ((",", "otherwise"), 3),
    ((".", "otherwise", ","), 2),
    ((";", "otherwise"), 1),
    ((".", "failing", "that", ","), 1),
    ((".", "if", "it", "fails", ","), 1),
    ((".", "if", "that", "is", "not", "possible", ","), 1),
    ((".", "if", "that's", "not", "possible", ","), 1),
    ((".", "should", "that", "fail", ","), 1),
    ((".", "in", "case", "that", "fails", ","), 1),
    ((".", "if", "you", "are", "unable", "to", ","), 1),
    ((".", "if", "you", "don't", "manage", ","), 1),
    ((".", "if", "it", "won't", "work", ","), 1),
    ((",", "or", "else"), 1),
)
"""Bare failure clauses after a plain command: they carry no task; the command becomes the condition."""

TRY_FRAMES: tuple[tuple[tuple[str, ...], int], ...] = (
    ((), 6),
    (("try", "to"), 4),
    (("please", "try", "to"), 1),
    (("try", "and"), 1),
    (("could", "you", "try", "to"), 1),
    (("see", "if", "you", "can"), 1),
    (("first", "try", "to"), 1),
)
"""What may come before the command whose outcome decides ("try to open the window")."""

BRANCH_ENDS: tuple[tuple[tuple[str, ...], int], ...] = (
    ((".", "either", "way", ","), 4),
    ((",", "and", "either", "way"), 2),
    ((".", "in", "any", "case", ","), 3),
    ((".", "whatever", "happens", ","), 3),
    ((".", "afterwards", ","), 2),
    ((",", "then", ",", "regardless", ","), 1),
    ((".", "then", ",", "regardless", ","), 2),
    ((".", "regardless", ","), 1),
    ((".", "no", "matter", "what", ","), 2),
    ((".", "in", "both", "cases", ","), 1),
    ((";", "either", "way", ","), 1),
    ((".", "after", "that", ",", "whatever", "happens", ","), 1),
    ((".", "and", "in", "any", "case", ","), 1),
    ((".", "either", "way"), 1),
    ((".", "then", "in", "any", "case"), 1),
)
"""Words that close every open branch: what follows is at top level again."""

TRAILING_ENDS: tuple[str, ...] = TRAILING_BRANCH_ENDS
"""The same said after the task they free ("... and bring it here either way"): the words the graph rules read."""


def _plain_action(c: Composer, spec: TaskSpec, form: str = "base") -> Clause:
    """A command whose outcome can fail: opening, switching, fetching, ..."""
    builder = c.weighted(
        ((c.opening, 4), (c.switching, 4), (c.closing, 2), (c.bringing, 3), (c.taking, 2), (c.placing, 2), (c.searching, 1), (c.motion, 1))
    )
    return builder(spec, form)


def _alternative(c: Composer, spec: TaskSpec, first: Clause, form: str = "base") -> Clause:
    """Another task in the place of ``first``: often of the same kind ("bring me a magazine instead")."""
    same = {
        "opening": c.opening, "switching": c.switching, "closing": c.closing, "bringing": c.bringing,
        "taking": c.taking, "placing": c.placing, "searching": c.searching, "motion": c.motion,
    }[first.task.type]
    if first.task.type == "placing" and first.theme is not None and c.chance(0.5):
        return c.placing(spec, form, ref=first.theme)
    return c.weighted(((same, 3), (c.action, 2)))(spec, form)


def _negative_dependents(c: Composer, host: TaskSpec, first: Clause, n: int, instead: float) -> list[Item]:
    """n dependent_negative tasks, the first an alternative to ``first``, "instead" sometimes after it."""
    items: list[Item] = []
    for i in range(n):
        spec = TaskSpec("motion", "dependent_negative", host=host)
        if i:
            items.extend(c.weighted(((("and",), 4), (("and", "then"), 2))))
        clause = _alternative(c, spec, first) if i == 0 else c.action(spec)
        items.extend(clause.items)
        if i == 0 and c.chance(instead):
            items.append("instead")
    return items


def arrange_implicit_negative(c: Composer) -> Block:
    """'Open the garage. If that fails, switch on the porch light.' / 'Try to X, otherwise Y'."""
    spec = TaskSpec("motion", "conditional")
    frame = c.weighted(TRY_FRAMES)
    if frame:
        first = _plain_action(c, spec)
        head: list[Item] = [*frame, *first.items]
    else:
        head, first, _ = wrap(c, lambda form: _plain_action(c, spec, form))
    failure = c.weighted(FAILURES)
    n = c.weighted(((1, 5), (2, 1)))
    return Block([*head, *failure, *_negative_dependents(c, spec, first, n, instead=0.45)])


def arrange_retroactive_else(c: Composer) -> Block:
    """'Put the milk in the fridge, but if it is full, just leave it on the counter' (the request becomes the else-branch)."""
    cond_spec = TaskSpec("check_state", "conditional")
    first_spec = TaskSpec("bringing", "dependent_negative", host=cond_spec)
    head, first, _ = wrap(c, lambda form: c.action(first_spec, form))
    ref = first.theme if first.theme is not None and c.chance(0.7) else None
    kinds = [k for k in ("object_state", "located", "device", "openable") if ref is not None and fits(k, ref)]
    kind = c.pick(kinds) if kinds else c.weighted((("object_state", 3), ("device", 2), ("openable", 2), ("located", 2), ("exists", 1)))
    if not kinds:
        ref = None
    negated = c.chance(0.1)
    if negated:  # "..., but if it is not cold, ...": the first request is the positive branch
        first_spec.dependency = "dependent_positive"
    join = c.weighted((((",", "but"), 4), ((".",), 4), ((";",), 1), ((".", "but"), 1), ((",", "and"), 1)))
    cond_items, _ = condition_clause(c, cond_spec, kind, negated=negated, ref=ref)
    alt_spec = TaskSpec("motion", "dependent_negative" if negated else "dependent_positive", host=cond_spec)
    just = ["just"] if c.chance(0.35) else []
    alt = _alternative(c, alt_spec, first)
    instead = ["instead"] if not just or c.chance(0.3) else []
    return Block([*head, *join, *cond_items, ",", *just, *alt.items, *instead])


def arrange_or_if_not(c: Composer) -> Block:
    """'Give the tablet to Anna if she is awake, or put it on the shelf if she is not'."""
    kind = c.weighted((("device", 2), ("located", 3), ("object_state", 2), ("openable", 1), ("search", 3)))
    spec = TaskSpec("searching", "conditional")
    dep = TaskSpec("bringing", "dependent_positive", host=spec)
    head, clause, form = wrap(c, _dependent_first_clause(c, kind, dep))
    if kind in ("device", "openable", "object_state") and not (clause.theme and fits(kind, clause.theme)):
        kind = "located"
    ref = clause.theme if clause.theme is not None and fits(kind, clause.theme) else None
    cond_items, cond = condition_clause(c, spec, kind, negated=False, ref=ref, state=_state_for(clause, when_done=True))
    alt_spec = TaskSpec("motion", "dependent_negative", host=spec)
    alt = _branch_clause(c, alt_spec, cond, positive=False, i=0, form=form) if c.chance(0.5) else _alternative(c, alt_spec, clause, form)
    join = c.weighted((((",", "or"), 5), (("or",), 2), ((",", "or", "else"), 1), ((";", "or"), 1)))
    if cond.kind != "exists" and c.chance(0.6):
        tail: list[Item] = restatement(c, TaskSpec(spec.type, "conditional"), cond, negated=True)
    else:
        tail = list(c.pick((("if", "not"), ("if", "not", ",", "please"))))
    return Block([*head, *cond_items, *join, *alt.items, *tail])


def arrange_there_may_be(c: Composer) -> Block:
    """'There may be milk in the fridge. If there is, bring me a glass; if there isn't, ...' (the restatements merge)."""
    spec = TaskSpec("check_state", "conditional")
    thing = c.pick(V.OBJECTS)
    text, _ = c.noun_phrase(thing, indefinite=True)
    m = Mention(thing, Piece(text, spec, "theme"), True)
    place = c.place_for(thing, V.CONTAINERS + V.SURFACES)
    loc = Piece(c.place_phrase(place), spec, "location")
    frame = c.pick((("might",), ("may",), ("could",), ("should",), ("might", "still")))
    items: list[Item] = ["there", *frame, c.lu(spec, "be"), m.piece, loc]
    cond = Condition(spec, "exists", m, Mention(place, loc))
    order = c.pick(("pos", "neg", "both", "neg_pos"))
    for polarity in {"pos": ("pos",), "neg": ("neg",), "both": ("pos", "neg"), "neg_pos": ("neg", "pos")}[order]:
        again = TaskSpec("check_state", "conditional")
        again.merges_into = spec
        lead = c.pick(((".",), (".",), (";",)))
        if polarity == "pos":
            some = c.pick(([], [Piece("some" if thing.plural or thing.mass else "one", again, "theme", antecedent=m.piece)]))
            items += [*lead, "if", "there", c.lu(again, thing.copula), *some, ","]
        else:
            items += [*lead, "if", "there", c.lu(again, thing.copula), "n't", *c.pick(([], ["any"])), ","]
        n = c.weighted(((1, 4), (2, 1)))
        for i in range(n):
            dep = TaskSpec("motion", "dependent_positive" if polarity == "pos" else "dependent_negative", host=spec)
            if i:
                items.append("and")
            items.extend(_branch_clause(c, dep, cond, polarity == "pos", i, suited=True).items)
    return Block(items, lead_ok=False)


def arrange_check_negative_first(c: Composer) -> Block:
    """'See whether the oven is on. If it is not, switch it on[. If it is, ...]' (the restatements merge)."""
    kind = c.weighted((("device", 3), ("openable", 2), ("located", 2), ("object_state", 1)))
    spec = TaskSpec("check_state", "conditional")
    head, cond = _check_head(c, spec, kind)
    items: list[Item] = list(head)
    for polarity in (("neg",) if c.chance(0.5) else ("neg", "pos")):
        negated = polarity == "neg"
        items += [c.pick((".", ".", ";")), *restatement(c, TaskSpec(spec.type, "conditional"), cond, negated=negated), ","]
        dep = TaskSpec("motion", "dependent_negative" if negated else "dependent_positive", host=spec)
        items.extend(_branch_clause(c, dep, cond, not negated, 0, suited=True).items)
    return Block(items)


NARRATIVES: tuple[tuple[str, str, tuple[str, ...]], ...] = (
    ("openable", "someone left the {} open", ("close",)),
    ("openable", "the kids left the {} open again", ("close",)),
    ("openable", "the wind blew the {} open", ("close",)),
    ("openable", "somebody forgot to close the {}", ("close",)),
    ("openable", "the {} has been shut all day", ("open",)),
    ("openable", "Tom closed the {} this morning", ("open",)),
    ("appliance", "someone left the {} on", ("off",)),
    ("appliance", "the kids forgot to switch off the {}", ("off",)),
    ("appliance", "the {} has been running all night", ("off",)),
    ("appliance", "nobody turned on the {} today", ("on",)),
    ("appliance", "Anna switched the {} off by mistake", ("on",)),
    ("object", "I left my {} in the car", ("bring",)),
    ("object", "Tom dropped the {} on the floor", ("take",)),
    ("object", "grandma forgot her {} in the hall", ("bring",)),
    ("object", "someone put the {} on the stairs", ("take",)),
    ("object", "the dog carried the {} into the garden", ("bring",)),
)
"""Context sentences that name something and a state, then the request about it (no task in the context)."""


def arrange_narrative(c: Composer) -> Block:
    """'Someone left the shed door open. Close it, please.': the context carries no task; one task follows."""
    kind, template, (what,) = c.pick(NARRATIVES)
    spec = TaskSpec("motion")
    if kind == "openable":
        thing = c.pick([t for t in V.OPENABLES if t.states])
        verb = c.pick(V.CLOSING_VERBS).base if what == "close" else "open"
        spec.type = "closing" if what == "close" else "opening"
        rest: list[Item] = []
    elif kind == "appliance":
        thing = c.pick(V.APPLIANCES)
        verb = c.pick(("turn", "switch"))
        spec.type = "switching"
        rest = [Piece(what, spec, "state")]
    else:
        thing = c.pick([t for t in V.OBJECTS if not t.mass])
        if what == "bring":
            verb = c.pick(("bring", "fetch", "get"))
            spec.type = "bringing"
            rest = [Piece("to me", spec, "beneficiary")] if verb == "bring" and c.chance(0.5) else []
            if verb != "bring":
                rest = [Piece("for me", spec, "beneficiary")] if c.chance(0.4) else []
        else:
            verb = c.pick(("pick", "take", "grab"))
            spec.type = "taking"
            rest = ["up"] if verb == "pick" else []
    context = template.format(thing.noun).split(" ")
    pronoun = Piece(thing.pronoun, spec, "theme")
    body: list[Item] = [c.lu(spec, verb), pronoun, *rest]
    polite = c.weighted((((), 4), ((",", "please"), 3), (("please",), 2), (("could", "you"), 1)))
    if polite == ("please",) or polite == ("could", "you"):
        body = [*polite, *body]
        if polite == ("could", "you"):
            return Block([*context, ".", QUESTION, *body], lead_ok=False)
    elif polite:
        body = [*body, *polite]
    join = c.weighted((((".",), 5), ((",", "so"), 1), ((".", "so"), 1)))
    return Block([*context, *join, *body], lead_ok=False)


HARD: tuple[tuple[Callable[[Composer], Block], int], ...] = (
    (arrange_implicit_negative, 8),
    (arrange_retroactive_else, 12),
    (arrange_or_if_not, 2),
    (arrange_there_may_be, 2),
    (arrange_check_negative_first, 1),
    (arrange_narrative, 3),
)


def _branch_end(c: Composer) -> list[Item]:
    """A conditional (plain or hard) followed by 'either way, ...': the last tasks are sequential again."""
    first = c.weighted(((lambda: conditional_block(c, 4), 3), (lambda: c.weighted(HARD[:5])(c), 2)))()
    n = c.weighted(((1, 4), (2, 1)))
    if c.chance(0.2) and n == 1:
        # trailing: "..., and bring it here either way"
        tail = sequence(c, 1, opening=False)
        return [*first.items, *c.pick(((",", "and"), (".",), (",", "then"))), *tail.items, c.pick(TRAILING_ENDS)]
    c.frames_allowed = False
    tail = sequence(c, n, opening=False)
    c.frames_allowed = True
    return [*first.items, *c.weighted(BRANCH_ENDS), *tail.items]


def hard_case(c: Composer) -> list[Item]:
    """One hard kind, alone, after a short sequence, or closed by a branch end."""
    shape = c.weighted((("alone", 5), ("after_seq", 2), ("branch_end", 3)))
    if shape == "branch_end":
        return [*_branch_end(c), "."]
    block = c.weighted(HARD)(c)
    if shape == "after_seq" and block.lead_ok:
        lead = sequence(c, 1)
        return [*lead.items, *c.pick(((".",), (".", "then"), (".", "after", "that", ","))), *block.items, "."]
    return [*block.items, "."]
