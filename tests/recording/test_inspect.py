"""inspect on the project's example recordings: what a person reads without opening the code."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from decomplex_bt.cli import main
from decomplex_bt.recording.inspect import plot_timeline, replay_tree, summarize
from decomplex_bt.recording.reader import read_recording

EXAMPLES = Path(__file__).resolve().parents[2] / "recordings" / "examples"


def test_the_then_branch_run_reads_as_a_success_with_its_tasks_and_actions() -> None:
    summary = summarize(read_recording(EXAMPLES / "then_branch.mcap"))
    assert summary.outcome == "success"
    assert summary.instruction.startswith("If the mug is on the table")
    assert [t["type"] for t in summary.tasks] == ["check_state", "bringing", "searching"]
    assert [(a.skill, a.result) for a in summary.actions][0] == ("check", "success")
    assert summary.actions[0].outcome is True
    assert summary.actions[-1].skill == "hand_over" and summary.actions[-1].args == ["mug", "user"]
    assert summary.sim_time_s and summary.sim_time_s > 10


def test_the_else_branch_run_takes_the_other_branch() -> None:
    summary = summarize(read_recording(EXAMPLES / "else_branch.mcap"))
    assert summary.outcome == "success"
    assert summary.actions[0].outcome is False
    assert [a.skill for a in summary.actions] == ["check", "navigate", "search"]


def test_a_failed_run_names_the_node_that_failed_and_why(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["inspect", str(EXAMPLES / "failed_run.mcap")]) == 0
    out = capsys.readouterr().out
    assert "outcome     failure" in out
    failed = out.split("\nfailed\n", 1)[1].splitlines()[0]
    assert "Pick remote" in failed and "not at the coffee table" in failed


def test_a_rejected_instruction_says_what_was_missing() -> None:
    summary = summarize(read_recording(EXAMPLES / "rejected.mcap"))
    assert summary.outcome == "rejected"
    assert "unicorn" in summary.error and summary.actions == []


def test_the_tree_replay_shows_the_failure_at_the_end() -> None:
    replay = replay_tree(read_recording(EXAMPLES / "failed_run.mcap"))
    last = replay.rsplit("--- t =", 1)[1]
    assert "[✘] Pick remote" in last and "[-] Hand remote to user" in last


def test_one_channel_as_json_lines(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["inspect", str(EXAMPLES / "then_branch.mcap"), "--topic", "world/skill/pick/reply"]) == 0
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert len(lines) == 1 and lines[0]["data"]["result"] == "success"


def test_the_timeline_is_drawn_in_simulated_time(tmp_path: Path) -> None:
    summary = summarize(read_recording(EXAMPLES / "then_branch.mcap"))
    out = plot_timeline(summary, tmp_path / "timeline.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert all(a.sim_start_s is not None and a.sim_end_s >= a.sim_start_s for a in summary.actions)
