"""``decomplex-bt skills``: every skill of the table with its arguments, preconditions and effects."""

from __future__ import annotations

import json

from decomplex_bt.cli import main
from decomplex_bt.contract.skills import SKILLS, Param, Skill
from decomplex_bt.planning.domain import extra_operators


def catalogue(capsys) -> dict:
    assert main(["skills", "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_skills_json_lists_every_row_of_the_table_with_its_arguments(capsys):
    listing = catalogue(capsys)
    assert listing["version"] == 1
    assert [s["name"] for s in listing["skills"]] == list(SKILLS)
    for entry in listing["skills"]:
        row = SKILLS[entry["name"]]
        assert entry["arguments"] == [{"name": p.name, "type": p.type} for p in row.params]
        assert set(entry) == {"name", "summary", "arguments", "condition", "outcomes", "effects", "label", "pddl"}


def test_preconditions_and_effects_come_from_the_pddl_operator_in_the_skills_own_words(capsys):
    by_name = {s["name"]: s for s in catalogue(capsys)["skills"]}
    pick = by_name["pick"]
    assert "(obj-at ?object ?place)" in pick["pddl"]["preconditions"] and "(handempty)" in pick["pddl"]["preconditions"]
    assert pick["pddl"]["adds"] == ["(holding ?object)"]
    assert pick["effects"] == [{"kind": "take", "args": ["object"], "value": None}]
    switch = by_name["switch_off"]  # the robot's place is an operator parameter, not a skill argument
    assert [p["name"] for p in switch["pddl"]["parameters"]] == ["?appliance", "?p"]
    search = by_name["search"]
    assert search["condition"] is True and search["outcomes"] == ["found", "not found"]
    check = by_name["check"]  # built by the planner from a goal: no operator
    assert check["pddl"] is None and check["condition"] is True


def test_a_skill_added_to_the_table_and_the_domain_is_listed(capsys):
    wave = Skill("wave", (Param("person", "person"),), "wave at a person", pddl_args=(0,), label="Wave at {person}")
    operator = """(:action wave
    :parameters (?h - person ?p - place)
    :precondition (and (robot-at ?p) (person-at ?h ?p))
    :effect (greeted ?h))"""
    with SKILLS.extend(wave), extra_operators(operator, predicates="(greeted ?h - person)"):
        entry = catalogue(capsys)["skills"][-1]
    assert entry["name"] == "wave"
    assert entry["pddl"]["preconditions"] == ["(robot-at ?p)", "(person-at ?person ?p)"]


def test_skills_as_text_gives_each_skill_its_signature_and_preconditions(capsys):
    assert main(["skills"]) == 0
    out = capsys.readouterr().out
    assert "pick(object: item, place: place)" in out
    assert "preconditions: (robot-at ?place) (obj-at ?object ?place)" in out
    assert "outcome: found / not found" in out
    assert f"{len(SKILLS)} skills" in out
