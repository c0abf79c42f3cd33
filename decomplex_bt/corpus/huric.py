"""Reading and writing the HuRIC corpus format, so HuRIC-style data can train and test the models.

A HuRIC file holds one ``<huricExample id="…">`` with ``<commands>``; each
``<command>`` has a ``<sentence>``, its ``<tokens>`` (ids from 1, surfaces in
order), ``<dependencies>`` and ``<semantics><frames>`` of FrameNet frames with
their lexical unit and frame elements given as token ids. The
``<semanticMap>`` (entities and coordinates) is ignored.

Choices made here:

- Each command becomes one :class:`~decomplex_bt.corpus.Example` (source
  ``"hrc"``). Its id is the file's id when the file has one command, else
  ``<file id>-<n>`` with n counting commands from 1. Its text is the token
  surfaces joined by single spaces (so offsets are exact), one sentence.
- A frame becomes a task; its lexical unit is the first verb token of the
  frame's lexical unit (particles stay out, docs/interpretation.md). A switching
  frame's particle ("turn *on*") becomes its ``state`` argument when no frame
  element gives the state.
- A frame element becomes an argument spanning its first to its last token.
- HuRIC marks no dependencies between frames, so every task is
  ``sequential`` (unless the file carries this project's ``dependency``
  extension attribute, see below) and the graph is a plain sequence:
  evaluation on HuRIC data measures tasks and arguments mainly.
- Frames and frame elements with no counterpart below are dropped and
  counted in :class:`HrcStats` (e.g. the frames Attaching, Being_in_category,
  Following, Manipulation, Perception_active; the frame elements Agent,
  Manner, Cotheme, Time).

Frames (FrameNet name → task type):

| HuRIC frame | task type |
|---|---|
| Motion, Arriving, Entering, Change_direction, Cotheme | motion |
| Bringing, Giving | bringing |
| Taking | taking |
| Placing, Releasing | placing |
| Locating, Inspecting | searching |
| Being_located | check_state |
| Change_operational_state | switching |
| Closure | opening (lemma "open"), closing (lemma "close" / "shut") |

Frame elements (FrameNet role → argument role):

| HuRIC frame element | role |
|---|---|
| Theme, Sought_entity, Device, Phenomenon | theme |
| Goal | goal |
| Source | source |
| Beneficiary, Recipient | beneficiary |
| Ground, Location, Containing_object | location |
| Operational_state, State | state |
| Direction | direction |
| Path | path |

In a Closure frame, Containing_object and Container_portal (the thing opened
or closed) are the ``theme``.

:func:`write_hrc_file` writes an Example in this format, adding three
attributes HuRIC does not have so that nothing is lost on the way back:
``dependency`` and ``sentence`` on ``<frame>``, ``resolved`` on
``<frameElement>``. Its tokens are the text's words and punctuation; the round
trip is exact for texts whose tokens are already separated by single spaces.
"""

from __future__ import annotations

import logging
import re
import xml.etree.ElementTree as ET
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

from decomplex_bt.contract.errors import CorpusError
from decomplex_bt.contract.interpretation import DEPENDENCY_LABELS, Argument, Span, Task
from decomplex_bt.corpus import Example
from decomplex_bt.graph import build_graph

log = logging.getLogger(__name__)

FRAME_TYPES: dict[str, str] = {
    "Motion": "motion",
    "Arriving": "motion",
    "Entering": "motion",
    "Change_direction": "motion",
    "Cotheme": "motion",
    "Bringing": "bringing",
    "Giving": "bringing",
    "Taking": "taking",
    "Placing": "placing",
    "Releasing": "placing",
    "Locating": "searching",
    "Inspecting": "searching",
    "Being_located": "check_state",
    "Change_operational_state": "switching",
}
"""FrameNet frame → task type (Closure is decided by its lemma, see CLOSURE_LEMMAS)."""

CLOSURE_LEMMAS: dict[str, str] = {"open": "opening", "close": "closing", "shut": "closing"}
"""Lemma of a Closure frame's lexical unit → opening or closing."""

ROLE_NAMES: dict[str, str] = {
    "Theme": "theme",
    "Sought_entity": "theme",
    "Device": "theme",
    "Phenomenon": "theme",
    "Goal": "goal",
    "Source": "source",
    "Beneficiary": "beneficiary",
    "Recipient": "beneficiary",
    "Ground": "location",
    "Location": "location",
    "Containing_object": "location",
    "Operational_state": "state",
    "State": "state",
    "Direction": "direction",
    "Path": "path",
}
"""FrameNet frame element → argument role."""

FRAME_ROLE_OVERRIDES: dict[str, dict[str, str]] = {
    "Closure": {"Containing_object": "theme", "Container_portal": "theme"},
}
"""Frame elements whose role depends on the frame."""

# The frame and frame elements write_hrc_file uses for each task type / role.
_WRITE_FRAME = {
    "motion": "Motion", "bringing": "Bringing", "taking": "Taking", "placing": "Placing",
    "searching": "Locating", "check_state": "Being_located", "switching": "Change_operational_state",
    "opening": "Closure", "closing": "Closure",
}
_WRITE_ROLE = {
    "theme": "Theme", "goal": "Goal", "source": "Source", "beneficiary": "Beneficiary",
    "location": "Location", "state": "State", "direction": "Direction", "path": "Path",
}
_WRITE_ROLE_BY_FRAME = {
    "Locating": {"theme": "Sought_entity", "location": "Ground"},
    "Change_operational_state": {"theme": "Device", "state": "Operational_state"},
    "Closure": {"theme": "Containing_object"},
}
_PARTICLES = frozenset({"on", "off", "up", "down"})
_WORD = re.compile(r"\w+(?:'\w+)?|[^\w\s]")


@dataclass
class HrcStats:
    """What reading left out: frames and frame elements with no counterpart, by name."""

    dropped_frames: Counter[str] = field(default_factory=Counter)
    dropped_roles: Counter[str] = field(default_factory=Counter)
    files: int = 0
    examples: int = 0


@dataclass(frozen=True)
class _Token:
    id: int
    surface: str
    lemma: str
    pos: str
    start: int
    end: int


def read_hrc_dir(path: str | Path, stats: HrcStats | None = None) -> list[Example]:
    """Every ``*.hrc`` file of a directory (sorted by name), read by :func:`read_hrc_file`."""
    directory = Path(path)
    if not directory.is_dir():
        raise CorpusError(f"{directory}: not a directory of .hrc files")
    files = sorted(directory.glob("*.hrc"))
    if not files:
        raise CorpusError(f"{directory}: no .hrc files found")
    stats = stats if stats is not None else HrcStats()
    examples = [e for f in files for e in read_hrc_file(f, stats)]
    if stats.dropped_frames or stats.dropped_roles:
        log.info("HuRIC %s: dropped frames %s, dropped frame elements %s",
                 directory, dict(stats.dropped_frames), dict(stats.dropped_roles))
    return examples


def read_hrc_file(path: str | Path, stats: HrcStats | None = None) -> list[Example]:
    """The examples of one HuRIC file, one per command (see the module doc).

    Raises CorpusError naming the file and the problem when the XML is
    malformed or token ids are inconsistent. Dropped frames and frame elements
    are added to ``stats`` when given.
    """
    path = Path(path)
    stats = stats if stats is not None else HrcStats()
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise CorpusError(f"{path}: malformed XML ({exc})") from exc
    except OSError as exc:
        raise CorpusError(f"{path}: cannot be read ({exc.strerror})") from exc
    if root.tag != "huricExample" or not root.get("id"):
        raise CorpusError(f"{path}: root element must be <huricExample id=\"...\">, found <{root.tag}>")
    commands = root.findall("./commands/command")
    if not commands:
        raise CorpusError(f"{path}: no <commands><command> element")
    file_id = root.get("id", "")
    examples = []
    for n, command in enumerate(commands, 1):
        example_id = file_id if len(commands) == 1 else f"{file_id}-{n}"
        examples.append(_read_command(command, example_id, path, n, stats))
    stats.files += 1
    stats.examples += len(examples)
    return examples


def _read_command(command: ET.Element, example_id: str, path: Path, n: int, stats: HrcStats) -> Example:
    where = f"{path}, command {n}"
    tokens = _read_tokens(command, where)
    text = " ".join(t.surface for t in tokens.values())
    for dep in command.findall("./dependencies/dep"):
        for end in ("from", "to"):
            ref = _int(dep.get(end), f"{where}: <dep> attribute {end!r}")
            if ref != 0 and ref not in tokens:
                raise CorpusError(f"{where}: <dep {end}=\"{ref}\"> names no token (ids run 1..{len(tokens)})")
    found: list[Task] = []
    for frame in command.findall("./semantics/frames/frame"):
        task = _read_frame(frame, tokens, text, where, stats)
        if task is not None:
            found.append(task)
    found.sort(key=lambda t: t.lexical_unit.start)
    for i, task in enumerate(found):
        task.id = f"t{i}"
    return Example(id=example_id, text=text, tasks=found, graph=build_graph(found, text=text), source="hrc",
                   note=path.name)


def _int(value: str | None, what: str) -> int:
    try:
        return int(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise CorpusError(f"{what} must be an integer, found {value!r}") from None


def _read_tokens(command: ET.Element, where: str) -> dict[int, _Token]:
    tokens: dict[int, _Token] = {}
    offset = 0
    for expected, node in enumerate(command.findall("./tokens/token"), 1):
        token_id = _int(node.get("id"), f"{where}: <token> id")
        if token_id != expected:
            raise CorpusError(f"{where}: token ids must run 1, 2, 3, ... in order; found id {token_id} "
                              f"where {expected} was expected")
        surface = node.get("surface", "")
        if not surface or any(c.isspace() for c in surface):
            raise CorpusError(f"{where}: token {token_id} has an empty or spaced surface {surface!r}")
        tokens[token_id] = _Token(token_id, surface, node.get("lemma") or surface.lower(), node.get("pos", ""),
                                  offset, offset + len(surface))
        offset += len(surface) + 1
    if not tokens:
        raise CorpusError(f"{where}: no <tokens><token> elements")
    return tokens


def _token_refs(element: ET.Element, tokens: dict[int, _Token], what: str) -> list[_Token]:
    refs = []
    for node in element.findall("./token"):
        ref = _int(node.get("id"), f"{what} <token> id")
        if ref not in tokens:
            raise CorpusError(f"{what} names token {ref}, but token ids run 1..{len(tokens)}")
        refs.append(tokens[ref])
    if not refs:
        raise CorpusError(f"{what} has no <token id=...> elements")
    return sorted(refs, key=lambda t: t.id)


def _read_frame(frame: ET.Element, tokens: dict[int, _Token], text: str, where: str,
                stats: HrcStats) -> Task | None:
    name = frame.get("name")
    if not name:
        raise CorpusError(f"{where}: a <frame> has no name")
    unit_node = frame.find("./lexicalUnit")
    if unit_node is None:
        raise CorpusError(f"{where}: frame {name} has no <lexicalUnit>")
    unit = _token_refs(unit_node, tokens, f"{where}: lexical unit of frame {name}")
    head = next((t for t in unit if t.pos.startswith("VB")), unit[0])
    type_ = CLOSURE_LEMMAS.get(head.lemma.lower()) if name == "Closure" else FRAME_TYPES.get(name)
    if type_ is None:
        stats.dropped_frames[name] += 1
        return None

    arguments = []
    overrides = FRAME_ROLE_OVERRIDES.get(name, {})
    for element in frame.findall("./frameElements/frameElement"):
        fe = element.get("type")
        if not fe:
            raise CorpusError(f"{where}: a frame element of frame {name} has no type")
        what = f"{where}: frame element {fe} of frame {name}"
        span = _token_refs(element, tokens, what)
        semantic_head = element.get("semanticHead")
        if semantic_head is not None and _int(semantic_head, f"{what}: semanticHead") not in tokens:
            raise CorpusError(f"{what} has semanticHead {semantic_head}, which names no token")
        role = overrides.get(fe) or ROLE_NAMES.get(fe)
        if role is None:
            stats.dropped_roles[fe] += 1
            continue
        start, end = span[0].start, span[-1].end
        arguments.append(Argument(role, text[start:end], start, end, element.get("resolved")))

    if type_ == "switching" and not any(a.role == "state" for a in arguments):
        particle = next((t for t in unit if t is not head and t.surface.lower() in _PARTICLES), None)
        if particle is not None:
            arguments.append(Argument("state", particle.surface, particle.start, particle.end))
    arguments.sort(key=lambda a: (a.start, a.end))
    dependency = frame.get("dependency", "sequential")
    if dependency not in DEPENDENCY_LABELS:
        raise CorpusError(f"{where}: frame {name} has dependency {dependency!r}; "
                          f"use one of {', '.join(DEPENDENCY_LABELS)}")
    return Task(
        id="",
        type=type_,
        lexical_unit=Span(head.surface, head.start, head.end),
        arguments=arguments,
        dependency=dependency,
        sentence=_int(frame.get("sentence", "0"), f"{where}: sentence of frame {name}"),
    )


def write_hrc_file(example: Example, path: str | Path) -> None:
    """Write ``example`` as a one-command HuRIC file (with this project's extension attributes)."""
    words = [(m.group(), m.start(), m.end()) for m in _WORD.finditer(example.text)]
    def token_ids(start: int, end: int) -> list[int]:
        ids = [i for i, (_, a, b) in enumerate(words, 1) if a < end and b > start]
        if not ids:
            raise CorpusError(f"example {example.id}: span {example.text[start:end]!r} covers no word")
        return ids

    root = ET.Element("huricExample", id=example.id)
    command = ET.SubElement(ET.SubElement(root, "commands"), "command")
    ET.SubElement(command, "sentence").text = " ".join(w for w, _, _ in words)
    # A Closure frame is told apart by its lexical unit's lemma: write the one the reader expects.
    lemmas = {i: "open" if t.type == "opening" else "close"
              for t in example.tasks if t.type in ("opening", "closing")
              for i in token_ids(t.lexical_unit.start, t.lexical_unit.end)}
    token_list = ET.SubElement(command, "tokens")
    for i, (surface, _, _) in enumerate(words, 1):
        ET.SubElement(token_list, "token", id=str(i), lemma=lemmas.get(i, surface.lower()), surface=surface)
    ET.SubElement(command, "dependencies")
    frames = ET.SubElement(ET.SubElement(command, "semantics"), "frames")
    for task in example.tasks:
        name = _WRITE_FRAME.get(task.type)
        if name is None:
            raise CorpusError(f"example {example.id}: task {task.id} has type {task.type!r}, which has no HuRIC frame")
        frame = ET.SubElement(frames, "frame", name=name, dependency=task.dependency, sentence=str(task.sentence))
        unit = ET.SubElement(frame, "lexicalUnit")
        for i in token_ids(task.lexical_unit.start, task.lexical_unit.end):
            ET.SubElement(unit, "token", id=str(i))
        elements = ET.SubElement(frame, "frameElements")
        for arg in task.arguments:
            fe = _WRITE_ROLE_BY_FRAME.get(name, {}).get(arg.role) or _WRITE_ROLE.get(arg.role, arg.role.capitalize())
            ids = token_ids(arg.start, arg.end)
            element = ET.SubElement(elements, "frameElement", type=fe, semanticHead=str(ids[-1]))
            if arg.resolved is not None:
                element.set("resolved", arg.resolved)
            for i in ids:
                ET.SubElement(element, "token", id=str(i))
    ET.indent(root)
    try:
        ET.ElementTree(root).write(Path(path), encoding="utf-8", xml_declaration=True)
    except OSError as exc:
        raise CorpusError(f"{path}: cannot be written ({exc.strerror})") from exc
