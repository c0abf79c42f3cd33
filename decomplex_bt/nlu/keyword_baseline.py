"""A keyword-and-rule tagger for tasks and arguments: the floor the CRFs must beat.

People who never read the annotation conventions speak in ways the corpus may
not show; a plain tagger built from the lexicon's word lists and a few rules on
spaCy's parse is the obvious alternative a user would try, so the evaluation
reports it beside the CRFs on every split and blind set.

Tasks: every verb (and the copula of a condition clause or a yes/no
question) whose lemma the lexicon lists for some task type is a task, unless
someone other than the robot is its subject outside a condition ("I left my
keys in the car" is context); a listed word at a sentence start or after a
connective counts even when the tagger took it for a noun ("turn", "head"). Where a lemma fits several types,
rules on its dependents choose:

1. a particle or object "on"/"off", or an appliance as object: ``switching``;
   "left"/"right"/"around"/"back" after "turn", or no object at all: ``motion``;
2. "look/search for", "find", "locate": ``searching``;
3. "check/see/verify" with an "if"/"whether" clause, or "be" in a condition
   clause: ``check_state``;
4. a verb with a person as dative or "to" object ("get me", "take it to
   Anna"), or an object and a "to" destination: ``bringing``; an object and
   no person: ``taking`` for take/get/grab verbs, ``placing`` for a put verb
   with a destination; "check" is ``searching`` with "for" or a place as
   object, else ``check_state``;
5. otherwise the first type the lexicon lists the lemma under, in the order
   of :data:`PREFERENCE`.

Arguments of a task (given its lexical unit): the subtree of each dependent
of its verb, by rule: a direct object (or a check's subject) is ``theme``;
"me"/a person as dative or after "to"/"for" is ``beneficiary``; "from"/"off
of"/"out of" phrases are ``source``; "to"/"into"/"onto"/"towards" phrases are
``goal``; "in"/"on"/"under"/"at"/"behind"/... phrases are ``goal`` for motion
and placing, else ``location``; an "on"/"off" particle or a check's adjective
is ``state``.

The rules were written from the lexicon and general English, never from an
evaluation split.
"""

from __future__ import annotations

from collections.abc import Sequence

from spacy.tokens import Doc, Token

from decomplex_bt.contract.interpretation import Argument, Task
from decomplex_bt.graph import CONDITION_MARKS
from decomplex_bt.nlu.lexicon import APPLIANCE_NOUNS, HEDGES, PERSON_WORDS, PLACE_NOUNS, TASK_VERBS
from decomplex_bt.nlu.task_tagger import TaskMention

PREFERENCE: tuple[str, ...] = (
    "opening", "closing", "switching", "searching", "bringing", "placing", "taking", "motion", "check_state",
)
"""The order in which an ambiguous lemma's types are tried when no rule settles it."""

_DIRECTIONS = frozenset("left right around round back backwards forward forwards".split())
_STATES = frozenset({"on", "off"})
_SEARCH_LEMMAS = frozenset({"find", "locate", "search", "seek", "hunt", "spot", "discover"})
_CHECK_LEMMAS = frozenset({"check", "see", "verify", "confirm", "ensure", "make", "determine", "know", "tell"})
_TAKE_LEMMAS = frozenset({"take", "get", "grab", "pick", "fetch", "retrieve", "collect", "snatch", "lift"})
_SOURCE_PREPS = frozenset({"from", "off", "out"})
_GOAL_PREPS = frozenset({"to", "into", "onto", "towards", "toward", "till", "until"})
_PLACE_PREPS = frozenset(
    "in on under at behind beside inside near next by above below beneath underneath within outside over".split()
)
_VERB_POS = frozenset({"VERB", "AUX"})
_CLAUSE_OPENERS = frozenset("and then please pls plz also , ; : robot hey ok okay so now first".split())
"""Words after which a task verb the tagger misread as a noun ("turn", "head", "power") still starts a command."""
_ADDRESSEES = frozenset("you u ya robot buddy bot hey".split())
_CLAUSE_BREAKS = frozenset({",", ";", ".", "and", "then", "or", "but"})
_AUXILIARIES = frozenset({"do", "have", "will", "can", "could", "would", "should", "may", "might", "must", "shall"})


def _lemma(t: Token) -> str:
    return t.lemma_.lower()


def _person(t: Token) -> bool:
    return t.lower_ in PERSON_WORDS or t.pos_ == "PROPN"


def _pobj(prep: Token) -> Token | None:
    return next((c for c in prep.children if c.dep_ in ("pobj", "pcomp")), None)


def _in_condition(t: Token) -> bool:
    """True when a condition word opens ``t``'s clause ("if the tv is on", "check whether it's there")."""
    if any(c.dep_ in ("mark", "advmod") and c.lower_ in CONDITION_MARKS for c in t.children):
        return True
    for left in reversed(t.doc[t.sent.start : t.i]):
        if left.lower_ in CONDITION_MARKS:
            return True
        if left.lower_ in _CLAUSE_BREAKS or (left.pos_ == "VERB" and left.dep_ != "aux"):
            return False
    return False


def _is_question(t: Token) -> bool:
    """``t`` opens a yes/no question ("is the door open?")."""
    return t.i == t.sent.start and t.sent.text.rstrip().endswith("?")


def _hedged(t: Token) -> bool:
    """``t`` is a copula the speaker is unsure of ("I think it's on the sofa", "it might be in the drawer"):
    the conventions read such a guess as a condition."""
    return any(w.lemma_.lower() in HEDGES for w in t.doc[t.sent.start : t.i + 1])


def _statement(t: Token) -> bool:
    """``t`` reports what someone other than the robot did ("I left my keys in the car"): context, not a task."""
    return any(c.dep_ in ("nsubj", "nsubjpass") and c.lower_ not in _ADDRESSEES for c in t.children)


def _opens_command(t: Token) -> bool:
    """``t`` stands where a command's verb stands: the sentence start or after a connective or vocative."""
    return t.i == t.sent.start or t.doc[t.i - 1].lower_ in _CLAUSE_OPENERS


def _choose_type(verb: Token, types: list[str]) -> str:
    """The task type of ``verb`` among the lexicon's ``types`` for its lemma (the module's rules 1-5)."""
    lemma = _lemma(verb)
    kids = list(verb.children)
    words = {c.lower_ for c in kids}
    objects = [c for c in kids if c.dep_ in ("dobj", "obj", "attr")]
    if "switching" in types and (words & _STATES or any(o.lower_ in APPLIANCE_NOUNS for o in objects)):
        return "switching"
    if "motion" in types and words & _DIRECTIONS and not objects:
        return "motion"
    if "searching" in types and (lemma in _SEARCH_LEMMAS or (lemma == "look" and "for" in words)):
        return "searching"
    if "check_state" in types:
        clause = any(c.dep_ in ("ccomp", "advcl") and any(m.lower_ in ("if", "whether") for m in c.children)
                     for c in kids)
        if (lemma in _CHECK_LEMMAS and clause) or (lemma == "be" and _in_condition(verb)):
            return "check_state"
    person = any(c.dep_ == "dative" for c in kids) or any(
        c.dep_ == "prep" and c.lower_ in ("to", "for") and (o := _pobj(c)) is not None and _person(o) for c in kids
    )
    destination = any(c.dep_ == "prep" and c.lower_ in _GOAL_PREPS for c in kids)
    if "bringing" in types and (person or (objects and destination)):
        return "bringing"
    if objects and "taking" in types and lemma in _TAKE_LEMMAS:
        return "taking"
    if objects and "placing" in types and any(c.dep_ == "prep" for c in kids):
        return "placing"
    if lemma == "check":
        return "searching" if "for" in words or any(o.lower_ in PLACE_NOUNS for o in objects) else "check_state"
    if "motion" in types and not objects:
        return "motion"
    return next(t for t in PREFERENCE if t in types)


def keyword_tasks(doc: Doc) -> list[TaskMention]:
    """The task-evoking tokens of ``doc`` by the lexicon and the module's rules, in textual order."""
    out = []
    for t in doc:
        lemma = _lemma(t)
        if lemma in _AUXILIARIES or (t.dep_ == "aux" and lemma != "be"):
            continue
        if t.pos_ not in _VERB_POS:
            if not _opens_command(t):
                continue
            lemma = t.lower_
        if lemma == "be":
            if not (_in_condition(t) or _is_question(t) or _hedged(t)):
                continue
            types = ["check_state"]
        elif _statement(t) and not _in_condition(t):
            continue
        else:
            types = [name for name, verbs in TASK_VERBS.items() if lemma in verbs and name != "check_state"]
            if lemma in TASK_VERBS["check_state"] and lemma in _CHECK_LEMMAS:
                types.append("check_state")
        if types:
            out.append(TaskMention(t.i, _choose_type(t, types), 1.0))
    return out


def _argument(doc: Doc, role: str, head: Token) -> Argument:
    span = doc[head.left_edge.i : head.right_edge.i + 1]
    return Argument(role, span.text, span.start_char, span.end_char)


def _role_of_phrase(prep: Token, task_type: str) -> str | None:
    word = prep.lower_
    obj = _pobj(prep)
    if word in ("to", "for") and obj is not None and _person(obj):
        return "beneficiary"
    if word in _SOURCE_PREPS:
        return "source"
    if word in _GOAL_PREPS:
        return "goal"
    if word in _PLACE_PREPS:
        return "goal" if task_type in ("motion", "placing", "bringing") else "location"
    return None


def keyword_arguments(doc: Doc, tasks: Sequence[Task]) -> list[list[Argument]]:
    """The arguments of each of ``tasks`` by the module's rules (each task's lexical unit read as its verb)."""
    out = []
    for task in tasks:
        span = doc.char_span(task.lexical_unit.start, task.lexical_unit.end, alignment_mode="expand")
        args: list[Argument] = []
        if span is not None:
            verb = span.root
            for c in verb.children:
                if c.dep_ == "dative" or (c.dep_ in ("dobj", "obj") and task.type == "bringing" and _person(c)):
                    args.append(_argument(doc, "beneficiary", c))
                elif c.dep_ in ("dobj", "obj") or (c.dep_ in ("nsubj", "nsubjpass") and task.type == "check_state"):
                    args.append(_argument(doc, "theme", c))
                elif c.dep_ == "prt" and c.lower_ in _STATES:
                    args.append(_argument(doc, "state", c))
                elif c.dep_ in ("acomp", "attr") and task.type == "check_state":
                    args.append(_argument(doc, "state", c))
                elif c.dep_ == "prep":
                    role = _role_of_phrase(c, task.type)
                    obj = _pobj(c)
                    if role is None and c.lower_ == "for" and obj is not None and task.type == "searching":
                        args.append(_argument(doc, "theme", obj))
                    elif role is not None:
                        args.append(_argument(doc, role, c))
                elif c.dep_ == "advmod" and c.lower_ in ("here", "there", "home", "upstairs", "downstairs"):
                    args.append(_argument(doc, "goal", c))
        out.append(args)
    return out
