"""The commands that enter the pipeline share its options and its input limits."""

from __future__ import annotations

import json

import pytest

from decomplex_bt.cli import build_parser, main
from decomplex_bt.contract.limits import MAX_INSTRUCTION_CHARS

TOO_LONG = "go to the kitchen " * (MAX_INSTRUCTION_CHARS // 18 + 1)


@pytest.mark.parametrize("command", [["parse"], ["plan"], ["tree", "--world", "apartment"],
                                     ["run", "--world", "apartment", "--no-record"]])
def test_every_command_refuses_the_same_too_long_instruction(command, capsys) -> None:
    assert main([*command, TOO_LONG]) == 2
    said = capsys.readouterr()  # run reports the rejection in its summary, the others on stderr
    assert f"the limit is {MAX_INSTRUCTION_CHARS}" in said.out + said.err and "Traceback" not in said.err


@pytest.mark.parametrize("command", ["plan", "tree", "run", "serve"])
def test_the_planner_options_are_options_of_every_command_that_plans(command) -> None:
    args = build_parser().parse_args([command, "--world", "apartment", "--deadline", "2.5",
                                      "--confirm-threshold", "0.3", *(["x"] if command != "serve" else [])])
    assert args.deadline == 2.5 and args.confirm_threshold == 0.3


@pytest.mark.parametrize("command", ["run", "serve"])
def test_the_robot_options_are_the_same_on_run_and_serve(command) -> None:
    args = build_parser().parse_args([command, "--world", "apartment", "--skill-timeout", "3", "--state-timeout", "2",
                                      "--timeout", "9", "--robot", "r2", *(["x"] if command == "run" else [])])
    assert (args.skill_timeout, args.state_timeout, args.run_timeout, args.robot) == (3.0, 2.0, 9.0, "r2")


def test_a_confirmation_threshold_rejects_on_tree_as_on_plan(capsys) -> None:
    assert main(["tree", "Switch on the fan", "--world", "apartment"]) == 0
    capsys.readouterr()
    for command in (["plan"], ["tree", "--world", "apartment"]):
        assert main([*command, "--confirm-threshold", "1.0", "Switch on the fan"]) == 2
        assert "Should I switch the fan on?" in capsys.readouterr().err


def test_run_rejects_what_the_threshold_asks_to_confirm(capsys) -> None:
    code = main(["run", "--world", "apartment", "--json", "--no-record", "--confirm-threshold", "1.0",
                 "Switch on the fan"])
    out = json.loads(capsys.readouterr().out)
    assert code == 2 and out["status"] == "rejected" and "Should I switch the fan on?" in out["error"]


@pytest.mark.parametrize("command, option", [(["tree", "--world", "apartment", "x"], "--deadline"),
                                             (["run", "--world", "apartment", "x"], "--skill-timeout"),
                                             (["serve", "--world", "apartment"], "--state-timeout")])
def test_a_bad_value_is_named_before_anything_starts(command, option, capsys) -> None:
    assert main([*command, option, "0"]) == 2
    assert f"{option} must be a positive number" in capsys.readouterr().err
