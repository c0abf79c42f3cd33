"""A run recorded through the real Pipeline: its recording and `inspect` say which tasks reached their goal."""

from __future__ import annotations

from pathlib import Path

import pytest

from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.app.robot import EmbeddedRobot
from decomplex_bt.cli import main
from decomplex_bt.contract.world import load_world, resolve_world_path
from decomplex_bt.recording.inspect import summarize
from decomplex_bt.recording.reader import read_recording


def test_a_search_that_found_nothing_is_recorded_and_inspected_as_not_achieved(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from decomplex_bt import Interpreter

    world = load_world(resolve_world_path("apartment"))
    pipeline = Pipeline(PipelineConfig(recordings_dir=tmp_path), interpreter=Interpreter.load())
    text = "Switch on the tv, then look for the milk in the bedroom"
    with EmbeddedRobot(world) as robot, pipeline.recording("apartment", "goals1") as recording:
        report = pipeline.run(text, world=world, session=robot.session, sink=recording.sink,
                              recording=recording.name, instruction_id="goals1")
    assert report.status == "failure"
    assert [(t.task, t.achieved) for t in report.tasks] == [("t0", True), ("t1", False)]
    assert recording.path is not None
    summary = summarize(read_recording(recording.path))
    assert summary.outcome == "failure"
    assert [(t["task"], t["achieved"], t["reason"]) for t in summary.achieved] == [
        ("t0", True, "the tv is on"), ("t1", False, "the milk was not found in the bedroom")]
    assert main(["inspect", str(recording.path)]) == 0
    out = capsys.readouterr().out
    block = out.split("\nachieved\n", 1)[1].splitlines()
    assert block[0].split()[:2] == ["t0", "yes"] and "the tv is on" in block[0]
    assert block[1].split()[:2] == ["t1", "NO"] and "the milk was not found in the bedroom" in block[1]
