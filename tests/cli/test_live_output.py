"""What people see while it works: ``run`` live on a terminal, ``serve``'s log line per status, ``--foxglove``."""

from __future__ import annotations

import fcntl
import json
import os
import pty
import re
import select
import struct
import subprocess
import sys
import termios
import time
from pathlib import Path

from decomplex_bt.transport.ports import free_port

REPO = Path(__file__).resolve().parents[2]
CLI = [sys.executable, "-m", "decomplex_bt"]
ANSI = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]|\r")
REDRAW = re.compile(r"\x1b\[[0-9]*[AK]")  # cursor up / erase line: the live view redrawn in place


def run_on_a_terminal(args: list[str], timeout_s: float = 180.0) -> tuple[int, str]:
    """Run ``decomplex-bt ARGS`` with a pseudo-terminal as stdout, as a person at a terminal does; its text
    without the terminal's control sequences."""
    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 60, 160, 0, 0))
    proc = subprocess.Popen(CLI + args, cwd=REPO, stdin=subprocess.DEVNULL, stdout=slave, stderr=slave,
                            env={**os.environ, "TERM": "xterm-256color"})
    os.close(slave)
    chunks: list[bytes] = []
    end = time.monotonic() + timeout_s
    try:
        while time.monotonic() < end:
            ready, _, _ = select.select([master], [], [], 0.5)
            if not ready:
                if proc.poll() is not None:
                    break
                continue
            try:
                data = os.read(master, 65536)
            except OSError:  # the terminal's other end closed: the command ended
                break
            if not data:
                break
            chunks.append(data)
    finally:
        if proc.poll() is None:
            proc.kill()
        proc.wait(timeout=30)
        os.close(master)
    text = b"".join(chunks).decode("utf-8", "replace")
    return proc.returncode, ANSI.sub("", REDRAW.sub("\n", text))


def test_run_on_a_terminal_shows_each_status_and_finished_action_the_clock_and_the_tree() -> None:
    code, out = run_on_a_terminal(["run", "--world", "apartment", "--no-record", "--pace", "10",
                                   "Bring me the remote"])
    assert code == 0, out
    lines = [line.strip() for line in out.splitlines()]
    for expected in ('received "Bring me the remote"', "planned: 1 task(s), 4 action(s)", "running the behaviour tree",
                     "success (4 action(s))"):
        assert expected in lines, (expected, out)
    finished = [line.split("  [sim")[0] for line in lines if line.startswith("✔ ")]
    assert finished == ["✔ navigate(coffee_table)", "✔ pick(remote, coffee_table)", "✔ navigate(living_room)",
                        "✔ hand_over(remote, user)"], out
    assert re.search(r"sim 00:0\d\.\d  success \(4 action\(s\)\)", out), out  # the clock above the tree
    assert "[✔] Hand remote to user  -- done" in out  # the tree, every node's status
    assert "SUCCESS: Bring me the remote" in out  # then the summary


def test_run_quiet_on_a_terminal_prints_only_how_it_ended() -> None:
    code, out = run_on_a_terminal(["run", "--world", "apartment", "--no-record", "--quiet", "Bring me the unicorn"])
    assert code == 2
    lines = [line for line in out.splitlines() if line.strip()]
    assert lines[0] == "REJECTED: Bring me the unicorn" and lines[1].startswith("why: ") and len(lines) == 2, out


def _serve(spawn, *extra: str) -> tuple[object, str]:
    port = free_port()
    proc = spawn(["serve", "--world", "apartment", "-l", f"tcp/127.0.0.1:{port}", "--no-record", *extra], "serving")
    return proc, f"tcp/127.0.0.1:{port}"


def _send(endpoint: str, text: str) -> str:
    done = subprocess.run(CLI + ["send", "-e", endpoint, "--json", text], cwd=REPO, capture_output=True, text=True,
                          timeout=180, stdin=subprocess.DEVNULL)
    return json.loads(done.stdout.splitlines()[-1])["id"]


def _log_of(proc) -> list[str]:
    proc.terminate()
    out = proc.stdout.read()
    proc.wait(timeout=30)
    return out.splitlines()


def test_serve_logs_one_line_per_status_of_each_instruction(spawn) -> None:
    proc, endpoint = _serve(spawn)
    done = _send(endpoint, "Switch on the fan")
    refused = _send(endpoint, "Bring me the unicorn")
    log = _log_of(proc)
    mine = [line.split(f" {done} ", 1)[1] for line in log if f" INFO {done} " in line]
    assert mine == ['received "Switch on the fan" (queue position 1)', "planned: 1 task(s), 2 action(s)",
                    "running the behaviour tree", "running Navigate to bedroom: navigate(bedroom)",
                    "running Switch on fan: switch_on(fan)", "success (2 action(s))"], log
    rejected = [line for line in log if f" {refused} rejected: " in line]
    assert len(rejected) == 1 and " WARNING " in rejected[0] and "unicorn" in rejected[0], log
    # nothing else at info: the libraries underneath (the planner, the Foxglove SDK) log only their warnings
    assert all(f" INFO {done} " in line or f" INFO {refused} " in line for line in log if " INFO " in line), log


def test_serve_quiet_logs_only_what_went_wrong(spawn) -> None:
    proc, endpoint = _serve(spawn, "--quiet")
    done = _send(endpoint, "Switch on the fan")
    refused = _send(endpoint, "Bring me the unicorn")
    log = _log_of(proc)
    assert not [line for line in log if done in line], log
    assert [line for line in log if f" WARNING {refused} rejected: " in line], log


def test_run_with_foxglove_says_where_to_connect_and_keeps_the_json_clean() -> None:
    done = subprocess.run(CLI + ["run", "--world", "apartment", "--no-record", "--json", "--foxglove", "0",
                                 "Switch on the fan"], cwd=REPO, capture_output=True, text=True, timeout=180,
                          stdin=subprocess.DEVNULL)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["status"] == "success"
    assert re.search(r"Foxglove: open ws://localhost:\d+ ", done.stderr), done.stderr
