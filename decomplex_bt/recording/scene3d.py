"""The world as a Foxglove 3D scene, drawn from the state the world publishes.

:class:`SceneBuilder` turns a world file's floor plan (rooms, walls,
furniture, fixtures and people, :mod:`decomplex_bt.world.layout`) and each
world state message (:class:`~decomplex_bt.contract.world_state.WorldState`:
the robot's pose, where every thing is, what is held, open, switched on)
into Foxglove's well-known messages:

==================  =====================================================  ==========================
topic               what                                                   sent
==================  =====================================================  ==========================
``scene/world``     floor patch per room, walls, furniture (open ones      first state, then when a
                    lighter), fixtures (yellow on, grey off), people       place opens/closes or a
                                                                           fixture is switched
``scene/objects``   every thing as a small box (orange while held, yellow  first state, then when a
                    when a powered appliance), the robot (frame robot)     thing moves, is held or
                                                                           switched
``tf``              the ``world`` → ``robot`` frame transform               every state
==================  =====================================================  ==========================

Every SceneUpdate holds its whole topic (no entity depends on an older
message), so Foxglove draws the right scene at any point of a recording.
What a state does not change is not made again: rooms, walls, people and
each look of the furniture come from the world's :class:`SceneTemplate`
(made once per world), a thing's entity is kept while it stays put, and
each entity's JSON is made with it, so a SceneUpdate is an
:class:`~decomplex_bt.contract.sink.EncodedMessage` assembled from pieces.
:class:`SceneChannels` is the event sink that adds these messages after each
recorded world state: the pipeline puts it in front of the run's recording
and live viewers, so the MCAP file and the Foxglove WebSocket stream carry
the same 3D channels (docs/foxglove.md).
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass
from typing import Any

from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.sink import EncodedMessage, EventSink
from decomplex_bt.contract.world import WorldModel
from decomplex_bt.contract.world_state import ObjectState, StateReader, WorldState
from decomplex_bt.recording.recorder import encode_message
from decomplex_bt.recording.schemas import timestamp
from decomplex_bt.world.layout import (
    OBJECT_HALF,
    ROBOT_HEIGHT,
    ROBOT_RADIUS,
    WALL_HEIGHT,
    WALL_THICKNESS,
    FloorPlan,
    Footprint,
    Room,
    plan_floor,
)

WORLD_FRAME = "world"
ROBOT_FRAME = "robot"

Colour = tuple[float, float, float, float]
#: the scene's colours (RGBA, 0..1)
COLOURS: dict[str, Colour] = {
    "wall": (0.55, 0.55, 0.58, 1.0),
    "furniture": (0.55, 0.40, 0.26, 1.0),
    "container": (0.45, 0.33, 0.24, 1.0),
    "open": (0.80, 0.68, 0.50, 0.55),  # an opened container or door: lighter, see-through
    "on": (1.00, 0.85, 0.20, 1.0),  # a powered appliance
    "off": (0.30, 0.30, 0.32, 1.0),
    "person": (0.30, 0.55, 0.85, 1.0),
    "thing": (0.20, 0.65, 0.45, 1.0),
    "held": (1.00, 0.45, 0.10, 1.0),
    "robot": (0.85, 0.85, 0.90, 1.0),
    "heading": (0.90, 0.20, 0.20, 1.0),
    "label": (1.0, 1.0, 1.0, 1.0),
}
_FLOORS: tuple[Colour, ...] = ((0.93, 0.90, 0.82, 1.0), (0.84, 0.90, 0.84, 1.0), (0.86, 0.86, 0.94, 1.0),
                               (0.94, 0.86, 0.86, 1.0), (0.88, 0.92, 0.94, 1.0), (0.92, 0.92, 0.86, 1.0))
PERSON_HEIGHT = 1.7
_MOVED = 0.01  # metres a thing must move for the objects topic to be sent again


def _vector(x: float, y: float, z: float) -> dict[str, float]:
    return {"x": round(x, 4), "y": round(y, 4), "z": round(z, 4)}  # a tenth of a millimetre: short JSON


def _quaternion(yaw: float) -> dict[str, float]:
    return {"x": 0.0, "y": 0.0, "z": round(math.sin(yaw / 2), 6), "w": round(math.cos(yaw / 2), 6)}


def _pose(x: float = 0.0, y: float = 0.0, z: float = 0.0, yaw: float = 0.0) -> dict[str, Any]:
    return {"position": _vector(x, y, z), "orientation": _quaternion(yaw)}


def _colour(rgba: Colour) -> dict[str, float]:
    return dict(zip("rgba", rgba))


def _box(pose: dict[str, Any], size: tuple[float, float, float], colour: Colour) -> dict[str, Any]:
    return {"pose": pose, "size": _vector(*size), "color": _colour(colour)}


def _label(text: str, x: float, y: float, z: float) -> dict[str, Any]:
    return {"pose": _pose(x, y, z), "billboard": True, "font_size": 14.0, "scale_invariant": True,
            "color": _colour(COLOURS["label"]), "text": text}


_PRIMITIVES = ("arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models")
_FOREVER = {"sec": 0, "nsec": 0}

@dataclass(frozen=True)
class Body:
    """A ``foxglove.SceneEntity`` without its timestamp, and its JSON: what stays the same from one message to the next."""

    fields: dict[str, Any]
    json: bytes  # the fields' compact JSON, without its opening brace (the timestamp goes first)


def _body(entity_id: str, *, frame: str = WORLD_FRAME, frame_locked: bool = False,
          metadata: list[dict[str, str]] | None = None, **primitives: list[dict[str, Any]]) -> Body:
    """A scene entity's :class:`Body`, with every primitive list present (empty unless given)."""
    fields: dict[str, Any] = {"frame_id": frame, "id": entity_id, "lifetime": _FOREVER, "frame_locked": frame_locked,
                              "metadata": metadata or []}
    for kind in _PRIMITIVES:
        fields[kind] = primitives.get(kind, [])
    return Body(fields, encode_message(fields)[1:])


def _stamped(bodies: list[Body], stamp: dict[str, int]) -> EncodedMessage:
    """A whole ``foxglove.SceneUpdate`` of ``bodies``, each entity stamped with ``stamp``, with its JSON.

    The bodies are shared between messages and their JSON is made once:
    a message costs its stamp, not its encoding.
    """
    head = b'{"timestamp":' + encode_message(stamp) + b","
    return EncodedMessage({"deletions": [], "entities": [{"timestamp": stamp, **body.fields} for body in bodies]},
                          b'{"deletions":[],"entities":[' + b",".join(head + body.json for body in bodies) + b"]}")


class SceneTemplate:
    """What one world's scene is made of that no state changes: built once per world, shared by its runs.

    Rooms, walls and people never change; each piece of furniture and each
    fixture has one body per look (open or closed, on or off), made the
    first time it is needed. Thread-safe (a body made twice is the same body).
    """

    def __init__(self, world: WorldModel, plan: FloorPlan | None = None) -> None:
        self.world = world
        self.plan = plan or plan_floor(world)
        self.rooms = [self._room(i, room) for i, room in enumerate(self.plan.rooms.values())]
        self.walls = self._walls()
        self.people = [self._person(name, px, py) for name, (px, py) in self.plan.people.items()]
        self._looks: dict[tuple[str, bool], Body] = {}
        # What the world's runs share, so a run's first state costs no more than the others: each
        # thing's last body (name: what it was made from, body), its last cell (name: state, where to
        # the centimetre) and the states read (an object entry that did not change is not parsed again).
        # Runs that overlap only make a body or cell again (every entry is checked before it is used).
        self.things: dict[str, tuple[tuple[Any, ...], Body]] = {}
        self.cells: dict[str, tuple[ObjectState, tuple[Any, ...]]] = {}
        self.reader = StateReader()

    def footprint(self, name: str, on_or_open: bool) -> Body:
        """The body of furniture or a fixture, drawn open/on (True) or closed/off (False)."""
        body = self._looks.get((name, on_or_open))
        if body is None:
            body = self._looks.setdefault((name, on_or_open), self._footprint(name, on_or_open))
        return body

    def _room(self, i: int, room: Room) -> Body:
        cx, cy = room.centre
        floor = _box(_pose(cx, cy, -0.01), (room.size, room.size, 0.02), _FLOORS[i % len(_FLOORS)])
        return _body(f"room/{room.name}", cubes=[floor], texts=[_label(room.name.replace("_", " "), cx, cy, 0.05)])

    def _walls(self) -> Body:
        walls = []
        for wall in self.plan.walls:
            (x0, y0), (x1, y1) = wall.start, wall.end
            length = math.dist(wall.start, wall.end)
            size = (length, WALL_THICKNESS, WALL_HEIGHT) if y0 == y1 else (WALL_THICKNESS, length, WALL_HEIGHT)
            walls.append(_box(_pose((x0 + x1) / 2, (y0 + y1) / 2, WALL_HEIGHT / 2), size, COLOURS["wall"]))
        return _body("walls", cubes=walls)

    def _person(self, name: str, px: float, py: float) -> Body:
        body = {"pose": _pose(px, py, PERSON_HEIGHT / 2), "size": _vector(0.4, 0.4, PERSON_HEIGHT),
                "bottom_scale": 1.0, "top_scale": 1.0, "color": _colour(COLOURS["person"])}
        return _body(f"person/{name}", cylinders=[body], texts=[_label(name, px, py, PERSON_HEIGHT + 0.2)])

    def _footprint(self, name: str, on_or_open: bool) -> Body:
        fp: Footprint = self.plan.footprints[name]
        place = self.world.places.get(name)
        caption = name.replace("_", " ")
        if place is None:  # a fixture: an appliance standing in a room
            colour = COLOURS["on" if on_or_open else "off"]
            caption += " (on)" if on_or_open else " (off)"
        elif place.openable:
            colour = COLOURS["open"] if on_or_open else COLOURS["container"]
            caption += " (open)" if on_or_open else " (closed)"
        else:
            colour = COLOURS["furniture"]
        box = _box(_pose(*fp.centre, fp.height / 2, fp.yaw), (fp.width, fp.depth, fp.height), colour)
        return _body(f"place/{name}", cubes=[box], texts=[_label(caption, *fp.centre, fp.height + 0.15)])


#: the last few worlds' templates, by identity (a service runs every instruction in one world)
_TEMPLATES: list[SceneTemplate] = []
_TEMPLATES_KEPT = 4
_templates_lock = threading.Lock()


def scene_template(world: WorldModel) -> SceneTemplate:
    """The :class:`SceneTemplate` of ``world`` (this very object), made on first use."""
    with _templates_lock:
        for template in _TEMPLATES:
            if template.world is world:
                return template
        template = SceneTemplate(world)
        _TEMPLATES.insert(0, template)
        del _TEMPLATES[_TEMPLATES_KEPT:]
        return template


class SceneBuilder:
    """Foxglove messages of one world: the floor plan once, then each state's changes (not thread-safe).

    Every entity is made from its world's :class:`SceneTemplate` or, for
    things and the robot, from the last body made for it while the thing
    stayed put: a state costs its comparison, not a new scene.
    """

    def __init__(self, world: WorldModel, plan: FloorPlan | None = None) -> None:
        self.world = world
        self.template = scene_template(world) if plan is None else SceneTemplate(world, plan)
        self.plan = self.template.plan
        self._world_key: tuple[Any, ...] | None = None
        self._objects_key: tuple[Any, ...] | None = None
        self._things = self.template.things  # name: (what it was made from, body), shared by the world's runs
        self._robot: tuple[tuple[Any, ...], Body] | None = None
        self._cells = self.template.cells  # name: (state, where to the centimetre), shared by the world's runs

    # -- the three messages ------------------------------------------------------------

    def world_scene(self, state: WorldState, time_ns: int) -> dict[str, Any]:
        """``scene/world``: rooms, walls, furniture (open or closed), fixtures (on or off), people."""
        t = self.template
        looks = [t.footprint(name, look) for name, look in self._world_signature(state)]
        return _stamped([*t.rooms, t.walls, *looks, *t.people], timestamp(time_ns))

    def objects_scene(self, state: WorldState, time_ns: int) -> dict[str, Any]:
        """``scene/objects``: every thing at its reported position, and the robot in its own frame."""
        bodies = []
        holding = state.robot.holding
        for name, obj in state.objects.items():
            if obj.pose is None or len(obj.pose) < 3 or name in self.plan.footprints:
                continue  # fixtures are drawn with the furniture
            made_from = (obj.pose[:3], holding == name, obj.powered, obj.relation, obj.place)
            known = self._things.get(name)
            if known is None or known[0] != made_from:
                known = self._things[name] = (made_from, self._thing(name, obj, holding == name))
            bodies.append(known[1])
        robot_from = (state.robot.at, holding)
        if self._robot is None or self._robot[0] != robot_from:
            self._robot = (robot_from, self._robot_body(state.robot.at, holding))
        bodies.append(self._robot[1])
        return _stamped(bodies, timestamp(time_ns))

    def transform(self, state: WorldState, time_ns: int) -> dict[str, Any] | None:
        """``tf``: the robot's frame in the world (None when the state has no robot pose)."""
        pose = state.robot.pose
        if pose is None or len(pose) < 3:
            return None
        x, y, yaw = pose[:3]
        return {"timestamp": timestamp(time_ns), "parent_frame_id": WORLD_FRAME, "child_frame_id": ROBOT_FRAME,
                "translation": _vector(x, y, 0.0), "rotation": _quaternion(yaw)}

    def messages(self, state: WorldState, time_ns: int, keys: RobotKeys) -> list[tuple[str, dict[str, Any]]]:
        """The (topic, message) pairs this state calls for: the transform always, each scene when it changed."""
        out: list[tuple[str, dict[str, Any]]] = []
        world_key = self._world_signature(state)
        if world_key != self._world_key:
            self._world_key = world_key
            out.append((keys.scene_world, self.world_scene(state, time_ns)))
        objects_key = self._objects_signature(state)
        if objects_key != self._objects_key:
            self._objects_key = objects_key
            out.append((keys.scene_objects, self.objects_scene(state, time_ns)))
        transform = self.transform(state, time_ns)
        if transform is not None:
            out.append((keys.tf, transform))
        return out

    # -- pieces ------------------------------------------------------------------------

    @staticmethod
    def _thing(name: str, obj: ObjectState, held: bool) -> Body:
        x, y, z = obj.pose[:3]  # type: ignore[index]
        colour = COLOURS["held"] if held else (COLOURS["on"] if obj.powered else COLOURS["thing"])
        where = ("held by the robot" if held else f"held by {obj.place}" if obj.relation == "holder"
                 else f"{obj.relation} {obj.place}" if obj.relation else "")
        size = (2 * OBJECT_HALF[0], 2 * OBJECT_HALF[1], 2 * OBJECT_HALF[2])
        return _body(f"object/{name}", cubes=[_box(_pose(x, y, z), size, colour)],
                     texts=[_label(name.replace("_", " "), x, y, z + 0.15)],
                     metadata=[{"key": "where", "value": where}])

    @staticmethod
    def _robot_body(at: str | None, holding: str | None) -> Body:
        body = {"pose": _pose(0.0, 0.0, ROBOT_HEIGHT / 2), "size": _vector(2 * ROBOT_RADIUS, 2 * ROBOT_RADIUS, ROBOT_HEIGHT),
                "bottom_scale": 1.0, "top_scale": 1.0, "color": _colour(COLOURS["robot"])}
        heading = {"pose": _pose(0.0, 0.0, ROBOT_HEIGHT + 0.02), "shaft_length": ROBOT_RADIUS, "shaft_diameter": 0.05,
                   "head_length": 0.12, "head_diameter": 0.12, "color": _colour(COLOURS["heading"])}
        caption = f"robot ({'holding ' + holding if holding else 'empty-handed'})"
        return _body("robot", frame=ROBOT_FRAME, frame_locked=True, cylinders=[body], arrows=[heading],
                     texts=[_label(caption, 0.0, 0.0, ROBOT_HEIGHT + 0.35)],
                     metadata=[{"key": "at", "value": str(at)}, {"key": "holding", "value": str(holding)}])

    def _powered(self, name: str, state: WorldState) -> bool:
        obj = state.objects.get(name)
        if obj is not None and obj.powered is not None:
            return obj.powered
        return bool(self.world.objects[name].powered) if name in self.world.objects else False

    def _opened(self, name: str, state: WorldState) -> bool:
        place = state.places.get(name)
        if place is not None and place.open is not None:
            return place.open
        return bool(self.world.places[name].open)

    def _world_signature(self, state: WorldState) -> tuple[tuple[str, bool], ...]:
        """Each footprint's look: open (a place) or on (a fixture)."""
        return tuple((name, self._opened(name, state) if name in self.world.places else self._powered(name, state))
                     for name in self.plan.footprints)

    def _objects_signature(self, state: WorldState) -> tuple[Any, ...]:
        """What the objects scene shows, to the centimetre (fixtures are in the world scene)."""
        cells = []
        for name, obj in state.objects.items():
            if name in self.plan.footprints:
                continue
            known = self._cells.get(name)
            if known is None or known[0] is not obj:  # a state read again (StateReader) is the same object
                pose = None if not obj.pose else tuple(round(v / _MOVED) for v in obj.pose[:3])
                known = self._cells[name] = (obj, (name, obj.powered, pose))
            cells.append(known[1])
        return (state.robot.holding, state.robot.at, *cells)


class SceneChannels:
    """An event sink in front of another that adds the 3D scene after every recorded world state.

    Everything recorded passes through unchanged; a message on
    ``keys.world_state`` is followed by the ``scene/world``,
    ``scene/objects`` and ``tf`` messages it calls for (:class:`SceneBuilder`),
    with the same log time. Thread-safe.
    """

    def __init__(self, sink: EventSink, world: WorldModel, keys: RobotKeys) -> None:
        self.sink, self.keys = sink, keys
        self.builder = SceneBuilder(world)
        self._reader = self.builder.template.reader  # shared by the world's runs (see SceneTemplate)
        self._lock = threading.Lock()

    def record(self, topic: str, message: dict[str, Any], *, log_time_ns: int | None = None) -> None:
        """Pass ``message`` on; after a world state, its scene messages too."""
        self.sink.record(topic, message, log_time_ns=log_time_ns)
        if topic != self.keys.world_state:
            return
        now = log_time_ns or time.time_ns()
        with self._lock:
            try:
                state = self._reader.read(message)
            except ValueError:
                return  # not a state the scene can draw; it is recorded as it came
            scene = self.builder.messages(state, now, self.keys)
        for scene_topic, scene_message in scene:
            self.sink.record(scene_topic, scene_message, log_time_ns=now)
