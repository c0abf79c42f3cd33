"""One client process of the load test: submit COUNT instructions in order, follow them all, print a summary.

Usage: python load_client.py ENDPOINT NAME COUNT [STALL_S]. Every tenth instruction is
empty (the service must reject it); the others toggle the tv. The summary
(one JSON line on stdout) lists the ids in the order their terminal status
arrived and how many terminal statuses each got. The client gives up when no
terminal status has come for STALL_S seconds (default 120) while some are due:
a deadline on progress, so a slow machine is never mistaken for a lost instruction.
"""

from __future__ import annotations

import json
import queue
import sys
import time

from decomplex_bt.recording.reader import read_recording
from decomplex_bt.service.client import InstructionClient
from decomplex_bt.transport.session import SessionOptions, open_session

TERMINAL = ("success", "failure", "rejected")


def text_of(i: int) -> str:
    if i % 10 == 9:
        return ""
    return "turn on the tv" if i % 2 == 0 else "turn off the tv"


def main(endpoint: str, name: str, count: int) -> None:
    ids = [f"{name}-{i:04d}" for i in range(count)]
    inbox: queue.SimpleQueue[bytes] = queue.SimpleQueue()
    order: list[str] = []
    terminals: dict[str, int] = {}
    states: dict[str, str] = {}
    unfinished: list[str] = []  # recordings not yet closed when their terminal status arrived
    with open_session(SessionOptions(connect=[endpoint])) as session:
        client = InstructionClient(session)
        sub = session.declare_subscriber(client.keys.status(f"{name}-$*"), lambda s: inbox.put(s.payload.to_bytes()))
        try:
            if not client.robot_present(120.0):
                print(json.dumps({"name": name, "error": "no robot"}), flush=True)
                return
            print("ready", flush=True)
            sys.stdin.readline()  # the test starts every client at once
            t0 = time.monotonic()
            for i, instruction_id in enumerate(ids):
                client.submit(text_of(i), instruction_id)
            stall_s = float(sys.argv[4]) if len(sys.argv) > 4 else 120.0
            end = time.monotonic() + stall_s
            quiet_until = None
            while time.monotonic() < end:
                try:
                    msg = json.loads(inbox.get(timeout=0.1))
                except queue.Empty:
                    if quiet_until is not None and time.monotonic() > quiet_until:
                        break
                    continue
                if msg.get("state") in TERMINAL:
                    end = time.monotonic() + stall_s  # progress: wait as long again for the next one
                    order.append(msg["id"])
                    terminals[msg["id"]] = terminals.get(msg["id"], 0) + 1
                    states[msg["id"]] = msg["state"]
                    if msg.get("recording") and not read_recording(msg["recording"]).complete:
                        unfinished.append(msg["id"])
                    if len(terminals) == count and quiet_until is None:
                        quiet_until = time.monotonic() + 1.0  # stay a moment to catch any duplicate
            wall = time.monotonic() - t0
        finally:
            sub.undeclare()
    print(json.dumps({"name": name, "ids": ids, "order": order, "terminals": terminals, "states": states,
                      "unfinished_recordings": unfinished, "wall_s": wall}), flush=True)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]))
