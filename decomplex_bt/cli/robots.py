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
    width = max(4, *(len(r.robot) for r in robots))
    print(f"{'NAME':<{width}}  {'STATE':<8}  {'QUEUED':>6}  WORLD  RUNNING")
    for r in robots:
        print(f"{printable(r.robot):<{width}}  {r.state:<8}  {r.queued:>6}  {printable(r.world or '-')}  "
              f"{printable(r.running or '-')}")
    return 0
