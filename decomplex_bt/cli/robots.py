"""``decomplex-bt robots``: the robots serving instructions on this Zenoh network, and what each is doing."""

from __future__ import annotations

import argparse
import json

from decomplex_bt.cli.terminal import printable
from decomplex_bt.contract.errors import InputError
from decomplex_bt.transport.session import DEFAULT_ENDPOINT, add_session_arguments, open_session, options_from_args


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``robots`` command."""
    p = sub.add_parser(
        "robots", help="list the robots serving instructions on the network, with their state",
        description="List every robot whose `decomplex-bt serve` is visible (its liveliness token on "
        "decomplex/<robot>/alive), with what it is doing (decomplex/<robot>/service/state): idle, or running an "
        "instruction with n more queued. Address one with `decomplex-bt send --robot NAME` (docs/fleet.md).")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    p.add_argument("--timeout", type=float, default=2.0, metavar="S",
                   help="seconds to wait for the robots' answers (default 2)")
    add_session_arguments(p, connect_default=[DEFAULT_ENDPOINT])
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Print the robots, as a table or JSON; exit 0 also when there are none."""
    from decomplex_bt.service.fleet import list_robots

    if args.timeout <= 0:
        raise InputError("--timeout must be a positive number of seconds")
    with open_session(options_from_args(args)) as session:
        robots = list_robots(session, timeout_s=args.timeout)
    if args.json:
        print(json.dumps({"robots": [r.to_dict() for r in robots]}, indent=2))
        return 0
    if not robots:
        print("no robot is serving instructions on this network (is `decomplex-bt serve` running and reachable?)")
        return 0
    rows = [(printable(r.robot), r.state, str(r.queued), printable(r.world or "-"), printable(r.running or "-"))
            for r in robots]
    header = ("NAME", "STATE", "QUEUED", "WORLD", "RUNNING")
    widths = [max(len(row[i]) for row in (header, *rows)) for i in range(len(header) - 1)]
    for row in (header, *rows):
        print("  ".join(cell.ljust(w) for cell, w in zip(row, widths)) + "  " + row[-1])
    return 0
