"""``decomplex-bt send TEXT``: give a running robot an instruction over Zenoh and follow it."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from decomplex_bt.cli.terminal import printable, quote
from decomplex_bt.contract.errors import InputError, TransportError
from decomplex_bt.contract.keys import DEFAULT_ROBOT
from decomplex_bt.contract.status import exit_code
from decomplex_bt.service.client import InstructionClient
from decomplex_bt.transport.session import DEFAULT_ENDPOINT, add_session_arguments, open_session, options_from_args


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "send",
        help="send an instruction to a robot served by `decomplex-bt serve` and follow it",
        description="Publish an instruction on decomplex/<robot>/instruction, print its status updates, "
        "answer the robot's questions at the terminal, and exit with the run's outcome "
        "(0 success, 1 failure, 2 rejected).",
    )
    p.add_argument("text", help="the instruction, in plain English")
    p.add_argument("--robot", default=DEFAULT_ROBOT, help="the robot's name (default: robot)")
    p.add_argument("--id", dest="instruction_id", default=None, help="the instruction's id (default: a new one)")
    p.add_argument("--no-wait", action="store_true", help="only publish the instruction and print its id")
    p.add_argument("--answer", action="append", default=[], metavar="TEXT",
                   help="answer the robot's questions with these, in order, instead of asking at the terminal")
    p.add_argument("--no-questions", action="store_true",
                   help="answer no question: the robot then rejects an instruction it cannot do without one")
    p.add_argument("--json", action="store_true", help="print each status update as one JSON line")
    p.add_argument("--timeout", type=float, default=600.0, help="seconds to wait for the final status (default 600)")
    p.add_argument("--presence-timeout", type=float, default=5.0,
                   help="seconds to wait for the robot to be visible (default 5)")
    add_session_arguments(p, connect_default=[DEFAULT_ENDPOINT])
    p.set_defaults(func=run)


def _printer(as_json: bool):
    def show(msg: dict[str, Any]) -> None:
        if as_json:
            print(json.dumps(msg), flush=True)
            return
        state = printable(msg.get("state", "?"))
        if msg.get("error"):
            detail = printable(msg["error"])
        elif msg.get("node"):
            detail = printable(msg["node"])
        else:
            detail = quote(msg["text"]) if msg.get("text") else ""
        print(f"[{state}] {detail}".rstrip(), flush=True)
    return show


def _asker(scripted: list[str], *, no_questions: bool = False):
    """Who answers the robot's questions: the ``--answer`` texts, then the terminal; None declines at once."""
    answers = list(scripted)

    def ask(question: dict[str, Any]) -> str | None:
        text = quote(question.get("text", "?"), limit=300)
        if answers:
            answer = answers.pop(0)
            print(f"robot asks: {text}\n  answered: {quote(answer)}", flush=True)
            return answer
        if no_questions or not sys.stdin or not sys.stdin.isatty():
            why = "--no-questions" if no_questions else "no terminal to answer from"
            print(f"robot asks: {text}\n  (not answered: {why}; give the answer with --answer TEXT)", flush=True)
            return None
        try:
            return input(f"robot asks: {text}\n> ").strip() or None
        except EOFError:
            return None
    return ask


def run(args: argparse.Namespace) -> int:
    if args.no_questions and args.answer:
        raise InputError("give --answer TEXT or --no-questions, not both")
    with open_session(options_from_args(args)) as session:
        client = InstructionClient(session, args.robot)
        if not client.robot_present(args.presence_timeout):
            raise TransportError(
                f"no robot named {args.robot!r} is answering (no liveliness token on decomplex/{args.robot}/alive); "
                "is `decomplex-bt serve` running and reachable?"
            )
        if args.no_wait:
            print(client.submit(args.text, args.instruction_id))
            return 0
        final = client.run(args.text, instruction_id=args.instruction_id, timeout_s=args.timeout,
                           on_status=_printer(args.json), on_question=_asker(args.answer, no_questions=args.no_questions))
    if not args.json and final.get("recording"):
        print(f"recording: {printable(final['recording'])}")
    return exit_code(str(final.get("state")))
