"""Behaviour-tree benchmarks: compiling, ticking, and whole runs against the world.

* compiling plans of 1, 5 and a conditional task, against building a bare
  py_trees tree with the same number of nodes;
* one executor tick (tree tick + snapshot check) of a 5-task tree whose
  navigate is waiting on the world, against ticking an empty tree;
* a whole 5-task instruction (interpret → plan → execute → final state) in
  wall seconds, against interpret + plan + the wall time the skills
  themselves took (what remains is compiling, ticking and state fetches);
* wall ms from starting the run to the first skill request sent to the
  world, against interpret + plan (which must come first).
"""

from __future__ import annotations

import statistics
import time
from functools import partial
from typing import Any, cast

import py_trees

from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.app.robot import EmbeddedRobot
from decomplex_bt.bench import BenchRow, median_time
from decomplex_bt.bt.compiler import compile_plan
from decomplex_bt.bt.snapshot import SnapshotPublisher
from decomplex_bt.contract.errors import ExecutionError
from decomplex_bt.contract.plan import Action, ExecutionPlan, PlanNode, TaskPlan
from decomplex_bt.contract.sink import MemorySink
from decomplex_bt.contract.world import load_world, resolve_world_path
from decomplex_bt.transport.world_client import fetch_world_state

FIVE_TASKS = ("Go to the kitchen and bring me the milk. Then switch on the radio, "
              "bring me the apple and switch off the lamp.")


def recorded_run_s(pipeline: Pipeline, world: Any, session: Any, instruction_id: str,
                   text: str = FIVE_TASKS) -> float:
    """Wall seconds of one recorded ``pipeline.run`` of ``text`` on the robot of ``session`` (ExecutionError unless it succeeds)."""
    with pipeline.recording(world.name, instruction_id) as recording:
        t0 = time.perf_counter()
        report = pipeline.run(text, world=world, session=session, sink=recording.sink, recording=recording.name)
        wall = time.perf_counter() - t0
    if report.status != "success":
        raise ExecutionError(f"benchmark instruction ended {report.status}: {report.error}")
    return wall


def _task(task_id: str, description: str, *actions: tuple[str, ...]) -> TaskPlan:
    steps = [Action(a[0], tuple(a[1:])) for a in actions]
    condition = steps[-1] if steps[-1].name in ("search", "check") else None
    return TaskPlan(task_id, "task", description, actions=steps, condition=condition)


def _plans() -> dict[str, ExecutionPlan]:
    bring = _task("t0", "bring mug to user", ("navigate", "kitchen_table"), ("pick", "mug", "kitchen_table"),
                  ("navigate", "user"), ("hand_over", "mug", "user"))
    five = [PlanNode(bring),
            PlanNode(_task("t1", "switch on fan", ("navigate", "bedroom"), ("switch_on", "fan"))),
            PlanNode(_task("t2", "bring milk to user", ("navigate", "fridge"), ("open", "fridge"),
                           ("pick", "milk", "fridge"), ("navigate", "user"), ("hand_over", "milk", "user"))),
            PlanNode(_task("t3", "go to kitchen", ("navigate", "kitchen"))),
            PlanNode(_task("t4", "switch off lamp", ("navigate", "bedroom"), ("switch_off", "lamp")))]
    find = _task("t5", "find pen on desk", ("navigate", "desk"), ("search", "pen", "desk"))
    drawer = _task("t6", "search pen in drawer", ("navigate", "bedroom_drawer"), ("open", "bedroom_drawer"),
                   ("search", "pen", "bedroom_drawer"))
    conditional = PlanNode(find, then=[PlanNode(bring)], else_=[PlanNode(drawer)])
    return {"1 task": ExecutionPlan("one", "apartment", [PlanNode(bring)]),
            "5 tasks": ExecutionPlan("five", "apartment", five),
            "conditional (3 tasks)": ExecutionPlan("conditional", "apartment", [conditional])}


def _bare_tree(shape: py_trees.behaviour.Behaviour) -> py_trees.behaviour.Behaviour:
    """A py_trees tree of the same shape made of stock behaviours: the floor of compiling."""
    if not shape.children:
        return py_trees.behaviours.Success(name=shape.name)
    cls = cast(type[py_trees.composites.Sequence], type(shape))  # a node with children is a Sequence or a Selector
    return cls(name=shape.name, memory=True, children=[_bare_tree(c) for c in shape.children])


def _compile_rows(quick: bool) -> list[BenchRow]:
    rows = []
    repeats = 50 if quick else 500
    for label, plan in _plans().items():
        shape = compile_plan(plan).root
        nodes = len(list(shape.iterate()))
        median = median_time(partial(compile_plan, plan), repeats)
        floor = median_time(partial(_bare_tree, shape), repeats)
        rows.append(BenchRow("bt", f"compile a plan: {label}", median * 1e3, "ms", "bare py_trees tree, same shape",
                             floor * 1e3, f"{nodes} nodes"))
    return rows


def _tick_row(quick: bool) -> BenchRow:
    world = load_world(resolve_world_path("apartment"))
    repeats = 200 if quick else 2000
    # A slow world keeps the first navigate RUNNING while we tick.
    with EmbeddedRobot(world, robot="benchbt", server_options={"pace": 0.05}) as robot:
        tree = compile_plan(_plans()["5 tasks"])
        context = Pipeline(PipelineConfig(robot=robot.keys.robot)).skill_context(robot.session, MemorySink())
        publish = SnapshotPublisher(robot.keys, session=robot.session)
        tree.setup(context=context)
        tree.tick()
        counter = iter(range(10**9))

        def executor_tick() -> None:
            tree.tick()
            publish(tree.root, next(counter))

        median = median_time(executor_tick, repeats, warmup=20)
        running = tree.root.status == py_trees.common.Status.RUNNING
        tree.root.stop(py_trees.common.Status.INVALID)
        tree.shutdown()
    empty = compile_plan(ExecutionPlan("", "apartment", []))
    empty.setup()
    floor = median_time(empty.tick, repeats, warmup=20)
    nodes = len(list(tree.root.iterate()))
    return BenchRow("bt", "executor tick (tick + snapshot) of a 5-task tree, navigate waiting", median * 1e3, "ms",
                    "tick of an empty tree", floor * 1e3,
                    f"{nodes} nodes; waiting={running}; snapshot compared each tick, published on change")


def _run_rows(quick: bool) -> list[BenchRow]:
    world = load_world(resolve_world_path("apartment"))
    interpreter = Pipeline().interpreter
    walls, sims, firsts, before_first, factors, floors = [], [], [], [], [], []
    for i in range(1 if quick else 5):
        with EmbeddedRobot(world, robot=f"benchrun{i}") as robot:
            start_sim = fetch_world_state(robot.session, robot.keys).sim_time or 0.0
            sink = MemorySink()
            t0_ns = time.time_ns()
            t0 = time.perf_counter()
            pipeline = Pipeline(PipelineConfig(robot=robot.keys.robot, record=False), interpreter=interpreter)
            report = pipeline.run(FIVE_TASKS, world=world, session=robot.session, sink=sink)
            walls.append(time.perf_counter() - t0)
            if report.status != "success":
                raise ExecutionError(f"benchmark instruction did not succeed: {report.error}")
            end = fetch_world_state(robot.session, robot.keys)
            sims.append((end.sim_time or 0.0) - start_sim)
            factors.append(end.real_time_factor or 0.0)
            first = min(t for t, topic, _ in sink.events if topic.endswith("/request"))
            firsts.append((first - t0_ns) / 1e6)
            before_first.append(report.timings["interpret_ms"] + report.timings["plan_ms"])
            skills = sum(a["ended"] - a["started"] for a in report.actions)
            floors.append(before_first[-1] / 1e3 + skills)
    actions = len(report.actions)
    return [
        BenchRow("bt", "whole 5-task run, interpret → final state", statistics.median(walls), "s",
                 "interpret + plan + the skills' own wall time", statistics.median(floors),
                 f"{actions} actions, {statistics.median(sims):.1f} s simulated; "
                 f"world real-time factor {statistics.median(factors):.0f}x (unpaced)"),
        BenchRow("bt", "run start → first skill request sent to the world", statistics.median(firsts), "ms",
                 "interpret + plan", statistics.median(before_first),
                 "loopback Zenoh adds ~0.2 ms to reach the world"),
    ]


def measure(quick: bool = False) -> list[BenchRow]:
    """The behaviour-tree benchmark rows."""
    return [*_compile_rows(quick), _tick_row(quick), *_run_rows(quick)]
