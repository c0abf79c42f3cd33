"""drive and turn move the robot's body in PyBullet from where it stands, and refuse what would hit a wall."""

from __future__ import annotations

import math

import pytest

from decomplex_bt.world.simulation import WorldSimulation


def pose(sim: WorldSimulation) -> list[float]:
    return sim.state()["robot"]["pose"]


def ok(sim, skill, *args):
    reply = sim.execute(skill, list(args))
    assert reply.result == "success", reply.message
    return reply


def test_turn_changes_the_heading_on_the_spot(sim):
    x, y, yaw = pose(sim)
    reply = ok(sim, "turn", "90", "left")
    assert pose(sim) == pytest.approx([x, y, yaw + math.pi / 2], abs=1e-3)
    assert reply.duration_sim > 0
    ok(sim, "turn", "180", "right")
    assert pose(sim)[2] == pytest.approx(yaw - math.pi / 2, abs=1e-3)
    assert sim.robot_at == "living_room"  # turning leaves it where it was


def test_drive_moves_along_the_heading_and_back(sim):
    ok(sim, "turn", "90", "left")  # facing +y
    x, y, yaw = pose(sim)
    ok(sim, "drive", "1", "forward")
    assert pose(sim) == pytest.approx([x, y + 1.0, yaw], abs=1e-3)
    ok(sim, "drive", "0.3", "back")
    assert pose(sim) == pytest.approx([x, y + 0.7, yaw], abs=1e-3)


def test_a_drive_takes_the_robot_off_its_place_and_carries_what_it_holds(sim):
    ok(sim, "navigate", "kitchen_table")
    ok(sim, "pick", "mug", "kitchen_table")
    before = sim.state()["objects"]["mug"]["pose"]
    ok(sim, "drive", "0.3", "back")
    assert sim.robot_at == "kitchen"  # in the kitchen, no longer at the table
    after = sim.state()["objects"]["mug"]["pose"]
    assert math.dist(before[:2], after[:2]) == pytest.approx(0.3, abs=1e-3)
    failed = sim.execute("place_on", ["mug", "kitchen_table"])
    assert failed.result == "failure" and "not at the kitchen table" in failed.message


def test_a_drive_into_a_wall_or_furniture_is_refused_before_it_starts(sim):
    start = pose(sim)
    reply = sim.execute("drive", ["20", "forward"])
    assert reply.result == "failure" and "cannot drive 20 m forward: a wall is in the way after" in reply.message
    assert pose(sim) == start and reply.duration_sim == 0.0
    ok(sim, "navigate", "kitchen_table")  # facing the table
    reply = sim.execute("drive", ["2", "forward"])
    assert reply.result == "failure" and "the kitchen table is in the way" in reply.message


def test_the_robot_drives_through_a_doorway(sim, apartment):
    plan = sim.scene.plan
    (a, _), door = next(iter((tuple(sorted(k)), v) for k, v in plan.doorways.items()))
    centre = plan.rooms[a].centre
    heading = math.atan2(door[1] - centre[1], door[0] - centre[0])
    distance = math.dist(centre, door) + 1.0
    clear, obstacle = plan.free_run(centre, heading, distance, 0.25)
    assert obstacle is None and clear == distance


@pytest.mark.parametrize(("skill", "args", "says"), [
    ("drive", ["x", "forward"], "the distance must be a number of metres, not 'x'"),
    ("drive", ["-1", "forward"], "of at least 0"),
    ("drive", ["1", "left"], "drive goes forward or back, not 'left'"),
    ("turn", ["90", "up"], "turn goes left or right, not 'up'"),
    ("turn", ["nan", "left"], "the angle must be a number of degrees"),
    ("turn", ["90"], "turn needs 2 argument(s) (angle, direction)"),
])
def test_bad_arguments_fail_with_what_to_send(sim, skill, args, says):
    reply = sim.execute(skill, args)
    assert reply.result == "failure" and says in reply.message, reply.message


def test_a_cancelled_drive_stops_where_it_is(sim):
    ok(sim, "turn", "90", "left")
    x, y, _ = pose(sim)
    sim.start_skill("r1", "drive", ["2", "forward"])
    for _ in range(30):
        sim.step()
    assert sim.cancel("r1")
    reply = sim.step()
    assert reply is not None and reply.message == "cancelled"
    travelled = pose(sim)[1] - y
    assert 0.0 < travelled < 2.0 and pose(sim)[0] == pytest.approx(x, abs=1e-3)
