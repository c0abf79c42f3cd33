"""Plans and worlds shared by the behaviour-tree tests (built by hand: the planner is tested elsewhere)."""

from __future__ import annotations

import contextlib

import pytest

from decomplex_bt.contract.plan import Action, ExecutionPlan, PlanNode, TaskPlan


def _task(task_id: str, task_type: str, description: str, *actions: tuple[str, ...]) -> TaskPlan:
    steps = [Action(a[0], tuple(a[1:])) for a in actions]
    condition = steps[-1] if steps and steps[-1].name in ("search", "check") else None
    return TaskPlan(task_id, task_type, description, actions=steps, condition=condition)


@pytest.fixture
def task():
    """Build a TaskPlan: ``task("t0", "bringing", "bring mug to user", ("navigate", "kitchen_table"), ...)``."""
    return _task


@pytest.fixture
def pen_plan() -> ExecutionPlan:
    """'Bring me a pen if you can find it on the desk, otherwise search the drawer' (then: bring, else: search)."""
    find = _task("t1", "searching", "find pen on desk", ("navigate", "desk"), ("search", "pen", "desk"))
    bring = _task("t0", "bringing", "bring pen to user", ("pick", "pen", "desk"), ("navigate", "user"),
                  ("hand_over", "pen", "user"))
    search = _task("t2", "searching", "search pen in drawer", ("navigate", "bedroom_drawer"),
                   ("open", "bedroom_drawer"), ("search", "pen", "bedroom_drawer"))
    return ExecutionPlan("Bring me a pen if you can find it on the desk, otherwise search the drawer",
                         "apartment", [PlanNode(find, then=[PlanNode(bring)], else_=[PlanNode(search)])])


@pytest.fixture
def robot_in():
    """Start an EmbeddedRobot (real WorldServer, real Zenoh on a free loopback port): ``robot_in(world, ...)``."""
    from decomplex_bt.runner import EmbeddedRobot

    with contextlib.ExitStack() as stack:
        yield lambda world, **options: stack.enter_context(EmbeddedRobot(world, **options))


@pytest.fixture
def run_plan():
    """Compile and execute a plan on a robot: ``result, sink = run_plan(robot, plan, world=..., **execute_options)``."""
    from decomplex_bt.bt import SkillContext, SnapshotPublisher, compile_plan, execute
    from decomplex_bt.contract.sink import MemorySink
    from decomplex_bt.transport.skill_client import ZenohSkillClient

    def run(robot, plan, *, world=None, skill_timeout_s=30.0, **options):
        sink = MemorySink()
        context = SkillContext(ZenohSkillClient(robot.session, robot.keys), sink, skill_timeout_s=skill_timeout_s)
        publisher = SnapshotPublisher(robot.keys, session=robot.session, sink=sink)
        result = execute(compile_plan(plan, world=world), context, publisher=publisher, **options)
        return result, sink

    return run
