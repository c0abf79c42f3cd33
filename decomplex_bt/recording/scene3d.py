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
:class:`SceneChannels` is the event sink that adds these messages after each
recorded world state: the pipeline puts it in front of the run's recording
and live viewers, so the MCAP file and the Foxglove WebSocket stream carry
the same 3D channels (docs/foxglove.md).
"""

from __future__ import annotations

import math
import threading
import time
from typing import Any

from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.sink import EventSink
from decomplex_bt.contract.world import WorldModel
from decomplex_bt.contract.world_state import WorldState
from decomplex_bt.recording.schemas import timestamp
from decomplex_bt.world.layout import (
    OBJECT_HALF,
    ROBOT_HEIGHT,
    ROBOT_RADIUS,
    WALL_HEIGHT,
    WALL_THICKNESS,
    FloorPlan,
    Footprint,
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


def _entity(entity_id: str, stamp: dict[str, int], *, frame: str = WORLD_FRAME, frame_locked: bool = False,
            **primitives: list[dict[str, Any]]) -> dict[str, Any]:
    """A ``foxglove.SceneEntity`` with every primitive list present (empty unless given)."""
    entity: dict[str, Any] = {"timestamp": stamp, "frame_id": frame, "id": entity_id,
                              "lifetime": {"sec": 0, "nsec": 0}, "frame_locked": frame_locked, "metadata": []}
    for kind in ("arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"):
        entity[kind] = primitives.get(kind, [])
    return entity


class SceneBuilder:
    """Foxglove messages of one world: the floor plan once, then each state's changes (not thread-safe)."""

    def __init__(self, world: WorldModel, plan: FloorPlan | None = None) -> None:
        self.world = world
        self.plan = plan or plan_floor(world)
        self._world_key: tuple[Any, ...] | None = None
        self._objects_key: tuple[Any, ...] | None = None

    # -- the three messages ------------------------------------------------------------

    def world_scene(self, state: WorldState, time_ns: int) -> dict[str, Any]:
        """``scene/world``: rooms, walls, furniture (open or closed), fixtures (on or off), people."""
        stamp = timestamp(time_ns)
        entities = []
        for i, room in enumerate(self.plan.rooms.values()):
            cx, cy = room.centre
            floor = _box(_pose(cx, cy, -0.01), (room.size, room.size, 0.02), _FLOORS[i % len(_FLOORS)])
            entities.append(_entity(f"room/{room.name}", stamp, cubes=[floor],
                                    texts=[_label(room.name.replace("_", " "), cx, cy, 0.05)]))
        walls = []
        for wall in self.plan.walls:
            (x0, y0), (x1, y1) = wall.start, wall.end
            length = math.dist(wall.start, wall.end)
            size = (length, WALL_THICKNESS, WALL_HEIGHT) if y0 == y1 else (WALL_THICKNESS, length, WALL_HEIGHT)
            walls.append(_box(_pose((x0 + x1) / 2, (y0 + y1) / 2, WALL_HEIGHT / 2), size, COLOURS["wall"]))
        entities.append(_entity("walls", stamp, cubes=walls))
        for name, fp in self.plan.footprints.items():
            entities.append(self._footprint(name, fp, state, stamp))
        for name, (px, py) in self.plan.people.items():
            body = {"pose": _pose(px, py, PERSON_HEIGHT / 2), "size": _vector(0.4, 0.4, PERSON_HEIGHT),
                    "bottom_scale": 1.0, "top_scale": 1.0, "color": _colour(COLOURS["person"])}
            entities.append(_entity(f"person/{name}", stamp, cylinders=[body],
                                    texts=[_label(name, px, py, PERSON_HEIGHT + 0.2)]))
        return {"deletions": [], "entities": entities}

    def objects_scene(self, state: WorldState, time_ns: int) -> dict[str, Any]:
        """``scene/objects``: every thing at its reported position, and the robot in its own frame."""
        stamp = timestamp(time_ns)
        size = tuple(2 * h for h in OBJECT_HALF)
        entities = []
        for name, obj in state.objects.items():
            if obj.pose is None or len(obj.pose) < 3 or name in self.plan.footprints:
                continue  # fixtures are drawn with the furniture
            x, y, z = obj.pose[:3]
            held = state.robot.holding == name
            colour = COLOURS["held"] if held else (COLOURS["on"] if obj.powered else COLOURS["thing"])
            where = ("held by the robot" if held else f"held by {obj.place}" if obj.relation == "holder"
                     else f"{obj.relation} {obj.place}" if obj.relation else "")
            entity = _entity(f"object/{name}", stamp, cubes=[_box(_pose(x, y, z), size, colour)],  # type: ignore[arg-type]
                             texts=[_label(name.replace("_", " "), x, y, z + 0.15)])
            entity["metadata"] = [{"key": "where", "value": where}]
            entities.append(entity)
        body = {"pose": _pose(0.0, 0.0, ROBOT_HEIGHT / 2), "size": _vector(2 * ROBOT_RADIUS, 2 * ROBOT_RADIUS, ROBOT_HEIGHT),
                "bottom_scale": 1.0, "top_scale": 1.0, "color": _colour(COLOURS["robot"])}
        heading = {"pose": _pose(0.0, 0.0, ROBOT_HEIGHT + 0.02), "shaft_length": ROBOT_RADIUS, "shaft_diameter": 0.05,
                   "head_length": 0.12, "head_diameter": 0.12, "color": _colour(COLOURS["heading"])}
        holding = state.robot.holding
        caption = f"robot ({'holding ' + holding if holding else 'empty-handed'})"
        robot = _entity("robot", stamp, frame=ROBOT_FRAME, frame_locked=True, cylinders=[body], arrows=[heading],
                        texts=[_label(caption, 0.0, 0.0, ROBOT_HEIGHT + 0.35)])
        robot["metadata"] = [{"key": "at", "value": str(state.robot.at)}, {"key": "holding", "value": str(holding)}]
        entities.append(robot)
        return {"deletions": [], "entities": entities}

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

    def _footprint(self, name: str, fp: Footprint, state: WorldState, stamp: dict[str, int]) -> dict[str, Any]:
        place = self.world.places.get(name)
        caption = name.replace("_", " ")
        if place is None:  # a fixture: an appliance standing in a room
            powered = self._powered(name, state)
            colour = COLOURS["on" if powered else "off"]
            caption += " (on)" if powered else " (off)"
        elif place.openable:
            opened = self._opened(name, state)
            colour = COLOURS["open"] if opened else COLOURS["container"]
            caption += " (open)" if opened else " (closed)"
        else:
            colour = COLOURS["furniture"]
        box = _box(_pose(*fp.centre, fp.height / 2, fp.yaw), (fp.width, fp.depth, fp.height), colour)
        return _entity(f"place/{name}", stamp, cubes=[box], texts=[_label(caption, *fp.centre, fp.height + 0.15)])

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

    def _world_signature(self, state: WorldState) -> tuple[Any, ...]:
        return tuple((name, self._opened(name, state) if name in self.world.places else self._powered(name, state))
                     for name in self.plan.footprints)

    def _objects_signature(self, state: WorldState) -> tuple[Any, ...]:
        def cell(v: float) -> int:
            return round(v / _MOVED)

        return (state.robot.holding, state.robot.at, *(
            (name, obj.powered, tuple(cell(v) for v in obj.pose[:3]) if obj.pose else None)
            for name, obj in state.objects.items() if name not in self.plan.footprints))  # fixtures: world scene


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
        self._lock = threading.Lock()

    def record(self, topic: str, message: dict[str, Any], *, log_time_ns: int | None = None) -> None:
        """Pass ``message`` on; after a world state, its scene messages too."""
        self.sink.record(topic, message, log_time_ns=log_time_ns)
        if topic != self.keys.world_state:
            return
        try:
            state = WorldState.from_dict(message)
        except ValueError:
            return  # not a state the scene can draw; it is recorded as it came
        now = log_time_ns or time.time_ns()
        with self._lock:
            scene = self.builder.messages(state, now, self.keys)
        for scene_topic, scene_message in scene:
            self.sink.record(scene_topic, scene_message, log_time_ns=now)
