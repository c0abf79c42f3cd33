"""The skill table: the PDDL domain agrees with it, every consumer reads it, and a skill added in a fixture works end to end."""

from __future__ import annotations

import json
from collections.abc import Iterator, Sequence

import pytest

from decomplex_bt.app.robot import EmbeddedRobot
from decomplex_bt.bt import SkillContext, compile_plan, execute
from decomplex_bt.bt.names import action_label, condition_question, outcome_labels
from decomplex_bt.bt.snapshot import preorder
from decomplex_bt.contract.errors import DecomplexError, WorldError
from decomplex_bt.contract.plan import CONDITION_SKILLS, Action, ExecutionPlan, PlanNode, TaskPlan
from decomplex_bt.contract.skills import (
    SKILLS,
    Effect,
    EffectKind,
    Param,
    Skill,
    SkillCancel,
    SkillReply,
    SkillRequest,
    UnknownSkill,
    skill,
)
from decomplex_bt.planning.domain import action_of_operator, domain_text, extra_operators, parsed_domain
from decomplex_bt.planning.search import solve
from decomplex_bt.planning.state import SOMEWHERE, apply_action
from decomplex_bt.transport.skill_client import ZenohSkillClient
from decomplex_bt.world.simulation import WorldSimulation
from decomplex_bt.world.skills import SIMULATIONS, Activity, SkillFailure, Workspace, reaches

# ---------------------------------------------------------------------------- the table and the PDDL domain


def assert_domain_matches_table() -> None:
    """Every PDDL operator is a skill with the same arguments (positions, arity, types), and back."""
    operators = parsed_domain().actions
    pddl_skills = {name for name, row in SKILLS.items() if row.pddl_args is not None}
    assert set(operators) == pddl_skills
    for name in pddl_skills:
        row, signature = SKILLS[name], operators[name].signature
        assert row.pddl_args is not None
        assert len(row.pddl_args) == len(row.params), name
        assert len(set(row.pddl_args)) == len(row.pddl_args), name
        assert all(0 <= i < len(signature) for i in row.pddl_args), name
        types = [[t.name for t in signature[i][1]] for i in row.pddl_args]
        assert types == [[p.type] for p in row.params], name


def test_the_domain_file_and_the_table_agree():
    assert_domain_matches_table()
    # the skills that are no operators the planner builds from a task: a condition (check) and the
    # calls of a relative motion ("back up a little" is the drive itself: there is nothing to search)
    assert [name for name, row in SKILLS.items() if row.pddl_args is None] == ["check", "drive", "turn"]


def test_condition_skills_are_the_tables_and_reply_with_an_outcome():
    assert set(CONDITION_SKILLS) == {"search", "check"}
    assert "search" in CONDITION_SKILLS and "navigate" not in CONDITION_SKILLS and "fly" not in CONDITION_SKILLS
    assert outcome_labels(Action("search", ("pen", "desk"))) == ("found", "not found")
    assert outcome_labels(Action("check", ("tv", "powered", "on"))) == ("yes", "no")


def test_lookup_names_the_known_skills():
    assert skill("pick").param_names == ("object", "place")
    assert SKILLS.get("fly") is None
    with pytest.raises(UnknownSkill, match=r"unknown skill 'fly' \(known: check, close, drive, hand_over"):
        skill("fly")
    with pytest.raises(DecomplexError, match="already in the table"), SKILLS.extend(skill("pick")):
        pass


@pytest.mark.parametrize(("action", "label"), [
    (Action("navigate", ("kitchen_table",)), "Navigate to kitchen_table"),
    (Action("pick", ("mug", "kitchen_table")), "Pick mug"),
    (Action("place_on", ("mug", "desk")), "Place mug on desk"),
    (Action("place_in", ("pen", "drawer")), "Place pen in drawer"),
    (Action("open", ("fridge",)), "Open fridge"),
    (Action("close", ("fridge",)), "Close fridge"),
    (Action("switch_on", ("tv",)), "Switch on tv"),
    (Action("switch_off", ("lamp",)), "Switch off lamp"),
    (Action("hand_over", ("pen", "user")), "Hand pen to user"),
    (Action("search", ("pen", "desk")), "Search desk for pen"),
    (Action("check", ("mug", "on", "desk")), "Check mug on desk"),
    (Action("check", ("coffee", "state", "hot")), "Check coffee hot"),
    (Action("check", ("milk", "holder", "user")), "Check milk user"),
    (Action("drive", ("0.3", "back")), "Drive 0.3 m back"),
    (Action("turn", ("90", "left")), "Turn 90 degrees left"),
    (Action("pick", ("mug",)), "Pick mug"),  # too few arguments: the name and the arguments
    (Action("fly_to", ("moon",)), "Fly to moon"),
])
def test_node_labels_come_from_the_table(action, label):
    assert action_label(action) == label


def test_condition_questions_come_from_the_table():
    def preposition(place: str) -> str:
        return "on" if place == "desk" else "in"

    assert condition_question(Action("search", ("pen", "desk"))) == "Find pen at desk?"
    assert condition_question(Action("search", ("pen", "desk")), preposition) == "Find pen on desk?"
    assert condition_question(Action("search", ("pen", "drawer")), preposition) == "Find pen in drawer?"
    assert condition_question(Action("check", ("mug", "in", "kitchen"))) == "Is mug in kitchen?"
    assert condition_question(Action("check", ("milk", "holder", "user"))) == "Does user hold milk?"
    assert condition_question(Action("check", ("tv", "powered", "on"))) == "Is tv on?"
    assert condition_question(Action("open", ("fridge",))) == "Open fridge?"


def test_the_planner_state_changes_as_each_row_says(apartment):
    state = apartment.initial_state()
    moved = apply_action(state, apartment, Action("navigate", ("kitchen_table",)))
    assert moved["robot"]["at"] == "kitchen_table" and state["robot"]["at"] != "kitchen_table"
    held = apply_action(moved, apartment, Action("pick", ("mug", "kitchen_table")))
    assert held["robot"]["holding"] == "mug" and held["objects"]["mug"] == {"holder": "robot"}
    put = apply_action(held, apartment, Action("place_on", ("mug", "desk")))
    assert put["robot"]["holding"] is None and put["objects"]["mug"] == {"on": "desk"}
    given = apply_action(held, apartment, Action("hand_over", ("mug", "user")))
    assert given["robot"]["holding"] is None and given["objects"]["mug"] == {"holder": "user"}
    assert apply_action(state, apartment, Action("open", ("fridge",)))["places"]["fridge"]["open"] is True
    assert apply_action(state, apartment, Action("close", ("fridge",)))["places"]["fridge"]["open"] is False
    assert apply_action(state, apartment, Action("switch_on", ("tv",)))["objects"]["tv"]["powered"] is True
    for condition in (Action("search", ("pen", "desk")), Action("check", ("tv", "powered", "on"))):
        assert apply_action(state, apartment, condition) == state
    # a drive takes the robot off the place it was at; a turn on the spot leaves it there
    assert apply_action(moved, apartment, Action("drive", ("0.3", "back")))["robot"]["at"] == SOMEWHERE
    assert apply_action(moved, apartment, Action("turn", ("90", "left")))["robot"]["at"] == "kitchen_table"


# ---------------------------------------------------------------------------- the wire


def test_skill_messages_keep_their_json():
    request = SkillRequest("r1", ("mug", "desk"), timeout_s=31.0)
    assert json.dumps(request.to_dict()) == '{"request_id": "r1", "args": ["mug", "desk"], "timeout_s": 31.0}'
    assert SkillRequest.from_dict(request.to_dict()) == request
    assert SkillRequest("r2").to_dict() == {"request_id": "r2", "args": []}
    reply = SkillReply("r1", "search", ["pen", "desk"], "success", True, "", 12.3456789, 1.0)
    assert list(reply.to_dict()) == ["request_id", "skill", "args", "result", "outcome", "message", "sim_time",
                                     "duration_sim"]
    assert reply.to_dict()["sim_time"] == 12.345679
    assert SkillReply.from_dict(reply.to_dict()).to_dict() == reply.to_dict()
    assert SkillReply.from_dict({"result": "failure", "message": "busy"}).ok is False
    assert SkillCancel.from_dict(SkillCancel("r1").to_dict()) == SkillCancel("r1")


# ---------------------------------------------------------------------------- a skill added in a fixture

WAVE = Skill("wave", (Param("person", "person"),), "wave to a person where the robot is",
             pddl_args=(0,), label="Wave to {person}")

WAVE_OPERATOR = """
  (:action wave
    :parameters (?h - person ?p - place)
    :precondition (and (robot-at ?p) (person-at ?h ?p))
    :effect (greeted ?h))
"""


def simulate_wave(ws: Workspace, args: Sequence[str]) -> Activity:
    """The toy skill in the world: the person must be where the robot is."""
    (person,) = args
    if person not in ws.world.people:
        raise SkillFailure(f"there is nobody called {person!r}")
    if not reaches(ws, ws.world.people[person].at):
        raise SkillFailure(f"cannot wave to {person}: the robot is at the {ws.robot_at}")
    return Activity(0.5 / ws.speed)


@pytest.fixture
def wave() -> Iterator[dict]:
    """The toy ``wave`` skill: one row, one PDDL operator, one simulation function; gone after the test."""
    with SKILLS.extend(WAVE), extra_operators(WAVE_OPERATOR, predicates="(greeted ?h - person)"):
        yield {**SIMULATIONS, "wave": simulate_wave}
    assert "wave" not in SKILLS and "wave" not in domain_text()


def test_the_planner_plans_with_an_added_skill(wave):
    assert_domain_matches_table()
    problem = """(define (problem greet) (:domain home-robot)
      (:objects grandma - person sofa - furniture living_room - room)
      (:init (robot-at living_room) (person-at grandma sofa))
      (:goal (greeted grandma)))"""
    operators = solve(problem, deadline_s=30.0)
    assert operators is not None
    assert [action_of_operator(op) for op in operators] == [Action("navigate", ("sofa",)), Action("wave", ("grandma",))]


def test_the_world_refuses_to_start_without_a_simulation_of_every_skill(wave, apartment):
    with pytest.raises(WorldError, match="cannot simulate the skill\\(s\\) wave"):
        WorldSimulation(apartment)


def test_the_world_runs_an_added_skill(wave, apartment):
    with WorldSimulation(apartment, simulations=wave) as sim:
        assert sim.execute("navigate", ["sofa"]).ok
        assert sim.execute("wave", ["grandma"]).ok
        assert sim.execute("wave", []).message == "wave needs 1 argument(s) (person), got 0: []"
        sim.execute("navigate", ["kitchen"])
        assert sim.execute("wave", ["grandma"]).message == "cannot wave to grandma: the robot is at the kitchen"


def test_an_added_skill_runs_in_a_tree_over_zenoh(wave, apartment):
    plan = ExecutionPlan("wave to grandma", "apartment", [PlanNode(TaskPlan(
        "t0", "greeting", "wave to grandma", actions=[Action("navigate", ("sofa",)), Action("wave", ("grandma",))]))])
    tree = compile_plan(plan, world=apartment)
    assert "Wave to grandma" in [node.name for node in preorder(tree.root)]
    with EmbeddedRobot(apartment, robot="waver", server_options={"simulations": wave}) as robot:
        result = execute(tree, SkillContext(ZenohSkillClient(robot.session, robot.keys)))
    assert result.status == "success", result.message
    assert [(a["action"], a["result"]) for a in result.actions] == [("navigate", "success"), ("wave", "success")]


def test_an_added_row_changes_the_planner_state_and_the_conditions(apartment):
    teleport = Skill("teleport", (Param("place", "place"),), "appear at a place", pddl_args=None,
                     label="Teleport to {place}", effects=(Effect(EffectKind.MOVE, ("place",)),))
    listen = Skill("listen", (Param("person", "person"),), "hear whether a person speaks", pddl_args=None,
                   label="Listen to {person}", question="Does {person} speak?", condition=True)
    with SKILLS.extend(teleport, listen):
        state = apply_action(apartment.initial_state(), apartment, Action("teleport", ("bathroom",)))
        assert state["robot"]["at"] == "bathroom"
        assert "listen" in CONDITION_SKILLS
        assert condition_question(Action("listen", ("tom",))) == "Does tom speak?"
    assert "listen" not in CONDITION_SKILLS
