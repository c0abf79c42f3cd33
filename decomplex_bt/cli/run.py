"""``decomplex-bt run --world WORLD.yaml TEXT``: one instruction, end to end, against the simulated world.

Exit code 0 success, 1 failure, 2 rejected (CONTRACT §4). ``--json`` prints
the run's JSON; otherwise the behaviour tree is shown live with each node's
status, then a summary.
"""

from __future__ import annotations

import argparse
import contextlib
import ctypes
import json
import os
import sys
import threading
from pathlib import Path
from typing import Any

from decomplex_bt.cli.signals import interrupt_on_sigterm
from decomplex_bt.contract.errors import InputError
from decomplex_bt.contract.keys import DEFAULT_ROBOT, RobotKeys, valid_robot_name
from decomplex_bt.contract.sink import EventSink, NullSink
from decomplex_bt.runner import RunReport, run_instruction
from decomplex_bt.transport.session import add_session_arguments, open_session, options_from_args


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``run`` command."""
    p = sub.add_parser(
        "run", help="interpret, plan and execute one instruction in a simulated world",
        description="Interpret TEXT, plan it in WORLD, compile the behaviour tree and run it against a "
        "headless PyBullet world over Zenoh (in this process unless --world-process, or the world already "
        "on the network with --zenoh-config / --connect / --listen). Exit 0 success, 1 failure, 2 rejected.")
    p.add_argument("text", help="the instruction, e.g. \"Bring me the mug from the kitchen table\"")
    p.add_argument("--world", required=True, help="world file or name under worlds/ (e.g. apartment)")
    p.add_argument("--json", action="store_true", help="print the run as JSON (CONTRACT §4)")
    rec = p.add_mutually_exclusive_group()
    rec.add_argument("--record", metavar="PATH", default=None,
                     help="MCAP file inside the recordings folder to record the run to (default: <folder>/<time>_<world>.mcap)")
    rec.add_argument("--no-record", action="store_true", help="do not record the run")
    p.add_argument("--recordings", metavar="DIR", default="recordings",
                   help="the recordings folder: the only place a recording is written (default: recordings)")
    p.add_argument("--ask", action="store_true",
                   help="ask on the terminal when an argument is missing or ambiguous (default: reject)")
    p.add_argument("--robot", default=DEFAULT_ROBOT, help="the robot's name in the key space (default: robot)")
    p.add_argument("--world-process", action="store_true",
                   help="run the embedded world as a child process (`decomplex-bt world`) instead of a thread")
    p.add_argument("--pace", type=float, default=None, metavar="X",
                   help="run the embedded world at most X times real time, to watch it (default: as fast as it can)")
    p.add_argument("--timeout", type=float, default=None, metavar="S",
                   help="give up on the tree after S wall seconds (default: no limit beyond each skill's)")
    p.add_argument("--skill-timeout", type=float, default=30.0, metavar="S",
                   help="wall seconds to wait for the world to answer one skill (default 30)")
    add_session_arguments(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run one instruction; the exit code is the run's status."""
    from decomplex_bt.contract.world import load_world, resolve_world_path

    if not valid_robot_name(args.robot):
        raise InputError(f"robot name {args.robot!r} must be 1-64 letters, digits, '_' or '-'")
    for name in ("timeout", "skill_timeout", "pace"):
        value = getattr(args, name)
        if value is not None and value <= 0:
            raise InputError(f"--{name.replace('_', '-')} must be a positive number of seconds")
    from decomplex_bt.planning.questions import RefuseAnswerer, TerminalAnswerer

    world = load_world(resolve_world_path(args.world))
    answerer = TerminalAnswerer() if args.ask else RefuseAnswerer()
    with interrupt_on_sigterm(), contextlib.ExitStack() as stack:
        with _native_stdout_to_stderr():
            session = stack.enter_context(_robot(args, world))
        sink, recording = _recording(args, world.name, stack)
        view = None if args.json else stack.enter_context(_LiveTree())
        report = _run_interruptibly(
            args.text, world=world, session=session, robot=args.robot, answerer=answerer, sink=sink,
            recording=recording,
            skill_timeout_s=args.skill_timeout, deadline_s=args.timeout,
            on_tick=view.update if view is not None else None, on_status=view.status if view is not None else None)
    if args.json:
        print(json.dumps(report.to_dict(), indent=2))
    else:
        _print_summary(report)
    return report.exit_code


@contextlib.contextmanager
def _robot(args: argparse.Namespace, world: Any):
    """The session to run on: an embedded robot, or the network named by the Zenoh flags."""
    from decomplex_bt.runner import EmbeddedRobot, wait_for_world

    if args.zenoh_config or args.connect or args.listen:
        with open_session(options_from_args(args)) as session:
            wait_for_world(session, RobotKeys(args.robot))
            yield session
    else:
        options = {"pace": args.pace} if args.pace is not None else {}
        with EmbeddedRobot(world, robot=args.robot, world_process=args.world_process,
                           server_options=options) as robot:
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


def _recording(args: argparse.Namespace, world_name: str, stack: contextlib.ExitStack) -> tuple[EventSink, str | None]:
    if args.no_record:
        return NullSink(), None
    from decomplex_bt.recording.recorder import McapRecorder, default_recording_path, safe_recording_path

    # Only ever written inside the recordings folder (a RecordingError says so otherwise).
    root = Path(args.recordings)
    path = (safe_recording_path(args.record, root=root) if args.record
            else default_recording_path(world_name, directory=root).resolve())
    try:
        shown = path.relative_to(Path.cwd())
    except ValueError:
        shown = path
    return stack.enter_context(McapRecorder(path)), str(shown)


def _run_interruptibly(text: str, **kwargs: Any) -> RunReport:
    """Run in a worker thread so Ctrl-C cancels the tree (the world gets its cancel) instead of killing it."""
    cancel = threading.Event()
    done = threading.Event()
    box: dict[str, Any] = {}

    def work() -> None:
        try:
            box["report"] = run_instruction(text, cancel=cancel, **kwargs)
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


class _LiveTree:
    """The stage of the run and the tree with node statuses, redrawn in place (rich.live) while it runs."""

    def __init__(self) -> None:
        from rich.console import Console

        from decomplex_bt.bt.display import stdout_is_utf8

        self.console = Console(file=sys.stdout)
        self.live: Any = None
        self.stage = "interpreting and planning the instruction ..."
        self.unicode = stdout_is_utf8()
        self.tree = ""

    def __enter__(self) -> _LiveTree:
        from rich.live import Live

        self.live = Live(console=self.console, refresh_per_second=8, auto_refresh=self.console.is_terminal,
                         transient=False)
        self.live.__enter__()
        if self.console.is_terminal:
            self._draw()
        return self

    def status(self, state: str, payload: dict[str, Any]) -> None:
        if state == "running":
            self.stage = f"running: {payload['node']}" if payload.get("node") else "running"
            self._draw()
        elif state == "planned":
            self.stage = "planned"
        elif state in ("success", "failure", "rejected"):
            self.stage = state
            self._draw()

    def update(self, tree: Any, ticks: int) -> None:
        from decomplex_bt.bt.display import text_tree

        text = text_tree(tree.root, show_status=True, unicode=self.unicode)
        if text != self.tree:
            self.tree = text
            self._draw()

    def _draw(self) -> None:
        from rich.console import Group
        from rich.text import Text

        parts = [Text(self.stage, style="bold")] if self.console.is_terminal else []
        self.live.update(Group(*parts, Text(self.tree)), refresh=not self.console.is_terminal)

    def __exit__(self, *exc: object) -> None:
        self.live.__exit__(None, None, None)


def _print_summary(report: RunReport) -> None:
    print(f"{report.status.upper()}: {report.instruction}")
    for action in report.actions:
        mark = "ok " if action["result"] == "success" else "ERR"
        outcome = f" -> {action['outcome']}" if "outcome" in action else ""
        note = f"  ({action['message']})" if action["result"] != "success" and action.get("message") else ""
        print(f"  {mark} {action['action']}({', '.join(action['args'])}){outcome}{note}")
    if report.error:
        print(f"why: {report.error}")
    if report.final_state:
        robot = report.final_state["robot"]
        print(f"robot at {robot['at']}, holding {robot['holding'] or 'nothing'}")
    if report.recording:
        print(f"recording: {report.recording}")
