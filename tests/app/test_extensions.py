"""Extension packs: a task type, its skills and its examples declared outside the package, through language,
plan, tree and the PyBullet world (the household pack: pouring, following, waiting)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from decomplex_bt.app.extensions import (
    ExtensionError,
    ExtensionPack,
    installed,
    load_pack,
    pack_examples,
    packs_of_models,
)
from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.app.robot import EmbeddedRobot
from decomplex_bt.bt.snapshot import preorder
from decomplex_bt.contract.errors import ModelError, PlanningError
from decomplex_bt.contract.extensions import TASK_TYPE_SPECS, task_types
from decomplex_bt.contract.sink import MemorySink
from decomplex_bt.contract.skills import SKILLS
from decomplex_bt.contract.world import WorldModel, load_world
from decomplex_bt.planning.domain import domain_text
from decomplex_bt.world.skills import SIMULATIONS

POUR_AND_FOLLOW = "Pour me a glass of water and then follow me"

#: the first test to use ``household_models`` trains them (minutes on a loaded machine): a deadline against a hang
pytestmark = pytest.mark.timeout(1800)


@pytest.fixture
def household(household_pack_dir: Path) -> Iterator[ExtensionPack]:
    """The household pack, installed for one test."""
    with installed(load_pack(household_pack_dir)) as (pack,):
        yield pack


@pytest.fixture(scope="module")
def home(household_pack_dir: Path) -> WorldModel:
    """The apartment with a drinking glass on the counter (shipped with the pack)."""
    return load_world(household_pack_dir / "apartment_with_glass.yaml")


def run(text: str, world: WorldModel, interpreter, sink: MemorySink | None = None):
    pipeline = Pipeline(PipelineConfig(record=False), interpreter=interpreter)
    with EmbeddedRobot(world) as robot:
        report = pipeline.run(text, world=world, session=robot.session, sink=sink or MemorySink())
    return report


# ---------------------------------------------------------------------------- the pack itself


def test_installing_a_pack_adds_its_types_skills_operators_and_simulations_for_a_while(household_pack_dir):
    pack = load_pack(household_pack_dir)
    assert [t.name for t in pack.task_types] == ["pouring", "following", "waiting"]
    with installed(pack):
        assert task_types()[-3:] == ("pouring", "following", "waiting")
        assert SKILLS["pour"].label_of(["glass"]) == "Pour water into glass"
        assert "(:action pour" in domain_text() and "(filled ?c - item)" in domain_text()
        assert {"pour", "follow", "wait"} <= set(SIMULATIONS)
    assert "pouring" not in TASK_TYPE_SPECS and "pour" not in SKILLS and "pour" not in SIMULATIONS
    assert "(:action pour" not in domain_text()


def test_the_packs_examples_pass_the_corpus_check(household):
    examples = pack_examples(household)
    assert len(examples) >= 40 and all(e.source == "extension:household" for e in examples)
    assert {t.type for e in examples for t in e.tasks} >= {"pouring", "following", "waiting"}


def bad_pack(tmp_path: Path, household_pack_dir: Path, old: str, new: str) -> Path:
    copy = tmp_path / "pack"
    shutil.copytree(household_pack_dir, copy)
    text = (copy / "extension.yaml").read_text(encoding="utf-8")
    assert old in text
    (copy / "extension.yaml").write_text(text.replace(old, new), encoding="utf-8")
    return copy


@pytest.mark.parametrize(("old", "new", "message"), [
    ('goal: ["(followed {theme})"]', 'goal: ["(followed {leader})"]', "uses {leader}, which is none of its roles"),
    ("roles: {theme: person}", "roles: {theme: human}", "role 'theme' names a 'human'"),
    ("simulation: follow", "simulation: walk_along", "the simulation function 'walk_along' is not in the pack's module"),
    ("phrase: \"wait here\"", "phrase: \"wait here\"\n    colour: blue", "unknown keys colour"),
    ("(:action wait\n", "(:action linger\n", "the operator must be '(:action wait ...)'"),
])
def test_a_broken_pack_is_refused_naming_the_file_and_the_fix(tmp_path, household_pack_dir, old, new, message):
    with pytest.raises(ExtensionError, match=re.escape(message)) as caught:
        load_pack(bad_pack(tmp_path, household_pack_dir, old, new))
    assert "extension.yaml" in str(caught.value)


def test_a_pack_whose_pddl_does_not_fit_is_refused_when_installed(tmp_path, household_pack_dir):
    pack = load_pack(bad_pack(tmp_path, household_pack_dir, "(robot-at ?p)\n        :effect (waited)",
                              "(robot-at ?p ?q)\n        :effect (waited)"))
    with pytest.raises(ExtensionError, match="does not parse with the domain"), installed(pack):
        pass
    assert "wait" not in SKILLS and "waiting" not in TASK_TYPE_SPECS


def test_a_directory_without_a_declaration_is_no_pack(tmp_path):
    with pytest.raises(ExtensionError, match=r"has no extension\.yaml"):
        load_pack(tmp_path)


# ---------------------------------------------------------------------------- language, plan, tree, world


def test_pour_and_follow_is_understood_planned_compiled_and_executed(household, household_interpreter, home):
    interpretation = household_interpreter.interpret(POUR_AND_FOLLOW)
    assert [(t.type, t.lexical_unit.text) for t in interpretation.tasks] == [("pouring", "Pour"), ("following", "follow")]
    pour = interpretation.tasks[0]
    assert {a.role: a.text for a in pour.arguments} == {"beneficiary": "me", "container": "a glass", "theme": "water"}

    pipeline = Pipeline(PipelineConfig(record=False), interpreter=household_interpreter)
    plan = pipeline.plan(interpretation, home)
    assert [[str(a) for a in n.plan.actions] for n in plan.nodes] == [
        ["navigate(counter)", "pour(glass)", "pick(glass, counter)", "navigate(living_room)", "hand_over(glass, user)"],
        ["follow(user)"],
    ]
    assert plan.nodes[0].plan.description == "pour water into the glass for me"
    names = [n.name for n in preorder(pipeline.compile(plan, home).root)]
    assert "Pour water into glass" in names and "Follow user" in names

    report = run(POUR_AND_FOLLOW, home, household_interpreter)
    assert report.status == "success", report.error
    assert [a["action"] for a in report.actions] == ["navigate", "pour", "pick", "navigate", "hand_over", "follow"]
    (poured,) = [t for t in report.tasks if t.task == "t0"]
    assert poured.achieved and poured.reason == "the glass is full; you have the glass"
    glass = report.final_state["objects"]["glass"]
    assert glass["holder"] == "user" and glass["states"] == ["full"]


def test_wait_here_until_i_come_back_waits_a_bounded_time(household, household_interpreter, home):
    interpretation = household_interpreter.interpret("wait here until I come back")
    assert [(t.type, t.lexical_unit.text, t.arguments) for t in interpretation.tasks] == [("waiting", "wait", [])]
    report = run("wait here until I come back", home, household_interpreter)
    assert report.status == "success", report.error
    (wait,) = report.actions
    assert wait["action"] == "wait" and wait["result"] == "success"
    bound = household.simulations["wait"].__globals__["WAIT_S"]  # the pack module's bound
    assert wait["sim_time"] == pytest.approx(bound, abs=0.1)  # a fresh world's clock: the wait took the bound


def test_pouring_into_a_full_glass_fails_in_the_world(household, household_interpreter, home):
    pipeline = Pipeline(PipelineConfig(record=False), interpreter=household_interpreter)
    with EmbeddedRobot(home) as robot:
        first = pipeline.run("pour a glass of water", world=home, session=robot.session, sink=MemorySink())
        again = pipeline.run("pour a glass of water", world=home, session=robot.session, sink=MemorySink())
    assert first.status == "success", first.error
    assert again.status == "failure" and "cannot pour into the glass: it is full already" in again.error


def test_without_the_pack_the_instruction_is_rejected_with_the_reason(interpreter, home):
    # the shipped models know no pouring or following: they find no task in the sentence (models trained on
    # the corpus since read "follow" as a motion and ask where to go); nothing runs either way
    report = run(POUR_AND_FOLLOW, home, interpreter)
    assert report.status == "rejected" and not report.actions
    assert report.error.startswith((f'I found nothing to do in "{POUR_AND_FOLLOW}": say what the robot should do',
                                    "Where should I go? — no answer")), report.error


def test_the_pack_trained_models_without_the_pack_installed_say_to_install_it(household_interpreter, home):
    interpretation = household_interpreter.interpret(POUR_AND_FOLLOW)
    with pytest.raises(PlanningError, match=r"type 'pouring'.*needs the pack installed"):
        Pipeline(PipelineConfig(record=False)).plan(interpretation, home)


# ---------------------------------------------------------------------------- the models remember their packs


def test_the_manifest_lists_the_pack_and_the_models_bring_it_back(household_models, household_pack_dir):
    manifest = json.loads((household_models / "manifest.json").read_text(encoding="utf-8"))
    (entry,) = manifest["extensions"]
    assert entry["name"] == "household" and entry["task_types"] == ["pouring", "following", "waiting"]
    examples = (household_pack_dir / "examples.yaml").read_text(encoding="utf-8").count("\n- id: ")
    assert manifest["extension_examples"] == examples
    (pack,) = packs_of_models(household_models)
    assert pack.directory == household_pack_dir.resolve() and pack.digest == entry["digest"]
    assert packs_of_models(None) == []  # the shipped models have none


def test_models_of_a_changed_pack_are_refused(tmp_path, household_models, household_pack_dir):
    copy = tmp_path / "models"
    shutil.copytree(household_models, copy)
    manifest = json.loads((copy / "manifest.json").read_text(encoding="utf-8"))
    manifest["extensions"][0]["digest"] = "0" * 16
    (copy / "manifest.json").write_text(json.dumps(manifest), encoding="utf-8")
    with pytest.raises(ModelError, match=r"changed since the models .* train them again with --extra"):
        packs_of_models(copy)


def test_run_with_the_models_installs_their_pack(household_models, household_pack_dir):
    result = subprocess.run(
        [sys.executable, "-m", "decomplex_bt", "run", "--models", str(household_models), "--no-record",
         "--world", str(household_pack_dir / "apartment_with_glass.yaml"), "--json", POUR_AND_FOLLOW],
        capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report["status"] == "success" and [a["action"] for a in report["actions"]][-1] == "follow"


def test_training_with_a_pack_needs_a_directory_of_its_own(household_pack_dir):
    result = subprocess.run([sys.executable, "-m", "decomplex_bt", "train", "--extra", str(household_pack_dir)],
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 2
    assert "into a directory of their own (--output DIR)" in result.stderr
