"""The hand-written corpus markup: one YAML list of instructions per file.

Each entry has an ``id``, the ``text``, a list of ``tasks`` written as task lines
and an optional ``note``. A task line reads
``TYPE LEXICAL_UNIT DEP | role=TEXT | role=TEXT->ANTECEDENT | ...``; see
``decomplex_bt/corpus/README.md`` for the full rules. This module turns entries
into :class:`~decomplex_bt.corpus.Example` objects with character offsets,
sentence indices and co-reference, and, run as a script, reports every problem
of the files it is given::

    python -m decomplex_bt.corpus.markup decomplex_bt/corpus/hand/a_*.yaml
"""

from __future__ import annotations

import re
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ruamel.yaml import YAML
from ruamel.yaml.error import YAMLError
from spacy.language import Language
from spacy.tokens import Doc

from decomplex_bt.contract.errors import CorpusError, DecomplexError
from decomplex_bt.contract.interpretation import Argument, Span, Task
from decomplex_bt.corpus import Example
from decomplex_bt.corpus.gold import gold_graph
from decomplex_bt.corpus.parsing import parse, sentence_index
from decomplex_bt.corpus.validate import validate_example
from decomplex_bt.nlu.language import load_language

DEPENDENCY_CODES: dict[str, str] = {
    "c": "conditional",
    "dp": "dependent_positive",
    "dn": "dependent_negative",
    "s": "sequential",
}
"""Short dependency codes of the markup; the full label names are accepted too."""

ENTRY_KEYS = frozenset({"id", "text", "tasks", "note"})

_OCCURRENCE = re.compile(r"^(?P<text>.*?)(?:@(?P<n>\d+))?$", re.DOTALL)


@dataclass(frozen=True)
class ArgumentLine:
    """One ``role=TEXT[@N][->ANTECEDENT]`` item of a task line."""

    role: str
    text: str
    occurrence: int | None
    antecedent: str | None


@dataclass(frozen=True)
class TaskLine:
    """A parsed task line, before its words are located in the text."""

    type: str
    lexical_unit: str
    occurrence: int
    dependency: str
    arguments: tuple[ArgumentLine, ...]


def _split_occurrence(item: str) -> tuple[str, int | None]:
    m = _OCCURRENCE.match(item)
    assert m is not None  # the pattern matches every string
    n = m.group("n")
    if n is not None and int(n) < 1:
        raise CorpusError(f"occurrence @{n} in {item!r} must be 1 or more")
    return m.group("text"), (int(n) if n is not None else None)


def parse_task_line(line: str) -> TaskLine:
    """Read one task line (CorpusError saying what is wrong with it)."""
    if not isinstance(line, str):
        raise CorpusError(f"task line {line!r} is not a string (double-quote it in the YAML)")
    head, *items = [part.strip() for part in line.split("|")]
    words = head.split()
    if len(words) != 3:
        raise CorpusError(f"task line {line!r} must start with 'TYPE LEXICAL_UNIT DEP' (three words)")
    task_type, lu_item, dep = words
    dependency = DEPENDENCY_CODES.get(dep, dep)
    if dependency not in DEPENDENCY_CODES.values():
        raise CorpusError(f"unknown dependency {dep!r} in {line!r}; use c, dp, dn or s")
    lu, occurrence = _split_occurrence(lu_item)
    arguments = []
    for item in items:
        role, sep, rest = item.partition("=")
        role, rest = role.strip(), rest.strip()
        if not sep or not role or not rest:
            raise CorpusError(f"argument {item!r} in {line!r} must read role=TEXT")
        text_item, arrow, antecedent = rest.partition("->")
        text, occ = _split_occurrence(text_item.strip())
        if arrow and not antecedent.strip():
            raise CorpusError(f"argument {item!r} has '->' but no antecedent after it")
        arguments.append(ArgumentLine(role, text.strip(), occ, antecedent.strip() if arrow else None))
    return TaskLine(task_type, lu, occurrence or 1, dependency, tuple(arguments))


_NOT_HOSTS = frozenset("is are was were do does did ca wo have has had could should would must need".split())
"""Words that spaCy splits off a "not" written without its apostrophe ("isnt": "is" + "nt")."""


def word_occurrences(text: str, word: str) -> list[int]:
    """Start offsets of ``word`` in ``text`` where it stands as whole words (case as written).

    A word right before a contracted "n't" counts as whole: spaCy makes "is"
    and "n't" two tokens of "isn't" (and of the hurried "isnt"), so "is" can
    be a lexical unit there.
    """
    apostrophe = "['’]?" if word.lower() in _NOT_HOSTS else "['’]"
    end = rf"(?:(?!\w)|(?=n{apostrophe}t(?!\w)))" if word[-1:].isalnum() else ""
    pattern = (r"(?<!\w)" if word[:1].isalnum() else "") + re.escape(word) + end
    return [m.start() for m in re.finditer(pattern, text)]


def _locate_lexical_unit(text: str, line: TaskLine, after: int) -> int:
    starts = [s for s in word_occurrences(text, line.lexical_unit) if s >= after]
    if len(starts) < line.occurrence:
        where = "after the previous task's lexical unit" if after else "in the text"
        nth = f" {line.occurrence} times" if line.occurrence > 1 else ""
        raise CorpusError(f"lexical unit {line.lexical_unit!r} does not occur{nth} {where} as a whole word")
    return starts[line.occurrence - 1]


def _locate_argument(text: str, arg: ArgumentLine, lu: Span) -> int:
    starts = word_occurrences(text, arg.text)
    if not starts:
        raise CorpusError(f"argument {arg.role}={arg.text!r} does not occur in the text as whole words")
    if arg.occurrence is not None:
        if len(starts) < arg.occurrence:
            raise CorpusError(f"argument {arg.role}={arg.text!r}@{arg.occurrence}: it occurs only {len(starts)} times")
        return starts[arg.occurrence - 1]

    def distance(start: int) -> int:
        end = start + len(arg.text)
        return lu.start - end if end <= lu.start else max(0, start - lu.end)

    return min(starts, key=lambda s: (distance(s), s))


def tasks_from_lines(text: str, lines: list[str], doc: Doc) -> list[Task]:
    """Locate every task line in ``text`` (``doc`` is its spaCy parse, for sentence indices)."""
    tasks: list[Task] = []
    after = 0
    for i, raw in enumerate(lines):
        try:
            line = parse_task_line(raw)
            lu_start = _locate_lexical_unit(text, line, after)
        except CorpusError as exc:
            raise CorpusError(f"task {i + 1}: {exc}") from exc
        lu = Span(line.lexical_unit, lu_start, lu_start + len(line.lexical_unit))
        after = lu.end
        arguments = []
        for arg in line.arguments:
            try:
                start = _locate_argument(text, arg, lu)
            except CorpusError as exc:
                raise CorpusError(f"task {i + 1} ({line.lexical_unit}): {exc}") from exc
            arguments.append(Argument(arg.role, arg.text, start, start + len(arg.text), arg.antecedent))
        arguments.sort(key=lambda a: (a.start, a.end))
        tasks.append(
            Task(
                id=f"t{i}",
                type=line.type,
                lexical_unit=lu,
                arguments=arguments,
                dependency=line.dependency,
                sentence=sentence_index(doc, lu.start),
            )
        )
    return tasks


def example_from_entry(entry: Any, nlp: Language) -> Example:
    """One YAML entry as an Example with an empty graph (CorpusError if it cannot be read)."""
    if not isinstance(entry, dict):
        raise CorpusError("entry is not a mapping with id, text and tasks")
    unknown = set(entry) - ENTRY_KEYS
    if unknown:
        raise CorpusError(f"unknown keys {', '.join(sorted(map(str, unknown)))}; allowed: id, text, tasks, note")
    text, lines = entry.get("text"), entry.get("tasks")
    if not entry.get("id"):
        raise CorpusError("'id' is missing")
    if not isinstance(text, str) or not text.strip():
        raise CorpusError("'text' is missing or empty")
    if not isinstance(lines, list):
        raise CorpusError("'tasks' must be a list (write 'tasks: []' for an instruction with no task)")
    tasks = tasks_from_lines(text, lines, parse(nlp, text))
    return Example(id=str(entry["id"]), text=text, tasks=tasks, source="hand", note=str(entry.get("note") or ""))


def read_entries(path: Path) -> list[Any]:
    """The raw YAML list of a hand file (YAML 1.2: ``on``/``off`` stay strings)."""
    yaml = YAML(typ="safe", pure=True)
    try:
        with path.open(encoding="utf-8") as fh:
            data = yaml.load(fh)
    except (OSError, YAMLError) as exc:
        raise CorpusError(f"{path}: cannot read YAML ({exc})".replace("\n", " ")) from exc
    if data is None:
        return []
    if not isinstance(data, list):
        raise CorpusError(f"{path}: the file must be a YAML list of entries")
    return data


def load_hand_file(path: str | Path, nlp: Language) -> tuple[list[Example], list[str]]:
    """Every readable example of a hand file, and its problems as ``FILE: ID: message``."""
    path = Path(path)
    try:
        entries = read_entries(path)
    except CorpusError as exc:
        return [], [str(exc)]
    examples, problems = [], []
    for n, entry in enumerate(entries, 1):
        ident = entry.get("id") if isinstance(entry, dict) and entry.get("id") else f"entry {n}"
        try:
            examples.append(example_from_entry(entry, nlp))
        except CorpusError as exc:
            problems.append(f"{path}: {ident}: {exc}")
    return examples, problems


def check_files(paths: Sequence[str | Path], nlp: Language) -> tuple[list[Example], list[str]]:
    """Convert and validate hand files: the examples (with gold graphs) and all problems found."""
    examples, problems = [], []
    first_seen: dict[str, Path | str] = {}
    for path in paths:
        found, file_problems = load_hand_file(path, nlp)
        problems.extend(file_problems)
        for ex in found:
            if ex.id in first_seen:
                problems.append(f"{path}: {ex.id}: id already used in {first_seen[ex.id]}")
            first_seen.setdefault(ex.id, path)
            ex.graph = gold_graph(ex.tasks, ex.text)
            problems.extend(f"{path}: {ex.id}: {p}" for p in validate_example(ex, nlp))
        examples.extend(found)
    return examples, problems


def main(argv: list[str] | None = None) -> int:
    """Report every problem of the given hand files; exit 1 if there is any."""
    paths = list(sys.argv[1:] if argv is None else argv)
    if not paths:
        print("usage: python -m decomplex_bt.corpus.markup FILE.yaml...", file=sys.stderr)
        return 2
    try:
        examples, problems = check_files(paths, load_language())
    except DecomplexError as exc:
        print(exc, file=sys.stderr)
        return 1
    for p in problems:
        print(p)
    print(f"{len(examples)} examples read from {len(paths)} files, {len(problems)} problems", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
