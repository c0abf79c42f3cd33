"""Co-reference: pronoun-like arguments take the text of the argument they refer to.

"Find my phone and bring it to me": the bringing task's theme "it" gets
``resolved = "my phone"``, so grounding and the graph's merge rule see the
phone. The rules are deliberately small and deterministic:

- it / them / one / that / this / those / they / both / some / any: the nearest
  earlier theme argument of another task, preferring one whose number agrees
  (spaCy's morphology; "them" and "those" want a plural, "it" anything not
  plural); only plural pronouns may refer to people. Some themes come first:
  in an elliptical restated condition (a conditional whose arguments are all
  pro-forms: "or put the parcel on the porch if it isn't", "if you can't find
  one there") a theme of the earlier conditionals of its type, and its "there"
  is their place (not with "either", "too": "if it's not there either" is the
  place just named); then the theme of the task the pronoun's clause modifies ("close the door if it
  is open"), then, in a task that opens a branch ("otherwise", "if you do",
  "if not"), a theme of an earlier searching / check_state task, then, in a
  searching / check_state task (a restated condition: "if it is hot ... if it
  is cold"), a theme of an earlier task of the same type;
- there: the nearest earlier location, goal or source argument of another task,
  with its preposition ("on the table");
- here is the speaker's place ("come back here"), never an earlier argument:
  it stays unresolved;
- "it" with a state of the weather or the time ("if it's dark outside", "when
  it starts raining") is no pronoun of a thing: it stays unresolved;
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

import re
from collections.abc import Callable, Collection
from dataclasses import dataclass, replace

from spacy.tokens import Doc, Token
from spacy.tokens import Span as DocSpan

from decomplex_bt.contract.interpretation import CONDITIONAL_TYPES, Argument, Task
from decomplex_bt.nlu.features import DocFeatures

# Pronoun → the number its antecedent should have (None: any).
_THING: dict[str, str | None] = {
    "it": "Sing", "one": "Sing", "that": "Sing", "this": "Sing",
    "them": "Plur", "those": "Plur", "these": "Plur", "they": "Plur", "ones": "Plur", "both": "Plur",
    "some": None, "any": None,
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

IMPERSONAL_STATES: frozenset[str] = frozenset(
    "dark light sunny cloudy windy raining rainy snowing snowy foggy stormy late early night daytime "
    "evening morning noon midnight".split()
)
"""States of the weather or the time: with one of them "it" is impersonal ("if it's dark")."""

_PLACE_ROLES = ("location", "goal", "source")
_CONTENT = frozenset({"NOUN", "PROPN", "ADJ", "NUM"})
_LOCATIVE = frozenset(
    "in on at under near next beside behind inside into onto by from to off over above below".split()
)
# Words that open the branch of an earlier condition ("otherwise ...", "if you do, ...").
_BRANCH_OPENER = re.compile(
    r"\b(otherwise|else|if not|if so|if (you|it|they|he|she) (do|does|did|is|are|can|could)(n't| not)?)\b",
    re.I,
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


def _pronoun(df: DocFeatures, span: tuple[int, int] | None) -> str | None:
    """The pronoun that makes an argument (its tokens ``span``, first and one past the last) pronoun-like, lower-cased, or None.

    A span with a noun is not pronoun-like. Read off the columns of ``df``
    (no spaCy Token objects).
    """
    if span is None:
        return None
    words, pos = df.words, df.pos
    tokens = range(*span)
    if any(pos[i] in _CONTENT and words[i] not in PRONOUNS for i in tokens):
        return None  # "the red one", "that cup": a description of its own
    return next((words[i] for i in tokens if words[i] in PRONOUNS), None)


def _head(span: DocSpan) -> Token:
    """The word a span is about: its root, or the object of its preposition ("for grandma")."""
    root = span.root
    if root.pos_ == "ADP":
        objects = [c for c in root.children if c.dep_ == "pobj" and span.start <= c.i < span.end]
        if objects:
            return objects[0]
    return root


def _number(df: DocFeatures, span: DocSpan, head: Token) -> str | None:
    """Grammatical number of ``span`` (its :func:`_head` ``head``), None if unknown (read off ``df``'s columns)."""
    deps, ancestors, h = df.deps, df.ancestors, head.i
    if any(deps[i] == "conj" and ancestors[i][:1] == (h,) for i in range(span.start, span.end)):
        return "Plur"  # "the cup and the plate" is plural whatever its root says
    found = head.morph.get("Number", [])
    return found[0] if found else None


def _is_person(head: Token) -> bool:
    """Whether a span whose :func:`_head` is ``head`` names a person."""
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
    pool = agreeing or candidates
    return pool[-1] if pool else None


def _chunk_antecedent(df: DocFeatures, text: str, before: int, word: str) -> str | None:
    """An earlier noun chunk of the doc as the antecedent of ``word`` (the context fallback)."""
    chunks = [c for c in df.doc.noun_chunks if c.end_char <= before and c.root.pos_ != "PRON"]
    if word in _PLACE:
        places = [c for c in chunks
                  if c.root.dep_ == "pobj" and c.root.head.dep_ == "prep" and c.root.head.lower_ in _LOCATIVE]
        if not places:
            return None
        chunk = places[-1]
        return text[chunk.root.head.idx:chunk.end_char]
    # Objects of prepositions are usually places ("on the sofa"), not the thing meant.
    things = [c for c in chunks if c.root.dep_ != "pobj"]
    if word in _PERSON:
        things = [c for c in things if _is_person(_head(c))]
    else:
        things = [c for c in things if not _is_person(_head(c))]
        wanted = _THING[word]
        things = [c for c in things if wanted is None or _number(df, c, _head(c)) in (None, wanted)] or things
    return things[-1].text if things else None


def resolve_references(df: DocFeatures, tasks: list[Task], context: bool = True) -> list[Task]:
    """Copies of ``tasks`` whose pronoun-like arguments carry ``resolved`` (see the module doc).

    ``df`` holds the spaCy parse of the instruction the tasks' offsets point into.
    Arguments are visited in textual order, so a chain "it ... it" resolves to
    the first antecedent. Arguments that already have ``resolved`` are kept.
    With ``context=False`` only other tasks' arguments serve as antecedents.
    """
    doc, text = df.doc, df.text
    owner = {(task.id, i): arg for task in tasks for i, arg in enumerate(task.arguments)}
    impersonal = {task.id for task in tasks if any(a.role == "state" and a.text.lower() in IMPERSONAL_STATES
                                                   for a in task.arguments)}
    order = sorted(owner, key=lambda k: (owner[k].start, owner[k].end))
    # token ranges off the columns; a spaCy Span is made only for an argument a pronoun may refer to
    ranges = [df.tokens_of(owner[key].start, owner[key].end) for key in order]
    pronouns = [_pronoun(df, r) for r in ranges]
    to_resolve = [
        pronoun is not None and owner[key].resolved is None and pronoun not in _SPEAKER_PLACE
        and not (pronoun == "it" and key[0] in impersonal)
        for key, pronoun in zip(order, pronouns)
    ]
    # the arguments after the last pronoun to resolve are nobody's antecedent: kept as they are
    end = max((k + 1 for k, wanted in enumerate(to_resolve) if wanted), default=0)
    resolved: dict[tuple[str, int], Argument] = {key: owner[key] for key in order[end:]}
    type_of = {task.id: task.type for task in tasks}
    host_of = _condition_hosts(doc, tasks) if end else {}
    branches = _branch_tasks(text, tasks) if end else set()
    restating = _restatements(tasks, {key: pronoun for key, pronoun in zip(order, pronouns) if pronoun is not None}) if end else {}

    seen: list[_Mention] = []
    for key, tokens, pronoun, wanted in zip(order[:end], ranges, pronouns, to_resolve):
        span = doc[tokens[0] : tokens[1]] if tokens is not None else None
        arg = owner[key]
        task_id = key[0]
        if wanted and pronoun is not None:  # (wanted implies a pronoun)
            earlier = [m for m in seen if m.task_id != task_id]
            restated = restating.get(task_id, frozenset())
            if ADDITIVE.match(text, arg.end):
                restated = frozenset()  # "if it's not there either": the place just named, not the first one
            preferences = _preferences(type_of[task_id], host_of.get(task_id), task_id in branches, restated)
            value = _antecedent(pronoun, earlier, preferences, restated)
            if value is None and context:
                value = _chunk_antecedent(df, text, arg.start, pronoun)
            if value is not None:
                arg = replace(arg, resolved=value)
        resolved[key] = arg
        if span is not None and (arg.resolved is not None or (pronoun is None and span.root.pos_ != "PRON")):
            head = _head(span)
            person = (pronoun is not None and pronoun in _PERSON) or _is_person(head)
            value = arg.value
            if person and arg.resolved is None:
                value = text[head.left_edge.idx:arg.end]  # "to Anna" refers to "Anna"
            seen.append(_Mention(task_id, type_of[task_id], arg.role, value, _number(df, span, head), person))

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


def _restatements(tasks: list[Task], pronoun_args: dict[tuple[str, int], str]) -> dict[str, frozenset[str]]:
    """Each elliptical restated condition's id -> the ids of the earlier conditionals of its type.

    A conditional whose arguments are all pro-forms ("if it isn't", "if it's
    not there", "if you can't find one there") says its condition again
    without naming anything: its pronouns are about what the earlier
    condition of its type was about, not about the task its clause modifies
    ("open the garage if the car is outside, or put the parcel on the porch if
    it isn't": "it" is the car). A quantity ("if there are any left") is about
    its own clause's thing, not a restatement.
    """
    out: dict[str, frozenset[str]] = {}
    earlier: list[Task] = []
    for task in sorted(tasks, key=lambda t: t.lexical_unit.start):
        if task.dependency != "conditional" or task.type not in CONDITIONAL_TYPES:
            continue
        same = frozenset(t.id for t in earlier if t.type == task.type)
        words = [pronoun_args.get((task.id, i)) for i in range(len(task.arguments))]
        if same and words and all(w is not None and w not in _QUANTITIES for w in words):
            out[task.id] = same
        earlier.append(task)
    return out


def _branch_tasks(text: str, tasks: list[Task]) -> set[str]:
    """Ids of tasks that open a branch ("otherwise switch it off", "if you do, bring it")."""
    ordered = sorted(tasks, key=lambda t: t.lexical_unit.start)
    found = set()
    for before, task in zip([None, *ordered], ordered):
        start = before.lexical_unit.end if before is not None else 0
        if _BRANCH_OPENER.search(text[start:task.lexical_unit.start]):
            found.add(task.id)
    return found


Preference = Callable[[_Mention], bool]

ADDITIVE = re.compile(r"\s+(?:either|too|as\s+well)\b", re.I)
"""Words after a pro-form that make it about something new ("if it's not there **either**")."""
_QUANTITIES = frozenset({"some", "any"})


def _preferences(task_type: str, host: str | None, branch: bool, restated: frozenset[str] = frozenset()) -> list[Preference]:
    """Which earlier themes a thing pronoun of this task should look at first, in order.

    A condition on an earlier task is about that task's theme ("close the door
    if it is open"); a branch is about what its condition was about ("if you
    find the tea, ...; otherwise bring it"); a restated condition ("if you
    can't find it", "if it is cold") about what the earlier condition of its
    type was about. An elliptical restatement (``restated``: the conditionals
    it restates) looks at their themes before all else.
    """
    preferences: list[Preference] = []
    if restated:
        preferences.append(lambda m: m.task_id in restated)
    if host is not None:
        preferences.append(lambda m: m.task_id == host)
    if branch:
        preferences.append(lambda m: m.task_type in CONDITIONAL_TYPES)
    if task_type in CONDITIONAL_TYPES:
        preferences.append(lambda m: m.task_type == task_type)
    return preferences


def _antecedent(
    word: str, earlier: list[_Mention], preferences: list[Preference], restated: Collection[str] = ()
) -> str | None:
    """The value of the earlier mention ``word`` refers to, or None.

    ``restated``: the conditionals a restated condition restates; its "there"
    is their place ("... if it is in the study ...; if it is not there, ...").
    """
    if word in _PLACE:
        places = [m for m in earlier if m.role in _PLACE_ROLES]
        places = [m for m in places if m.task_id in restated] or places
        found = _pick(places, None)
    elif word in _PERSON:
        found = _pick([m for m in earlier if m.person], None)
    else:
        number = _THING[word]
        themes = [m for m in earlier if m.role == "theme" and (number == "Plur" or not m.person)]
        for preferred in preferences:
            if any(preferred(m) for m in themes):
                themes = [m for m in themes if preferred(m)]
                break
        found = _pick(themes, number)
    return found.value if found is not None else None
