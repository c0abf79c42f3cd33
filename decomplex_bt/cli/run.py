"""``decomplex-bt run --world WORLD.yaml TEXT``: one instruction, end to end, against the simulated world.

Exit code 0 success, 1 failure, 2 rejected (docs/run-report.md). ``--json``
prints the run's JSON. On a terminal the run is shown live (each status and
finished action as a line, the simulated clock, the behaviour tree with each
node's status as it changes), then a summary; when stdout is not a terminal,
the tree as it ended and the summary; ``--quiet`` prints only how it ended.
``--foxglove [PORT]`` streams the run to the Foxglove app (docs/foxglove.md).
"""

from __future__ import annotations

import argparse
import contextlib
import ctypes
import json
import os
import sys
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import zenoh

from decomplex_bt.app.pipeline import Pipeline, RunReport
from decomplex_bt.cli.options import (
    add_live_options,
    add_pipeline_options,
    answerer_from_args,
    foxglove_from_args,
    pipeline_config,
)
from decomplex_bt.cli.signals import interrupt_on_sigterm
from decomplex_bt.cli.terminal import printable, quote, shorten
from decomplex_bt.contract.errors import InputError
from decomplex_bt.contract.limits import WORLD_START_TIMEOUT_S
from decomplex_bt.contract.messages import new_id
from decomplex_bt.contract.world import WorldModel
from decomplex_bt.recording.progress import LiveView, RunProgress
from decomplex_bt.transport.session import add_session_arguments, embedded_credential, open_session, options_from_args


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``run`` command."""
    p = sub.add_parser(
        "run", help="interpret, plan and execute one instruction in a simulated world",
        description="Interpret TEXT, plan it in WORLD, compile the behaviour tree and run it against a "
        "headless PyBullet world over Zenoh (in this process unless --world-process, or the world already "
        "on the network with --zenoh-config / --connect / --listen). Exit 0 success, 1 failure, 2 rejected.")
    p.add_argument("text", help="the instruction, e.g. \"Bring me the mug from the kitchen table\"")
    p.add_argument("--json", action="store_true", help="print the run as JSON (docs/run-report.md)")
    p.add_argument("--record", metavar="PATH", default=None,
                   help="MCAP file inside the recordings folder to record the run to "
                        "(default: <folder>/<time>_<world>_<id>.mcap)")
    p.add_argument("--world-process", action="store_true",
                   help="run the embedded world as a child process (`decomplex-bt world`) instead of a thread")
    p.add_argument("--world-timeout", type=float, default=WORLD_START_TIMEOUT_S, metavar="S",
                   help=f"seconds the embedded world's scene may take to build (default {WORLD_START_TIMEOUT_S:g})")
    p.add_argument("--pace", type=float, default=None, metavar="X",
                   help="run the embedded world at most X times real time, to watch it (default: as fast as it can)")
    add_pipeline_options(p, "run")
    add_live_options(p, "run")
    add_session_arguments(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run one instruction; the exit code is the run's status."""
    if args.record and args.no_record:
        raise InputError("give --record PATH or --no-record, not both")
    if args.pace is not None and args.pace <= 0:
        raise InputError("--pace must be a positive number")
    if args.world_timeout <= 0:
        raise InputError("--world-timeout must be a positive number of seconds")
    if args.record and ".." in Path(args.record).parts:
        raise InputError(f"--record {quote(args.record)} has '..' in it; give a file name inside the recordings "
                         f"folder ({args.recordings}), e.g. --record run.mcap")
    progress = RunProgress()
    pipeline = Pipeline(pipeline_config(args), observers=[] if args.json or args.quiet else [progress])
    world = pipeline.load_world(args.world)
    instruction_id = new_id()
    with interrupt_on_sigterm(), contextlib.ExitStack() as stack:
        foxglove = stack.enter_context(foxglove_from_args(args))
        if foxglove is not None:
            pipeline.observers.append(foxglove)
        with _native_stdout_to_stderr():
            session = stack.enter_context(_robot(args, pipeline, world))
        recording = stack.enter_context(pipeline.recording(world.name, instruction_id, path=args.record))
        if not args.json and not args.quiet and sys.stdout.isatty():
            stack.enter_context(LiveView(progress, printable=printable))
        report = _run_interruptibly(
            pipeline, args.text, world=world, session=session, answerer=answerer_from_args(args),
            sink=recording.sink, recording=recording.name, instruction_id=instruction_id)
        if not args.json and not args.quiet and not sys.stdout.isatty():  # as it ended, once
            print("\n".join(printable(line) for line in progress.tree))
    if args.json:
        print(json.dumps(report.to_dict(), indent=2))
    else:
        _print_summary(report, quiet=args.quiet)
        if report.status == "rejected" and "no answer" in (report.error or "") and not args.ask and not args.quiet:
            print("hint: rerun with --ask to answer the robot's questions at the terminal")
    return report.exit_code


@contextlib.contextmanager
def _robot(args: argparse.Namespace, pipeline: Pipeline, world: WorldModel) -> Iterator[zenoh.Session]:
    """The session to run on: an embedded robot, or the network named by the Zenoh flags."""
    from decomplex_bt.app.robot import EmbeddedRobot
    from decomplex_bt.transport.world_client import wait_for_world

    if args.zenoh_config or args.connect or args.listen:
        with open_session(options_from_args(args)) as session:
            wait_for_world(session, pipeline.config.keys)
            yield session
    else:
        options: dict[str, Any] = {} if args.world_process else {"start_timeout_s": args.world_timeout}
        if args.pace is not None:
            options["pace"] = args.pace
        with EmbeddedRobot(world, robot=pipeline.config.robot, world_process=args.world_process,
                           server_options=options, credential=embedded_credential(args)) as robot:
            yield robot.session


@contextlib.contextmanager
def _native_stdout_to_stderr():
    """Send what C code prints while the world starts (PyBullet's build banner) to stderr, not into the JSON."""
    sys.stdout.flush()
    saved = os.dup(1)
    os.dup2(2, 1)
    try:
        yield
    finally:
        ctypes.CDLL(None).fflush(None)  # C stdio buffers would otherwise flush to stdout at exit
        os.dup2(saved, 1)
        os.close(saved)


def _run_interruptibly(pipeline: Pipeline, text: str, **kwargs: Any) -> RunReport:
    """Run in a worker thread so Ctrl-C cancels the tree (the world gets its cancel) instead of killing it."""
    cancel = threading.Event()
    done = threading.Event()
    box: dict[str, Any] = {}

    def work() -> None:
        try:
            box["report"] = pipeline.run(text, cancel=cancel, **kwargs)
        except BaseException as exc:  # handed to the main thread, which raises it
            box["error"] = exc
        finally:
            done.set()

    threading.Thread(target=work, name="decomplex-run", daemon=True).start()
    try:
        # Waiting on an Event, not Thread.join: a join interrupted by Ctrl-C can wrongly report the thread ended.
        while not done.wait(0.1):
            pass
    except KeyboardInterrupt:
        cancel.set()
        done.wait(timeout=30)
        raise
    if "error" in box:
        raise box["error"]
    return box["report"]


def _print_summary(report: RunReport, *, quiet: bool = False) -> None:
    print(f"{report.status.upper()}: {shorten(report.instruction)}")
    if quiet:
        if report.error:
            print(f"why: {printable(report.error)}")
        return
    for action in report.actions:
        mark = "ok " if action["result"] == "success" else "ERR"
        outcome = f" -> {action['outcome']}" if "outcome" in action else ""
        note = f"  ({action['message']})" if action["result"] != "success" and action.get("message") else ""
        print(f"  {mark} {action['action']}({', '.join(action['args'])}){outcome}{note}")
    for task in report.tasks:
        print(f"  {'achieved' if task.achieved else 'NOT achieved'}: {task.description or task.task} ({task.reason})")
    if report.error:
        print(f"why: {printable(report.error)}")
    if report.final_state:
        robot = report.final_state["robot"]
        print(f"robot at {robot['at']}, holding {robot['holding'] or 'nothing'}")
    if report.recording:
        print(f"recording: {report.recording}")
