"""Every skill succeeds where it should and fails honestly, answering from the simulated world's real state."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from decomplex_bt.contract.world import world_from_yaml
from decomplex_bt.world.simulation import WorldSimulation


def run(sim, skill, *args):
    return sim.execute(skill, list(args))


def ok(sim, skill, *args):
    reply = run(sim, skill, *args)
    assert reply.result == "success", reply.message
    return reply


def fails(sim, skill, *args, says: str):
    reply = run(sim, skill, *args)
    assert reply.result == "failure"
    assert says in reply.message, reply.message
    assert reply.duration_sim == 0.0
    return reply


# ---------------------------------------------------------------- navigate


def test_navigate_to_a_room_furniture_and_a_person(sim):
    ok(sim, "navigate", "kitchen")
    assert sim.robot_at == "kitchen"
    ok(sim, "navigate", "desk")
    assert sim.robot_at == "desk"
    ok(sim, "navigate", "grandma")  # grandma sits at the sofa
    assert sim.robot_at == "sofa"
    ok(sim, "navigate", "anna")  # anna stands in the kitchen
    assert sim.robot_at == "kitchen"
    assert sim.state()["robot"]["at"] == "kitchen"


def test_navigate_fails_honestly(sim):
    fails(sim, "navigate", "garage", says="there is no place called 'garage'")
    fails(sim, "navigate", says="navigate needs 1 argument(s) (place), got 0")
    assert sim.robot_at == "living_room"


# ---------------------------------------------------------------- pick


def test_pick_holds_the_object_in_the_gripper(sim):
    ok(sim, "navigate", "kitchen_table")
    ok(sim, "pick", "mug", "kitchen_table")
    assert sim.holding == "mug"
    assert sim.final_state()["objects"]["mug"] == {"holder": "robot"}
    gripper = sim.scene.gripper_point()
    ok(sim, "navigate", "bedroom")
    moved = sim.scene.object_position("mug")
    assert moved != pytest.approx(gripper, abs=0.5)  # it travelled with the robot
    assert moved == pytest.approx(sim.scene.gripper_point(), abs=1e-6)


def test_pick_fails_when_not_at_the_place(sim):
    fails(sim, "pick", "mug", "kitchen_table", says="cannot pick the mug: the robot is not at the kitchen table")


def test_pick_fails_when_the_gripper_is_full(sim):
    ok(sim, "navigate", "desk")
    ok(sim, "pick", "pen", "desk")
    fails(sim, "pick", "notebook", "desk", says="the gripper already holds the pen")


def test_pick_fails_when_the_container_is_closed(sim):
    ok(sim, "navigate", "fridge")
    fails(sim, "pick", "milk", "fridge", says="cannot pick the milk: the fridge is closed")
    ok(sim, "open", "fridge")
    ok(sim, "pick", "milk", "fridge")


def test_pick_fails_when_the_object_is_not_there(sim):
    ok(sim, "navigate", "desk")
    fails(sim, "pick", "mug", "desk", says="the mug is not at the desk (it is on the kitchen table)")


def test_pick_refuses_a_fixed_appliance_and_unknown_names(sim):
    fails(sim, "pick", "tv", "living_room", says="cannot pick the tv: it is fixed in the living room")
    fails(sim, "pick", "unicorn", "sofa", says="there is no object called 'unicorn'")


# ---------------------------------------------------------------- place_on / place_in


def test_place_on_needs_the_object_in_hand_and_the_robot_at_the_surface(sim):
    ok(sim, "navigate", "coffee_table")
    fails(sim, "place_on", "remote", "coffee_table", says="the robot is not holding the remote (its gripper is empty)")
    ok(sim, "pick", "remote", "coffee_table")
    fails(sim, "place_on", "remote", "sofa", says="the robot is not at the sofa")
    fails(sim, "place_on", "remote", "fridge", says="the fridge has no surface")
    ok(sim, "navigate", "sofa")
    ok(sim, "place_on", "remote", "sofa")
    assert sim.final_state()["objects"]["remote"] == {"on": "sofa"}


def test_place_in_needs_an_open_container(sim):
    ok(sim, "navigate", "kitchen_table")
    ok(sim, "pick", "mug", "kitchen_table")
    ok(sim, "navigate", "cupboard")
    fails(sim, "place_in", "mug", "cupboard", says="cannot put the mug in the cupboard: the cupboard is closed")
    fails(sim, "place_in", "mug", "kitchen_table", says="the kitchen table is not a container")
    ok(sim, "open", "cupboard")
    ok(sim, "place_in", "mug", "cupboard")
    assert sim.final_state()["objects"]["mug"] == {"in": "cupboard"}
    ok(sim, "close", "cupboard")
    ok(sim, "navigate", "kitchen")
    # closed away in the cupboard, the mug cannot be seen from the room any more
    assert run(sim, "search", "mug", "kitchen").outcome is False


# ---------------------------------------------------------------- open / close


def test_open_and_close_fail_honestly(sim):
    fails(sim, "open", "fridge", says="cannot open the fridge: the robot is not at the fridge")
    ok(sim, "navigate", "fridge")
    fails(sim, "close", "fridge", says="cannot close the fridge: it is already closed")
    ok(sim, "open", "fridge")
    fails(sim, "open", "fridge", says="it is already open")
    ok(sim, "navigate", "counter")
    fails(sim, "open", "counter", says="cannot open the counter: it has no door or drawer")


def test_front_door_opens(sim):
    ok(sim, "navigate", "front_door")
    ok(sim, "open", "front_door")
    assert sim.final_state()["places"]["front_door"] == {"open": True}


# ---------------------------------------------------------------- switch_on / switch_off


def test_switching_needs_the_robot_in_the_appliances_room(sim):
    fails(sim, "switch_on", "radio", says="cannot switch on the radio: the robot is not at the kitchen")
    ok(sim, "switch_on", "tv")  # the tv stands in the living room, where the robot is
    assert sim.final_state()["objects"]["tv"]["powered"] is True
    ok(sim, "navigate", "bedroom")
    ok(sim, "switch_off", "lamp")
    assert sim.final_state()["objects"]["lamp"]["powered"] is False
    ok(sim, "navigate", "kitchen")
    fails(sim, "switch_on", "kettle", says="the robot is not at the counter")  # the kettle stands on the counter
    ok(sim, "navigate", "counter")
    ok(sim, "switch_on", "kettle")
    fails(sim, "switch_on", "apple", says="cannot switch on the apple: it has no switch")


# ---------------------------------------------------------------- hand_over


def test_hand_over_gives_the_object_to_the_person(sim):
    ok(sim, "navigate", "desk")
    ok(sim, "pick", "pen", "desk")
    fails(sim, "hand_over", "pen", "grandma", says="cannot hand the pen to grandma: the robot is not at the sofa")
    fails(sim, "hand_over", "notebook", "tom", says="the robot is not holding the notebook (it holds the pen)")
    fails(sim, "hand_over", "pen", "santa", says="there is nobody called 'santa'")
    ok(sim, "navigate", "grandma")
    ok(sim, "hand_over", "pen", "grandma")
    assert sim.holding is None
    assert sim.final_state()["objects"]["pen"] == {"holder": "grandma"}
    assert run(sim, "check", "pen", "holder", "grandma").outcome is True


# ---------------------------------------------------------------- search


def test_search_follows_the_physics_not_the_world_file(sim):
    ok(sim, "navigate", "desk")
    assert ok(sim, "search", "pen", "desk").outcome is True
    # move the pen's body by hand onto the kitchen table: the world file still says "desk"
    table = sim.scene.free_spot("kitchen_table")
    sim.scene.set_object_position("pen", table)
    assert ok(sim, "search", "pen", "desk").outcome is False
    ok(sim, "navigate", "kitchen_table")
    assert ok(sim, "search", "pen", "kitchen_table").outcome is True
    assert sim.final_state()["objects"]["pen"] == {"on": "kitchen_table"}


def test_search_a_container_needs_it_open_and_sees_inside(sim):
    ok(sim, "navigate", "fridge")
    fails(sim, "search", "milk", "fridge", says="cannot search the fridge for the milk: the fridge is closed")
    ok(sim, "open", "fridge")
    assert ok(sim, "search", "milk", "fridge").outcome is True
    assert ok(sim, "search", "apple", "fridge").outcome is False
    fails(sim, "search", "milk", "desk", says="the robot is not at the desk")


def test_search_a_room_finds_what_lies_in_it(sim):
    assert ok(sim, "search", "remote", "living_room").outcome is True
    assert ok(sim, "search", "mug", "living_room").outcome is False


# ---------------------------------------------------------------- check


@pytest.mark.parametrize(
    "args, expected",
    [
        (["mug", "on", "kitchen_table"], True),
        (["mug", "on", "desk"], False),
        (["milk", "in", "fridge"], True),
        (["milk", "in", "kitchen"], True),
        (["milk", "in", "bedroom"], False),
        (["coffee", "state", "hot"], True),
        (["mug", "state", "hot"], False),
        (["lamp", "powered", "on"], True),
        (["tv", "powered", "on"], False),
        (["tv", "powered", "off"], True),
        (["tv", "state", "on"], False),
        (["fridge", "open", "closed"], True),
        (["fridge", "open", "open"], False),
        (["pen", "holder", "user"], False),
    ],
)
def test_check_answers_at_once(sim, args, expected):
    reply = ok(sim, "check", *args)
    assert reply.outcome is expected
    assert reply.duration_sim == 0.0


def test_check_fails_honestly(sim):
    fails(sim, "check", "mug", "colour", "red", says="cannot check 'colour'")
    fails(sim, "check", "mug", "powered", "on", says="it has no switch")
    fails(sim, "check", "counter", "open", "open", says="it has no door or drawer")
    fails(sim, "check", "mug", "on", says="check needs 3 argument(s)")


def test_bad_argument_types_are_refused(sim):
    fails(sim, "navigate", 3, says="navigate needs a list of 1 names")


def test_a_thing_on_a_rooms_floor_can_be_picked_but_an_appliance_cannot():
    world = world_from_yaml(
        "name: flat\nrobot: {at: hall}\n"
        "places:\n  - {name: hall, type: room}\n  - {name: shelf, type: shelf, in: hall, surface: true}\n"
        "objects:\n  - {name: ball, type: ball, in: hall}\n  - {name: heater, type: heater, in: hall, switchable: true, powered: false}\n"
    )
    with WorldSimulation(world) as sim:
        assert sim.final_state() == world.initial_state()
        fails(sim, "pick", "heater", "hall", says="it is fixed in the hall")
        ok(sim, "pick", "ball", "hall")
        ok(sim, "navigate", "shelf")
        ok(sim, "place_on", "ball", "shelf")
        assert sim.final_state()["objects"]["ball"] == {"on": "shelf"}


def _skill_calls(world):
    places = sorted(world.places)
    objects = sorted(world.objects)
    people = sorted(world.people)
    one = st.sampled_from
    return st.one_of(
        st.tuples(st.just("navigate"), st.tuples(one(places + people))),
        st.tuples(one(["pick", "search"]), st.tuples(one(objects), one(places))),
        st.tuples(one(["place_on", "place_in"]), st.tuples(one(objects), one(places))),
        st.tuples(one(["open", "close"]), st.tuples(one(places))),
        st.tuples(one(["switch_on", "switch_off"]), st.tuples(one(objects))),
        st.tuples(st.just("hand_over"), st.tuples(one(objects), one(people))),
        st.tuples(st.just("check"), st.tuples(one(objects), one(["on", "in", "holder", "state"]), one(places + people + ["hot"]))),
    )


def test_any_sequence_of_skills_keeps_the_world_consistent(apartment):
    @settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(st.lists(_skill_calls(apartment), min_size=1, max_size=20))
    def check_sequence(calls):
        with WorldSimulation(apartment) as sim:
            for skill, args in calls:
                reply = sim.execute(skill, list(args))
                assert reply.result in ("success", "failure")
                assert (reply.result == "failure") == bool(reply.message)
                state = sim.final_state()
                held = [o for o, e in state["objects"].items() if e.get("holder") == "robot"]
                assert held == ([state["robot"]["holding"]] if state["robot"]["holding"] else [])
                for name, entry in state["objects"].items():
                    where = [k for k in ("on", "in", "holder") if k in entry]
                    assert len(where) == 1, (name, entry)
                assert state["robot"]["at"] in apartment.places

    check_sequence()
