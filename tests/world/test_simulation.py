"""WorldSimulation in PyBullet DIRECT: layout, perception from physics, settling, joints, time."""

from __future__ import annotations

import math
import time

import pybullet as p
import pytest

from decomplex_bt.contract.errors import WorldError
from decomplex_bt.contract.world import generate_world
from decomplex_bt.contract.world_state import WorldState
from decomplex_bt.world.layout import plan_floor
from decomplex_bt.world.scene import OBJECT_HALF
from decomplex_bt.world.simulation import WorldSimulation


def test_state_read_from_physics_matches_the_world_file(sim, apartment):
    state = sim.state()
    assert WorldState.from_dict(state).final_state() == apartment.initial_state()
    assert set(state) >= {"sim_time", "real_time_factor", "robot", "objects", "places"}
    assert len(state["robot"]["pose"]) == 3
    assert all(len(entry["pose"]) == 3 for entry in state["objects"].values())


def test_physics_client_is_direct_and_closed_on_exit(apartment):
    with WorldSimulation(apartment) as simulation:
        client = simulation.scene.client
        assert p.getConnectionInfo(physicsClientId=client) == {"isConnected": 1, "connectionMethod": p.DIRECT}
    assert p.getConnectionInfo(physicsClientId=client)["isConnected"] == 0


def test_floor_plan_is_deterministic_and_rooms_do_not_overlap(apartment):
    first, second = plan_floor(apartment), plan_floor(apartment)
    assert first == second
    for fp in first.footprints.values():
        room = first.rooms[fp.room]
        assert room.contains(*fp.centre), fp.name
    # every pair of rooms is connected through doorways
    names = list(first.rooms)
    for target in names[1:]:
        route = first.route(first.rooms[names[0]].centre, names[0], target)
        assert math.dist(route[-1], first.rooms[target].centre) < 1e-9


def test_a_large_generated_world_builds_and_matches_its_file():
    world = generate_world(n_rooms=8, n_objects=40, seed=3)
    with WorldSimulation(world) as simulation:
        assert WorldState.from_dict(simulation.state()).final_state() == world.initial_state()


def test_place_on_leaves_the_object_resting_on_the_surface(sim, apartment):
    assert sim.execute("navigate", ["counter"]).ok
    assert sim.execute("pick", ["apple", "counter"]).ok
    assert sim.execute("navigate", ["kitchen_table"]).ok
    reply = sim.execute("place_on", ["apple", "kitchen_table"])
    assert reply.ok, reply.message
    x, y, z = sim.scene.object_position("apple")
    table = sim.scene.plan.footprints["kitchen_table"]
    assert table.covers(x, y)
    assert z == pytest.approx(table.height + OBJECT_HALF[2], abs=0.01)  # resting on the top, not floating
    assert sim.scene.object_speed("apple") < 0.01
    assert sim.state()["objects"]["apple"]["on"] == "kitchen_table"
    assert sim.holding is None


def test_open_and_close_drive_the_joint_and_the_symbolic_state(sim):
    assert sim.execute("navigate", ["fridge"]).ok
    assert sim.scene.opening_position("fridge") == pytest.approx(0.0)
    assert sim.execute("open", ["fridge"]).ok
    assert sim.scene.opening_position("fridge") == pytest.approx(sim.scene.openings["fridge"].open_position, abs=1e-3)
    assert sim.state()["places"]["fridge"] == {"open": True}
    assert sim.execute("close", ["fridge"]).ok
    assert sim.scene.opening_position("fridge") == pytest.approx(0.0, abs=1e-3)
    assert sim.state()["places"]["fridge"] == {"open": False}


def test_drawer_slides_on_a_prismatic_joint_and_stays_open_while_physics_runs(sim):
    assert sim.execute("navigate", ["kitchen_table"]).ok
    assert sim.execute("pick", ["mug", "kitchen_table"]).ok
    assert sim.execute("navigate", ["kitchen_drawer"]).ok
    assert sim.execute("open", ["kitchen_drawer"]).ok
    drawer = sim.scene.openings["kitchen_drawer"]
    info = p.getJointInfo(drawer.body, drawer.joint, physicsClientId=sim.scene.client)
    assert info[2] == p.JOINT_PRISMATIC
    assert sim.execute("place_in", ["mug", "kitchen_drawer"]).ok  # steps physics with the robot in front
    assert sim.scene.opening_position("kitchen_drawer") == pytest.approx(drawer.open_position, abs=0.01)
    assert sim.final_state()["objects"]["mug"] == {"in": "kitchen_drawer"}
    assert sim.final_state()["places"]["kitchen_drawer"] == {"open": True}


def test_skills_take_simulated_time_faster_than_real_time(sim):
    start = sim.sim_time
    t0 = time.perf_counter()
    reply = sim.execute("navigate", ["bathroom"])
    wall = time.perf_counter() - t0
    assert reply.ok
    assert reply.duration_sim > 5.0  # two rooms away at 0.8 m/s
    assert sim.sim_time == pytest.approx(start + reply.duration_sim)
    assert reply.sim_time == pytest.approx(sim.sim_time)
    # unpaced, the simulation never waits for the clock: even a loaded machine computes 5 s of it in less
    assert reply.duration_sim / wall > 1
    assert sim.real_time_factor > 1
    check = sim.execute("check", ["mug", "on", "kitchen_table"])
    assert check.duration_sim == 0.0 and check.outcome is True


def test_speed_scales_the_simulated_duration(apartment):
    with WorldSimulation(apartment) as slow, WorldSimulation(apartment, speed=2.0) as fast:
        a = slow.execute("navigate", ["bedroom"]).duration_sim
        b = fast.execute("navigate", ["bedroom"]).duration_sim
    assert b == pytest.approx(a / 2, rel=0.02)


def test_cancel_stops_the_robot_where_it_is(sim):
    goal = sim.scene.plan.approach("bedroom")
    sim.start_skill("r1", "navigate", ["bedroom"])
    for _ in range(120):  # two simulated seconds of a longer drive
        assert sim.step() is None
    assert sim.cancel("other") is False
    assert sim.cancel("r1") is True
    reply = sim.step()
    assert reply is not None and reply.result == "failure" and reply.message == "cancelled"
    assert reply.duration_sim == pytest.approx(2.0, abs=0.02)
    pose = sim.scene.robot_pose()
    assert math.dist((pose.x, pose.y), (goal.x, goal.y)) > 1.0
    assert sim.robot_at == sim.scene.plan.room_at(pose.x, pose.y) != "bedroom"
    for _ in range(10):  # nothing moves any more
        assert sim.step() is None
    assert sim.scene.robot_pose() == pose


def test_one_skill_at_a_time(sim):
    sim.start_skill("a", "navigate", ["kitchen"])
    with pytest.raises(WorldError, match="busy"):
        sim.start_skill("b", "navigate", ["bedroom"])


def test_bad_time_step_is_refused(apartment):
    with pytest.raises(WorldError, match="positive"):
        WorldSimulation(apartment, time_step=0)
