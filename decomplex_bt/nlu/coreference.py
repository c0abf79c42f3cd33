"""Co-reference: pronoun-like arguments take the text of the argument they refer to.

"Find my phone and bring it to me": the bringing task's theme "it" gets
``resolved = "my phone"``, so grounding and the graph's merge rule see the
phone. The rules are deliberately small and deterministic:

- it / them / one / that / this / those (and they / ones): the nearest earlier
  theme argument of another task, preferring one whose number agrees when
  spaCy's morphology gives it ("them" and "those" prefer plurals);
- there / here: the nearest earlier location, goal or source argument of
  another task, with its preposition ("on the table");
- him / her: the nearest earlier argument of another task that names a person
  (a proper noun or a PERSON entity);
- a pronoun inside a larger span ("in it", "that one") is replaced inside the
  span ("in it" → "in the drawer");
- an antecedent that was itself resolved gives its resolved value;
- with no earlier argument to refer to, an earlier noun chunk of the doc may
  serve ("My phone is on the sofa. Bring it to me." → "My phone"; "there" →
  "on the sofa");
- anything else stays unresolved.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from spacy.tokens import Doc, Span as DocSpan, Token

from decomplex_bt.interpretation import Argument, Task

_THING = {"it": "Sing", "one": "Sing", "that": "Sing", "this": "Sing",
          "them": "Plur", "those": "Plur", "they": "Plur", "ones": "Plur", "these": "Plur"}
_PLACE = frozenset({"there", "here"})
_PERSON = frozenset({"him", "her"})
PRONOUNS: frozenset[str] = frozenset(_THING) | _PLACE | _PERSON
"""Words that make an argument pronoun-like."""

_PLACE_ROLES = ("location", "goal", "source")


@dataclass(frozen=True)
class _Mention:
    """An argument already seen, with the value a later pronoun would take from it."""

    task_id: str
    role: str
    value: str
    number: str | None
    person: bool


def _tokens(doc: Doc, start: int, end: int) -> DocSpan | None:
    return doc.char_span(start, end, alignment_mode="expand")


def _pronoun(doc: Doc, arg: Argument) -> Token | None:
    """The pronoun that makes ``arg`` pronoun-like, or None (a span with a noun is not)."""
    span = _tokens(doc, arg.start, arg.end)
    if span is None:
        return None
    if any(t.pos_ in ("NOUN", "PROPN") for t in span):
        return None
    for token in span:
        if token.lower_ in PRONOUNS:
            return token
    return None


def _number(span: DocSpan | None) -> str | None:
    if span is None:
        return None
    if any(t.dep_ == "conj" and t.head == span.root for t in span):
        return "Plur"  # "the cup and the plate" is plural whatever its root says
    found = span.root.morph.get("Number")
    return found[0] if found else None


def _is_person(span: DocSpan | None) -> bool:
    return span is not None and (span.root.pos_ == "PROPN" or span.root.ent_type_ == "PERSON")


def _pick(candidates: list[_Mention], number: str | None) -> _Mention | None:
    """The nearest candidate (last in the list): one that agrees in number, else one of
    unknown number (spaCy tags some nouns, like "remote", as adjectives), else any."""
    if not candidates:
        return None
    if number is None:
        return candidates[-1]
    agreeing = [c for c in candidates if c.number == number]
    unknown = [c for c in candidates if c.number is None]
    return (agreeing or unknown or candidates)[-1]


def _chunk_antecedent(doc: Doc, before: int, word: str) -> str | None:
    """An earlier noun chunk of the doc as the antecedent of ``word`` (the fallback)."""
    chunks = [c for c in doc.noun_chunks if c.end_char <= before and c.root.pos_ != "PRON"]
    if word in _PLACE:
        places = [c for c in chunks if c.root.dep_ == "pobj" and c.root.head.dep_ == "prep"]
        if not places:
            return None
        chunk = places[-1]
        return doc.text[chunk.root.head.idx:chunk.end_char]
    # Objects of prepositions are usually places ("on the sofa"), not the thing meant.
    things = [c for c in chunks if c.root.dep_ != "pobj"]
    if word in _PERSON:
        things = [c for c in things if _is_person(c)]
    else:
        wanted = _THING[word]
        things = [c for c in things if _number(c) in (None, wanted)] or things
    return things[-1].text if things else None


def resolve_references(doc: Doc, tasks: list[Task]) -> list[Task]:
    """Copies of ``tasks`` whose pronoun-like arguments carry ``resolved`` (see the module doc).

    ``doc`` is the spaCy parse of the instruction the tasks' offsets point into.
    Arguments are visited in textual order, so a chain "it ... it" resolves to
    the first antecedent. Arguments that already have ``resolved`` are kept.
    """
    owner = {(task.id, i): arg for task in tasks for i, arg in enumerate(task.arguments)}
    order = sorted(owner, key=lambda k: (owner[k].start, owner[k].end))

    seen: list[_Mention] = []
    resolved: dict[tuple[str, int], Argument] = {}
    for key in order:
        arg = owner[key]
        task_id = key[0]
        pronoun = _pronoun(doc, arg) if arg.resolved is None else None
        if pronoun is not None:
            value = _antecedent(doc, arg, pronoun, [m for m in seen if m.task_id != task_id])
            if value is not None:
                if arg.text.strip().lower() != pronoun.lower_:
                    local = pronoun.idx - arg.start
                    value = arg.text[:local] + value + arg.text[local + len(pronoun.text):]
                arg = replace(arg, resolved=value)
        resolved[key] = arg
        if pronoun is None or arg.resolved is not None:
            span = _tokens(doc, arg.start, arg.end)
            seen.append(_Mention(task_id, arg.role, arg.value, _number(span), _is_person(span)))

    return [
        replace(task, arguments=[resolved[(task.id, i)] for i in range(len(task.arguments))])
        for task in tasks
    ]


def _antecedent(doc: Doc, arg: Argument, pronoun: Token, earlier: list[_Mention]) -> str | None:
    word = pronoun.lower_
    if word in _PLACE:
        found = _pick([m for m in earlier if m.role in _PLACE_ROLES], None)
    elif word in _PERSON:
        found = _pick([m for m in earlier if m.person], None)
    else:
        found = _pick([m for m in earlier if m.role == "theme"], _THING[word])
    if found is not None:
        return found.value
    return _chunk_antecedent(doc, arg.start, word)
