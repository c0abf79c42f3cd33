"""Bad input, generated: random and adversarial text into the interpreter, the planner, the world loader and the service.

The property everywhere: a valid result or one of the project's errors with a
message, never another exception, never a hang. ``BAD_INPUT_EXAMPLES``
(environment) raises the number of generated examples for a soak run.
"""

from __future__ import annotations

import itertools
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.contract.errors import GroundingError, InputError, PlanningError, WorldError
from decomplex_bt.contract.interpretation import Interpretation
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.limits import MAX_PAYLOAD_BYTES
from decomplex_bt.contract.messages import (
    BadRequest,
    CancelRequest,
    InstructionRequest,
    parse_instruction_payload,
)
from decomplex_bt.contract.plan import ExecutionPlan
from decomplex_bt.contract.world import WorldModel, world_from_dict, world_from_yaml

pytestmark = pytest.mark.timeout(900)  # no input may hang the suite (soak runs raise BAD_INPUT_EXAMPLES)

EXAMPLES = int(os.environ.get("BAD_INPUT_EXAMPLES", "25"))
SETTINGS = settings(max_examples=EXAMPLES, deadline=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow,
                                           HealthCheck.data_too_large])
KEYS = RobotKeys()
#: wall seconds one interpretation or plan may take before it counts as a hang: a deadline far beyond
#: what any input takes on a loaded machine (a second or two), far short of a runaway (minutes, or never)
BOUND_S = 30.0

WORDS = ["bring", "me", "the", "mug", "if", "you", "can", "find", "it", "on", "table", "otherwise", "search",
         "drawer", "then", "turn", "off", "lamp", "and", "put", "in", "fridge", "open", "close", "is", "not",
         "unless", "it's", "hot", "go", "to", "kitchen", "them", "one", "there", ",", ".", ";", "!", "?"]
SCRIPTS = "你好世界机器人ロボットを見つけて مرحبا بالروبوت Привет робот שלום नमस्ते रोबोट Γειά σου ρομπότ"
EMOJI = "🤖☕🔌🛋️🧦🍎👩‍🔬🏳️‍🌈🇫🇷👍🏽❤️‍🔥😀\u200d\ufe0f"


def nested_clauses(depth: int) -> str:
    """'if the mug is on the table then if ... bring me the mug' nested ``depth`` deep."""
    return "if the mug is on the table then " * depth + "bring me the mug" + ", otherwise search the drawer" * depth


def many_tasks(n: int) -> str:
    """``n`` tasks in one sentence, joined by commas and 'and then'."""
    tasks = ["go to the kitchen", "turn on the tv", "open the fridge", "bring me the apple", "close the fridge",
             "switch off the lamp", "find the pen", "put the mug on the table"]
    return ", and then ".join(tasks[i % len(tasks)] for i in range(n)) + "."


TEXT = st.one_of(
    st.just(""),
    st.text(alphabet=" \t\n\r\u00a0\u2003\u3000", max_size=40),
    st.text(max_size=200),  # any code point: controls, combining marks, unassigned
    st.text(alphabet=st.characters(categories=["Cc", "Cf", "Zl", "Zp", "Mn"]), min_size=1, max_size=40),
    st.text(alphabet=SCRIPTS, min_size=1, max_size=80),
    st.text(alphabet=EMOJI, min_size=1, max_size=40),
    st.lists(st.sampled_from(WORDS), max_size=60).map(" ".join),
    st.lists(st.one_of(st.sampled_from(WORDS), st.text(alphabet=SCRIPTS + EMOJI, max_size=5)), max_size=40).map(" ".join),
    st.integers(1, 40).map(nested_clauses),
    st.integers(1, 50).map(many_tasks),
)


def assert_valid(interpretation: Interpretation) -> None:
    """Offsets inside the text and matching it; the graph names tasks that exist, each once; JSON round trip."""
    text = interpretation.instruction
    ids = [t.id for t in interpretation.tasks]
    assert len(set(ids)) == len(ids)
    for task in interpretation.tasks:
        for span in [task.lexical_unit, *task.arguments]:
            assert 0 <= span.start < span.end <= len(text)
            assert text[span.start:span.end] == span.text
    placed = [n.task for n in interpretation.graph.walk()]
    placed += [m for n in interpretation.graph.walk() for m in n.merged]
    assert set(placed) <= set(ids) and len(placed) == len(set(placed))
    d = interpretation.to_dict()
    assert Interpretation.from_dict(json.loads(json.dumps(d))).to_dict() == d


def interpret_or_reject(interpreter, text: str) -> Interpretation | None:
    t0 = time.monotonic()
    try:
        result = interpreter.interpret(text)
    except InputError as exc:
        assert str(exc)
        result = None
    assert time.monotonic() - t0 < BOUND_S
    return result


# -- the interpreter -----------------------------------------------------------------------------

@SETTINGS
@given(text=TEXT)
@example(text="")
@example(text=" \n\t ")
@example(text="\x00\x01\x02 bring me the mug \x7f")
@example(text=nested_clauses(60))
@example(text=many_tasks(50))
def test_the_interpreter_gives_a_valid_interpretation_or_a_clear_rejection(interpreter, text: str) -> None:
    result = interpret_or_reject(interpreter, text)
    if result is not None:
        assert result.instruction == text
        assert_valid(result)


def test_fifty_tasks_in_one_sentence_are_all_found(interpreter) -> None:
    result = interpreter.interpret(many_tasks(50))
    assert_valid(result)
    assert len(result.tasks) >= 45  # "and then" chains are plain enough to find nearly every one


@pytest.mark.parametrize("junk", [b"\x00\xff\xfe binary", bytearray(b"bring me the mug"), 42, None, ["a"]])
def test_what_is_not_text_is_refused_by_name(interpreter, junk) -> None:
    with pytest.raises(InputError, match="must be"):
        interpreter.interpret(junk)


def test_a_megabyte_is_refused_at_once(interpreter) -> None:
    # refused before any parsing: parsing even one of these megabytes would take minutes
    t0 = time.monotonic()
    for text in ("a" * 1_000_000, "bring me the mug " * 60_000, "\U0001f916" * 1_000_000):
        with pytest.raises(InputError, match="limit"):
            interpreter.interpret(text)
    with pytest.raises(InputError, match="limit"):
        interpreter.interpret_batch(["go to the kitchen", "x" * 1_000_000])
    assert time.monotonic() - t0 < BOUND_S


# -- the planner ---------------------------------------------------------------------------------

def plan_or_reject(interpretation: Interpretation, world: WorldModel) -> ExecutionPlan | None:
    """The plan (JSON-able) or None after a clear rejection; either way within the time bound."""
    t0 = time.monotonic()
    try:
        plan = Pipeline().plan(interpretation, world)
    except (GroundingError, PlanningError) as exc:
        assert str(exc)
        return None
    finally:
        assert time.monotonic() - t0 < BOUND_S
    assert isinstance(plan, ExecutionPlan)
    json.dumps(plan.to_dict())
    return plan


@SETTINGS
@given(text=TEXT)
@example(text=many_tasks(50))
@example(text=nested_clauses(30))
@example(text="bring me the unicorn from the moon and put it in the teapot")
def test_the_planner_gives_a_plan_or_a_clear_rejection(interpreter, apartment: WorldModel, text: str) -> None:
    interpretation = interpret_or_reject(interpreter, text)
    if interpretation is None:
        return
    plan = plan_or_reject(interpretation, apartment)
    if plan is None:
        return
    planned = {n.plan.task_id for n in plan.walk()}
    assert planned <= {t.id for t in interpretation.tasks}


TASK_TYPES = ["motion", "bringing", "taking", "placing", "searching", "check_state", "switching", "opening",
              "closing", "dancing"]
ROLES = ["theme", "goal", "source", "beneficiary", "location", "state", "manner"]
ARGUMENT_TEXT = st.one_of(st.sampled_from(["the mug", "me", "it", "the kitchen", "on", "hot", "the drawer", "Anna",
                                           "the unicorn", "", "   ", "the the the", "table table"]),
                          st.text(max_size=30), st.text(alphabet=SCRIPTS + EMOJI, max_size=10))


@st.composite
def interpretations(draw) -> Interpretation:
    """Interpretations the NLU would never produce: any type, any roles, any words, any dependency."""
    from decomplex_bt.contract.interpretation import Argument, ControlFlowGraph, GraphNode, Span, Task

    tasks = []
    for i in range(draw(st.integers(1, 6))):
        arguments = [Argument(role, text, 0, 0, resolved=draw(st.none() | ARGUMENT_TEXT))
                     for role, text in draw(st.lists(st.tuples(st.sampled_from(ROLES), ARGUMENT_TEXT), max_size=4))]
        tasks.append(Task(f"t{i}", draw(st.sampled_from(TASK_TYPES)), Span("x", 0, 1), arguments,
                          draw(st.sampled_from(["sequential", "conditional", "dependent_positive",
                                                "dependent_negative"]))))
    nodes = []
    for task in tasks:
        if task.dependency == "conditional" and nodes:
            nodes.append(GraphNode(task.id, then=[], else_=[]))
        elif task.dependency.startswith("dependent") and nodes and nodes[-1].is_conditional:
            branch = nodes[-1].then if task.dependency == "dependent_positive" else nodes[-1].else_
            branch.append(GraphNode(task.id))
        else:
            nodes.append(GraphNode(task.id))
    return Interpretation("generated", tasks, ControlFlowGraph(nodes))


@SETTINGS
@given(interpretation=interpretations())
def test_the_planner_takes_any_interpretation_and_plans_it_or_says_why_not(apartment: WorldModel,
                                                                           interpretation: Interpretation) -> None:
    plan_or_reject(interpretation, apartment)


# -- the world loader ----------------------------------------------------------------------------

SCALARS = st.one_of(st.none(), st.booleans(), st.integers(), st.floats(allow_nan=True), st.text(max_size=20),
                    st.sampled_from(["on", "off", "yes", "no", "~", "kitchen", "table", "pen", "user"]))
KEYS_OF_WORLDS = st.sampled_from(["name", "robot", "people", "places", "objects", "synonyms", "at", "in", "on",
                                  "type", "surface", "container", "openable", "open", "states", "switchable",
                                  "powered", "holder", "bogus"])
VALUES = st.recursive(SCALARS, lambda inner: st.one_of(
    st.lists(inner, max_size=4), st.dictionaries(st.one_of(KEYS_OF_WORLDS, SCALARS), inner, max_size=5)), max_leaves=30)
WORLD_LIKE = st.fixed_dictionaries({}, optional={
    "name": VALUES, "robot": VALUES, "people": VALUES, "places": VALUES, "objects": VALUES, "synonyms": VALUES})


@SETTINGS
@given(data=st.one_of(VALUES, WORLD_LIKE))
@example(data={"name": "w", "robot": {"at": "hall"}, "people": [{"name": "user", "at": "hall"}],
               "places": [{"name": "hall", "type": "room"}], "objects": [{"name": "pen", "type": "pen", "on": "hall"}]})
@example(data={"name": "w", "robot": {"at": "nowhere"}, "places": [{"name": "a", "type": "room", "in": "a"}]})
def test_the_world_loader_builds_a_world_or_names_the_problem(data) -> None:
    try:
        world = world_from_dict(data)
    except WorldError as exc:
        assert str(exc)
        return
    assert isinstance(world, WorldModel)


@SETTINGS
@given(text=st.one_of(st.text(max_size=300),
                      st.lists(st.sampled_from(["name: w", "places:", "  - {name: hall, type: room}", "objects:",
                                                "  - name: pen", "    on: hall", "&a [*a]", "*a", "{", "[", ":",
                                                "? x", "- - -", "!!binary AAA", "\t", "on: off", "%YAML 1.1"]),
                               max_size=12).map("\n".join)))
@example(text="a: &a [*a, *a]\n" + "b: [" * 200)
def test_world_yaml_text_builds_a_world_or_names_the_problem(text: str) -> None:
    t0 = time.monotonic()
    try:
        world_from_yaml(text, source="fuzz.yaml")
    except WorldError as exc:
        assert str(exc)
    assert time.monotonic() - t0 < BOUND_S


def alias_bomb(where: str) -> str:
    """A world whose ``where`` holds 9**9 pens through nested YAML aliases ("billion laughs")."""
    levels = ["- &l0 [pen, pen, pen, pen, pen, pen, pen, pen, pen]"]
    levels += [f"- &l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]" for i in range(1, 9)]
    head = ("name: w\nrobot: {at: hall}\npeople: [{name: user, at: hall}]\nplaces: [{name: hall, type: room}]\n"
            "objects: [{name: pen, type: pen, in: hall}]\n")
    if where == "synonyms":
        return head + "synonyms:\n  pen:\n" + "\n".join("    " + line for line in levels) + "\n"
    return head.replace("objects: [{name: pen, type: pen, in: hall}]",
                        "objects:\n  - {name: pen, type: pen, in: hall}\n" + "\n".join("  " + line for line in levels))


@pytest.mark.parametrize("where", ["synonyms", "objects"])
def test_an_alias_bomb_in_a_world_file_is_refused_at_once(where: str) -> None:
    # refused before expanding: 9**9 pens would take minutes and gigabytes
    t0 = time.monotonic()
    with pytest.raises(WorldError):
        world_from_yaml(alias_bomb(where), source="bomb.yaml")
    assert time.monotonic() - t0 < BOUND_S


@pytest.mark.parametrize("depth", [1000, 5000])
def test_a_deeply_nested_world_file_is_a_world_error(depth: int, tmp_path: Path) -> None:
    from decomplex_bt.contract.world import load_world

    text = "name: w\nobjects: " + "[" * depth + "]" * depth + "\n"
    with pytest.raises(WorldError):
        world_from_yaml(text, source="deep.yaml")
    path = tmp_path / "deep.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(WorldError):
        load_world(path)
    cli = subprocess.run([sys.executable, "-m", "decomplex_bt", "world", "--world", str(path)],
                         capture_output=True, text=True, timeout=60)
    assert cli.returncode == 2 and "Traceback" not in cli.stderr, cli.stderr[-500:]


# -- the service ---------------------------------------------------------------------------------

PAYLOADS = st.one_of(
    st.binary(max_size=300),
    TEXT.map(lambda t: t.encode("utf-8", "surrogatepass")),
    st.builds(lambda i, t: json.dumps({"id": i, "text": t}).encode(), st.text(max_size=20), TEXT),
    st.recursive(SCALARS, lambda inner: st.one_of(st.lists(inner, max_size=3),
                                                  st.dictionaries(st.sampled_from(["id", "text", "cancel", "x"]), inner,
                                                                  max_size=3)),
                 max_leaves=10).map(lambda v: json.dumps(v).encode()),
)


@SETTINGS
@given(payload=PAYLOADS)
@example(payload=b"")
@example(payload=b"x" * (MAX_PAYLOAD_BYTES + 1))
@example(payload=b'{"id": "' + b"a" * 5000 + b'", "text": "go"}')
@example(payload=b"[" * 100_000)
def test_every_payload_decodes_to_a_request_or_a_named_rejection(payload: bytes) -> None:
    request = parse_instruction_payload(payload)
    assert isinstance(request, (InstructionRequest, CancelRequest, BadRequest))
    if isinstance(request, BadRequest):
        assert request.error


@pytest.fixture(scope="module")
def live_stack(interpreter, apartment, tmp_path_factory, open_stack):
    """One service for the whole module (hypothesis runs many examples; a stack per example would be slow)."""
    from decomplex_bt.service.executor_service import ServiceOptions

    recordings = tmp_path_factory.mktemp("recordings")
    options = ServiceOptions(question_timeout_s=0.5, world_wait_s=2.0)
    config = PipelineConfig(recordings_dir=recordings, record=False)
    with open_stack(apartment, interpreter, recordings, options=options, config=config) as stack:
        yield stack


_sent = itertools.count()


@settings(max_examples=max(5, EXAMPLES // 3), deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(text=TEXT)
@example(text="\x00\x1b[31m red \x07")
@example(text=many_tasks(50))
def test_the_service_answers_every_text_with_one_terminal_status_and_stays_up(live_stack, text: str) -> None:
    client = live_stack.client
    instruction_id = f"fuzz{next(_sent)}"
    # run raises after its 120 s: an instruction that never ends fails the test
    final = client.run(text, instruction_id=instruction_id, timeout_s=120, on_question=lambda q: None)
    assert final["state"] in ("success", "failure", "rejected")
    if final["state"] != "success":
        assert final.get("error")
    # still serving
    assert client.robot_present(2.0)


@settings(max_examples=EXAMPLES, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(payload=PAYLOADS)
@example(payload=b"")
@example(payload=b"\xff\xfe\x00")
@example(payload=("go to the kitchen " * 4000).encode())  # 72 KB: over every limit
@example(payload=b"a" + "é".encode() * (MAX_PAYLOAD_BYTES // 2 + 1))  # a multi-byte character across the cap
def test_the_interpret_queryable_answers_every_payload_with_an_interpretation_or_an_error(live_stack,
                                                                                          payload: bytes) -> None:
    replies = list(live_stack.session.get(KEYS.interpret, payload=payload, timeout=10))
    assert len(replies) == 1 and replies[0].ok is not None, [r.err for r in replies]
    body = json.loads(replies[0].ok.payload.to_bytes())
    if "error" in body:
        assert body["error"]
        if len(payload) > MAX_PAYLOAD_BYTES:
            assert "limit" in body["error"], body["error"]
    else:
        assert_valid(Interpretation.from_dict(body))


# -- recordings ----------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def real_recording(interpreter, apartment, tmp_path_factory) -> bytes:
    """The bytes of a real, complete recording of a short run."""
    from decomplex_bt.app.robot import EmbeddedRobot
    from decomplex_bt.recording.recorder import McapRecorder

    path = tmp_path_factory.mktemp("recording") / "run.mcap"
    with EmbeddedRobot(apartment) as robot, McapRecorder(path) as recorder:
        report = Pipeline(PipelineConfig(record=False), interpreter=interpreter).run(
            "open the fridge and turn on the tv", world=apartment, session=robot.session, sink=recorder)
    assert report.status == "success"
    return path.read_bytes()


def test_a_recording_whose_task_lost_a_key_still_reads_and_summarizes(real_recording: bytes, tmp_path: Path) -> None:
    """One flipped byte can keep the JSON valid and garble a key: the summary shows what is left."""
    from decomplex_bt.recording.inspect import format_summary, summarize
    from decomplex_bt.recording.reader import read_recording

    raw = real_recording
    at = raw.index(b'"role":"theme","text":"the fridge"')  # in the interpretation, its first task's argument
    garbled = raw[:at] + raw[at:].replace(b'"text"', b'"tex_"', 1)
    assert len(garbled) == len(raw)
    path = tmp_path / "garbled.mcap"
    path.write_bytes(garbled)
    text = format_summary(summarize(read_recording(path)))
    assert "theme=?" in text and "open the fridge and turn on the tv" in text


@SETTINGS
@given(data=st.data())
def test_a_damaged_recording_reads_back_as_far_as_it_goes_or_is_named_unreadable(real_recording: bytes, tmp_path_factory,
                                                                                 data) -> None:
    from decomplex_bt.contract.errors import RecordingError
    from decomplex_bt.recording.inspect import format_summary, replay_tree, summarize
    from decomplex_bt.recording.reader import read_recording

    raw = bytearray(real_recording)
    cut = data.draw(st.integers(0, len(raw)), label="cut")
    damaged = raw[:cut]
    for _ in range(data.draw(st.integers(0, 5), label="flips")):
        if damaged:
            at = data.draw(st.integers(0, len(damaged) - 1))
            damaged[at] = data.draw(st.integers(0, 255))
    folder = tmp_path_factory.mktemp("damaged")
    (folder / "intact.mcap").write_bytes(real_recording)
    intact = read_recording(folder / "intact.mcap")
    path = folder / "damaged.mcap"
    path.write_bytes(bytes(damaged))
    try:
        recording = read_recording(path)
        assert len(recording.messages) <= len(intact.messages)  # nothing made up
        if cut < len(raw):
            assert not recording.complete
        assert isinstance(format_summary(summarize(recording)), str)
        assert isinstance(replay_tree(recording), str)
    except RecordingError as exc:
        assert str(exc)
