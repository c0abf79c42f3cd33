"""Issue 12, items 3-5, at the planner: where searches look, where checks are made, what is closed again."""

from __future__ import annotations

from decomplex_bt.contract.plan import Action, ExecutionPlan, PlanNode
from decomplex_bt.planning.planner import plan_interpretation
from decomplex_bt.planning.samples import make_interpretation


def spots(plan: ExecutionPlan) -> list[str]:
    """The places the plan's searches look at, depth first."""
    return [n.plan.condition.args[1] for n in plan.walk() if n.plan.condition and n.plan.condition.name == "search"]


def path(nodes: list[PlanNode], found_at: str | None) -> list[str]:
    """The actions of the path where the search finds the thing at ``found_at`` (None: nowhere)."""
    out: list[str] = []
    for node in nodes:
        out += [str(a) for a in node.plan.actions]
        if node.is_conditional:
            found = node.plan.condition is not None and node.plan.condition.args[-1] == found_at
            return out + path((node.then if found else node.else_) or [], found_at)
    return out


def search(text: str, theme: str, location: str | None = None, *, lu: str = "Look") -> object:
    args = {"theme": theme} | ({"location": location} if location else {})
    return make_interpretation(text, [{"id": "t0", "type": "searching", "lu": lu, "args": args}])


def test_a_room_search_looks_at_every_surface_and_into_every_container(apartment, check_plan) -> None:
    plan = plan_interpretation(search("Look for the milk in the kitchen", "the milk", "in the kitchen"), apartment)
    check_plan(plan, apartment)
    # the believed place first, then the others in world order, then the room at large
    assert spots(plan) == ["fridge", "kitchen_table", "counter", "cupboard", "kitchen_drawer", "kitchen"]
    assert all(n.plan.searches_in == "kitchen" for n in plan.walk() if n.plan.condition)
    assert path(plan.nodes, "fridge") == ["navigate(fridge)", "open(fridge)", "search(milk, fridge)", "close(fridge)"]
    assert path(plan.nodes, None) == [
        "navigate(fridge)", "open(fridge)", "search(milk, fridge)",
        "close(fridge)", "navigate(kitchen_table)", "search(milk, kitchen_table)",
        "navigate(counter)", "search(milk, counter)",
        "navigate(cupboard)", "open(cupboard)", "search(milk, cupboard)",
        "close(cupboard)", "navigate(kitchen_drawer)", "open(kitchen_drawer)", "search(milk, kitchen_drawer)",
        "close(kitchen_drawer)", "search(milk, kitchen)"]
    restoring = [n for n in plan.walk() if n.plan.restores]
    assert restoring and all(n.plan.task_type == "closing" and n.plan.actions[0].name == "close" for n in restoring)


def test_the_plan_json_says_which_room_a_spot_search_covers_and_what_only_restores(apartment) -> None:
    plan = plan_interpretation(search("Look for the milk in the kitchen", "the milk", "in the kitchen"), apartment)
    d = plan.to_dict()
    first = d["nodes"][0]
    assert first["searches_in"] == "kitchen" and "restores" not in first
    assert first["then"][0]["restores"] is True
    assert ExecutionPlan.from_dict(d).to_dict() == d
    simple = plan_interpretation(search("Look for the pen on the desk", "the pen", "on the desk"), apartment).to_dict()
    assert "searches_in" not in simple["nodes"][0] and "restores" not in simple["nodes"][0]


def test_an_unlisted_thing_is_searched_for_by_its_words(apartment, check_plan) -> None:
    plan = plan_interpretation(search("Look for the blue umbrella in the hallway", "the blue umbrella",
                                      "in the hallway"), apartment)
    check_plan(plan, apartment)
    assert spots(plan) == ["shoe_rack", "hallway"]
    assert plan.nodes[0].plan.grounded["theme"] == "blue_umbrella"
    # with no place named it looks around the room the robot is in
    plan = plan_interpretation(search("Find my umbrella", "my umbrella", lu="Find"), apartment)
    assert spots(plan) == ["coffee_table", "sofa", "bookshelf", "living_room"]


def test_a_check_is_made_where_the_robot_can_see(apartment, check_plan) -> None:
    def check(text: str, args: dict) -> list[str]:
        interp = make_interpretation(text, [
            {"id": "t0", "type": "check_state", "lu": "is", "dep": "conditional", "args": args},
            {"id": "t1", "type": "switching", "lu": "turn", "dep": "dependent_positive",
             "args": {"state": "off", "theme": "the lamp"}}],
            [{"task": "t0", "then": [{"task": "t1"}], "else": []}])
        plan = plan_interpretation(interp, apartment)
        check_plan(plan, apartment)
        return [str(a) for a in plan.nodes[0].plan.actions]

    assert check("If the milk is in the fridge, turn off the lamp", {"theme": "the milk", "location": "in the fridge"}) \
        == ["navigate(fridge)", "open(fridge)", "check(milk, in, fridge)"]
    assert check("If the tv is on, turn off the lamp", {"theme": "the tv", "state": "on"}) \
        == ["check(tv, powered, on)"]  # the robot starts in the living room, where the tv stands
    assert check("If the fridge is open, turn off the lamp", {"theme": "the fridge", "state": "open"}) \
        == ["navigate(fridge)", "check(fridge, open, open)"]
    assert check("If the coffee is hot, turn off the lamp", {"theme": "the coffee", "state": "hot"}) \
        == ["navigate(counter)", "check(coffee, state, hot)"]


def test_the_fridge_opened_to_look_into_it_is_closed_on_both_branches(apartment, check_plan) -> None:
    interp = make_interpretation("If the milk is in the fridge, turn off the lamp", [
        {"id": "t0", "type": "check_state", "lu": "is", "dep": "conditional",
         "args": {"theme": "the milk", "location": "in the fridge"}},
        {"id": "t1", "type": "switching", "lu": "turn", "dep": "dependent_positive",
         "args": {"state": "off", "theme": "the lamp"}}],
        [{"task": "t0", "then": [{"task": "t1"}], "else": []}])
    plan = plan_interpretation(interp, apartment)
    check_plan(plan, apartment)
    node = plan.nodes[0]
    assert [str(a) for a in node.then[0].plan.actions] == ["close(fridge)", "navigate(bedroom)", "switch_off(lamp)"]
    assert [str(a) for n in node.else_ for a in n.plan.actions] == ["close(fridge)"]


def test_a_container_the_person_asked_to_open_stays_open(apartment, check_plan) -> None:
    interp = make_interpretation("Open the fridge and take the milk", [
        {"id": "t0", "type": "opening", "lu": "Open", "args": {"theme": "the fridge"}},
        {"id": "t1", "type": "taking", "lu": "take", "args": {"theme": "the milk"}}])
    plan = plan_interpretation(interp, apartment)
    check_plan(plan, apartment)
    assert [str(a) for n in plan.nodes for a in n.plan.actions] == [
        "navigate(fridge)", "open(fridge)", "pick(milk, fridge)"]


def test_putting_something_away_closes_the_container_after(apartment, check_plan) -> None:
    interp = make_interpretation("Put the apple in the fridge", [
        {"id": "t0", "type": "placing", "lu": "Put", "args": {"theme": "the apple", "goal": "in the fridge"}}])
    plan = plan_interpretation(interp, apartment)
    check_plan(plan, apartment)
    assert [str(a) for a in plan.nodes[0].plan.actions][-3:] == ["open(fridge)", "place_in(apple, fridge)", "close(fridge)"]


def test_found_in_the_other_branch_the_positive_tasks_follow(apartment, check_plan) -> None:
    text = "Bring me my glasses if you find them on the nightstand; if you cannot, search the wardrobe."
    interp = make_interpretation(text, [
        {"id": "t0", "type": "bringing", "lu": "Bring", "dep": "dependent_positive",
         "args": {"beneficiary": "me", "theme": "my glasses"}},
        {"id": "t1", "type": "searching", "lu": "find", "dep": "conditional",
         "args": {"theme": ("them", "my glasses"), "location": "on the nightstand"}},
        {"id": "t2", "type": "searching", "lu": "search", "dep": "dependent_negative",
         "args": {"location": "the wardrobe"}}],
        [{"task": "t1", "then": [{"task": "t0"}], "else": [{"task": "t2"}]}])
    plan = plan_interpretation(interp, apartment)
    check_plan(plan, apartment)
    (else_,) = plan.nodes[0].else_
    assert else_.is_conditional and else_.plan.condition == Action("search", ("glasses", "wardrobe"))
    assert [n.plan.task_id for n in else_.then] == ["t0"]
    assert [str(a) for a in else_.then[0].plan.actions] == [
        "pick(glasses, wardrobe)", "close(wardrobe)", "navigate(living_room)", "hand_over(glasses, user)"]
    assert [str(a) for n in else_.else_ for a in n.plan.actions] == ["close(wardrobe)"]


def test_many_room_searches_stay_small(apartment, check_plan) -> None:
    rooms = [("the milk", "in the kitchen"), ("the glasses", "in the bedroom"), ("the remote", "in the living room"),
             ("the towel", "in the bathroom")]
    tasks = [{"id": f"t{k}", "type": "searching", "lu": "look", "args": {"theme": theme, "location": where}}
             for k, (theme, where) in enumerate(rooms)]
    tasks.append({"id": "t4", "type": "switching", "lu": "switch", "args": {"state": "off", "theme": "the lamp"}})
    text = "look for the milk in the kitchen, look for the glasses in the bedroom, look for the remote in the " \
           "living room, look for the towel in the bathroom and switch off the lamp"
    plan = plan_interpretation(make_interpretation(text, tasks), apartment)
    check_plan(plan, apartment)
    # nothing after a search needs the thing, so what follows each one is planned once, not once per spot
    assert [n.plan.task_id for n in plan.nodes] == ["t0", "t1", "t2", "t3", "t4"]
    assert len(plan.walk()) < 40
    # "bring it" after each: planned per spot, but within the spot budget
    for k in range(4):
        tasks.insert(2 * k + 1, {"id": f"b{k}", "type": "bringing", "lu": "bring",
                                 "args": {"theme": ("it", rooms[k][0]), "beneficiary": "to me"}})
    text = "look for the milk in the kitchen and bring it to me, look for the glasses in the bedroom and bring " \
           "it to me, look for the remote in the living room and bring it to me, look for the towel in the " \
           "bathroom and bring it to me and switch off the lamp"
    plan = plan_interpretation(make_interpretation(text, tasks), apartment)
    assert len(plan.walk()) < 400
