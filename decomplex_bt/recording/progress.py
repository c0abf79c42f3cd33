"""A run's progress as text: one formatter for the terminal of ``run`` and the log of ``serve``.

Everything here reads the events a run already records (its event sink):
status messages on ``status/<id>``, skill replies on
``world/skill/<skill>/reply``, tree snapshots on ``bt/snapshot`` and world
states on ``world/state``. :func:`status_line` is the one line a status
becomes (``serve`` logs it), :func:`action_line` the one line of a finished
action, :func:`tree_lines` a snapshot's tree, :func:`clock` the simulated
time. :class:`RunProgress` is an event sink that keeps the latest of each
and calls back on every change, so a view redraws on events, never by
polling; :class:`LiveView` is that view on a terminal.
"""

from __future__ import annotations

import logging
import sys
import threading
from collections.abc import Callable
from typing import Any

from decomplex_bt.contract.plan import ExecutionPlan
from decomplex_bt.contract.status import FAILURE, PLANNED, RECEIVED, REJECTED, RUNNING, SUCCESS, Status

#: a node's status in a tree snapshot, as one mark
MARKS: dict[str, str] = {"success": "✔", "failure": "✘", "running": "*", "invalid": "-"}

_QUOTE_LIMIT = 80

#: how often the terminal view is redrawn at most (changes in between are drawn together)
REDRAWS_PER_S = 8


def _short(text: object, limit: int = _QUOTE_LIMIT) -> str:
    """``text`` on one line (whitespace folded), cut with "…" (the terminal's own escaping is the CLI's)."""
    s = " ".join(str(text).split())
    return s if len(s) <= limit else s[: limit - 1].rstrip() + "…"


def _call(action: object) -> str:
    if isinstance(action, dict):
        return f"{action.get('action', '?')}({', '.join(str(a) for a in action.get('args', []))})"
    return str(action)


def status_line(status: Status, *, with_id: bool = True) -> str:
    """What one status says, in one line: ``<id> running Pick glasses: pick(glasses, bedside_table)``."""
    head = f"{status.id} {status.state}" if with_id else status.state
    if status.state == RECEIVED:
        position = status.get("queue_position")
        queued = f" (queue position {position})" if position else ""
        return f'{head} "{_short(status.get("text", ""))}"{queued}'
    if status.state == PLANNED:
        try:
            nodes = ExecutionPlan.from_dict(status.get("plan") or {}).walk()
        except (KeyError, TypeError, ValueError):
            return head
        return f"{head}: {len(nodes)} task(s), {sum(len(n.plan.actions) for n in nodes)} action(s)"
    if status.state == RUNNING:
        node, action = status.get("node"), status.get("action")
        if not node:
            return f"{head} the behaviour tree"
        return f"{head} {_short(node)}" + (f": {_call(action)}" if action else "")
    if status.state == SUCCESS:
        return f"{head} ({len(status.get('actions') or [])} action(s))"
    if status.state in (FAILURE, REJECTED):
        return f"{head}: {_short(status.get('error') or 'no reason given', 200)}"
    return head


def status_level(status: Status) -> int:
    """The logging level of a status: warnings for failures and rejections, info for the rest."""
    return logging.WARNING if status.state in (FAILURE, REJECTED) else logging.INFO


def log_status(status: Status, logger: logging.Logger) -> None:
    """Log one status as its :func:`status_line` (what ``serve`` does for every status it publishes)."""
    logger.log(status_level(status), "%s", status_line(status))


def clock(sim_time: float | None) -> str:
    """The simulated clock: ``sim 01:02.5``."""
    if sim_time is None:
        return "sim --:--.-"
    minutes, seconds = divmod(max(0.0, sim_time), 60.0)
    return f"sim {int(minutes):02d}:{seconds:04.1f}"


def action_line(reply: dict[str, Any]) -> str:
    """One finished action: ``✔ search(glasses, bedside_table) -> yes  [sim 00:12.5]`` (the reason when it failed)."""
    ok = reply.get("result") == "success"
    outcome = reply.get("outcome")
    answer = "" if outcome is None else f" -> {'yes' if outcome else 'no'}"
    why = f": {_short(reply.get('message'), 120)}" if not ok and reply.get("message") else ""
    sim = reply.get("sim_time")
    when = f"  [{clock(float(sim))}]" if isinstance(sim, (int, float)) else ""
    args = ", ".join(str(a) for a in reply.get("args") or [])
    return f"{MARKS['success' if ok else 'failure']} {reply.get('skill', '?')}({args}){answer}{why}{when}"


def tree_lines(nodes: list[dict[str, Any]]) -> list[str]:
    """One snapshot's nodes as indented ``[mark] name -- message`` lines, parents before children."""
    by_id = {n.get("id"): n for n in nodes}
    lines: list[str] = []

    def walk(node: dict[str, Any], depth: int) -> None:
        status = str(node.get("status", "invalid")).lower()
        lines.append(f"{'    ' * depth}[{MARKS.get(status, '?')}] {node.get('name', '?')}"
                     + (f"  -- {node['message']}" if node.get("message") else ""))
        for child in node.get("children", []):
            if child in by_id:
                walk(by_id[child], depth + 1)

    for root in (n for n in nodes if n.get("parent") in (None, "")):
        walk(root, 0)
    return lines


class RunProgress:
    """An event sink that follows one run: its stage, tree, finished actions and simulated time.

    ``on_line`` gets every new line (a status or a finished action) as it
    happens; ``on_change`` is called whenever what a live view shows changed
    (a line, the tree, the clock). Thread-safe; the callbacks run on the
    thread that recorded the event.
    """

    def __init__(self, *, on_line: Callable[[str], None] | None = None,
                 on_change: Callable[[], None] | None = None) -> None:
        self.on_line, self.on_change = on_line, on_change
        self.stage = "interpreting the instruction ..."
        self.tree: list[str] = []
        self.lines: list[str] = []
        self.sim_time: float | None = None
        self._lock = threading.Lock()

    def record(self, topic: str, message: dict[str, Any], *, log_time_ns: int | None = None) -> None:
        """Follow one event; anything that is not progress is ignored."""
        line: str | None = None
        with self._lock:
            if "/status/" in topic:
                try:
                    status = Status.from_dict(message)
                except ValueError:
                    return
                self.stage = status_line(status, with_id=False)
                if status.state != RUNNING or not status.get("node"):  # each started action shows in the tree
                    line = status_line(status, with_id=False)
            elif topic.endswith("/reply") and "/world/skill/" in topic:
                line = action_line(message)
                sim = message.get("sim_time")
                self.sim_time = float(sim) if isinstance(sim, (int, float)) else self.sim_time
            elif topic.endswith("/bt/snapshot"):
                self.tree = tree_lines(message.get("nodes", []))
            elif topic.endswith("/world/state"):
                sim = message.get("sim_time")
                if not isinstance(sim, (int, float)) or sim == self.sim_time:
                    return
                self.sim_time = float(sim)
            else:
                return
            if line is not None:
                self.lines.append(line)
        if line is not None and self.on_line is not None:
            self.on_line(line)
        if self.on_change is not None:
            self.on_change()

    def header(self) -> str:
        """The live view's first line: the stage and the simulated clock."""
        with self._lock:
            return f"{clock(self.sim_time)}  {self.stage}"


class LiveView:
    """A run on a terminal (a context manager): each status and finished action as a line, under them the
    simulated clock, the stage and the tree with every node's status, redrawn in place as the run's events
    come to ``progress``.

    ``stream`` is the terminal (default stdout); ``printable`` makes text safe for it (the CLI escapes
    control characters). The view is redrawn with two ANSI sequences (cursor up, clear to the end), each
    line cut to the terminal's width, at most :data:`REDRAWS_PER_S` times a second and on the view's own
    thread: the run's thread only notes that something changed.
    """

    def __init__(self, progress: RunProgress, *, stream: Any = None,
                 printable: Callable[[str], str] = str) -> None:
        self.progress, self.printable = progress, printable
        self.stream = stream if stream is not None else sys.stdout
        self._lines: list[str] = []
        self._shown = 0  # lines of the live part now on the screen
        self._lock = threading.Lock()
        self._changed = threading.Event()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._draw_loop, name="decomplex-live-view", daemon=True)

    def __enter__(self) -> LiveView:
        self.progress.on_line, self.progress.on_change = self._line, self._changed.set
        self._thread.start()
        self._changed.set()
        return self

    def _line(self, text: str) -> None:
        with self._lock:
            self._lines.append(text)

    def _draw_loop(self) -> None:
        while not self._stop.is_set():
            if self._changed.wait(0.5):
                self._changed.clear()
                self.draw()
                self._stop.wait(1 / REDRAWS_PER_S)  # what changes meanwhile is drawn together

    def draw(self) -> None:
        """Print the lines that came since the last call above the view, and redraw the view under them."""
        import shutil

        width = max(20, shutil.get_terminal_size((100, 24)).columns - 1)
        with self._lock:
            lines, self._lines = self._lines, []
        # The clock and tree only once there is a tree: while the run is planned, a question asked on the
        # terminal (run --ask) stays where it is, never under a block that is redrawn over it.
        tree = self.progress.tree
        live = [self.printable(self.progress.header()), *(self.printable(t) for t in tree)] if tree else []
        out = [f"\x1b[{self._shown}A\r\x1b[J" if self._shown else ""]
        out += [self.printable(line) + "\n" for line in lines]
        if live:
            out.append(f"\x1b[1m{live[0][:width]}\x1b[0m\n")
            out += [line[:width] + "\n" for line in live[1:]]
        self._shown = len(live)
        self.stream.write("".join(out))
        self.stream.flush()

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._changed.set()
        self._thread.join(timeout=30)
        self.progress.on_line = self.progress.on_change = None
        self.draw()
