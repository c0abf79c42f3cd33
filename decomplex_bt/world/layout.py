"""The floor plan: where rooms, furniture, fixtures and people stand, computed from a WorldModel.

Rooms are square cells of a grid filled row by row (so the rooms always form
one connected block); every two rooms that share a wall share a doorway in
the middle of it. Furniture stands along the walls, in slots either side of
the doorways, with its front towards the room's centre. The robot moves from
room centre to room centre through the doorways, so its paths never cross
furniture. Everything here is plain geometry, deterministic for a world, and
needs no PyBullet.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

from decomplex_bt.contract.errors import WorldError
from decomplex_bt.contract.world import WorldModel

WALL_THICKNESS = 0.1
WALL_HEIGHT = 1.0
DOOR_WIDTH = 1.0
SLOT_PITCH = 1.5  # distance between slot centres along a wall
MIN_ROOM_SIZE = 6.0
APPROACH_GAP = 0.65  # how far in front of furniture the robot stops: clear of an open drawer front

Point = tuple[float, float]

# (width along the wall, depth, height) by furniture type; unknown types get a default
_SIZES: dict[str, tuple[float, float, float]] = {
    "table": (1.0, 0.6, 0.75),
    "desk": (1.2, 0.6, 0.75),
    "counter": (1.3, 0.6, 0.9),
    "sofa": (1.3, 0.8, 0.45),
    "couch": (1.3, 0.8, 0.45),
    "shelf": (1.0, 0.35, 1.2),
    "rack": (0.8, 0.35, 0.5),
    "fridge": (0.7, 0.65, 1.7),
    "cupboard": (0.9, 0.5, 0.9),
    "drawer": (0.6, 0.5, 0.7),
    "wardrobe": (1.2, 0.6, 1.9),
    "cabinet": (0.6, 0.35, 0.7),
    "door": (0.9, 0.06, 2.0),
    "tv": (0.9, 0.25, 1.0),
}
_SURFACE_SIZE = (1.0, 0.6, 0.75)
_CONTAINER_SIZE = (0.8, 0.5, 0.9)
_FIXTURE_SIZE = (0.35, 0.35, 0.6)


@dataclass(frozen=True)
class Room:
    """One square cell of the floor plan."""

    name: str
    cell: tuple[int, int]
    origin: Point
    size: float

    @property
    def centre(self) -> Point:
        return (self.origin[0] + self.size / 2, self.origin[1] + self.size / 2)

    def contains(self, x: float, y: float) -> bool:
        return self.origin[0] <= x < self.origin[0] + self.size and self.origin[1] <= y < self.origin[1] + self.size


@dataclass(frozen=True)
class Footprint:
    """A body standing on the floor: centre, size, and the yaw that turns its front to the room.

    In the body's own frame x runs along the wall and +y points out of the
    front; ``yaw`` is the rotation of that frame about the vertical.
    """

    name: str
    room: str
    centre: Point
    width: float
    depth: float
    height: float
    yaw: float

    @property
    def front(self) -> Point:
        """Unit vector out of the front of the body."""
        return (-math.sin(self.yaw), math.cos(self.yaw))

    @property
    def half_extents(self) -> Point:
        """Half sizes along world x and y (yaws are multiples of 90°)."""
        if abs(math.sin(self.yaw)) > 0.5:
            return (self.depth / 2, self.width / 2)
        return (self.width / 2, self.depth / 2)

    def covers(self, x: float, y: float, margin: float = 0.0) -> bool:
        """True when the point lies over the footprint (grown by ``margin``)."""
        hx, hy = self.half_extents
        return abs(x - self.centre[0]) <= hx + margin and abs(y - self.centre[1]) <= hy + margin

    def local_to_world(self, lx: float, ly: float) -> Point:
        """A point given in the body's frame (x along the wall, y out of the front)."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return (self.centre[0] + c * lx - s * ly, self.centre[1] + s * lx + c * ly)


@dataclass(frozen=True)
class Pose2D:
    """Where the robot stands: position and heading (yaw, radians)."""

    x: float
    y: float
    yaw: float


@dataclass(frozen=True)
class Wall:
    """A straight wall segment of the plan, from ``start`` to ``end`` (axis-aligned)."""

    start: Point
    end: Point


@dataclass(frozen=True)
class FloorPlan:
    """Rooms, the footprints of furniture and fixtures, people's spots, doorways, walls and things on the floor."""

    rooms: dict[str, Room]
    footprints: dict[str, Footprint]
    people: dict[str, Point]
    doorways: dict[frozenset[str], Point]
    walls: tuple[Wall, ...]
    floor_items: dict[str, Point] = field(default_factory=dict)  # things lying on a room's floor

    def room_at(self, x: float, y: float) -> str:
        """The room containing a point (the nearest room when the point is in none)."""
        for room in self.rooms.values():
            if room.contains(x, y):
                return room.name
        return min(self.rooms.values(), key=lambda r: math.dist(r.centre, (x, y))).name

    def approach(self, target: str) -> Pose2D:
        """Where the robot stands to be "at" a room (its centre), a footprint (in front of it) or a person."""
        if target in self.rooms:
            cx, cy = self.rooms[target].centre
            return Pose2D(cx, cy, 0.0)
        if target in self.footprints:
            fp = self.footprints[target]
            fx, fy = fp.front
            reach = fp.depth / 2 + APPROACH_GAP
            return Pose2D(fp.centre[0] + fx * reach, fp.centre[1] + fy * reach, math.atan2(-fy, -fx))
        if target in self.people:
            px, py = self.people[target]
            room = self.rooms[self.room_at(px, py)]
            cx, cy = room.centre
            d = math.dist((px, py), (cx, cy)) or 1.0
            ux, uy = (cx - px) / d, (cy - py) / d
            return Pose2D(px + ux * 0.6, py + uy * 0.6, math.atan2(-uy, -ux))
        raise WorldError(f"the floor plan has no place called {target!r}")

    def route(self, start: Point, start_room: str, target: str) -> list[Point]:
        """Way points from ``start`` (in ``start_room``) to the approach point of ``target``.

        The robot goes to its room's centre, through each doorway and room
        centre on the shortest room-to-room route, then to the target.
        """
        goal = self.approach(target)
        goal_room = self.room_at(goal.x, goal.y)
        rooms = self._room_path(start_room, goal_room)
        points: list[Point] = [start, self.rooms[start_room].centre]
        for a, b in zip(rooms, rooms[1:]):
            points.append(self.doorways[frozenset((a, b))])
            points.append(self.rooms[b].centre)
        points.append((goal.x, goal.y))
        route: list[Point] = []
        for p in points:
            if not route or math.dist(route[-1], p) > 1e-6:
                route.append(p)
        return route

    def free_run(self, start: Point, heading: float, distance: float, margin: float) -> tuple[float, str | None]:
        """How far the robot can drive straight from ``start`` along ``heading`` (up to ``distance``), and
        what stops it there: a wall, or the name of a piece of furniture (None when nothing does).

        ``margin`` is the robot's radius. What already touches the robot at ``start`` does not stop it
        (it can always back away); doorways are gaps in the walls, so the robot drives through them.
        """
        ux, uy = math.cos(heading), math.sin(heading)
        walls = [w for w in self.walls if _to_segment(start, w) >= margin]
        bodies = [f for f in self.footprints.values() if not f.covers(start[0], start[1], margin)]
        step = 0.02
        travelled = 0.0
        while travelled < distance:
            ahead = min(distance, travelled + step)
            x, y = start[0] + ux * ahead, start[1] + uy * ahead
            if any(_to_segment((x, y), w) < margin for w in walls) or not any(r.contains(x, y) for r in self.rooms.values()):
                return travelled, "wall"
            hit = next((f.name for f in bodies if f.covers(x, y, margin)), None)
            if hit is not None:
                return travelled, hit
            travelled = ahead
        return distance, None

    def _room_path(self, start: str, goal: str) -> list[str]:
        previous: dict[str, str | None] = {start: None}
        queue = deque([start])
        while queue:
            room = queue.popleft()
            if room == goal:
                break
            for pair in self.doorways:
                if room in pair:
                    (other,) = pair - {room}
                    if other not in previous:
                        previous[other] = room
                        queue.append(other)
        if goal not in previous:
            raise WorldError(f"no way from {start} to {goal} on the floor plan")
        path = [goal]
        while previous[path[-1]] is not None:
            path.append(previous[path[-1]])  # type: ignore[arg-type]
        return path[::-1]


def _to_segment(point: Point, wall: Wall) -> float:
    """The distance from a point to a wall segment."""
    (ax, ay), (bx, by) = wall.start, wall.end
    dx, dy = bx - ax, by - ay
    length2 = dx * dx + dy * dy
    t = 0.0 if length2 == 0 else max(0.0, min(1.0, ((point[0] - ax) * dx + (point[1] - ay) * dy) / length2))
    return math.dist(point, (ax + t * dx, ay + t * dy))


def footprint_size(kind: str, *, surface: bool = False, container: bool = False, fixture: bool = False) -> tuple[float, float, float]:
    """(width, depth, height) of a piece of furniture or fixture of a type."""
    if kind in _SIZES:
        return _SIZES[kind]
    if container:
        return _CONTAINER_SIZE
    if surface:
        return _SURFACE_SIZE
    return _FIXTURE_SIZE if fixture else _SURFACE_SIZE


def _slot_offsets(n_per_wall: int) -> list[float]:
    """Offsets of the slot centres along a wall from its middle: -1, +1, -2, +2 pitches ..."""
    out = []
    for j in range(n_per_wall):
        k = j // 2 + 1
        out.append((-1 if j % 2 == 0 else 1) * k * SLOT_PITCH)
    return out


# wall index -> yaw that turns a body's front (+y) away from that wall into the room
_WALL_YAWS = (0.0, math.pi / 2, math.pi, -math.pi / 2)  # south, east, north, west


def plan_floor(world: WorldModel) -> FloorPlan:
    """The floor plan of a world: a grid of rooms, furniture in wall slots, people near the centre."""
    room_names = world.rooms()
    if not room_names:
        raise WorldError(f"world {world.name!r} has no room to lay out")
    standing: dict[str, list[tuple[str, tuple[float, float, float]]]] = {r: [] for r in room_names}
    for place in world.places.values():
        if not place.is_room:
            dimensions = footprint_size(place.type, surface=place.surface, container=place.container)
            standing[place.room].append((place.name, dimensions))  # type: ignore[index]
    floor_items: dict[str, list[str]] = {r: [] for r in room_names}
    for obj in world.objects.values():
        if obj.on is None and obj.inside is None:
            if obj.switchable:  # an appliance standing in the room: a fixture along a wall
                standing[obj.room].append((obj.name, footprint_size(obj.type, fixture=True)))  # type: ignore[index]
            else:  # a thing lying on the floor
                floor_items[obj.room].append(obj.name)  # type: ignore[index]

    per_wall = max(2, math.ceil(max(len(v) for v in standing.values()) / 4))
    half = max(abs(o) for o in _slot_offsets(per_wall)) + SLOT_PITCH / 2
    size = max(MIN_ROOM_SIZE, 2 * half + 0.4)
    cols = math.ceil(math.sqrt(len(room_names)))

    rooms: dict[str, Room] = {}
    for i, name in enumerate(room_names):
        cell = (i % cols, i // cols)
        rooms[name] = Room(name, cell, (cell[0] * size, cell[1] * size), size)

    footprints: dict[str, Footprint] = {}
    offsets = _slot_offsets(per_wall)
    for name, standing_items in standing.items():
        room = rooms[name]
        cx, cy = room.centre
        for i, (item, (w, d, h)) in enumerate(standing_items):
            wall, along = i % 4, offsets[i // 4]
            yaw = _WALL_YAWS[wall]
            inset = size / 2 - WALL_THICKNESS / 2 - d / 2 - 0.05
            # the wall's inward normal is the body's front; "along" runs to its right
            fx, fy = -math.sin(yaw), math.cos(yaw)
            ax, ay = math.cos(yaw), math.sin(yaw)
            centre = (cx - fx * inset + ax * along, cy - fy * inset + ay * along)
            footprints[item] = Footprint(item, name, centre, w, d, h, yaw)

    people: dict[str, Point] = {}
    for i, person in enumerate(world.people.values()):
        if person.at in footprints:
            fp = footprints[person.at]
            pose = FloorPlan(rooms, footprints, {}, {}, ()).approach(person.at)  # the plan is not complete yet
            ax, ay = math.cos(fp.yaw), math.sin(fp.yaw)
            people[person.name] = (pose.x + ax * 0.7, pose.y + ay * 0.7)
        else:
            cx, cy = rooms[person.at].centre
            angle = math.pi / 4 + i * math.pi / 2.5
            people[person.name] = (cx + 1.2 * math.cos(angle), cy + 1.2 * math.sin(angle))

    floor: dict[str, Point] = {}
    for name, items in floor_items.items():
        cx, cy = rooms[name].centre
        for i, item in enumerate(items):  # a small grid in the room's south-west quarter, clear of the robot's paths
            floor[item] = (cx - 0.9 - 0.2 * (i % 4), cy - 0.9 - 0.2 * (i // 4))

    doorways: dict[frozenset[str], Point] = {}
    by_cell = {r.cell: r for r in rooms.values()}
    for room in rooms.values():
        c, r = room.cell
        for neighbour_cell, point in (
            ((c + 1, r), (room.origin[0] + size, room.centre[1])),
            ((c, r + 1), (room.centre[0], room.origin[1] + size)),
        ):
            other = by_cell.get(neighbour_cell)
            if other is not None:
                doorways[frozenset((room.name, other.name))] = point
    return FloorPlan(rooms, footprints, people, doorways, _walls(by_cell, size), floor)


def _walls(by_cell: dict[tuple[int, int], Room], size: float) -> tuple[Wall, ...]:
    """Wall segments on every cell edge that has a room on at least one side; doorways left open."""
    walls: list[Wall] = []
    gap = DOOR_WIDTH / 2
    edges: set[tuple[tuple[int, int], str]] = set()
    for (c, r) in by_cell:
        edges |= {((c, r), "v"), ((c + 1, r), "v"), ((c, r), "h"), ((c, r + 1), "h")}
    for (c, r), axis in sorted(edges):
        x0, y0 = c * size, r * size
        if axis == "v":  # vertical edge at x = x0 between cells (c-1, r) and (c, r)
            both = (c - 1, r) in by_cell and (c, r) in by_cell
            a, b = (x0, y0), (x0, y0 + size)
        else:  # horizontal edge at y = y0 between cells (c, r-1) and (c, r)
            both = (c, r - 1) in by_cell and (c, r) in by_cell
            a, b = (x0, y0), (x0 + size, y0)
        if both:
            mid = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
            ux, uy = (1.0, 0.0) if axis == "h" else (0.0, 1.0)
            walls.append(Wall(a, (mid[0] - ux * gap, mid[1] - uy * gap)))
            walls.append(Wall((mid[0] + ux * gap, mid[1] + uy * gap), b))
        else:
            walls.append(Wall(a, b))
    return tuple(walls)
