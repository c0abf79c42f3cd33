"""Plans over the control flow graph: valid on every path, unspoken steps, branches, beliefs."""

from __future__ import annotations

import pytest

from decomplex_bt.contract.errors import PlanningError
from decomplex_bt.contract.plan import Action, ExecutionPlan
from decomplex_bt.contract.world import load_world
from decomplex_bt.planning import samples
from decomplex_bt.planning.planner import plan_interpretation
from decomplex_bt.planning.samples import make_interpretation


def actions(plan: ExecutionPlan, task_id: str) -> list[str]:
    return [str(a) for n in plan.walk() if n.plan.task_id == task_id for a in n.plan.actions]


@pytest.mark.parametrize("make", samples.APARTMENT_SAMPLES)
@pytest.mark.parametrize("world_name", ["apartment", "apartment_moved"])
def test_every_action_precondition_holds_on_every_path(make, world_name, check_plan) -> None:
    world = load_world(world_name)
    plan = plan_interpretation(make(), world)
    ends = check_plan(plan, world)
    assert ends and all(n.plan.actions for n in plan.walk())


def test_taking_from_a_closed_fridge_opens_it_first(apartment) -> None:
    plan = plan_interpretation(samples.milk_out_of_fridge(), apartment)
    # issue 12, item 5: the fridge it opened only to reach the milk is closed again
    assert actions(plan, "t0") == ["navigate(fridge)", "open(fridge)", "pick(milk, fridge)", "close(fridge)"]
    assert actions(plan, "t1")[-1] == "hand_over(milk, anna)"


def test_placing_while_holding_something_else_puts_it_down_first(apartment, check_plan) -> None:
    plan = plan_interpretation(samples.book_on_shelf_while_holding(), apartment)
    steps = [a for n in plan.walk() if n.plan.task_id == "t1" for a in n.plan.actions]
    names = [a.name for a in steps]
    assert names.index("place_on") < names.index("pick")
    assert steps[names.index("place_on")].args[0] == "apple"
    assert steps[-1] == Action("place_on", ("book", "bedside_table"))
    (end,) = check_plan(plan, apartment)
    assert end.where["book"] == ("on", "bedside_table") and end.where["apple"][0] == "on"


def test_both_branches_are_planned_from_their_outcome(apartment) -> None:
    plan = plan_interpretation(samples.pen_on_table(), apartment)
    first = plan.nodes[0]
    assert first.is_conditional and first.plan.condition == Action("search", ("pen", "desk"))
    assert first.plan.actions[-1] == first.plan.condition
    (then,) = first.then
    (else_,) = first.else_
    # then: the pen is where it was found, so the bring picks it up right there
    assert [str(a) for a in then.plan.actions] == ["pick(pen, desk)", "navigate(living_room)", "hand_over(pen, user)"]
    # else: the search goes to the drawer in the pen's room, opening it
    assert [str(a) for a in else_.plan.actions] == ["navigate(bedroom_drawer)", "open(bedroom_drawer)", "search(pen, bedroom_drawer)"]
    assert else_.plan.grounded["theme"] == "pen"  # "search the drawer" looks for the pen
    assert [str(a) for a in plan.nodes[1].plan.actions] == ["navigate(bedroom)", "switch_off(lamp)"]


def test_search_where_told_even_when_the_world_knows_better(apartment_moved, check_plan) -> None:
    # in the moved apartment the mug is in the cupboard, but the instruction says the kitchen table
    plan = plan_interpretation(samples.mug_from_kitchen_table(), apartment_moved)
    first = plan.nodes[0]
    assert first.plan.condition == Action("check", ("mug", "on", "kitchen_table"))
    # issue 12, item 3: the robot goes where it can see the table before it checks
    assert first.plan.actions == [Action("navigate", ("kitchen_table",)), first.plan.condition]
    assert actions(plan, "t0")[:1] == ["pick(mug, kitchen_table)"]
    assert actions(plan, "t2") == ["navigate(cupboard)", "open(cupboard)", "search(mug, cupboard)", "close(cupboard)"]
    text = "Find the remote on the coffee table and bring it to me."
    interp = make_interpretation(
        text,
        [
            {"id": "t0", "type": "searching", "lu": "Find", "args": {"theme": "the remote", "location": "on the coffee table"}},
            {"id": "t1", "type": "bringing", "lu": "bring", "args": {"theme": ("it", "the remote"), "beneficiary": "me"}},
        ],
    )
    plan = plan_interpretation(interp, apartment_moved)  # the world model has the remote on the sofa
    assert actions(plan, "t0") == ["navigate(coffee_table)", "search(remote, coffee_table)"]
    assert actions(plan, "t1")[0] == "pick(remote, coffee_table)"  # found there: taken from there
    check_plan(plan, apartment_moved)


def test_else_branch_that_needs_the_lost_object_is_a_planning_error(apartment) -> None:
    text = "If the mug is on the kitchen table, switch on the kettle; otherwise bring me the mug."
    interp = make_interpretation(
        text,
        [
            {"id": "t0", "type": "check_state", "lu": "is", "dep": "conditional", "args": {"theme": "the mug", "location": "on the kitchen table"}},
            {"id": "t1", "type": "switching", "lu": "switch", "dep": "dependent_positive", "args": {"state": "on", "theme": "the kettle"}},
            {"id": "t2", "type": "bringing", "lu": "bring", "dep": "dependent_negative", "args": {"beneficiary": "me", "theme": "the mug"}},
        ],
        [{"task": "t0", "then": [{"task": "t1"}], "else": [{"task": "t2"}]}],
    )
    with pytest.raises(PlanningError, match=r"bring the mug to me.*not found.*kitchen table"):
        plan_interpretation(interp, apartment)


def test_live_state_overrides_the_world_file(apartment, check_plan) -> None:
    state = apartment.initial_state()
    state["robot"] = {"at": "kitchen", "holding": None}
    state["places"]["fridge"] = {"open": True}
    plan = plan_interpretation(samples.milk_out_of_fridge(), apartment, state=state)
    assert actions(plan, "t0") == ["navigate(fridge)", "pick(milk, fridge)"]


def test_unreachable_goal_names_the_task(apartment) -> None:
    interp = make_interpretation("Bring me the tv.", [{"id": "t0", "type": "bringing", "lu": "Bring", "args": {"beneficiary": "me", "theme": "the tv"}}])
    with pytest.raises(PlanningError, match=r"no plan for 'bring the tv to me' \(task t0\).*cannot be carried"):
        plan_interpretation(interp, apartment)


def test_execution_plan_json_round_trips(apartment) -> None:
    plan = plan_interpretation(samples.pen_on_table(), apartment)
    again = ExecutionPlan.from_dict(plan.to_dict())
    assert again.to_dict() == plan.to_dict()
    assert plan.to_dict()["nodes"][0]["condition"] == {"action": "search", "args": ["pen", "desk"]}


def test_a_named_source_is_where_the_robot_takes_from(apartment, check_plan) -> None:
    interp = make_interpretation(
        "Take a mug from the cupboard.",
        [{"id": "t0", "type": "taking", "lu": "Take", "args": {"theme": "a mug", "source": "from the cupboard"}}],
    )
    plan = plan_interpretation(interp, apartment)  # the world file has the mug on the kitchen table
    assert actions(plan, "t0") == ["navigate(cupboard)", "open(cupboard)", "pick(mug, cupboard)", "close(cupboard)"]
    check_plan(plan, apartment)


def test_a_place_given_by_a_thing_in_it(apartment) -> None:
    interp = make_interpretation(
        "Put the towel next to the kettle.",
        [{"id": "t0", "type": "placing", "lu": "Put", "args": {"theme": "the towel", "goal": "next to the kettle"}}],
    )
    plan = plan_interpretation(interp, apartment)
    assert plan.nodes[0].plan.grounded["goal"] == "counter"
    assert actions(plan, "t0")[-1] == "place_on(towel, counter)"


def test_a_bare_existence_check_looks_where_the_thing_should_be(apartment) -> None:
    text = "If there is any juice, bring it to me."
    interp = make_interpretation(
        text,
        [
            {"id": "t0", "type": "check_state", "lu": "is", "dep": "conditional", "args": {"theme": "any juice"}},
            {"id": "t1", "type": "bringing", "lu": "bring", "dep": "dependent_positive", "args": {"theme": ("it", "any juice"), "beneficiary": "to me"}},
        ],
        [{"task": "t0", "then": [{"task": "t1"}], "else": []}],
    )
    plan = plan_interpretation(interp, apartment)
    assert plan.nodes[0].plan.condition == Action("check", ("juice", "in", "fridge"))


def test_merged_restatements_are_kept_on_the_node(apartment) -> None:
    text = "Find my glasses. If you cannot find them, look in the wardrobe."
    interp = make_interpretation(
        text,
        [
            {"id": "t0", "type": "searching", "lu": "Find", "dep": "conditional", "args": {"theme": "my glasses"}},
            {"id": "t1", "type": "searching", "lu": "find them", "dep": "conditional", "args": {"theme": ("them", "my glasses")}},
            {"id": "t2", "type": "searching", "lu": "look", "dep": "dependent_negative", "args": {"location": "in the wardrobe"}},
        ],
        [{"task": "t0", "then": [], "else": [{"task": "t2"}], "merged": ["t1"]}],
    )
    plan = plan_interpretation(interp, apartment)
    assert plan.nodes[0].merged == ["t1"] and plan.to_dict()["nodes"][0]["merged"] == ["t1"]
    assert actions(plan, "t0") == ["navigate(bedside_table)", "search(glasses, bedside_table)"]
    # issue 12, item 5: the wardrobe it opened to look is closed again, found or not
    assert actions(plan, "t2") == ["navigate(wardrobe)", "open(wardrobe)", "search(glasses, wardrobe)",
                                   "close(wardrobe)"]


def test_office_world_plans(check_plan) -> None:
    office = load_world("office")
    text = "Turn on the coffee machine, then take the milk out of the fridge and give it to Maria."
    interp = make_interpretation(
        text,
        [
            {"id": "t0", "type": "switching", "lu": "Turn", "args": {"state": "on", "theme": "the coffee machine"}},
            {"id": "t1", "type": "taking", "lu": "take", "args": {"theme": "the milk", "source": "out of the fridge"}},
            {"id": "t2", "type": "bringing", "lu": "give", "args": {"theme": ("it", "the milk"), "beneficiary": "to Maria"}},
        ],
    )
    plan = plan_interpretation(interp, office)
    assert actions(plan, "t0") == ["navigate(kitchen_counter)", "switch_on(coffee_machine)"]
    assert actions(plan, "t1") == ["navigate(office_fridge)", "open(office_fridge)", "pick(milk, office_fridge)",
                                   "close(office_fridge)"]
    assert actions(plan, "t2") == ["navigate(office_a)", "hand_over(milk, maria)"]
    check_plan(plan, office)


def test_after_a_conditional_the_next_plan_runs_after_either_branch(apartment_moved, check_plan) -> None:
    text = "Open the cupboard if it is closed and get me a mug."
    interp = make_interpretation(
        text,
        [
            {"id": "t0", "type": "opening", "lu": "Open", "dep": "dependent_positive", "args": {"theme": "the cupboard"}},
            {"id": "t1", "type": "check_state", "lu": "is", "dep": "conditional", "args": {"theme": ("it", "the cupboard"), "state": "closed"}},
            {"id": "t2", "type": "bringing", "lu": "get", "args": {"beneficiary": "me", "theme": "a mug"}},
        ],
        [{"task": "t1", "then": [{"task": "t0"}], "else": []}, {"task": "t2"}],
    )
    plan = plan_interpretation(interp, apartment_moved)
    # the check goes to the cupboard first (issue 12, item 3), so both branches leave the robot there
    assert actions(plan, "t1") == ["navigate(cupboard)", "check(cupboard, open, closed)"]
    assert actions(plan, "t2")[:1] == ["pick(mug, cupboard)"]
    assert len(check_plan(plan, apartment_moved)) == 2


def test_rest_is_planned_per_branch_when_the_branches_leave_different_beliefs(apartment, check_plan) -> None:
    text = "Look in the cabinet for the pills. If you don't find them there, check the kitchen drawer. Bring them to grandma."
    interp = make_interpretation(
        text,
        [
            {"id": "t0", "type": "searching", "lu": "Look", "dep": "conditional", "args": {"location": "in the cabinet", "theme": "the pills"}},
            {"id": "t1", "type": "searching", "lu": "check", "dep": "dependent_negative", "args": {"location": "the kitchen drawer"}},
            {"id": "t2", "type": "bringing", "lu": "Bring", "args": {"theme": ("them", "the pills"), "beneficiary": "to grandma"}},
        ],
        [{"task": "t0", "then": [], "else": [{"task": "t1"}]}, {"task": "t2"}],
    )
    plan = plan_interpretation(interp, apartment)
    (node,) = plan.nodes  # the bring now ends each branch
    assert [n.plan.task_id for n in node.then] == ["t2"] and [n.plan.task_id for n in node.else_] == ["t1", "t2"]
    assert [str(a) for a in node.then[0].plan.actions][0] == "pick(medicine, cabinet)"
    assert "pick(medicine, kitchen_drawer)" in [str(a) for a in node.else_[1].plan.actions]
    assert len(check_plan(plan, apartment)) == 2


def test_rest_is_shared_when_only_the_robots_place_differs(apartment) -> None:
    plan = plan_interpretation(samples.pen_on_table(), apartment)
    assert [n.plan.task_id for n in plan.nodes] == ["t1", "t3"]
    assert [str(a) for a in plan.nodes[1].plan.actions] == ["navigate(bedroom)", "switch_off(lamp)"]


def test_a_conditional_without_an_outcome_skill_checks_its_effect(apartment, check_plan) -> None:
    text = "Turn on the fan, and if it does not work, open the front door."
    interp = make_interpretation(
        text,
        [
            {"id": "t0", "type": "switching", "lu": "Turn", "dep": "conditional", "args": {"state": "on", "theme": "the fan"}},
            {"id": "t1", "type": "opening", "lu": "open", "dep": "dependent_negative", "args": {"theme": "the front door"}},
        ],
        [{"task": "t0", "then": [], "else": [{"task": "t1"}]}],
    )
    plan = plan_interpretation(interp, apartment)
    node = plan.nodes[0]
    assert node.plan.condition == Action("check", ("fan", "powered", "on")) == node.plan.actions[-1]
    assert [str(a) for a in node.else_[0].plan.actions] == ["navigate(front_door)", "open(front_door)"]
    check_plan(plan, apartment)


def test_taking_something_to_someone_delivers_it(apartment, check_plan) -> None:
    interp = make_interpretation("Take the apple to Anna", [
        {"id": "t0", "type": "taking", "lu": "Take", "args": {"theme": "the apple", "beneficiary": "to Anna"}}])
    plan = plan_interpretation(interp, apartment)
    check_plan(plan, apartment)
    assert [str(a) for a in plan.nodes[0].plan.actions][-1] == "hand_over(apple, anna)"


def test_a_coordinated_theme_plans_the_task_for_each_thing(apartment, check_plan) -> None:
    interp = make_interpretation("Bring me my phone and my keys", [
        {"id": "t0", "type": "bringing", "lu": "Bring", "args": {"beneficiary": "me", "theme": "my phone and my keys"}}])
    plan = plan_interpretation(interp, apartment)
    check_plan(plan, apartment)
    assert [n.plan.grounded["theme"] for n in plan.nodes] == ["phone", "keys"]
    assert [str(n.plan.actions[-1]) for n in plan.nodes] == ["hand_over(phone, user)", "hand_over(keys, user)"]


def test_a_search_right_after_being_sent_somewhere_looks_there(apartment, check_plan) -> None:
    interp = make_interpretation("Go to the bedroom and look for my phone", [
        {"id": "t0", "type": "motion", "lu": "Go", "args": {"goal": "to the bedroom"}},
        {"id": "t1", "type": "searching", "lu": "look", "args": {"theme": "my phone"}}])
    plan = plan_interpretation(interp, apartment)
    check_plan(plan, apartment)
    # issue 12, item 3: searching the bedroom looks on its surfaces and in its containers
    assert plan.nodes[1].plan.searches_in == "bedroom"
    assert [n.plan.condition.args[1] for n in plan.walk() if n.plan.condition] == [
        "desk", "bedside_table", "wardrobe", "bedroom_drawer", "bedroom"]
    # where the thing is believed to be lies in the room anyway: the more precise place
    interp = make_interpretation("Go to the kitchen and find the milk", [
        {"id": "t0", "type": "motion", "lu": "Go", "args": {"goal": "to the kitchen"}},
        {"id": "t1", "type": "searching", "lu": "find", "args": {"theme": "the milk"}}])
    plan = plan_interpretation(interp, apartment)
    assert plan.nodes[1].plan.actions[-2:] == [Action("search", ("milk", "fridge")), Action("close", ("fridge",))]
