"""The symbolic world model: rooms, furniture, objects and people, read from a world YAML file.

A world file (docs/worlds.md) lists places (rooms and the furniture in them),
objects (on a surface, inside a container, or standing in a room) and people.
:func:`load_world` reads it with a YAML 1.2 safe loader (so the key ``on`` is
the string "on", not a boolean), validates every entry and builds a frozen
:class:`WorldModel`. Planning grounds words against it, the simulation lays
it out in PyBullet.
"""

from __future__ import annotations

import io
import random
import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from ruamel.yaml import YAML
from ruamel.yaml.error import YAMLError

from decomplex_bt.contract.errors import WorldError

PACKAGE_WORLDS = Path(__file__).resolve().parents[1] / "worlds"
"""Where an installed decomplex_bt keeps its world files (``decomplex_bt/worlds/`` in the wheel)."""

CHECKOUT_WORLDS = Path(__file__).resolve().parents[2] / "worlds"
"""The repository's ``worlds/`` folder, the one source of the shipped worlds (a checkout or an editable install).

setup.py maps it onto the package ``decomplex_bt.worlds`` when a wheel is built,
so the files are installed without a copy in the source tree.
"""

WORLD_SUFFIXES: tuple[str, ...] = (".yaml", ".yml")

_TOP_KEYS = {"name", "robot", "people", "places", "objects", "synonyms"}
_ROBOT_KEYS = {"at"}
_PERSON_KEYS = {"name", "at", "synonyms"}
_PLACE_KEYS = {"name", "type", "in", "surface", "container", "openable", "open", "synonyms"}
_OBJECT_KEYS = {"name", "type", "on", "in", "states", "switchable", "powered", "synonyms", "actually"}

_NAME = re.compile(r"^[a-z][a-z0-9_]*$")


@dataclass(frozen=True)
class Place:
    """A room (``type == "room"``, ``room is None``) or a piece of furniture standing in ``room``."""

    name: str
    type: str
    room: str | None
    surface: bool = False
    container: bool = False
    openable: bool = False
    open: bool | None = None
    synonyms: tuple[str, ...] = ()

    @property
    def is_room(self) -> bool:
        return self.type == "room"


@dataclass(frozen=True)
class WorldObject:
    """A thing the robot can act on: on a surface (``on``), inside a container (``inside``) or in a room.

    ``room`` is always the room the object is in (derived from its place), so
    an appliance that stands in a room has ``on`` and ``inside`` both None.
    """

    name: str
    type: str
    on: str | None
    inside: str | None
    states: tuple[str, ...] = ()
    switchable: bool = False
    powered: bool | None = None
    room: str | None = None
    synonyms: tuple[str, ...] = ()
    #: where the thing really is when the world file's belief (``on``/``in``) is wrong, read only
    #: by the simulation: ``("on", surface)``, ``("in", container)``, or ``("nowhere", "")``
    actually: tuple[str, str] | None = None


@dataclass(frozen=True)
class Person:
    """A person the robot serves, standing at a place (``user`` is the one who speaks)."""

    name: str
    at: str
    synonyms: tuple[str, ...] = ()


def normalize(word: str) -> str:
    """A word or phrase as an entity-name key: lower case, spaces and hyphens as underscores."""
    return re.sub(r"[\s\-]+", "_", word.strip().lower())


def word_forms(word: str) -> set[str]:
    """The normalized word and its naive singular (enough for "mugs", "glasses", "batteries")."""
    w = normalize(word)
    forms = {w}
    if w.endswith("ies") and len(w) > 4:
        forms.add(w[:-3] + "y")
    elif re.search(r"(s|x|ch|sh)es$", w):
        forms.add(w[:-2])
    elif w.endswith("s") and not w.endswith("ss") and len(w) > 3:
        forms.add(w[:-1])
    return forms


@dataclass(frozen=True)
class WorldModel:
    """The whole symbolic world: where the robot starts, the people, places and objects."""

    name: str
    robot_at: str
    people: dict[str, Person]
    places: dict[str, Place]
    objects: dict[str, WorldObject]
    source: Path | None = None
    _index: dict[str, tuple[str, ...]] = field(default_factory=dict, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        index: dict[str, list[str]] = {}
        for name, words in self._words().items():
            for word in words:
                for form in word_forms(word):
                    bucket = index.setdefault(form, [])
                    if name not in bucket:
                        bucket.append(name)
        object.__setattr__(self, "_index", {k: tuple(v) for k, v in index.items()})

    def _words(self) -> dict[str, tuple[str, ...]]:
        words: dict[str, tuple[str, ...]] = {}
        for p in self.places.values():
            words[p.name] = (p.name, p.type, *p.synonyms)
        for o in self.objects.values():
            words[o.name] = (o.name, o.type, *o.synonyms)
        for h in self.people.values():
            words[h.name] = (h.name, *h.synonyms)
        return words

    def has(self, name: str) -> bool:
        """True when ``name`` is a place, an object or a person of this world."""
        return name in self.places or name in self.objects or name in self.people

    def kind_of(self, name: str) -> str:
        """``"room"``, ``"furniture"``, ``"object"`` or ``"person"`` (WorldError if unknown)."""
        if name in self.places:
            return "room" if self.places[name].is_room else "furniture"
        if name in self.objects:
            return "object"
        if name in self.people:
            return "person"
        raise WorldError(f"world {self.name!r} has no entity named {name!r}")

    def room_of(self, entity_name: str) -> str:
        """The room a place, object or person is in (a room is its own room)."""
        kind = self.kind_of(entity_name)
        if kind == "room":
            return entity_name
        if kind == "furniture":
            return self.places[entity_name].room  # type: ignore[return-value]
        if kind == "person":
            return self.room_of(self.people[entity_name].at)
        return self.objects[entity_name].room  # type: ignore[return-value]

    def location_of(self, object_name: str) -> str:
        """The place an object is on or in according to the world file, else its room."""
        if object_name not in self.objects:
            raise WorldError(f"world {self.name!r} has no object named {object_name!r}")
        o = self.objects[object_name]
        return o.on or o.inside or o.room  # type: ignore[return-value]

    def entities_matching(self, word: str) -> list[str]:
        """Entity names the word can refer to: by name, type or synonym, plural-insensitive."""
        out: list[str] = []
        for form in word_forms(word):
            for name in self._index.get(form, ()):
                if name not in out:
                    out.append(name)
        return out

    def initial_state(self) -> dict[str, Any]:
        """The world file's state in the run report's ``final_state`` form (docs/run-report.md)."""
        objects: dict[str, dict[str, Any]] = {}
        for o in self.objects.values():
            entry: dict[str, Any] = {"on": o.on} if o.on else {"in": o.inside or o.room}
            if o.switchable:
                entry["powered"] = bool(o.powered)
            if o.states:  # as the world reports them: sorted words
                entry["states"] = sorted(o.states)
            objects[o.name] = entry
        places = {p.name: {"open": bool(p.open)} for p in self.places.values() if p.openable}
        return {"robot": {"at": self.robot_at, "holding": None}, "objects": objects, "places": places}

    def rooms(self) -> list[str]:
        """Names of the rooms, in file order."""
        return [p.name for p in self.places.values() if p.is_room]

    def to_dict(self) -> dict[str, Any]:
        """The world as the mapping a world file holds (docs/worlds.md); ``load_world`` of its YAML gives it back."""
        places: list[dict[str, Any]] = []
        for p in self.places.values():
            d: dict[str, Any] = {"name": p.name, "type": p.type}
            if p.room:
                d["in"] = p.room
            for key in ("surface", "container", "openable"):
                if getattr(p, key):
                    d[key] = True
            if p.openable:
                d["open"] = bool(p.open)
            if p.synonyms:
                d["synonyms"] = list(p.synonyms)
            places.append(d)
        objects: list[dict[str, Any]] = []
        for o in self.objects.values():
            d = {"name": o.name, "type": o.type}
            d.update({"on": o.on} if o.on else {"in": o.inside or o.room})
            if o.states:
                d["states"] = list(o.states)
            if o.switchable:
                d["switchable"] = True
                d["powered"] = bool(o.powered)
            if o.synonyms:
                d["synonyms"] = list(o.synonyms)
            if o.actually is not None:
                d["actually"] = "none" if o.actually[0] == "nowhere" else {o.actually[0]: o.actually[1]}
            objects.append(d)
        people = []
        for h in self.people.values():
            d = {"name": h.name, "at": h.at}
            if h.synonyms:
                d["synonyms"] = list(h.synonyms)
            people.append(d)
        return {"name": self.name, "robot": {"at": self.robot_at}, "people": people, "places": places, "objects": objects}


# --------------------------------------------------------------------------- loading


def _yaml() -> YAML:
    yaml = YAML(typ="safe", pure=True)
    yaml.version = (1, 2)  # YAML 1.2 core schema: on/off/yes/no stay strings
    return yaml


def shipped_worlds_dir() -> Path | None:
    """The folder of the worlds that ship with decomplex_bt: the installed one, else the checkout's."""
    for folder in (PACKAGE_WORLDS, CHECKOUT_WORLDS):
        if folder.is_dir():
            return folder
    return None


def world_files(folder: Path) -> list[Path]:
    """The world files directly in ``folder``, sorted by name."""
    if not folder.is_dir():
        return []
    return sorted(p for p in folder.iterdir() if p.suffix in WORLD_SUFFIXES and p.is_file())


def world_folders() -> list[Path]:
    """Where a bare world name is looked up, in order: ``./worlds/``, then the shipped worlds."""
    folders = [Path.cwd() / "worlds"]
    shipped = shipped_worlds_dir()
    if shipped is not None and shipped.resolve() != folders[0].resolve():
        folders.append(shipped)
    return folders


def shipped_worlds() -> list[Path]:
    """The world files that ship with decomplex_bt (what ``decomplex-bt worlds`` lists)."""
    shipped = shipped_worlds_dir()
    return world_files(shipped) if shipped is not None else []


def resolve_world_path(name_or_path: str | Path) -> Path:
    """A world file path from a path or a bare name (``apartment`` → ``worlds/apartment.yaml``).

    A path to an existing file is taken as it is. A bare name, with or
    without ``.yaml``, is looked up in ``./worlds/`` first, then in the worlds
    that ship with decomplex_bt, so ``--world apartment`` works from any
    directory once the package is installed.
    """
    given = Path(name_or_path)
    if given.is_file():
        return given
    candidates: list[Path] = []
    if len(given.parts) == 1:
        names = [given.name] if given.suffix in WORLD_SUFFIXES else [given.name + s for s in WORLD_SUFFIXES]
        candidates = [folder / name for folder in world_folders() for name in names]
    for c in candidates:
        if c.is_file():
            return c
    looked = ", ".join(str(c) for c in [given, *candidates])
    raise WorldError(f"world {str(name_or_path)!r} not found (looked at {looked}); "
                     "`decomplex-bt worlds` lists the shipped worlds")


def _shown(value: Any, limit: int = 60) -> str:
    """A value as an error message shows it: its repr, cut to a readable length."""
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


MAX_WORLD_FILE_BYTES = 2 * 1024 * 1024
"""The largest world file read (a generated world of thousands of objects stays far below it)."""

MAX_NESTING = 64
"""How deep a world file's lists and mappings may nest (a real one needs five levels)."""


def _refuse_oversized(text: str, source: str) -> None:
    """WorldError for text too large or nested too deeply to be a world file.

    Checked on the characters before YAML sees them: ruamel's scanner takes
    time that grows with the square of the nesting depth.
    """
    if len(text.encode("utf-8")) > MAX_WORLD_FILE_BYTES:
        raise WorldError(f"{source}: {len(text.encode('utf-8')):,} bytes is too large for a world file "
                         f"(the limit is {MAX_WORLD_FILE_BYTES:,})")
    depth, quote = 0, ""
    for char in text:
        if quote:  # inside a quoted scalar (a stray apostrophe in plain text ends at the line's end)
            quote = "" if char in (quote, "\n") else quote
        elif char in "\"'":
            quote = char
        elif char in "[{":
            depth += 1
            if depth > MAX_NESTING:
                raise WorldError(f"{source}: nested too deeply to be a world file "
                                 f"(more than {MAX_NESTING} levels of [ ] or {{ }})")
        elif char in "]}":
            depth = max(0, depth - 1)


def _refuse_aliases(text: str, source: str) -> None:
    """WorldError when the YAML uses anchors or aliases, or nests deeper than :data:`MAX_NESTING`.

    A world file has no need of either. Aliases nested a few levels deep
    expand to gigabytes ("billion laughs"); the event stream shows them
    before anything is expanded. Thousands of nested brackets cost the
    parser time that grows with the square of the depth; the event stream
    shows the depth after the first few levels.
    """
    depth = 0
    for event in _yaml().parse(io.StringIO(text)):
        kind_of = type(event).__name__
        if kind_of in ("SequenceStartEvent", "MappingStartEvent"):
            depth += 1
            if depth > MAX_NESTING:
                raise WorldError(f"{source}: nested too deeply to be a world file (more than {MAX_NESTING} levels)")
        elif kind_of in ("SequenceEndEvent", "MappingEndEvent"):
            depth -= 1
        if getattr(event, "anchor", None) is not None:
            kind = "alias *" if type(event).__name__ == "AliasEvent" else "anchor &"
            line = event.start_mark.line + 1 if event.start_mark is not None else "?"
            raise WorldError(f"{source}: line {line}: YAML {kind}{str(event.anchor)[:40]} is not allowed in a "
                             "world file; write each entry out in full")


def _parse_yaml(text: str, source: str) -> Any:
    """The YAML document in ``text``; WorldError saying where it is not valid YAML."""
    _refuse_oversized(text, source)
    try:
        _refuse_aliases(text, source)
        return _yaml().load(io.StringIO(text))
    except YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise WorldError(f"{source}: not valid YAML{where}: {getattr(exc, 'problem', None) or exc}") from None
    except RecursionError:  # ruamel's scanner recurses once per nesting level
        raise WorldError(f"{source}: nested too deeply to be a world file") from None


def load_world(path: str | Path) -> WorldModel:
    """Read, validate and build the world in a YAML file (or named ``worlds/<name>.yaml``)."""
    file = resolve_world_path(path)
    try:
        text = file.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise WorldError(f"{file}: cannot read world file: {getattr(exc, 'strerror', None) or exc}") from None
    return world_from_dict(_parse_yaml(text, str(file)), source=file)


def world_from_yaml(text: str, source: str = "<string>") -> WorldModel:
    """Build a world from YAML text (for tests and generated worlds)."""
    return world_from_dict(_parse_yaml(text, source), source=Path(source))


class _Checker:
    """Collects the context (file, entry) for validation messages."""

    def __init__(self, source: Path | None) -> None:
        self.source = str(source) if source is not None else "<world>"
        self.seen: dict[str, str] = {}

    def claim(self, entry: dict[str, Any], where: str) -> str:
        """The entry's name, which no other entry may have."""
        name = self.name(entry, where)
        if name in self.seen:
            raise self.fail(where, f"duplicate name {name!r} (already used by {self.seen[name]})")
        self.seen[name] = where
        return name

    def fail(self, where: str, what: str) -> WorldError:
        return WorldError(f"{self.source}: {where}: {what}")

    def mapping(self, value: Any, where: str, allowed: set[str]) -> dict[str, Any]:
        if not isinstance(value, dict):
            raise self.fail(where, f"expected a mapping, got {type(value).__name__}")
        unknown = sorted(str(k) for k in value if k not in allowed)
        if unknown:
            raise self.fail(where, f"unknown key(s) {', '.join(unknown)} (allowed: {', '.join(sorted(allowed))})")
        return value

    def name(self, entry: dict[str, Any], where: str) -> str:
        if "name" not in entry:
            raise self.fail(where, "missing 'name'")
        return self.word(entry["name"], where, "name", identifier=True)

    def word(self, value: Any, where: str, key: str, identifier: bool = False) -> str:
        if not isinstance(value, str) or not value.strip():
            raise self.fail(where, f"'{key}' must be a non-empty string, got {_shown(value)}")
        if identifier and not _NAME.match(value):
            raise self.fail(where, f"'{key}' {_shown(value)} must be lower case letters, digits and underscores")
        return value

    def flag(self, entry: dict[str, Any], key: str, where: str) -> bool | None:
        value = entry.get(key)
        if value is not None and not isinstance(value, bool):
            raise self.fail(where, f"'{key}' must be true or false, got {_shown(value)}")
        return value

    def words(self, value: Any, where: str, key: str) -> tuple[str, ...]:
        if value is None:
            return ()
        if isinstance(value, str):
            value = [value]
        if not isinstance(value, list):
            raise self.fail(where, f"'{key}' must be a list of strings")
        return tuple(self.word(v, where, key) for v in value)


def _entries(check: _Checker, data: dict[str, Any], key: str) -> list[tuple[str, Any]]:
    """The entries of a top-level list, each with its position (and name) for messages."""
    items = data.get(key) or []
    if not isinstance(items, list):
        raise check.fail(key, "expected a list of entries")
    out = []
    for i, raw in enumerate(items):
        name = raw.get("name") if isinstance(raw, dict) else None
        out.append((f"{key}[{i}]" + (f" ({name})" if isinstance(name, str) else ""), raw))
    return out


def world_from_dict(data: Any, source: Path | None = None) -> WorldModel:
    """Validate a world-file mapping (docs/worlds.md) and build the WorldModel; WorldError names file and entry."""
    check = _Checker(source)
    data = check.mapping(data, "top level", _TOP_KEYS)
    name = check.word(data.get("name", source.stem if source else "world"), "top level", "name")
    places = _read_places(check, data)
    objects = {}
    for where, raw in _entries(check, data, "objects"):
        obj = _read_object(check, where, check.mapping(raw, where, _OBJECT_KEYS), places)
        objects[obj.name] = obj
    people = {}
    for where, raw in _entries(check, data, "people"):
        entry = check.mapping(raw, where, _PERSON_KEYS)
        person = Person(
            name=check.claim(entry, where),
            at=check.word(entry.get("at"), where, "at"),
            synonyms=check.words(entry.get("synonyms"), where, "synonyms"),
        )
        if person.at not in places:
            raise check.fail(where, f"'at: {person.at}' is not a place of this world")
        people[person.name] = person
    robot = check.mapping(data.get("robot") or {}, "robot", _ROBOT_KEYS)
    if "at" not in robot:
        raise check.fail("robot", "missing 'at' (where the robot starts)")
    robot_at = check.word(robot["at"], "robot", "at")
    if robot_at not in places:
        raise check.fail("robot", f"'at: {robot_at}' is not a place of this world")
    _add_synonyms(check, data.get("synonyms") or {}, places, objects, people)
    return WorldModel(name=name, robot_at=robot_at, people=people, places=places, objects=objects, source=source)


def _read_places(check: _Checker, data: dict[str, Any]) -> dict[str, Place]:
    """The places; rooms are known first, so furniture may name a room listed after it."""
    entries = []
    for where, raw in _entries(check, data, "places"):
        entry = check.mapping(raw, where, _PLACE_KEYS)
        check.claim(entry, where)
        entries.append((where, entry))
    rooms = {e["name"] for _, e in entries if e.get("type") == "room"}
    places: dict[str, Place] = {}
    for where, entry in entries:
        if "type" not in entry:
            raise check.fail(where, "missing 'type' (use 'room' for a room)")
        ptype = check.word(entry["type"], where, "type")
        surface, container, openable = (bool(check.flag(entry, k, where)) for k in ("surface", "container", "openable"))
        is_open = check.flag(entry, "open", where)
        room = None
        if ptype == "room":
            if "in" in entry:
                raise check.fail(where, "a room cannot be 'in' another place")
            if surface or container or openable:
                raise check.fail(where, "a room cannot be a surface, a container or openable")
        else:
            if "in" not in entry:
                raise check.fail(where, "furniture needs 'in: <room>'")
            room = check.word(entry["in"], where, "in")
            if room not in rooms:
                raise check.fail(where, f"'in: {room}' is not a room of this world")
        if is_open is not None and not openable:
            raise check.fail(where, "'open' is given but the place is not 'openable: true'")
        places[entry["name"]] = Place(
            name=entry["name"],
            type=ptype,
            room=room,
            surface=surface,
            container=container,
            openable=openable,
            open=(bool(is_open) if openable else None),
            synonyms=check.words(entry.get("synonyms"), where, "synonyms"),
        )
    return places


def _read_object(check: _Checker, where: str, entry: dict[str, Any], places: dict[str, Place]) -> WorldObject:
    """One object: on a surface, in a container, or (an appliance) standing in a room."""
    oname = check.claim(entry, where)
    if "on" in entry and "in" in entry:
        raise check.fail(where, "an object is either 'on' a surface or 'in' a container or room, not both")
    on = inside = None
    if "on" in entry:
        on = check.word(entry["on"], where, "on")
        if on not in places or not places[on].surface:
            raise check.fail(where, f"'on: {on}' is not a surface of this world (surfaces need 'surface: true')")
        room = places[on].room
    elif "in" in entry:
        target = check.word(entry["in"], where, "in")
        if target not in places or not (places[target].is_room or places[target].container):
            raise check.fail(where, f"'in: {target}' is neither a room nor a container of this world")
        room = target if places[target].is_room else places[target].room
        inside = None if places[target].is_room else target
    else:
        raise check.fail(where, "needs 'on: <surface>' or 'in: <container or room>'")
    switchable = bool(check.flag(entry, "switchable", where))
    powered = check.flag(entry, "powered", where)
    if powered is not None and not switchable:
        raise check.fail(where, "'powered' is given but the object is not 'switchable: true'")
    return WorldObject(
        actually=_read_actually(check, where, entry.get("actually"), places),
        name=oname,
        type=check.word(entry.get("type", oname), where, "type"),
        on=on,
        inside=inside,
        states=check.words(entry.get("states"), where, "states"),
        switchable=switchable,
        powered=(bool(powered) if switchable else None),
        room=room,
        synonyms=check.words(entry.get("synonyms"), where, "synonyms"),
    )


def _read_actually(check: _Checker, where: str, value: Any, places: dict[str, Place]) -> tuple[str, str] | None:
    """An object's ``actually``: ``none`` (it is not in the world at all) or ``{on: <surface>}`` /
    ``{in: <container>}`` (it is there instead of where the world file says); None when absent."""
    if value is None:
        return None
    if value == "none":
        return ("nowhere", "")
    if not isinstance(value, dict) or len(value) != 1 or next(iter(value)) not in ("on", "in"):
        raise check.fail(where, f"'actually' must be none, {{on: <surface>}} or {{in: <container>}}, got {_shown(value)}")
    relation, place = next(iter(value.items()))
    place = check.word(place, where, f"actually.{relation}")
    fits = place in places and (places[place].surface if relation == "on" else places[place].container)
    if not fits:
        kind = "surface" if relation == "on" else "container"
        raise check.fail(where, f"'actually: {{{relation}: {place}}}' is not a {kind} of this world")
    return (relation, place)


def _add_synonyms(check: _Checker, extra: Any, places: dict[str, Place], objects: dict[str, WorldObject],
                  people: dict[str, Person]) -> None:
    """The top-level ``synonyms:`` mapping, added to the entities it names."""
    if not isinstance(extra, dict):
        raise check.fail("synonyms", "expected a mapping from entity name to a list of words")
    for entity, words in extra.items():
        where = f"synonyms ({entity})"
        more = check.words(words, where, "synonyms")
        tables: tuple[dict[str, Any], ...] = (places, objects, people)  # each entry a frozen dataclass with synonyms
        table = next((t for t in tables if entity in t), None)
        if table is None:
            raise check.fail(where, f"{_shown(entity)} is not a place, object or person of this world")
        table[entity] = replace(table[entity], synonyms=table[entity].synonyms + more)


# --------------------------------------------------------------------------- generated worlds

_GEN_FURNITURE = (
    ("table", {"surface": True}),
    ("shelf", {"surface": True}),
    ("counter", {"surface": True}),
    ("drawer", {"container": True, "openable": True, "open": False}),
    ("cupboard", {"container": True, "openable": True, "open": False}),
)
_GEN_THINGS = ("box", "ball", "cup", "plate", "tool", "bag", "can", "jar", "card", "toy")


def generate_world(n_rooms: int = 20, n_objects: int = 200, seed: int = 0, base: WorldModel | None = None) -> WorldModel:
    """A large world for benchmarks: ``n_rooms`` rooms with furniture and ``n_objects`` objects.

    With ``base`` (e.g. the apartment) the generated rooms and objects are
    added to it, so the base world's instructions still ground and plan in a
    much larger world. Deterministic for a seed.
    """
    rng = random.Random(seed)
    data: dict[str, Any] = base.to_dict() if base is not None else {
        "name": f"generated_{n_rooms}x{n_objects}",
        "robot": {"at": "room_0"},
        "people": [{"name": "user", "at": "room_0"}],
        "places": [],
        "objects": [],
    }
    if base is not None:
        data["name"] = f"{base.name}_plus_{n_rooms}x{n_objects}"
    surfaces: list[str] = []
    containers: list[str] = []
    for r in range(n_rooms):
        room = f"room_{r}"
        data["places"].append({"name": room, "type": "room"})
        for kind, flags in _GEN_FURNITURE:
            fname = f"{kind}_{r}"
            data["places"].append({"name": fname, "type": f"gen_{kind}", "in": room, **flags})
            (surfaces if flags.get("surface") else containers).append(fname)
    for i in range(n_objects):
        thing = _GEN_THINGS[i % len(_GEN_THINGS)]
        entry: dict[str, Any] = {"name": f"{thing}_{i}", "type": f"gen_{thing}"}
        if rng.random() < 0.7:
            entry["on"] = rng.choice(surfaces)
        else:
            entry["in"] = rng.choice(containers)
        data["objects"].append(entry)
    return world_from_dict(data, source=None)
