"""The household pack's skills as the PyBullet world simulates them (docs/extensions.md).

Each function takes the world's Workspace (the world file, the scene, where the robot is, the
objects' states) and the skill's arguments, checks what must hold (raising SkillFailure with a
sentence for a person) and returns the Activity that runs over simulated time.
"""

from __future__ import annotations

from collections.abc import Sequence

from decomplex_bt.world.skills import Activity, SkillFailure, Workspace, is_there, reaches, spoken

POUR_S = 3.0
FOLLOW_S = 10.0  # how long "follow me" follows at most (the simulated person stands still)
WAIT_S = 30.0  # how long "wait here until I come back" waits at most


def pour(ws: Workspace, args: Sequence[str]) -> Activity:
    """Fill an empty container at the robot's place with water: its state becomes "full"."""
    (container,) = args
    if container not in ws.world.objects:
        raise SkillFailure(f"there is no {spoken(container)} to pour into")
    place = ws.scene.locate(container).place
    if not is_there(ws, container, place) or not reaches(ws, place):
        raise SkillFailure(f"cannot pour into the {spoken(container)}: it is not where the robot is")
    if "full" in ws.states.get(container, set()):
        raise SkillFailure(f"cannot pour into the {spoken(container)}: it is full already")

    def finish() -> None:
        ws.states.setdefault(container, set()).add("full")

    return Activity(POUR_S / ws.speed, finish=finish)


def follow(ws: Workspace, args: Sequence[str]) -> Activity:
    """Stay beside a person where the robot is, for FOLLOW_S simulated seconds at most."""
    (person,) = args
    if person not in ws.world.people:
        raise SkillFailure(f"there is nobody called {person!r} to follow")
    if not reaches(ws, ws.world.people[person].at):
        raise SkillFailure(f"cannot follow {person}: the robot is not beside them (it is at the {spoken(ws.robot_at)})")
    return Activity(FOLLOW_S / ws.speed)


def wait(ws: Workspace, args: Sequence[str]) -> Activity:
    """Wait where the robot is for WAIT_S simulated seconds at most (nobody comes back in the simulation)."""
    return Activity(WAIT_S / ws.speed)
