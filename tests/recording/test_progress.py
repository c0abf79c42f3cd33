"""A run's progress as lines: what ``run`` shows on a terminal and ``serve`` logs, from the run's own events."""

from __future__ import annotations

import logging

import pytest

from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.app.robot import EmbeddedRobot
from decomplex_bt.contract.status import REJECTED, Status
from decomplex_bt.recording.progress import RunProgress, action_line, clock, log_status, status_line


def test_a_run_s_events_become_one_line_per_status_and_per_finished_action(interpreter, apartment) -> None:
    lines: list[str] = []
    changes: list[str] = []
    progress = RunProgress(on_line=lines.append, on_change=lambda: changes.append(progress.header()))
    pipeline = Pipeline(PipelineConfig(record=False), interpreter=interpreter, observers=[progress])
    with EmbeddedRobot(apartment, server_options={"pace": 40.0}) as robot, \
            pipeline.recording(apartment.name, "progress") as events:
        report = pipeline.run("Bring me the remote", world=apartment, session=robot.session, sink=events.sink)
    assert report.status == "success"
    assert lines[:3] == ['received "Bring me the remote"', "planned: 1 task(s), 4 action(s)",
                         "running the behaviour tree"]
    actions = [line.split("  [")[0] for line in lines[3:-1]]
    assert actions == ["✔ navigate(coffee_table)", "✔ pick(remote, coffee_table)", "✔ navigate(living_room)",
                       "✔ hand_over(remote, user)"]
    assert all("[sim 00:" in line for line in lines[3:-1])  # each with the simulated time it ended at
    assert lines[-1] == "success (4 action(s))"
    # the tree as it ended, every node done; the clock at the last reply
    assert progress.tree[0] == "[✔] Bring me the remote" and all(line.lstrip().startswith("[✔]") for line in progress.tree)
    assert progress.header().startswith(clock(progress.sim_time)) and progress.sim_time > 0
    assert any("running Hand remote to user: hand_over(remote, user)" in c for c in changes)  # the stage, as it ran


def test_statuses_read_as_one_line_each() -> None:
    assert status_line(Status.received("a1", "Bring me\nthe   mug", queue_position=2)) == \
        'a1 received "Bring me the mug" (queue position 2)'
    assert status_line(Status.running("a1", node="Pick mug", action={"action": "pick", "args": ["mug", "table"]})) == \
        "a1 running Pick mug: pick(mug, table)"
    assert status_line(Status.ended("a1", REJECTED, error="there is no unicorn")) == "a1 rejected: there is no unicorn"
    assert status_line(Status.ended("a1", "failure", error="Pick mug: the gripper is empty"), with_id=False) == \
        "failure: Pick mug: the gripper is empty"


def test_a_failed_action_says_why_and_a_check_its_answer() -> None:
    failed = {"skill": "pick", "args": ["mug", "table"], "result": "failure", "message": "the mug is not there",
              "sim_time": 75.25}
    assert action_line(failed) == "✘ pick(mug, table): the mug is not there  [sim 01:15.2]"
    answered = {"skill": "check", "args": ["mug", "table"], "result": "success", "outcome": False, "sim_time": 3.0}
    assert action_line(answered) == "✔ check(mug, table) -> no  [sim 00:03.0]"


def test_failures_and_rejections_are_logged_as_warnings(caplog: pytest.LogCaptureFixture) -> None:
    logger = logging.getLogger("decomplex_bt.test_progress")
    with caplog.at_level(logging.INFO, logger=logger.name):
        log_status(Status.received("a1", "Go to the kitchen"), logger)
        log_status(Status.ended("a1", REJECTED, error="no such room"), logger)
    assert [(r.levelno, r.getMessage()) for r in caplog.records] == [
        (logging.INFO, 'a1 received "Go to the kitchen"'), (logging.WARNING, "a1 rejected: no such room")]
