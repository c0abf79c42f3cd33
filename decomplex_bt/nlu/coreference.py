"""Co-reference: pronoun-like arguments take the text of the argument they refer to.

"Find my phone and bring it to me": the bringing task's theme "it" gets
``resolved = "my phone"``, so grounding and the graph's merge rule see the
phone. The rules are deliberately small and deterministic:

- it / them / one / that / this / those / they / both / some: the nearest
  earlier theme argument of another task, preferring one whose number agrees
  (spaCy's morphology; "them" and "those" want a plural, "it" anything not
  plural); only plural pronouns may refer to people; in a searching or
  check_state task, the theme of the task its clause modifies comes first
  ("close the door if it is open"), else a theme of an earlier task of the
  same type (a restated condition: "if it is hot ... if it is cold");
- there: the nearest earlier location, goal or source argument of another task,
  with its preposition ("on the table");
- here is the speaker's place ("come back here"), never an earlier argument:
  it stays unresolved;
- him / her / he / she: the nearest earlier argument of another task that
  names a person (a capitalised proper noun, a PERSON entity or a word of
  :data:`PERSON_NOUNS`);
- a pronoun inside a larger span ("in it", "for her", "that one") resolves the
  same way, to the antecedent's text;
- an antecedent that was itself resolved gives its resolved value;
- with no earlier argument to refer to, an earlier noun chunk of the doc may
  serve when ``context=True`` ("My phone is on the sofa. Bring it to me." →
  "My phone"; "there" → "on the sofa");
- anything else stays unresolved.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from spacy.tokens import Doc, Span as DocSpan, Token

from decomplex_bt.interpretation import CONDITIONAL_TYPES, Argument, Task

# Pronoun → the number its antecedent should have (None: any).
_THING: dict[str, str | None] = {
    "it": "Sing", "one": "Sing", "that": "Sing", "this": "Sing",
    "them": "Plur", "those": "Plur", "these": "Plur", "they": "Plur", "ones": "Plur", "both": "Plur",
    "some": None,
}
_PLACE = frozenset({"there"})
_SPEAKER_PLACE = frozenset({"here"})
_PERSON = frozenset({"him", "her", "he", "she"})
PRONOUNS: frozenset[str] = frozenset(_THING) | _PLACE | _SPEAKER_PLACE | _PERSON
"""Words that make an argument pronoun-like."""

PERSON_NOUNS: frozenset[str] = frozenset(
    "grandma grandpa granny grandmother grandfather mom mum mother dad father son daughter kid kids "
    "child children baby brother sister wife husband guest guests friend neighbour neighbor boss".split()
)
"""Common nouns that name people ("give grandma the book ... bring her tea")."""

_PLACE_ROLES = ("location", "goal", "source")
_CONTENT = frozenset({"NOUN", "PROPN", "ADJ", "NUM"})
_LOCATIVE = frozenset(
    "in on at under near next beside behind inside into onto by from to off over above below".split()
)


@dataclass(frozen=True)
class _Mention:
    """An argument already seen, with the value a later pronoun would take from it."""

    task_id: str
    task_type: str
    role: str
    value: str
    number: str | None
    person: bool


def _tokens(doc: Doc, start: int, end: int) -> DocSpan | None:
    return doc.char_span(start, end, alignment_mode="expand")


def _pronoun(doc: Doc, arg: Argument) -> Token | None:
    """The pronoun that makes ``arg`` pronoun-like, or None (a span with a noun is not)."""
    span = _tokens(doc, arg.start, arg.end)
    if span is None or any(t.pos_ in _CONTENT and t.lower_ not in PRONOUNS for t in span):
        return None  # "the red one", "that cup": a description of its own
    return next((t for t in span if t.lower_ in PRONOUNS), None)


def _head(span: DocSpan) -> Token:
    """The word a span is about: its root, or the object of its preposition ("for grandma")."""
    root = span.root
    if root.pos_ == "ADP":
        objects = [c for c in root.children if c.dep_ == "pobj" and span.start <= c.i < span.end]
        if objects:
            return objects[0]
    return root


def _number(span: DocSpan) -> str | None:
    head = _head(span)
    if any(t.dep_ == "conj" and t.head == head for t in span):
        return "Plur"  # "the cup and the plate" is plural whatever its root says
    found = head.morph.get("Number")
    return found[0] if found else None


def _is_person(span: DocSpan) -> bool:
    head = _head(span)
    # The small model tags many lower-case nouns as PROPN or even PERSON ("oven",
    # "red mug"): only a capitalised name counts.
    name = head.pos_ == "PROPN" or head.ent_type_ == "PERSON"
    return (name and head.text[:1].isupper() and not head.is_sent_start) or head.lower_ in PERSON_NOUNS


def _pick(candidates: list[_Mention], number: str | None) -> _Mention | None:
    """The nearest candidate (last in the list) that agrees in number, else the nearest at all.

    A candidate of unknown number agrees with a singular pronoun: spaCy tags
    some nouns ("remote") as adjectives, and those are mostly singular.
    """
    if number is None:
        return candidates[-1] if candidates else None
    agreeing = [c for c in candidates if c.number == number or (c.number is None and number == "Sing")]
    return (agreeing or candidates or [None])[-1]


def _chunk_antecedent(doc: Doc, before: int, word: str) -> str | None:
    """An earlier noun chunk of the doc as the antecedent of ``word`` (the context fallback)."""
    chunks = [c for c in doc.noun_chunks if c.end_char <= before and c.root.pos_ != "PRON"]
    if word in _PLACE:
        places = [c for c in chunks
                  if c.root.dep_ == "pobj" and c.root.head.dep_ == "prep" and c.root.head.lower_ in _LOCATIVE]
        if not places:
            return None
        chunk = places[-1]
        return doc.text[chunk.root.head.idx:chunk.end_char]
    # Objects of prepositions are usually places ("on the sofa"), not the thing meant.
    things = [c for c in chunks if c.root.dep_ != "pobj"]
    if word in _PERSON:
        things = [c for c in things if _is_person(c)]
    else:
        things = [c for c in things if not _is_person(c)]
        wanted = _THING[word]
        things = [c for c in things if wanted is None or _number(c) in (None, wanted)] or things
    return things[-1].text if things else None


def resolve_references(doc: Doc, tasks: list[Task], context: bool = True) -> list[Task]:
    """Copies of ``tasks`` whose pronoun-like arguments carry ``resolved`` (see the module doc).

    ``doc`` is the spaCy parse of the instruction the tasks' offsets point into.
    Arguments are visited in textual order, so a chain "it ... it" resolves to
    the first antecedent. Arguments that already have ``resolved`` are kept.
    With ``context=False`` only other tasks' arguments serve as antecedents.
    """
    owner = {(task.id, i): arg for task in tasks for i, arg in enumerate(task.arguments)}
    type_of = {task.id: task.type for task in tasks}
    host_of = _condition_hosts(doc, tasks)
    order = sorted(owner, key=lambda k: (owner[k].start, owner[k].end))

    seen: list[_Mention] = []
    resolved: dict[tuple[str, int], Argument] = {}
    for key in order:
        arg = owner[key]
        task_id = key[0]
        span = _tokens(doc, arg.start, arg.end)
        pronoun = _pronoun(doc, arg)
        if pronoun is not None and arg.resolved is None and pronoun.lower_ not in _SPEAKER_PLACE:
            earlier = [m for m in seen if m.task_id != task_id]
            value = _antecedent(pronoun.lower_, type_of[task_id], host_of.get(task_id), earlier)
            if value is None and context:
                value = _chunk_antecedent(doc, arg.start, pronoun.lower_)
            if value is not None:
                arg = replace(arg, resolved=value)
        resolved[key] = arg
        if span is not None and (arg.resolved is not None or (pronoun is None and span.root.pos_ != "PRON")):
            person = (pronoun is not None and pronoun.lower_ in _PERSON) or _is_person(span)
            value = arg.value
            if person and arg.resolved is None:
                value = doc.text[_head(span).left_edge.idx:arg.end]  # "to Anna" refers to "Anna"
            seen.append(_Mention(task_id, type_of[task_id], arg.role, value, _number(span), person))

    return [
        replace(task, arguments=[resolved[(task.id, i)] for i in range(len(task.arguments))])
        for task in tasks
    ]


def _condition_hosts(doc: Doc, tasks: list[Task]) -> dict[str, str]:
    """Task id → id of the task its clause modifies ("close the door [if it is open]")."""
    task_at: dict[int, str] = {}
    for task in tasks:
        span = _tokens(doc, task.lexical_unit.start, task.lexical_unit.end)
        if span is not None:
            task_at[span.root.i] = task.id
    hosts = {}
    for i, task_id in task_at.items():
        token = doc[i]
        if token.dep_ == "advcl" and token.head.i in task_at:
            hosts[task_id] = task_at[token.head.i]
    return hosts


def _antecedent(word: str, task_type: str, host: str | None, earlier: list[_Mention]) -> str | None:
    """The value of the earlier mention ``word`` refers to, or None.

    ``task_type`` is the type of the pronoun's task and ``host`` the task its
    clause modifies, if any.
    """
    if word in _PLACE:
        found = _pick([m for m in earlier if m.role in _PLACE_ROLES], None)
    elif word in _PERSON:
        found = _pick([m for m in earlier if m.person], None)
    else:
        number = _THING[word]
        themes = [m for m in earlier if m.role == "theme" and (number == "Plur" or not m.person)]
        # A condition on an earlier task is about that task's theme ("close the
        # door if it is open"); a restated condition ("if you can't find it",
        # "if it is cold") about what the earlier condition of its type was.
        if host is not None and any(m.task_id == host for m in themes):
            themes = [m for m in themes if m.task_id == host]
        elif task_type in CONDITIONAL_TYPES:
            themes = [m for m in themes if m.task_type == task_type] or themes
        found = _pick(themes, number)
    return found.value if found is not None else None
