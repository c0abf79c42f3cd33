"""The PyBullet scene of a world: bodies for the floor plan, furniture, containers, objects and the robot.

A :class:`Scene` owns one PyBullet physics client in DIRECT mode (headless,
never the GUI). Furniture and fixtures are static boxes; containers are
multibodies whose door (revolute joint) or drawer front (prismatic joint)
opens and closes; objects are small dynamic boxes; the robot is a kinematic
cylinder with a gripper point in front of it. Where an object *is* (on a
surface, in a container, in a room) is always read back from the bodies'
positions: :meth:`Scene.locate` is the robot's perception. An object whose
world-file entry says where it ``actually`` is (docs/worlds.md) is laid out
there instead, or not at all (``actually: none``): the world file is the
robot's belief, the scene is what it finds.
"""

from __future__ import annotations

import importlib
import math
import os
import sys
from dataclasses import dataclass
from types import ModuleType

from decomplex_bt.contract.errors import WorldError


def _import_pybullet() -> ModuleType:
    """Import pybullet without the "pybullet build time" banner its C extension writes to stderr.

    The banner would be a second line after a command's one-line error, and
    noise in every run; fd 2 points at /dev/null for the import only.
    """
    if "pybullet" in sys.modules:
        return sys.modules["pybullet"]
    sys.stderr.flush()
    try:
        saved = os.dup(2)
    except OSError:  # no stderr to protect
        return importlib.import_module("pybullet")
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 2)
        return importlib.import_module("pybullet")
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(devnull)


p = _import_pybullet()
from decomplex_bt.contract.world import WorldModel  # noqa: E402  (after pybullet's quiet import)
from decomplex_bt.world.layout import (  # noqa: E402
    OBJECT_HALF,
    ROBOT_HEIGHT,
    ROBOT_RADIUS,
    WALL_HEIGHT,
    WALL_THICKNESS,
    FloorPlan,
    Footprint,
    Pose2D,
    plan_floor,
)

OBJECT_MASS = 0.2
PANEL = 0.03  # thickness of container walls and doors
DOOR_OPEN_ANGLE = 1.6  # rad
DRAWER_TRAVEL = 0.35  # m
GRIPPER_OFFSET = (0.35, 0.0, 0.85)  # from the base centre, in the robot's frame
HAND_HEIGHT = 1.0  # where a person holds what they are handed
SPOT_PITCH = 0.12
_ON_TOLERANCE = 0.03


def _quat(yaw: float) -> tuple[float, float, float, float]:
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def _yaw(quat: tuple[float, ...]) -> float:
    x, y, z, w = quat
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


@dataclass(frozen=True)
class Opening:
    """The joint that opens a container or door: which body, its joint and its open position."""

    body: int
    joint: int
    open_position: float

    def is_open(self, position: float) -> bool:
        return abs(position) > abs(self.open_position) / 2


@dataclass(frozen=True)
class Location:
    """Where perception finds an object: ``("on", surface)``, ``("in", container or room)``, ``("holder", who)``,
    or ``("nowhere", "")`` for an object the world file lists that is not in the scene."""

    relation: str
    place: str

    def as_state(self) -> dict[str, str]:
        return {self.relation: self.place}


class Scene:
    """The bodies of one world in one PyBullet DIRECT client; closed with :meth:`close`."""

    def __init__(self, world: WorldModel, *, time_step: float = 1 / 60) -> None:
        self.world = world
        self.plan: FloorPlan = plan_floor(world)
        self.client = p.connect(p.DIRECT)
        if self.client < 0:
            raise WorldError("PyBullet could not start a DIRECT physics client")
        self._shapes: dict[tuple[float, float, float], int] = {}
        self.bodies: dict[str, int] = {}
        self.openings: dict[str, Opening] = {}
        self.holders: dict[str, str] = {}  # object -> who holds it ("robot" or a person)
        self._grips: dict[str, int] = {}  # object -> constraint id
        self._furniture_by_room: dict[str, tuple[list[str], list[str]]] = {room: ([], []) for room in self.plan.rooms}
        for place in world.places.values():
            if place.container or place.surface:
                self._furniture_by_room[place.room][0 if place.container else 1].append(place.name)  # type: ignore[index]
        try:
            p.setGravity(0, 0, -9.81, physicsClientId=self.client)
            p.setPhysicsEngineParameter(fixedTimeStep=time_step, numSubSteps=1, physicsClientId=self.client)
            self._build()
        except Exception:
            self.close()
            raise

    # ------------------------------------------------------------------ building

    def _call(self, fn, *args, **kwargs):
        return fn(*args, physicsClientId=self.client, **kwargs)

    def _box_shape(self, half: tuple[float, float, float]) -> int:
        key = (round(half[0], 4), round(half[1], 4), round(half[2], 4))
        if key not in self._shapes:
            self._shapes[key] = self._call(p.createCollisionShape, p.GEOM_BOX, halfExtents=list(key))
        return self._shapes[key]

    def _static_box(self, half: tuple[float, float, float], centre: tuple[float, float, float], yaw: float = 0.0) -> int:
        return self._call(p.createMultiBody, 0, self._box_shape(half), -1, list(centre), _quat(yaw))

    def _build(self) -> None:
        floor = self._call(p.createCollisionShape, p.GEOM_PLANE)
        self._call(p.createMultiBody, 0, floor, -1, [0, 0, 0])
        for wall in self.plan.walls:
            (x0, y0), (x1, y1) = wall.start, wall.end
            length = math.dist(wall.start, wall.end)
            half = (length / 2, WALL_THICKNESS / 2, WALL_HEIGHT / 2) if y0 == y1 else (WALL_THICKNESS / 2, length / 2, WALL_HEIGHT / 2)
            self._static_box(half, ((x0 + x1) / 2, (y0 + y1) / 2, WALL_HEIGHT / 2))
        for name, fp in self.plan.footprints.items():
            place = self.world.places.get(name)
            if place is not None and place.openable:
                self.bodies[name] = self._openable(fp, container=place.container, drawer=place.type == "drawer")
                self.set_opening(name, 1.0 if place.open else 0.0)
            else:
                self.bodies[name] = self._static_box((fp.width / 2, fp.depth / 2, fp.height / 2), (*fp.centre, fp.height / 2), fp.yaw)
        robot_shape = self._call(p.createCollisionShape, p.GEOM_CYLINDER, radius=ROBOT_RADIUS, height=ROBOT_HEIGHT)
        self.robot = self._call(p.createMultiBody, 0, robot_shape, -1, [0, 0, ROBOT_HEIGHT / 2])
        start = self.plan.approach(self.world.robot_at)
        self.set_robot_pose(start)
        placed: dict[str, list[tuple[float, float, float]]] = {}
        for obj in self.world.objects.values():
            if obj.name in self.bodies:  # a fixture, laid out as a footprint
                continue
            where = obj.on or obj.inside
            if obj.actually is not None:
                if obj.actually[0] == "nowhere":
                    continue  # believed to be somewhere, but not in the world
                where = obj.actually[1]
            if where is None:
                spot = (*self.plan.floor_items[obj.name], OBJECT_HALF[2] + 0.002)
            else:
                spot = self.free_spot(where, taken=placed.setdefault(where, []))
                placed[where].append(spot)
            body = self._call(p.createMultiBody, OBJECT_MASS, self._box_shape(OBJECT_HALF), -1, list(spot))
            self._call(p.changeDynamics, body, -1, lateralFriction=0.9, rollingFriction=0.001)
            self.bodies[obj.name] = body

    def _openable(self, fp: Footprint, *, container: bool, drawer: bool) -> int:
        """A container carcass (bottom, top, back, sides) or a door post, with a door or drawer front."""
        w, d, h = fp.width, fp.depth, fp.height
        t = PANEL
        if container:
            parts = [
                ((w / 2, d / 2, t / 2), (0, 0, t / 2)),
                ((w / 2, d / 2, t / 2), (0, 0, h - t / 2)),
                ((w / 2, t / 2, h / 2), (0, -d / 2 + t / 2, h / 2)),
                ((t / 2, d / 2, h / 2), (-w / 2 + t / 2, 0, h / 2)),
                ((t / 2, d / 2, h / 2), (w / 2 - t / 2, 0, h / 2)),
            ]
        else:  # a door in its frame: only a post beside the hinge
            parts = [((t, t, h / 2), (-w / 2 - t, 0, h / 2))]
        base = self._call(
            p.createCollisionShapeArray,
            shapeTypes=[p.GEOM_BOX] * len(parts),
            halfExtents=[list(half) for half, _ in parts],
            collisionFramePositions=[list(pos) for _, pos in parts],
        )
        front_y = d / 2 + t / 2 + 0.005 if container else 0.0
        panel_half = [w / 2, t / 2, h / 2 - 0.01]  # clear of the floor
        if drawer:
            panel = self._call(p.createCollisionShape, p.GEOM_BOX, halfExtents=panel_half)
            link_pos, joint, axis = [0, front_y, h / 2], p.JOINT_PRISMATIC, [0, 1, 0]
        else:  # hinged on the left edge; the panel reaches along +x from the hinge
            panel = self._call(
                p.createCollisionShape, p.GEOM_BOX, halfExtents=panel_half, collisionFramePosition=[w / 2, 0, 0]
            )
            link_pos, joint, axis = [-w / 2, front_y, h / 2], p.JOINT_REVOLUTE, [0, 0, 1]
        body = self._call(
            p.createMultiBody,
            baseMass=0,
            baseCollisionShapeIndex=base,
            basePosition=[fp.centre[0], fp.centre[1], 0],
            baseOrientation=_quat(fp.yaw),
            linkMasses=[1.0],
            linkCollisionShapeIndices=[panel],
            linkVisualShapeIndices=[-1],
            linkPositions=[link_pos],
            linkOrientations=[[0, 0, 0, 1]],
            linkInertialFramePositions=[[0, 0, 0]],
            linkInertialFrameOrientations=[[0, 0, 0, 1]],
            linkParentIndices=[0],
            linkJointTypes=[joint],
            linkJointAxis=[axis],
        )
        self.openings[fp.name] = Opening(body, 0, DRAWER_TRAVEL if drawer else DOOR_OPEN_ANGLE)
        return body

    # ------------------------------------------------------------------ physics

    def step(self) -> None:
        """One physics step of the configured time step."""
        self._call(p.stepSimulation)

    def close(self) -> None:
        """Disconnect the physics client (idempotent)."""
        if self.client >= 0:
            try:
                p.disconnect(physicsClientId=self.client)
            except p.error:  # already gone
                pass
            self.client = -1

    # ------------------------------------------------------------------ robot

    def robot_pose(self) -> Pose2D:
        pos, orn = self._call(p.getBasePositionAndOrientation, self.robot)
        return Pose2D(pos[0], pos[1], _yaw(orn))

    def set_robot_pose(self, pose: Pose2D) -> None:
        """Move the robot (kinematically) and whatever its gripper holds."""
        self._call(p.resetBasePositionAndOrientation, self.robot, [pose.x, pose.y, ROBOT_HEIGHT / 2], _quat(pose.yaw))
        for name, who in self.holders.items():
            if who == "robot":
                self.set_object_position(name, self.gripper_point())

    def gripper_point(self) -> tuple[float, float, float]:
        pose = self.robot_pose()
        gx, gy, gz = GRIPPER_OFFSET
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        return (pose.x + c * gx - s * gy, pose.y + s * gx + c * gy, ROBOT_HEIGHT / 2 + gz)

    # ------------------------------------------------------------------ objects

    def object_position(self, name: str) -> tuple[float, float, float]:
        (x, y, z), _ = self._call(p.getBasePositionAndOrientation, self.bodies[name])
        return float(x), float(y), float(z)

    def object_speed(self, name: str) -> float:
        """Linear speed of an object's body (m/s)."""
        return math.hypot(*self._call(p.getBaseVelocity, self.bodies[name])[0])

    def set_object_position(self, name: str, position: tuple[float, float, float]) -> None:
        """Put an object's body at a point, upright and at rest."""
        body = self.bodies[name]
        self._call(p.resetBasePositionAndOrientation, body, list(position), [0, 0, 0, 1])
        self._call(p.resetBaseVelocity, body, [0, 0, 0], [0, 0, 0])

    def grip(self, name: str, holder: str) -> None:
        """Fix an object to the robot's gripper (``holder == "robot"``) or to a person's hand."""
        self.release(name)
        body = self.bodies[name]
        if holder == "robot":
            point = self.gripper_point()
            self.set_object_position(name, point)
            cid = self._call(p.createConstraint, self.robot, -1, body, -1, p.JOINT_FIXED, [0, 0, 0], list(GRIPPER_OFFSET), [0, 0, 0])
            self._call(p.setCollisionFilterPair, self.robot, body, -1, -1, 0)
        else:
            px, py = self.plan.people[holder]
            point = (px, py, HAND_HEIGHT)
            self.set_object_position(name, point)
            cid = self._call(p.createConstraint, body, -1, -1, -1, p.JOINT_FIXED, [0, 0, 0], [0, 0, 0], list(point))
        self._call(p.changeConstraint, cid, maxForce=500)
        self._grips[name] = cid
        self.holders[name] = holder

    def release(self, name: str) -> None:
        """Remove whatever holds an object; it is free to fall."""
        cid = self._grips.pop(name, None)
        if cid is not None:
            self._call(p.removeConstraint, cid)
            self._call(p.setCollisionFilterPair, self.robot, self.bodies[name], -1, -1, 1)
        self.holders.pop(name, None)

    def is_fixture(self, name: str) -> bool:
        """True for objects laid out as static footprints (appliances standing in a room)."""
        return name in self.plan.footprints

    # ------------------------------------------------------------------ openings

    def opening_position(self, place: str) -> float:
        o = self.openings[place]
        return self._call(p.getJointState, o.body, o.joint)[0]

    def is_open(self, place: str) -> bool:
        """Whether a container or door is open, read from its joint."""
        return self.openings[place].is_open(self.opening_position(place))

    def set_opening(self, place: str, fraction: float) -> None:
        """Drive a door or drawer to ``fraction`` of its travel (0 closed, 1 open) and hold it there."""
        o = self.openings[place]
        target = o.open_position * max(0.0, min(1.0, fraction))
        self._call(p.resetJointState, o.body, o.joint, target, 0.0)
        self._call(p.setJointMotorControl2, o.body, o.joint, p.POSITION_CONTROL, targetPosition=target, force=200)

    # ------------------------------------------------------------------ perception

    def _interior(self, place: str) -> tuple[tuple[float, float], tuple[float, float], tuple[float, float]]:
        """Local-frame (x, y, z) ranges of a container's inside."""
        fp = self.plan.footprints[place]
        t = PANEL
        return ((-fp.width / 2 + t, fp.width / 2 - t), (-fp.depth / 2 + t, fp.depth / 2), (t, fp.height - t))

    @staticmethod
    def _to_local(fp: Footprint, x: float, y: float) -> tuple[float, float]:
        dx, dy = x - fp.centre[0], y - fp.centre[1]
        c, s = math.cos(fp.yaw), math.sin(fp.yaw)
        return (c * dx + s * dy, -s * dx + c * dy)

    def present(self, name: str) -> bool:
        """Whether an object of the world file is in the scene (``actually: none`` ones are not)."""
        return name in self.bodies

    def locate(self, name: str) -> Location:
        """Where an object is, from its body's position (or who holds it; nowhere when it is not in the scene)."""
        if name not in self.bodies:
            return Location("nowhere", "")
        if name in self.holders:
            return Location("holder", self.holders[name])
        if self.is_fixture(name):
            return Location("in", self.plan.footprints[name].room)
        x, y, z = self.object_position(name)
        room = self.plan.room_at(x, y)
        containers, surfaces = self._furniture_by_room[room]
        for place in containers:
            lx, ly = self._to_local(self.plan.footprints[place], x, y)
            (x0, x1), (y0, y1), (z0, z1) = self._interior(place)
            if x0 <= lx <= x1 and y0 <= ly <= y1 and z0 - _ON_TOLERANCE <= z <= z1:
                return Location("in", place)
        bottom = z - OBJECT_HALF[2]
        for place in surfaces:
            fp = self.plan.footprints[place]
            if fp.covers(x, y, _ON_TOLERANCE) and fp.height - _ON_TOLERANCE <= bottom <= fp.height + 0.25:
                return Location("on", place)
        return Location("in", room)

    def free_spot(self, place: str, taken: list[tuple[float, float, float]] | None = None, *, exclude: str | None = None) -> tuple[float, float, float]:
        """A resting position for an object on a surface or in a container, away from the objects already there.

        ``taken`` lists positions to avoid; when None, the current positions of
        every object (but ``exclude``) are used. A full place stacks on its
        least crowded spot.
        """
        fp = self.plan.footprints.get(place)
        info = self.world.places.get(place)
        if fp is None or info is None or not (info.surface or info.container):
            raise WorldError(f"{place!r} is neither a surface nor a container")
        if taken is None:
            taken = [self.object_position(o) for o in self.bodies if o in self.world.objects and o != exclude and not self.is_fixture(o)]
        if info.container:
            (x0, x1), (y0, y1), (z0, _) = self._interior(place)
            base_z = z0
        else:
            x0, x1, y0, y1, base_z = -fp.width / 2, fp.width / 2, -fp.depth / 2, fp.depth / 2, fp.height
        margin = max(OBJECT_HALF[:2]) + 0.03
        xs = _range(x0 + margin, x1 - margin)
        ys = sorted(_range(y0 + margin, y1 - margin), reverse=True)  # front rows first
        candidates = [fp.local_to_world(lx, ly) for ly in ys for lx in xs]
        z = base_z + OBJECT_HALF[2] + 0.002

        def crowding(point: tuple[float, float]) -> int:
            return sum(1 for q in taken if math.dist(point, q[:2]) < SPOT_PITCH * 0.9 and abs(q[2] - z) < 0.3)

        best = min(candidates, key=crowding)
        layer = crowding(best)
        return (best[0], best[1], z + layer * 2 * OBJECT_HALF[2])


def _range(lo: float, hi: float) -> list[float]:
    """Evenly spread spot coordinates between lo and hi, at least one (the middle)."""
    if hi <= lo:
        return [(lo + hi) / 2]
    n = int((hi - lo) / SPOT_PITCH) + 1
    step = (hi - lo) / (n - 1) if n > 1 else 0.0
    return [lo + i * step for i in range(n)] if n > 1 else [(lo + hi) / 2]
